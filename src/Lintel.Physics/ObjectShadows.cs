using System.Collections;
using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// The moving objects each cell holds (retail <c>CObjCell::shadow_object_list</c>): after every move a body is
/// entered into the cells its spheres overlap (retail <c>add_shadows_to_cell</c> with the transition's cell
/// array), so other bodies' sweeps collide with it from any of them. One registry per simulated world, owned by
/// its caller; bodies sharing it see each other.
/// </summary>
/// <remarks>
/// <para>
/// Memory follows the number of shadow entries (one per body per cell it is in), not how they are spread over
/// cells: a cell's list is a chain of fixed-size chunks taken from the registry's own free list, and a cell keeps
/// no entry once empty. <c>n</c> entries never need more than <c>n</c> chunks nor more than <c>n</c> occupied
/// cells, so once the registry has room for the most entries it holds at once (<see cref="EnsureCapacity"/>, or
/// doubling as the total grows), moving bodies from cell to cell allocates nothing, however they crowd together.
/// </para>
/// <para>
/// Threads: reading (<see cref="In"/>, <see cref="AddShadowObjects"/>, <see cref="AddOccupiedCells"/>,
/// <see cref="OccupiedCells"/>, a body's sweep) and writing (a body's commit, placement or
/// <see cref="PhysicsBody.RemoveShadows"/>, <see cref="EnsureCapacity"/>) never overlap, and a registry written
/// from one thread at a time needs nothing more: run its bodies on one thread. The one exception is a
/// <see cref="BodyCrowd"/>, whose workers re-register shadows at once (between its internal
/// <c>BeginConcurrentWrites</c> and <c>EndConcurrentWrites</c>, with no reader running): then any number of threads
/// may write as long as no two write the same land cell's list at once (the crowd's phases see to it: a land cell is
/// written by the bodies of one landblock in a phase). Finding a cell is lock-free; linking a new cell in, taking or
/// giving chunks, and every write to an EnvCell (which bodies of two landblocks may both reach) hold a lock; a cell
/// emptied meanwhile stays linked until the end. A single-threaded writer takes no lock.
/// </para>
/// </remarks>
public sealed class ObjectShadows : IShadowObjectSource
{
    private const uint HashFactor = 0x9E3779B1u; // Fibonacci hashing of the cell id
    private const int MinBuckets = 16;
    private static readonly PhysicsBody[] None = [];
    private readonly object _sync = new(); // held by concurrent writers for what they share (see the remarks)
    private ShadowList?[] _buckets = new ShadowList?[MinBuckets]; // each occupied cell's list, by hash of its id, chained through Chain
    private int _shift = 32 - BitOperations.Log2(MinBuckets);
    // Every occupied cell's list at a position that a cell taking over an emptied one's reuses, last emptied first:
    // AddOccupiedCells gives them in that order, as the registry's dictionary did before.
    private ShadowList?[] _slots = [];
    private int[] _freeSlots = [];
    private int _slotCount, _freeSlotCount;
    private ShadowList? _free; // spare chunks, linked through their Next
    private ShadowList? _vacated; // concurrent writes: cells emptied, still linked, chained through NextVacated
    private int _capacity; // chunks made
    private bool _concurrent;

    /// <summary>The bodies shadowed into a cell (empty if none), in the order they entered it; valid until the next move.</summary>
    public IReadOnlyList<PhysicsBody> In(CellId cell) => Find(cell) is { Count: > 0 } list ? list : None;

    /// <summary>
    /// <see cref="In"/> for the sweep: the same bodies in the same order, without an interface call for each (the
    /// list is either the shared empty array or a cell's chunks, so a call through the interface was never devirtualised).
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    internal BodiesInCell BodiesIn(CellId cell) => new(Find(cell));

