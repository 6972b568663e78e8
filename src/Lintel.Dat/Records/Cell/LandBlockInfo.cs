using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// Objects and buildings of a landblock, id <c>0xXXYYFFFE</c> (spec §2.2): id, NumCells, u32 object count,
/// static objects, u16 building count, u16 pack mask, buildings, then the restriction table iff pack-mask
/// bit 0 is set (u16 count, u16 bucket count, count × (u32 key, u32 value)).
/// </summary>
public sealed class LandBlockInfo : IDatRecord<LandBlockInfo>, IDatTransferable<LandBlockInfo>
{
    /// <summary>An empty landblock info: no objects, buildings or restrictions.</summary>
    public LandBlockInfo()
    {
        Objects = [];
        Buildings = [];
        Restrictions = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private LandBlockInfo(Unread _)
    {
    }
#pragma warning restore CS8618

    /// <summary>The bucket count the game (and DRW) uses for restriction tables.</summary>
    public const ushort DefaultRestrictionBucketCount = 8;

    public uint Id { get; set; }

    /// <summary>Number of EnvCells; they are 0xXXYY0100 … 0xXXYY0100 + NumCells − 1.</summary>
    public uint NumCells { get; set; }

    /// <summary>Static objects (landblock-local frames).</summary>
    public List<Stab> Objects { get; set; }

    /// <summary>Buildings. At most 65535.</summary>
    public List<BuildInfo> Buildings { get; set; }

    /// <summary>
    /// Raw u16 pack mask (ACE "PackMask"). The restriction table is present iff bit 0 is set (ACE's rule;
    /// DRW reads the field as a bool "non-zero", which agrees on retail data). Other bits are kept as-is.
    /// </summary>
    public ushort PackMask { get; set; }

    /// <summary>Raw bucket count of the restriction table (8 in retail); only written when the table is present.</summary>
    public ushort RestrictionBucketCount { get; set; } = DefaultRestrictionBucketCount;

    /// <summary>Restriction table entries in file order; written only when <see cref="HasRestrictionTable"/>. At most 65535.</summary>
    public List<RestrictionEntry> Restrictions { get; set; }

    /// <summary>Pack-mask bit 0: the restriction table is present.</summary>
    [JsonIgnore]
    public bool HasRestrictionTable
    {
        get => (PackMask & 1) != 0;
        set => PackMask = (ushort)(value ? PackMask | 1 : PackMask & ~1);
    }

    /// <summary>Full id of the n-th EnvCell of this landblock (0-based): landblock | (0x0100 + n).</summary>
    public uint EnvCellId(int index)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(index, CellDatIds.LastEnvCellPart - CellDatIds.FirstEnvCellPart);
        return CellDatIds.CellId(Id, (ushort)(CellDatIds.FirstEnvCellPart + index));
    }

    public static LandBlockInfo Read(ref DatReader reader) => DatTransfer.Read<LandBlockInfo>(ref reader);

    /// <summary>
    /// Writes the payload. Throws <see cref="ArgumentException"/> when a count does not fit its field or when
    /// restriction entries are present without pack-mask bit 0 (they would be silently lost).
    /// </summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout: u32 id, u32 NumCells, u32-counted statics, u16 building count, u16 pack mask, the buildings, then
    /// (pack-mask bit 0) the restriction table: u16 count, u16 bucket count, (u32 key, u32 value) pairs.
    /// </summary>
    static LandBlockInfo IDatTransferable<LandBlockInfo>.Transfer(ref DatTransfer t, LandBlockInfo? value)
    {
        var info = value ?? new LandBlockInfo(default(Unread));
        if (t.IsWriting)
        {
            int buildings = info.Buildings?.Count ?? 0, restrictions = info.Restrictions?.Count ?? 0;
            if (buildings > ushort.MaxValue)
                throw new ArgumentException($"LandBlockInfo 0x{info.Id:X8}: {buildings} buildings, the u16 count holds at most 65535");
            if (restrictions > ushort.MaxValue)
                throw new ArgumentException($"LandBlockInfo 0x{info.Id:X8}: {restrictions} restriction entries, the u16 count holds at most 65535");
            if (!info.HasRestrictionTable && restrictions != 0)
                throw new ArgumentException($"LandBlockInfo 0x{info.Id:X8}: {restrictions} restriction entries but pack-mask bit 0 is clear");
        }
        info.Id = t.U32(info.Id, "LandBlockInfo id");
        info.NumCells = t.U32(info.NumCells, "LandBlockInfo NumCells");
        int numObjects = t.Count32(info.Objects?.Count ?? 0, Stab.Size, "LandBlockInfo static-object count");
        info.Objects = t.List(info.Objects, numObjects);

        int numBuildings = t.U16((ushort)(info.Buildings?.Count ?? 0), "LandBlockInfo building count");
        info.PackMask = t.U16(info.PackMask, "LandBlockInfo pack mask");
        numBuildings = t.CheckCount(numBuildings, BuildInfo.MinSize, "LandBlockInfo buildings");
        info.Buildings = t.List(info.Buildings, numBuildings);

        if (info.HasRestrictionTable)
        {
            int n = t.U16((ushort)(info.Restrictions?.Count ?? 0), "restriction table count");
            info.RestrictionBucketCount = t.U16(info.RestrictionBucketCount, "restriction table bucket count");
            n = t.CheckCount(n, RestrictionEntry.Size, "restriction table entries");
            info.Restrictions = t.List(info.Restrictions, n);
        }
        else if (t.IsReading) info.Restrictions = [];
        return info;
    }
}
