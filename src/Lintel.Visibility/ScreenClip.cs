using System.Numerics;

namespace Lintel.Visibility;

/// <summary>Exact convex polygon clipping in screen space and projection of world polygons (near-plane clipped).</summary>
internal static class ScreenClip
{
    /// <summary>The most vertices a clipped polygon can have here (portal vertices + clip edges, generously).</summary>
    public const int MaxVertices = 96;

    /// <summary>
    /// Clips convex <paramref name="subject"/> against convex counter-clockwise <paramref name="clip"/>
    /// (Sutherland–Hodgman, one pass per clip edge). Returns the vertex count written to <paramref name="output"/>.
    /// </summary>
    public static int ClipConvex(ReadOnlySpan<Vector2> subject, ReadOnlySpan<Vector2> clip, Span<Vector2> output)
    {
        Span<Vector2> a = stackalloc Vector2[MaxVertices];
        Span<Vector2> b = stackalloc Vector2[MaxVertices];
        int n = Math.Min(subject.Length, MaxVertices);
        subject[..n].CopyTo(a);
        for (int e = 0; e < clip.Length && n > 0; e++)
        {
            var p0 = clip[e];
            var p1 = clip[(e + 1) % clip.Length];
            var edge = p1 - p0;
            int m = 0;
            for (int i = 0; i < n; i++)
            {
                var cur = a[i];
                var prev = a[(i + n - 1) % n];
                float dc = Cross(edge, cur - p0), dp = Cross(edge, prev - p0);
                if (dc >= 0)
                {
                    if (dp < 0 && m < MaxVertices) b[m++] = Intersect(prev, cur, dp, dc);
                    if (m < MaxVertices) b[m++] = cur;
                }
                else if (dp >= 0 && m < MaxVertices) b[m++] = Intersect(prev, cur, dp, dc);
            }
            n = m;
            b[..n].CopyTo(a);
        }
        n = RemoveDuplicates(a[..n]);
        if (n < 3 || MathF.Abs(Area(a[..n])) < 1e-9f) return 0;
        a[..n].CopyTo(output);
        return n;
    }

    private static float Cross(Vector2 u, Vector2 v) => u.X * v.Y - u.Y * v.X;

    private static Vector2 Intersect(Vector2 p, Vector2 q, float dp, float dq) => p + (q - p) * (dp / (dp - dq));

    private static int RemoveDuplicates(Span<Vector2> poly)
    {
        int n = 0;
        for (int i = 0; i < poly.Length; i++)
        {
            if (n > 0 && Vector2.DistanceSquared(poly[n - 1], poly[i]) < 1e-12f) continue;
            poly[n++] = poly[i];
        }
        while (n > 1 && Vector2.DistanceSquared(poly[0], poly[n - 1]) < 1e-12f) n--;
        return n;
    }

    public static float Area(ReadOnlySpan<Vector2> poly)
    {
        float a = 0;
        for (int i = 0; i < poly.Length; i++)
        {
            var p = poly[i];
            var q = poly[(i + 1) % poly.Length];
            a += p.X * q.Y - q.X * p.Y;
        }
        return a * 0.5f;
    }

    /// <summary>
    /// Projects a world polygon (camera landblock frame) to screen: clipped against the near plane in camera
    /// space, then perspective-divided, and oriented counter-clockwise. Returns the vertex count (0 if nothing
    /// is in front of the eye).
    /// </summary>
    public static int Project(in ViewBasis camera, ReadOnlySpan<Vector3> world, Span<Vector2> output)
    {
        Span<Vector3> cam = stackalloc Vector3[MaxVertices];
        Span<Vector3> clipped = stackalloc Vector3[MaxVertices];
        int n = Math.Min(world.Length, MaxVertices / 2);
        for (int i = 0; i < n; i++) cam[i] = camera.ToCamera(world[i]);
        int m = 0;
        for (int i = 0; i < n; i++)
        {
            var cur = cam[i];
            var prev = cam[(i + n - 1) % n];
            bool cin = cur.Z >= Camera.NearPlane, pin = prev.Z >= Camera.NearPlane;
            if (cin != pin)
            {
                float t = (Camera.NearPlane - prev.Z) / (cur.Z - prev.Z);
                clipped[m++] = prev + (cur - prev) * t;
            }
            if (cin) clipped[m++] = cur;
        }
        if (m < 3) return 0;
        for (int i = 0; i < m; i++) output[i] = camera.ToScreen(clipped[i]);
        float area = Area(output[..m]);
        if (MathF.Abs(area) < 1e-12f) return 0;
        if (area < 0) output[..m].Reverse();
        return m;
    }
}
