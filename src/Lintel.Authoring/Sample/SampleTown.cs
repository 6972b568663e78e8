using System.Numerics;
using static Lintel.Authoring.Sample.SampleManifest;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The town block 0xA9B4: the cottage (cells 0x0100–0x0103) on the bank north of the street, its door on the
/// street's edge, and the two-storey inn (0x0104–0x0110) south of the street, turned 180° so its front door
/// faces north onto it. Both stand inside one land cell each, on terrain at or below their floors.
/// </summary>
internal static class SampleTown
{
    /// <summary>Landblock-local origin of the cottage: the middle of its street door's inner edge, at the street height.</summary>
    public static Vector3 CottageOrigin(SampleTerrain t) => new(30, 96.5f, t.Street);

    /// <summary>Landblock-local origin of the inn (turned 180°): the middle of its front door's inner edge.</summary>
    public static Vector3 InnOrigin(SampleTerrain t) => new(108, 69.7f, t.Street);

    public static IReadOnlyList<BuiltStructure> Build(SampleTerrain terrain, SampleManifest manifest)
    {
        var cottage = Cottage(terrain, manifest);
        var inn = Inn(terrain, manifest, (ushort)(cottage.FirstCellPart + cottage.Cells.Count));
        return [cottage, inn];
    }

    /// <summary>
    /// Structure space (yaw 0, so it is landblock space shifted by the origin): the vestibule x −1.5..1.5,
    /// y 0..2.5 behind the street door in its south wall; the main room x −4.5..4.5, y 2.5..8.5 (a window in its
    /// west wall); stairs x 4.5..10, y 3.5..5.5 falling 4 m eastwards from the main floor; the cellar x 10..15,
    /// y 1.5..7.5, z −4..−1.6, under open ground east of the house. Walls 0.3 m thick, so the door's outer face
    /// is at y = −0.3.
    /// </summary>
    private static BuiltStructure Cottage(SampleTerrain terrain, SampleManifest m)
    {
        var site = Site.At(SampleIds.Town, CottageOrigin(terrain));
        var s = new StructureBuilder("cottage", SampleIds.Town, 0x0100, SampleIds.CottageEnvironment, site.Frame);
        var vestibule = s.AddRoom("vestibule", Box(-1.5f, 0, 0, 1.5f, 2.5f, 2.8f));
        var main = s.AddRoom("main", Box(-4.5f, 2.5f, 0, 4.5f, 8.5f, 3.0f));
        var stairs = s.AddStairs("stairs", Box(4.5f, 3.5f, -4, 10, 5.5f, 3.0f), Face.West, rise: 4);
        var cellar = s.AddRoom("cellar", Box(10, 1.5f, -4, 15, 7.5f, -1.6f), SampleAssets.Cellar);
        s.Connect(vestibule, main, Opening.Door(1.2f, 2.2f));
        s.Connect(main, stairs, Opening.Door(1.2f, 2.2f));
        s.Connect(stairs, cellar, Opening.Door(1.2f, 2.2f));
        s.AddExit(vestibule, Face.South, Opening.Door(1.4f, 2.3f));
        s.AddExit(main, Face.West, Opening.Window(1.2f, 1.0f, sill: 1.0f));
        s.AsBuilding(new BuildingOptions(SampleIds.CottageShell) { FoundationDepth = 1.5f, RoofRise = 1.6f });
        var built = s.Build();

        float z = terrain.Street;
        var door0 = site.At(-0.7f, -0.3f, 0);
        var door1 = site.At(0.7f, 0, 2.3f);
        string frame = $"door frame x {F(door0.X)}..{F(door1.X)}, z {F(door0.Z)}..{F(door1.Z)}, from its outer face y = {F(door0.Y)} to the vestibule wall y = {F(door1.Y)}; it faces south (yaw 180)";
        var street = site.At(0, -2.8f, 0);
        m.Place("street.cottage-door", SampleTerrain.LandCellAt(SampleIds.Town, street.X, street.Y).Value, street with { Z = terrain.FootAt(SampleIds.Town, street.X, street.Y) },
            $"outdoors on the street, 2.5 m south of the cottage's street door; walk north (yaw 0) to enter; the street is flat at z {F(z)}; {frame}");
        m.PlaceOnFloor("cottage.door-inside", built.CellId("vestibule"), site.At(0, 0.7f, 0),
            $"just inside the cottage's street door, 0.7 m from the vestibule wall, facing out (south, yaw 180); {frame}");
        m.PlaceOnFloor("cottage.vestibule", built.CellId("vestibule"), site.At(0, 1.25f, 0), $"middle of the vestibule (x {F(site.At(-1.5f, 0, 0).X)}..{F(site.At(1.5f, 0, 0).X)}, y {F(site.At(0, 0, 0).Y)}..{F(site.At(0, 2.5f, 0).Y)}, floor z {F(z)}); the main room is north through a 1.2 m door");
        m.PlaceOnFloor("cottage.main", built.CellId("main"), site.At(0, 5.5f, 0), $"middle of the main room (floor z {F(z)}); the stairs door is in its east wall at x {F(site.At(4.5f, 0, 0).X)}, y {F(site.At(0, 3.9f, 0).Y)}..{F(site.At(0, 5.1f, 0).Y)}; a window in its west wall");
        // The stair ramp falls from z 0 at x = 4.5 to z −4 at x = 10 (structure); 0.6 m down from the top.
        const float run = 5.5f, rise = 4f, topInset = 0.6f;
        float rampZ = -rise * topInset / run;
        m.Place("cottage.stairs-top", built.CellId("stairs"), site.At(4.5f + topInset, 4.5f, rampZ + SlopeLift(rise, run)),
            $"on the cellar stairs 0.6 m below their top; the stairs fall east from the main floor (z {F(z)}) at x {F(site.At(4.5f, 0, 0).X)} to the cellar floor (z {F(z - 4)}) at x {F(site.At(10, 0, 0).X)}, y {F(site.At(0, 3.5f, 0).Y)}..{F(site.At(0, 5.5f, 0).Y)}: 20 drawn steps, one walkable 36° ramp for physics; foot where the foot sphere rests on the ramp");
        m.PlaceOnFloor("cottage.cellar", built.CellId("cellar"), site.At(12.5f, 4.5f, -4), $"middle of the cellar (floor z {F(z - 4)}, ceiling z {F(z - 1.6f)}, under open ground east of the house); the stairs door is in its west wall at x {F(site.At(10, 0, 0).X)}");

        m.View("cottage-door-from-inside", built.CellId("vestibule"), site.At(0, 2.1f, 0), 180, -5, "in the vestibule looking out of the street door onto the street");
        var outside = site.At(0, -5.3f, 0);
        m.View("cottage-door-from-street", SampleTerrain.LandCellAt(SampleIds.Town, outside.X, outside.Y).Value, outside with { Z = terrain.FootAt(SampleIds.Town, outside.X, outside.Y) }, 0, -3,
            "on the street 5 m south of the cottage, looking north at its open door and the main room behind");
        m.View("cellar-up-stairs", built.CellId("cellar"), site.At(11, 4.5f, -4), 270, 20, "in the cellar 1 m from the stairs door, looking west up the steps to the main room's door");
        return built;
    }

