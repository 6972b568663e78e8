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
public sealed class Region : IDatRecord<Region>, IDatTransferable<Region>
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

    public static Region Read(ref DatReader reader) => DatTransfer.Read<Region>(ref reader);

    /// <summary>Writes the payload. Throws when an optional part is present without its PartsMask bit, or the reverse.</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout: u32 id, u32 region number, u32 version, PString name, LandDefs, GameTime, u32 parts mask, then the
    /// sky (0x10), sound (0x01) and scene (0x02) parts the mask has, the terrain, and the misc part (0x200).
    /// </summary>
    static Region IDatTransferable<Region>.Transfer(ref DatTransfer t, Region? value)
    {
        var r = value ?? new Region();
        if (t.IsWriting)
        {
            r.CheckPart(RegionParts.HasSkyInfo, r.Sky != null, nameof(Sky));
            r.CheckPart(RegionParts.HasSoundInfo, r.Sound != null, nameof(Sound));
            r.CheckPart(RegionParts.HasSceneInfo, r.Scene != null, nameof(Scene));
            r.CheckPart(RegionParts.HasRegionMisc, r.Misc != null, nameof(Misc));
        }
        r.Id = t.U32(r.Id, "Region id");
        r.RegionNumber = t.U32(r.RegionNumber, "Region number");
        r.Version = t.U32(r.Version, "Region version");
        r.Name = t.PString(r.Name, "Region name");
        r.LandDefs = t.Item(r.LandDefs);
        r.GameTime = t.Item(r.GameTime);
        r.PartsMask = (RegionParts)t.U32((uint)r.PartsMask, "Region parts mask");
        if ((r.PartsMask & RegionParts.HasSkyInfo) != 0) r.Sky = t.Item(r.Sky);
        if ((r.PartsMask & RegionParts.HasSoundInfo) != 0) r.Sound = t.Item(r.Sound);
        if ((r.PartsMask & RegionParts.HasSceneInfo) != 0) r.Scene = t.Item(r.Scene);
        r.Terrain = t.Item(r.Terrain);
        if ((r.PartsMask & RegionParts.HasRegionMisc) != 0) r.Misc = t.Item(r.Misc);
        return r;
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
public sealed class LandDefs : IDatTransferable<LandDefs>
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

    public static LandDefs Read(ref DatReader reader) => DatTransfer.Read<LandDefs>(ref reader);

    /// <summary>Writes the block. Throws unless the height table has exactly 256 entries.</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static LandDefs IDatTransferable<LandDefs>.Transfer(ref DatTransfer t, LandDefs? value)
    {
        var d = value ?? new LandDefs();
        if (t.IsWriting && (d.LandHeightTable is null || d.LandHeightTable.Length != HeightTableLength))
            throw new InvalidOperationException($"LandDefs.LandHeightTable must have exactly {HeightTableLength} entries, has {d.LandHeightTable?.Length ?? 0}");
        d.NumBlockLength = t.I32(d.NumBlockLength, "LandDefs NumBlockLength");
        d.NumBlockWidth = t.I32(d.NumBlockWidth, "LandDefs NumBlockWidth");
        d.SquareLength = t.F32(d.SquareLength, "LandDefs SquareLength");
        d.LBlockLength = t.I32(d.LBlockLength, "LandDefs LBlockLength");
        d.VertexPerCell = t.I32(d.VertexPerCell, "LandDefs VertexPerCell");
        d.MaxObjHeight = t.F32(d.MaxObjHeight, "LandDefs MaxObjHeight");
        d.SkyHeight = t.F32(d.SkyHeight, "LandDefs SkyHeight");
        d.RoadWidth = t.F32(d.RoadWidth, "LandDefs RoadWidth");
        t.FixedF32s(d.LandHeightTable!, "LandDefs LandHeightTable");
        return d;
    }
}

/// <summary>RegionMisc (present iff PartsMask has 0x200): six u32s.</summary>
public sealed class RegionMisc : IDatTransferable<RegionMisc>
{
    public const int Size = 24;

    public uint Version { get; set; }
    public uint GameMapId { get; set; }
    public uint AutotestMapId { get; set; }
    public uint AutotestMapSize { get; set; }
    public uint ClearCellId { get; set; }
    public uint ClearMonsterId { get; set; }

    public static RegionMisc Read(ref DatReader reader) => DatTransfer.Read<RegionMisc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static RegionMisc IDatTransferable<RegionMisc>.Transfer(ref DatTransfer t, RegionMisc? value)
    {
        var m = value ?? new RegionMisc();
        m.Version = t.U32(m.Version, "RegionMisc version");
        m.GameMapId = t.U32(m.GameMapId, "RegionMisc game map id");
        m.AutotestMapId = t.U32(m.AutotestMapId, "RegionMisc autotest map id");
        m.AutotestMapSize = t.U32(m.AutotestMapSize, "RegionMisc autotest map size");
        m.ClearCellId = t.U32(m.ClearCellId, "RegionMisc clear cell id");
        m.ClearMonsterId = t.U32(m.ClearMonsterId, "RegionMisc clear monster id");
        return m;
    }
}
