using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// Retail <c>CELLARRAY</c>: the cells a sweep collides against, rebuilt by every <c>find_cell_list</c> (retail
/// resets it each time; ACE's never-emptied map is a known deviation). Reuses its storage: no allocation once warm.
/// </summary>
internal sealed class CellArray
{
    private readonly List<ObjCell> _cells = new(16);

    /// <summary>Retail <c>added_outside</c>: the outdoor neighbourhood has been added.</summary>
    public bool AddedOutside;

    /// <summary>Retail <c>do_not_load_cells</c>: prune to the stab list for interior positions. On for sweeps.</summary>
    public bool DoNotLoadCells = true;

    public int Count => _cells.Count;

    public ObjCell this[int index] => _cells[index];

    public void Clear()
    {
        _cells.Clear();
        AddedOutside = false;
    }

    /// <summary>Retail <c>add_cell</c>: duplicates (by id) are ignored.</summary>
    public void Add(ObjCell cell)
    {
        for (int i = 0; i < _cells.Count; i++)
            if (_cells[i].Id == cell.Id) return;
        _cells.Add(cell);
    }

    public bool Contains(CellId id)
    {
        for (int i = 0; i < _cells.Count; i++)
            if (_cells[i].Id == id) return true;
        return false;
    }

    public void RemoveAt(int index) => _cells.RemoveAt(index);
}
