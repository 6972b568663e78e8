using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// An interior cell (dungeon room, building interior), id <c>0xXXYYnnnn</c> with nnnn ≥ 0x0100 (spec §2.3).
/// Layout: id, flags, id again, u8 surface count, u8 portal count, u16 visible-cell count, u16 surfaces,
/// u16 environment, u16 cell structure, Frame, portals, u16 visible cells, statics (flag 0x2), restriction
/// object (flag 0x8). There is no padding anywhere in an EnvCell.
/// </summary>
public sealed class EnvCell : IDatRecord<EnvCell>, IDatTransferable<EnvCell>
{
    /// <summary>An empty cell: no surfaces, portals, visible cells or static objects.</summary>
    public EnvCell()
    {
        Surfaces = [];
        Portals = [];
        VisibleCells = [];
        StaticObjects = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private EnvCell(Unread _)
    {
    }
#pragma warning restore CS8618

    public uint Id { get; set; }

    /// <summary>Raw flags; unknown bits are kept. Bits 0x2 and 0x8 decide which optional tails are present.</summary>
    public EnvCellFlags Flags { get; set; }

    /// <summary>
    /// The id stored a second time after the flags. Null (the normal case, and the default when building from
    /// code) means "same as <see cref="Id"/>"; a differing value read from a file is kept here for exact writes.
    /// </summary>
    public uint? RepeatedId { get; set; }

    /// <summary>Surface ids, low 16 bits (full id = 0x08000000 | v); the CellStruct's polygons index this list. At most 255.</summary>
    public ushort[] Surfaces { get; set; }

    /// <summary>Environment id, low 16 bits (full id = 0x0D000000 | v).</summary>
    public ushort EnvironmentId { get; set; }

    /// <summary>Key into the Environment's CellStruct dictionary.</summary>
    public ushort CellStructure { get; set; }

    /// <summary>Placement of the cell (landblock-local origin, quaternion stored W, X, Y, Z).</summary>
    public Frame Position { get; set; } = Frame.Identity;

    /// <summary>Portals to neighbouring cells or the outside. At most 255.</summary>
    public CellPortal[] Portals { get; set; }

    /// <summary>Low 16 bits of the same-landblock cells visible from this one (the client's stab_list). At most 65535.</summary>
    public ushort[] VisibleCells { get; set; }

    /// <summary>Static objects; written only when <see cref="EnvCellFlags.HasStaticObjs"/> is set.</summary>
    public List<Stab> StaticObjects
    {
        get => field ??= []; // a cell read without any makes its empty list only when asked for it
        set;
    }

    /// <summary>Restriction object id; written only when <see cref="EnvCellFlags.HasRestrictionObj"/> is set.</summary>
    public uint RestrictionObj { get; set; }

    /// <summary>Flag 0x1: the cell can see the outdoors.</summary>
    [JsonIgnore]
    public bool SeenOutside
    {
        get => (Flags & EnvCellFlags.SeenOutside) != 0;
        set => SetFlag(EnvCellFlags.SeenOutside, value);
    }

    /// <summary>Flag 0x2: the static-object list is present.</summary>
    [JsonIgnore]
    public bool HasStaticObjs
    {
        get => (Flags & EnvCellFlags.HasStaticObjs) != 0;
        set => SetFlag(EnvCellFlags.HasStaticObjs, value);
    }

    /// <summary>Flag 0x8: the restriction object id is present.</summary>
    [JsonIgnore]
    public bool HasRestrictionObj
    {
        get => (Flags & EnvCellFlags.HasRestrictionObj) != 0;
        set => SetFlag(EnvCellFlags.HasRestrictionObj, value);
    }

    /// <summary>Full Environment id, 0x0D000000 | <see cref="EnvironmentId"/>.</summary>
    [JsonIgnore]
    public uint EnvironmentFullId => CellDatIds.EnvironmentId(EnvironmentId);

    /// <summary>Full Surface id of <see cref="Surfaces"/>[index].</summary>
    public uint SurfaceFullId(int index) => CellDatIds.SurfaceId(Surfaces[index]);

    /// <summary>Full cell id of <see cref="VisibleCells"/>[index] (widened with this cell's landblock).</summary>
    public uint VisibleCellFullId(int index) => CellDatIds.CellId(Id, VisibleCells[index]);

    /// <summary>Full id of the cell behind <see cref="Portals"/>[index], or null when it exits to the outside.</summary>
    public uint? PortalTargetFullId(int index) => Portals[index].OtherCellFullId(Id);

    private void SetFlag(EnvCellFlags flag, bool on) => Flags = on ? Flags | flag : Flags & ~flag;

    public static EnvCell Read(ref DatReader reader) => DatTransfer.Read<EnvCell>(ref reader);

    /// <summary>
    /// Writes the payload. Throws <see cref="ArgumentException"/> when a count does not fit its field or when
    /// optional data is present without its flag (it would be silently lost).
    /// </summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout, in file order (see the type's summary).</summary>
    static EnvCell IDatTransferable<EnvCell>.Transfer(ref DatTransfer t, EnvCell? value)
    {
        var cell = value ?? new EnvCell(default(Unread));
        if (t.IsWriting) cell.CheckWritable();
        cell.Id = t.U32(cell.Id, "EnvCell id");
        cell.Flags = (EnvCellFlags)t.U32((uint)cell.Flags, "EnvCell flags");
        uint second = t.U32(cell.RepeatedId ?? cell.Id, "EnvCell repeated id");
        if (t.IsReading) cell.RepeatedId = second == cell.Id ? null : second;

        int numSurfaces = t.U8((byte)(cell.Surfaces?.Length ?? 0), "EnvCell surface count");
        int numPortals = t.U8((byte)(cell.Portals?.Length ?? 0), "EnvCell portal count");
        int numVisible = t.U16((ushort)(cell.VisibleCells?.Length ?? 0), "EnvCell visible-cell count");

        cell.Surfaces = t.U16Array(cell.Surfaces, numSurfaces, "EnvCell surfaces");
        cell.EnvironmentId = t.U16(cell.EnvironmentId, "EnvCell environment id");
        cell.CellStructure = t.U16(cell.CellStructure, "EnvCell cell structure");
        cell.Position = t.Frame(cell.Position, "EnvCell position");
        cell.Portals = t.BlittedArrayOf(cell.Portals, numPortals, CellPortal.Size, "EnvCell portals");
        cell.VisibleCells = t.U16Array(cell.VisibleCells, numVisible, "EnvCell visible cells");

        if (cell.HasStaticObjs)
        {
            int n = t.Count32(cell.StaticObjects?.Count ?? 0, Stab.Size, "EnvCell static-object count");
            cell.StaticObjects = t.List(cell.StaticObjects, n);
        }
        if (cell.HasRestrictionObj)
            cell.RestrictionObj = t.U32(cell.RestrictionObj, "EnvCell restriction object");
        return cell;
    }

    private void CheckWritable()
    {
        int surfaces = Surfaces?.Length ?? 0, portals = Portals?.Length ?? 0, visible = VisibleCells?.Length ?? 0, statics = StaticObjects?.Count ?? 0;
        if (surfaces > byte.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {surfaces} surfaces, the u8 count holds at most 255");
        if (portals > byte.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {portals} portals, the u8 count holds at most 255");
        if (visible > ushort.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {visible} visible cells, the u16 count holds at most 65535");
        if (!HasStaticObjs && statics != 0)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {statics} static objects but flag HasStaticObjs (0x2) is clear");
        if (!HasRestrictionObj && RestrictionObj != 0)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: RestrictionObj 0x{RestrictionObj:X8} but flag HasRestrictionObj (0x8) is clear");
    }
}
