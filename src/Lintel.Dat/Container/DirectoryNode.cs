using System.Buffers.Binary;

namespace Lintel.Dat.Container;

/// <summary>
/// A parsed B-tree directory node. Layout (1716 bytes, spread over a block chain): 62 u32 branch offsets,
/// u32 entry count, 61 × 24-byte entries. There is no child count: a node is a leaf when branch 0 is empty.
/// </summary>
internal sealed class DirectoryNode
{
    public const int MaxEntries = 61;
    public const int BranchSlots = 62;
    public const int ByteSize = BranchSlots * 4 + 4 + MaxEntries * DatEntry.ByteSize; // 1716

    /// <summary>DatReaderWriter fills unused branch slots with this debug-heap pattern, leaves included.</summary>
    public const uint UnusedSlotFill = 0xCDCDCDCD;

    public required uint Offset { get; init; }
    public required uint[] Ids { get; init; }
    public required DatEntry[] Entries { get; init; }

    /// <summary>
    /// Child offsets: empty for a leaf, otherwise exactly <c>Entries.Length + 1</c>; 0 for a child that points outside
    /// the file (a dangling child: its subtree cannot be read).
    /// </summary>
    public required uint[] Children { get; init; }

    /// <summary>Whether the ids ascend, so a lookup can binary-search them and pick a child by them.</summary>
    public bool IsSorted { get; init; } = true;

    /// <summary>What is wrong with the node though it parses (ids out of order, dangling children), or null.</summary>
    public string? Damage { get; init; }

    public bool IsLeaf => Children.Length == 0;

    /// <summary>
    /// Parses a node, checking the count, the sort order and that every child lies inside the file. An entry count
    /// out of range makes the node unreadable (<see cref="DatFormatException"/>); ids out of order or a child outside
    /// the file are kept as <see cref="Damage"/>, so the rest of the node still serves a lookup.
    /// </summary>
    public static DirectoryNode Parse(ReadOnlySpan<byte> b, uint offset, long fileLength, string? file)
    {
        int count = BinaryPrimitives.ReadInt32LittleEndian(b[(BranchSlots * 4)..]);
        if (count < 0 || count > MaxEntries)
            throw new DatFormatException($"a directory node entry count of 0..{MaxEntries}, found {count}", file, fileOffset: offset);
        var ids = new uint[count];
        bool sorted = true;
        var damage = new List<string>(0);
        var entries = new DatEntry[count];
        int e = BranchSlots * 4 + 4;
        for (int i = 0; i < count; i++, e += DatEntry.ByteSize)
        {
            var s = b.Slice(e, DatEntry.ByteSize);
            var entry = new DatEntry(
                BinaryPrimitives.ReadUInt16LittleEndian(s),
                BinaryPrimitives.ReadUInt16LittleEndian(s[2..]),
                BinaryPrimitives.ReadUInt32LittleEndian(s[4..]),
                BinaryPrimitives.ReadUInt32LittleEndian(s[8..]),
                BinaryPrimitives.ReadUInt32LittleEndian(s[12..]),
                BinaryPrimitives.ReadUInt32LittleEndian(s[16..]),
                BinaryPrimitives.ReadInt32LittleEndian(s[20..]));
            if (i > 0 && entry.Id <= ids[i - 1] && sorted)
            {
                sorted = false;
                damage.Add($"ids out of order: 0x{entry.Id:X8} follows 0x{ids[i - 1]:X8} (entry {i})");
            }
            ids[i] = entry.Id;
            entries[i] = entry;
        }
        uint first = BinaryPrimitives.ReadUInt32LittleEndian(b);
        uint[] children = [];
        if (first != 0 && first != UnusedSlotFill && count > 0)
        {
            children = new uint[count + 1];
            for (int i = 0; i <= count; i++)
            {
                uint c = BinaryPrimitives.ReadUInt32LittleEndian(b[(i * 4)..]);
                if (c < DatHeader.ByteSize || c + 4L > fileLength)
                {
                    damage.Add($"child {i} of {count + 1} points outside the file (0x{c:X})");
                    c = 0;
                }
                children[i] = c;
            }
        }
        return new DirectoryNode
        {
            Offset = offset,
            Ids = ids,
            Entries = entries,
            Children = children,
            IsSorted = sorted,
            Damage = damage.Count == 0 ? null : string.Join("; ", damage),
        };
    }

    /// <summary>Serialises a node with zeroed unused slots, as the writer recommendations ask.</summary>
    public static void Write(Span<byte> b, ReadOnlySpan<DatEntry> entries, ReadOnlySpan<uint> children)
    {
        b[..ByteSize].Clear();
        for (int i = 0; i < children.Length; i++)
            BinaryPrimitives.WriteUInt32LittleEndian(b[(i * 4)..], children[i]);
        BinaryPrimitives.WriteInt32LittleEndian(b[(BranchSlots * 4)..], entries.Length);
        int e = BranchSlots * 4 + 4;
        foreach (var entry in entries)
        {
            var s = b.Slice(e, DatEntry.ByteSize);
            BinaryPrimitives.WriteUInt16LittleEndian(s, entry.Flags);
            BinaryPrimitives.WriteUInt16LittleEndian(s[2..], entry.Version);
            BinaryPrimitives.WriteUInt32LittleEndian(s[4..], entry.Id);
            BinaryPrimitives.WriteUInt32LittleEndian(s[8..], entry.Offset);
            BinaryPrimitives.WriteUInt32LittleEndian(s[12..], entry.Size);
            BinaryPrimitives.WriteUInt32LittleEndian(s[16..], entry.RawDate);
            BinaryPrimitives.WriteInt32LittleEndian(s[20..], entry.Iteration);
            e += DatEntry.ByteSize;
        }
    }
}
