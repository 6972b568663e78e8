using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// Objects and buildings of a landblock, id <c>0xXXYYFFFE</c> (spec §2.2): id, NumCells, u32 object count,
/// static objects, u16 building count, u16 pack mask, buildings, then the restriction table iff pack-mask
/// bit 0 is set (u16 count, u16 bucket count, count × (u32 key, u32 value)).
/// </summary>
public sealed class LandBlockInfo : IDatRecord<LandBlockInfo>
{
    /// <summary>The bucket count the game (and DRW) uses for restriction tables.</summary>
    public const ushort DefaultRestrictionBucketCount = 8;

    public uint Id { get; set; }

    /// <summary>Number of EnvCells; they are 0xXXYY0100 … 0xXXYY0100 + NumCells − 1.</summary>
    public uint NumCells { get; set; }

    /// <summary>Static objects (landblock-local frames).</summary>
    public List<Stab> Objects { get; set; } = [];

    /// <summary>Buildings. At most 65535.</summary>
    public List<BuildInfo> Buildings { get; set; } = [];

    /// <summary>
    /// Raw u16 pack mask (ACE "PackMask"). The restriction table is present iff bit 0 is set (ACE's rule;
    /// DRW reads the field as a bool "non-zero", which agrees on retail data). Other bits are kept as-is.
    /// </summary>
    public ushort PackMask { get; set; }

    /// <summary>Raw bucket count of the restriction table (8 in retail); only written when the table is present.</summary>
    public ushort RestrictionBucketCount { get; set; } = DefaultRestrictionBucketCount;

    /// <summary>Restriction table entries in file order; written only when <see cref="HasRestrictionTable"/>. At most 65535.</summary>
    public List<RestrictionEntry> Restrictions { get; set; } = [];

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

    public static LandBlockInfo Read(ref DatReader reader)
    {
        var info = new LandBlockInfo
        {
            Id = reader.ReadUInt32("LandBlockInfo id"),
            NumCells = reader.ReadUInt32("LandBlockInfo NumCells"),
        };

        int numObjects = reader.ReadCount32(Stab.Size, "LandBlockInfo static-object count");
        var objects = new List<Stab>(numObjects);
        for (int i = 0; i < numObjects; i++)
            objects.Add(Stab.Read(ref reader));
        info.Objects = objects;

        int numBuildings = reader.ReadUInt16("LandBlockInfo building count");
        info.PackMask = reader.ReadUInt16("LandBlockInfo pack mask");
        reader.CheckCount(numBuildings, BuildInfo.MinSize, "LandBlockInfo buildings");
        var buildings = new List<BuildInfo>(numBuildings);
        for (int i = 0; i < numBuildings; i++)
            buildings.Add(BuildInfo.Read(ref reader));
        info.Buildings = buildings;

        if (info.HasRestrictionTable)
        {
            int n = reader.ReadUInt16("restriction table count");
            info.RestrictionBucketCount = reader.ReadUInt16("restriction table bucket count");
            reader.CheckCount(n, RestrictionEntry.Size, "restriction table entries");
            var entries = new List<RestrictionEntry>(n);
            for (int i = 0; i < n; i++)
                entries.Add(new RestrictionEntry(reader.ReadUInt32("restriction key"), reader.ReadUInt32("restriction value")));
            info.Restrictions = entries;
        }

        return info;
    }

    /// <summary>
    /// Writes the payload; the writer must start at a multiple of 4 (a fresh writer does) because building
    /// portals pad relative to the payload start. Throws <see cref="ArgumentException"/> when a count does not
    /// fit its field or restriction entries exist while pack-mask bit 0 is clear.
    /// </summary>
    public void Write(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        var objects = Objects ?? [];
        var buildings = Buildings ?? [];
        var restrictions = Restrictions ?? [];
        if (buildings.Count > ushort.MaxValue)
            throw new ArgumentException($"LandBlockInfo 0x{Id:X8}: {buildings.Count} buildings, the u16 count holds at most 65535");
        if (restrictions.Count > ushort.MaxValue)
            throw new ArgumentException($"LandBlockInfo 0x{Id:X8}: {restrictions.Count} restriction entries, the u16 count holds at most 65535");
        if (!HasRestrictionTable && restrictions.Count != 0)
            throw new ArgumentException($"LandBlockInfo 0x{Id:X8}: {restrictions.Count} restriction entries but pack-mask bit 0 is clear");

        writer.WriteUInt32(Id);
        writer.WriteUInt32(NumCells);
        writer.WriteUInt32((uint)objects.Count);
        foreach (var o in objects)
            o.Write(writer);
        writer.WriteUInt16((ushort)buildings.Count);
        writer.WriteUInt16(PackMask);
        foreach (var b in buildings)
            b.Write(writer);
        if (HasRestrictionTable)
        {
            writer.WriteUInt16((ushort)restrictions.Count);
            writer.WriteUInt16(RestrictionBucketCount);
            foreach (var r in restrictions)
            {
                writer.WriteUInt32(r.Key);
                writer.WriteUInt32(r.Value);
            }
        }
    }
}
