namespace Lintel.Dat;

/// <summary>
/// A .dat file, or a record inside one, does not match the format. Carries where the problem is
/// (file, record id, byte offset) and what was expected there, so a user can find it with a hex editor.
/// </summary>
public sealed class DatFormatException : Exception
{
    public DatFormatException(string expected, string? file = null, uint? recordId = null, long? fileOffset = null, long? payloadOffset = null, Exception? inner = null)
        : base(Describe(expected, file, recordId, fileOffset, payloadOffset), inner)
    {
        Expected = expected;
        File = file;
        RecordId = recordId;
        FileOffset = fileOffset;
        PayloadOffset = payloadOffset;
    }

    /// <summary>What the reader expected to find (or what was wrong).</summary>
    public string Expected { get; }

    /// <summary>Path of the dat file, when known.</summary>
    public string? File { get; }

    /// <summary>Id of the record being read, when the problem is inside a record.</summary>
    public uint? RecordId { get; }

    /// <summary>Absolute byte offset in the dat file, when known.</summary>
    public long? FileOffset { get; }

    /// <summary>Byte offset within the record's payload (block pointers removed), when the problem is inside a record.</summary>
    public long? PayloadOffset { get; }

    /// <summary>Returns a copy of this exception with the file context filled in.</summary>
    public DatFormatException WithContext(string? file, uint? recordId = null, long? fileOffset = null) =>
        new(Expected, File ?? file, RecordId ?? recordId, FileOffset ?? fileOffset, PayloadOffset, InnerException);

    private static string Describe(string expected, string? file, uint? id, long? fileOffset, long? payloadOffset)
    {
        var where = new List<string>(4);
        if (file != null) where.Add(file);
        if (id != null) where.Add($"record 0x{id.Value:X8}");
        if (payloadOffset != null) where.Add($"payload byte {payloadOffset.Value}");
        if (fileOffset != null) where.Add($"file offset 0x{fileOffset.Value:X}");
        return where.Count == 0 ? expected : $"{string.Join(", ", where)}: {expected}";
    }
}
