using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;
using static Lintel.Authoring.Sample.SampleManifest;

namespace Lintel.Authoring.Sample;

/// <summary>Outdoor places that belong to no building (the landblock seam), and the scenario names.</summary>
internal static class SampleOutdoors
{
    /// <summary>Landblock-local y of the seam places: on the rolling ground north of the town's bank.</summary>
    public const float SeamY = 150;

    public static void AddPlaces(SampleTerrain terrain, SampleManifest m)
    {
        var west = new Vector3(188, SeamY, 0);
        var east = new Vector3(4, SeamY, 0);
        west.Z = terrain.FootAt(SampleIds.Town, west.X, west.Y);
        east.Z = terrain.FootAt(SampleIds.Estate, east.X, east.Y);
        m.Place("seam.west", SampleTerrain.LandCellAt(SampleIds.Town, west.X, west.Y).Value, west,
            $"open rolling ground in 0xA9B4, 4 m west of its seam with 0xAAB4 (x = 192); walk east (yaw 90) 8 m to seam.east, which lies at z {F(east.Z)}");
        m.Place("seam.east", SampleTerrain.LandCellAt(SampleIds.Estate, east.X, east.Y).Value, east,
            $"open rolling ground in 0xAAB4, 4 m east of its seam with 0xA9B4 (x = 0); its 0xA9B4-local point is ({F(east.X + 192)}, {F(east.Y)}, {F(east.Z)})");
        var well = new Vector3(Well.X, Well.Y + 2, terrain.Street);
        m.PlaceOnFloor("street.well", SampleTerrain.LandCellAt(SampleIds.Town, well.X, well.Y).Value, well,
            $"on the street 2 m north of a 1.2 m square stone well-head (an outdoor static object) standing at ({F(Well.X)}, {F(Well.Y)}) on the land-cell line y = 72");
        var stone = new Vector3(3, Stone.Y, 0);
        stone.Z = terrain.FootAt(SampleIds.Estate, stone.X, stone.Y);
        m.Place("seam.stone", SampleTerrain.LandCellAt(SampleIds.Estate, stone.X, stone.Y).Value, stone,
            $"in 0xAAB4, 3 m east of its seam with 0xA9B4, facing a 2 m boundary stone that stands in 0xA9B4 (x {F(Stone.X - 1)}..{F(Stone.X + 1)}, y {F(Stone.Y - 0.3f)}..{F(Stone.Y + 0.3f)} town-local) and reaches 0.5 m over the seam; walk west (yaw 270) into it");
        // 0xAAB5-local: the pond's water vertices are x 96..144, y 48..96; its middle cells (x 96..144, y 48..96 less the rim) are flooded.
        var shore = new Vector3(SampleTerrain.PondU0 - 192 - 8, (SampleTerrain.PondV0 + SampleTerrain.PondV1) / 2 - 192, 0);
        shore.Z = terrain.FootAt(SampleIds.NorthEast, shore.X, shore.Y);
        m.Place("pond.shore", SampleTerrain.LandCellAt(SampleIds.NorthEast, shore.X, shore.Y).Value, shore,
            $"on dry ground in 0xAAB5, 8 m west of a pond (terrain type 17 on the vertices x {F(SampleTerrain.PondU0 - 192)}..{F(SampleTerrain.PondU1 - 192)}, y {F(SampleTerrain.PondV0 - 192)}..{F(SampleTerrain.PondV1 - 192)}); walk east (yaw 90) to wade in: a body sinks 0.1 or 0.45 m at the edge, 0.9 m where a cell is all water");
        var square = new Vector3(70, 84, terrain.Street);
        m.PlaceOnFloor("street.middle", SampleTerrain.LandCellAt(SampleIds.Town, square.X, square.Y).Value, square,
            $"the middle of the flat street (terrace y 24..96, z {F(terrain.Street)}) between the cottage and the inn");
    }