    /// <summary>
    /// Structure space (the inn is turned 180°: structure +y is landblock −y). Ground floor z 0..3.2: hall
    /// x −3..3, y 0..5 behind the front door; snug (west) and office (east) beside it; room-1, room-2, room-3 in a
    /// line x −9..9, y 5..11, joined by doors at x = ±3 on y = 8; pantry, stairs (rising 3.4 m eastwards) and
    /// kitchen along the back, y 11..14. Upper floor z 3.4..6.2: the landing over the kitchen and three bedrooms.
    /// Exits: front door, side door (room-3), back door (kitchen), windows in room-1, the snug and bedroom-1.
    /// </summary>
    private static BuiltStructure Inn(SampleTerrain terrain, SampleManifest m, ushort firstCell)
    {
        var site = Site.At(SampleIds.Town, InnOrigin(terrain), 180);
        var s = new StructureBuilder("inn", SampleIds.Town, firstCell, SampleIds.InnEnvironment, site.Frame);
        const float g = 3.2f, up = 3.4f, top = 6.2f;
        var hall = s.AddRoom("hall", Box(-3, 0, 0, 3, 5, g));
        var room1 = s.AddRoom("room-1", Box(-9, 5, 0, -3, 11, g));
        var room2 = s.AddRoom("room-2", Box(-3, 5, 0, 3, 11, g), SampleAssets.Ochre);
        var room3 = s.AddRoom("room-3", Box(3, 5, 0, 9, 11, g), SampleAssets.Blue);
        var snug = s.AddRoom("snug", Box(-9, 0, 0, -3, 5, g));
        var office = s.AddRoom("office", Box(3, 0, 0, 9, 5, g));
        var pantry = s.AddRoom("pantry", Box(-9, 11, 0, -5, 14, g));
        var stairs = s.AddStairs("stairs", Box(-5, 11, 0, 1, 14, top), Face.East, rise: up);
        var kitchen = s.AddRoom("kitchen", Box(1, 11, 0, 9, 14, g));
        var landing = s.AddRoom("landing", Box(1, 11, up, 9, 14, top));
        var bed1 = s.AddRoom("bedroom-1", Box(1, 5, up, 9, 11, top));
        var bed2 = s.AddRoom("bedroom-2", Box(-5, 5, up, 1, 11, top));
        var bed3 = s.AddRoom("bedroom-3", Box(-9, 5, up, -5, 11, top));
        s.Connect(hall, room2, Opening.Door(1.4f, 2.3f));
        s.Connect(room1, room2, Opening.Door(1.2f, 2.2f));
        s.Connect(room2, room3, Opening.Door(1.2f, 2.2f));
        s.Connect(hall, snug, Opening.Door(1.2f, 2.2f));
        s.Connect(hall, office, Opening.Door(1.2f, 2.2f));
        s.Connect(room1, pantry, Opening.Door(1.0f, 2.2f));
        s.Connect(pantry, stairs, Opening.Door(1.2f, 2.2f));
        s.Connect(stairs, landing, Opening.Door(1.2f, 2.2f));
        s.Connect(room3, kitchen, Opening.Door(1.2f, 2.2f));
        s.Connect(landing, bed1, Opening.Door(1.2f, 2.2f));
        s.Connect(bed1, bed2, Opening.Door(1.2f, 2.2f));
        s.Connect(bed2, bed3, Opening.Door(1.2f, 2.2f));
        s.AddExit(hall, Face.South, Opening.Door(1.4f, 2.3f));
        s.AddExit(room3, Face.East, Opening.Door(1.2f, 2.2f));
        s.AddExit(kitchen, Face.North, Opening.Door(1.2f, 2.2f));
        s.AddExit(room1, Face.West, Opening.Window(1.2f, 1.0f, sill: 1.0f));
        s.AddExit(snug, Face.South, Opening.Window(1.4f, 1.1f, sill: 0.9f));
        s.AddExit(bed1, Face.East, Opening.Window(1.2f, 1.0f, sill: 1.0f));
        s.AsBuilding(new BuildingOptions(SampleIds.InnShell) { RoofRise = 2.2f });
        var built = s.Build();

        float z = terrain.Street;
        var front0 = site.At(0.7f, -0.3f, 0);
        var front1 = site.At(-0.7f, 0, 2.3f);
        var street = site.At(0, -2.8f, 0);
        m.Place("street.inn-door", SampleTerrain.LandCellAt(SampleIds.Town, street.X, street.Y).Value, street with { Z = terrain.FootAt(SampleIds.Town, street.X, street.Y) },
            $"outdoors on the street 2.5 m north of the inn's front door; walk south (yaw 180) to enter; front door frame x {F(front0.X)}..{F(front1.X)}, z {F(z)}..{F(z + 2.3f)}, outer face y = {F(front0.Y)}, inner y = {F(front1.Y)}, facing north");
        m.PlaceOnFloor("inn.hall", built.CellId("hall"), site.At(0, 2.5f, 0), $"the inn's entrance hall behind the front door (floor z {F(z)}); room-2 is south through a 1.4 m door");
        m.PlaceOnFloor("inn.room-1", built.CellId("room-1"), site.At(-6, 8, 0), $"first of the three rooms in a line (east end); doors to room-2 and room-3 lie west of it on y = {F(site.At(0, 8, 0).Y)}");
        m.PlaceOnFloor("inn.room-2", built.CellId("room-2"), site.At(0, 8, 0), "middle room of the line (ochre walls), south of the hall");
        m.PlaceOnFloor("inn.room-3", built.CellId("room-3"), site.At(6, 8, 0), $"third room of the line (west end, pale blue walls); a side door in its west wall at x {F(site.At(9.3f, 0, 0).X)} leads outside");
        m.PlaceOnFloor("inn.stairs-bottom", built.CellId("pantry"), site.At(-7, 12.5f, 0), $"in the pantry at the foot of the stairs, which rise 3.4 m westwards from x {F(site.At(-5, 0, 0).X)} to the landing at x {F(site.At(1, 0, 0).X)} (y {F(site.At(0, 14, 0).Y)}..{F(site.At(0, 11, 0).Y)})");
        m.PlaceOnFloor("inn.upstairs", built.CellId("landing"), site.At(5, 12.5f, up), $"the upstairs landing (floor z {F(z + up)}) at the top of the stairs; bedroom-1 is north of it");
        m.View("inn-two-doorways", built.CellId("room-1"), site.At(-8.4f, 8, 0), site.Heading(1, 0), 0, "in room-1 by its window, looking west through the doors into room-2 and on into room-3");
        return built;
    }

    /// <summary>How far a foot sphere resting on a slope of <paramref name="rise"/> over <paramref name="run"/> sits above the slope at its foot point.</summary>
    public static float SlopeLift(float rise, float run) => SampleBody.RestLift(run / MathF.Sqrt(run * run + rise * rise));

    public static Box3 Box(float x0, float y0, float z0, float x1, float y1, float z1) => new(new Vector3(x0, y0, z0), new Vector3(x1, y1, z1));
}
