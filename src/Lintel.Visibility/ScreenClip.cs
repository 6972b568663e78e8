using System.Numerics;

namespace Lintel.Visibility;

/// <summary>Exact convex polygon clipping in screen space, and the screen regions of view rays through world polygons.</summary>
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
    /// The screen region whose view rays pass through a world polygon (camera landblock frame), the way retail's
    /// <c>PView::GetClip</c> clips a portal: in homogeneous camera space against the view's edges, which are planes
    /// through the eye — here the four side planes of the view pyramid (their intersection already keeps depth ≥ 0) —
    /// with no near plane, then divided and oriented counter-clockwise. A portal a few millimetres from the eye keeps
    /// every ray through it, however oblique. The eye must not lie in the polygon's plane (callers handle that band):
    /// then every kept point has depth bounded away from zero, and each lands inside the screen square. The polygon is
    /// given relative to the eye (<paramref name="fromEye"/>), so no large landblock coordinate rounds it.
    /// Returns the vertex count (0 when no view ray passes through the polygon).
    /// </summary>
    public static int ProjectThrough(in ViewBasis camera, ReadOnlySpan<Vector3> fromEye, Span<Vector2> output)
    {
        Span<Vector3> a = stackalloc Vector3[MaxVertices];
        Span<Vector3> b = stackalloc Vector3[MaxVertices];
        int n = Math.Min(fromEye.Length, MaxVertices / 2);
        int any = 0, all = 0b1111;
        for (int i = 0; i < n; i++)
        {
            var c = camera.FromEyeToClip(fromEye[i]);
            a[i] = c;
            int code = Outcode(c);
            any |= code;
            all &= code;
        }
        if (all != 0) return 0; // every vertex beyond one side plane: so is the (convex) polygon
        for (int plane = 0; plane < 4 && n >= 3; plane++)
        {
            if ((any & (1 << plane)) == 0) continue;
            n = ClipAgainstSide(a[..n], plane, b);
            var swap = a;
            a = b;
            b = swap;
        }
        if (n < 3) return 0;
        for (int i = 0; i < n; i++)
        {
            var c = a[i];
            float w = c.Z > 0 ? c.Z : float.Epsilon;
            output[i] = new Vector2(Math.Clamp(c.X / w, -1, 1), Math.Clamp(c.Y / w, -1, 1));
        }
        n = RemoveDuplicates(output[..n]);
        if (n < 3) return 0;
        float area = Area(output[..n]);
        if (MathF.Abs(area) < 1e-12f) return 0;
        if (area < 0) output[..n].Reverse();
        return n;
    }

    /// <summary>Bit k set when a clip-space point lies outside side plane k (0: x ≤ w, 1: −x ≤ w, 2: y ≤ w, 3: −y ≤ w).</summary>
    private static int Outcode(Vector3 c) =>
        (c.X > c.Z ? 1 : 0) | (-c.X > c.Z ? 2 : 0) | (c.Y > c.Z ? 4 : 0) | (-c.Y > c.Z ? 8 : 0);

    private static float SideDistance(Vector3 c, int plane) => plane switch
    {
        0 => c.Z - c.X,
        1 => c.Z + c.X,
        2 => c.Z - c.Y,
        _ => c.Z + c.Y,
    };

    /// <summary>Sutherland–Hodgman against one side plane of the view pyramid, in clip space (x, y, w).</summary>
    private static int ClipAgainstSide(ReadOnlySpan<Vector3> poly, int plane, Span<Vector3> output)
    {
        int m = 0, n = poly.Length;
        for (int i = 0; i < n; i++)
        {
            var cur = poly[i];
            var prev = poly[(i + n - 1) % n];
            float dc = SideDistance(cur, plane), dp = SideDistance(prev, plane);
            bool cin = dc >= 0, pin = dp >= 0;
            if (cin != pin && m < MaxVertices) output[m++] = prev + (cur - prev) * (dp / (dp - dc));
            if (cin && m < MaxVertices) output[m++] = cur;
        }
        return m;
    }

    /// <summary>
    /// The part of the screen whose view rays head into the half-space a world normal points to — the region of an eye
    /// standing in a portal's plane, over the polygon: every ray into the far side passes through the portal. Returns the
    /// vertex count (0 when no ray does).
    /// </summary>
    public static int HalfScreen(in ViewBasis camera, Vector3 towards, Span<Vector2> output)
    {
        // The ray through NDC (x, y) is F + x·(R / InvX) + y·(U / InvY); it heads into the half-space when its dot with
        // the normal is positive: a + b·x + c·y ≥ 0, a half-plane of the screen.
        var (a, b, c) = camera.RayDot(towards);
        Span<Vector2> square = [new(-1, -1), new(1, -1), new(1, 1), new(-1, 1)];
        int m = 0;
        for (int i = 0; i < 4; i++)
        {
            var cur = square[i];
            var prev = square[(i + 3) % 4];
            float dc = a + b * cur.X + c * cur.Y, dp = a + b * prev.X + c * prev.Y;
            if ((dc >= 0) != (dp >= 0)) output[m++] = prev + (cur - prev) * (dp / (dp - dc));
            if (dc >= 0) output[m++] = cur;
        }
        m = RemoveDuplicates(output[..m]);
        return m >= 3 && Area(output[..m]) > 1e-9f ? m : 0;
    }
}
