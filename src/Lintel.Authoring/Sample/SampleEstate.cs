using System.Numerics;
using static Lintel.Authoring.Sample.SampleManifest;
using static Lintel.Authoring.Sample.SampleTown;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The estate block 0xAAB4 (east of the town): a mansion turned 195° (its front door faces north-north-west
/// onto the street) with a basement under the terrain, reached by stairs behind the hall — a landblock holding a
/// building and cells below ground.
/// </summary>
internal static class SampleEstate
{
    public const float Yaw = 195;

    /// <summary>
    /// Structure space: hall x −3..3, y 0..8 behind the front door, library (west) and parlour (east) beside it;
    /// dining room and kitchen y 8..13 either side of the stairs (x −1..1, y 8..13, rising 3.2 m northwards from
    /// the basement to the back hall); the back hall y 13..16 with the back door. Below: the basement x −8..8,
    /// y 0..8, z −3.2..−0.4 under the hall, and the wine cellar under the dining room. Ground floor z 0..3.6.
    /// </summary>
    public static BuiltStructure Build(SampleTerrain terrain, SampleManifest m)
    {
        // The footprint's centre (structure (0, 8)) stands in the middle of land cell (2, 2).
        var origin = new Vector3(60, 60, terrain.Street) - Site.At(SampleIds.Estate, Vector3.Zero, Yaw).Direction(0, 8, 0);
        var site = Site.At(SampleIds.Estate, origin, Yaw);
        var s = new StructureBuilder("mansion", SampleIds.Estate, 0x0100, SampleIds.MansionEnvironment, site.Frame,
            new StructureOptions { Surfaces = SampleAssets.Mansion });
        const float g = 3.6f, b0 = -3.2f, b1 = -0.4f;
        var hall = s.AddRoom("hall", Box(-3, 0, 0, 3, 8, g));
        var library = s.AddRoom("library", Box(-8, 0, 0, -3, 8, g));
        var parlour = s.AddRoom("parlour", Box(3, 0, 0, 8, 8, g));
        var dining = s.AddRoom("dining", Box(-8, 8, 0, -1, 13, g));
        var stairs = s.AddStairs("stairs", Box(-1, 8, b0, 1, 13, g), Face.North, rise: -b0);
        var kitchen = s.AddRoom("kitchen", Box(1, 8, 0, 8, 13, g));
        var back = s.AddRoom("back-hall", Box(-8, 13, 0, 8, 16, g));
        var basement = s.AddRoom("basement", Box(-8, 0, b0, 8, 8, b1), SampleAssets.Cellar);
        var wine = s.AddRoom("wine-cellar", Box(-8, 8, b0, -1, 13, b1), SampleAssets.Cellar);
        s.Connect(hall, library, Opening.Door(1.2f, 2.4f));
        s.Connect(hall, parlour, Opening.Door(1.2f, 2.4f));
        s.Connect(library, dining, Opening.Door(1.2f, 2.4f));
        s.Connect(parlour, kitchen, Opening.Door(1.2f, 2.4f));
        s.Connect(dining, back, Opening.Door(1.2f, 2.4f));
        s.Connect(kitchen, back, Opening.Door(1.2f, 2.4f));
        s.Connect(stairs, back, Opening.Door(1.2f, 2.2f));
        s.Connect(stairs, basement, Opening.Door(1.2f, 2.2f));
        s.Connect(basement, wine, Opening.Door(1.2f, 2.2f));
        s.AddExit(hall, Face.South, Opening.Door(1.6f, 2.6f));
        s.AddExit(back, Face.North, Opening.Door(1.2f, 2.2f));
        s.AddExit(library, Face.West, Opening.Window(1.2f, 1.2f, sill: 0.9f));
        s.AddExit(parlour, Face.East, Opening.Window(1.2f, 1.2f, sill: 0.9f));
        s.AsBuilding(new BuildingOptions(SampleIds.MansionShell) { Surfaces = SampleAssets.MansionShell, RoofRise = 2.5f });
        var built = s.Build();

        float z = terrain.Street;
        var street = site.At(0, -2.8f, 0);
        var d0 = site.At(-0.8f, -0.3f, 0);
        var d1 = site.At(0.8f, -0.3f, 0);
        float facing = site.Heading(0, -1);
        m.Place("street.mansion-door", SampleTerrain.LandCellAt(SampleIds.Estate, street.X, street.Y).Value, street with { Z = terrain.FootAt(SampleIds.Estate, street.X, street.Y) },
            $"outdoors 2.5 m in front of the mansion's front door (a 1.6 m × 2.6 m door whose outer face runs from {P(d0)} to {P(d1)} and faces yaw {F(facing)}); walk towards yaw {F(facing - 180 < 0 ? facing + 180 : facing - 180)} to enter");
        m.PlaceOnFloor("mansion.hall", built.CellId("hall"), site.At(0, 4, 0), $"the mansion's hall (floor z {F(z)}); library and parlour either side, the basement stairs behind it reached from the back hall");
        m.PlaceOnFloor("mansion.back-hall", built.CellId("back-hall"), site.At(0, 14.5f, 0), $"the back hall at the top of the basement stairs (their door is in its south wall, centred on {P(site.At(0, 13, 0))}); the stairs fall 3.2 m towards yaw {F(site.Heading(0, -1))}");
        m.PlaceOnFloor("mansion.basement", built.CellId("basement"), site.At(-4, 4, b0), $"the basement under the hall (floor z {F(z + b0)}, ceiling z {F(z + b1)}, the terrain above at z {F(z)}); the stairs door is in its north wall, centred on {P(site.At(0, 8, b0))}");
        m.View("mansion-basement", built.CellId("basement"), site.At(0, 1.2f, b0), site.Heading(0, 1), 5, "in the basement looking at the door to the stairs up to the back hall");
        return built;
    }
}
