using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>The type flags of a <see cref="Surface"/> (spec §3.9). Unknown bits are kept.</summary>
[Flags]
public enum SurfaceType : uint
{
    None = 0,
    Base1Solid = 0x1,
    Base1Image = 0x2,
    Base1ClipMap = 0x4,
    Translucent = 0x10,
    Diffuse = 0x20,
    Luminous = 0x40,
    Alpha = 0x100,
    InvAlpha = 0x200,
    Additive = 0x10000,
    Detail = 0x20000,
    Gouraud = 0x10000000,
    Stippled = 0x40000000,
    Perspective = 0x80000000,
}

/// <summary>
/// A Surface (portal dat 0x08……): how a polygon is filled — a texture (+ palette) or a solid colour, and
/// its translucency, luminosity and diffuse factors. The payload has <b>no</b> id; <see cref="Id"/> comes from
/// <see cref="DatReader.RecordId"/>. Layout: u32 type flags; if flags &amp; (Base1Image | Base1ClipMap) the
/// SurfaceTexture id and palette id, otherwise one ColorARGB; then three f32.
/// </summary>
public sealed class Surface : IDatRecord<Surface>, IDatTransferable<Surface>
{
    /// <summary>Flags that mean the surface is textured rather than a solid colour.</summary>
    public const uint TextureFlagsMask = (uint)(SurfaceType.Base1Image | SurfaceType.Base1ClipMap);

    /// <summary>The file id (not stored in the payload).</summary>
    public uint Id { get; set; }

    /// <summary>The type flags exactly as stored.</summary>
    public uint TypeFlags { get; set; }

    /// <summary>Typed view of <see cref="TypeFlags"/>.</summary>
    [JsonIgnore]
    public SurfaceType Type
    {
        get => (SurfaceType)TypeFlags;
        set => TypeFlags = (uint)value;
    }

    /// <summary>True when the payload carries texture + palette ids (flags &amp; 0x6), false when it carries <see cref="Color"/>.</summary>
    [JsonIgnore]
    public bool HasTexture => (TypeFlags & TextureFlagsMask) != 0;

    /// <summary>True when Base1ClipMap (0x4) is set: black texels are see-through (see <c>TextureDecodeOptions.ClipMap</c>).</summary>
    [JsonIgnore]
    public bool IsClipMap => (TypeFlags & (uint)SurfaceType.Base1ClipMap) != 0;

    /// <summary>SurfaceTexture id (0x05……). Only stored when <see cref="HasTexture"/>.</summary>
    public uint OrigTextureId { get; set; }

    /// <summary>Palette id (0x04……), 0 when unused. Only stored when <see cref="HasTexture"/>.</summary>
    public uint OrigPaletteId { get; set; }

    /// <summary>Solid colour. Only stored when not <see cref="HasTexture"/>.</summary>
    public ColorArgb Color { get; set; }

    public float Translucency { get; set; }
    public float Luminosity { get; set; }
    public float Diffuse { get; set; }

    public static Surface Read(ref DatReader reader) => DatTransfer.Read<Surface>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout (no id field: <see cref="Id"/> is the entry's): u32 type flags, then u32 texture id and u32 palette
    /// id when a texture flag is set, else ColorARGB; then f32 translucency, luminosity, diffuse.
    /// </summary>
    static Surface IDatTransferable<Surface>.Transfer(ref DatTransfer t, Surface? value)
    {
        var s = value ?? new Surface { Id = t.RecordId };
        s.TypeFlags = t.U32(s.TypeFlags, "surface type flags");
        if (s.HasTexture)
        {
            s.OrigTextureId = t.U32(s.OrigTextureId, "surface texture id");
            s.OrigPaletteId = t.U32(s.OrigPaletteId, "surface palette id");
        }
        else
        {
            s.Color = t.Color(s.Color, "surface colour");
        }
        s.Translucency = t.F32(s.Translucency, "surface translucency");
        s.Luminosity = t.F32(s.Luminosity, "surface luminosity");
        s.Diffuse = t.F32(s.Diffuse, "surface diffuse");
        return s;
    }
}
