using System.Numerics;

namespace Lintel.Authoring.Hostile;

/// <summary>
/// Polygon tools for cells described face by face: planes through three others, a face's own 2-D frame, walls cut
/// around convex holes into convex pieces, concave floors cut into convex pieces, and T-junction vertices inserted so
/// a cell's drawn polygons meet vertex to vertex.
/// </summary>
internal static class FaceGeometry
{
    /// <summary>Points closer than this (metres) are one point; a vertex this near an edge lies on it.</summary>
    public const float Tolerance = 1e-4f;

    /// <summary>A plane n·p = d with n a unit vector; the front is where n·p &gt; d.</summary>
    public readonly record struct Plane3(Vector3 Normal, float D)
    {
        public float Distance(Vector3 p) => Vector3.Dot(Normal, p) - D;

        public Plane3 Flip() => new(-Normal, -D);

        public static Plane3 Through(Vector3 point, Vector3 normal)
        {
            var n = Vector3.Normalize(normal);
            return new Plane3(n, Vector3.Dot(n, point));
        }
    }

    /// <summary>The point on three planes (in doubles, so near-parallel walls still meet where they should).</summary>
    public static Vector3 Meet(Plane3 a, Plane3 b, Plane3 c)
    {
        static (double X, double Y, double Z) V(Vector3 v) => (v.X, v.Y, v.Z);
        static (double, double, double) Cross((double X, double Y, double Z) p, (double X, double Y, double Z) q) =>
            (p.Y * q.Z - p.Z * q.Y, p.Z * q.X - p.X * q.Z, p.X * q.Y - p.Y * q.X);
        static double Dot((double X, double Y, double Z) p, (double X, double Y, double Z) q) => p.X * q.X + p.Y * q.Y + p.Z * q.Z;
        var (na, nb, nc) = (V(a.Normal), V(b.Normal), V(c.Normal));
        var bc = Cross(nb, nc);
        double det = Dot(na, bc);
        if (Math.Abs(det) < 1e-9) throw new ArgumentException($"planes {a}, {b}, {c} do not meet in a point");
        var ca = Cross(nc, na);
        var ab = Cross(na, nb);
        double x = (a.D * bc.Item1 + b.D * ca.Item1 + c.D * ab.Item1) / det;
        double y = (a.D * bc.Item2 + b.D * ca.Item2 + c.D * ab.Item2) / det;
        double z = (a.D * bc.Item3 + b.D * ca.Item3 + c.D * ab.Item3) / det;
        return new Vector3((float)x, (float)y, (float)z);
    }

    /// <summary>The (unnormalised) winding normal of a polygon: counter-clockwise around it.</summary>
    public static Vector3 Winding(IReadOnlyList<Vector3> v)
    {
        var n = Vector3.Zero;
        for (int i = 1; i + 1 < v.Count; i++) n += Vector3.Cross(v[i] - v[0], v[i + 1] - v[0]);
        return n;
    }

    /// <summary>The polygon wound counter-clockwise around <paramref name="facing"/> (reversed if it was not).</summary>
    public static Vector3[] Facing(IEnumerable<Vector3> polygon, Vector3 facing)
    {
        var v = polygon.ToArray();
        if (Vector3.Dot(Winding(v), facing) < 0) Array.Reverse(v);
        return v;
    }

    public static Vector3 Centroid(IReadOnlyList<Vector3> v)
    {
        var c = Vector3.Zero;
        foreach (var p in v) c += p;
        return c / v.Count;
    }

    /// <summary>A face's 2-D frame: u along a direction in the plane, w = n × u, from an origin on it.</summary>
    public readonly struct Frame2
    {
        private readonly Vector3 _origin, _u, _w;

        public Frame2(Vector3 origin, Vector3 normal, Vector3 along)
        {
            _origin = origin;
            var n = Vector3.Normalize(normal);
            _u = Vector3.Normalize(along - n * Vector3.Dot(along, n));
            _w = Vector3.Cross(n, _u);
            Normal = n;
        }

        public Vector3 Normal { get; }

        public Vector2 To2(Vector3 p) => new(Vector3.Dot(p - _origin, _u), Vector3.Dot(p - _origin, _w));

        public Vector3 To3(Vector2 q) => _origin + _u * q.X + _w * q.Y;
    }

