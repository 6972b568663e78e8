using BCnEncoder.Encoder;
using BCnEncoder.Shared;
using CsCheck;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using StbImageWriteSharp;
using Xunit;
using PixelFormat = Lintel.Dat.Records.PixelFormat;

namespace Lintel.Dat.Tests;

public class TextureTests
{
    private const uint TexId = 0x06000ABC;

    private static RenderSurface Tex(PixelFormat format, int width, int height, params byte[] data) =>
        new() { Id = TexId, Width = width, Height = height, Format = format, SourceData = data };

    private static Palette Pal(params uint[] argb) => new() { Id = 0x04000777, Colors = argb.Select(v => new ColorArgb(v)).ToList() };

    /// <summary>The decoded image as (R, G, B, A) tuples, row-major.</summary>
    private static (byte, byte, byte, byte)[] Px(RgbaImage img)
    {
        var r = new (byte, byte, byte, byte)[img.Width * img.Height];
        for (int i = 0; i < r.Length; i++)
            r[i] = (img.Pixels[i * 4], img.Pixels[(i * 4) + 1], img.Pixels[(i * 4) + 2], img.Pixels[(i * 4) + 3]);
        return r;
    }

    private static void AssertPixels(RgbaImage img, int w, int h, params (byte, byte, byte, byte)[] expected)
    {
        Assert.Equal(w, img.Width);
        Assert.Equal(h, img.Height);
        Assert.Equal(w * h * 4, img.Pixels.Length);
        Assert.Equal(expected, Px(img));
    }

    private static TextureDecodeException AssertDecodeError(RenderSurface t, Palette? pal = null, TextureDecodeOptions? opt = null)
    {
        var e = Assert.Throws<TextureDecodeException>(() => TextureDecoder.Decode(t, pal, opt));
        Assert.Equal(t.Id, e.TextureId);
        Assert.Equal(t.Format, e.Format);
        Assert.Contains($"0x{t.Id:X8}", e.Message, StringComparison.Ordinal);
        return e;
    }

    // ---------------------------------------------------------------- uncompressed formats

