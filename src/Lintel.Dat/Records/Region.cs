using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Bits of <see cref="Region.PartsMask"/>. Other bits carry no data and are kept as read.</summary>
[Flags]
public enum RegionParts : uint
{
    None = 0,
    HasSoundInfo = 0x01,
    HasSceneInfo = 0x02,
    HasSkyInfo = 0x10,
    HasRegionMisc = 0x200,
}

/// <summary>
/// The Region record (0x13000000): landscape constants and the 256-entry land height table, the calendar, sky,
/// ambient sounds, scenery, terrain texturing. On disk the optional parts come in the order sky → sound → scene,
/// then the terrain description (always), then RegionMisc.
/// </summary>
public sealed class Region : IDatRecord<Region>
{
    /// <summary>The id of the (only) Region in the portal dat.</summary>
    public const uint DefaultId = 0x13000000;

    public uint Id { get; set; } = DefaultId;

    /// <summary>1 in end-of-retail.</summary>
    public uint RegionNumber { get; set; }

    public uint Version { get; set; }

    /// <summary>"Dereth" in end-of-retail.</summary>
    public string Name { get; set; } = "";

    public LandDefs LandDefs { get; set; } = new();

    public GameTime GameTime { get; set; } = new();

    /// <summary>
    /// The raw parts mask. When writing, each of the bits 0x01 / 0x02 / 0x10 / 0x200 must be set exactly when the
    /// matching optional part (<see cref="Sound"/>, <see cref="Scene"/>, <see cref="Sky"/>, <see cref="Misc"/>) is
    /// non-null; other bits are written as they are.
    /// </summary>
    public RegionParts PartsMask { get; set; }

    /// <summary>Present iff <see cref="RegionParts.HasSkyInfo"/>.</summary>
    public SkyDesc? Sky { get; set; }

    /// <summary>Present iff <see cref="RegionParts.HasSoundInfo"/>.</summary>
    public SoundDesc? Sound { get; set; }

    /// <summary>Present iff <see cref="RegionParts.HasSceneInfo"/>.</summary>
    public SceneDesc? Scene { get; set; }

    /// <summary>Always present.</summary>
    public TerrainDesc Terrain { get; set; } = new();

    /// <summary>Present iff <see cref="RegionParts.HasRegionMisc"/>.</summary>
    public RegionMisc? Misc { get; set; }

    public static Region Read(ref DatReader reader)
    {
        var r = new Region
        {
            Id = reader.ReadUInt32("Region id"),
            RegionNumber = reader.ReadUInt32("Region number"),
            Version = reader.ReadUInt32("Region version"),
            Name = reader.ReadPString("Region name"),
            LandDefs = LandDefs.Read(ref reader),
            GameTime = GameTime.Read(ref reader),
            PartsMask = (RegionParts)reader.ReadUInt32("Region parts mask"),
        };
        if ((r.PartsMask & RegionParts.HasSkyInfo) != 0)
            r.Sky = SkyDesc.Read(ref reader);
        if ((r.PartsMask & RegionParts.HasSoundInfo) != 0)
            r.Sound = SoundDesc.Read(ref reader);
        if ((r.PartsMask & RegionParts.HasSceneInfo) != 0)
            r.Scene = SceneDesc.Read(ref reader);
        r.Terrain = TerrainDesc.Read(ref reader);
        if ((r.PartsMask & RegionParts.HasRegionMisc) != 0)
            r.Misc = RegionMisc.Read(ref reader);
        return r;
    }

    /// <summary>Writes the record; throws <see cref="InvalidOperationException"/> if PartsMask and the optional parts disagree.</summary>
    public void Write(DatWriter writer)
    {
        CheckPart(RegionParts.HasSkyInfo, Sky != null, nameof(Sky));
        CheckPart(RegionParts.HasSoundInfo, Sound != null, nameof(Sound));
        CheckPart(RegionParts.HasSceneInfo, Scene != null, nameof(Scene));
        CheckPart(RegionParts.HasRegionMisc, Misc != null, nameof(Misc));

        writer.WriteUInt32(Id);
        writer.WriteUInt32(RegionNumber);
        writer.WriteUInt32(Version);
        writer.WritePString(Name);
        LandDefs.Write(writer);
        GameTime.Write(writer);
        writer.WriteUInt32((uint)PartsMask);
        Sky?.Write(writer);
        Sound?.Write(writer);
        Scene?.Write(writer);
        Terrain.Write(writer);
        Misc?.Write(writer);
    }

