using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Describes a structure (a building interior or a dungeon) as axis-aligned rooms in its own space and the
/// openings between them, then builds the real dat records: one EnvCell per room, numbered from
/// <c>firstCellPart</c> in the order rooms are added, one Environment holding the (deduplicated) CellStructs, and
/// for a building the shell GfxObj and its BuildInfo. The placement frame maps structure space to landblock space;
/// rooms may lie anywhere (nothing assumes 0..192). Same description, same bytes.
/// </summary>
public sealed class StructureBuilder
{
    private readonly List<Room> _rooms = [];
    private readonly Dictionary<string, int> _byName = [];

    /// <param name="name">Prefix of the qualified cell names ("cottage" → "cottage.vestibule").</param>
    /// <param name="landblock">The landblock 0xXXYY the cells belong to.</param>
    /// <param name="firstCellPart">Cell part of the first room (0x0100 for the first structure of a landblock).</param>
    /// <param name="environmentId">The Environment (0x0D……) holding this structure's CellStructs.</param>
    /// <param name="placement">Structure space → landblock space (see <see cref="Placement.At"/>); identity by default.</param>
    public StructureBuilder(string name, ushort landblock, ushort firstCellPart = CellDatIds.FirstEnvCellPart,
        uint environmentId = 0x0D000100, Frame? placement = null, StructureOptions? options = null)
    {
        if ((environmentId & 0xFFFF0000) != CellDatIds.EnvironmentPrefix)
            throw new ArgumentException($"environment id 0x{environmentId:X8} must be 0x0D000000–0x0D00FFFF (EnvCells store its low 16 bits)");
        if (firstCellPart < CellDatIds.FirstEnvCellPart)
            throw new ArgumentException($"first cell part 0x{firstCellPart:X4} is below 0x0100");
        Name = name;
        Landblock = landblock;
        FirstCellPart = firstCellPart;
        EnvironmentId = environmentId;
        var frame = placement ?? Frame.Identity;
        Frame = frame with { Orientation = Quaternion.Normalize(frame.Orientation) };
        Options = options ?? new StructureOptions();
    }

    public string Name { get; }
    public ushort Landblock { get; }
    public ushort FirstCellPart { get; }
    public uint EnvironmentId { get; }
    public Frame Frame { get; }
    public StructureOptions Options { get; }
    public BuildingOptions? Building { get; private set; }

    /// <summary>The room added under this name.</summary>
    public RoomRef this[string name] => _byName.TryGetValue(name, out int i) ? new RoomRef(i, name) : throw new KeyNotFoundException($"no room '{name}'");

    /// <summary>A box room (also corridors).</summary>
    public RoomRef AddRoom(string name, Box3 box, RoomSurfaces? surfaces = null) =>
        Add(new Room { Name = name, Index = _rooms.Count, Box = box, Surfaces = surfaces ?? Options.Surfaces });

    /// <summary>
    /// A stair cell: drawn as steps, collided as one walkable ramp rising <paramref name="rise"/> from the floor at
    /// the face opposite <paramref name="highEnd"/> to the top at <paramref name="highEnd"/> (the retail cellar
    /// stairs). Openings go in its two end faces (doors there sit on the ramp's end height) or its ceiling.
    /// </summary>
    public RoomRef AddStairs(string name, Box3 box, Face highEnd, float rise, int? steps = null, RoomSurfaces? surfaces = null) =>
        Add(Slope(name, box, highEnd, rise, RoomKind.Stairs, steps ?? Math.Max(1, (int)MathF.Ceiling(rise / 0.2f - 1e-3f)), surfaces));

    /// <summary>A ramp cell: like <see cref="AddStairs"/>, but drawn as the smooth ramp itself.</summary>
    public RoomRef AddRamp(string name, Box3 box, Face highEnd, float rise, RoomSurfaces? surfaces = null) =>
        Add(Slope(name, box, highEnd, rise, RoomKind.Ramp, 0, surfaces));

    /// <summary>Cuts an opening into the face two rooms share: a portal in each, pointing at each other.</summary>
    public StructureBuilder Connect(RoomRef a, RoomRef b, Opening opening)
    {
        Room ra = Get(a), rb = Get(b);
        if (ra == rb) throw new ArgumentException($"cannot connect '{ra.Name}' to itself");
        var (face, rect) = OpeningPlacer.Between(ra, rb, opening);
        CheckRoomFor(ra, face, rect);
        CheckRoomFor(rb, face.Opposite(), rect);
        var pa = AddPortal(ra, face, rect, rb.Index, opening.Passable);
        var pb = AddPortal(rb, face.Opposite(), rect, ra.Index, opening.Passable);
        pa.OtherPortal = rb.Portals.IndexOf(pb);
        pb.OtherPortal = ra.Portals.IndexOf(pa);
        return this;
    }