    /// <summary>
    /// The bodies of one cell's shadow list (see <see cref="BodiesIn"/>); valid until the next move. It remembers the
    /// chunk it last read, so walking the list from its end (as retail does) walks from the first chunk once per chunk
    /// (the chunks link forwards only), not once per body as the list's indexer did: a quarter of the hops in a crowded cell.
    /// </summary>
    internal struct BodiesInCell
    {
        private readonly ShadowList? _list;
        private ShadowList? _chunk;
        private int _chunkIndex;

        internal BodiesInCell(ShadowList? list)
        {
            _list = list;
            _chunk = list;
            _chunkIndex = 0;
        }

        public readonly int Count => _list?.Count ?? 0;

        /// <summary>Body <paramref name="index"/> of the list (0 ≤ index &lt; <see cref="Count"/>).</summary>
        public PhysicsBody this[int index]
        {
            [MethodImpl(SweepCompilation.HotInline)]
            get
            {
                if ((uint)index >= (uint)Count) ThrowIndex(index);
                int chunkIndex = index / ShadowList.Width;
                if (chunkIndex != _chunkIndex)
                {
                    var chunk = _list!;
                    for (int c = 0; c < chunkIndex; c++) chunk = chunk.Next!;
                    _chunk = chunk;
                    _chunkIndex = chunkIndex;
                }
                return _chunk!.Slots[index % ShadowList.Width]!;
            }
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        private readonly void ThrowIndex(int index) => throw new ArgumentOutOfRangeException(nameof(index), index, $"the cell holds {Count} bodies");
    }

    /// <summary>Number of cells holding at least one body.</summary>
    public int OccupiedCells => _slotCount - _freeSlotCount;

    /// <summary>
    /// Makes room for <paramref name="entries"/> shadow entries at once (a body in three cells is three entries),
    /// so that moving bodies allocates nothing while the total stays within it. Without it the room doubles as the
    /// total reaches new highs.
    /// </summary>
    /// <remarks>A body in the open is in at most four cells (the land cells round a corner).</remarks>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="entries"/> is negative.</exception>
    public void EnsureCapacity(int entries)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(entries);
        if (entries > _capacity) Grow(entries);
    }

    /// <summary>The bodies shadowed into <paramref name="cell"/> as drawable objects (their Setup, committed frame and cylinder).</summary>
    public void AddShadowObjects(CellId cell, List<CellObject> into)
    {
        ArgumentNullException.ThrowIfNull(into);
        for (var chunk = Find(cell); chunk != null; chunk = chunk.Next)
            for (int i = 0; i < chunk.Filled; i++)
            {
                var body = chunk.Slots[i]!;
                var p = body.Position;
                into.Add(new CellObject(CellObjectKind.Body, body.Shape.SetupId, cell, p.Cell.Landblock, p.Frame, 1, body.Shape.Radius, body.Shape.Height, body));
            }
    }

    /// <summary>Every cell holding a body, in the order they were occupied (a newly occupied cell takes the place of the one emptied last).</summary>
    public void AddOccupiedCells(List<CellId> into)
    {
        ArgumentNullException.ThrowIfNull(into);
        for (int i = 0; i < _slotCount; i++)
            if (_slots[i] is { } list) into.Add(list.Cell);
    }

    /// <summary>A crowd's workers are about to write at once (see the class remarks); called with no other call running.</summary>
    internal void BeginConcurrentWrites() => _concurrent = true;

    /// <summary>The concurrent writes are over: the cells they emptied are let go. Called with no other call running.</summary>
    internal void EndConcurrentWrites()
    {
        _concurrent = false;
        for (var list = _vacated; list != null;)
        {
            var next = list.NextVacated;
            list.NextVacated = null;
            list.Vacated = false;
            if (list.Count == 0) Unlink(list);
            list = next;
        }
        _vacated = null;
        if (_buckets.Length < BucketsFor(_capacity)) Rehash(_capacity);
    }

