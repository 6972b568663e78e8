using System.Numerics;
using Lintel.Dat.Textures;
using Lintel.Visibility;

namespace Lintel.Render;

/// <summary>
/// Debug overlay over a rendered frame's colours: the outside view in cyan, each cell step's region in yellow
/// with the cell part (hex) at its largest polygon's centre. Leaves the source and cell buffers alone.
/// </summary>
public static class OverlayPainter
{
    public static Rgba OutsideViewColor { get; } = new(0, 255, 255);
    public static Rgba CellRegionColor { get; } = new(255, 230, 0);

    public static void Draw(RenderedFrame frame, FramePlan plan)
    {
        ArgumentNullException.ThrowIfNull(frame);
        ArgumentNullException.ThrowIfNull(plan);
        var image = frame.Color;
        Outline(image, plan.OutsideView, OutsideViewColor);
        foreach (var step in plan.Steps)
        {
            if (step.Kind != PlanStepKind.Cell || step.Region.IsEmpty) continue;
            Outline(image, step.Region, CellRegionColor);
            var largest = step.Region.Polygons.MaxBy(p => MathF.Abs(p.Area))!;
            var centre = ToPixel(image, Centroid(largest));
            Label(image, (int)centre.X, (int)centre.Y, step.Cell.CellPart, CellRegionColor);
        }
    }

    public static void Outline(RgbaImage image, ScreenRegion region, Rgba color)
    {
        foreach (var polygon in region.Polygons)
        {
            var v = polygon.Vertices;
            for (int i = 0; i < v.Count; i++) Line(image, ToPixel(image, v[i]), ToPixel(image, v[(i + 1) % v.Count]), color);
        }
    }

    /// <summary>Four hex digits, 2× scale, centred on (cx, cy), on a black box.</summary>
    public static void Label(RgbaImage image, int cx, int cy, ushort value, Rgba color)
    {
        const int scale = 2, digits = 4;
        int w = digits * (TinyFont.GlyphWidth + 1) * scale + scale, h = (TinyFont.GlyphHeight + 2) * scale;
        int left = cx - w / 2, top = cy - h / 2;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) Plot(image, left + x, top + y, Rgba.Black);
        for (int d = 0; d < digits; d++)
        {
            int digit = (value >> (4 * (digits - 1 - d))) & 0xF;
            int gx = left + scale + d * (TinyFont.GlyphWidth + 1) * scale;
            for (int y = 0; y < TinyFont.GlyphHeight * scale; y++)
                for (int x = 0; x < TinyFont.GlyphWidth * scale; x++)
                    if (TinyFont.IsSet(digit, x / scale, y / scale)) Plot(image, gx + x, top + scale + y, color);
        }
    }

    private static Vector2 ToPixel(RgbaImage image, Vector2 ndc) => new((ndc.X + 1) * 0.5f * image.Width, (1 - ndc.Y) * 0.5f * image.Height);

    private static Vector2 Centroid(ScreenPolygon polygon)
    {
        var sum = Vector2.Zero;
        foreach (var p in polygon.Vertices) sum += p;
        return sum / polygon.Vertices.Count;
    }

    private static void Line(RgbaImage image, Vector2 a, Vector2 b, Rgba color)
    {
        int steps = (int)MathF.Ceiling(MathF.Max(MathF.Abs(b.X - a.X), MathF.Abs(b.Y - a.Y)));
        if (steps > 4 * (image.Width + image.Height)) return; // a wildly off-screen edge
        for (int s = 0; s <= steps; s++)
        {
            var p = steps == 0 ? a : Vector2.Lerp(a, b, (float)s / steps);
            Plot(image, (int)MathF.Floor(p.X), (int)MathF.Floor(p.Y), color);
        }
    }

    private static void Plot(RgbaImage image, int x, int y, Rgba c)
    {
        if ((uint)x < (uint)image.Width && (uint)y < (uint)image.Height) image.SetPixel(x, y, c.R, c.G, c.B, 255);
    }
}
