using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Shared assertions for byte-exact record round trips.</summary>
public static class RoundTrip
{
    /// <summary>Parses <paramref name="bytes"/> as T, writes it back and asserts the bytes are identical.</summary>
    public static T AssertByteExact<T>(byte[] bytes, uint id)
        where T : IDatRecord<T>
    {
        var record = DatRecord.Parse<T>(bytes, id);
        var written = DatRecord.ToBytes(record);
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(written));
        return record;
    }

    /// <summary>Writes a record, parses it back, writes again: both serialisations must match.</summary>
    public static T AssertStable<T>(T record)
        where T : IDatRecord<T>
    {
        var first = DatRecord.ToBytes(record);
        var parsed = DatRecord.Parse<T>(first, record.Id);
        var second = DatRecord.ToBytes(parsed);
        Assert.Equal(Convert.ToHexString(first), Convert.ToHexString(second));
        return parsed;
    }
}