    /// <summary>
    /// A convex polygon (counter-clockwise, 2-D) minus disjoint convex holes inside it, as convex pieces: vertical
    /// strips between every vertex's u, each cut into the spans between the holes. Pieces thinner than the tolerance
    /// are dropped.
    /// </summary>
    public static List<Vector2[]> CutHoles(IReadOnlyList<Vector2> outer, IReadOnlyList<IReadOnlyList<Vector2>> holes)
    {
        if (holes.Count == 0) return [[.. outer]];
        var us = outer.Select(p => p.X).Concat(holes.SelectMany(h => h.Select(p => p.X))).Order().ToList();
        var cuts = new List<float>();
        foreach (var u in us)
            if (cuts.Count == 0 || u - cuts[^1] > Tolerance) cuts.Add(u);
        var pieces = new List<Vector2[]>();
        for (int i = 0; i + 1 < cuts.Count; i++)
        {
            float u0 = cuts[i], u1 = cuts[i + 1], um = (u0 + u1) / 2;
            var (lo0, hi0) = Span(outer, u0, um);
            var (lo1, hi1) = Span(outer, u1, um);
            var inside = holes.Where(h => h.Min(p => p.X) < um && h.Max(p => p.X) > um)
                .Select(h => (Lo0: Span(h, u0, um).Lo, Hi0: Span(h, u0, um).Hi, Lo1: Span(h, u1, um).Lo, Hi1: Span(h, u1, um).Hi))
                .OrderBy(h => h.Lo0 + h.Lo1).ToList();
            float b0 = lo0, b1 = lo1;
            foreach (var h in inside)
            {
                AddTrapezoid(pieces, u0, u1, b0, b1, h.Lo0, h.Lo1);
                b0 = h.Hi0;
                b1 = h.Hi1;
            }
            AddTrapezoid(pieces, u0, u1, b0, b1, hi0, hi1);
        }
        return pieces;
    }

    private static void AddTrapezoid(List<Vector2[]> pieces, float u0, float u1, float bottom0, float bottom1, float top0, float top1)
    {
        var p = new List<Vector2> { new(u0, bottom0), new(u1, bottom1) };
        if (top1 - bottom1 > Tolerance) p.Add(new Vector2(u1, top1));
        if (top0 - bottom0 > Tolerance) p.Add(new Vector2(u0, top0));
        if (p.Count < 3) return;
        if (p.Count == 3 && top1 - bottom1 <= Tolerance) p[1] = new Vector2(u1, (bottom1 + top1) / 2);
        pieces.Add([.. p]);
    }

    /// <summary>Where the vertical line u crosses a convex polygon: the lowest and highest v (the side of the strip holding <paramref name="towards"/>).</summary>
    private static (float Lo, float Hi) Span(IReadOnlyList<Vector2> poly, float u, float towards)
    {
        float lo = float.MaxValue, hi = float.MinValue;
        for (int i = 0; i < poly.Count; i++)
        {
            var a = poly[i];
            var b = poly[(i + 1) % poly.Count];
            if (MathF.Abs(b.X - a.X) < 1e-9f)
            {
                // A vertical edge on the line: both of its ends.
                if (MathF.Abs(a.X - u) <= Tolerance)
                {
                    lo = MathF.Min(lo, MathF.Min(a.Y, b.Y));
                    hi = MathF.Max(hi, MathF.Max(a.Y, b.Y));
                }
                continue;
            }
            float t = (u - a.X) / (b.X - a.X);
            if (t < -1e-4f || t > 1 + 1e-4f) continue;
            // An edge that only touches the line at its end counts when it runs into the strip.
            float far = MathF.Abs(a.X - u) > MathF.Abs(b.X - u) ? a.X : b.X;
            if ((t <= 1e-4f || t >= 1 - 1e-4f) && (far - u) * (towards - u) <= 0) continue;
            float v = a.Y + (b.Y - a.Y) * Math.Clamp(t, 0, 1);
            lo = MathF.Min(lo, v);
            hi = MathF.Max(hi, v);
        }
        if (lo > hi) throw new ArgumentException($"the line u = {u} misses the polygon");
        return (lo, hi);
    }

