using Lintel.Dat.Records;
using WPlane = Lintel.World.Plane;

namespace Lintel.Authoring;

/// <summary>A portal polygon for a drawing BSP: the polygon and the index its <c>PORT</c> reference carries.</summary>
public sealed record BspPortal(BspPolygon Polygon, ushort PortalIndex);

/// <summary>
/// Builds a drawing BSP. Every node splits on the plane of one of its polygons, chosen to cut as few others as
/// possible (then to balance); the polygons lying in that plane stay on the node (tag letter I), the rest go to
/// the side they are on, and a polygon crossing the plane is referenced from both sides. A node whose plane holds
/// portal polygons becomes a <c>PORT</c> node carrying (polygon id, portal index) references, with both children
/// always present (an empty side is a <c>LEAF</c>). Portal polygons are only referenced as portals, never as
/// in-plane polygons, so a renderer drawing the node lists draws no portal as a wall.
/// </summary>
public static class DrawingBspBuilder
{
    /// <exception cref="ArgumentException">No polygons and no portals: retail never writes a drawing tree without a node.</exception>
    public static BspNode Build(IReadOnlyList<BspPolygon> polygons, IReadOnlyList<BspPortal> portals)
    {
        if (polygons.Count + portals.Count == 0) throw new ArgumentException("a drawing BSP needs at least one polygon", nameof(polygons));
        var items = polygons.Select(p => new Item(p, null)).Concat(portals.Select(p => new Item(p.Polygon, p.PortalIndex))).ToList();
        int leafIndex = 0;
        return Node(items, 1, ref leafIndex);
    }

    private sealed record Item(BspPolygon Polygon, ushort? PortalIndex);

    private static BspNode Leaf(ref int leafIndex) => new() { Tag = BspTag.LEAF, LeafIndex = leafIndex++ };

    private static BspNode Node(List<Item> items, int depth, ref int leafIndex)
    {
        if (items.Count == 0) return Leaf(ref leafIndex);
        if (depth >= BspNode.MaxDepth) throw new InvalidOperationException("drawing BSP deeper than the dat format allows");
        var plane = ChooseSplitter(items);
        var onPlane = new List<Item>();
        var front = new List<Item>();
        var back = new List<Item>();
        foreach (var item in items)
        {
            switch (BspMath.Classify(item.Polygon, plane))
            {
                case PlaneSide.Coplanar: onPlane.Add(item); break;
                case PlaneSide.Front: front.Add(item); break;
                case PlaneSide.Back: back.Add(item); break;
                default: front.Add(item); back.Add(item); break;
            }
        }

        var polys = onPlane.Where(i => i.PortalIndex == null).Select(i => i.Polygon.Id).Order().ToArray();
        var refs = onPlane.Where(i => i.PortalIndex != null).Select(i => new BspPortalRef(i.Polygon.Id, i.PortalIndex!.Value)).OrderBy(r => r.PortalIndex).ToArray();
        var node = new BspNode
        {
            SplittingPlane = BspMath.ToDat(plane),
            BoundingSphere = BspMath.BoundingSphere(items.Select(i => i.Polygon)),
            PolygonIds = polys,
            Portals = refs,
        };
        bool hasPos = front.Count > 0, hasNeg = back.Count > 0;
        if (refs.Length > 0)
        {
            node.Tag = BspTag.PORT;
            node.PositiveChild = Node(front, depth + 1, ref leafIndex);
            node.NegativeChild = Node(back, depth + 1, ref leafIndex);
            return node;
        }
        if (!hasPos && !hasNeg) hasPos = true; // every internal tag stores a child: an empty positive leaf
        node.Tag = (hasPos, hasNeg, polys.Length > 0) switch
        {
            (true, true, true) => BspTag.BPIN,
            (true, true, false) => BspTag.BPnN,
            (true, false, true) => BspTag.BPIn,
            (true, false, false) => BspTag.BPnn,
            (false, true, true) => BspTag.BpIN,
            _ => BspTag.BpnN,
        };
        if (hasPos) node.PositiveChild = Node(front, depth + 1, ref leafIndex);
        if (hasNeg) node.NegativeChild = Node(back, depth + 1, ref leafIndex);
        return node;
    }

    // Fewest polygons cut first, then the most even split; ties keep the earliest plane (deterministic).
    private static WPlane ChooseSplitter(List<Item> items)
    {
        WPlane best = items[0].Polygon.Plane;
        long bestCost = long.MaxValue;
        foreach (var plane in BspMath.DistinctPlanes(items.Select(i => i.Polygon)))
        {
            int front = 0, back = 0, cut = 0;
            foreach (var item in items)
            {
                switch (BspMath.Classify(item.Polygon, plane))
                {
                    case PlaneSide.Front: front++; break;
                    case PlaneSide.Back: back++; break;
                    case PlaneSide.Straddle: cut++; break;
                }
            }
            long cost = 1000L * cut + Math.Abs(front - back);
            if (cost < bestCost)
            {
                bestCost = cost;
                best = plane;
            }
        }
        return best;
    }

    /// <summary>Number of leaves in a tree (any kind).</summary>
    public static int CountLeaves(BspNode node) =>
        node.IsLeaf ? 1 : (node.PositiveChild is { } p ? CountLeaves(p) : 0) + (node.NegativeChild is { } n ? CountLeaves(n) : 0);

}
