using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>The texture-type byte of a <see cref="SurfaceTexture"/>. Unknown values are kept as-is.</summary>
public enum SurfaceTextureType : byte
{
    Undefined = 1,
    Texture2D = 2,
    Texture3D = 3,
    Cube = 4,
    Movie2D = 5,
}

/// <summary>
/// A SurfaceTexture (portal dat 0x05……) — the list of RenderSurface ids (0x06……) a Surface's texture can use.
/// RenderTexture (0x15……) has the same shape and is read with this class too. Layout (spec §3.10): u32 id,
/// u32 DataCategory, u8 texture type, then an <b>unaligned</b> u32 count and count × u32 ids; no padding.
/// </summary>
public sealed class SurfaceTexture : IDatRecord<SurfaceTexture>, IDatTransferable<SurfaceTexture>
{
    /// <summary>The id stored at the start of the payload.</summary>
    public uint Id { get; set; }

    /// <summary>Raw u32 of unknown meaning (DRW "DataCategory", ACE "Unknown").</summary>
    public uint DataCategory { get; set; }

    /// <summary>The type byte (2 = Texture2D in practice).</summary>
    public SurfaceTextureType TextureType { get; set; } = SurfaceTextureType.Texture2D;

    /// <summary>RenderSurface ids (0x06……), in stored order.</summary>
    public List<uint> RenderSurfaceIds { get; set; } = [];

    /// <summary>True for a RenderTexture (id prefix 0x15).</summary>
    [JsonIgnore]
    public bool IsRenderTexture => Id >> 24 == 0x15;

    public static SurfaceTexture Read(ref DatReader reader) => DatTransfer.Read<SurfaceTexture>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, u32 data category, u8 texture type, u32-counted u32 RenderSurface ids.</summary>
    static SurfaceTexture IDatTransferable<SurfaceTexture>.Transfer(ref DatTransfer t, SurfaceTexture? value)
    {
        var s = value ?? new SurfaceTexture();
        s.Id = t.U32(s.Id, "surface texture id");
        s.DataCategory = t.U32(s.DataCategory, "surface texture data category");
        s.TextureType = (SurfaceTextureType)t.U8((byte)s.TextureType, "surface texture type");
        int count = t.Count32(s.RenderSurfaceIds?.Count ?? 0, 4, "surface texture render-surface count");
        s.RenderSurfaceIds = t.U32s(s.RenderSurfaceIds, count, "surface texture render-surface ids");
        return s;
    }
}
