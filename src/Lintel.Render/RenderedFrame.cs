using Lintel.Dat.Textures;

namespace Lintel.Render;

/// <summary>
/// One rendered frame: the colour image and, per pixel (row-major, top row first), what wrote it last, the
/// EnvCell id for <see cref="PixelSource.Cell"/> pixels (0 otherwise) and the camera-space depth (+∞ where
/// nothing with depth was drawn).
/// </summary>
public sealed class RenderedFrame
{
    public RenderedFrame(RgbaImage color, PixelSource[] source, uint[] cellIds, float[] depth, IReadOnlyList<string> problems)
    {
        int n = color.Width * color.Height;
        if (source.Length != n || cellIds.Length != n || depth.Length != n)
            throw new ArgumentException($"per-pixel buffers must have {n} entries");
        Color = color;
        Source = source;
        CellIds = cellIds;
        Depth = depth;
        Problems = problems;
    }

    public RgbaImage Color { get; }
    public PixelSource[] Source { get; }
    public uint[] CellIds { get; }
    public float[] Depth { get; }

    /// <summary>What the frame could not draw (a missing cell, model or surface), one line each.</summary>
    public IReadOnlyList<string> Problems { get; }

    public int Width => Color.Width;
    public int Height => Color.Height;

    public PixelSource SourceAt(int x, int y) => Source[Index(x, y)];

    public uint CellAt(int x, int y) => CellIds[Index(x, y)];

    public Rgba ColorAt(int x, int y)
    {
        var (r, g, b, a) = Color.GetPixel(x, y);
        return new Rgba(r, g, b, a);
    }

    /// <summary>How many pixels came from <paramref name="source"/>.</summary>
    public int Count(PixelSource source)
    {
        int n = 0;
        foreach (var s in Source)
            if (s == source) n++;
        return n;
    }

    private int Index(int x, int y)
    {
        if ((uint)x >= (uint)Width || (uint)y >= (uint)Height) throw new ArgumentOutOfRangeException(nameof(x), $"({x}, {y}) is outside {Width}×{Height}");
        return y * Width + x;
    }
}