    /// <summary>Appends <paramref name="body"/> to the cell's list (retail <c>add_shadow_object</c>).</summary>
    /// <exception cref="InvalidOperationException">Bodies of two crowd landblocks entered the cell in one phase.</exception>
    internal void Add(CellId cell, PhysicsBody body)
    {
        if (!_concurrent || cell.IsLandCell) AddTo(cell, body);
        else lock (_sync) AddTo(cell, body);
    }

    /// <summary>
    /// Takes the first <paramref name="body"/> out of the cell's list, the bodies after it moving up one (retail
    /// <c>remove_shadow_object</c>); a cell left empty gives its chunks back.
    /// </summary>
    internal void Remove(CellId cell, PhysicsBody body)
    {
        if (!_concurrent || cell.IsLandCell) RemoveFrom(cell, body);
        else lock (_sync) RemoveFrom(cell, body);
    }

    /// <summary>
    /// <see cref="Remove"/> then <see cref="Add"/> for a cell the body stays in, done in place: the body moves to
    /// the end of the cell's list (appended if it was not in it).
    /// </summary>
    /// <exception cref="InvalidOperationException">Bodies of two crowd landblocks entered the cell in one phase.</exception>
    internal void MoveToEnd(CellId cell, PhysicsBody body)
    {
        if (!_concurrent || cell.IsLandCell) MoveToEndIn(cell, body);
        else lock (_sync) MoveToEndIn(cell, body);
    }

    /// <summary>
    /// Enters <paramref name="body"/> into the cell's list after every body whose <see cref="PhysicsBody.ShadowOrder"/>
    /// is not greater than its own, before the rest (a body restored from a snapshot: <see cref="PhysicsBody.Restore"/>).
    /// A crowd's lists are in that order already, so the list comes out as it was where the snapshot was taken.
    /// Not during a crowd's concurrent writes.
    /// </summary>
    internal void InsertInOrder(CellId cell, PhysicsBody body)
    {
        AddTo(cell, body);
        var list = Find(cell)!;
        // Bubble it back from the end past the later bodies (lists are short: the bodies in one cell).
        int at = list.Count - 1;
        while (at > 0)
        {
            ref var before = ref SlotAt(list, at - 1);
            if (before!.ShadowOrder <= body.ShadowOrder) break;
            SlotAt(list, at) = before;
            before = body;
            at--;
        }
    }

    private static ref PhysicsBody? SlotAt(ShadowList list, int index)
    {
        var chunk = list;
        for (; index >= ShadowList.Width; index -= ShadowList.Width) chunk = chunk.Next!;
        return ref chunk.Slots[index];
    }

    private void AddTo(CellId cell, PhysicsBody body)
    {
        var list = Find(cell) ?? LinkIn(cell);
        Stamp(list, body);
        var tail = list;
        while (tail.Next != null) tail = tail.Next;
        if (tail.Filled == ShadowList.Width)
        {
            Lock();
            tail = tail.Next = Take();
            Unlock();
        }
        tail.Slots[tail.Filled++] = body;
        list.Count++;
    }

    private void RemoveFrom(CellId cell, PhysicsBody body)
    {
        if (Find(cell) is not { } list || !Find(list, body, out var chunk, out int at)) return;
        list.Count--;
        chunk = ShiftUp(chunk, at);
        chunk.Slots[--chunk.Filled] = null;
        if (chunk.Filled > 0) return;
        Lock();
        if (!ReferenceEquals(chunk, list))
        {
            var before = list;
            while (!ReferenceEquals(before.Next, chunk)) before = before.Next!;
            before.Next = null;
            Give(chunk);
        }
        else if (!_concurrent) Unlink(list);
        else if (!list.Vacated)
        {
            // Left linked: another writer's lock-free search may be passing through it.
            list.Vacated = true;
            list.NextVacated = _vacated;
            _vacated = list;
        }
        Unlock();
    }