    /// <summary>A simple polygon (counter-clockwise, 2-D, convex or not) as convex pieces: ear clipping, then neighbouring triangles merged while the union stays convex.</summary>
    public static List<Vector2[]> ConvexPieces(IReadOnlyList<Vector2> polygon)
    {
        if (IsConvex(polygon)) return [[.. polygon]];
        var idx = Enumerable.Range(0, polygon.Count).ToList();
        var triangles = new List<List<int>>();
        int guard = 0;
        while (idx.Count > 3)
        {
            if (++guard > 10_000) throw new ArgumentException("the polygon cannot be cut into triangles (not simple?)");
            for (int k = 0; k < idx.Count; k++)
            {
                int a = idx[(k + idx.Count - 1) % idx.Count], b = idx[k], c = idx[(k + 1) % idx.Count];
                if (Cross(polygon[a], polygon[b], polygon[c]) <= 1e-9f) continue;
                bool empty = true;
                foreach (int o in idx)
                    if (o != a && o != b && o != c && InTriangle(polygon[o], polygon[a], polygon[b], polygon[c])) empty = false;
                if (!empty) continue;
                triangles.Add([a, b, c]);
                idx.RemoveAt(k);
                break;
            }
        }
        triangles.Add([.. idx]);
        // Hertel–Mehlhorn: merge two pieces across a shared edge while the result stays convex.
        bool merged = true;
        while (merged)
        {
            merged = false;
            for (int i = 0; i < triangles.Count && !merged; i++)
                for (int j = i + 1; j < triangles.Count && !merged; j++)
                    if (Merge(triangles[i], triangles[j], polygon) is { } m)
                    {
                        triangles[i] = m;
                        triangles.RemoveAt(j);
                        merged = true;
                    }
        }
        return [.. triangles.Select(t => t.Select(k => polygon[k]).ToArray())];
    }

    private static List<int>? Merge(List<int> a, List<int> b, IReadOnlyList<Vector2> poly)
    {
        for (int i = 0; i < a.Count; i++)
        {
            int p = a[i], q = a[(i + 1) % a.Count];
            int j = b.IndexOf(q);
            if (j < 0 || b[(j + 1) % b.Count] != p) continue;
            // a runs …p q…, b runs …q p…: splice b's other vertices between p and q.
            var m = new List<int>();
            for (int k = 0; k <= i; k++) m.Add(a[k]);
            for (int k = 2; k < b.Count; k++) m.Add(b[(j + k) % b.Count]);
            for (int k = i + 1; k < a.Count; k++) m.Add(a[k]);
            return IsConvex(m.Select(k => poly[k]).ToList()) ? m : null;
        }
        return null;
    }

    public static bool IsConvex(IReadOnlyList<Vector2> p)
    {
        for (int i = 0; i < p.Count; i++)
            if (Cross(p[i], p[(i + 1) % p.Count], p[(i + 2) % p.Count]) < -1e-7f) return false;
        return true;
    }

    private static float Cross(Vector2 a, Vector2 b, Vector2 c) => (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);

    private static bool InTriangle(Vector2 p, Vector2 a, Vector2 b, Vector2 c) =>
        Cross(a, b, p) > 1e-9f && Cross(b, c, p) > 1e-9f && Cross(c, a, p) > 1e-9f;

    /// <summary>
    /// The polygon with every point of <paramref name="points"/> that lies inside one of its edges inserted there, so a
    /// neighbour whose corner meets that edge shares the vertex (no T-junction crack where they are drawn).
    /// </summary>
    public static Vector3[] WithPointsOnEdges(IReadOnlyList<Vector3> polygon, IReadOnlyList<Vector3> points)
    {
        var result = new List<Vector3>();
        for (int e = 0; e < polygon.Count; e++)
        {
            var a = polygon[e];
            var b = polygon[(e + 1) % polygon.Count];
            result.Add(a);
            var dir = b - a;
            float len = dir.Length();
            if (len < Tolerance) continue;
            dir /= len;
            var inner = new List<(Vector3 P, float T)>();
            foreach (var p in points)
            {
                float t = Vector3.Dot(p - a, dir);
                if (t <= Tolerance || t >= len - Tolerance) continue;
                if ((a + dir * t - p).Length() > Tolerance) continue;
                if (inner.Any(x => (x.P - p).Length() < Tolerance)) continue;
                inner.Add((p, t));
            }
            result.AddRange(inner.OrderBy(x => x.T).Select(x => x.P));
        }
        return [.. result];
    }
}
