using System.Buffers;
using System.Buffers.Binary;
using System.Collections.Concurrent;
using System.IO.Compression;
using System.IO.MemoryMappedFiles;
using Lintel.Dat.Records;

namespace Lintel.Dat.Container;

/// <summary>
/// A dat file opened read-only through a memory map. Safe for any number of concurrent readers: the
/// file is never reopened per lookup, parsed directory nodes are cached, and a lookup of a cached path
/// allocates nothing.
/// <para>
/// Lifetime: whoever opened the file owns it and disposes it; everything that reads through it (a
/// <c>DatWorldSource</c> and its <c>CellGraph</c>, a <c>DatAssetSource</c>, an editor) must be done first. Every member
/// called after <see cref="Dispose"/> throws <see cref="ObjectDisposedException"/>, also when another thread disposes
/// the file during the call: each read holds a reference on the map, which is unmapped when the last read ends, so a
/// read never touches unmapped memory. The spans <see cref="RawSpan"/> and <see cref="TryGetContiguousPayload"/> hand
/// out point into the map: read them before disposing the file (they cannot throw; that is what makes them free).
/// </para>
/// </summary>
public sealed unsafe class DatFile : IDisposable
{
    /// <summary>A well-formed tree of 61-entry nodes never gets near this depth; deeper means a loop.</summary>
    public const int MaxTreeDepth = 24;

    /// <summary>Upper bound on the inflated size of a compressed entry.</summary>
    public const int MaxUncompressedSize = 256 << 20;

    private readonly MemoryMappedFile _map;
    private readonly MemoryMappedViewAccessor _view;
    private readonly byte* _base;
    private readonly ConcurrentDictionary<uint, DirectoryNode> _nodes = new();
    private int _entryCount = -1;
    private volatile bool _disposed;

    private DatFile(string path, FileStream stream)
    {
        Path = path;
        Length = stream.Length;
        if (Length < DatHeader.ByteSize)
        {
            stream.Dispose();
            throw new DatFormatException($"a {DatHeader.ByteSize}-byte header, but the file has only {Length} bytes", path, fileOffset: 0);
        }
        _map = MemoryMappedFile.CreateFromFile(stream, null, 0, MemoryMappedFileAccess.Read, HandleInheritability.None, leaveOpen: false);
        _view = _map.CreateViewAccessor(0, 0, MemoryMappedFileAccess.Read);
        byte* p = null;
        _view.SafeMemoryMappedViewHandle.AcquirePointer(ref p);
        _base = p + _view.PointerOffset;
        try
        {
            Header = DatHeader.Read(new ReadOnlySpan<byte>(_base, DatHeader.ByteSize), Length, path);
        }
        catch
        {
            Dispose();
            throw;
        }
    }

    /// <summary>Opens a dat for reading. Throws <see cref="DatFormatException"/> if the header is not valid.</summary>
    public static DatFile Open(string path)
    {
        var full = System.IO.Path.GetFullPath(path);
        var stream = new FileStream(full, FileMode.Open, FileAccess.Read, FileShare.Read | FileShare.Delete, 1, FileOptions.RandomAccess);
        return new DatFile(path, stream);
    }

    public string Path { get; }
    public long Length { get; }
    public DatHeader Header { get; }
    public DatKind Kind => Header.Kind;
    public int BlockSize => Header.BlockSize;

    /// <summary>The raw bytes of the file at an absolute offset, checked against the file's end (valid until <see cref="Dispose"/>).</summary>
    public ReadOnlySpan<byte> RawSpan(long offset, int length)
    {
        using var map = Map();
        if (offset < 0 || length < 0 || offset + length > Length)
            throw new DatFormatException($"{length} bytes at offset 0x{offset:X} inside a file of {Length} bytes", Path, fileOffset: offset);
        return new ReadOnlySpan<byte>(_base + offset, length);
    }

    /// <summary>The little-endian u32 at an offset the caller has checked is inside the file, read under a lease it holds.</summary>
    internal uint UInt32Leased(long offset)
    {
        if (offset < 0 || offset + 4 > Length)
            throw new DatFormatException($"4 bytes at offset 0x{offset:X} inside a file of {Length} bytes", Path, fileOffset: offset);
        return BinaryPrimitives.ReadUInt32LittleEndian(new ReadOnlySpan<byte>(_base + offset, 4));
    }

