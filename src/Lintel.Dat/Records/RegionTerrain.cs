using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Terrain description (always present): u32-counted terrain types, then the land surface (texture merging).</summary>
public sealed class TerrainDesc
{
    public List<TerrainTypeInfo> TerrainTypes { get; set; } = [];
    public LandSurf LandSurfaces { get; set; } = new();

    public static TerrainDesc Read(ref DatReader reader)
    {
        int n = reader.ReadCount32(TerrainTypeInfo.MinSize, "TerrainDesc terrain type count");
        var list = new List<TerrainTypeInfo>(n);
        for (int i = 0; i < n; i++)
            list.Add(TerrainTypeInfo.Read(ref reader));
        return new TerrainDesc { TerrainTypes = list, LandSurfaces = LandSurf.Read(ref reader) };
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32((uint)TerrainTypes.Count);
        foreach (var t in TerrainTypes)
            t.Write(writer);
        LandSurfaces.Write(writer);
    }
}

/// <summary>
/// One terrain type (indexed by the terrain bits of a LandBlock terrain word): PString name, ColorARGB map colour,
/// u32-counted scene-type indices (into <see cref="SceneDesc.SceneTypes"/>).
/// </summary>
public sealed class TerrainTypeInfo
{
    internal const int MinSize = GameTime.MinStringSize + 4 + 4;

    public string TerrainName { get; set; } = "";
    public ColorArgb TerrainColor { get; set; }
    public List<uint> SceneTypes { get; set; } = [];

    public static TerrainTypeInfo Read(ref DatReader reader)
    {
        var t = new TerrainTypeInfo
        {
            TerrainName = reader.ReadPString("TerrainType name"),
            TerrainColor = reader.ReadColor(),
        };
        int n = reader.ReadCount32(4, "TerrainType scene type count");
        var list = new List<uint>(n);
        for (int i = 0; i < n; i++)
            list.Add(reader.ReadUInt32("TerrainType scene type index"));
        t.SceneTypes = list;
        return t;
    }

    public void Write(DatWriter writer)
    {
        writer.WritePString(TerrainName);
        writer.WriteColor(TerrainColor);
        writer.WriteUInt32((uint)SceneTypes.Count);
        foreach (var s in SceneTypes)
            writer.WriteUInt32(s);
    }
}

/// <summary>
/// Land surface: u32 type, then the texture-merge description.
/// </summary>
/// <remarks>
/// ACE notes that type 1 would carry a palette-shift structure instead and throws on it; DRW always reads a
/// TexMerge. Type is 0 in end-of-retail; we keep it raw and, like DRW and the spec, always read a TexMerge.
/// </remarks>
public sealed class LandSurf
{
    public uint Type { get; set; }
    public TexMerge TexMerge { get; set; } = new();

    public static LandSurf Read(ref DatReader reader) => new()
    {
        Type = reader.ReadUInt32("LandSurf type"),
        TexMerge = TexMerge.Read(ref reader),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Type);
        TexMerge.Write(writer);
    }
}

/// <summary>
/// Terrain texture merging: u32 base texture size, u32-counted corner alpha maps, side alpha maps, road alpha maps,
/// then u32-counted per-terrain-type textures.
/// </summary>
public sealed class TexMerge
{
    public uint BaseTexSize { get; set; }
    public List<TerrainAlphaMap> CornerTerrainMaps { get; set; } = [];
    public List<TerrainAlphaMap> SideTerrainMaps { get; set; } = [];
    public List<RoadAlphaMap> RoadMaps { get; set; } = [];
    public List<TerrainTextureDesc> TerrainDescs { get; set; } = [];

    public static TexMerge Read(ref DatReader reader)
    {
        var m = new TexMerge { BaseTexSize = reader.ReadUInt32("TexMerge base texture size") };
        m.CornerTerrainMaps = ReadAlphaMaps(ref reader, "TexMerge corner map count");
        m.SideTerrainMaps = ReadAlphaMaps(ref reader, "TexMerge side map count");

        int n = reader.ReadCount32(RoadAlphaMap.Size, "TexMerge road map count");
        var roads = new List<RoadAlphaMap>(n);
        for (int i = 0; i < n; i++)
            roads.Add(RoadAlphaMap.Read(ref reader));
        m.RoadMaps = roads;

        n = reader.ReadCount32(TerrainTextureDesc.Size, "TexMerge terrain texture count");
        var descs = new List<TerrainTextureDesc>(n);
        for (int i = 0; i < n; i++)
            descs.Add(TerrainTextureDesc.Read(ref reader));
        m.TerrainDescs = descs;
        return m;
    }

