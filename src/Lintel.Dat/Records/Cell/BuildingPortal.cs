using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A portal of a building shell into its interior (ACE <c>CBldPortal</c>): u16 flags, u16 other cell,
/// u16 other portal, u16 stab count, u16 stabs, then pad4 counted from the start of the record payload.
/// </summary>
public sealed class BuildingPortal : IDatTransferable<BuildingPortal>
{
    /// <summary>A building portal with an empty stab list.</summary>
    public BuildingPortal()
    {
        StabList = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private BuildingPortal(Unread _)
    {
    }
#pragma warning restore CS8618

    /// <summary>Smallest serialised size (no stabs, before padding).</summary>
    public const int MinSize = 8;

    /// <summary>Raw flags, unknown bits included (see <see cref="PortalFlags"/>).</summary>
    public PortalFlags Flags { get; set; }

    /// <summary>Low 16 bits of the interior EnvCell this portal leads into.</summary>
    public ushort OtherCellId { get; set; }

    /// <summary>Index of the matching portal in that cell's portal list.</summary>
    public ushort OtherPortalId { get; set; }

    /// <summary>Low 16 bits of the building's cells (e.g. 0x100–0x104). At most 65535.</summary>
    public List<ushort> StabList { get; set; }

    /// <summary>Flag bit 0.</summary>
    [JsonIgnore]
    public bool ExactMatch
    {
        get => Flags.IsExactMatch();
        set => Flags = Flags.WithExactMatch(value);
    }

    /// <summary>
    /// The CLIENT's <c>portal_side</c>: true iff raw bit 0x2 (<see cref="PortalFlags.PortalSideBit"/>, which
    /// DRW/ACE name "PortalSide") is CLEAR. Setting true clears the bit.
    /// </summary>
    [JsonIgnore]
    public bool PortalSide
    {
        get => Flags.ClientPortalSide();
        set => Flags = Flags.WithClientPortalSide(value);
    }

    /// <summary>Full id of the interior cell, widened with the landblock part of <paramref name="referringId"/>.</summary>
    public uint OtherCellFullId(uint referringId) => CellDatIds.CellId(referringId, OtherCellId);

    /// <summary>Full id of <see cref="StabList"/>[index], widened with the landblock part of <paramref name="referringId"/>.</summary>
    public uint StabFullId(uint referringId, int index) => CellDatIds.CellId(referringId, StabList[index]);

    public static BuildingPortal Read(ref DatReader reader) => DatTransfer.Read<BuildingPortal>(ref reader);

    /// <summary>Writes the portal. Throws <see cref="ArgumentException"/> when the stab list does not fit its u16 count.</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u16 flags, u16 other cell id, u16 other portal id, u16-counted u16 stabs, pad to 4.</summary>
    static BuildingPortal IDatTransferable<BuildingPortal>.Transfer(ref DatTransfer t, BuildingPortal? value)
    {
        var p = value ?? new BuildingPortal(default(Unread));
        if (t.IsWriting && p.StabList?.Count > ushort.MaxValue)
            throw new ArgumentException($"building portal: {p.StabList.Count} stabs, the u16 count holds at most 65535");
        p.Flags = (PortalFlags)t.U16((ushort)p.Flags, "building portal flags");
        p.OtherCellId = t.U16(p.OtherCellId, "building portal other cell id");
        p.OtherPortalId = t.U16(p.OtherPortalId, "building portal other portal id");
        int n = t.Count16(p.StabList?.Count ?? 0, 2, "building portal stab count");
        p.StabList = t.U16s(p.StabList, n, "building portal stabs");
        t.Align4();
        return p;
    }
}
