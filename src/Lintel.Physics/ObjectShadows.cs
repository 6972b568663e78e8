using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// The moving objects each cell holds (retail <c>CObjCell::shadow_object_list</c>): after every move a body is
/// entered into the cells its spheres overlap (retail <c>add_shadows_to_cell</c> with the transition's cell
/// array), so other bodies' sweeps collide with it from any of them. One registry per simulated world, owned by
/// its caller; bodies sharing it see each other. Not thread-safe: run the bodies of one registry on one thread.
/// </summary>
public sealed class ObjectShadows
{
    private readonly Dictionary<CellId, List<PhysicsBody>> _byCell = [];

    /// <summary>The bodies shadowed into a cell (empty if none); valid until the next move.</summary>
    public IReadOnlyList<PhysicsBody> In(CellId cell) => _byCell.TryGetValue(cell, out var list) ? list : [];

    /// <summary>Number of cells holding at least one body.</summary>
    public int OccupiedCells
    {
        get
        {
            int n = 0;
            foreach (var list in _byCell.Values)
                if (list.Count > 0) n++;
            return n;
        }
    }

    internal void Add(CellId cell, PhysicsBody body)
    {
        if (!_byCell.TryGetValue(cell, out var list)) _byCell[cell] = list = [];
        list.Add(body);
    }

    internal void Remove(CellId cell, PhysicsBody body)
    {
        if (_byCell.TryGetValue(cell, out var list)) list.Remove(body);
    }
}
