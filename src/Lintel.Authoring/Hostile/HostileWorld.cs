using System.Globalization;
using System.Numerics;
using Lintel.Authoring.Sample;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using static Lintel.Authoring.Hostile.FaceGeometry;

namespace Lintel.Authoring.Hostile;

/// <summary>
/// The hostile world: the shapes real cell data has and the sample world lacks, written as real dats with a manifest
/// (<c>lintel world build --hostile</c>). Deterministic: the same version gives the same bytes. Landblock 0xB0B0 (on
/// flat ground, its eight neighbours flat too) holds two buildings, each turned to an odd yaw so nothing lies on an axis:
/// <list type="bullet">
/// <item>the house (cells 0x0100…): a concave hall (a chimney breast in its north wall, a corner cut at 45°) behind a
/// street door in a wall leaning out 6°; a 0.2 m doorway slab cell into the room behind; a hexagonal door in the 45°
/// corner to a triangular lobby; an octagonal window pane between rooms; a 12-sided arched street door in a wall leaning
/// in 4°; a triangular window pane; a doorway cut through a 0.3 m wall at 50°; a triangular door; and a floor hatch over
/// a 0.15 m lip cell with a ramp through it into a cellar;</item>
/// <item>the tower (cells after the house's): three rooms stacked three high, joined by ramps whose cells meet at
/// portals square to their slope (slanted portals over ramps), landings, a street door and a window pane at the top.</item>
/// </list>
/// Portals have 3 to 12 vertices; stab lists come from <see cref="PvsSolver"/>. The manifest names, for every portal,
/// a place on each side (<c>house.slab-front.hall</c> and <c>house.slab-front.slab</c>: a straight walk from one to
/// the other crosses that portal and no other), every cell (<c>house.hall</c>, …) and views.
/// </summary>
public static class HostileWorld
{
    /// <summary>Bump when the world's content changes.</summary>
    public const int Version = 1;

    /// <summary>The landblock holding both buildings.</summary>
    public const ushort Landblock = 0xB0B0;

    /// <summary>The ground's height (table index 40 of <see cref="LandHeightTables.RetailLike"/>).</summary>
    public static float Ground => LandHeightTables.RetailLike()[GroundIndex];

    /// <summary>Floors stand this far above the ground (the ground never shows through a threshold).</summary>
    public const float FloorLift = 0.02f;

    private const int GroundIndex = 40;
    private const uint HouseEnvironment = 0x0D000301, TowerEnvironment = 0x0D000302;
    private const uint HouseShell = 0x01000A31, TowerShell = 0x01000A32;

    /// <summary>
    /// Writes the world into <paramref name="directory"/> (created if needed) and returns its manifest; waits up to
    /// <paramref name="lockWait"/> for another writer of the same dats (<see cref="WorldFolder.Write"/>).
    /// </summary>
    public static WorldManifest Build(string directory, TimeSpan? lockWait = null) => Build(directory, lockWait, weldSharedVertices: true);

    /// <summary>
    /// As <see cref="Build(string, TimeSpan?)"/>; without <paramref name="weldSharedVertices"/> each cell keeps the corners
    /// its own planes give (a few ulps from its neighbour's, as cells of real data often are): the renderer's test world
    /// for seams between cells that do not share their points exactly.
    /// </summary>
    internal static WorldManifest Build(string directory, TimeSpan? lockWait, bool weldSharedVertices)
    {
        var w = Author(weldSharedVertices);
        WorldFolder.Write(directory, w.CellRecords, w.PortalRecords, w.Manifest, lockWait);
        return w.Manifest;
    }

    internal sealed record Content(List<IDatRecord> CellRecords, List<IDatRecord> PortalRecords, WorldManifest Manifest, IReadOnlyList<BuiltSoupBuilding> Buildings);

