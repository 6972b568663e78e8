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
/// (a sphere touching it straddles the plane, so retail's descent visits both sides). Leaves are never solid
/// (zero-thickness walls). Every node and leaf carries a sphere containing all polygons below it; child tags
/// follow from which sides are non-empty (an accepted split always leaves both non-empty).
/// </summary>
public static class PhysicsBspBuilder
{
    public static BspNode Build(IReadOnlyList<BspPolygon> polygons, PhysicsBspOptions? options = null)
    {
        options ??= new PhysicsBspOptions();
        int leafIndex = 0;
        return Node([.. polygons], 1, options, ref leafIndex);
    }

    private static BspNode Node(List<BspPolygon> set, int depth, PhysicsBspOptions options, ref int leafIndex)
    {
        var sphere = BspMath.BoundingSphere(set);
        var split = set.Count > options.MaxLeafPolygons && depth < options.MaxDepth ? ChooseSplit(set) : null;
        if (split is not { } s)
        {
            return new BspNode
            {
                Tag = BspTag.LEAF,
                LeafIndex = leafIndex++,
                Solid = 0,
                BoundingSphere = sphere,
                PolygonIds = [.. set.Select(p => p.Id).Order()],
            };
        }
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