    /// <summary>Cuts an opening to the outside (OtherCellId 0xFFFF). In a building it is also a building portal.</summary>
    public StructureBuilder AddExit(RoomRef room, Face face, Opening opening)
    {
        var r = Get(room);
        AddPortal(r, face, OpeningPlacer.Exit(r, face, opening), -1, opening.Passable);
        return this;
    }

    /// <summary>
    /// Stands a static object (a GfxObj 0x01…… or Setup 0x02……) in a room: its origin at
    /// <paramref name="position"/> (structure space, inside the room's box), turned <paramref name="yawDegrees"/>
    /// about z. It is written into the room's EnvCell; the model itself goes into the portal dat separately.
    /// </summary>
    public StructureBuilder AddStatic(RoomRef room, uint modelId, Vector3 position, float yawDegrees = 0)
    {
        var r = Get(room);
        if (modelId >> 24 is not (0x01 or 0x02)) throw new ArgumentException($"static model 0x{modelId:X8} is neither a GfxObj (0x01……) nor a Setup (0x02……)");
        var b = r.Box;
        if (!float.IsFinite(position.X + position.Y + position.Z + yawDegrees) || position.X < b.Min.X || position.X > b.Max.X ||
            position.Y < b.Min.Y || position.Y > b.Max.Y || position.Z < b.Min.Z || position.Z > b.Max.Z)
            throw new ArgumentException($"static 0x{modelId:X8} at {position} is not inside room '{r.Name}' ({b.Min}..{b.Max})");
        r.Statics.Add((modelId, position, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, yawDegrees * MathF.PI / 180)));
        return this;
    }

    /// <summary>Wraps the structure in a shell and makes its exits building portals.</summary>
    public StructureBuilder AsBuilding(BuildingOptions options)
    {
        if ((options.ShellId & 0xFF000000) != GfxObj.IdPrefix)
            throw new ArgumentException($"shell id 0x{options.ShellId:X8} is not a GfxObj id (0x01……)");
        Building = options;
        return this;
    }

    public BuiltStructure Build() => new StructureAssembler(this, _rooms).Assemble();

    private Room Slope(string name, Box3 box, Face highEnd, float rise, RoomKind kind, int steps, RoomSurfaces? surfaces)
    {
        if (!highEnd.IsWall()) throw new ArgumentException($"stairs '{name}' must rise towards a wall face, not {highEnd}");
        float length = Box3.Get(box.Size, highEnd.Axis());
        if (!(rise > 0 && rise < box.Size.Z))
            throw new ArgumentException($"stairs '{name}': the rise {rise} must be positive and below the room's height {box.Size.Z}");
        if (rise > length)
            throw new ArgumentException($"stairs '{name}': rising {rise} over {length} is steeper than 45° and would not be walkable");
        return new Room { Name = name, Index = _rooms.Count, Box = box, Surfaces = surfaces ?? Options.Surfaces, Kind = kind, HighEnd = highEnd, Rise = rise, Steps = steps };
    }

    private RoomRef Add(Room room)
    {
        if (string.IsNullOrWhiteSpace(room.Name) || room.Name.Contains('.'))
            throw new ArgumentException($"room name '{room.Name}' must be non-empty and contain no '.'");
        if (_byName.ContainsKey(room.Name)) throw new ArgumentException($"a room named '{room.Name}' already exists");
        if (FirstCellPart + _rooms.Count > CellDatIds.LastEnvCellPart)
            throw new InvalidOperationException($"room '{room.Name}' would get a cell part past 0x{CellDatIds.LastEnvCellPart:X4}");
        foreach (var other in _rooms)
            if (other.Box.InteriorsOverlap(room.Box, OpeningPlacer.Tolerance))
                throw new ArgumentException($"room '{room.Name}' {room.Box} overlaps room '{other.Name}' {other.Box}; cells must not overlap");
        _rooms.Add(room);
        _byName[room.Name] = room.Index;
        return new RoomRef(room.Index, room.Name);
    }

    private Room Get(RoomRef r) =>
        r.Index >= 0 && r.Index < _rooms.Count && _rooms[r.Index].Name == r.Name ? _rooms[r.Index] : throw new ArgumentException($"room '{r.Name}' is not from this builder");

    private static void CheckRoomFor(Room room, Face face, Rect2 rect)
    {
        foreach (var p in room.Portals)
            if (p.Face == face && p.Rect.Overlaps(rect, OpeningPlacer.Tolerance))
                throw new ArgumentException($"an opening {rect} on {face} of '{room.Name}' overlaps another opening {p.Rect}");
        if (room.Portals.Count >= byte.MaxValue) throw new InvalidOperationException($"'{room.Name}' has more portals than an EnvCell holds (255)");
    }

    private static RoomPortal AddPortal(Room room, Face face, Rect2 rect, int other, bool passable)
    {
        CheckRoomFor(room, face, rect);
        var portal = new RoomPortal { Face = face, Rect = rect, OtherRoom = other, Passable = passable };
        room.Portals.Add(portal);
        return portal;
    }
}