    /// <summary>
    /// Places by the town's scenery, which the engine generates at load (<see cref="SampleScenery"/>): found here by the
    /// same generator over the authored records, so they follow the trees wherever the retail formulas put them.
    /// </summary>
    public static void AddSceneryPlaces(SampleTerrain terrain, SampleManifest m, IReadOnlyList<BuiltStructure> town)
    {
        var info = new LandBlockInfoBuilder(SampleIds.Town);
        foreach (var s in town) info.Add(s);
        var scenery = SampleScenery.Generate(terrain.Blocks[SampleIds.Town], info.Build(), terrain.Table, terrain.CreateRegion());
        // The tree standing farthest from any other scenery: room to walk into it and round it.
        var tree = scenery.Where(o => o.ModelId == SampleScenery.TreeSetup)
            .MaxBy(t => scenery.Where(o => o != t).Select(o => Vector3.Distance(o.Frame.Origin, t.Frame.Origin)).DefaultIfEmpty(float.MaxValue).Min());
        var at = tree.Frame.Origin;
        var start = new Vector3(at.X + 0.2f, at.Y + 3, 0);
        start.Z = terrain.FootAt(SampleIds.Town, start.X, start.Y);
        m.Place("grove.tree-north", SampleTerrain.LandCellAt(SampleIds.Town, start.X, start.Y).Value, start,
            $"on the grass south-west of the town's street, 3 m north of a generated tree (Setup 0x{SampleScenery.TreeSetup:X8} at ({F(at.X)}, {F(at.Y)}, {F(at.Z)}), scale {F(tree.Scale)}; its trunk collides, {F(SampleScenery.TrunkRadius * tree.Scale)} m to its corners) and 0.2 m east of its axis; walk south (yaw 180) into it");
        var eye = new Vector3(38, 60, 0);
        eye.Z = terrain.FootAt(SampleIds.Town, eye.X, eye.Y);
        m.View("grove-from-street", SampleTerrain.LandCellAt(SampleIds.Town, eye.X, eye.Y).Value, eye, 205, -2,
            "on the grass south of the street, looking south-west into the grove: generated trees and rocks on open ground");
    }

    /// <summary>The well-head on the street, landblock-local: it straddles the land-cell line y = 72.</summary>
    public static readonly Vector3 Well = new(60, 72, 0);

    /// <summary>The boundary stone, landblock-local to the town: it reaches 0.5 m over the seam x = 192 into 0xAAB4.</summary>
    public static readonly Vector3 Stone = new(191.5f, 140, 0);

    /// <summary>The town's outdoor static objects: the well-head on the street and the boundary stone on the seam.</summary>
    public static IReadOnlyList<Stab> TownObjects(SampleTerrain terrain) =>
    [
        new Stab(SampleIds.WellHead, new Frame(Well with { Z = terrain.Street }, Quaternion.Identity)),
        new Stab(SampleIds.BoundaryStone, new Frame(Stone with { Z = terrain.FootAt(SampleIds.Town, Stone.X, Stone.Y) }, Quaternion.Identity)),
    ];

    public static void AddScenarios(SampleManifest m)
    {
        m.Scenario("doorway-pushback", "walk into the cottage's street-door jamb at an angle: pushed back or slid along, never through the wall");
        m.Scenario("stand-on-threshold", "stand on the cottage door's threshold (between its outer and inner faces) for many ticks: the cell must not flicker");
        m.Scenario("cottage-door", "from street.cottage-door walk north into the vestibule and out again");
        m.Scenario("cellar-stairs", "from cottage.main east down the stairs into the cellar and back up");
        m.Scenario("dungeon-walk", "from dungeon.entrance east along the corridor, across the crossing and down the ramp to the lower room");
        m.Scenario("landblock-seam", "from seam.west east across the 0xA9B4|0xAAB4 seam to seam.east");
        m.Scenario("wall-slide", "walk diagonally into a wall and slide along it");
        m.Scenario("ledge-drop", "from ledge.top east over the pit's edge: fall 3.5 m into the lower room and land");
        m.Scenario("street-well", "from street.well south into the well-head (an outdoor static object), then round it into the next land cell");
        m.Scenario("pond-wade", "from pond.shore east into the pond: sink into the water by the retail depths, wade through and stay grounded");
        m.Scenario("crypt-pillar", "from dungeon.crypt south into a stone pillar (a static object), then round it");
        m.Scenario("grove-tree", "from grove.tree-north south into a generated tree's trunk (landscape scenery), then round it and on past");
    }
}
