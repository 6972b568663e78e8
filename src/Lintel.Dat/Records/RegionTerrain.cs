using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Terrain description (always present): u32-counted terrain types, then the land surface (texture merging).</summary>
public sealed class TerrainDesc : IDatTransferable<TerrainDesc>
{
    public List<TerrainTypeInfo> TerrainTypes { get; set; } = [];
    public LandSurf LandSurfaces { get; set; } = new();

    public static TerrainDesc Read(ref DatReader reader) => DatTransfer.Read<TerrainDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TerrainDesc IDatTransferable<TerrainDesc>.Transfer(ref DatTransfer t, TerrainDesc? value)
    {
        var d = value ?? new TerrainDesc();
        int n = t.Count32(d.TerrainTypes?.Count ?? 0, TerrainTypeInfo.MinSize, "TerrainDesc terrain type count");
        d.TerrainTypes = t.List(d.TerrainTypes, n);
        d.LandSurfaces = t.Item(d.LandSurfaces);
        return d;
    }
}

/// <summary>
/// One terrain type (indexed by the terrain bits of a LandBlock terrain word): PString name, ColorARGB map colour,
/// u32-counted scene-type indices (into <see cref="SceneDesc.SceneTypes"/>).
/// </summary>
public sealed class TerrainTypeInfo : IDatTransferable<TerrainTypeInfo>
{
    internal const int MinSize = GameTime.MinStringSize + 4 + 4;

    public string TerrainName { get; set; } = "";
    public ColorArgb TerrainColor { get; set; }
    public List<uint> SceneTypes { get; set; } = [];

    public static TerrainTypeInfo Read(ref DatReader reader) => DatTransfer.Read<TerrainTypeInfo>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TerrainTypeInfo IDatTransferable<TerrainTypeInfo>.Transfer(ref DatTransfer t, TerrainTypeInfo? value)
    {
        var i = value ?? new TerrainTypeInfo();
        i.TerrainName = t.PString(i.TerrainName, "TerrainType name");
        i.TerrainColor = t.Color(i.TerrainColor, "TerrainType colour");
        int n = t.Count32(i.SceneTypes?.Count ?? 0, 4, "TerrainType scene type count");
        i.SceneTypes = t.U32s(i.SceneTypes, n, "TerrainType scene type indices");
        return i;
    }
}

/// <summary>
/// Land surface: u32 type, then the texture-merge description.
/// </summary>
/// <remarks>
/// ACE notes that type 1 would carry a palette-shift structure instead and throws on it; DRW always reads a
/// TexMerge. Type is 0 in end-of-retail; we keep it raw and, like DRW and the spec, always read a TexMerge.
/// </remarks>
public sealed class LandSurf : IDatTransferable<LandSurf>
{
    public uint Type { get; set; }
    public TexMerge TexMerge { get; set; } = new();

    public static LandSurf Read(ref DatReader reader) => DatTransfer.Read<LandSurf>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static LandSurf IDatTransferable<LandSurf>.Transfer(ref DatTransfer t, LandSurf? value)
    {
        var s = value ?? new LandSurf();
        s.Type = t.U32(s.Type, "LandSurf type");
        s.TexMerge = t.Item(s.TexMerge);
        return s;
    }
}

/// <summary>
/// Terrain texture merging: u32 base texture size, u32-counted corner alpha maps, side alpha maps, road alpha maps,
/// then u32-counted per-terrain-type textures.
/// </summary>
public sealed class TexMerge : IDatTransferable<TexMerge>
{
    public uint BaseTexSize { get; set; }
    public List<TerrainAlphaMap> CornerTerrainMaps { get; set; } = [];
    public List<TerrainAlphaMap> SideTerrainMaps { get; set; } = [];
    public List<RoadAlphaMap> RoadMaps { get; set; } = [];
    public List<TerrainTextureDesc> TerrainDescs { get; set; } = [];

    public static TexMerge Read(ref DatReader reader) => DatTransfer.Read<TexMerge>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TexMerge IDatTransferable<TexMerge>.Transfer(ref DatTransfer t, TexMerge? value)
    {
        var m = value ?? new TexMerge();
        m.BaseTexSize = t.U32(m.BaseTexSize, "TexMerge base texture size");
        int n = t.Count32(m.CornerTerrainMaps?.Count ?? 0, TerrainAlphaMap.Size, "TexMerge corner map count");
        m.CornerTerrainMaps = t.List(m.CornerTerrainMaps, n);
        n = t.Count32(m.SideTerrainMaps?.Count ?? 0, TerrainAlphaMap.Size, "TexMerge side map count");
        m.SideTerrainMaps = t.List(m.SideTerrainMaps, n);
        n = t.Count32(m.RoadMaps?.Count ?? 0, RoadAlphaMap.Size, "TexMerge road map count");
        m.RoadMaps = t.List(m.RoadMaps, n);
        n = t.Count32(m.TerrainDescs?.Count ?? 0, TerrainTextureDesc.Size, "TexMerge terrain texture count");
        m.TerrainDescs = t.List(m.TerrainDescs, n);
        return m;
    }
}

