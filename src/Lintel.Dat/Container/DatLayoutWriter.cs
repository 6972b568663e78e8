using System.Buffers.Binary;

namespace Lintel.Dat.Container;

/// <summary>
/// Lays a dat out sequentially: a header area rounded up to a block, then block chains, then the B-tree
/// nodes bottom-up. Because it only appends, each block's next pointer is simply the following block.
/// </summary>
internal sealed class DatLayoutWriter
{
    private readonly Stream _stream;
    private readonly int _blockSize;
    private readonly byte[] _block;
    private readonly Action<long>? _afterChain;

    public DatLayoutWriter(Stream stream, int blockSize, Action<long>? afterChain)
    {
        _stream = stream;
        _blockSize = blockSize;
        _block = new byte[blockSize];
        _afterChain = afterChain;
        long first = (DatHeader.ByteSize + blockSize - 1) / blockSize * blockSize;
        stream.SetLength(0);
        stream.Write(new byte[first]);
    }

    /// <summary>Appends a chain holding <paramref name="payload"/> (at least one block); returns its offset.</summary>
    public uint WriteChain(ReadOnlySpan<byte> payload)
    {
        int per = _blockSize - 4;
        int blocks = Math.Max(1, (payload.Length + per - 1) / per);
        long start = _stream.Position;
        if (start + (long)blocks * _blockSize > uint.MaxValue)
            throw new IOException("the dat would exceed 4 GiB, the limit of its 32-bit offsets");
        for (int i = 0; i < blocks; i++)
        {
            Array.Clear(_block);
            uint next = i + 1 < blocks ? (uint)(start + (i + 1L) * _blockSize) : 0;
            BinaryPrimitives.WriteUInt32LittleEndian(_block, next);
            int from = i * per;
            int take = Math.Min(per, payload.Length - from);
            if (take > 0) payload.Slice(from, take).CopyTo(_block.AsSpan(4));
            _stream.Write(_block);
        }
        _afterChain?.Invoke(_stream.Position);
        return (uint)start;
    }

    /// <summary>Bulk-loads a B-tree (all leaves at one depth) over entries sorted by id; returns the root offset (0 if empty).</summary>
    public uint WriteDirectory(List<DatEntry> entries)
    {
        if (entries.Count == 0) return 0;
        int height = 1;
        for (long cap = DirectoryNode.MaxEntries; cap < entries.Count; cap = cap * DirectoryNode.BranchSlots + DirectoryNode.MaxEntries)
            height++;
        return Build(entries, 0, entries.Count, height);
    }

    private static long Capacity(int height)
    {
        long cap = DirectoryNode.MaxEntries;
        for (int h = 1; h < height; h++) cap = cap * DirectoryNode.BranchSlots + DirectoryNode.MaxEntries;
        return cap;
    }

    private uint Build(List<DatEntry> entries, int lo, int count, int height)
    {
        Span<byte> node = stackalloc byte[DirectoryNode.ByteSize];
        var span = System.Runtime.InteropServices.CollectionsMarshal.AsSpan(entries);
        if (height == 1)
        {
            DirectoryNode.Write(node, span.Slice(lo, count), []);
            return WriteChain(node);
        }
        long childCap = Capacity(height - 1);
        int k = (int)Math.Max(2, (count + 1 + childCap) / (childCap + 1));
        int remaining = count - (k - 1);
        int each = remaining / k, extra = remaining % k;
        var children = new uint[k];
        var separators = new DatEntry[k - 1];
        for (int c = 0; c < k; c++)
        {
            int size = each + (c < extra ? 1 : 0);
            children[c] = Build(entries, lo, size, height - 1);
            lo += size;
            if (c < k - 1) separators[c] = entries[lo++];
        }
        DirectoryNode.Write(node, separators, children);
        return WriteChain(node);
    }
}