    private void CheckPart(RegionParts bit, bool present, string name)
    {
        bool flagged = (PartsMask & bit) != 0;
        if (flagged != present)
        {
            throw new InvalidOperationException(flagged
                ? $"Region 0x{Id:X8}: PartsMask has {bit} but {name} is null"
                : $"Region 0x{Id:X8}: {name} is set but PartsMask lacks {bit}");
        }
    }
}

/// <summary>
/// Landscape constants (1056 bytes): i32 NumBlockLength, i32 NumBlockWidth, f32 SquareLength, i32 LBlockLength,
/// i32 VertexPerCell, f32 MaxObjHeight, f32 SkyHeight, f32 RoadWidth, then the 256-float LandHeightTable that a
/// LandBlock's height bytes index.
/// </summary>
public sealed class LandDefs
{
    public const int HeightTableLength = 256;
    public const int Size = 32 + (4 * HeightTableLength);

    public int NumBlockLength { get; set; }
    public int NumBlockWidth { get; set; }
    public float SquareLength { get; set; }
    public int LBlockLength { get; set; }
    public int VertexPerCell { get; set; }
    public float MaxObjHeight { get; set; }
    public float SkyHeight { get; set; }
    public float RoadWidth { get; set; }

    /// <summary>Height in metres for each LandBlock height byte. Exactly 256 entries.</summary>
    public float[] LandHeightTable { get; set; } = new float[HeightTableLength];

    public static LandDefs Read(ref DatReader reader)
    {
        var d = new LandDefs
        {
            NumBlockLength = reader.ReadInt32("LandDefs NumBlockLength"),
            NumBlockWidth = reader.ReadInt32("LandDefs NumBlockWidth"),
            SquareLength = reader.ReadSingle("LandDefs SquareLength"),
            LBlockLength = reader.ReadInt32("LandDefs LBlockLength"),
            VertexPerCell = reader.ReadInt32("LandDefs VertexPerCell"),
            MaxObjHeight = reader.ReadSingle("LandDefs MaxObjHeight"),
            SkyHeight = reader.ReadSingle("LandDefs SkyHeight"),
            RoadWidth = reader.ReadSingle("LandDefs RoadWidth"),
        };
        var table = d.LandHeightTable;
        for (int i = 0; i < HeightTableLength; i++)
            table[i] = reader.ReadSingle("LandDefs LandHeightTable entry");
        return d;
    }

    public void Write(DatWriter writer)
    {
        if (LandHeightTable is null || LandHeightTable.Length != HeightTableLength)
            throw new InvalidOperationException($"LandDefs.LandHeightTable must have exactly {HeightTableLength} entries, has {LandHeightTable?.Length ?? 0}");
        writer.WriteInt32(NumBlockLength);
        writer.WriteInt32(NumBlockWidth);
        writer.WriteSingle(SquareLength);
        writer.WriteInt32(LBlockLength);
        writer.WriteInt32(VertexPerCell);
        writer.WriteSingle(MaxObjHeight);
        writer.WriteSingle(SkyHeight);
        writer.WriteSingle(RoadWidth);
        foreach (var h in LandHeightTable)
            writer.WriteSingle(h);
    }
}

/// <summary>RegionMisc (present iff PartsMask has 0x200): six u32s.</summary>
public sealed class RegionMisc
{
    public const int Size = 24;

    public uint Version { get; set; }
    public uint GameMapId { get; set; }
    public uint AutotestMapId { get; set; }
    public uint AutotestMapSize { get; set; }
    public uint ClearCellId { get; set; }
    public uint ClearMonsterId { get; set; }

    public static RegionMisc Read(ref DatReader reader) => new()
    {
        Version = reader.ReadUInt32("RegionMisc version"),
        GameMapId = reader.ReadUInt32("RegionMisc game map id"),
        AutotestMapId = reader.ReadUInt32("RegionMisc autotest map id"),
        AutotestMapSize = reader.ReadUInt32("RegionMisc autotest map size"),
        ClearCellId = reader.ReadUInt32("RegionMisc clear cell id"),
        ClearMonsterId = reader.ReadUInt32("RegionMisc clear monster id"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Version);
        writer.WriteUInt32(GameMapId);
        writer.WriteUInt32(AutotestMapId);
        writer.WriteUInt32(AutotestMapSize);
        writer.WriteUInt32(ClearCellId);
        writer.WriteUInt32(ClearMonsterId);
    }
}
