using System.Numerics;
using Lintel.Dat.Records;
using WPlane = Lintel.World.Plane;

namespace Lintel.Authoring;

/// <summary>Tuning of <see cref="PhysicsBspBuilder"/>.</summary>
/// <param name="MaxLeafPolygons">A node with at most this many polygons becomes a leaf.</param>
/// <param name="MaxDepth">No deeper splits than this (the dat reader accepts 256).</param>
public sealed record PhysicsBspOptions(int MaxLeafPolygons = 8, int MaxDepth = 32);

/// <summary>
/// Builds a physics BSP. Splitting planes are the polygons' own planes, plus (because a convex room's polygons
/// all lie in front of each other's planes, so no polygon plane can divide them) the three axis planes through
/// the middle of the node's bounding box; the plane that best shrinks the larger side wins, and a node stops
/// being split when it is small or no plane makes progress. Polygons are pushed into every side they reach:
/// a straddling polygon is referenced from both sides, a polygon in the plane goes to the side its face points to
/// (a sphere touching it straddles the plane, so retail's descent visits both sides). Every node and leaf carries
/// a sphere containing all polygons below it; child tags follow from which sides are non-empty (an accepted split
/// always leaves both non-empty).
/// </summary>
/// <remarks>
/// The root is always an internal node with both children, as in every retail tree (retail's <c>BSPNODE</c> and
/// the readers ported from it descend into both children without a null check, and wrap the root as a node). A set
/// too small to split becomes retail's convex chain: one <c>BPnN</c> node per bounding plane, oriented so the
/// polygons lie behind it, whose positive child is an empty leaf (the outside) and whose negative child is the next
/// node, ending in the leaf that holds every polygon. That leaf is solid when the polygons face out of it (a convex
/// GfxObj: retail keeps a solid object's polygons in solid leaves) and not solid when they face into it (a room);
/// every other leaf has Solid = 0, as the zero-thickness walls of cells and shells need.
/// </remarks>
public static class PhysicsBspBuilder
{
    public static BspNode Build(IReadOnlyList<BspPolygon> polygons, PhysicsBspOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(polygons);
        if (polygons.Count == 0) throw new ArgumentException("a physics BSP needs at least one polygon", nameof(polygons));
        options ??= new PhysicsBspOptions();
        var set = polygons.ToList();
        int leafIndex = 0;
        var root = Node(set, 1, options, ref leafIndex);
        return root.IsLeaf ? Chain(set, options.MaxDepth) : root;
    }

    /// <summary>
    /// The root of a set no plane divides usefully: a chain of the planes every polygon lies behind (or on), each
    /// with an empty leaf in front, ending in the leaf holding all polygons (retail's shape for a convex room or
    /// object), at most <paramref name="maxPlanes"/> deep. A set with no such plane gets one split on its first
    /// polygon's plane, each side a leaf.
    /// </summary>
    private static BspNode Chain(List<BspPolygon> set, int maxPlanes)
    {
        var planes = new List<WPlane>();
        bool facesOut = true;
        foreach (var plane in BspMath.DistinctPlanes(set))
        {
            bool front = false, back = false;
            foreach (var p in set)
            {
                var side = BspMath.Classify(p, plane);
                front |= side is PlaneSide.Front or PlaneSide.Straddle;
                back |= side is PlaneSide.Back or PlaneSide.Straddle;
            }
            if (front && back) continue;
            if (planes.Count == maxPlanes) break; // fewer planes only cull less
            if (front) planes.Add(new WPlane(-plane.Normal, -plane.D)); // a room's wall: the others lie in front of it
            else planes.Add(plane);
            facesOut &= !front;
        }
        // Solid only for the closed surface of a convex object: outward faces, each on a chain plane.
        bool solid = facesOut && planes.Count >= 4 && set.All(p => planes.Any(q => BspMath.Classify(p, q) == PlaneSide.Coplanar));
        var sphere = BspMath.BoundingSphere(set);
        var ids = set.Select(p => p.Id).Order().ToArray();
        int leafIndex = 0;
        if (planes.Count == 0)
        {
            var plane = set[0].Plane;
            var (front, back) = Partition(set, plane);
            var pos = Leaf(front, ref leafIndex, solid: false);
            return new BspNode { Tag = BspTag.BPnN, SplittingPlane = BspMath.ToDat(plane), PositiveChild = pos, NegativeChild = Leaf(back, ref leafIndex, solid: false), BoundingSphere = sphere };
        }
        // Built root first so that leaf indices run in pre-order (positive first), as everywhere else.
        var outside = new BspNode[planes.Count];
        for (int i = 0; i < planes.Count; i++) outside[i] = Leaf([], ref leafIndex, solid: false);
        BspNode node = new() { Tag = BspTag.LEAF, LeafIndex = leafIndex, Solid = solid ? 1 : 0, BoundingSphere = sphere, PolygonIds = ids };
        for (int i = planes.Count - 1; i >= 0; i--)
            node = new BspNode { Tag = BspTag.BPnN, SplittingPlane = BspMath.ToDat(planes[i]), PositiveChild = outside[i], NegativeChild = node, BoundingSphere = sphere };
        return node;
    }

