using System.Numerics;

namespace Lintel.Samples;

/// <summary>
/// The ground truth for stab lists: rays traced through cells made of real polygons in one shared space. A ray
/// travels inside a cell until it meets the nearest of the cell's polygons; a wall stops it, a portal hands it to the
/// neighbour (or, for an exit, to the outside). Walls occlude here, unlike in the solver, so what a ray reaches is
/// what some eye really sees.
/// </summary>
internal sealed class PolygonRays
{
    /// <summary>A polygon of a cell: its vertices and what lies behind it: a cell index, <see cref="Outside"/> or <see cref="Wall"/>.</summary>
    public sealed record Face(Vector3[] Vertices, int Behind);

    public const int Outside = -1;
    public const int Wall = -2;

    private readonly IReadOnlyList<IReadOnlyList<Face>> _cells;

    public PolygonRays(IReadOnlyList<IReadOnlyList<Face>> cells) => _cells = cells;

    /// <summary>Cells a ray from <paramref name="eye"/> in cell <paramref name="start"/> passes through (start excluded), and whether it left through an exit.</summary>
    public (List<int> Cells, bool Outside) Cast(int start, Vector3 eye, Vector3 dir)
    {
        var reached = new List<int>();
        bool outside = false;
        int cell = start;
        var p = eye;
        int from = -3;
        for (int hop = 0; hop < 512; hop++)
        {
            float best = float.PositiveInfinity;
            Face? hit = null;
            foreach (var f in _cells[cell])
            {
                if (!Intersect(f.Vertices, p, dir, out float t) || t < 1e-5f || t >= best) continue;
                best = t;
                hit = f;
            }
            if (hit == null) break;
            if (hit.Behind == Wall) break;
            if (hit.Behind == Outside)
            {
                outside = true;
                break;
            }
            from = cell;
            cell = hit.Behind;
            if (cell != start && !reached.Contains(cell)) reached.Add(cell);
            p += dir * best;
        }
        return (reached, outside);
    }

    /// <summary>Ray–polygon intersection (either side), through the polygon's fan triangles.</summary>
    public static bool Intersect(Vector3[] poly, Vector3 origin, Vector3 dir, out float t)
    {
        t = 0;
        for (int i = 1; i + 1 < poly.Length; i++)
            if (Triangle(poly[0], poly[i], poly[i + 1], origin, dir, out t)) return true;
        return false;
    }

    private static bool Triangle(Vector3 a, Vector3 b, Vector3 c, Vector3 o, Vector3 d, out float t)
    {
        t = 0;
        var e1 = b - a;
        var e2 = c - a;
        var pv = Vector3.Cross(d, e2);
        float det = Vector3.Dot(e1, pv);
        if (MathF.Abs(det) < 1e-12f) return false;
        float inv = 1 / det;
        var tv = o - a;
        float u = Vector3.Dot(tv, pv) * inv;
        if (u < 0 || u > 1) return false;
        var qv = Vector3.Cross(tv, e1);
        float v = Vector3.Dot(d, qv) * inv;
        if (v < 0 || u + v > 1) return false;
        t = Vector3.Dot(e2, qv) * inv;
        return true;
    }

    /// <summary>A uniformly random point of a convex polygon (random barycentric point of a random fan triangle, weighted by area).</summary>
    public static Vector3 PointOn(Vector3[] poly, Random rng)
    {
        float total = 0;
        Span<float> areas = stackalloc float[poly.Length];
        for (int i = 1; i + 1 < poly.Length; i++) total += areas[i] = Vector3.Cross(poly[i] - poly[0], poly[i + 1] - poly[0]).Length();
        float pick = rng.NextSingle() * total;
        int k = 1;
        for (; k + 2 < poly.Length && pick > areas[k]; k++) pick -= areas[k];
        float r1 = rng.NextSingle(), r2 = rng.NextSingle();
        if (r1 + r2 > 1)
        {
            r1 = 1 - r1;
            r2 = 1 - r2;
        }
        return poly[0] + (poly[k] - poly[0]) * r1 + (poly[k + 1] - poly[0]) * r2;
    }
}
