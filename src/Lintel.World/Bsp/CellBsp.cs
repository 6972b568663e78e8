using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.World.Bsp;

/// <summary>
/// Runtime cell BSP (CellStruct.CellBSP): containment only. Read as a chain of half-spaces — only positive
/// children are followed; a missing positive child or a leaf means inside. Flattened into arrays so a query
/// allocates nothing.
/// </summary>
public sealed class CellBsp
{
    /// <summary>Builds the runtime tree from a parsed cell-kind BSP.</summary>
    public static CellBsp FromDat(BspNode root) => throw new NotImplementedException();

    /// <summary>Retail <c>BSPTREE::point_inside_cell_bsp</c>: Front or Close continue positive; Behind is outside.</summary>
    public bool PointInCell(Vector3 local) => throw new NotImplementedException();

    /// <summary>Retail <c>BSPNODE::sphere_intersects_cell_bsp</c> with margin r + 0.01.</summary>
    public BoundingType SphereIntersectsCell(Vector3 center, float radius) => throw new NotImplementedException();

    /// <summary>False as soon as some node has every corner Behind.</summary>
    public bool BoxIntersectsCell(ReadOnlySpan<Vector3> corners) => throw new NotImplementedException();
}
