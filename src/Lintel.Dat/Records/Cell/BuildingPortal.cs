using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A portal of a building shell into its interior (ACE <c>CBldPortal</c>): u16 flags, u16 other cell,
/// u16 other portal, u16 stab count, u16 stabs, then pad4 counted from the start of the record payload.
/// </summary>
public sealed class BuildingPortal
{
    /// <summary>Smallest serialised size (no stabs, before padding).</summary>
    public const int MinSize = 8;

    /// <summary>Raw flags, unknown bits included (see <see cref="PortalFlags"/>).</summary>
    public PortalFlags Flags { get; set; }

    /// <summary>Low 16 bits of the interior EnvCell this portal leads into.</summary>
    public ushort OtherCellId { get; set; }

    /// <summary>Index of the matching portal in that cell's portal list.</summary>
    public ushort OtherPortalId { get; set; }

    /// <summary>Low 16 bits of the building's cells (e.g. 0x100–0x104). At most 65535.</summary>
    public List<ushort> StabList { get; set; } = [];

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

    /// <summary>Reads one portal and the padding after it (alignment is relative to the payload start).</summary>
    public static BuildingPortal Read(ref DatReader reader)
    {
        var portal = new BuildingPortal
        {
            Flags = (PortalFlags)reader.ReadUInt16("building portal flags"),
            OtherCellId = reader.ReadUInt16("building portal other cell id"),
            OtherPortalId = reader.ReadUInt16("building portal other portal id"),
        };
        int n = reader.ReadCount16(2, "building portal stab count");
        var stabs = new List<ushort>(n);
        for (int i = 0; i < n; i++)
            stabs.Add(reader.ReadUInt16("building portal stab"));
        portal.StabList = stabs;
        reader.Align4();
        return portal;
    }

    /// <summary>Writes the portal and its zero padding; the record must start at a writer position that is a multiple of 4.</summary>
    public void Write(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        var stabs = StabList ?? [];
        if (stabs.Count > ushort.MaxValue)
            throw new ArgumentException($"building portal: {stabs.Count} stabs, the u16 count holds at most 65535");
        writer.WriteUInt16((ushort)Flags);
        writer.WriteUInt16(OtherCellId);
        writer.WriteUInt16(OtherPortalId);
        writer.WriteUInt16((ushort)stabs.Count);
        foreach (var s in stabs)
            writer.WriteUInt16(s);
        writer.Align4();
    }
}
