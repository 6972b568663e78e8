using System.Numerics;

namespace Lintel.Authoring.Import;

/// <summary>
/// Finds where a body can stand in a cell: on one of its walkable physics polygons (n.z ≥ retail's FloorZ), at a point
/// where the body's two spheres (r 0.48 at 0.475 m and 1.35 m, the retail human Setup's) clear every physics polygon around
/// and whose foot-sphere centre the cell claims alone. Candidates: each walkable polygon's centroid, then a 0.25 m
/// grid over it nearest the centroid first (largest polygon first), so the answer is deterministic.
/// </summary>
internal static class StandingSpots
{
    private const float Radius = Sample.SampleBody.SphereRadius;
    private const float FootSphere = Sample.SampleBody.FootCenter;
    private const float UpperSphere = Sample.SampleBody.HeadCenter;
    private const float FloorZ = 0.66417414f;
    private const float Grid = 0.25f;

    /// <summary>The foot point (the foot sphere resting on the floor), or null when the body fits nowhere.</summary>
    public static Vector3? Find(IReadOnlyList<Vector3[]> own, IReadOnlyList<Vector3[]> solids, Func<Vector3, bool> claimed)
    {
        var walkables = own.Select(p => (P: p, N: OpenAcImport.Normal(p)))
            .Where(w => w.N.Length() > 1e-9f && w.N.Z / w.N.Length() >= FloorZ)
            .OrderByDescending(w => w.N.Length()).ToList(); // |fan normal| = twice the area
        foreach (var (poly, rawNormal) in walkables)
        {
            var n = Vector3.Normalize(rawNormal);
            float d = -Vector3.Dot(n, poly[0]);
            var centre = OpenAcImport.Centroid(poly);
            foreach (var (x, y) in Candidates(poly, centre))
            {
                float surface = -(n.X * x + n.Y * y + d) / n.Z;
                var foot = new Vector3(x, y, surface + Sample.SampleBody.RestLift(n.Z));
                var low = foot + new Vector3(0, 0, FootSphere);
                var high = foot + new Vector3(0, 0, UpperSphere);
                if (!claimed(low)) continue;
                if (solids.All(s => Distance(low, s) >= Radius - 2e-3f && Distance(high, s) >= Radius - 2e-3f)) return foot;
            }
        }
        return null;
    }

    private static IEnumerable<(float X, float Y)> Candidates(Vector3[] poly, Vector3 centre)
    {
        yield return (centre.X, centre.Y);
        float x0 = poly.Min(v => v.X), x1 = poly.Max(v => v.X), y0 = poly.Min(v => v.Y), y1 = poly.Max(v => v.Y);
        var grid = new List<(float X, float Y)>();
        for (float x = x0 + Grid / 2; x < x1; x += Grid)
            for (float y = y0 + Grid / 2; y < y1; y += Grid)
                if (InsideXY(poly, x, y)) grid.Add((x, y));
        foreach (var g in grid.OrderBy(g => (g.X - centre.X) * (g.X - centre.X) + (g.Y - centre.Y) * (g.Y - centre.Y)).ThenBy(g => g.X).ThenBy(g => g.Y))
            yield return g;
    }

    private static bool InsideXY(Vector3[] poly, float x, float y)
    {
        bool inside = false;
        for (int i = 0, j = poly.Length - 1; i < poly.Length; j = i++)
            if ((poly[i].Y > y) != (poly[j].Y > y) && x < (poly[j].X - poly[i].X) * (y - poly[i].Y) / (poly[j].Y - poly[i].Y) + poly[i].X)
                inside = !inside;
        return inside;
    }

    /// <summary>Distance from a point to a planar polygon (its fan triangles).</summary>
    public static float Distance(Vector3 p, Vector3[] poly)
    {
        float best = float.MaxValue;
        for (int i = 1; i + 1 < poly.Length; i++)
            best = MathF.Min(best, Vector3.Distance(p, ClosestOnTriangle(p, poly[0], poly[i], poly[i + 1])));
        return best;
    }

    // Closest point of triangle abc to p (Voronoi regions of the vertices, edges and face).
    private static Vector3 ClosestOnTriangle(Vector3 p, Vector3 a, Vector3 b, Vector3 c)
    {
        Vector3 ab = b - a, ac = c - a, ap = p - a;
        float d1 = Vector3.Dot(ab, ap), d2 = Vector3.Dot(ac, ap);
        if (d1 <= 0 && d2 <= 0) return a;
        var bp = p - b;
        float d3 = Vector3.Dot(ab, bp), d4 = Vector3.Dot(ac, bp);
        if (d3 >= 0 && d4 <= d3) return b;
        float vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
        var cp = p - c;
        float d5 = Vector3.Dot(ab, cp), d6 = Vector3.Dot(ac, cp);
        if (d6 >= 0 && d5 <= d6) return c;
        float vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
        float va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / (d4 - d3 + (d5 - d6)));
        float denom = 1 / (va + vb + vc);
        return a + ab * (vb * denom) + ac * (vc * denom);
    }
}
