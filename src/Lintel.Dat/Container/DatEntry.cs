namespace Lintel.Dat.Container;

/// <summary>
/// One 24-byte directory entry: the first dword is u16 flags (bit 0 = zlib-compressed) and u16 version,
/// then id, absolute offset of the first block, stored size, Unix date and iteration.
/// </summary>
public readonly record struct DatEntry(ushort Flags, ushort Version, uint Id, uint Offset, uint Size, uint RawDate, int Iteration)
{
    public const int ByteSize = 24;

    /// <summary>The version half-word DatReaderWriter (and, it appears, the retail client) writes.</summary>
    public const ushort DefaultVersion = 2;

    public bool IsCompressed => (Flags & 1) != 0;

    public DateTimeOffset Date => DateTimeOffset.FromUnixTimeSeconds(RawDate);
}