    private void MoveToEndIn(CellId cell, PhysicsBody body)
    {
        if (Find(cell) is not { } list || !Find(list, body, out var chunk, out int at))
        {
            AddTo(cell, body);
            return;
        }
        Stamp(list, body);
        var last = ShiftUp(chunk, at);
        last.Slots[last.Filled - 1] = body;
    }

    /// <summary>
    /// Marks the cell as entered by the body's crowd landblock in its phase. Bodies of two landblocks entering one
    /// cell in the same phase would leave its order to which thread came first, so the crowd fails the tick instead
    /// (only an EnvCell can be reached from two landblocks stepped together; its writes hold the lock).
    /// </summary>
    private static void Stamp(ShadowList list, PhysicsBody body)
    {
        var slot = body.Crowd;
        if (!slot.InCrowd) return;
        if (list.WriterPhase == slot.Phase && list.WriterBucket != slot.Bucket)
            throw new InvalidOperationException($"bodies of landblocks 0x{list.WriterBucket:X4} and 0x{slot.Bucket:X4} entered cell {list.Cell} in the same crowd phase");
        list.WriterPhase = slot.Phase;
        list.WriterBucket = slot.Bucket;
    }

    private int Bucket(CellId cell) => (int)((cell.Value * HashFactor) >> _shift);

    /// <summary>The cell's list (empty only while concurrent writes leave an emptied cell linked), or null.</summary>
    private ShadowList? Find(CellId cell)
    {
        for (var list = Volatile.Read(ref _buckets[Bucket(cell)]); list != null; list = list.Chain)
            if (list.Cell == cell) return list;
        return null;
    }

    /// <summary>Gives a newly occupied cell a list: linked at the head of its bucket's chain, published last.</summary>
    private ShadowList LinkIn(CellId cell)
    {
        Lock();
        try
        {
            if (_concurrent && Find(cell) is { } linked) return linked; // another writer's, meanwhile (an EnvCell: both hold the lock)
            var list = Take();
            list.Cell = cell;
            list.Slot = _freeSlotCount > 0 ? _freeSlots[--_freeSlotCount] : _slotCount++;
            _slots[list.Slot] = list;
            ref var head = ref _buckets[Bucket(cell)];
            list.Chain = head;
            Volatile.Write(ref head, list);
            return list;
        }
        finally
        {
            Unlock();
        }
    }

    /// <summary>Takes an emptied cell's list out of its chain and gives it back (no concurrent writer running).</summary>
    private void Unlink(ShadowList list)
    {
        ref var link = ref _buckets[Bucket(list.Cell)];
        while (!ReferenceEquals(link, list)) link = ref link!.Chain;
        link = list.Chain;
        _slots[list.Slot] = null;
        _freeSlots[_freeSlotCount++] = list.Slot;
        Give(list);
    }

    /// <summary>Room for <paramref name="entries"/>: chunks and slots now; the buckets when no concurrent writer may be searching them.</summary>
    private void Grow(int entries)
    {
        for (; _capacity < entries; _capacity++) _free = new ShadowList { Next = _free }; // n entries need at most n chunks
        if (_slots.Length < _capacity) // and occupy at most n cells
        {
            Array.Resize(ref _slots, _capacity);
            Array.Resize(ref _freeSlots, _capacity);
        }
        if (!_concurrent && _buckets.Length < BucketsFor(_capacity)) Rehash(_capacity);
    }

    /// <summary>
    /// Buckets for room of <paramref name="entries"/>: one per <see cref="EntriesPerBucket"/> entries. The chains stay
    /// short (a crowd's bodies are 1.1 cells each against the 8 entries it reserves a body, so under one cell a bucket;
    /// at worst, every entry alone in its cell, 8), and the table stays small enough to be cached: sized one bucket an
    /// entry it was 4 MB for 60,000 bodies, beyond the L2 (no change in the tick could be measured on the loaded VM).
    /// </summary>
    private static int BucketsFor(int entries) => (int)BitOperations.RoundUpToPowerOf2((uint)Math.Max(MinBuckets, entries / EntriesPerBucket));

