using System.Numerics;
using Lintel.World.Terrain;

namespace Lintel.World.Cells;

/// <summary>
/// Retail <c>CLandCell</c> (a <c>CSortCell</c>): one 24 m square of terrain as two triangles, and the building
/// standing on it, if any (retail attaches a building to the land cell containing its origin).
/// </summary>
public sealed class LandCell : ObjCell
{
    private static readonly IReadOnlyList<CellId> NoStabs = [];

    public LandCell(CellId id, TerrainTriangle first, TerrainTriangle second, Building? building, IReadOnlyList<StaticPart>? staticParts = null,
        IReadOnlyList<StaticShape>? staticShapes = null, LandCellWater water = default)
        : base(id, new AFrame(new Vector3(id.LandCellX * LandDefs.CellLength + 12, id.LandCellY * LandDefs.CellLength + 12, 0), Quaternion.Identity), NoStabs, seenOutside: true)
    {
        First = first;
        Second = second;
        Building = building;
        Water = water;
        // Arrays whatever the caller passed (see AsArray): the sweep reads these on every sub-step.
        StaticPartArray = AsArray(staticParts);
        StaticShapeArray = AsArray(staticShapes);
    }

    /// <summary>
    /// The colliding parts of the landblock's static objects that reach over this cell (the retail shadow of a
    /// static object in every cell it overlaps): frames in the landblock's frame.
    /// </summary>
    public IReadOnlyList<StaticPart> StaticParts => StaticPartArray;

    /// <summary><see cref="StaticParts"/> as its array, for the sweep.</summary>
    internal readonly StaticPart[] StaticPartArray;

    /// <summary>
    /// The collision shapes (CylSpheres, else Spheres) of the landblock's static objects without a physics BSP
    /// whose bounding sphere reaches over this cell: frames in the landblock's frame.
    /// </summary>
    public IReadOnlyList<StaticShape> StaticShapes => StaticShapeArray;

    /// <summary><see cref="StaticShapes"/> as its array, for the sweep.</summary>
    internal readonly StaticShape[] StaticShapeArray;

    public TerrainTriangle First { get; }

    /// <summary>The cell's water (from its corners' terrain types): how deep a body sinks, and whether the block is flooded.</summary>
    public LandCellWater Water { get; }
    public TerrainTriangle Second { get; }

    /// <summary>
    /// The triangle whose terrain lies under a landblock-local point of the cell: <see cref="First"/> when it holds the
    /// point in XY (boundary inclusive), else <see cref="Second"/>.
    /// </summary>
    public TerrainTriangle TriangleAt(float x, float y) => First.PointInPoly2D(x, y) ? First : Second;

    /// <summary>The building on this cell (its shell and its portals into the interior), if any.</summary>
    public Building? Building { get; }

    /// <summary>Retail land-cell <c>point_in_cell</c>: either triangle contains the point in XY (boundary inclusive).</summary>
    public override bool PointInCell(Vector3 landblockPoint)
    {
        float x0 = LandCellX0, y0 = LandCellY0;
        // The two triangles tile the square exactly, so "either triangle contains p" is the closed square.
        return landblockPoint.X >= x0 && landblockPoint.X <= x0 + LandDefs.CellLength
            && landblockPoint.Y >= y0 && landblockPoint.Y <= y0 + LandDefs.CellLength;
    }

    /// <summary>A land cell is an open column: a sphere overlaps it if its XY disk overlaps the square.</summary>
    public override BoundingType SphereIntersectsCell(Sphere landblockSphere)
    {
        var c = landblockSphere.Center;
        float r = landblockSphere.Radius;
        float x0 = LandCellX0, y0 = LandCellY0, x1 = x0 + LandDefs.CellLength, y1 = y0 + LandDefs.CellLength;
        if (c.X + r < x0 || c.X - r > x1 || c.Y + r < y0 || c.Y - r > y1) return BoundingType.Outside;
        return c.X - r >= x0 && c.X + r <= x1 && c.Y - r >= y0 && c.Y + r <= y1 ? BoundingType.EntirelyInside : BoundingType.PartiallyInside;
    }

    private float LandCellX0 => Id.LandCellX * LandDefs.CellLength;
    private float LandCellY0 => Id.LandCellY * LandDefs.CellLength;
}
