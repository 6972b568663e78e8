using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// Pixel format of a <see cref="RenderSurface"/> (the client's PFID values, D3DFORMAT-style). The property
/// holding it is a plain u32 underneath, so values not listed here are read and written unchanged.
/// </summary>
public enum PixelFormat : uint
{
    Unknown = 0,

    /// <summary>3 bytes per pixel stored B, G, R.</summary>
    R8G8B8 = 0x14,

    /// <summary>4 bytes per pixel stored B, G, R, A (LE u32 0xAARRGGBB).</summary>
    A8R8G8B8 = 0x15,

    /// <summary>4 bytes per pixel stored B, G, R, unused.</summary>
    X8R8G8B8 = 0x16,

    /// <summary>LE u16: R in bits 15–11, G 10–5, B 4–0.</summary>
    R5G6B5 = 0x17,
    X1R5G5B5 = 0x18,
    A1R5G5B5 = 0x19,

    /// <summary>LE u16: A in bits 15–12, R 11–8, G 7–4, B 3–0.</summary>
    A4R4G4B4 = 0x1A,
    R3G3B2 = 0x1B,

    /// <summary>1 byte of alpha per pixel.</summary>
    A8 = 0x1C,
    A8R3G3B2 = 0x1D,
    X4R4G4B4 = 0x1E,
    A2B10G10R10 = 0x1F,

    /// <summary>4 bytes per pixel stored R, G, B, A (LE u32 0xAABBGGRR).</summary>
    A8B8G8R8 = 0x20,
    X8B8G8R8 = 0x21,
    A2R10G10B10 = 0x23,

    /// <summary>LE u16: palette index in the low byte, alpha in the high byte.</summary>
    A8P8 = 0x28,

    /// <summary>1-byte palette index; the RenderSurface carries a DefaultPaletteId.</summary>
    P8 = 0x29,

    /// <summary>1 byte of luminance.</summary>
    L8 = 0x32,

    /// <summary>LE u16: luminance in the low byte, alpha in the high byte.</summary>
    A8L8 = 0x33,

    /// <summary>1 byte: luminance in the low nibble, alpha in the high nibble.</summary>
    A4L4 = 0x34,

    /// <summary>LE u16 palette index; the RenderSurface carries a DefaultPaletteId.</summary>
    Index16 = 0x65,
    Index32 = 0x66,

    /// <summary>3 bytes per pixel stored R, G, B (landscape textures).</summary>
    CustomLscapeR8G8B8 = 0xF3,

    /// <summary>1 byte of alpha per pixel (landscape blend masks).</summary>
    CustomLscapeAlpha = 0xF4,

    /// <summary>SourceData is a complete JPEG file.</summary>
    CustomRawJpeg = 0x1F4,

    /// <summary>S3TC, 8 bytes per 4×4 block (FourCC "DXT1").</summary>
    Dxt1 = 0x31545844,
    Dxt2 = 0x32545844,

    /// <summary>S3TC, 16 bytes per 4×4 block, explicit 4-bit alpha (FourCC "DXT3").</summary>
    Dxt3 = 0x33545844,
    Dxt4 = 0x34545844,

    /// <summary>S3TC, 16 bytes per 4×4 block, interpolated alpha (FourCC "DXT5").</summary>
    Dxt5 = 0x35545844,
}

/// <summary>
/// A RenderSurface / "Texture" (portal and highres dats, 0x06……): the pixels of one texture. Layout (spec §3.11):
/// u32 id, u32 DataCategory, i32 width, i32 height, u32 pixel format, i32 length L, L bytes of source data,
/// then a u32 DefaultPaletteId only for <see cref="PixelFormat.P8"/> and <see cref="PixelFormat.Index16"/>.
/// Decode the pixels with <c>Lintel.Dat.Textures.TextureDecoder</c>.
/// </summary>
public sealed class RenderSurface : IDatRecord<RenderSurface>, IDatTransferable<RenderSurface>
{
    /// <summary>The id stored at the start of the payload.</summary>
    public uint Id { get; set; }

    /// <summary>Raw u32 of unknown meaning (DRW "DataCategory", ACE "Unknown").</summary>
    public uint DataCategory { get; set; }

    /// <summary>Width in pixels as stored (signed; validated only when decoding).</summary>
    public int Width { get; set; }

    /// <summary>Height in pixels as stored (signed; validated only when decoding).</summary>
    public int Height { get; set; }

    /// <summary>The pixel format; any u32 is kept, including values not named in <see cref="PixelFormat"/>.</summary>
    public PixelFormat Format { get; set; }

    /// <summary>The stored pixel bytes (the stored length is <c>SourceData.Length</c>). Not serialised to JSON.</summary>
    [JsonIgnore]
    public byte[] SourceData { get; set; } = [];

    /// <summary>Length of <see cref="SourceData"/> in bytes (for JSON and summaries).</summary>
    public int SourceLength => SourceData.Length;

    /// <summary>
    /// Palette id (0x04……) stored after the pixels for P8 and INDEX16; null for other formats. When writing a
    /// palette format a null is written as 0; for other formats the value is not written.
    /// </summary>
    public uint? DefaultPaletteId { get; set; }

    /// <summary>Whether a RenderSurface of this format stores a DefaultPaletteId (P8 and INDEX16 only).</summary>
    public static bool StoresPaletteId(PixelFormat format) => format is PixelFormat.P8 or PixelFormat.Index16;

    public static RenderSurface Read(ref DatReader reader) => DatTransfer.Read<RenderSurface>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout: u32 id, u32 data category, i32 width, i32 height, u32 pixel format, i32-length source bytes, then
    /// u32 default palette id for the paletted formats (P8, Index16).
    /// </summary>
    static RenderSurface IDatTransferable<RenderSurface>.Transfer(ref DatTransfer t, RenderSurface? value)
    {
        var r = value ?? new RenderSurface();
        r.Id = t.U32(r.Id, "render surface id");
        r.DataCategory = t.U32(r.DataCategory, "render surface data category");
        r.Width = t.I32(r.Width, "render surface width");
        r.Height = t.I32(r.Height, "render surface height");
        r.Format = (PixelFormat)t.U32((uint)r.Format, "render surface pixel format");
        int length = t.CountSigned32(r.SourceData?.Length ?? 0, 1, "render surface source length");
        r.SourceData = t.Bytes(r.SourceData, length, "render surface source data");
        if (StoresPaletteId(r.Format))
        {
            uint palette = t.U32(r.DefaultPaletteId ?? 0, "render surface default palette id");
            if (t.IsReading) r.DefaultPaletteId = palette;
        }
        return r;
    }
}
