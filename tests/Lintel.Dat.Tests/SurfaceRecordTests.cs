using System.Text.Json;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

public class SurfaceRecordTests
{
    private static byte[] Hex(string s) => Convert.FromHexString(s.Replace(" ", "", StringComparison.Ordinal));

    private static void AssertEveryPrefixThrows<T>(byte[] bytes, uint id)
        where T : IDatRecord<T>
    {
        for (int n = 0; n < bytes.Length; n++)
        {
            var prefix = bytes[..n];
            Assert.Throws<DatFormatException>(() => DatRecord.Parse<T>(prefix, id));
        }
    }

    // Surface, textured branch: flags 0x00000006 (Base1Image | Base1ClipMap), texture 0x05001234, palette 0x04000AB0,
    // translucency 0.25, luminosity 0.5, diffuse 1.0.
    private static readonly byte[] TexturedSurface = Hex(
        "06000000" + "34120005" + "B00A0004" + "0000803E" + "0000003F" + "0000803F");

    // Surface, colour branch: flags 0x00000011 (Base1Solid | Translucent), colour bytes B,G,R,A = 10 20 30 FF
    // (0xFF302010), translucency 0, luminosity 0, diffuse 0.75.
    private static readonly byte[] SolidSurface = Hex(
        "11000000" + "102030FF" + "00000000" + "00000000" + "0000403F");

    [Fact]
    public void Surface_TexturedBranch_ReadsIdsAndRoundTrips()
    {
        var s = RoundTrip.AssertByteExact<Surface>(TexturedSurface, 0x08000123);
        Assert.Equal(0x08000123u, s.Id);
        Assert.Equal(6u, s.TypeFlags);
        Assert.Equal(SurfaceType.Base1Image | SurfaceType.Base1ClipMap, s.Type);
        Assert.True(s.HasTexture);
        Assert.True(s.IsClipMap);
        Assert.Equal(0x05001234u, s.OrigTextureId);
        Assert.Equal(0x04000AB0u, s.OrigPaletteId);
        Assert.Equal(0.25f, s.Translucency);
        Assert.Equal(0.5f, s.Luminosity);
        Assert.Equal(1.0f, s.Diffuse);
    }

    [Fact]
    public void Surface_ClipMapFlagAloneSelectsTextureBranch()
    {
        var bytes = (byte[])TexturedSurface.Clone();
        bytes[0] = 0x04;
        var s = RoundTrip.AssertByteExact<Surface>(bytes, 0x08000001);
        Assert.True(s.HasTexture);
        Assert.Equal(0x05001234u, s.OrigTextureId);
    }

    [Fact]
    public void Surface_ColourBranch_ReadsColourAndRoundTrips()
    {
        var s = RoundTrip.AssertByteExact<Surface>(SolidSurface, 0x08000456);
        Assert.Equal(0x08000456u, s.Id);
        Assert.False(s.HasTexture);
        Assert.False(s.IsClipMap);
        Assert.Equal(SurfaceType.Base1Solid | SurfaceType.Translucent, s.Type);
        Assert.Equal(0xFF302010u, s.Color.Value);
        Assert.Equal((byte)0x30, s.Color.R);
        Assert.Equal((byte)0x20, s.Color.G);
        Assert.Equal((byte)0x10, s.Color.B);
        Assert.Equal((byte)0xFF, s.Color.A);
        Assert.Equal(0.75f, s.Diffuse);
        Assert.Equal(0u, s.OrigTextureId);
    }

    [Fact]
    public void Surface_UnknownFlagBitsSurviveRoundTrip()
    {
        var bytes = (byte[])SolidSurface.Clone();
        bytes[1] = 0x08; // 0x00000811: bit 0x800 is not a named flag
        bytes[3] = 0x01; // and 0x01000000 neither
        var s = RoundTrip.AssertByteExact<Surface>(bytes, 0x08000002);
        Assert.Equal(0x01000811u, s.TypeFlags);
    }

