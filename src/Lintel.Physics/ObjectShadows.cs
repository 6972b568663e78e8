using System.Collections;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// The moving objects each cell holds (retail <c>CObjCell::shadow_object_list</c>): after every move a body is
/// entered into the cells its spheres overlap (retail <c>add_shadows_to_cell</c> with the transition's cell
/// array), so other bodies' sweeps collide with it from any of them. One registry per simulated world, owned by
/// its caller; bodies sharing it see each other. Not thread-safe: run the bodies of one registry on one thread.
/// </summary>
/// <remarks>
/// Memory follows the number of shadow entries (one per body per cell it is in), not how they are spread over
/// cells: a cell's list is a chain of fixed-size chunks taken from the registry's own free list, and a cell keeps
/// no entry once empty. <c>n</c> entries never need more than <c>n</c> chunks nor more than <c>n</c> occupied
/// cells, so once the registry has room for the most entries it holds at once (<see cref="EnsureCapacity"/>, or
/// doubling as the total grows), moving bodies from cell to cell allocates nothing, however they crowd together.
/// </remarks>
public sealed class ObjectShadows : IShadowObjectSource
{
    private static readonly PhysicsBody[] None = [];
    private readonly Dictionary<CellId, ShadowList> _byCell = [];
    private ShadowList? _free; // spare chunks, linked through their Next
    private int _capacity, _entries;

    /// <summary>The bodies shadowed into a cell (empty if none), in the order they entered it; valid until the next move.</summary>
    public IReadOnlyList<PhysicsBody> In(CellId cell) => _byCell.TryGetValue(cell, out var list) ? list : None;

    /// <summary>Number of cells holding at least one body.</summary>
    public int OccupiedCells => _byCell.Count;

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
        if (entries <= _capacity) return;
        _byCell.EnsureCapacity(entries); // n entries occupy at most n cells
        for (; _capacity < entries; _capacity++) _free = new ShadowList { Next = _free }; // and at most n chunks (each holds at least one)
    }

    /// <summary>The bodies shadowed into <paramref name="cell"/> as drawable objects (their Setup, committed frame and cylinder).</summary>
    public void AddShadowObjects(CellId cell, List<CellObject> into)
    {
        ArgumentNullException.ThrowIfNull(into);
        if (!_byCell.TryGetValue(cell, out var list)) return;
        for (var chunk = list; chunk != null; chunk = chunk.Next)
            for (int i = 0; i < chunk.Filled; i++)
            {
                var body = chunk.Slots[i]!;
                var p = body.Position;
                into.Add(new CellObject(CellObjectKind.Body, body.Shape.SetupId, cell, p.Cell.Landblock, p.Frame, 1, body.Shape.Radius, body.Shape.Height, body));
            }
    }

    /// <summary>Every cell holding a body.</summary>
    public void AddOccupiedCells(List<CellId> into)
    {
        ArgumentNullException.ThrowIfNull(into);
        foreach (var id in _byCell.Keys) into.Add(id);
    }

    /// <summary>Appends <paramref name="body"/> to the cell's list (retail <c>add_shadow_object</c>).</summary>
    internal void Add(CellId cell, PhysicsBody body)
    {
        if (_entries == _capacity) EnsureCapacity(Math.Max(16, 2 * _capacity));
        _entries++;
        if (!_byCell.TryGetValue(cell, out var list))
        {
            list = Take();
            _byCell[cell] = list;
        }
        var tail = list;
        while (tail.Next != null) tail = tail.Next;
        if (tail.Filled == ShadowList.Width) tail = tail.Next = Take();
        tail.Slots[tail.Filled++] = body;
        list.Count++;
    }

    /// <summary>
    /// Takes the first <paramref name="body"/> out of the cell's list, the bodies after it moving up one (retail
    /// <c>remove_shadow_object</c>); a cell left empty gives its chunks back.
    /// </summary>
    internal void Remove(CellId cell, PhysicsBody body)
    {
        if (!_byCell.TryGetValue(cell, out var list) || !Find(list, body, out var chunk, out int at)) return;
        _entries--;
        list.Count--;
        chunk = ShiftUp(chunk, at);
        chunk.Slots[--chunk.Filled] = null;
        if (chunk.Filled > 0) return;
        if (ReferenceEquals(chunk, list))
        {
            _byCell.Remove(cell);
            Give(list);
            return;
        }
        var before = list;
        while (!ReferenceEquals(before.Next, chunk)) before = before.Next!;
        before.Next = null;
        Give(chunk);
    }

    /// <summary>
    /// <see cref="Remove"/> then <see cref="Add"/> for a cell the body stays in, done in place: the body moves to
    /// the end of the cell's list (appended if it was not in it).
    /// </summary>
    internal void MoveToEnd(CellId cell, PhysicsBody body)
    {
        if (!_byCell.TryGetValue(cell, out var list) || !Find(list, body, out var chunk, out int at))
        {
            Add(cell, body);
            return;
        }
        var last = ShiftUp(chunk, at);
        last.Slots[last.Filled - 1] = body;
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
        var chunk = _free!; // _entries <= _capacity: a free chunk is always there
        _free = chunk.Next;
        chunk.Next = null;
        return chunk;
    }

    private void Give(ShadowList chunk)
    {
        chunk.Count = 0;
        chunk.Next = _free;
        _free = chunk;
    }

    /// <summary>
    /// One chunk of a cell's shadow list; the first chunk is the list itself (<see cref="Count"/> is the whole
    /// chain's). Every chunk but the last is full, so body <c>i</c> is in chunk <c>i / Width</c>.
    /// </summary>
    private sealed class ShadowList : IReadOnlyList<PhysicsBody>
    {
        public const int Width = 4;
        public Four Slots;
        public int Filled;
        public int Count;
        public ShadowList? Next;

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
    private struct Four
    {
        private PhysicsBody? _first;
    }
}
