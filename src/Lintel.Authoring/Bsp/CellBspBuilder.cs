using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Builds a CellStruct's cell BSP. Retail reads it as a chain of half-spaces (<c>BSPNODE::point_inside_cell_bsp</c>
/// follows only positive children; a leaf or a missing positive child means inside), so what a cell tree can say
/// is always a convex region: a chain of <c>BPnn</c> nodes, one per bounding plane with its normal pointing into
/// the cell, ending in a <c>LEAF</c> (index 0). The root is always an internal node, as in retail.
/// </summary>
/// <remarks>
/// For any closed cell, convex or not, <see cref="Build"/> chains the facet planes of the cell's convex hull: the
/// smallest convex region that still holds every point of the cell, so no point inside a cell is ever outside it.
/// For a convex cell that is exactly the cell. For a concave one the hull also claims the concavities; a
/// concavity that another cell fills is claimed by both (retail's pick then takes the first in the cell array),
/// which <see cref="ConcavityOverlaps"/> lets an author detect.
/// </remarks>
public static class CellBspBuilder
{
    /// <summary>Distance (m) within which a vertex counts as on a plane when testing convexity and hull facets.</summary>
    public const double PlaneTolerance = 1e-4;

    public static BspNode Chain(IReadOnlyList<DatPlane> inwardPlanes)
    {
        if (inwardPlanes.Count == 0) throw new ArgumentException("a cell tree needs at least one plane (retail's root is an internal node)", nameof(inwardPlanes));
        BspNode node = new() { Tag = BspTag.LEAF, LeafIndex = 0 };
        for (int i = inwardPlanes.Count - 1; i >= 0; i--)
            node = new BspNode { Tag = BspTag.BPnn, SplittingPlane = inwardPlanes[i], PositiveChild = node };
        return node;
    }

    /// <summary>
    /// The cell tree of a closed cell given its boundary polygons (walls, floors, ceilings and portals, cell-local):
    /// the chain of its convex hull's facet planes, normals inward. Throws <see cref="ArgumentException"/> when the
    /// vertices do not span a volume.
    /// </summary>
    public static BspNode Build(IEnumerable<IReadOnlyList<Vector3>> boundary) => Chain(HullPlanes(boundary));

    /// <summary>True when every boundary vertex lies on or in front of every boundary polygon's plane, oriented inward.</summary>
    public static bool IsConvex(IEnumerable<IReadOnlyList<Vector3>> boundary)
    {
        var polygons = boundary.ToList();
        var points = UniquePoints(polygons);
        var centroid = Centroid(points);
        foreach (var p in polygons)
        {
            if (!TryPlane(p, out var n, out var d)) continue;
            if (!Supporting(points, n, d, centroid, out _, out _)) return false;
        }
        return true;
    }

    /// <summary>
    /// The inward facet planes of the convex hull of the boundary's vertices: the polygons' own planes when the cell is
    /// convex (first-seen order), else every supporting plane through three vertices (deduplicated, in a fixed order).
    /// </summary>
    public static List<DatPlane> HullPlanes(IEnumerable<IReadOnlyList<Vector3>> boundary)
    {
        var polygons = boundary.ToList();
        var points = UniquePoints(polygons);
        if (points.Count < 4) throw new ArgumentException($"a cell needs at least 4 distinct vertices to enclose a volume; it has {points.Count}");
        var centroid = Centroid(points);
        var planes = new List<(Vector3d N, double D)>();
        bool convex = true;
        foreach (var p in polygons)
        {
            if (!TryPlane(p, out var n, out var d)) continue;
            if (!Supporting(points, n, d, centroid, out var inN, out var inD))
            {
                convex = false;
                break;
            }
            AddDistinct(planes, inN, inD);
        }
        if (!convex)
        {
            planes.Clear();
            for (int i = 0; i < points.Count; i++)
                for (int j = i + 1; j < points.Count; j++)
                    for (int k = j + 1; k < points.Count; k++)
                    {
                        var n = Vector3d.Cross(points[j] - points[i], points[k] - points[i]);
                        double len = n.Length;
                        if (len < 1e-9) continue;
                        n /= len;
                        double d = -Vector3d.Dot(n, points[i]);
                        if (Supporting(points, n, d, centroid, out var inN, out var inD)) AddDistinct(planes, inN, inD);
                    }
        }
        if (planes.Count < 4) throw new ArgumentException($"the cell's {points.Count} vertices do not span a volume (flat or degenerate)");
        return [.. planes.Select(p => new DatPlane(new Vector3((float)p.N.X, (float)p.N.Y, (float)p.N.Z), (float)p.D))];
    }

