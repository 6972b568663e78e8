using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>A typed record of a .dat file. Records are plain data: reading then writing one is byte-identical.</summary>
public interface IDatRecord
{
    /// <summary>The file id this record is stored under.</summary>
    uint Id { get; }

    /// <summary>Serialises the record's payload exactly as the game stores it.</summary>
    void Write(DatWriter writer);
}

/// <summary>A record type that can be parsed from its payload.</summary>
public interface IDatRecord<TSelf> : IDatRecord
    where TSelf : IDatRecord<TSelf>
{
    /// <summary>
    /// Parses one record from the whole payload. <see cref="DatReader.RecordId"/> is the entry's id (records
    /// without an id field take it from there). Leaves the reader at the end of what it parsed.
    /// </summary>
    static abstract TSelf Read(ref DatReader reader);
}

/// <summary>Whole-payload helpers for typed records.</summary>
public static class DatRecord
{
    /// <summary>Parses a record and checks that the whole payload was consumed.</summary>
    public static T Parse<T>(ReadOnlySpan<byte> payload, uint id)
        where T : IDatRecord<T>
    {
        var reader = new DatReader(payload, id);
        var record = T.Read(ref reader);
        if (!reader.AtEnd) reader.ExpectEnd(typeof(T).Name); // the name only for the message
        return record;
    }

    /// <summary>Serialises a record to a fresh array.</summary>
    public static byte[] ToBytes(IDatRecord record)
    {
        var w = new DatWriter();
        record.Write(w);
        return w.ToArray();
    }
}
