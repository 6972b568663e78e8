using System.Buffers.Binary;
using BCnEncoder.Decoder;
using BCnEncoder.Shared;
using Lintel.Dat.Records;
using StbImageSharp;

namespace Lintel.Dat.Textures;

/// <summary>
/// Turns a <see cref="RenderSurface"/> into an <see cref="RgbaImage"/>. Only level 0 (Width × Height) is
/// decoded. All problems are reported as <see cref="TextureDecodeException"/>; callers who prefer to draw
/// something can use <see cref="DecodeOrFallback"/> or <see cref="CreateFallback"/>.
/// </summary>
/// <remarks>
/// Per-format conventions (each pixel → R, G, B, A):
/// <list type="bullet">
/// <item>R8G8B8: bytes B, G, R → A 255. A8R8G8B8: bytes B, G, R, A. X8R8G8B8: bytes B, G, R, x → A 255.
/// A8B8G8R8 / X8B8G8R8: bytes R, G, B, A / x.</item>
/// <item>R5G6B5, X1R5G5B5, A1R5G5B5, A4R4G4B4, X4R4G4B4: little-endian u16; channels widened by bit
/// replication (so 31 → 255, 15 → 255).</item>
/// <item>A8 and CUSTOM_LSCAPE_ALPHA: white (255, 255, 255) with the stored byte as alpha, so the texture
/// modulates like an alpha mask.</item>
/// <item>L8: grey, A 255. A8L8: u16, low byte luminance, high byte alpha. A4L4: low nibble L, high nibble A.</item>
/// <item>P8 (1-byte index), INDEX16 (u16 index), A8P8 (low byte index, high byte alpha replacing the
/// palette's): colour from the palette, including the palette's alpha. A palette is required; an index at or
/// beyond the palette's count is an error.</item>
/// <item>CUSTOM_LSCAPE_R8G8B8: bytes R, G, B → A 255.</item>
/// <item>CUSTOM_RAW_JPEG: the whole source is a JPEG file (StbImageSharp); A 255.</item>
/// <item>DXT1/DXT3/DXT5: standard S3TC via BCnEncoder.Net. DXT1 is decoded with 1-bit alpha as Direct3D does:
/// in a block's 3-colour mode, index 3 is transparent black (0, 0, 0, 0).</item>
/// </list>
/// Other formats (DXT2/4, INDEX32, 10-bit, bump/depth formats, unnamed values) are unsupported.
/// </remarks>
public static class TextureDecoder
{
    /// <summary>Largest width or height accepted (AC textures are at most a few thousand pixels).</summary>
    public const int MaxDimension = 8192;

    /// <summary>
    /// Decodes <paramref name="texture"/>; <paramref name="palette"/> is required for P8, INDEX16 and A8P8 (normally
    /// the one named by <see cref="RenderSurface.DefaultPaletteId"/> or the Surface's OrigPaletteId). For a texture
    /// drawn by a Surface pass <c>TextureDecodeOptions.For(surface)</c> to get the clip-map rule.
    /// </summary>
    public static RgbaImage Decode(RenderSurface texture, Palette? palette = null, TextureDecodeOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(texture);
        return Decode(texture.Id, texture.Width, texture.Height, texture.Format, texture.SourceData, palette, options);
    }

    /// <summary>Decodes raw pixel data; <paramref name="textureId"/> is used only in error messages.</summary>
    public static RgbaImage Decode(uint textureId, int width, int height, PixelFormat format, ReadOnlySpan<byte> source,
        Palette? palette = null, TextureDecodeOptions? options = null)
    {
        options ??= TextureDecodeOptions.Default;
        if (width <= 0 || height <= 0 || width > MaxDimension || height > MaxDimension)
            throw new TextureDecodeException(textureId, format,
                $"size {width}×{height} is outside 1..{MaxDimension} in each dimension");

        if (format == PixelFormat.CustomRawJpeg)
        {
            var jpeg = DecodeJpeg(textureId, width, height, format, source, options);
            if (options.ClipMap) KeyBlack(jpeg.Pixels);
            return jpeg;
        }

        long need = Level0Size(format, width, height)
            ?? throw new TextureDecodeException(textureId, format, "unsupported pixel format");
        bool extraAllowed = IsDxt(format) || !options.Strict;
        if (source.Length < need || (!extraAllowed && source.Length != need))
            throw new TextureDecodeException(textureId, format,
                $"source data is {source.Length} bytes but {width}×{height} needs {(extraAllowed ? "at least " : "")}{need}");
        var src = source[..(int)need];

        if (RequiresPalette(format) && palette == null)
            throw new TextureDecodeException(textureId, format, "this format needs a palette and none was given");

        var dst = new byte[width * height * 4];
        switch (format)
        {
            case PixelFormat.Dxt1:
            case PixelFormat.Dxt3:
            case PixelFormat.Dxt5:
                DecodeDxt(textureId, width, height, format, src, dst);
                break;
            case PixelFormat.P8:
            case PixelFormat.Index16:
            case PixelFormat.A8P8:
                DecodePaletted(textureId, width, format, src, palette!, dst, options);
                break;
            default:
                DecodeDirect(format, src, dst);
                break;
        }
        if (options.ClipMap) KeyBlack(dst);
        return new RgbaImage(width, height, dst);
    }