    /// <summary>
    /// Points of <paramref name="probes"/> that the hull chain of <paramref name="boundary"/> claims although they are
    /// not inside the actual (possibly concave) cell, judged by <paramref name="insideCell"/>: where a concave cell's
    /// tree over-claims. Empty for a convex cell.
    /// </summary>
    public static IEnumerable<Vector3> ConcavityOverlaps(IEnumerable<IReadOnlyList<Vector3>> boundary, IEnumerable<Vector3> probes, Func<Vector3, bool> insideCell)
    {
        var planes = HullPlanes(boundary);
        foreach (var p in probes)
        {
            bool inHull = planes.All(q => Vector3.Dot(q.Normal, p) + q.D >= -Lintel.World.Geometry.Epsilon);
            if (inHull && !insideCell(p)) yield return p;
        }
    }

    private static void AddDistinct(List<(Vector3d N, double D)> planes, Vector3d n, double d)
    {
        foreach (var (pn, pd) in planes)
            if (Vector3d.Dot(pn, n) > 1 - 1e-9 && Math.Abs(pd - d) < PlaneTolerance) return;
        planes.Add((n, d));
    }

    // A plane (through a polygon or three vertices) supports the point set when every point lies on one side; the
    // inward orientation puts the centroid (strictly inside a hull with volume) in front.
    private static bool Supporting(List<Vector3d> points, Vector3d n, double d, Vector3d centroid, out Vector3d inN, out double inD)
    {
        if (Vector3d.Dot(n, centroid) + d < 0)
        {
            n = -n;
            d = -d;
        }
        inN = n;
        inD = d;
        foreach (var p in points)
            if (Vector3d.Dot(n, p) + d < -PlaneTolerance) return false;
        return true;
    }

    private static bool TryPlane(IReadOnlyList<Vector3> polygon, out Vector3d n, out double d)
    {
        n = default;
        for (int i = 1; i + 1 < polygon.Count; i++)
            n += Vector3d.Cross(Vector3d.From(polygon[i]) - Vector3d.From(polygon[0]), Vector3d.From(polygon[i + 1]) - Vector3d.From(polygon[0]));
        double len = n.Length;
        d = 0;
        if (len < 1e-12) return false;
        n /= len;
        d = -Vector3d.Dot(n, Vector3d.From(polygon[0]));
        return true;
    }

    private static List<Vector3d> UniquePoints(List<IReadOnlyList<Vector3>> polygons)
    {
        var seen = new HashSet<Vector3>();
        var points = new List<Vector3d>();
        foreach (var p in polygons)
            foreach (var v in p)
            {
                if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z)) throw new ArgumentException($"vertex {v} is not finite");
                if (seen.Add(v)) points.Add(Vector3d.From(v));
            }
        return points;
    }

    private static Vector3d Centroid(List<Vector3d> points)
    {
        var c = default(Vector3d);
        foreach (var p in points) c += p;
        return points.Count == 0 ? c : c / points.Count;
    }

    /// <summary>A double-precision vector for the hull's predicates.</summary>
    private readonly record struct Vector3d(double X, double Y, double Z)
    {
        public static Vector3d From(Vector3 v) => new(v.X, v.Y, v.Z);
        public double Length => Math.Sqrt(X * X + Y * Y + Z * Z);
        public static Vector3d operator +(Vector3d a, Vector3d b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
        public static Vector3d operator -(Vector3d a, Vector3d b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
        public static Vector3d operator -(Vector3d a) => new(-a.X, -a.Y, -a.Z);
        public static Vector3d operator /(Vector3d a, double s) => new(a.X / s, a.Y / s, a.Z / s);
        public static double Dot(Vector3d a, Vector3d b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;
        public static Vector3d Cross(Vector3d a, Vector3d b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
    }
}