    private const int EntriesPerBucket = 8;

    private void Rehash(int entries)
    {
        int size = BucketsFor(entries);
        _buckets = new ShadowList?[size];
        _shift = 32 - BitOperations.Log2((uint)size);
        for (int i = 0; i < _slotCount; i++)
        {
            if (_slots[i] is not { } list) continue;
            ref var head = ref _buckets[Bucket(list.Cell)];
            list.Chain = head;
            head = list;
        }
    }

    private void Lock()
    {
        if (_concurrent) Monitor.Enter(_sync);
    }

    private void Unlock()
    {
        if (_concurrent) Monitor.Exit(_sync);
    }

    /// <summary>Where the first <paramref name="body"/> is in a cell's chain.</summary>
    private static bool Find(ShadowList list, PhysicsBody body, out ShadowList chunk, out int at)
    {
        chunk = list;
        at = 0;
        while (!ReferenceEquals(chunk.Slots[at], body))
        {
            if (++at < chunk.Filled) continue;
            if (chunk.Next == null) return false;
            chunk = chunk.Next;
            at = 0;
        }
        return true;
    }

    /// <summary>Moves every body after slot <paramref name="at"/> of <paramref name="chunk"/> up one; returns the chain's last chunk, whose last slot is then free to write.</summary>
    private static ShadowList ShiftUp(ShadowList chunk, int at)
    {
        while (true)
        {
            for (int i = at + 1; i < chunk.Filled; i++) chunk.Slots[i - 1] = chunk.Slots[i];
            var next = chunk.Next;
            if (next == null) return chunk;
            chunk.Slots[ShadowList.Width - 1] = next.Slots[0];
            chunk = next;
            at = 0;
        }
    }

    private ShadowList Take()
    {
        if (_free == null) Grow(Math.Max(16, 2 * _capacity));
        var chunk = _free!;
        _free = chunk.Next;
        chunk.Next = null;
        return chunk;
    }

    private void Give(ShadowList chunk)
    {
        chunk.Count = 0;
        chunk.Cell = default;
        chunk.Chain = null;
        chunk.WriterPhase = 0;
        chunk.Next = _free;
        _free = chunk;
    }

    /// <summary>
    /// One chunk of a cell's shadow list; the first chunk is the list itself (<see cref="Count"/> is the whole
    /// chain's, and it carries the cell's place in the registry). Every chunk but the last is full, so body <c>i</c>
    /// is in chunk <c>i / Width</c>.
    /// </summary>
    internal sealed class ShadowList : IReadOnlyList<PhysicsBody>
    {
        public const int Width = 4;
        public Four Slots;
        public int Filled;
        public int Count;
        public ShadowList? Next;
        // The first chunk's: the cell, the next list in its bucket, its slot, the crowd phase and landblock that last
        // entered a body into it, and whether concurrent writes emptied it.
        public CellId Cell;
        public ShadowList? Chain;
        public int Slot;
        public int WriterPhase;
        public ushort WriterBucket;
        public bool Vacated;
        public ShadowList? NextVacated;

        int IReadOnlyCollection<PhysicsBody>.Count => Count;

        public PhysicsBody this[int index]
        {
            get
            {
                if ((uint)index >= (uint)Count) throw new ArgumentOutOfRangeException(nameof(index), index, $"the cell holds {Count} bodies");
                var chunk = this;
                for (; index >= Width; index -= Width) chunk = chunk.Next!;
                return chunk.Slots[index]!;
            }
        }

        public IEnumerator<PhysicsBody> GetEnumerator()
        {
            for (var chunk = this; chunk != null; chunk = chunk.Next)
                for (int i = 0; i < chunk.Filled; i++) yield return chunk.Slots[i]!;
        }

        IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();
    }

    [InlineArray(ShadowList.Width)]
    internal struct Four
    {
        private PhysicsBody? _first;
    }
}