    internal static Content Author(bool weldSharedVertices = true)
    {
        float floor = Ground + FloorLift;
        var house = House(Placement.At(new Vector3(60, 60, floor) - Vector3.Transform(new Vector3(6.5f, 6.2f, 0), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 23 * MathF.PI / 180)), 23));
        house.WeldSharedVertices = weldSharedVertices;
        var houseBuilt = house.Build();
        var tower = Tower(Placement.At(new Vector3(132, 108, floor) - Vector3.Transform(new Vector3(2.5f, 3.5f, 0), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, -37 * MathF.PI / 180)), -37),
            (ushort)(CellDatIds.FirstEnvCellPart + house.Cells.Count));
        tower.WeldSharedVertices = weldSharedVertices;
        var towerBuilt = tower.Build();
        var buildings = new[] { houseBuilt, towerBuilt };

        var table = LandHeightTables.RetailLike();
        var cellRecords = new List<IDatRecord>();
        ushort grass = TerrainWord.Make(0, 1, 0);
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
            {
                var id = (ushort)(((Landblock >> 8) + dx) << 8 | ((Landblock & 0xFF) + dy));
                cellRecords.Add(TerrainAuthoring.LandBlock(id, table, (_, _) => table[GroundIndex], (_, _) => grass, hasObjects: id == Landblock));
            }
        cellRecords.Add(new LandBlockInfo
        {
            Id = CellDatIds.LandBlockInfoId(Landblock >> 8, Landblock & 0xFF),
            NumCells = (uint)buildings.Sum(b => b.Cells.Count),
            Buildings = [.. buildings.Select(b => b.Building!)],
        });
        foreach (var b in buildings) cellRecords.AddRange(b.Cells);

        var portal = new List<IDatRecord> { SampleTerrain.RetailShapedRegion("Lintel hostile world", table), SampleBody.Setup() };
        portal.AddRange(SampleBody.Parts());
        portal.AddRange(SampleAssets.MaterialRecords());
        portal.AddRange(SampleLandscape.Records());
        portal.AddRange(SampleScenery.Records());
        foreach (var b in buildings) portal.AddRange(b.PortalRecords);

        var manifest = new WorldManifest { Name = "Lintel hostile world", BodySetup = SampleIds.BodySetup };
        foreach (var b in buildings) Places(manifest, b);
        Views(manifest, houseBuilt, towerBuilt);
        return new Content(cellRecords, portal, manifest, buildings);
    }

    // ------------------------------------------------------------------ the house

    /// <summary>
    /// Building space (metres; the frame turns it 23° about the footprint's middle (6.5, 6.2)), ground floor z 0..3.2:
    /// hall x 0..8, y 0..6 less the chimney breast x 3..5, y 5..6 and the corner cut from (5.5, 0) to (8, 2.5);
    /// lobby in the cut corner; east room x 8..13, y 0..6; behind a 0.2 m wall (y 6..6.2) the back room x 0..8,
    /// y 6.2..12.4; behind a 0.3 m wall (y 6..6.3) the north-east room x 8..13, y 6.3..12.4. The south wall leans out
    /// 6°, the east wall in 4°. Under the back room the cellar x 0.5..7.5, y 6.7..11.9, z −2.9..−0.15, and over it the
    /// hatch x 1..2.4, y 7..10.794 with its 0.15 m lip cell; a 36° ramp climbs from the cellar floor through the lip to
    /// the back room's floor at y 11.
    /// </summary>
    private static SoupBuilding House(Frame frame)
    {
        var b = new SoupBuilding("house", Landblock, CellDatIds.FirstEnvCellPart, HouseEnvironment, frame)
        {
            ShellId = HouseShell,
            ShellSurfaces = SampleAssets.MansionShell,
        };
        const float top = 3.2f;
        var south = Wall(0, 0, 1, 0, lean: 6);
        var east = Wall(13, 0, 13, 1, lean: -4);
        var north = Wall(1, 12.4f, 0, 12.4f);
        var west = Wall(0, 1, 0, 0);
        var roof = Ceiling(top);
        var ground = Floor(0);
        b.Outside(south, east, north, west, roof);
        var rooms = RoomSurfaces.Default;

        var hall = b.AddPrism("hall",
            [south, Wall(5.5f, 0, 8, 2.5f), Wall(8, 2.5f, 8, 6), Wall(8, 6, 5, 6), Wall(5, 6, 5, 5), Wall(5, 5, 3, 5), Wall(3, 5, 3, 6), Wall(3, 6, 0, 6), west],
            ground, roof, rooms);
        var lobby = b.AddPrism("lobby", [south, Wall(8, 0, 8, 1), Wall(8, 2.5f, 5.5f, 0)], ground, roof, SampleAssets.Ochre);
        var eastRoom = b.AddPrism("east-room", [south, east, Wall(13, 6, 8, 6), Wall(8, 6, 8, 5)], ground, roof, SampleAssets.Blue);
        var back = b.AddPrism("back-room", [Wall(0, 6.2f, 8, 6.2f), Wall(8, 6.2f, 8, 12.4f), north, west], ground, roof, rooms);
        var northEast = b.AddPrism("north-east-room", [Wall(8, 6.3f, 13, 6.3f), east, north, Wall(8, 12.4f, 8, 6.3f)], ground, roof, SampleAssets.Ochre);

        // The street door: a pointed arch (5 vertices) in the south wall, leaning out 6°.
        b.Exit("south-door", hall, Face(0), OnWall(south, new(4, 0, 0), Vector3.UnitX, Arch(5, 1.4f, 2.0f)));
        // A hexagonal door in the 45° corner wall into the lobby, and a plain one from the lobby east into the east room.
        var diagonal = Wall(5.5f, 0, 8, 2.5f);
        b.Connect("corner-door", hall, Face(1), lobby, Face(2), OnWall(diagonal, new(6.75f, 1.25f, 0), Vector3.Normalize(new(1, 1, 0)), Arch(6, 1.4f, 1.9f)));
        b.Connect("lobby-door", lobby, Face(1), eastRoom, Face(3), OnWall(Wall(8, 0, 8, 1), new(8, 1.25f, 0), Vector3.UnitY, Rectangle(1.2f, 2.2f)));
        // An octagonal window pane between the hall and the east room.
        b.Connect("octagon-window", hall, Face(2), eastRoom, Face(3), OnWall(Wall(8, 2.5f, 8, 6), new(8, 4.4f, 0), Vector3.UnitY, Regular(8, 0.55f, 1.6f)), passable: false);
        // A 12-sided arch in the east wall, leaning in 4°, and a triangular window pane in the south wall.
        b.Exit("east-door", eastRoom, Face(1), OnWall(east, new(13, 3, 0), Vector3.UnitY, Arch(12, 1.3f, 1.75f)));
        b.Exit("triangle-window", eastRoom, Face(0), OnWall(south, new(10.5f, 0, 0), Vector3.UnitX, [new(-0.6f, 1.0f), new(0.6f, 1.0f), new(0, 2.0f)]), passable: false);

        // A 0.2 m doorway slab from the hall into the back room.
        var slabDoor = OnWall(Wall(3, 6, 0, 6), new(1.4f, 6, 0), Vector3.UnitX, Rectangle(1.2f, 2.2f));
        var slab = b.AddExtrusion("slab", slabDoor, new Vector3(0, 0.2f, 0), rooms);
        b.Connect("slab-front", hall, Face(7), slab, 0, slabDoor);
        b.Connect("slab-back", slab, 1, back, Face(0), [.. slabDoor.Select(v => v + new Vector3(0, 0.2f, 0))]);

        // A doorway through the 0.3 m wall between the east room and the north-east room, cut at 50° to the wall.
        var skewDoor = OnWall(Wall(13, 6, 8, 6), new(10.3f, 6, 0), Vector3.UnitX, Rectangle(1.6f, 2.2f));
        var skewThrough = new Vector3(0.3f / MathF.Tan(50 * MathF.PI / 180), 0.3f, 0);
        var skew = b.AddExtrusion("skew-slab", skewDoor, skewThrough, SampleAssets.Blue);
        b.Connect("skew-front", eastRoom, Face(2), skew, 0, skewDoor);
        b.Connect("skew-back", skew, 1, northEast, Face(0), [.. skewDoor.Select(v => v + skewThrough)]);

        // A triangular door (3 vertices) between the back room and the north-east room.
        b.Connect("triangle-door", back, Face(1), northEast, Face(3), OnWall(Wall(8, 6.2f, 8, 12.4f), new(8, 9.8f, 0), Vector3.UnitY, [new(-1.5f, 0), new(1.5f, 0), new(0, 3.1f)]));

        // The hatch: a 0.15 m lip cell in the back room's floor over the cellar, and a 36° ramp up through it.
        const float lip = -0.15f, cellarFloor = -2.9f;
        float tan = MathF.Tan(RampDegrees * MathF.PI / 180);
        float hatchNorth = 11 + lip / tan; // where the ramp passes the lip's underside
        float rampFoot = 11 + cellarFloor / tan;
        var lipCell = b.AddPrism("lip", [Wall(1, 7, 2.4f, 7), Wall(2.4f, 7, 2.4f, 11), Wall(2.4f, 11, 1, 11), Wall(1, 11, 1, 7)], Floor(lip), Ceiling(0), SampleAssets.Cellar);
        var cellar = b.AddPrism("cellar", [Wall(0.5f, 6.7f, 7.5f, 6.7f), Wall(7.5f, 6.7f, 7.5f, 11.9f), Wall(7.5f, 11.9f, 0.5f, 11.9f), Wall(0.5f, 11.9f, 0.5f, 6.7f)], Floor(cellarFloor), Ceiling(lip), SampleAssets.Cellar);
        b.Connect("hatch-top", lipCell, 1, back, 0, Horizontal(0, 1, 7, 2.4f, 11));
        b.Connect("hatch-bottom", lipCell, 0, cellar, 1, Horizontal(lip, 1, 7, 2.4f, hatchNorth));
        Vector3 R(float x, float y) => new(x, y, (y - 11) * tan);
        // The ramp and the solid under it: in the cellar up to the lip's underside, in the lip up to the floor.
        cellar.Inside.Add((Facing([R(1, rampFoot), R(2.4f, rampFoot), R(2.4f, hatchNorth), R(1, hatchNorth)], Vector3.UnitZ), RoomSurfaces.StairsIndex));
        cellar.Inside.Add((Facing([new(1, rampFoot, cellarFloor), new(1, hatchNorth, cellarFloor), R(1, hatchNorth)], -Vector3.UnitX), RoomSurfaces.WallIndex));
        cellar.Inside.Add((Facing([new(2.4f, rampFoot, cellarFloor), new(2.4f, hatchNorth, cellarFloor), R(2.4f, hatchNorth)], Vector3.UnitX), RoomSurfaces.WallIndex));
        cellar.Inside.Add((Facing([new(1, hatchNorth, cellarFloor), new(2.4f, hatchNorth, cellarFloor), new(2.4f, hatchNorth, lip), new(1, hatchNorth, lip)], Vector3.UnitY), RoomSurfaces.WallIndex));
        lipCell.Inside.Add((Facing([R(1, hatchNorth), R(2.4f, hatchNorth), R(2.4f, 11), R(1, 11)], Vector3.UnitZ), RoomSurfaces.StairsIndex));
        lipCell.Inside.Add((Facing([new(1, hatchNorth, lip), new(1, 11, lip), R(1, 11)], -Vector3.UnitX), RoomSurfaces.WallIndex));
        lipCell.Inside.Add((Facing([new(2.4f, hatchNorth, lip), new(2.4f, 11, lip), R(2.4f, 11)], Vector3.UnitX), RoomSurfaces.WallIndex));
        return b;
    }

    /// <summary>The slope of the cellar ramp through the hatch (degrees).</summary>
    private const float RampDegrees = 36;

    // ------------------------------------------------------------------ the tower

    /// <summary>
    /// Building space (turned −37° about (2.5, 3.5)): rooms x 0..5, y 0..7 stacked three high (z 0..3, 3.2..6.2,
    /// 6.4..9.4); on the east side (x 5..6.6) a landing, a ramp rising 3.2 m northwards over y 1.5..5.5 in two cells that
    /// meet at a portal square to the slope, and a landing up to the middle room; on the west side (x −1.6..0) the same
    /// from the middle room southwards up to the top room. A street door in the bottom room's south wall, a window pane
    /// in the top room's north wall.
    /// </summary>
    private static SoupBuilding Tower(Frame frame, ushort firstCell)
    {
        var b = new SoupBuilding("tower", Landblock, firstCell, TowerEnvironment, frame) { ShellId = TowerShell, ShellSurfaces = ShellSurfaces.Default };
        var south = Wall(0, 0, 1, 0);
        var north = Wall(1, 7, 0, 7);
        var west = Wall(-1.6f, 1, -1.6f, 0);
        var east = Wall(6.6f, 0, 6.6f, 1);
        const float roof = 9.4f;
        b.Outside(south, east, north, west, Ceiling(roof));
        var rooms = RoomSurfaces.Default;
        var stone = SampleAssets.Dungeon;
        var x0In = Wall(0, 1, 0, 0);      // the rooms' west wall, facing east
        var x5In = Wall(5, 0, 5, 1);      // the rooms' east wall, facing west
        var x0Out = Wall(0, 0, 0, 1);     // the west stack's east wall, facing west
        var x5Out = Wall(5, 1, 5, 0);     // the east stack's west wall, facing east
        SoupCell Room(string name, float z0, float z1) => b.AddPrism(name, [south, x5In, north, x0In], Floor(z0), Ceiling(z1), rooms);
        var t1 = Room("bottom", 0, 3);
        var t2 = Room("middle", 3.2f, 6.2f);
        var t3 = Room("top", 6.4f, 9.4f);

        // East stack: landing, ramp (two cells meeting square to the slope), landing.
        const float rise = 3.2f, run = 4, headroom = 2.6f;
        float tan = rise / run;
        var up = Vector3.Normalize(new Vector3(0, run, rise));
        var a0 = b.AddPrism("east-landing", [south, east, Wall(6.6f, 1.5f, 5, 1.5f), x5Out], Floor(0), Ceiling(3), stone);
        var slantE = Plane3.Through(new Vector3(5, 3.5f, tan * 2), -up);
        var r1a = b.AddPrism("east-ramp-low", [Wall(5, 1.5f, 6.6f, 1.5f), east, slantE, x5Out],
            SlopedFloor(new(0, 1), tan, new(5, 1.5f, 0)), SlopedCeiling(new(0, 1), tan, new(5, 1.5f, headroom)), stone, RoomSurfaces.StairsIndex);
        var r1b = b.AddPrism("east-ramp-high", [slantE.Flip(), east, Wall(6.6f, 5.5f, 5, 5.5f), x5Out],
            SlopedFloor(new(0, 1), tan, new(5, 1.5f, 0)), SlopedCeiling(new(0, 1), tan, new(5, 1.5f, headroom)), stone, RoomSurfaces.StairsIndex);
        var a1 = b.AddPrism("east-upper-landing", [Wall(5, 5.5f, 6.6f, 5.5f), east, north, x5Out], Floor(rise), Ceiling(rise + 3), stone);
        b.Connect("bottom-east-door", t1, Face(1), a0, Face(3), OnWall(x5In, new(5, 0.75f, 0), Vector3.UnitY, Rectangle(1.2f, 2.2f)));
        b.Connect("east-ramp-foot", a0, Face(2), r1a, Face(0), Quad(new(5, 1.5f, 0), new(6.6f, 1.5f, 0), new(6.6f, 1.5f, headroom), new(5, 1.5f, headroom)));
        b.Connect("east-ramp-slant", r1a, Face(2), r1b, Face(0), SlantSection(r1a, 2));
        b.Connect("east-ramp-head", r1b, Face(2), a1, Face(0), Quad(new(5, 5.5f, rise), new(6.6f, 5.5f, rise), new(6.6f, 5.5f, rise + headroom), new(5, 5.5f, rise + headroom)));
        b.Connect("middle-east-door", a1, Face(3), t2, Face(1), OnWall(x5In, new(5, 6.25f, rise), Vector3.UnitY, Rectangle(1.2f, 2.2f)));

        // West stack: from the middle room's west door southwards up to the top room.
        var upW = Vector3.Normalize(new Vector3(0, -run, rise));
        const float z2 = 3.2f, z3 = 6.4f;
        var b0 = b.AddPrism("west-landing", [Wall(-1.6f, 5.5f, 0, 5.5f), x0Out, north, west], Floor(z2), Ceiling(z2 + 3), stone);
        var slantW = Plane3.Through(new Vector3(0, 3.5f, z2 + tan * 2), -upW);
        var r2a = b.AddPrism("west-ramp-low", [slantW, x0Out, Wall(0, 5.5f, -1.6f, 5.5f), west],
            SlopedFloor(new(0, -1), tan, new(0, 5.5f, z2)), SlopedCeiling(new(0, -1), tan, new(0, 5.5f, z2 + headroom)), stone, RoomSurfaces.StairsIndex);
        var r2b = b.AddPrism("west-ramp-high", [Wall(-1.6f, 1.5f, 0, 1.5f), x0Out, slantW.Flip(), west],
            SlopedFloor(new(0, -1), tan, new(0, 5.5f, z2)), SlopedCeiling(new(0, -1), tan, new(0, 5.5f, z2 + headroom)), stone, RoomSurfaces.StairsIndex);
        var b1 = b.AddPrism("west-upper-landing", [south, x0Out, Wall(0, 1.5f, -1.6f, 1.5f), west], Floor(z3), Ceiling(z3 + 3), stone);
        b.Connect("middle-west-door", t2, Face(3), b0, Face(1), OnWall(x0In, new(0, 6.25f, z2), Vector3.UnitY, Rectangle(1.2f, 2.2f)));
        b.Connect("west-ramp-foot", b0, Face(0), r2a, Face(2), Quad(new(-1.6f, 5.5f, z2), new(0, 5.5f, z2), new(0, 5.5f, z2 + headroom), new(-1.6f, 5.5f, z2 + headroom)));
        b.Connect("west-ramp-slant", r2a, Face(0), r2b, Face(2), SlantSection(r2a, 0));
        b.Connect("west-ramp-head", r2b, Face(0), b1, Face(2), Quad(new(-1.6f, 1.5f, z3), new(0, 1.5f, z3), new(0, 1.5f, z3 + headroom), new(-1.6f, 1.5f, z3 + headroom)));
        b.Connect("top-west-door", b1, Face(1), t3, Face(3), OnWall(x0In, new(0, 0.75f, z3), Vector3.UnitY, Rectangle(1.2f, 2.2f)));

        // The street door and a window pane (10 vertices) at the top.
        b.Exit("tower-door", t1, Face(0), OnWall(south, new(2.5f, 0, 0), Vector3.UnitX, Arch(4, 1.3f, 2.3f)));
        b.Exit("tower-window", t3, Face(2), OnWall(north, new(2.5f, 7, z3), Vector3.UnitX, Regular(10, 0.5f, 1.5f)), passable: false);
        return b;
    }

    /// <summary>A ramp cell's slanted end face (the whole of it: the portal to the next ramp cell).</summary>
    private static Vector3[] SlantSection(SoupCell cell, int wall) => [.. cell.Faces[Face(wall)].Outline];

    // ------------------------------------------------------------------ places and views

    private static void Places(WorldManifest m, BuiltSoupBuilding built)
    {
        var b = built.Design;
        var frame = AFrame.FromDat(b.Frame);
        foreach (var cell in b.Cells)
            if (FloorSpot(cell) is { } spot)
                m.Places.Add(Place($"{b.Name}.{cell.Name}", b.CellId(cell), frame.LocalToGlobal(spot), $"the middle of the {b.Name}'s {cell.Name} ({Hex(b.CellId(cell))})"));
        foreach (var o in b.Openings)
        {
            if (o.Name is "hatch-top" or "hatch-bottom") continue; // below: the ramp's places
            var (pa, pb) = Sides(o);
            string what = o.Passable ? "door" : "window (a pane: seen through, not walked through)";
            string other = o.B?.Name ?? "street";
            m.Places.Add(Place($"{b.Name}.{o.Name}.{o.A.Name}", b.CellId(o.A), frame.LocalToGlobal(pa), $"in the {o.A.Name} before the {b.Name}'s {o.Name} {what} ({o.Polygon.Length} vertices) into the {other}; walk straight to {b.Name}.{o.Name}.{other} to cross it"));
            var pbGlobal = frame.LocalToGlobal(pb);
            uint bCell = o.B is { } cb ? b.CellId(cb) : LandCell(pbGlobal);
            m.Places.Add(Place($"{b.Name}.{o.Name}.{other}", bCell, pbGlobal, $"in the {other} beyond the {b.Name}'s {o.Name} {what} ({o.Polygon.Length} vertices) from the {o.A.Name}; walk straight to {b.Name}.{o.Name}.{o.A.Name} to cross it"));
        }
        if (b.Name == "house")
        {
            // The ramp through the hatch: on it in the cellar, where the foot centre is in the lip, and on the floor past it.
            float tan = MathF.Tan(RampDegrees * MathF.PI / 180);
            float lift = 0.48f / MathF.Cos(RampDegrees * MathF.PI / 180) - 0.475f;
            Vector3 OnRamp(float y) => new(1.7f, y, (y - 11) * tan + lift + RampClearance);
            float lipY = 11 + (-0.075f - 0.475f - lift) / tan; // foot centre 0.075 m below the floor: in the lip
            var cellar = b.Cell("cellar");
            var lipCell = b.Cell("lip");
            var back = b.Cell("back-room");
            const string ramp = "the 36° ramp up through the hatch (x 1..2.4, along +y)";
            m.Places.Add(Place("house.hatch-bottom.cellar", b.CellId(cellar), frame.LocalToGlobal(OnRamp(8.2f)), $"on {ramp}, low in the cellar; walk straight to house.hatch-bottom.lip"));
            m.Places.Add(Place("house.hatch-bottom.lip", b.CellId(lipCell), frame.LocalToGlobal(OnRamp(lipY)), $"on {ramp}, the foot centre in the 0.15 m lip cell; walk straight to house.hatch-bottom.cellar or house.hatch-top.back-room"));
            m.Places.Add(Place("house.hatch-top.lip", b.CellId(lipCell), frame.LocalToGlobal(OnRamp(lipY)), "the same spot as house.hatch-bottom.lip"));
            m.Places.Add(Place("house.hatch-top.back-room", b.CellId(back), frame.LocalToGlobal(new Vector3(1.7f, 11.8f, 0.005f)), "on the back room's floor 0.8 m past the top of the ramp; walk straight to house.hatch-top.lip to go down"));
        }
    }

    /// <summary>How far from an opening's plane its inside places stand (m); outside a building, past the wall's thickness too.</summary>
    private const float SideDistance = 0.9f, StreetDistance = 1.4f;

    /// <summary>
    /// The two sides of an opening: foot points either side of it, on a line through its middle along its own normal;
    /// up and down the slope for a portal square to a ramp; along the passage for a doorway cell, whose side is its middle.
    /// </summary>
    private static (Vector3 A, Vector3 B) Sides(SoupOpening o)
    {
        var face = o.A.Faces.First(f => f.Openings.Contains(o));
        var outOfA = -face.Plane.Normal;
        var foot = BottomMiddle(o.Polygon);
        if (IsDoorwayCell(o.A) || (o.B != null && IsDoorwayCell(o.B)))
        {
            var slab = IsDoorwayCell(o.A) ? o.A : o.B!;
            var passage = Centroid(slab.Faces[1].Outline) - Centroid(slab.Faces[0].Outline);
            var dir = Vector3.Normalize(passage with { Z = 0 });
            if (Vector3.Dot(dir, outOfA) < 0) dir = -dir;
            // Into the slab from its near end: half the passage; out of it at the far end: beyond it.
            var middle = o.A == slab ? foot - (Vector3.Dot(dir, passage) > 0 ? passage : -passage) / 2 : foot + (Vector3.Dot(dir, passage) > 0 ? passage : -passage) / 2;
            return o.A == slab ? (Lift(middle), Lift(foot + dir * SideDistance)) : (Lift(foot - dir * SideDistance), Lift(middle));
        }
        var h = Vector3.Normalize(outOfA with { Z = 0 });
        if (MathF.Abs(outOfA.Z) > 0.2f)
        {
            // A portal square to a ramp: the sides lie up and down the ramp.
            return (FootOnFloor(o.A, foot - h), FootOnFloor(o.B!, foot + h));
        }
        var a = FootOnFloor(o.A, foot - h * SideDistance);
        if (o.B == null) return (a, (foot + h * StreetDistance) with { Z = -FloorLift + 0.005f });
        return (a, FootOnFloor(o.B, foot + h * SideDistance));
    }

    /// <summary>
    /// Where the human rests on a cell's floor (face 0, level or a ramp) over (x, y): the floor plus r / n.z less the foot
    /// sphere's height; on a ramp 2 mm more (placement counts a sphere resting exactly on a slope as blocked, to the float; the
    /// body settles on its first tick).
    /// </summary>
    private static Vector3 FootOnFloor(SoupCell cell, Vector3 at)
    {
        var plane = cell.Faces[0].Plane;
        var n = plane.Normal;
        float z = (plane.D - n.X * at.X - n.Y * at.Y) / n.Z;
        return new Vector3(at.X, at.Y, z + SampleBody.RestLift(n.Z) + (n.Z < 0.999f ? RampClearance : 0));
    }

    private const float RampClearance = 0.002f;

    private static bool IsDoorwayCell(SoupCell cell) => cell.Name.EndsWith("slab", StringComparison.Ordinal);

    private static Vector3 Lift(Vector3 floorPoint) => floorPoint + new Vector3(0, 0, 0.005f);

    private static Vector3 BottomMiddle(Vector3[] polygon)
    {
        float z = polygon.Min(v => v.Z);
        var low = polygon.Where(v => v.Z < z + 0.01f).ToList();
        return Centroid(low) with { Z = z };
    }

    /// <summary>A spot in the middle of a cell's floor (landings and rooms; not doorway slabs, ramps or the lip).</summary>
    private static Vector3? FloorSpot(SoupCell cell)
    {
        if (IsDoorwayCell(cell) || cell.Name.Contains("ramp") || cell.Name == "lip" || cell.Name == "lobby") return null;
        var floor = cell.Faces[0].Outline;
        if (cell.Name == "hall") return new Vector3(2, 2.5f, 0.005f);
        if (cell.Name == "cellar") return new Vector3(5, 9, floor[0].Z + 0.005f);
        var c = Centroid(floor);
        return c with { Z = c.Z + 0.005f };
    }

    private static void Views(WorldManifest m, BuiltSoupBuilding house, BuiltSoupBuilding tower)
    {
        void View(string name, BuiltSoupBuilding b, string cell, Vector3 local, float yawLocal, float pitch, string description)
        {
            var frame = AFrame.FromDat(b.Design.Frame);
            var eye = frame.LocalToGlobal(local + new Vector3(0, 0, 1.6f));
            float yaw = Normalize(yawLocal - Yaw(b.Design.Frame));
            uint id = cell == "street" ? LandCell(eye) : b.Design.CellId(b.Design.Cell(cell));
            m.Views.Add(new ManifestView { Name = name, Eye = new Position(new CellId(id), Round(eye)), Yaw = MathF.Round(yaw, 2), Pitch = pitch, Fov = 70, Description = description });
        }
        View("house-south-door-from-street", house, "street", new Vector3(4, -4, 0), 0, -4, "on the street looking north at the house's leaning pointed-arch door and into the hall");
        View("house-hall-to-slab", house, "hall", new Vector3(1.4f, 3, 0), 0, 0, "in the hall looking north through the 0.2 m doorway slab into the back room");
        View("house-corner-door", house, "hall", new Vector3(4.5f, 2.8f, 0), 135, -5, "in the hall looking south-east through the hexagonal door in the 45° corner into the lobby");
        View("house-octagon-window", house, "hall", new Vector3(6.5f, 4.4f, 0), 90, 0, "in the hall looking east through the octagonal window pane into the east room");
        View("house-hatch-from-above", house, "back-room", new Vector3(1.7f, 12.1f, 0), 180, -45, "in the back room looking down the hatch and its ramp into the cellar");
        View("house-cellar-up-hatch", house, "cellar", new Vector3(1.7f, 7.0f, -2.9f), 0, 30, "at the foot of the ramp looking up through the lip cell into the back room");
        View("house-skew-doorway", house, "east-room", new Vector3(9.6f, 4.6f, 0), 40, 0, "in the east room looking through the doorway cut at 50° into the north-east room");
        View("tower-ramp-slant", tower, "east-landing", new Vector3(5.8f, 0.8f, 0), 0, 20, "on the tower's east landing looking up the ramp across the portal square to its slope");
        View("tower-door-from-street", tower, "street", new Vector3(2.5f, -4, 0), 0, 10, "outside the tower looking at its door and up its three storeys");
    }

    // ------------------------------------------------------------------ shapes

    private static int Face(int wall) => 2 + wall;

    /// <summary>A wall through the footprint edge a → b (the cell to its left), its top leaning <paramref name="lean"/>° outwards (negative: inwards) about the edge at <paramref name="pivotZ"/>.</summary>
    private static Plane3 Wall(float ax, float ay, float bx, float by, float lean = 0, float pivotZ = 0)
    {
        var d = Vector2.Normalize(new Vector2(bx - ax, by - ay));
        var inward = new Vector3(-d.Y, d.X, 0);
        float l = lean * MathF.PI / 180;
        return Plane3.Through(new Vector3(ax, ay, pivotZ), inward * MathF.Cos(l) + Vector3.UnitZ * MathF.Sin(l));
    }

    private static Plane3 Floor(float z) => new(Vector3.UnitZ, z);

    private static Plane3 Ceiling(float z) => new(-Vector3.UnitZ, -z);

    /// <summary>z = through.Z + tan · (dir · (p − through)): a floor rising along <paramref name="dir"/>.</summary>
    private static Plane3 SlopedFloor(Vector2 dir, float tan, Vector3 through) => Plane3.Through(through, new Vector3(-tan * dir.X, -tan * dir.Y, 1));

    private static Plane3 SlopedCeiling(Vector2 dir, float tan, Vector3 through) => Plane3.Through(through, -new Vector3(-tan * dir.X, -tan * dir.Y, 1));

    /// <summary>
    /// A 2-D outline (u across the wall, v up it along its own lean) placed on a wall: u along <paramref name="along"/>
    /// from <paramref name="origin"/>, a point on the wall's foot.
    /// </summary>
    private static Vector3[] OnWall(Plane3 wall, Vector3 origin, Vector3 along, IEnumerable<Vector2> outline)
    {
        var n = wall.Normal;
        var u = Vector3.Normalize(along - n * Vector3.Dot(along, n));
        var v = Vector3.Normalize(Vector3.UnitZ - n * n.Z);
        var o = origin - n * wall.Distance(origin);
        return [.. outline.Select(p => o + u * p.X + v * p.Y)];
    }

    private static Vector2[] Rectangle(float width, float height) => [new(-width / 2, 0), new(width / 2, 0), new(width / 2, height), new(-width / 2, height)];

    /// <summary>An arch of <paramref name="vertices"/> vertices: a flat sill, straight jambs up to <paramref name="spring"/>, a round head.</summary>
    private static Vector2[] Arch(int vertices, float width, float spring)
    {
        var p = new List<Vector2> { new(-width / 2, 0), new(width / 2, 0) };
        int arc = vertices - 2;
        for (int i = 0; i < arc; i++)
        {
            float a = MathF.PI * i / (arc - 1);
            p.Add(new Vector2(width / 2 * MathF.Cos(a), spring + width / 2 * MathF.Sin(a)));
        }
        return [.. p];
    }

    /// <summary>A regular polygon of <paramref name="vertices"/> corners, radius <paramref name="radius"/>, centred <paramref name="height"/> up the wall.</summary>
    private static Vector2[] Regular(int vertices, float radius, float height) =>
        [.. Enumerable.Range(0, vertices).Select(i => new Vector2(radius * MathF.Cos(2 * MathF.PI * (i + 0.5f) / vertices), height + radius * MathF.Sin(2 * MathF.PI * (i + 0.5f) / vertices)))];

    private static Vector3[] Quad(Vector3 a, Vector3 b, Vector3 c, Vector3 d) => [a, b, c, d];

    private static Vector3[] Horizontal(float z, float x0, float y0, float x1, float y1) => [new(x0, y0, z), new(x1, y0, z), new(x1, y1, z), new(x0, y1, z)];

    // Heights round up to the millimetre: a foot rounded down would start its sphere inside the floor or ramp under it.
    private static ManifestPlace Place(string name, uint cell, Vector3 foot, string description) =>
        new() { Name = name, Position = new Position(new CellId(cell), new Vector3(MathF.Round(foot.X, 3), MathF.Round(foot.Y, 3), MathF.Ceiling(foot.Z * 1000) / 1000)), Description = description };

    private static uint LandCell(Vector3 p) => CellId.LandCell(Landblock >> 8, Landblock & 0xFF, (int)(p.X / 24), (int)(p.Y / 24)).Value;

    private static string Hex(uint id) => $"0x{id:X8}";

    private static Vector3 Round(Vector3 v) => new(MathF.Round(v.X, 3), MathF.Round(v.Y, 3), MathF.Round(v.Z, 3));

    private static float Yaw(Frame f)
    {
        var x = Vector3.Transform(Vector3.UnitX, f.Orientation);
        return MathF.Atan2(x.Y, x.X) * 180 / MathF.PI; // counter-clockwise from +x
    }

    // A view's yaw is a compass heading (0 = +y, 90 = +x, clockwise); a building-local heading turns with the frame.
    private static float Normalize(float degrees)
    {
        float d = degrees % 360;
        if (d < 0) d += 360;
        return d;
    }

    internal static string F(float v) => v.ToString("0.###", CultureInfo.InvariantCulture);
}
