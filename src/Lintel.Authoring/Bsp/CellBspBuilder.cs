using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Builds a CellStruct's cell BSP. Retail reads it as a chain of half-spaces (only positive children are
/// followed; a leaf or a missing positive child means inside), so a convex cell is a chain of <c>BPnn</c> nodes,
/// one per bounding plane with its normal pointing into the cell, ending in a <c>LEAF</c> (index 0).
/// </summary>
public static class CellBspBuilder
{
    public static BspNode Chain(IReadOnlyList<DatPlane> inwardPlanes)
    {
        BspNode node = new() { Tag = BspTag.LEAF, LeafIndex = 0 };
        for (int i = inwardPlanes.Count - 1; i >= 0; i--)
            node = new BspNode { Tag = BspTag.BPnn, SplittingPlane = inwardPlanes[i], PositiveChild = node };
        return node;
    }
}
