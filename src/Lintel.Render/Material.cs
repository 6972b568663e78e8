using System.Runtime.InteropServices;
using Lintel.Dat.Textures;

namespace Lintel.Render;

/// <summary>How a material's pixels combine with what is already in the frame.</summary>
public enum MaterialBlend : byte
{
    /// <summary>Replaces the pixel and writes depth.</summary>
    Opaque,

    /// <summary>Texels with alpha below one half are discarded (clip maps, DXT1 holes); the rest are opaque.</summary>
    AlphaTest,

    /// <summary>Blended over the frame by texel alpha × <see cref="Material.Opacity"/>; does not write depth.</summary>
    Translucent,
}

/// <summary>How textures are sampled.</summary>
public enum TextureFilter : byte
{
    Nearest,
    Bilinear,
}

/// <summary>
/// What fills a polygon: a solid colour or a texture (repeating), a blend mode, and whether lighting applies.
/// Immutable, so one instance is shared by every frame and thread.
/// </summary>
public sealed class Material
{
    private readonly uint[]? _texels;

    private Material(Rgba color, uint[]? texels, int width, int height, MaterialBlend blend, float opacity, bool luminous, bool isFallback)
    {
        Color = color;
        _texels = texels;
        TextureWidth = width;
        TextureHeight = height;
        Blend = blend;
        Opacity = Math.Clamp(opacity, 0f, 1f);
        Luminous = luminous;
        IsFallback = isFallback;
    }

    /// <summary>Plain white: vertex colours show unchanged (terrain).</summary>
    public static Material White { get; } = Solid(Rgba.White);

    /// <summary>The solid colour (textured materials: white, so the texture shows unchanged).</summary>
    public Rgba Color { get; }

    public bool HasTexture => _texels != null;

    /// <summary>Estimated managed bytes (the object and its texels), for the graph's memory budget.</summary>
    internal long EstimatedBytes => 72 + (_texels == null ? 0 : 24 + 4L * _texels.Length);

    /// <summary>The texture as an RGBA image (a copy), or null for a solid material: what a GPU renderer uploads.</summary>
    public RgbaImage? ToImage()
    {
        if (_texels == null) return null;
        var bytes = MemoryMarshal.AsBytes(_texels.AsSpan()).ToArray();
        return new RgbaImage(TextureWidth, TextureHeight, bytes);
    }
    public int TextureWidth { get; }
    public int TextureHeight { get; }
    public MaterialBlend Blend { get; }

    /// <summary>Overall opacity of a <see cref="MaterialBlend.Translucent"/> material.</summary>
    public float Opacity { get; }

    /// <summary>Self-lit: the renderer's directional shading is not applied.</summary>
    public bool Luminous { get; }

    /// <summary>Stands in for a surface that could not be read or decoded.</summary>
    public bool IsFallback { get; }

    public static Material Solid(Rgba color, MaterialBlend blend = MaterialBlend.Opaque, float opacity = 1f, bool luminous = false) =>
        new(color, null, 0, 0, blend, opacity, luminous, isFallback: false);

    /// <summary>A texture material; <see cref="MaterialBlend.Opaque"/> is upgraded to alpha-test when some texel is see-through.</summary>
    public static Material Textured(RgbaImage image, MaterialBlend blend = MaterialBlend.Opaque, float opacity = 1f, bool luminous = false, bool isFallback = false)
    {
        ArgumentNullException.ThrowIfNull(image);
        var texels = MemoryMarshal.Cast<byte, uint>(image.Pixels).ToArray();
        if (blend == MaterialBlend.Opaque && HasHoles(texels)) blend = MaterialBlend.AlphaTest;
        return new Material(Rgba.White, texels, image.Width, image.Height, blend, opacity, luminous, isFallback);
    }

    /// <summary>The magenta/black "missing texture" checker.</summary>
    public static Material Fallback() => Textured(TextureDecoder.CreateFallback(2, 2), isFallback: true);

    /// <summary>The packed texel at texture coordinates (u, v), repeating; v = 0 is the top row.</summary>
    public uint Sample(float u, float v, TextureFilter filter)
    {
        if (_texels == null) return Color.Packed;
        int w = TextureWidth, h = TextureHeight;
        if (filter == TextureFilter.Nearest)
            return _texels[Wrap((int)MathF.Floor(u * w), w) + Wrap((int)MathF.Floor(v * h), h) * w];
        float x = u * w - 0.5f, y = v * h - 0.5f;
        float fx = MathF.Floor(x), fy = MathF.Floor(y);
        int x0 = Wrap((int)fx, w), y0 = Wrap((int)fy, h), x1 = Wrap(x0 + 1, w), y1 = Wrap(y0 + 1, h);
        return Bilerp(_texels[x0 + y0 * w], _texels[x1 + y0 * w], _texels[x0 + y1 * w], _texels[x1 + y1 * w], x - fx, y - fy);
    }

    private static int Wrap(int i, int n)
    {
        int r = i % n;
        return r < 0 ? r + n : r;
    }

    private static uint Bilerp(uint a, uint b, uint c, uint d, float tx, float ty)
    {
        uint result = 0;
        for (int shift = 0; shift < 32; shift += 8)
        {
            float top = Channel(a, shift) + (Channel(b, shift) - Channel(a, shift)) * tx;
            float bottom = Channel(c, shift) + (Channel(d, shift) - Channel(c, shift)) * tx;
            result |= (uint)(top + (bottom - top) * ty + 0.5f) << shift;
        }
        return result;
    }

    private static float Channel(uint p, int shift) => (p >> shift) & 0xFF;

    private static bool HasHoles(uint[] texels)
    {
        foreach (uint t in texels)
            if (t >> 24 < 128) return true;
        return false;
    }
}
