using System.Runtime.InteropServices;
using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One portal of an <see cref="EnvCell"/> (8 bytes): u16 flags, u16 polygon id, u16 other cell, u16 other portal.
/// A read-only value (a cell's portals are one array, not an object each): to change a portal in a cell's list,
/// replace it (<c>cell.Portals[i] = cell.Portals[i] with { OtherPortalId = 2 }</c>). Its four fields lie in memory
/// as in the file (sequential, in file order), so a cell's portals read as one copy.
/// </summary>
[StructLayout(LayoutKind.Sequential)]
public readonly record struct CellPortal : IDatTransferable<CellPortal>
{
    /// <summary>Serialised size.</summary>
    public const int Size = 8;

    /// <summary>Raw flags, unknown bits included (see <see cref="PortalFlags"/>).</summary>
    public PortalFlags Flags { get; init; }

    /// <summary>Key into the cell's CellStruct drawing-polygon dictionary; that polygon is the portal.</summary>
    public ushort PolygonId { get; init; }

    /// <summary>Low 16 bits of the neighbouring EnvCell, or 0xFFFF when the portal opens to the outside.</summary>
    public ushort OtherCellId { get; init; }

    /// <summary>Index of the reciprocal portal in the neighbour's portal list.</summary>
    public ushort OtherPortalId { get; init; }

    /// <summary>True when <see cref="OtherCellId"/> is the 0xFFFF "outside" sentinel.</summary>
    [JsonIgnore]
    public bool ExitsToOutside => OtherCellId == CellDatIds.OutsideCell;

    /// <summary>Flag bit 0.</summary>
    [JsonIgnore]
    public bool ExactMatch
    {
        get => Flags.IsExactMatch();
        init => Flags = Flags.WithExactMatch(value);
    }

    /// <summary>
    /// The CLIENT's <c>portal_side</c>: true iff raw bit 0x2 (<see cref="PortalFlags.PortalSideBit"/>, which
    /// DRW/ACE name "PortalSide") is CLEAR. Setting true clears the bit.
    /// </summary>
    [JsonIgnore]
    public bool PortalSide
    {
        get => Flags.ClientPortalSide();
        init => Flags = Flags.WithClientPortalSide(value);
    }

    /// <summary>
    /// Full id of the neighbouring cell, widened with the landblock part of <paramref name="referringId"/>
    /// (normally the owning EnvCell's id); null when the portal exits to the outside.
    /// </summary>
    public uint? OtherCellFullId(uint referringId) =>
        ExitsToOutside ? null : CellDatIds.CellId(referringId, OtherCellId);

    public static CellPortal Read(ref DatReader reader) => DatTransfer.Read<CellPortal>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u16 flags, u16 polygon id, u16 other cell id, u16 other portal id (8 bytes).</summary>
    static CellPortal IDatTransferable<CellPortal>.Transfer(ref DatTransfer t, CellPortal value) => new()
    {
        // An initializer runs in the order written: the file's.
        Flags = (PortalFlags)t.U16((ushort)value.Flags, "cell portal flags"),
        PolygonId = t.U16(value.PolygonId, "cell portal polygon id"),
        OtherCellId = t.U16(value.OtherCellId, "cell portal other cell id"),
        OtherPortalId = t.U16(value.OtherPortalId, "cell portal other portal id"),
    };
}
