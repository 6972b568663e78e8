using System.Runtime.CompilerServices;
namespace Lintel.World.Cells;

/// <summary>
/// Retail <c>CObjCell</c>: a cell of the one cell graph shared by physics and rendering — an outdoor
/// <see cref="LandCell"/> or an interior <see cref="EnvCell"/>. Compare cells by <see cref="Id"/>: a landblock
/// that is unloaded and loaded again yields new cell objects with the same ids.
/// </summary>
public abstract class ObjCell
{
    protected ObjCell(CellId id, AFrame frame, IReadOnlyList<CellId> stabList, bool seenOutside)
    {
        Id = id;
        Frame = frame;
        ArgumentNullException.ThrowIfNull(stabList);
        _stabIds = AsArray(stabList);
        if (_stabIds.Length > LinearStabs)
        {
            _stabSorted = new uint[_stabIds.Length];
            for (int i = 0; i < _stabIds.Length; i++) _stabSorted[i] = _stabIds[i].Value;
            Array.Sort(_stabSorted);
        }
        SeenOutside = seenOutside;
    }

    public CellId Id { get; }

    /// <summary>
    /// The list as an array: the same array when it is one, else a copy (an empty array for none). A cell keeps what the
    /// sweep reads as arrays and reads them as such: the sweep's methods are compiled without dynamic PGO
    /// (SweepCompilation), so a call through <see cref="IReadOnlyList{T}"/> there is never devirtualised.
    /// </summary>
    private protected static T[] AsArray<T>(IReadOnlyList<T>? list) => list switch { null => [], T[] array => array, _ => [.. list] };

    /// <summary>Cell-to-landblock frame (retail <c>pos</c>).</summary>
    public AFrame Frame { get; }

    /// <summary>The static visibility set (retail <c>stab_list</c>), widened to full ids (a copy when it was not given as an array).</summary>
    public IReadOnlyList<CellId> StabList => _stabIds;

    private readonly CellId[] _stabIds;

    // A long stab list (a dungeon room that sees hundreds of cells) is also kept sorted and searched by halving: PView
    // asks once per portal it follows, and a linear walk made that the grid view's largest cost. A short one is walked.
    private const int LinearStabs = 16;
    private readonly uint[]? _stabSorted;

    /// <summary>How many copies of the stab list the cell holds (the sorted one too, when long): for the landblock's memory estimate.</summary>
    internal int StabCopies => _stabSorted is null ? 1 : 2;

    /// <summary>Retail <c>seen_outside</c>: this cell can see the outdoors. Always true for land cells.</summary>
    public bool SeenOutside { get; }

    /// <summary>Retail <c>point_in_cell</c> for a point in this cell's landblock-local coordinates.</summary>
    public abstract bool PointInCell(System.Numerics.Vector3 landblockPoint);

    /// <summary>Retail <c>sphere_intersects_cell</c> for a sphere in landblock-local coordinates.</summary>
    public abstract BoundingType SphereIntersectsCell(Sphere landblockSphere);

    /// <summary>True when <paramref name="id"/> is in this cell's stab list.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool StabListContains(CellId id)
    {
        // Over the array, not the interface: the sweep's and PView's methods are compiled without dynamic PGO
        // (SweepCompilation), which alone would turn two interface calls per entry into direct ones; PView's grid
        // view ran 5x slower through the interface.
        if (_stabSorted != null) return _stabSorted.AsSpan().BinarySearch(id.Value) >= 0;
        foreach (var stab in _stabIds)
            if (stab == id) return true;
        return false;
    }

    public override string ToString() => $"{GetType().Name} {Id}";
}
