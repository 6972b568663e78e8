using System.Numerics;

namespace Lintel.Authoring;

/// <summary>A double-precision 3-vector: visibility clipping is done in doubles so near-degenerate separating planes stay sound.</summary>
internal readonly record struct D3(double X, double Y, double Z)
{
    public static D3 From(Vector3 v) => new(v.X, v.Y, v.Z);

    public static D3 operator +(D3 a, D3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static D3 operator -(D3 a, D3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static D3 operator *(D3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);
    public static D3 operator -(D3 a) => new(-a.X, -a.Y, -a.Z);

    public static double Dot(D3 a, D3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    public static D3 Cross(D3 a, D3 b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    public double Length => Math.Sqrt(Dot(this, this));
}

/// <summary>A plane n·p + d = 0 in doubles; "front" is the side the normal points to.</summary>
internal readonly record struct DPlane(D3 Normal, double D)
{
    public double Distance(D3 p) => Normal.X * p.X + Normal.Y * p.Y + Normal.Z * p.Z + D;

    public DPlane Flip() => new(-Normal, -D);

    public static DPlane FromPointNormal(D3 point, D3 normal)
    {
        var n = normal * (1 / normal.Length);
        return new DPlane(n, -D3.Dot(n, point));
    }
}

/// <summary>Convex polygon clipping for the visibility flow.</summary>
internal static class Winding
{
    /// <summary>
    /// A portal polygon as the flow uses it: its convex hull in its own plane (a non-convex portal is bounded by its
    /// hull, which only adds lines of sight), wound counter-clockwise around the polygon's retail normal, and that
    /// plane. Throws <see cref="ArgumentException"/> for fewer than 3 vertices, non-finite ones or no area.
    /// </summary>
    public static (D3[] Polygon, DPlane Forward) ConvexPortal(IReadOnlyList<System.Numerics.Vector3> vertices, string what)
    {
        if (vertices == null || vertices.Count < 3) throw new ArgumentException($"{what}: a portal polygon needs at least 3 vertices");
        var pts = new D3[vertices.Count];
        for (int i = 0; i < pts.Length; i++)
        {
            var v = vertices[i];
            if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z)) throw new ArgumentException($"{what}: vertex {v} is not finite");
            pts[i] = D3.From(v);
        }
        var n = new D3(0, 0, 0);
        for (int i = 1; i + 1 < pts.Length; i++) n += D3.Cross(pts[i] - pts[0], pts[i + 1] - pts[0]);
        double len = n.Length;
        if (len < 1e-9) throw new ArgumentException($"{what}: the portal polygon has no area");
        n *= 1 / len;
        // A basis of the plane: u along the largest edge-free axis, v = n × u.
        var axis = Math.Abs(n.X) < 0.9 ? new D3(1, 0, 0) : new D3(0, 1, 0);
        var u = D3.Cross(axis, n);
        u *= 1 / u.Length;
        var w = D3.Cross(n, u);
        var flat = pts.Select((p, i) => (X: D3.Dot(p, u), Y: D3.Dot(p, w), I: i)).OrderBy(q => q.X).ThenBy(q => q.Y).ToList();
        static double Turn((double X, double Y, int I) o, (double X, double Y, int I) a, (double X, double Y, int I) b) => (a.X - o.X) * (b.Y - o.Y) - (a.Y - o.Y) * (b.X - o.X);
        var hull = new List<(double X, double Y, int I)>();
        for (int pass = 0; pass < 2; pass++)
        {
            int start = hull.Count;
            foreach (var q in pass == 0 ? flat : Enumerable.Reverse(flat))
            {
                while (hull.Count >= start + 2 && Turn(hull[^2], hull[^1], q) <= 1e-12) hull.RemoveAt(hull.Count - 1);
                hull.Add(q);
            }
            hull.RemoveAt(hull.Count - 1);
        }
        if (hull.Count < 3) throw new ArgumentException($"{what}: the portal polygon has no area");
        // Monotone chain gives the hull counter-clockwise in (u, w), i.e. around n = u × w.
        var polygon = hull.Select(q => pts[q.I]).ToArray();
        double d = 0;
        foreach (var p in pts) d += D3.Dot(n, p);
        return (polygon, new DPlane(n, -d / pts.Length));
    }

    /// <summary>
    /// The part of a convex polygon on the front of a plane, keeping points up to <paramref name="slack"/> behind it
    /// (conservative). Empty when nothing lies more than <paramref name="slack"/> in front: a polygon lying in the
    /// plane can only be reached by lines in the plane, which the zero-thickness walls around it block anyway.
    /// </summary>
    public static D3[] ClipFront(D3[] poly, DPlane plane, double slack)
    {
        if (poly.Length == 0) return poly;
        Span<double> dist = poly.Length <= 64 ? stackalloc double[poly.Length] : new double[poly.Length];
        double max = double.NegativeInfinity, min = double.PositiveInfinity;
        for (int i = 0; i < poly.Length; i++)
        {
            dist[i] = plane.Distance(poly[i]) + slack;
            max = Math.Max(max, dist[i]);
            min = Math.Min(min, dist[i]);
        }
        if (max <= 2 * slack) return [];
        if (min >= 0) return poly;
        var result = new List<D3>(poly.Length + 2);
        for (int i = 0; i < poly.Length; i++)
        {
            int j = (i + 1) % poly.Length;
            if (dist[i] >= 0) Append(result, poly[i]);
            if ((dist[i] >= 0) != (dist[j] >= 0))
            {
                double t = dist[i] / (dist[i] - dist[j]);
                Append(result, poly[i] + (poly[j] - poly[i]) * t);
            }
        }
        if (result.Count > 1 && Near(result[0], result[^1])) result.RemoveAt(result.Count - 1);
        return result.Count >= 3 ? [.. result] : [];
    }

    // Clipping with slack leaves near-duplicate corners; dropping them keeps polygons (and separator counts) small.
    private static void Append(List<D3> list, D3 p)
    {
        if (list.Count == 0 || !Near(list[^1], p)) list.Add(p);
    }

    private static bool Near(D3 a, D3 b) => (a - b).Length < 1e-7;

    /// <summary>
    /// Planes through a vertex of one polygon and an edge of the other that have <paramref name="from"/> entirely on
    /// their back and <paramref name="to"/> entirely on their front (Teller's anti-penumbra bounds). A line through
    /// both polygons, followed past <paramref name="to"/>, stays in front of every one of them.
    /// </summary>
    public static List<DPlane> Separators(D3[] from, D3[] to, double tolerance)
    {
        var planes = new List<DPlane>();
        AddSeparators(from, to, from, to, tolerance, planes);
        AddSeparators(to, from, from, to, tolerance, planes);
        return planes;
    }

    private static void AddSeparators(D3[] vertexSource, D3[] edgeSource, D3[] from, D3[] to, double tolerance, List<DPlane> planes)
    {
        foreach (var a in vertexSource)
        {
            for (int j = 0; j < edgeSource.Length; j++)
            {
                D3 b0 = edgeSource[j], b1 = edgeSource[(j + 1) % edgeSource.Length];
                double ex = b1.X - b0.X, ey = b1.Y - b0.Y, ez = b1.Z - b0.Z;
                double ax = a.X - b0.X, ay = a.Y - b0.Y, az = a.Z - b0.Z;
                double nx = ey * az - ez * ay, ny = ez * ax - ex * az, nz = ex * ay - ey * ax;
                double len = Math.Sqrt(nx * nx + ny * ny + nz * nz);
                if (len < 1e-12) continue;
                nx /= len;
                ny /= len;
                nz /= len;
                var plane = new DPlane(new D3(nx, ny, nz), -(nx * b0.X + ny * b0.Y + nz * b0.Z));
                // Most candidates cut the first polygon: stop reading it as soon as both sides show.
                var f = Sides(from, plane, tolerance);
                if (f == (true, true)) continue;
                var t = Sides(to, plane, tolerance);
                if (t == (true, true)) continue;
                bool flat = f == (false, false) && t == (false, false);
                if (flat) continue;
                if (!f.Front && !t.Back) planes.Add(plane);
                else if (!f.Back && !t.Front) planes.Add(plane.Flip());
            }
        }
    }

    // Whether some vertex lies more than the tolerance in front of the plane, and whether some lies more than it behind.
    private static (bool Front, bool Back) Sides(D3[] poly, DPlane plane, double tolerance)
    {
        bool front = false, back = false;
        double nx = plane.Normal.X, ny = plane.Normal.Y, nz = plane.Normal.Z, d = plane.D;
        for (int i = 0; i < poly.Length; i++)
        {
            double v = nx * poly[i].X + ny * poly[i].Y + nz * poly[i].Z + d;
            if (v > tolerance) front = true;
            else if (v < -tolerance) back = true;
            if (front && back) break;
        }
        return (front, back);
    }
}