    private static List<TerrainAlphaMap> ReadAlphaMaps(ref DatReader reader, string what)
    {
        int n = reader.ReadCount32(TerrainAlphaMap.Size, what);
        var list = new List<TerrainAlphaMap>(n);
        for (int i = 0; i < n; i++)
            list.Add(TerrainAlphaMap.Read(ref reader));
        return list;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(BaseTexSize);
        writer.WriteUInt32((uint)CornerTerrainMaps.Count);
        foreach (var a in CornerTerrainMaps)
            a.Write(writer);
        writer.WriteUInt32((uint)SideTerrainMaps.Count);
        foreach (var a in SideTerrainMaps)
            a.Write(writer);
        writer.WriteUInt32((uint)RoadMaps.Count);
        foreach (var r in RoadMaps)
            r.Write(writer);
        writer.WriteUInt32((uint)TerrainDescs.Count);
        foreach (var d in TerrainDescs)
            d.Write(writer);
    }
}

/// <summary>A terrain blend alpha map: u32 code, u32 SurfaceTexture id (0x05……).</summary>
public sealed class TerrainAlphaMap
{
    public const int Size = 8;

    public uint TCode { get; set; }
    public uint TextureId { get; set; }

    public static TerrainAlphaMap Read(ref DatReader reader) => new()
    {
        TCode = reader.ReadUInt32("terrain alpha map code"),
        TextureId = reader.ReadUInt32("terrain alpha map texture id"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(TCode);
        writer.WriteUInt32(TextureId);
    }
}

/// <summary>A road alpha map: u32 road code, u32 SurfaceTexture id (0x05……).</summary>
public sealed class RoadAlphaMap
{
    public const int Size = 8;

    public uint RCode { get; set; }
    public uint TextureId { get; set; }

    public static RoadAlphaMap Read(ref DatReader reader) => new()
    {
        RCode = reader.ReadUInt32("road alpha map code"),
        TextureId = reader.ReadUInt32("road alpha map texture id"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(RCode);
        writer.WriteUInt32(TextureId);
    }
}

/// <summary>The texture of one terrain type (DRW/ACE "TMTerrainDesc"): u32 terrain type, then a <see cref="TerrainTex"/> (44 bytes).</summary>
public sealed class TerrainTextureDesc
{
    public const int Size = 4 + TerrainTex.Size;

    public uint TerrainType { get; set; }
    public TerrainTex TerrainTex { get; set; } = new();

    public static TerrainTextureDesc Read(ref DatReader reader) => new()
    {
        TerrainType = reader.ReadUInt32("terrain texture terrain type"),
        TerrainTex = TerrainTex.Read(ref reader),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(TerrainType);
        TerrainTex.Write(writer);
    }
}

/// <summary>
/// Terrain texture parameters, ten u32: SurfaceTexture id, tiling, max/min vertex brightness, max/min vertex
/// saturation, max/min vertex hue, detail tiling, detail SurfaceTexture id (40 bytes).
/// </summary>
public sealed class TerrainTex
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

    public static TerrainTex Read(ref DatReader reader) => new()
    {
        TextureId = reader.ReadUInt32("TerrainTex texture id"),
        TexTiling = reader.ReadUInt32("TerrainTex tiling"),
        MaxVertBright = reader.ReadUInt32("TerrainTex max vertex brightness"),
        MinVertBright = reader.ReadUInt32("TerrainTex min vertex brightness"),
        MaxVertSaturate = reader.ReadUInt32("TerrainTex max vertex saturation"),
        MinVertSaturate = reader.ReadUInt32("TerrainTex min vertex saturation"),
        MaxVertHue = reader.ReadUInt32("TerrainTex max vertex hue"),
        MinVertHue = reader.ReadUInt32("TerrainTex min vertex hue"),
        DetailTexTiling = reader.ReadUInt32("TerrainTex detail tiling"),
        DetailTextureId = reader.ReadUInt32("TerrainTex detail texture id"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(TextureId);
        writer.WriteUInt32(TexTiling);
        writer.WriteUInt32(MaxVertBright);
        writer.WriteUInt32(MinVertBright);
        writer.WriteUInt32(MaxVertSaturate);
        writer.WriteUInt32(MinVertSaturate);
        writer.WriteUInt32(MaxVertHue);
        writer.WriteUInt32(MinVertHue);
        writer.WriteUInt32(DetailTexTiling);
        writer.WriteUInt32(DetailTextureId);
    }
}
