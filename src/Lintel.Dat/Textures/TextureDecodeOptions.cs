using Lintel.Dat.Records;

namespace Lintel.Dat.Textures;

/// <summary>How <see cref="TextureDecoder"/> turns a RenderSurface into RGBA.</summary>
public sealed record TextureDecodeOptions
{
    /// <summary>Plain decode: no clip-map keying, strict size checks.</summary>
    public static TextureDecodeOptions Default { get; } = new();

    /// <summary>Options for a texture drawn by <paramref name="surface"/>: clip-map keying iff it has Base1ClipMap (0x4).</summary>
    public static TextureDecodeOptions For(Surface surface)
    {
        ArgumentNullException.ThrowIfNull(surface);
        return surface.IsClipMap ? new TextureDecodeOptions { ClipMap = true } : Default;
    }

    /// <summary>
    /// The texture belongs to a clip-map surface (Surface flag Base1ClipMap 0x4): every decoded pixel whose R, G
    /// and B are all 0 becomes (0, 0, 0, 0). For palette formats see also <see cref="ClipPaletteIndexCount"/>.
    /// </summary>
    public bool ClipMap { get; init; }

    /// <summary>
    /// With <see cref="ClipMap"/>, palette indices below this number (P8, INDEX16, A8P8) also become
    /// (0, 0, 0, 0), whatever colour the palette holds there — the "first 8 entries are clip colours" rule that
    /// public renderers use for paletted clip maps. Set 0 to key on black only.
    /// </summary>
    public int ClipPaletteIndexCount { get; init; } = 8;

    /// <summary>
    /// Strict checks (default). When true, uncompressed formats need the source length to equal exactly
    /// width × height × bytes-per-pixel, and a JPEG must have the RenderSurface's width and height. When false,
    /// trailing bytes after level 0 are ignored for every format and a JPEG is returned at its own size.
    /// DXT formats always accept extra bytes after level 0 (mip levels).
    /// </summary>
    public bool Strict { get; init; } = true;
}