    private static BspNode Leaf(List<BspPolygon> set, ref int leafIndex, bool solid) => new()
    {
        Tag = BspTag.LEAF,
        LeafIndex = leafIndex++,
        Solid = solid ? 1 : 0,
        BoundingSphere = BspMath.BoundingSphere(set),
        PolygonIds = [.. set.Select(p => p.Id).Order()],
    };

    private static BspNode Node(List<BspPolygon> set, int depth, PhysicsBspOptions options, ref int leafIndex)
    {
        var sphere = BspMath.BoundingSphere(set);
        var split = set.Count > options.MaxLeafPolygons && depth < options.MaxDepth ? ChooseSplit(set) : null;
        if (split is not { } s) return Leaf(set, ref leafIndex, solid: false);
        var pos = Node(s.Front, depth + 1, options, ref leafIndex);
        var neg = Node(s.Back, depth + 1, options, ref leafIndex);
        return new BspNode
        {
            Tag = BspTag.BPnN,
            SplittingPlane = BspMath.ToDat(s.Plane),
            PositiveChild = pos,
            NegativeChild = neg,
            BoundingSphere = sphere,
        };
    }

    private static (WPlane Plane, List<BspPolygon> Front, List<BspPolygon> Back)? ChooseSplit(List<BspPolygon> set)
    {
        (WPlane, List<BspPolygon>, List<BspPolygon>)? best = null;
        int bestCost = int.MaxValue;
        foreach (var plane in Candidates(set))
        {
            var (front, back) = Partition(set, plane);
            int larger = Math.Max(front.Count, back.Count);
            if (larger >= set.Count || front.Count == 0 || back.Count == 0) continue;
            int cost = 2 * larger + (front.Count + back.Count - set.Count);
            if (cost < bestCost)
            {
                bestCost = cost;
                best = (plane, front, back);
            }
        }
        return best;
    }

    private static IEnumerable<WPlane> Candidates(List<BspPolygon> set)
    {
        foreach (var p in BspMath.DistinctPlanes(set)) yield return p;
        var min = new Vector3(float.MaxValue);
        var max = new Vector3(float.MinValue);
        foreach (var v in set.SelectMany(p => p.Vertices))
        {
            min = Vector3.Min(min, v);
            max = Vector3.Max(max, v);
        }
        var mid = (min + max) * 0.5f;
        yield return new WPlane(Vector3.UnitX, -mid.X);
        yield return new WPlane(Vector3.UnitY, -mid.Y);
        yield return new WPlane(Vector3.UnitZ, -mid.Z);
    }

    private static (List<BspPolygon> Front, List<BspPolygon> Back) Partition(List<BspPolygon> set, WPlane plane)
    {
        var front = new List<BspPolygon>();
        var back = new List<BspPolygon>();
        foreach (var p in set)
        {
            switch (BspMath.Classify(p, plane))
            {
                case PlaneSide.Front: front.Add(p); break;
                case PlaneSide.Back: back.Add(p); break;
                case PlaneSide.Straddle: front.Add(p); back.Add(p); break;
                default: (Vector3.Dot(p.Plane.Normal, plane.Normal) >= 0 ? front : back).Add(p); break;
            }
        }
        return (front, back);
    }
}