    /// <summary>
    /// A reference on the map for the length of a read: throws <see cref="ObjectDisposedException"/> once the file is
    /// disposed, and keeps the view mapped while held, however another thread disposes it meanwhile.
    /// </summary>
    internal MapLease Map()
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        var handle = _view.SafeMemoryMappedViewHandle;
        bool added = false;
        try
        {
            handle.DangerousAddRef(ref added);
        }
        catch (ObjectDisposedException)
        {
            throw new ObjectDisposedException(GetType().FullName, $"{Path} was disposed while it was being read");
        }
        return new MapLease(handle);
    }

    /// <summary>Holds the view's handle while a read runs (<see cref="Map"/>).</summary>
    internal readonly ref struct MapLease(System.Runtime.InteropServices.SafeHandle handle)
    {
        public void Dispose() => handle.DangerousRelease();
    }

    // ---- directory ----

    /// <summary>How many directory nodes the lookups have cached.</summary>
    internal int CachedNodeCount => _nodes.Count;

    /// <summary>
    /// The directory node at <paramref name="offset"/>: the one cached, or read; <paramref name="keep"/> caches a node read
    /// (lookups come back to it), a whole-file walk such as a verify does not (it reads each node once: caching them all
    /// kept tens of megabytes alive for nothing).
    /// </summary>
    internal DirectoryNode GetNode(uint offset, bool keep = true)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (_nodes.TryGetValue(offset, out var node)) return node;
        Span<byte> buf = stackalloc byte[DirectoryNode.ByteSize];
        ReadChain(offset, DirectoryNode.ByteSize, buf, null);
        node = DirectoryNode.Parse(buf, offset, Length, Path);
        return keep ? _nodes.GetOrAdd(offset, node) : node;
    }

    /// <summary>
    /// Looks up an entry by id. No allocation once the nodes on the path are cached. On a damaged directory (a node
    /// whose ids are out of order, a child outside the file or unreadable, a loop) the lookup does not fail: it answers
    /// from every entry still reachable from the root (found once, by a walk of the whole tree, then kept). Only a root
    /// node that cannot be read at all is a <see cref="DatFormatException"/>.
    /// </summary>
    public bool TryGetEntry(uint id, out DatEntry entry)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        uint offset = Header.RootOffset;
        for (int depth = 0; offset != 0; depth++)
        {
            if (depth >= MaxTreeDepth) return Salvaged().TryGet(id, out entry); // deeper than any real tree: it loops
            DirectoryNode node;
            if (depth == 0) node = GetNode(offset); // an unreadable root leaves nothing to find: that is an error
            else if (!TryGetNode(offset, out node)) return Salvaged().TryGet(id, out entry);
            if (!node.IsSorted) return Salvaged().TryGet(id, out entry);
            int i = Array.BinarySearch(node.Ids, id);
            if (i >= 0)
            {
                entry = node.Entries[i];
                return true;
            }
            if (node.IsLeaf) break;
            offset = node.Children[~i];
            if (offset == 0) return Salvaged().TryGet(id, out entry); // a dangling child
        }
        // A miss on a directory known to be damaged: the id may sit where the damage put it.
        if (_salvage is { } known) return known.TryGet(id, out entry);
        entry = default;
        return false;
    }

    private bool TryGetNode(uint offset, out DirectoryNode node)
    {
        try
        {
            node = GetNode(offset);
            return true;
        }
        catch (DatFormatException)
        {
            node = null!;
            return false;
        }
    }

    private volatile DirectorySalvage? _salvage;

    /// <summary>Every entry reachable from the root, and what is damaged on the way: walked once, when damage is first met.</summary>
    private DirectorySalvage Salvaged()
    {
        if (_salvage is { } s) return s;
        lock (_nodes)
        {
            ObjectDisposedException.ThrowIf(_disposed, this);
            return _salvage ??= DirectorySalvage.Walk(this);
        }
    }

    /// <summary>The directory's damage as a salvaging lookup met it (null when no lookup has met any).</summary>
    internal IReadOnlyList<DatProblem>? DirectoryDamage => _salvage?.Damage;

    /// <summary>Whether the damage a lookup met cost entries (a node that cannot be read, a child outside the file).</summary>
    internal bool DirectoryLostEntries => _salvage?.LostEntries == true;

    /// <summary>
    /// The reachable entries of a damaged directory, found by a depth-first walk that visits each node once (so a loop
    /// ends), skips children outside the file or unreadable, and scans unsorted nodes whole.
    /// </summary>
    private sealed class DirectorySalvage
    {
        private readonly Dictionary<uint, DatEntry> _entries = [];

        public List<DatProblem> Damage { get; } = [];

        /// <summary>The entries in id order (for enumeration).</summary>
        public DatEntry[] Sorted { get; private set; } = [];

        public bool TryGet(uint id, out DatEntry entry) => _entries.TryGetValue(id, out entry);

        public static DirectorySalvage Walk(DatFile dat)
        {
            var s = new DirectorySalvage();
            var visited = new HashSet<uint>();
            var stack = new Stack<(uint Offset, uint Parent)>();
            stack.Push((dat.Header.RootOffset, 0));
            while (stack.Count > 0)
            {
                var (offset, parent) = stack.Pop();
                if (!visited.Add(offset))
                {
                    s.Damage.Add(new DatProblem(null, offset, $"directory node 0x{offset:X} is reached twice, from node 0x{parent:X} (the B-tree loops)"));
                    continue;
                }
                DirectoryNode node;
                try
                {
                    node = dat.GetNode(offset);
                }
                catch (DatFormatException ex)
                {
                    s.Damage.Add(new DatProblem(null, offset, $"directory node 0x{offset:X} (child of node 0x{parent:X}) cannot be read: {ex.Expected}; its entries are lost"));
                    s.LostEntries = true;
                    continue;
                }
                if (node.Damage != null) s.Damage.Add(new DatProblem(null, offset, $"directory node 0x{offset:X}: {node.Damage}"));
                if (Array.IndexOf(node.Children, 0u) >= 0) s.LostEntries = true; // a dangling child's subtree cannot be read
                foreach (var e in node.Entries) s._entries.TryAdd(e.Id, e);
                for (int c = node.Children.Length - 1; c >= 0; c--)
                    if (node.Children[c] != 0) stack.Push((node.Children[c], offset));
            }
            s.Sorted = [.. s._entries.Values.OrderBy(e => e.Id)];
            return s;
        }

        /// <summary>Whether the damage cost entries (an unreadable node or a dangling child), not only order.</summary>
        public bool LostEntries { get; private set; }
    }

    public bool Contains(uint id) => TryGetEntry(id, out _);

    public DatEntry GetEntry(uint id) =>
        TryGetEntry(id, out var e) ? e
        : DirectoryLostEntries ? throw new DatEntryNotFoundException(Path, id, $"the directory is damaged and some entries cannot be reached ({DirectoryDamage![0].Message}; `lintel dat verify` lists all)")
        : throw new DatEntryNotFoundException(Path, id);

    /// <summary>
    /// Every entry with min ≤ id ≤ max, in ascending id order. Subtrees outside the range are skipped. On a damaged
    /// directory (see <see cref="TryGetEntry"/>) the rest comes from every entry still reachable, in id order.
    /// </summary>
    public IEnumerable<DatEntry> Entries(uint min = 0, uint max = uint.MaxValue)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        return EntriesInRange(min, max);
    }

    private IEnumerable<DatEntry> EntriesInRange(uint min, uint max)
    {
        if (Header.RootOffset == 0) yield break;
        if (_salvage != null)
        {
            foreach (var e in SalvagedRange(min, max, null)) yield return e;
            yield break;
        }
        var visited = new HashSet<uint>();
        var stack = new Stack<(DirectoryNode Node, int Next)>();
        stack.Push((GetNode(Header.RootOffset), 0)); // an unreadable root is an error
        visited.Add(Header.RootOffset);
        uint? last = null;
        while (stack.Count > 0)
        {
            var (node, next) = stack.Pop();
            if (!node.IsSorted || node.Damage != null)
            {
                // Damage: the rest in id order from what is reachable (everything after what was already given).
                foreach (var e in SalvagedRange(min, max, last)) yield return e;
                yield break;
            }
            int n = node.Entries.Length;
            if (next == 0 && !node.IsLeaf)
            {
                // Start at the first child that can hold ids ≥ min.
                int i = Array.BinarySearch(node.Ids, min);
                next = i >= 0 ? i * 2 + 1 : ~i * 2;
            }
            if (node.IsLeaf)
            {
                int i = Array.BinarySearch(node.Ids, min);
                for (int k = i >= 0 ? i : ~i; k < n; k++)
                {
                    if (node.Ids[k] > max) yield break;
                    last = node.Ids[k];
                    yield return node.Entries[k];
                }
                continue;
            }
            // Internal node: slots alternate child(0), entry(0), child(1), ..., child(n). next indexes those 2n+1 slots.
            if (next > 2 * n) continue;
            if ((next & 1) == 0)
            {
                int child = next / 2;
                uint childOffset = node.Children[child];
                if (stack.Count + 1 >= MaxTreeDepth || !visited.Add(childOffset) || !TryGetNode(childOffset, out var childNode))
                {
                    foreach (var e in SalvagedRange(min, max, last)) yield return e;
                    yield break;
                }
                stack.Push((node, next + 1));
                stack.Push((childNode, 0));
            }
            else
            {
                int k = next / 2;
                if (node.Ids[k] > max) yield break;
                if (node.Ids[k] >= min)
                {
                    last = node.Ids[k];
                    yield return node.Entries[k];
                }
                stack.Push((node, next + 1));
            }
        }
    }

    /// <summary>The salvaged entries with min ≤ id ≤ max and id after <paramref name="after"/>, in id order.</summary>
    private IEnumerable<DatEntry> SalvagedRange(uint min, uint max, uint? after)
    {
        var sorted = Salvaged().Sorted;
        uint from = after is uint a ? Math.Max(min, a == uint.MaxValue ? a : a + 1) : min;
        if (after == uint.MaxValue) yield break;
        int lo = 0, hi = sorted.Length;
        while (lo < hi)
        {
            int mid = (lo + hi) >>> 1;
            if (sorted[mid].Id < from) lo = mid + 1;
            else hi = mid;
        }
        for (int i = lo; i < sorted.Length && sorted[i].Id <= max; i++)
        {
            ObjectDisposedException.ThrowIf(_disposed, this);
            yield return sorted[i];
        }
    }

    /// <summary>Number of entries (walks the directory once, then cached).</summary>
    public int Count
    {
        get
        {
            ObjectDisposedException.ThrowIf(_disposed, this);
            if (_entryCount < 0)
            {
                int n = 0;
                foreach (var _ in Entries()) n++;
                _entryCount = n;
            }
            return _entryCount;
        }
    }

    // ---- payloads ----
    // A read never copies what it can read in place: a payload stored uncompressed in one block is parsed straight from
    // the map; one spread over several blocks is gathered into a pooled buffer (its blocks are not adjacent in the file,
    // each starts with the next block's offset); a compressed one is inflated into a pooled buffer, from the map when its
    // stored bytes sit in one block. Every read holds one lease on the map from start to end.

    /// <summary>Copies a stored chain of <paramref name="size"/> bytes starting at <paramref name="offset"/>.</summary>
    internal void ReadChain(uint offset, int size, Span<byte> destination, uint? id)
    {
        using var map = Map();
        ReadChainLeased(offset, size, destination, id);
    }

    /// <summary>The longest chain whose blocks are checked for a loop on the stack; longer ones use a pooled list.</summary>
    private const int StackChainBlocks = 64;

    /// <summary><see cref="ReadChain"/> for a caller that holds the lease. Allocates nothing, whatever the chain's length.</summary>
    private void ReadChainLeased(uint offset, int size, Span<byte> destination, uint? id)
    {
        int payload = Header.BlockSize - 4, copied = 0;
        long pos = offset;
        // A chain that revisits a block loops. A short chain (the common case) checks each block against those before it;
        // a long one lists its blocks in a pooled array and looks for a repeat once, sorted, at the end.
        int blocks = Math.Max(1, (size + payload - 1) / payload);
        bool small = blocks <= StackChainBlocks;
        Span<uint> seenSmall = stackalloc uint[small ? blocks : 0];
        uint[]? rented = small ? null : ArrayPool<uint>.Shared.Rent(blocks);
        try
        {
            for (int index = 0; ; index++)
            {
                if (small && seenSmall[..index].Contains((uint)pos))
                    throw new DatFormatException($"a block chain that ends, but block 0x{pos:X} is visited twice (the chain loops)", Path, id, pos);
                if (pos < DatHeader.ByteSize || pos + 4 > Length)
                    throw new DatFormatException($"a block inside the file after {copied} of {size} bytes, found offset 0x{pos:X}", Path, id, pos);
                if (small) seenSmall[index] = (uint)pos;
                else rented![index] = (uint)pos;
                int take = Math.Min(payload, size - copied);
                if (pos + 4 + take > Length)
                    throw new DatFormatException($"{take} bytes of block data at 0x{pos + 4:X}, past the end of the file ({Length} bytes)", Path, id, pos);
                new ReadOnlySpan<byte>(_base + pos + 4, take).CopyTo(destination[copied..]);
                copied += take;
                if (copied >= size)
                {
                    if (!small) CheckNoRepeat(rented.AsSpan(0, index + 1), id);
                    return;
                }
                uint next = BinaryPrimitives.ReadUInt32LittleEndian(new ReadOnlySpan<byte>(_base + pos, 4));
                if (next == 0)
                    throw new DatFormatException($"a next block after {copied} of {size} bytes, but the chain ends (next = 0)", Path, id, pos);
                pos = next;
            }
        }
        finally
        {
            if (rented != null) ArrayPool<uint>.Shared.Return(rented);
        }
    }

    /// <summary>A long chain's blocks, in chain order: throws naming the first block visited twice, if any.</summary>
    private void CheckNoRepeat(Span<uint> chain, uint? id)
    {
        var sorted = ArrayPool<uint>.Shared.Rent(chain.Length);
        try
        {
            chain.CopyTo(sorted);
            var s = sorted.AsSpan(0, chain.Length);
            s.Sort();
            for (int i = 1; i < s.Length; i++)
            {
                if (s[i] != s[i - 1]) continue;
                // A repeat (rare: a damaged file): name the first block the walk came back to, as a short chain does.
                var seen = new HashSet<uint>();
                foreach (uint pos in chain)
                    if (!seen.Add(pos))
                        throw new DatFormatException($"a block chain that ends, but block 0x{pos:X} is visited twice (the chain loops)", Path, id, pos);
            }
        }
        finally
        {
            ArrayPool<uint>.Shared.Return(sorted);
        }
    }

    private void CheckStoredSize(in DatEntry e)
    {
        ObjectDisposedException.ThrowIf(_disposed, this);
        if (e.Size > Length)
            throw new DatFormatException($"an entry size no larger than the file ({Length} bytes), found {e.Size}", Path, e.Id, e.Offset);
    }

    /// <summary>The payload length after decompression.</summary>
    public int GetPayloadLength(in DatEntry e)
    {
        using var map = Map();
        return PayloadLengthLeased(e);
    }

    private int PayloadLengthLeased(in DatEntry e)
    {
        CheckStoredSize(e);
        if (!e.IsCompressed) return (int)e.Size;
        if (e.Size < 4)
            throw new DatFormatException($"a compressed entry of at least 4 bytes, found {e.Size}", Path, e.Id, e.Offset);
        Span<byte> len = stackalloc byte[4];
        ReadChainLeased(e.Offset, 4, len, e.Id);
        uint n = BinaryPrimitives.ReadUInt32LittleEndian(len);
        if (n > MaxUncompressedSize || n > (e.Size - 4L) * 1032 + 64)
            throw new DatFormatException($"a plausible uncompressed length for {e.Size} compressed bytes, found {n}", Path, e.Id, e.Offset + 4);
        return (int)n;
    }

    /// <summary>Whether the entry's stored bytes (compressed or not) sit in its first block, so they can be read in place.</summary>
    private bool StoredInOneBlock(in DatEntry e) =>
        e.Size <= Header.BlockPayload && e.Offset >= DatHeader.ByteSize && e.Offset + 4L + e.Size <= Length;

    /// <summary>
    /// The payload as a span into the map, without copying, when it is stored uncompressed in a single block.
    /// </summary>
    public bool TryGetContiguousPayload(in DatEntry e, out ReadOnlySpan<byte> payload)
    {
        using var map = Map();
        CheckStoredSize(e);
        if (!e.IsCompressed && StoredInOneBlock(e))
        {
            payload = new ReadOnlySpan<byte>(_base + e.Offset + 4, (int)e.Size);
            return true;
        }
        payload = default;
        return false;
    }

    /// <summary>Copies (and inflates) an entry's payload into <paramref name="destination"/>; returns its length.</summary>
    public int ReadPayload(in DatEntry e, Span<byte> destination)
    {
        using var map = Map();
        int length = PayloadLengthLeased(e);
        if (destination.Length < length)
            throw new ArgumentException($"destination holds {destination.Length} bytes; the payload of 0x{e.Id:X8} needs {length}", nameof(destination));
        CopyPayloadLeased(e, destination[..length]);
        return length;
    }

    /// <summary>Gathers or inflates the payload into <paramref name="destination"/>, exactly its length (lease held).</summary>
    private void CopyPayloadLeased(in DatEntry e, Span<byte> destination)
    {
        if (!e.IsCompressed)
        {
            ReadChainLeased(e.Offset, destination.Length, destination, e.Id);
            return;
        }
        if (StoredInOneBlock(e))
        {
            Inflate(new ReadOnlySpan<byte>(_base + e.Offset + 8, (int)e.Size - 4), destination, e);
            return;
        }
        byte[] stored = ArrayPool<byte>.Shared.Rent((int)e.Size);
        try
        {
            ReadChainLeased(e.Offset, (int)e.Size, stored, e.Id);
            Inflate(stored.AsSpan(4, (int)e.Size - 4), destination, e);
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(stored);
        }
    }

    /// <summary>
    /// Runs <paramref name="read"/> over the entry's payload without copying it to the managed heap: the mapped bytes
    /// when it is stored uncompressed in one block, else a pooled buffer the chain is gathered (or inflated) into. The
    /// span is valid only during the call (the map is held for its length, the buffer returned after it); what
    /// <paramref name="read"/> returns must not hold it. Allocates nothing but what <paramref name="read"/> does.
    /// </summary>
    public TResult ReadPayload<TState, TResult>(in DatEntry e, TState state, DatPayloadReader<TState, TResult> read)
    {
        ArgumentNullException.ThrowIfNull(read);
        using var map = Map();
        CheckStoredSize(e);
        if (!e.IsCompressed && StoredInOneBlock(e))
            return read(new ReadOnlySpan<byte>(_base + e.Offset + 4, (int)e.Size), state, e);
        int length = PayloadLengthLeased(e);
        byte[] rented = ArrayPool<byte>.Shared.Rent(length);
        try
        {
            CopyPayloadLeased(e, rented.AsSpan(0, length));
            return read(rented.AsSpan(0, length), state, e);
        }
        finally
        {
            ArrayPool<byte>.Shared.Return(rented);
        }
    }

    private void Inflate(ReadOnlySpan<byte> zlib, Span<byte> destination, in DatEntry e)
    {
        if (destination.IsEmpty) return;
        // A compressed entry of exactly 4 stored bytes holds its length and no stream: `fixed` gives a null pointer
        // for an empty span, which UnmanagedMemoryStream refuses with an untyped exception (found by the dat fuzzer).
        if (zlib.IsEmpty)
            throw new DatFormatException($"a zlib stream of {destination.Length} bytes after the length, found none", Path, e.Id, e.Offset);
        try
        {
            fixed (byte* src = zlib)
            {
                using var ms = new UnmanagedMemoryStream(src, zlib.Length);
                using var z = new ZLibStream(ms, CompressionMode.Decompress);
                int total = 0;
                while (total < destination.Length)
                {
                    int n = z.Read(destination[total..]);
                    if (n == 0) break;
                    total += n;
                }
                if (total != destination.Length)
                    throw new DatFormatException($"{destination.Length} bytes from the zlib stream, got {total}", Path, e.Id, e.Offset);
            }
        }
        catch (InvalidDataException ex)
        {
            throw new DatFormatException($"a valid zlib stream ({ex.Message})", Path, e.Id, e.Offset, inner: ex);
        }
    }

    /// <summary>The payload of an entry as a new array (inflated if compressed).</summary>
    public byte[] ReadBytes(in DatEntry e)
    {
        using var map = Map();
        var buffer = new byte[PayloadLengthLeased(e)];
        CopyPayloadLeased(e, buffer);
        return buffer;
    }

    public byte[] ReadBytes(uint id) => ReadBytes(GetEntry(id));

    /// <summary>Parses an entry as a typed record; format errors carry this file and the record's file offset.</summary>
    /// <exception cref="ArgumentException">
    /// The id names another kind of record in this dat (<c>ReadRecord&lt;Setup&gt;(0x01000001)</c>: a GfxObj, not a Setup),
    /// so its bytes would be read as the wrong layout.
    /// </exception>
    public T ReadRecord<T>(uint id)
        where T : IDatRecord<T>
    {
        var expected = RecordTypeOf<T>.Type;
        if (expected != DatRecordType.Unknown && DatRecordTypes.Classify(Kind, id) is var actual && actual != expected && actual != DatRecordType.Unknown)
            throw new ArgumentException($"{Path}: 0x{id:X8} is a {actual} record, not a {expected}", nameof(id));
        var e = GetEntry(id);
        return ParseRecord<T>(e);
    }

    /// <summary>The record type a typed reader reads, by its name (<see cref="DatRecordType.Unknown"/> for one the classifier has no range for).</summary>
    private static class RecordTypeOf<T>
    {
        public static readonly DatRecordType Type = Enum.TryParse<DatRecordType>(typeof(T).Name, out var type) ? type : DatRecordType.Unknown;
    }

    /// <summary>Parses an entry as a typed record, from the mapped bytes (or a pooled buffer: see <see cref="ReadPayload{TState, TResult}"/>).</summary>
    public T ParseRecord<T>(in DatEntry e)
        where T : IDatRecord<T> => ReadPayload(e, this, static (payload, dat, in entry) => dat.Parse<T>(payload, entry));

    private T Parse<T>(ReadOnlySpan<byte> payload, in DatEntry e)
        where T : IDatRecord<T>
    {
        try
        {
            return DatRecord.Parse<T>(payload, e.Id);
        }
        catch (DatFormatException ex)
        {
            throw InContext(ex, e);
        }
    }

    /// <summary>A record-level error with this file, the entry and the absolute file offset of the bad byte filled in.</summary>
    public DatFormatException InContext(DatFormatException ex, in DatEntry e) =>
        ex.WithContext(Path, e.Id, ex.PayloadOffset is long p && !e.IsCompressed ? PayloadToFileOffset(e, p) : e.Offset);

    /// <summary>Maps an offset inside an uncompressed payload to its absolute file offset by walking the chain.</summary>
    public long PayloadToFileOffset(in DatEntry e, long payloadOffset)
    {
        using var map = Map();
        int payload = Header.BlockPayload;
        long pos = e.Offset;
        for (long skip = payloadOffset; skip >= payload; skip -= payload)
        {
            if (pos < DatHeader.ByteSize || pos + 4 > Length) return e.Offset;
            pos = BinaryPrimitives.ReadUInt32LittleEndian(new ReadOnlySpan<byte>(_base + pos, 4));
            if (pos == 0) return e.Offset;
        }
        return pos + 4 + payloadOffset % payload;
    }

    /// <summary>
    /// Closes the file. Reads under way on other threads finish first (the view is unmapped when the last ends); every
    /// later call throws <see cref="ObjectDisposedException"/>.
    /// </summary>
    public void Dispose()
    {
        lock (_nodes)
        {
            if (_disposed) return;
            _disposed = true;
        }
        _view.SafeMemoryMappedViewHandle.ReleasePointer();
        _view.Dispose();
        _map.Dispose();
    }
}

/// <summary>
/// Reads an entry's payload, handed over as a span that is valid only during the call (<see cref="DatFile.ReadPayload{TState, TResult}"/>).
/// </summary>
public delegate TResult DatPayloadReader<in TState, out TResult>(ReadOnlySpan<byte> payload, TState state, in DatEntry entry);