    [Fact]
    public void R8G8B8_IsStoredBgr()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.R8G8B8, 2, 1, 1, 2, 3, 4, 5, 6));
        AssertPixels(img, 2, 1, (3, 2, 1, 255), (6, 5, 4, 255));
    }

    [Fact]
    public void A8R8G8B8_IsStoredBgra()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.A8R8G8B8, 1, 2, 0x10, 0x20, 0x30, 0x40, 0xAA, 0xBB, 0xCC, 0x00));
        AssertPixels(img, 1, 2, (0x30, 0x20, 0x10, 0x40), (0xCC, 0xBB, 0xAA, 0x00));
    }

    [Fact]
    public void X8R8G8B8_IgnoresFourthByte()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.X8R8G8B8, 1, 1, 0x10, 0x20, 0x30, 0x00));
        AssertPixels(img, 1, 1, (0x30, 0x20, 0x10, 255));
    }

    [Fact]
    public void A8B8G8R8_AndX8B8G8R8_AreStoredRgba()
    {
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.A8B8G8R8, 1, 1, 1, 2, 3, 4)), 1, 1, (1, 2, 3, 4));
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.X8B8G8R8, 1, 1, 1, 2, 3, 4)), 1, 1, (1, 2, 3, 255));
    }

    [Fact]
    public void R5G6B5_WidensByBitReplication()
    {
        // 0xF800 red, 0x07E0 green, 0x001F blue, 0x8410 = (16, 32, 16) -> (132, 130, 132).
        var img = TextureDecoder.Decode(Tex(PixelFormat.R5G6B5, 2, 2, 0x00, 0xF8, 0xE0, 0x07, 0x1F, 0x00, 0x10, 0x84));
        AssertPixels(img, 2, 2, (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (132, 130, 132, 255));
    }

    [Fact]
    public void X1R5G5B5_AndA1R5G5B5()
    {
        // 0x7C00 = red with alpha bit clear; 0x801F = blue with alpha bit set; 0x0421 = (1,1,1) -> 8.
        byte[] data = [0x00, 0x7C, 0x1F, 0x80, 0x21, 0x04];
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.X1R5G5B5, 3, 1, data)), 3, 1,
            (255, 0, 0, 255), (0, 0, 255, 255), (8, 8, 8, 255));
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.A1R5G5B5, 3, 1, data)), 3, 1,
            (255, 0, 0, 0), (0, 0, 255, 255), (8, 8, 8, 0));
    }

    [Fact]
    public void A4R4G4B4_AndX4R4G4B4()
    {
        // 0xF840: A 15, R 8, G 4, B 0. 0x0FFF: A 0, white. 0x7123: A 7, R 1, G 2, B 3.
        byte[] data = [0x40, 0xF8, 0xFF, 0x0F, 0x23, 0x71];
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.A4R4G4B4, 3, 1, data)), 3, 1,
            (136, 68, 0, 255), (255, 255, 255, 0), (17, 34, 51, 119));
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.X4R4G4B4, 3, 1, data)), 3, 1,
            (136, 68, 0, 255), (255, 255, 255, 255), (17, 34, 51, 255));
    }

    [Theory]
    [InlineData(PixelFormat.A8)]
    [InlineData(PixelFormat.CustomLscapeAlpha)]
    public void AlphaOnlyFormats_AreWhiteWithStoredAlpha(PixelFormat format)
    {
        var img = TextureDecoder.Decode(Tex(format, 3, 1, 0x00, 0x80, 0xFF));
        AssertPixels(img, 3, 1, (255, 255, 255, 0), (255, 255, 255, 128), (255, 255, 255, 255));
    }

    [Fact]
    public void LuminanceFormats()
    {
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.L8, 2, 1, 0x40, 0xFF)), 2, 1, (64, 64, 64, 255), (255, 255, 255, 255));
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.A8L8, 1, 1, 0x40, 0x80)), 1, 1, (64, 64, 64, 128));
        AssertPixels(TextureDecoder.Decode(Tex(PixelFormat.A4L4, 1, 1, 0x8F)), 1, 1, (255, 255, 255, 136));
    }

    [Fact]
    public void CustomLscapeR8G8B8_IsStoredRgb()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.CustomLscapeR8G8B8, 2, 1, 1, 2, 3, 250, 251, 252));
        AssertPixels(img, 2, 1, (1, 2, 3, 255), (250, 251, 252, 255));
    }

    [Fact]
    public void RowsAreTopFirst()
    {
        // 2×2 L8: first stored row is y = 0.
        var img = TextureDecoder.Decode(Tex(PixelFormat.L8, 2, 2, 10, 20, 30, 40));
        Assert.Equal((10, 10, 10, 255), img.GetPixel(0, 0));
        Assert.Equal((20, 20, 20, 255), img.GetPixel(1, 0));
        Assert.Equal((30, 30, 30, 255), img.GetPixel(0, 1));
        Assert.Equal((40, 40, 40, 255), img.GetPixel(1, 1));
        Assert.Equal(8, img.Stride);
    }

    [Fact]
    public void A8R8G8B8_MatchesSwizzleForRandomImages()
    {
        Gen.Select(Gen.Int[1, 9], Gen.Int[1, 9])
            .SelectMany((w, h) => Gen.Byte.Array[w * h * 4].Select(bytes => (w, h, bytes)))
            .Sample((w, h, bytes) =>
            {
                var img = TextureDecoder.Decode(Tex(PixelFormat.A8R8G8B8, w, h, bytes));
                for (int i = 0; i < w * h; i++)
                {
                    Assert.Equal(bytes[(i * 4) + 2], img.Pixels[i * 4]);
                    Assert.Equal(bytes[(i * 4) + 1], img.Pixels[(i * 4) + 1]);
                    Assert.Equal(bytes[i * 4], img.Pixels[(i * 4) + 2]);
                    Assert.Equal(bytes[(i * 4) + 3], img.Pixels[(i * 4) + 3]);
                }
            }, iter: 200);
    }

    // ---------------------------------------------------------------- palette formats

    [Fact]
    public void P8_GoesThroughPaletteIncludingItsAlpha()
    {
        var pal = Pal(0xFF112233, 0xFFFFFFFF, 0x80445566);
        var img = TextureDecoder.Decode(Tex(PixelFormat.P8, 2, 1, 0, 2), pal);
        AssertPixels(img, 2, 1, (0x11, 0x22, 0x33, 0xFF), (0x44, 0x55, 0x66, 0x80));
    }

    [Fact]
    public void Index16_IsLittleEndianIndex()
    {
        var colors = new uint[300];
        colors[1] = 0xFF010203;
        colors[256] = 0xFFA0B0C0;
        colors[299] = 0x7F0A0B0C;
        var img = TextureDecoder.Decode(Tex(PixelFormat.Index16, 3, 1, 0x01, 0x00, 0x00, 0x01, 0x2B, 0x01), Pal(colors));
        AssertPixels(img, 3, 1, (1, 2, 3, 255), (0xA0, 0xB0, 0xC0, 255), (0x0A, 0x0B, 0x0C, 0x7F));
    }

    [Fact]
    public void A8P8_TakesAlphaFromThePixel()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.A8P8, 1, 1, 0x01, 0x40), Pal(0, 0xFF102030));
        AssertPixels(img, 1, 1, (0x10, 0x20, 0x30, 0x40));
    }

    [Fact]
    public void PaletteIndexOutOfRange_IsTypedErrorWithId()
    {
        var e = AssertDecodeError(Tex(PixelFormat.P8, 2, 2, 0, 1, 2, 3), Pal(0xFF000000, 0xFF000000, 0xFF000000));
        Assert.Contains("index 3", e.Message, StringComparison.Ordinal);
        Assert.Contains("(1, 1)", e.Message, StringComparison.Ordinal);
        Assert.Contains("0x04000777", e.Message, StringComparison.Ordinal);

        var e16 = AssertDecodeError(Tex(PixelFormat.Index16, 1, 1, 0x00, 0x01), Pal(new uint[256]));
        Assert.Contains("index 256", e16.Message, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(PixelFormat.P8)]
    [InlineData(PixelFormat.Index16)]
    [InlineData(PixelFormat.A8P8)]
    public void PaletteFormatsWithoutPalette_AreTypedErrors(PixelFormat format)
    {
        var t = Tex(format, 1, 1, format == PixelFormat.P8 ? [0] : [0, 0]);
        var e = AssertDecodeError(t);
        Assert.Contains("palette", e.Problem, StringComparison.Ordinal);
        Assert.True(TextureDecoder.RequiresPalette(format));
    }

    // ---------------------------------------------------------------- DXT

    // DXT1 colour block: c0 = 0xF800 (red), c1 = 0x001F (blue) so c0 > c1 (4-colour mode). Index rows, 2 bits per
    // pixel, pixel x in bits 2x..2x+1: row 0 = 0xE4 = indices 0,1,2,3; rows 1..3 all index 0.
    private static readonly byte[] Dxt1RedBlue = [0x00, 0xF8, 0x1F, 0x00, 0xE4, 0x00, 0x00, 0x00];

    [Fact]
    public void Dxt1_FourColourBlock()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.Dxt1, 4, 4, Dxt1RedBlue));
        Assert.Equal((255, 0, 0, 255), img.GetPixel(0, 0));
        Assert.Equal((0, 0, 255, 255), img.GetPixel(1, 0));
        AssertClose((170, 0, 85, 255), img.GetPixel(2, 0), 2);
        AssertClose((85, 0, 170, 255), img.GetPixel(3, 0), 2);
        for (int y = 1; y < 4; y++)
            for (int x = 0; x < 4; x++)
                Assert.Equal((255, 0, 0, 255), img.GetPixel(x, y));
    }

    [Fact]
    public void Dxt1_ThreeColourModeIndex3IsTransparentBlack()
    {
        // c0 = 0x001F <= c1 = 0xF800: 3-colour mode; row 0 indices 3,0,1,2 = 0b10_01_00_11 = 0x93.
        byte[] block = [0x1F, 0x00, 0x00, 0xF8, 0x93, 0x00, 0x00, 0x00];
        var img = TextureDecoder.Decode(Tex(PixelFormat.Dxt1, 4, 4, block));
        Assert.Equal((0, 0, 0, 0), img.GetPixel(0, 0));
        Assert.Equal((0, 0, 255, 255), img.GetPixel(1, 0));
        Assert.Equal((255, 0, 0, 255), img.GetPixel(2, 0));
        AssertClose((128, 0, 128, 255), img.GetPixel(3, 0), 2);
    }

    [Fact]
    public void Dxt3_ExplicitAlpha()
    {
        // Alpha: 4 bits per pixel, low nibble first. Row 0 = 0xF0, 0x8F -> alphas 0, 15, 15, 8 (-> 0, 255, 255, 136).
        // Colour: c0 = white, c1 = black, all indices 0.
        byte[] block = [0xF0, 0x8F, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00];
        var img = TextureDecoder.Decode(Tex(PixelFormat.Dxt3, 4, 4, block));
        Assert.Equal((255, 255, 255, 0), img.GetPixel(0, 0));
        Assert.Equal((255, 255, 255, 255), img.GetPixel(1, 0));
        Assert.Equal((255, 255, 255, 255), img.GetPixel(2, 0));
        Assert.Equal((255, 255, 255, 136), img.GetPixel(3, 0));
        Assert.Equal((255, 255, 255, 255), img.GetPixel(3, 3));
    }

    [Fact]
    public void Dxt5_InterpolatedAlpha()
    {
        // a0 = 255, a1 = 0; 3-bit indices, pixel 0 in the lowest bits: pixel 0 -> index 1 (a1 = 0), the rest index 0.
        // Colour block: c0 = 0x07E0 (green), c1 = 0, all indices 0.
        byte[] block = [0xFF, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x07, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00];
        var img = TextureDecoder.Decode(Tex(PixelFormat.Dxt5, 4, 4, block));
        Assert.Equal((0, 255, 0, 0), img.GetPixel(0, 0));
        Assert.Equal((0, 255, 0, 255), img.GetPixel(1, 0));
        Assert.Equal((0, 255, 0, 255), img.GetPixel(3, 3));
    }

    [Theory]
    [InlineData(PixelFormat.Dxt1, CompressionFormat.Bc1)]
    [InlineData(PixelFormat.Dxt3, CompressionFormat.Bc2)]
    [InlineData(PixelFormat.Dxt5, CompressionFormat.Bc3)]
    public void Dxt_EncodedByBcnEncoder_DecodesClose(PixelFormat format, CompressionFormat bc)
    {
        // 8×8 image of four solid 4×4 blocks: each block compresses almost exactly.
        const int w = 8, h = 8;
        (byte R, byte G, byte B, byte A)[] blockColours = [(200, 40, 16, 255), (16, 200, 80, 255), (60, 60, 220, 255), (240, 240, 0, 255)];
        if (format != PixelFormat.Dxt1)
            blockColours[3].A = 119;
        var rgba = new byte[w * h * 4];
        for (int y = 0; y < h; y++)
        {
            for (int x = 0; x < w; x++)
            {
                var c = blockColours[((y / 4) * 2) + (x / 4)];
                int o = ((y * w) + x) * 4;
                (rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]) = c;
            }
        }
        var encoder = new BcEncoder(bc);
        encoder.OutputOptions.GenerateMipMaps = false;
        encoder.OutputOptions.Quality = CompressionQuality.BestQuality;
        var levels = encoder.EncodeToRawBytes(rgba, w, h, BCnEncoder.Encoder.PixelFormat.Rgba32);
        Assert.Equal(TextureDecoder.Level0Size(format, w, h), levels[0].Length);

        var img = TextureDecoder.Decode(Tex(format, w, h, levels[0]));
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                AssertClose(blockColours[((y / 4) * 2) + (x / 4)], img.GetPixel(x, y), 8);
    }

    [Fact]
    public void Dxt_NonMultipleOfFourSizesAndMipData()
    {
        // 5×3 needs 2×1 blocks = 16 bytes for DXT1.
        var two = Dxt1RedBlue.Concat(Dxt1RedBlue).ToArray();
        var img = TextureDecoder.Decode(Tex(PixelFormat.Dxt1, 5, 3, two));
        Assert.Equal(5, img.Width);
        Assert.Equal(3, img.Height);
        Assert.Equal((255, 0, 0, 255), img.GetPixel(4, 0)); // first pixel of the second block
        Assert.Equal((0, 0, 255, 255), img.GetPixel(1, 0));

        // Extra bytes after level 0 (mip levels) are ignored.
        var withMips = two.Concat(Dxt1RedBlue).ToArray();
        Assert.Equal(Px(img), Px(TextureDecoder.Decode(Tex(PixelFormat.Dxt1, 5, 3, withMips))));

        // 1×1 still needs a whole block.
        Assert.Equal((255, 0, 0, 255), TextureDecoder.Decode(Tex(PixelFormat.Dxt1, 1, 1, Dxt1RedBlue)).GetPixel(0, 0));
        Assert.Equal(8, TextureDecoder.Level0Size(PixelFormat.Dxt1, 1, 1));
        Assert.Equal(16, TextureDecoder.Level0Size(PixelFormat.Dxt5, 2, 2));
        Assert.Equal(64 * 16, TextureDecoder.Level0Size(PixelFormat.Dxt3, 32, 32));
    }

    [Fact]
    public void Dxt_ShortSourceIsTypedError()
    {
        var e = AssertDecodeError(Tex(PixelFormat.Dxt1, 5, 3, Dxt1RedBlue.Concat(new byte[7]).ToArray()));
        Assert.Contains("15 bytes", e.Problem, StringComparison.Ordinal);
        Assert.Contains("at least 16", e.Problem, StringComparison.Ordinal);
        Assert.Contains("Dxt1", e.Message, StringComparison.Ordinal);
        AssertDecodeError(Tex(PixelFormat.Dxt5, 4, 4, new byte[15]));
    }

    // ---------------------------------------------------------------- JPEG

    private static byte[] MakeJpeg(int w, int h, byte r, byte g, byte b)
    {
        var rgb = new byte[w * h * 3];
        for (int i = 0; i < w * h; i++)
            (rgb[i * 3], rgb[(i * 3) + 1], rgb[(i * 3) + 2]) = (r, g, b);
        using var ms = new MemoryStream();
        new ImageWriter().WriteJpg(rgb, w, h, StbImageWriteSharp.ColorComponents.RedGreenBlue, ms, 95);
        return ms.ToArray();
    }

    [Fact]
    public void Jpeg_DecodesToOpaqueRgba()
    {
        var jpeg = MakeJpeg(16, 8, 200, 40, 90);
        var img = TextureDecoder.Decode(Tex(PixelFormat.CustomRawJpeg, 16, 8, jpeg));
        Assert.Equal(16, img.Width);
        Assert.Equal(8, img.Height);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 16; x++)
                AssertClose((200, 40, 90, 255), img.GetPixel(x, y), 6);
    }

    [Fact]
    public void Jpeg_SizeMismatchIsErrorUnlessLenient()
    {
        var t = Tex(PixelFormat.CustomRawJpeg, 32, 32, MakeJpeg(16, 8, 10, 20, 30));
        var e = AssertDecodeError(t);
        Assert.Contains("16×8", e.Problem, StringComparison.Ordinal);
        var img = TextureDecoder.Decode(t, null, new TextureDecodeOptions { Strict = false });
        Assert.Equal((16, 8), (img.Width, img.Height));
    }

    [Fact]
    public void Jpeg_GarbageOrEmptyIsTypedError()
    {
        var e = AssertDecodeError(Tex(PixelFormat.CustomRawJpeg, 4, 4, 1, 2, 3, 4, 5));
        Assert.NotNull(e.InnerException);
        AssertDecodeError(Tex(PixelFormat.CustomRawJpeg, 4, 4));
    }

    // ---------------------------------------------------------------- clip maps

    [Fact]
    public void ClipMap_PureBlackBecomesTransparent()
    {
        // Opaque black, near-black (1,0,0), opaque white, semi-transparent black.
        var t = Tex(PixelFormat.A8R8G8B8, 4, 1, 0, 0, 0, 255, 0, 0, 1, 255, 255, 255, 255, 255, 0, 0, 0, 100);
        AssertPixels(TextureDecoder.Decode(t), 4, 1, (0, 0, 0, 255), (1, 0, 0, 255), (255, 255, 255, 255), (0, 0, 0, 100));
        AssertPixels(TextureDecoder.Decode(t, null, new TextureDecodeOptions { ClipMap = true }), 4, 1,
            (0, 0, 0, 0), (1, 0, 0, 255), (255, 255, 255, 255), (0, 0, 0, 0));
    }

    [Fact]
    public void ClipMap_FollowsSurfaceFlag()
    {
        var clip = new Surface { Type = SurfaceType.Base1ClipMap };
        var plain = new Surface { Type = SurfaceType.Base1Image };
        Assert.True(TextureDecodeOptions.For(clip).ClipMap);
        Assert.False(TextureDecodeOptions.For(plain).ClipMap);

        // DXT1 with c0 = black, c1 = white, row 0 indices 0,1,0,1 (0b01_00_01_00 = 0x44).
        byte[] block = [0x00, 0x00, 0xFF, 0xFF, 0x44, 0x44, 0x44, 0x44];
        var t = Tex(PixelFormat.Dxt1, 4, 4, block);
        var keyed = TextureDecoder.Decode(t, null, TextureDecodeOptions.For(clip));
        Assert.Equal((0, 0, 0, 0), keyed.GetPixel(0, 0));
        Assert.Equal((255, 255, 255, 255), keyed.GetPixel(1, 0));
        Assert.Equal((0, 0, 0, 255), TextureDecoder.Decode(t, null, TextureDecodeOptions.For(plain)).GetPixel(0, 0));
    }

    [Fact]
    public void ClipMap_PaletteLowIndicesAndBlackAreTransparent()
    {
        var colors = Enumerable.Repeat(0xFFC08040u, 10).ToArray();
        colors[9] = 0xFF000000; // black at an index >= 8
        var pal = Pal(colors);
        var t = Tex(PixelFormat.P8, 4, 1, 0, 7, 8, 9);
        AssertPixels(TextureDecoder.Decode(t, pal), 4, 1,
            (0xC0, 0x80, 0x40, 255), (0xC0, 0x80, 0x40, 255), (0xC0, 0x80, 0x40, 255), (0, 0, 0, 255));
        AssertPixels(TextureDecoder.Decode(t, pal, new TextureDecodeOptions { ClipMap = true }), 4, 1,
            (0, 0, 0, 0), (0, 0, 0, 0), (0xC0, 0x80, 0x40, 255), (0, 0, 0, 0));
        AssertPixels(TextureDecoder.Decode(t, pal, new TextureDecodeOptions { ClipMap = true, ClipPaletteIndexCount = 0 }), 4, 1,
            (0xC0, 0x80, 0x40, 255), (0xC0, 0x80, 0x40, 255), (0xC0, 0x80, 0x40, 255), (0, 0, 0, 0));
    }

    // ---------------------------------------------------------------- sizes, formats, errors

    [Theory]
    [InlineData(0, 4)]
    [InlineData(4, 0)]
    [InlineData(-1, 4)]
    [InlineData(4, -8)]
    [InlineData(8193, 1)]
    [InlineData(1, 8193)]
    public void BadSizes_AreTypedErrors(int w, int h)
    {
        var e = AssertDecodeError(Tex(PixelFormat.A8, w, h, new byte[16]));
        Assert.Contains($"{w}×{h}", e.Problem, StringComparison.Ordinal);
    }

    [Fact]
    public void MaxDimensionIsAccepted()
    {
        var img = TextureDecoder.Decode(Tex(PixelFormat.A8, TextureDecoder.MaxDimension, 1, new byte[TextureDecoder.MaxDimension]));
        Assert.Equal(TextureDecoder.MaxDimension, img.Width);
    }

    [Fact]
    public void UncompressedLength_MustMatchUnlessLenient()
    {
        var shortT = Tex(PixelFormat.R8G8B8, 2, 2, new byte[11]);
        var e = AssertDecodeError(shortT);
        Assert.Contains("11 bytes", e.Problem, StringComparison.Ordinal);
        Assert.Contains("needs 12", e.Problem, StringComparison.Ordinal);
        AssertDecodeError(shortT, null, new TextureDecodeOptions { Strict = false });

        var longT = Tex(PixelFormat.R8G8B8, 2, 2, new byte[13]);
        AssertDecodeError(longT);
        Assert.Equal(2, TextureDecoder.Decode(longT, null, new TextureDecodeOptions { Strict = false }).Width);
    }

    [Theory]
    [InlineData(0x32545844u)] // DXT2
    [InlineData(0x66u)] // INDEX32
    [InlineData(0u)]
    [InlineData(0x12345u)] // not a named format
    public void UnsupportedFormats_AreTypedErrors(uint raw)
    {
        var format = (PixelFormat)raw;
        Assert.False(TextureDecoder.IsSupported(format));
        var e = AssertDecodeError(Tex(format, 1, 1, 0, 0, 0, 0));
        Assert.Contains("unsupported", e.Problem, StringComparison.Ordinal);
        if (!Enum.IsDefined(format))
            Assert.Contains("unknown format 0x00012345", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void EveryNamedSupportedFormatDecodes()
    {
        PixelFormat[] required =
        [
            PixelFormat.Dxt1, PixelFormat.Dxt3, PixelFormat.Dxt5, PixelFormat.P8, PixelFormat.Index16, PixelFormat.R8G8B8,
            PixelFormat.A8R8G8B8, PixelFormat.X8R8G8B8, PixelFormat.R5G6B5, PixelFormat.A4R4G4B4, PixelFormat.A8,
            PixelFormat.L8, PixelFormat.A8L8, PixelFormat.CustomLscapeR8G8B8, PixelFormat.CustomLscapeAlpha,
            PixelFormat.CustomRawJpeg,
        ];
        foreach (var f in required)
            Assert.True(TextureDecoder.IsSupported(f), f.ToString());

        var pal = Pal(new uint[256]);
        foreach (var f in Enum.GetValues<PixelFormat>().Where(TextureDecoder.IsSupported))
        {
            var data = f == PixelFormat.CustomRawJpeg ? MakeJpeg(4, 4, 1, 2, 3) : new byte[TextureDecoder.Level0Size(f, 4, 4)!.Value];
            var img = TextureDecoder.Decode(Tex(f, 4, 4, data), pal);
            Assert.Equal(64, img.Pixels.Length);
        }
    }

    [Fact]
    public void DecodeFromRecordBytes_EndToEnd()
    {
        // A P8 RenderSurface record and its Palette record, parsed then decoded.
        var texBytes = Convert.FromHexString("BC0A0006" + "00000000" + "02000000" + "01000000" + "29000000" + "02000000" + "0100" + "77070004");
        var palBytes = Convert.FromHexString("77070004" + "02000000" + "FF0000FF" + "00FF00FF");
        var tex = DatRecord.Parse<RenderSurface>(texBytes, TexId);
        var pal = DatRecord.Parse<Palette>(palBytes, 0x04000777);
        Assert.Equal(pal.Id, tex.DefaultPaletteId);
        // Indices 1, 0; colour 0 is stored FF 00 00 FF (blue), colour 1 is 00 FF 00 FF (green).
        AssertPixels(TextureDecoder.Decode(tex, pal), 2, 1, (0, 255, 0, 255), (0, 0, 255, 255));
    }

    // ---------------------------------------------------------------- fallback

    [Fact]
    public void Fallback_IsMagentaBlackChecker()
    {
        var small = TextureDecoder.CreateFallback();
        AssertPixels(small, 2, 2, (255, 0, 255, 255), (0, 0, 0, 255), (0, 0, 0, 255), (255, 0, 255, 255));

        var big = TextureDecoder.CreateFallback(16, 16);
        Assert.Equal((255, 0, 255, 255), big.GetPixel(0, 0));
        Assert.Equal((255, 0, 255, 255), big.GetPixel(1, 1));
        Assert.Equal((0, 0, 0, 255), big.GetPixel(2, 0));
        Assert.Equal((255, 0, 255, 255), big.GetPixel(2, 2));

        var cells = TextureDecoder.CreateFallback(3, 1, cellSize: 1);
        AssertPixels(cells, 3, 1, (255, 0, 255, 255), (0, 0, 0, 255), (255, 0, 255, 255));

        Assert.Throws<ArgumentOutOfRangeException>(() => TextureDecoder.CreateFallback(0, 4));
        Assert.Throws<ArgumentOutOfRangeException>(() => TextureDecoder.CreateFallback(4, TextureDecoder.MaxDimension + 1));
    }

    [Fact]
    public void DecodeOrFallback_ReportsErrorAndDrawsChecker()
    {
        var bad = Tex(PixelFormat.P8, 4, 2, new byte[8]);
        var img = TextureDecoder.DecodeOrFallback(bad, null, null, out var error);
        Assert.NotNull(error);
        Assert.Equal(TexId, error.TextureId);
        Assert.Equal((4, 2), (img.Width, img.Height));
        Assert.Equal((255, 0, 255, 255), img.GetPixel(0, 0));

        var badSize = Tex(PixelFormat.A8, 0, 0);
        var img2 = TextureDecoder.DecodeOrFallback(badSize, null, null, out var error2);
        Assert.NotNull(error2);
        Assert.Equal((8, 8), (img2.Width, img2.Height));

        var good = TextureDecoder.DecodeOrFallback(Tex(PixelFormat.L8, 1, 1, 7), null, null, out var none);
        Assert.Null(none);
        Assert.Equal((7, 7, 7, 255), good.GetPixel(0, 0));
    }

    [Fact]
    public void RgbaImage_ValidatesItsArguments()
    {
        Assert.Throws<ArgumentException>(() => new RgbaImage(2, 2, new byte[15]));
        Assert.Throws<ArgumentOutOfRangeException>(() => new RgbaImage(0, 2));
        var img = new RgbaImage(2, 1);
        img.SetPixel(1, 0, 1, 2, 3, 4);
        Assert.Equal((1, 2, 3, 4), img.GetPixel(1, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => img.GetPixel(2, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => img.GetPixel(0, -1));
    }

    private static void AssertClose((byte R, byte G, byte B, byte A) expected, (byte R, byte G, byte B, byte A) actual, int tolerance)
    {
        bool ok = Math.Abs(expected.R - actual.R) <= tolerance && Math.Abs(expected.G - actual.G) <= tolerance
            && Math.Abs(expected.B - actual.B) <= tolerance && Math.Abs(expected.A - actual.A) <= tolerance;
        Assert.True(ok, $"expected {expected} ± {tolerance}, got {actual}");
    }
}