    /// <summary>
    /// Decodes, or on a <see cref="TextureDecodeException"/> returns the <see cref="CreateFallback"/> checker at
    /// the texture's size (8×8 if that size is itself invalid) and reports the problem in <paramref name="error"/>.
    /// </summary>
    public static RgbaImage DecodeOrFallback(RenderSurface texture, Palette? palette, TextureDecodeOptions? options,
        out TextureDecodeException? error)
    {
        ArgumentNullException.ThrowIfNull(texture);
        try
        {
            error = null;
            return Decode(texture, palette, options);
        }
        catch (TextureDecodeException e)
        {
            error = e;
            bool sizeOk = texture.Width is > 0 and <= MaxDimension && texture.Height is > 0 and <= MaxDimension;
            return sizeOk ? CreateFallback(texture.Width, texture.Height) : CreateFallback(8, 8);
        }
    }

    /// <summary>
    /// A conspicuous "missing texture": opaque magenta (255, 0, 255) and black squares, magenta at the top left.
    /// <paramref name="cellSize"/> ≤ 0 picks about 8 cells across the longer side (at least 1 pixel each).
    /// </summary>
    public static RgbaImage CreateFallback(int width = 2, int height = 2, int cellSize = 0)
    {
        if (width <= 0 || width > MaxDimension) throw new ArgumentOutOfRangeException(nameof(width), width, $"must be 1..{MaxDimension}");
        if (height <= 0 || height > MaxDimension) throw new ArgumentOutOfRangeException(nameof(height), height, $"must be 1..{MaxDimension}");
        int cell = cellSize > 0 ? cellSize : Math.Max(1, Math.Max(width, height) / 8);
        var px = new byte[width * height * 4];
        for (int y = 0; y < height; y++)
        {
            for (int x = 0; x < width; x++)
            {
                int i = ((y * width) + x) * 4;
                bool magenta = ((x / cell) + (y / cell)) % 2 == 0;
                px[i] = magenta ? (byte)255 : (byte)0;
                px[i + 1] = 0;
                px[i + 2] = magenta ? (byte)255 : (byte)0;
                px[i + 3] = 255;
            }
        }
        return new RgbaImage(width, height, px);
    }

    /// <summary>Whether <see cref="Decode(uint, int, int, PixelFormat, ReadOnlySpan{byte}, Palette?, TextureDecodeOptions?)"/> handles this format.</summary>
    public static bool IsSupported(PixelFormat format) => format == PixelFormat.CustomRawJpeg || BytesPerPixel(format) > 0 || IsDxt(format);

    /// <summary>P8, INDEX16 and A8P8 need a palette.</summary>
    public static bool RequiresPalette(PixelFormat format) => format is PixelFormat.P8 or PixelFormat.Index16 or PixelFormat.A8P8;

    /// <summary>
    /// Bytes of level 0 for a width × height texture: w·h·bpp for uncompressed formats,
    /// max(1,⌈w/4⌉)·max(1,⌈h/4⌉)·(8 for DXT1, 16 for DXT3/5). Null for JPEG (any length) and unsupported formats.
    /// </summary>
    public static long? Level0Size(PixelFormat format, int width, int height)
    {
        if (IsDxt(format))
        {
            long blocks = (long)Math.Max(1, (width + 3) / 4) * Math.Max(1, (height + 3) / 4);
            return blocks * (format == PixelFormat.Dxt1 ? 8 : 16);
        }
        int bpp = BytesPerPixel(format);
        return bpp > 0 ? (long)width * height * bpp : null;
    }

    private static bool IsDxt(PixelFormat f) => f is PixelFormat.Dxt1 or PixelFormat.Dxt3 or PixelFormat.Dxt5;

