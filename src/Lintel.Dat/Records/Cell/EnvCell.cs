using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// An interior cell (dungeon room, building interior), id <c>0xXXYYnnnn</c> with nnnn ≥ 0x0100 (spec §2.3).
/// Layout: id, flags, id again, u8 surface count, u8 portal count, u16 visible-cell count, u16 surfaces,
/// u16 environment, u16 cell structure, Frame, portals, u16 visible cells, statics (flag 0x2), restriction
/// object (flag 0x8). There is no padding anywhere in an EnvCell.
/// </summary>
public sealed class EnvCell : IDatRecord<EnvCell>
{
    public uint Id { get; set; }

    /// <summary>Raw flags; unknown bits are kept. Bits 0x2 and 0x8 decide which optional tails are present.</summary>
    public EnvCellFlags Flags { get; set; }

    /// <summary>
    /// The id stored a second time after the flags. Null (the normal case, and the default when building from
    /// code) means "same as <see cref="Id"/>"; a differing value read from a file is kept here for exact writes.
    /// </summary>
    public uint? RepeatedId { get; set; }

    /// <summary>Surface ids, low 16 bits (full id = 0x08000000 | v); the CellStruct's polygons index this list. At most 255.</summary>
    public List<ushort> Surfaces { get; set; } = [];

    /// <summary>Environment id, low 16 bits (full id = 0x0D000000 | v).</summary>
    public ushort EnvironmentId { get; set; }

    /// <summary>Key into the Environment's CellStruct dictionary.</summary>
    public ushort CellStructure { get; set; }

    /// <summary>Placement of the cell (landblock-local origin, quaternion stored W, X, Y, Z).</summary>
    public Frame Position { get; set; } = Frame.Identity;

    /// <summary>Portals to neighbouring cells or the outside. At most 255.</summary>
    public List<CellPortal> Portals { get; set; } = [];

    /// <summary>Low 16 bits of the same-landblock cells visible from this one (the client's stab_list). At most 65535.</summary>
    public List<ushort> VisibleCells { get; set; } = [];

    /// <summary>Static objects; written only when <see cref="EnvCellFlags.HasStaticObjs"/> is set.</summary>
    public List<Stab> StaticObjects { get; set; } = [];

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

    public static EnvCell Read(ref DatReader reader)
    {
        var cell = new EnvCell { Id = reader.ReadUInt32("EnvCell id") };
        cell.Flags = (EnvCellFlags)reader.ReadUInt32("EnvCell flags");
        uint second = reader.ReadUInt32("EnvCell repeated id");
        cell.RepeatedId = second == cell.Id ? null : second;

        int numSurfaces = reader.ReadByte("EnvCell surface count");
        int numPortals = reader.ReadByte("EnvCell portal count");
        int numVisible = reader.ReadUInt16("EnvCell visible-cell count");

        reader.CheckCount(numSurfaces, 2, "EnvCell surfaces");
        var surfaces = new List<ushort>(numSurfaces);
        for (int i = 0; i < numSurfaces; i++)
            surfaces.Add(reader.ReadUInt16("EnvCell surface id"));
        cell.Surfaces = surfaces;

        cell.EnvironmentId = reader.ReadUInt16("EnvCell environment id");
        cell.CellStructure = reader.ReadUInt16("EnvCell cell structure");
        cell.Position = reader.ReadFrame();

        reader.CheckCount(numPortals, CellPortal.Size, "EnvCell portals");
        var portals = new List<CellPortal>(numPortals);
        for (int i = 0; i < numPortals; i++)
            portals.Add(CellPortal.Read(ref reader));
        cell.Portals = portals;

        reader.CheckCount(numVisible, 2, "EnvCell visible cells");
        var visible = new List<ushort>(numVisible);
        for (int i = 0; i < numVisible; i++)
            visible.Add(reader.ReadUInt16("EnvCell visible cell"));
        cell.VisibleCells = visible;

        if ((cell.Flags & EnvCellFlags.HasStaticObjs) != 0)
        {
            int n = reader.ReadCount32(Stab.Size, "EnvCell static-object count");
            var statics = new List<Stab>(n);
            for (int i = 0; i < n; i++)
                statics.Add(Stab.Read(ref reader));
            cell.StaticObjects = statics;
        }

        if ((cell.Flags & EnvCellFlags.HasRestrictionObj) != 0)
            cell.RestrictionObj = reader.ReadUInt32("EnvCell restriction object");

        return cell;
    }

    /// <summary>
    /// Writes the payload. Throws <see cref="ArgumentException"/> when a count does not fit its field or when
    /// optional data is present without its flag (it would be silently lost).
    /// </summary>
    public void Write(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        var surfaces = Surfaces ?? [];
        var portals = Portals ?? [];
        var visible = VisibleCells ?? [];
        var statics = StaticObjects ?? [];
        if (surfaces.Count > byte.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {surfaces.Count} surfaces, the u8 count holds at most 255");
        if (portals.Count > byte.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {portals.Count} portals, the u8 count holds at most 255");
        if (visible.Count > ushort.MaxValue)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {visible.Count} visible cells, the u16 count holds at most 65535");
        if (!HasStaticObjs && statics.Count != 0)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: {statics.Count} static objects but flag HasStaticObjs (0x2) is clear");
        if (!HasRestrictionObj && RestrictionObj != 0)
            throw new ArgumentException($"EnvCell 0x{Id:X8}: RestrictionObj 0x{RestrictionObj:X8} but flag HasRestrictionObj (0x8) is clear");

        writer.WriteUInt32(Id);
        writer.WriteUInt32((uint)Flags);
        writer.WriteUInt32(RepeatedId ?? Id);
        writer.WriteByte((byte)surfaces.Count);
        writer.WriteByte((byte)portals.Count);
        writer.WriteUInt16((ushort)visible.Count);
        foreach (var s in surfaces)
            writer.WriteUInt16(s);
        writer.WriteUInt16(EnvironmentId);
        writer.WriteUInt16(CellStructure);
        writer.WriteFrame(Position);
        foreach (var p in portals)
            p.Write(writer);
        foreach (var v in visible)
            writer.WriteUInt16(v);
        if (HasStaticObjs)
        {
            writer.WriteUInt32((uint)statics.Count);
            foreach (var s in statics)
                s.Write(writer);
        }
        if (HasRestrictionObj)
            writer.WriteUInt32(RestrictionObj);
    }
}
