using System.Numerics;

namespace Lintel.Authoring;

/// <summary>
/// Cuts rectangular holes out of a rectangle: the remainder is tiled with rectangles (vertical strips between
/// the holes' u-edges, merged where neighbouring strips match), so a wall with a door becomes the pieces around it.
/// </summary>
internal static class RectTiler
{
    private const float Tolerance = 1e-4f;

    /// <summary>Rectangles covering <paramref name="outer"/> minus the holes (which must lie inside it, disjoint).</summary>
    public static List<Rect2> Tile(Rect2 outer, IReadOnlyList<Rect2> holes)
    {
        var us = new List<float> { outer.U0, outer.U1 };
        foreach (var h in holes)
        {
            us.Add(h.U0);
            us.Add(h.U1);
        }
        us = Dedupe(us);

        // Per strip, the v-intervals not covered by a hole.
        var strips = new List<(float U0, float U1, List<(float V0, float V1)> Spans)>();
        for (int i = 0; i + 1 < us.Count; i++)
        {
            float u0 = us[i], u1 = us[i + 1];
            var cut = holes.Where(h => h.U0 <= u0 + Tolerance && h.U1 >= u1 - Tolerance).OrderBy(h => h.V0).ToList();
            var spans = new List<(float, float)>();
            float v = outer.V0;
            foreach (var h in cut)
            {
                if (h.V0 - v > Tolerance) spans.Add((v, h.V0));
                v = MathF.Max(v, h.V1);
            }
            if (outer.V1 - v > Tolerance) spans.Add((v, outer.V1));
            strips.Add((u0, u1, spans));
        }

        // Merge each span with the same span in the following strips.
        var used = strips.Select(s => new bool[s.Spans.Count]).ToArray();
        var result = new List<Rect2>();
        for (int i = 0; i < strips.Count; i++)
        {
            for (int k = 0; k < strips[i].Spans.Count; k++)
            {
                if (used[i][k]) continue;
                var (v0, v1) = strips[i].Spans[k];
                int last = i;
                while (last + 1 < strips.Count)
                {
                    int m = strips[last + 1].Spans.FindIndex(s => Near(s.V0, v0) && Near(s.V1, v1));
                    if (m < 0 || used[last + 1][m]) break;
                    used[last + 1][m] = true;
                    last++;
                }
                result.Add(new Rect2(strips[i].U0, v0, strips[last].U1, v1));
            }
        }
        return result;
    }

    /// <summary>
    /// Each piece's outline (counter-clockwise), with any other piece's or hole's corner that lies inside one of
    /// its edges inserted, so neighbouring pieces share vertices (no T-junction cracks when drawn).
    /// </summary>
    public static List<Vector2[]> Outlines(IReadOnlyList<Rect2> pieces, IReadOnlyList<Rect2> holes)
    {
        var points = pieces.Concat(holes).SelectMany(r => r.Corners()).ToList();
        var result = new List<Vector2[]>(pieces.Count);
        foreach (var piece in pieces)
        {
            var corners = piece.Corners();
            var outline = new List<Vector2>();
            for (int e = 0; e < 4; e++)
            {
                Vector2 a = corners[e], b = corners[(e + 1) % 4];
                outline.Add(a);
                var dir = b - a;
                float len = dir.Length();
                var inner = points
                    .Select(p => (P: p, T: Vector2.Dot(p - a, dir) / (len * len)))
                    .Where(x => x.T * len > Tolerance && (1 - x.T) * len > Tolerance && DistanceToLine(x.P, a, dir) < Tolerance)
                    .OrderBy(x => x.T)
                    .Select(x => x.P);
                foreach (var p in inner)
                    if (outline.Count == 0 || Vector2.Distance(outline[^1], p) > Tolerance) outline.Add(p);
            }
            result.Add([.. outline]);
        }
        return result;
    }

    private static float DistanceToLine(Vector2 p, Vector2 a, Vector2 dir)
    {
        var n = Vector2.Normalize(new Vector2(-dir.Y, dir.X));
        return MathF.Abs(Vector2.Dot(p - a, n));
    }

    private static bool Near(float a, float b) => MathF.Abs(a - b) <= Tolerance;

    private static List<float> Dedupe(List<float> values)
    {
        values.Sort();
        var result = new List<float>();
        foreach (var v in values)
            if (result.Count == 0 || v - result[^1] > Tolerance) result.Add(v);
        return result;
    }
}