    private static int BytesPerPixel(PixelFormat f) => f switch
    {
        PixelFormat.A8 or PixelFormat.P8 or PixelFormat.L8 or PixelFormat.A4L4 or PixelFormat.CustomLscapeAlpha => 1,
        PixelFormat.R5G6B5 or PixelFormat.X1R5G5B5 or PixelFormat.A1R5G5B5 or PixelFormat.A4R4G4B4 or PixelFormat.X4R4G4B4
            or PixelFormat.A8L8 or PixelFormat.A8P8 or PixelFormat.Index16 => 2,
        PixelFormat.R8G8B8 or PixelFormat.CustomLscapeR8G8B8 => 3,
        PixelFormat.A8R8G8B8 or PixelFormat.X8R8G8B8 or PixelFormat.A8B8G8R8 or PixelFormat.X8B8G8R8 => 4,
        _ => 0,
    };

    private static byte Expand1(int v) => v != 0 ? (byte)255 : (byte)0;
    private static byte Expand4(int v) => (byte)(v * 17);
    private static byte Expand5(int v) => (byte)((v << 3) | (v >> 2));
    private static byte Expand6(int v) => (byte)((v << 2) | (v >> 4));

    private static void DecodeDirect(PixelFormat format, ReadOnlySpan<byte> src, byte[] dst)
    {
        int n = dst.Length / 4;
        for (int p = 0; p < n; p++)
        {
            int o = p * 4;
            byte r, g, b, a;
            switch (format)
            {
                case PixelFormat.R8G8B8:
                    (b, g, r, a) = (src[p * 3], src[(p * 3) + 1], src[(p * 3) + 2], 255);
                    break;
                case PixelFormat.CustomLscapeR8G8B8:
                    (r, g, b, a) = (src[p * 3], src[(p * 3) + 1], src[(p * 3) + 2], 255);
                    break;
                case PixelFormat.A8R8G8B8:
                    (b, g, r, a) = (src[p * 4], src[(p * 4) + 1], src[(p * 4) + 2], src[(p * 4) + 3]);
                    break;
                case PixelFormat.X8R8G8B8:
                    (b, g, r, a) = (src[p * 4], src[(p * 4) + 1], src[(p * 4) + 2], 255);
                    break;
                case PixelFormat.A8B8G8R8:
                    (r, g, b, a) = (src[p * 4], src[(p * 4) + 1], src[(p * 4) + 2], src[(p * 4) + 3]);
                    break;
                case PixelFormat.X8B8G8R8:
                    (r, g, b, a) = (src[p * 4], src[(p * 4) + 1], src[(p * 4) + 2], 255);
                    break;
                case PixelFormat.R5G6B5:
                    {
                        int v = BinaryPrimitives.ReadUInt16LittleEndian(src[(p * 2)..]);
                        (r, g, b, a) = (Expand5(v >> 11), Expand6((v >> 5) & 0x3F), Expand5(v & 0x1F), 255);
                        break;
                    }
                case PixelFormat.X1R5G5B5:
                case PixelFormat.A1R5G5B5:
                    {
                        int v = BinaryPrimitives.ReadUInt16LittleEndian(src[(p * 2)..]);
                        a = format == PixelFormat.A1R5G5B5 ? Expand1(v >> 15) : (byte)255;
                        (r, g, b) = (Expand5((v >> 10) & 0x1F), Expand5((v >> 5) & 0x1F), Expand5(v & 0x1F));
                        break;
                    }
                case PixelFormat.A4R4G4B4:
                case PixelFormat.X4R4G4B4:
                    {
                        int v = BinaryPrimitives.ReadUInt16LittleEndian(src[(p * 2)..]);
                        a = format == PixelFormat.A4R4G4B4 ? Expand4(v >> 12) : (byte)255;
                        (r, g, b) = (Expand4((v >> 8) & 0xF), Expand4((v >> 4) & 0xF), Expand4(v & 0xF));
                        break;
                    }
                case PixelFormat.A8:
                case PixelFormat.CustomLscapeAlpha:
                    (r, g, b, a) = (255, 255, 255, src[p]);
                    break;
                case PixelFormat.L8:
                    (r, g, b, a) = (src[p], src[p], src[p], 255);
                    break;
                case PixelFormat.A8L8:
                    {
                        byte l = src[p * 2];
                        (r, g, b, a) = (l, l, l, src[(p * 2) + 1]);
                        break;
                    }
                case PixelFormat.A4L4:
                    {
                        byte l = Expand4(src[p] & 0xF);
                        (r, g, b, a) = (l, l, l, Expand4(src[p] >> 4));
                        break;
                    }
                default:
                    throw new InvalidOperationException($"no direct decoder for {format}");
            }
            dst[o] = r;
            dst[o + 1] = g;
            dst[o + 2] = b;
            dst[o + 3] = a;
        }
    }