    [Fact]
    public void Surface_EveryPrefixThrows()
    {
        AssertEveryPrefixThrows<Surface>(TexturedSurface, 0x08000123);
        AssertEveryPrefixThrows<Surface>(SolidSurface, 0x08000456);
    }

    [Fact]
    public void Surface_TrailingBytesAreRejected()
    {
        var bytes = SolidSurface.Concat(new byte[] { 0 }).ToArray();
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<Surface>(bytes, 0x08000456));
    }

    [Fact]
    public void Surface_BuiltInCode_IsStable()
    {
        var s = new Surface
        {
            Id = 0x08000777,
            Type = SurfaceType.Base1Image | SurfaceType.Alpha,
            OrigTextureId = 0x05000001,
            OrigPaletteId = 0,
            Translucency = 0.5f,
        };
        var back = RoundTrip.AssertStable(s);
        Assert.Equal(s.OrigTextureId, back.OrigTextureId);
        Assert.Equal(24, DatRecord.ToBytes(s).Length);
    }

    // SurfaceTexture 0x05001234: DataCategory 0, type 2 (Texture2D), count 2 at payload offset 9 (unaligned),
    // ids 0x06001111, 0x06002222. 21 bytes, no padding.
    private static readonly byte[] SurfaceTextureBytes = Hex(
        "34120005" + "00000000" + "02" + "02000000" + "11110006" + "22220006");

    [Fact]
    public void SurfaceTexture_UnalignedCount_ReadsAndRoundTrips()
    {
        Assert.Equal(21, SurfaceTextureBytes.Length);
        var t = RoundTrip.AssertByteExact<SurfaceTexture>(SurfaceTextureBytes, 0x05001234);
        Assert.Equal(0x05001234u, t.Id);
        Assert.Equal(0u, t.DataCategory);
        Assert.Equal(SurfaceTextureType.Texture2D, t.TextureType);
        Assert.Equal(new uint[] { 0x06001111, 0x06002222 }, t.RenderSurfaceIds);
        Assert.False(t.IsRenderTexture);
    }

    [Fact]
    public void SurfaceTexture_CountIsReadFromOffsetNine()
    {
        // Count 1 at offset 9, then one id 0x11000000. A reader that padded to offset 12 before the count would
        // read a count of 0 there and leave four bytes unread.
        var bytes = Hex("34120005" + "07000000" + "05" + "01000000" + "00000011");
        var t = RoundTrip.AssertByteExact<SurfaceTexture>(bytes, 0x05001234);
        Assert.Equal(7u, t.DataCategory);
        Assert.Equal(SurfaceTextureType.Movie2D, t.TextureType);
        Assert.Equal(new uint[] { 0x11000000 }, t.RenderSurfaceIds);
    }

    [Fact]
    public void SurfaceTexture_ServesRenderTextureToo()
    {
        var bytes = Hex("02000015" + "00000000" + "04" + "01000000" + "09000006");
        var t = RoundTrip.AssertByteExact<SurfaceTexture>(bytes, 0x15000002);
        Assert.True(t.IsRenderTexture);
        Assert.Equal(SurfaceTextureType.Cube, t.TextureType);
    }

    [Fact]
    public void SurfaceTexture_UnknownTypeByteIsKept()
    {
        var bytes = Hex("34120005" + "00000000" + "EE" + "00000000");
        var t = RoundTrip.AssertByteExact<SurfaceTexture>(bytes, 0x05001234);
        Assert.Equal((byte)0xEE, (byte)t.TextureType);
        Assert.Empty(t.RenderSurfaceIds);
    }

    [Fact]
    public void SurfaceTexture_EveryPrefixThrows() => AssertEveryPrefixThrows<SurfaceTexture>(SurfaceTextureBytes, 0x05001234);

    [Fact]
    public void SurfaceTexture_HostileCountThrowsBeforeAllocating()
    {
        var bytes = Hex("34120005" + "00000000" + "02" + "FFFFFF7F");
        var e = Assert.Throws<DatFormatException>(() => DatRecord.Parse<SurfaceTexture>(bytes, 0x05001234));
        Assert.Equal(0x05001234u, e.RecordId);
    }

    // RenderSurface 0x06000010, P8, 2×2, four index bytes, then DefaultPaletteId 0x04000123.
    private static readonly byte[] P8Surface = Hex(
        "10000006" + "00000000" + "02000000" + "02000000" + "29000000" + "04000000" + "00010203" + "23010004");

    // RenderSurface 0x06000020, R8G8B8, 1×2, six bytes, no palette id.
    private static readonly byte[] RgbSurface = Hex(
        "20000006" + "05000000" + "01000000" + "02000000" + "14000000" + "06000000" + "0A0B0C0D0E0F");

    [Fact]
    public void RenderSurface_P8_HasTrailingPaletteId()
    {
        var r = RoundTrip.AssertByteExact<RenderSurface>(P8Surface, 0x06000010);
        Assert.Equal(0x06000010u, r.Id);
        Assert.Equal(2, r.Width);
        Assert.Equal(2, r.Height);
        Assert.Equal(PixelFormat.P8, r.Format);
        Assert.Equal(new byte[] { 0, 1, 2, 3 }, r.SourceData);
        Assert.Equal(4, r.SourceLength);
        Assert.Equal(0x04000123u, r.DefaultPaletteId);
    }

    [Fact]
    public void RenderSurface_Index16_HasTrailingPaletteId()
    {
        var bytes = Hex("11000006" + "00000000" + "01000000" + "01000000" + "65000000" + "02000000" + "FF07" + "01080004");
        var r = RoundTrip.AssertByteExact<RenderSurface>(bytes, 0x06000011);
        Assert.Equal(PixelFormat.Index16, r.Format);
        Assert.Equal(0x04000801u, r.DefaultPaletteId);
    }

    [Fact]
    public void RenderSurface_NonPaletteFormat_HasNoPaletteId()
    {
        var r = RoundTrip.AssertByteExact<RenderSurface>(RgbSurface, 0x06000020);
        Assert.Equal(5u, r.DataCategory);
        Assert.Equal(1, r.Width);
        Assert.Equal(2, r.Height);
        Assert.Equal(PixelFormat.R8G8B8, r.Format);
        Assert.Equal(6, r.SourceLength);
        Assert.Null(r.DefaultPaletteId);
        // The four extra bytes a P8 reader would expect are not there, and Parse rejects any that are.
        var longer = RgbSurface.Concat(Hex("23010004")).ToArray();
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<RenderSurface>(longer, 0x06000020));
    }

    [Fact]
    public void RenderSurface_UnknownFormatAndOddSizesStayReadable()
    {
        // Format 0x12345678 (not a named PixelFormat), width −1, height 0: kept raw, only decoding validates.
        var bytes = Hex("21000006" + "00000000" + "FFFFFFFF" + "00000000" + "78563412" + "01000000" + "AA");
        var r = RoundTrip.AssertByteExact<RenderSurface>(bytes, 0x06000021);
        Assert.Equal(0x12345678u, (uint)r.Format);
        Assert.Equal(-1, r.Width);
        Assert.Equal(0, r.Height);
        Assert.Null(r.DefaultPaletteId);
    }

    [Fact]
    public void RenderSurface_NegativeLengthThrows()
    {
        var bytes = Hex("21000006" + "00000000" + "01000000" + "01000000" + "14000000" + "FFFFFFFF");
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<RenderSurface>(bytes, 0x06000021));
    }

    [Fact]
    public void RenderSurface_EveryPrefixThrows()
    {
        AssertEveryPrefixThrows<RenderSurface>(P8Surface, 0x06000010);
        AssertEveryPrefixThrows<RenderSurface>(RgbSurface, 0x06000020);
    }

    [Fact]
    public void RenderSurface_Json_OmitsPixelBytesButGivesLength()
    {
        var r = new RenderSurface { Id = 0x06000001, Width = 512, Height = 512, Format = PixelFormat.Dxt1, SourceData = new byte[512 * 512 / 2] };
        var json = JsonSerializer.Serialize(r);
        Assert.True(json.Length < 300, json);
        Assert.Contains("\"SourceLength\":131072", json, StringComparison.Ordinal);
        Assert.DoesNotContain("SourceData", json, StringComparison.Ordinal);
        var back = JsonSerializer.Deserialize<RenderSurface>(json)!;
        Assert.Equal(PixelFormat.Dxt1, back.Format);
        Assert.Equal(512, back.Width);
    }

    [Fact]
    public void RenderSurface_WritesZeroPaletteIdWhenMissing()
    {
        var r = new RenderSurface { Id = 0x06000001, Width = 1, Height = 1, Format = PixelFormat.P8, SourceData = [0] };
        var bytes = DatRecord.ToBytes(r);
        Assert.Equal(4 * 6 + 1 + 4, bytes.Length);
        Assert.Equal(0u, DatRecord.Parse<RenderSurface>(bytes, r.Id).DefaultPaletteId);
    }

    // Palette 0x04000123 with 3 colours: 0xFF0000FF (blue), 0x80FF0000 (half-alpha red), 0x00000000.
    private static readonly byte[] PaletteBytes = Hex("23010004" + "03000000" + "FF0000FF" + "0000FF80" + "00000000");

    [Fact]
    public void Palette_ReadsColoursAndRoundTrips()
    {
        var p = RoundTrip.AssertByteExact<Palette>(PaletteBytes, 0x04000123);
        Assert.Equal(0x04000123u, p.Id);
        Assert.Equal(3, p.Colors.Count);
        Assert.Equal(0xFF0000FFu, p.Colors[0].Value);
        Assert.Equal((byte)0xFF, p.Colors[0].B);
        Assert.Equal(0x80FF0000u, p.Colors[1].Value);
        Assert.Equal((byte)0xFF, p.Colors[1].R);
        Assert.Equal((byte)0x80, p.Colors[1].A);
        Assert.Equal(0u, p.Colors[2].Value);
    }

    [Fact]
    public void Palette_EveryPrefixThrows() => AssertEveryPrefixThrows<Palette>(PaletteBytes, 0x04000123);

    [Fact]
    public void Palette_NegativeOrHugeCountThrows()
    {
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<Palette>(Hex("23010004" + "FFFFFFFF"), 0x04000123));
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<Palette>(Hex("23010004" + "00010000" + "00000000"), 0x04000123));
    }

    [Fact]
    public void Records_JsonRoundTrip()
    {
        var s = DatRecord.Parse<Surface>(TexturedSurface, 0x08000123);
        var s2 = JsonSerializer.Deserialize<Surface>(JsonSerializer.Serialize(s))!;
        Assert.Equal(Convert.ToHexString(TexturedSurface), Convert.ToHexString(DatRecord.ToBytes(s2)));

        var t = DatRecord.Parse<SurfaceTexture>(SurfaceTextureBytes, 0x05001234);
        var t2 = JsonSerializer.Deserialize<SurfaceTexture>(JsonSerializer.Serialize(t))!;
        Assert.Equal(Convert.ToHexString(SurfaceTextureBytes), Convert.ToHexString(DatRecord.ToBytes(t2)));

        var p = DatRecord.Parse<Palette>(PaletteBytes, 0x04000123);
        var p2 = JsonSerializer.Deserialize<Palette>(JsonSerializer.Serialize(p))!;
        Assert.Equal(Convert.ToHexString(PaletteBytes), Convert.ToHexString(DatRecord.ToBytes(p2)));
    }
}
