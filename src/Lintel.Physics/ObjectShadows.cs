using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// The moving objects each cell holds (retail <c>CObjCell::shadow_object_list</c>): after every move a body is
/// entered into the cells its spheres overlap (retail <c>add_shadows_to_cell</c> with the transition's cell
/// array), so other bodies' sweeps collide with it from any of them. One registry per simulated world, owned by
/// its caller; bodies sharing it see each other. Not thread-safe: run the bodies of one registry on one thread.
/// </summary>
public sealed class ObjectShadows : IShadowObjectSource
{
    private static readonly PhysicsBody[] None = [];
    private readonly Dictionary<CellId, List<PhysicsBody>> _byCell = [];
    private readonly Stack<List<PhysicsBody>> _spare = new(); // emptied lists, reused so moving allocates nothing

    /// <summary>The bodies shadowed into a cell (empty if none); valid until the next move.</summary>
    public IReadOnlyList<PhysicsBody> In(CellId cell) => _byCell.TryGetValue(cell, out var list) ? list : None;

    /// <summary>Number of cells holding at least one body.</summary>
    public int OccupiedCells => _byCell.Count;

    /// <summary>The bodies shadowed into <paramref name="cell"/> as drawable objects (their Setup, committed frame and cylinder).</summary>
    public void AddShadowObjects(CellId cell, List<CellObject> into)
    {
        ArgumentNullException.ThrowIfNull(into);
        if (!_byCell.TryGetValue(cell, out var list)) return;
        foreach (var body in list)
        {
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

    internal void Add(CellId cell, PhysicsBody body)
    {
        if (!_byCell.TryGetValue(cell, out var list))
        {
            list = _spare.Count > 0 ? _spare.Pop() : [];
            _byCell[cell] = list;
        }
        list.Add(body);
    }

    internal void Remove(CellId cell, PhysicsBody body)
    {
        if (!_byCell.TryGetValue(cell, out var list) || !list.Remove(body) || list.Count > 0) return;
        _byCell.Remove(cell); // a cell keeps no entry once empty: memory follows the bodies, not the cells ever visited
        _spare.Push(list);
    }
}
