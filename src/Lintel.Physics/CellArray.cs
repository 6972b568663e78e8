using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// Retail <c>CELLARRAY</c>: the cells a sweep collides against, rebuilt by every <c>find_cell_list</c> (retail
/// resets it each time; ACE's never-emptied map is a known deviation). Reuses its storage: no allocation once warm.
/// </summary>
internal sealed class CellArray
{
    // One entry per cell: the cell, and the sphere centres in its own frame once a build has computed them. A cell's
    // centres are needed by the portal test that adds it, by its own exit-portal tests and by the pick; computing them
    // once is the same arithmetic as computing them three times. A struct array also spares each store the check an
    // ObjCell[] needs (its runtime type could be EnvCell[]); the array is written on every find_cell_list.
    private Entry[] _cells = new Entry[16];
    private int _count;

    // What the array was last built from (see RememberBuild): find_cell_list is a function of these alone.
    private bool _built;
    private CellId _builtCell;
    private Vector3 _builtOrigin;
    private int _builtSpheres;
    private Sphere _builtSphere0, _builtSphere1;
    private bool _builtDoNotLoad;
    private bool _builtPicked;

    /// <summary>Retail <c>added_outside</c>: the outdoor neighbourhood has been added.</summary>
    public bool AddedOutside;

    /// <summary>Retail <c>do_not_load_cells</c>: prune to the stab list for interior positions. On for sweeps.</summary>
    public bool DoNotLoadCells = true;

    public int Count => _count;

    /// <exception cref="ArgumentOutOfRangeException"><paramref name="index"/> is not below <see cref="Count"/> (the slots past it are empty).</exception>
    public ObjCell this[int index]
    {
        [MethodImpl(SweepCompilation.HotInline)]
        get
        {
            if ((uint)index >= (uint)_count) ThrowIndex(index); // the message is built out of line, so the getter inlines
            return _cells[index].Cell;
        }
    }

    [MethodImpl(MethodImplOptions.NoInlining)]
    private void ThrowIndex(int index) => throw new ArgumentOutOfRangeException(nameof(index), index, $"the array holds {_count} cells");

    /// <summary>The containing cell the last build picked (when it picked).</summary>
    public ObjCell? BuiltContaining { get; private set; }

    /// <summary>Whether the last build's seed or portals reached an interior cell (retail sets <c>hits_interior_cell</c>), the pick aside.</summary>
    public bool BuiltHitsInterior { get; private set; }

    [MethodImpl(SweepCompilation.HotInline)]
    public void Clear()
    {
        // No stale references to unloaded cells. The few entries by hand: Array.Clear is a call and a generic clear for
        // every sweep's two or three builds; AddNew writes a whole entry, so the cell is all that needs letting go.
        for (int i = 0; i < _count; i++) _cells[i].Cell = null!;
        _count = 0;
        AddedOutside = false;
        _built = false;
    }

    /// <summary>Retail <c>add_cell</c>: duplicates (by id) are ignored. Returns the cell's index.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public int Add(ObjCell cell)
    {
        int found = IndexOf(cell.Id);
        if (found < 0) return AddNew(cell);
        _built = false;
        return found;
    }

    /// <summary>
    /// <see cref="Add"/> of a cell with id <paramref name="id"/> when the array already holds one: true, having done
    /// what <see cref="Add"/> does for a duplicate; false, changing nothing, when it does not hold one (then
    /// <see cref="AddNew"/> adds the cell without searching again).
    /// </summary>
    public bool AddExisting(CellId id)
    {
        if (IndexOf(id) < 0) return false;
        _built = false;
        return true;
    }

    /// <summary><see cref="Add"/> of a cell whose id the array does not hold (the caller has just asked <see cref="AddExisting"/>).</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public int AddNew(ObjCell cell)
    {
        _built = false;
        if (_count == _cells.Length) Grow();
        _cells[_count] = new Entry { Cell = cell };
        return _count++;
    }

    public bool Contains(CellId id) => IndexOf(id) >= 0;

    [MethodImpl(SweepCompilation.HotInline)]
    public int IndexOf(CellId id)
    {
        for (int i = 0; i < _count; i++)
            if (_cells[i].Cell.Id == id) return i;
        return -1;
    }

    public void RemoveAt(int index)
    {
        _built = false;
        _count--;
        Array.Copy(_cells, index + 1, _cells, index, _count - index);
        _cells[_count] = default;
    }

    /// <summary>Sphere <paramref name="sphere"/>'s centre in cell <paramref name="index"/>'s frame, if this build has computed it.</summary>
    public bool TryGetLocalCenter(int index, int sphere, out Vector3 local)
    {
        ref readonly var e = ref _cells[index];
        local = sphere == 0 ? e.Local0 : e.Local1;
        return (e.HasLocal & (1 << sphere)) != 0;
    }

    public void SetLocalCenter(int index, int sphere, Vector3 local)
    {
        ref var e = ref _cells[index];
        if (sphere == 0) e.Local0 = local;
        else e.Local1 = local;
        e.HasLocal |= (byte)(1 << sphere);
    }

    private void Grow()
    {
        Array.Resize(ref _cells, _cells.Length * 2);
    }

    /// <summary>
    /// Lintel: records that <c>find_cell_list</c> has just built the array from these inputs, with this result.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public void RememberBuild(Position pos, int numSphere, ReadOnlySpan<Sphere> spheres, bool picked, ObjCell? containing, bool hitsInterior)
    {
        _built = true;
        _builtCell = pos.Cell;
        _builtOrigin = pos.Frame.Origin;
        _builtSpheres = numSphere;
        _builtSphere0 = numSphere > 0 ? spheres[0] : default;
        _builtSphere1 = numSphere > 1 ? spheres[1] : default;
        _builtDoNotLoad = DoNotLoadCells;
        _builtPicked = picked;
        BuiltContaining = containing;
        BuiltHitsInterior = hitsInterior;
    }

    /// <summary>
    /// Lintel: whether the array already holds what <c>find_cell_list</c> would build from these inputs — the same
    /// candidate cell, origin and spheres (and a pick, when one is wanted). The sweep asks for the same spot twice in a
    /// row on every grounded sub-step: the keep-grounded step down's placement check re-tests the spot the step down
    /// has just settled on. Retail keeps a <c>cell_array_valid</c> flag in the sphere path; matching the inputs makes
    /// the reuse exact whatever path led here (the landblocks are immutable, so the same inputs give the same cells).
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool IsBuiltFor(Position pos, int numSphere, ReadOnlySpan<Sphere> spheres, bool pick)
    {
        if (!_built || (pick && !_builtPicked) || _builtCell != pos.Cell || _builtSpheres != numSphere || _builtDoNotLoad != DoNotLoadCells) return false;
        if (_builtOrigin != pos.Frame.Origin) return false;
        if (numSphere > 0 && !Same(_builtSphere0, spheres[0])) return false;
        return numSphere <= 1 || Same(_builtSphere1, spheres[1]);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private static bool Same(Sphere a, Sphere b) => a.Center == b.Center && a.Radius == b.Radius;

    private struct Entry
    {
        public ObjCell Cell;
        public Vector3 Local0, Local1; // sphere 0's and 1's centres in the cell's frame (bit s of HasLocal: sphere s's is set)
        public byte HasLocal;
    }
}
