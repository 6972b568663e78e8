using System.Buffers.Binary;

namespace Lintel.Dat.Container;

/// <summary>
/// The 400-byte header region: a 256-byte version string, 64 bytes of transaction info, then the
/// real header from 0x140 (magic "BT", block size, file size, kind, subset, free list, B-tree root, versions).
/// Unknown fields are kept so a rewrite preserves them.
/// </summary>
public sealed class DatHeader
{
    public const int ByteSize = 0x190;
    public const uint ExpectedMagic = 0x00005442;
    public const int MinBlockSize = 64;
    public const int MaxBlockSize = 1 << 16;

    public byte[] VersionString { get; set; } = new byte[256];
    public byte[] Transactions { get; set; } = new byte[64];
    public uint Magic { get; set; } = ExpectedMagic;
    public int BlockSize { get; set; }
    public uint FileSize { get; set; }
    public DatKind Kind { get; set; }
    public uint SubSet { get; set; }
    public uint FreeHead { get; set; }
    public uint FreeTail { get; set; }
    public uint FreeCount { get; set; }
    public uint RootOffset { get; set; }
    public uint NewLru { get; set; }
    public uint OldLru { get; set; }
    public uint UseLru { get; set; }
    public uint MasterMapId { get; set; }
    public uint EngineVersion { get; set; }
    public uint GameVersion { get; set; }
    public byte[] MajorVersion { get; set; } = new byte[16];
    public uint MinorVersion { get; set; }

    /// <summary>Offset of the first block: the header rounded up to a whole block.</summary>
    public int FirstBlockOffset => (ByteSize + BlockSize - 1) / BlockSize * BlockSize;

    /// <summary>Bytes of payload each block carries after its 4-byte next pointer.</summary>
    public int BlockPayload => BlockSize - 4;

    /// <summary>A header for a brand-new dat with the end-of-retail defaults for its kind.</summary>
    public static DatHeader CreateNew(DatKind kind, int blockSize)
    {
        ValidateBlockSize(blockSize, null);
        return new DatHeader
        {
            BlockSize = blockSize,
            Kind = kind,
            SubSet = kind == DatKind.Portal ? 0u : 1u,
            EngineVersion = kind == DatKind.Cell ? 22u : 110u,
            MinorVersion = 6657,
        };
    }

    internal static void ValidateBlockSize(int blockSize, string? file)
    {
        if (blockSize < MinBlockSize || blockSize > MaxBlockSize || (blockSize & 3) != 0)
            throw new DatFormatException($"a block size that is a multiple of 4 between {MinBlockSize} and {MaxBlockSize}, found {blockSize}", file, fileOffset: 0x144);
    }

    /// <summary>Parses and validates the header against the real file length.</summary>
    public static DatHeader Read(ReadOnlySpan<byte> bytes, long fileLength, string? file)
    {
        if (bytes.Length < ByteSize || fileLength < ByteSize)
            throw new DatFormatException($"a {ByteSize}-byte header, but the file has only {fileLength} bytes", file, fileOffset: 0);
        var h = new DatHeader
        {
            VersionString = bytes[..256].ToArray(),
            Transactions = bytes[256..320].ToArray(),
            Magic = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x140..]),
            BlockSize = (int)BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x144..]),
            FileSize = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x148..]),
            Kind = (DatKind)BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x14C..]),
            SubSet = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x150..]),
            FreeHead = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x154..]),
            FreeTail = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x158..]),
            FreeCount = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x15C..]),
            RootOffset = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x160..]),
            NewLru = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x164..]),
            OldLru = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x168..]),
            UseLru = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x16C..]),
            MasterMapId = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x170..]),
            EngineVersion = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x174..]),
            GameVersion = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x178..]),
            MajorVersion = bytes[0x17C..0x18C].ToArray(),
            MinorVersion = BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x18C..]),
        };
        if (h.Magic != ExpectedMagic)
            throw new DatFormatException($"magic 0x{ExpectedMagic:X8} (\"BT\") at 0x140, found 0x{h.Magic:X8}: not an AC dat file", file, fileOffset: 0x140);
        if (BinaryPrimitives.ReadUInt32LittleEndian(bytes[0x144..]) > int.MaxValue) ValidateBlockSize(-1, file);
        ValidateBlockSize(h.BlockSize, file);
        if (h.Kind is not (DatKind.Portal or DatKind.Cell or DatKind.Local))
            throw new DatFormatException($"a dataset type of 1 (portal), 2 (cell) or 3 (local), found {(uint)h.Kind}", file, fileOffset: 0x14C);
        if (h.RootOffset != 0 && (h.RootOffset < ByteSize || h.RootOffset + 4L > fileLength))
            throw new DatFormatException($"a B-tree root offset inside the file (0x{ByteSize:X}..0x{fileLength:X}), found 0x{h.RootOffset:X}", file, fileOffset: 0x160);
        return h;
    }

    public void Write(Span<byte> bytes)
    {
        bytes[..ByteSize].Clear();
        VersionString.AsSpan(0, Math.Min(256, VersionString.Length)).CopyTo(bytes);
        Transactions.AsSpan(0, Math.Min(64, Transactions.Length)).CopyTo(bytes[256..]);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x140..], Magic);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x144..], (uint)BlockSize);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x148..], FileSize);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x14C..], (uint)Kind);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x150..], SubSet);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x154..], FreeHead);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x158..], FreeTail);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x15C..], FreeCount);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x160..], RootOffset);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x164..], NewLru);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x168..], OldLru);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x16C..], UseLru);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x170..], MasterMapId);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x174..], EngineVersion);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x178..], GameVersion);
        MajorVersion.AsSpan(0, Math.Min(16, MajorVersion.Length)).CopyTo(bytes[0x17C..]);
        BinaryPrimitives.WriteUInt32LittleEndian(bytes[0x18C..], MinorVersion);
    }

    public DatHeader Clone()
    {
        var c = (DatHeader)MemberwiseClone();
        c.VersionString = (byte[])VersionString.Clone();
        c.Transactions = (byte[])Transactions.Clone();
        c.MajorVersion = (byte[])MajorVersion.Clone();
        return c;
    }
}