    private static void DecodePaletted(uint id, int width, PixelFormat format, ReadOnlySpan<byte> src, Palette palette,
        byte[] dst, TextureDecodeOptions options)
    {
        var colors = palette.Colors;
        int count = colors.Count;
        int clipBelow = options.ClipMap ? Math.Max(0, options.ClipPaletteIndexCount) : 0;
        int n = dst.Length / 4;
        for (int p = 0; p < n; p++)
        {
            int index;
            int alpha = -1;
            switch (format)
            {
                case PixelFormat.P8:
                    index = src[p];
                    break;
                case PixelFormat.Index16:
                    index = BinaryPrimitives.ReadUInt16LittleEndian(src[(p * 2)..]);
                    break;
                default: // A8P8
                    index = src[p * 2];
                    alpha = src[(p * 2) + 1];
                    break;
            }
            if (index >= count)
                throw new TextureDecodeException(id, format,
                    $"pixel ({p % width}, {p / width}) uses palette index {index} but palette 0x{palette.Id:X8} has {count} colours");
            int o = p * 4;
            if (index < clipBelow)
            {
                dst[o] = dst[o + 1] = dst[o + 2] = dst[o + 3] = 0;
                continue;
            }
            var c = colors[index];
            dst[o] = c.R;
            dst[o + 1] = c.G;
            dst[o + 2] = c.B;
            dst[o + 3] = alpha >= 0 ? (byte)alpha : c.A;
        }
    }

    private static void DecodeDxt(uint id, int width, int height, PixelFormat format, ReadOnlySpan<byte> src, byte[] dst)
    {
        var bc = format switch
        {
            PixelFormat.Dxt1 => CompressionFormat.Bc1WithAlpha,
            PixelFormat.Dxt3 => CompressionFormat.Bc2,
            _ => CompressionFormat.Bc3,
        };
        ColorRgba32[] decoded;
        try
        {
            decoded = new BcDecoder().DecodeRaw(src.ToArray(), width, height, bc);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new TextureDecodeException(id, format, $"the S3TC decoder failed: {e.Message}", e);
        }
        if (decoded.Length != width * height)
            throw new TextureDecodeException(id, format, $"the S3TC decoder returned {decoded.Length} pixels, expected {width * height}");
        for (int p = 0; p < decoded.Length; p++)
        {
            var c = decoded[p];
            int o = p * 4;
            dst[o] = c.r;
            dst[o + 1] = c.g;
            dst[o + 2] = c.b;
            dst[o + 3] = c.a;
        }
    }

    private static RgbaImage DecodeJpeg(uint id, int width, int height, PixelFormat format, ReadOnlySpan<byte> src,
        TextureDecodeOptions options)
    {
        if (src.IsEmpty)
            throw new TextureDecodeException(id, format, "source data is empty, expected a JPEG file");
        ImageResult result;
        try
        {
            result = ImageResult.FromMemory(src.ToArray(), ColorComponents.RedGreenBlueAlpha);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new TextureDecodeException(id, format, $"source data is not a decodable JPEG ({e.Message})", e);
        }
        if (result.Width <= 0 || result.Height <= 0 || result.Width > MaxDimension || result.Height > MaxDimension)
            throw new TextureDecodeException(id, format, $"the JPEG is {result.Width}×{result.Height}, outside 1..{MaxDimension}");
        if (options.Strict && (result.Width != width || result.Height != height))
            throw new TextureDecodeException(id, format,
                $"the JPEG is {result.Width}×{result.Height} but the texture says {width}×{height}");
        if (result.Data.Length != result.Width * result.Height * 4)
            throw new TextureDecodeException(id, format, "the JPEG decoder returned an unexpected amount of data");
        return new RgbaImage(result.Width, result.Height, result.Data);
    }

    /// <summary>Clip-map rule: pixels whose R, G and B are all zero become fully transparent.</summary>
    private static void KeyBlack(byte[] px)
    {
        for (int o = 0; o < px.Length; o += 4)
        {
            if (px[o] == 0 && px[o + 1] == 0 && px[o + 2] == 0)
                px[o + 3] = 0;
        }
    }
}
