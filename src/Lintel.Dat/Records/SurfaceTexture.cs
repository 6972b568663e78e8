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
public sealed class SurfaceTexture : IDatRecord<SurfaceTexture>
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

    public static SurfaceTexture Read(ref DatReader reader)
    {
        var t = new SurfaceTexture
        {
            Id = reader.ReadUInt32("surface texture id"),
            DataCategory = reader.ReadUInt32("surface texture data category"),
            TextureType = (SurfaceTextureType)reader.ReadByte("surface texture type"),
        };
        int count = reader.ReadCount32(4, "surface texture render-surface count");
        var ids = new List<uint>(count);
        for (int i = 0; i < count; i++)
            ids.Add(reader.ReadUInt32("surface texture render-surface id"));
        t.RenderSurfaceIds = ids;
        return t;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Id);
        writer.WriteUInt32(DataCategory);
        writer.WriteByte((byte)TextureType);
        writer.WriteUInt32((uint)RenderSurfaceIds.Count);
        foreach (var id in RenderSurfaceIds)
            writer.WriteUInt32(id);
    }
}