/// <summary>A terrain blend alpha map: u32 code, u32 SurfaceTexture id (0x05……).</summary>
public sealed class TerrainAlphaMap : IDatTransferable<TerrainAlphaMap>
{
    public const int Size = 8;

    public uint TCode { get; set; }
    public uint TextureId { get; set; }

    public static TerrainAlphaMap Read(ref DatReader reader) => DatTransfer.Read<TerrainAlphaMap>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TerrainAlphaMap IDatTransferable<TerrainAlphaMap>.Transfer(ref DatTransfer t, TerrainAlphaMap? value)
    {
        var a = value ?? new TerrainAlphaMap();
        a.TCode = t.U32(a.TCode, "terrain alpha map code");
        a.TextureId = t.U32(a.TextureId, "terrain alpha map texture id");
        return a;
    }
}

/// <summary>A road alpha map: u32 road code, u32 SurfaceTexture id (0x05……).</summary>
public sealed class RoadAlphaMap : IDatTransferable<RoadAlphaMap>
{
    public const int Size = 8;

    public uint RCode { get; set; }
    public uint TextureId { get; set; }

    public static RoadAlphaMap Read(ref DatReader reader) => DatTransfer.Read<RoadAlphaMap>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static RoadAlphaMap IDatTransferable<RoadAlphaMap>.Transfer(ref DatTransfer t, RoadAlphaMap? value)
    {
        var a = value ?? new RoadAlphaMap();
        a.RCode = t.U32(a.RCode, "road alpha map code");
        a.TextureId = t.U32(a.TextureId, "road alpha map texture id");
        return a;
    }
}

/// <summary>The texture of one terrain type (DRW/ACE "TMTerrainDesc"): u32 terrain type, then a <see cref="TerrainTex"/> (44 bytes).</summary>
public sealed class TerrainTextureDesc : IDatTransferable<TerrainTextureDesc>
{
    public const int Size = 4 + TerrainTex.Size;

    public uint TerrainType { get; set; }
    public TerrainTex TerrainTex { get; set; } = new();

    public static TerrainTextureDesc Read(ref DatReader reader) => DatTransfer.Read<TerrainTextureDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TerrainTextureDesc IDatTransferable<TerrainTextureDesc>.Transfer(ref DatTransfer t, TerrainTextureDesc? value)
    {
        var d = value ?? new TerrainTextureDesc();
        d.TerrainType = t.U32(d.TerrainType, "terrain texture terrain type");
        d.TerrainTex = t.Item(d.TerrainTex);
        return d;
    }
}

/// <summary>
/// Terrain texture parameters, ten u32: SurfaceTexture id, tiling, max/min vertex brightness, max/min vertex
/// saturation, max/min vertex hue, detail tiling, detail SurfaceTexture id (40 bytes).
/// </summary>
public sealed class TerrainTex : IDatTransferable<TerrainTex>
{
    public const int Size = 40;

    public uint TextureId { get; set; }
    public uint TexTiling { get; set; }
    public uint MaxVertBright { get; set; }
    public uint MinVertBright { get; set; }
    public uint MaxVertSaturate { get; set; }
    public uint MinVertSaturate { get; set; }
    public uint MaxVertHue { get; set; }
    public uint MinVertHue { get; set; }
    public uint DetailTexTiling { get; set; }
    public uint DetailTextureId { get; set; }

    public static TerrainTex Read(ref DatReader reader) => DatTransfer.Read<TerrainTex>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TerrainTex IDatTransferable<TerrainTex>.Transfer(ref DatTransfer t, TerrainTex? value)
    {
        var x = value ?? new TerrainTex();
        x.TextureId = t.U32(x.TextureId, "TerrainTex texture id");
        x.TexTiling = t.U32(x.TexTiling, "TerrainTex tiling");
        x.MaxVertBright = t.U32(x.MaxVertBright, "TerrainTex max vertex brightness");
        x.MinVertBright = t.U32(x.MinVertBright, "TerrainTex min vertex brightness");
        x.MaxVertSaturate = t.U32(x.MaxVertSaturate, "TerrainTex max vertex saturation");
        x.MinVertSaturate = t.U32(x.MinVertSaturate, "TerrainTex min vertex saturation");
        x.MaxVertHue = t.U32(x.MaxVertHue, "TerrainTex max vertex hue");
        x.MinVertHue = t.U32(x.MinVertHue, "TerrainTex min vertex hue");
        x.DetailTexTiling = t.U32(x.DetailTexTiling, "TerrainTex detail tiling");
        x.DetailTextureId = t.U32(x.DetailTextureId, "TerrainTex detail texture id");
        return x;
    }
}
