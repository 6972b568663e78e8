using System.Numerics;
using System.Text.Json.Nodes;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>
/// manifest.json as part of the world model: places, views and scenarios with one position type, validated when
/// loaded and when saved, and resolved in a world by <see cref="CellGraph.ResolvePlace(WorldManifest, string)"/>.
/// </summary>
public sealed class ManifestTests : IDisposable
{
    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-manifest-" + Guid.NewGuid().ToString("N"));

    public ManifestTests() => Directory.CreateDirectory(_dir);

    public void Dispose() => Directory.Delete(_dir, true);

    private static WorldManifest Sample() => new()
    {
        Name = "test world",
        BodySetup = 0x02000007,
        Places =
        [
            new ManifestPlace { Name = "street", Position = new Position(new CellId(0xA9B4000C), new Vector3(30.5f, 92.25f, 20.125f)), Description = "on the street" },
            new ManifestPlace { Name = "hall", Position = new Position(new CellId(0xA9B40100), new Vector3(30, 97.75f, 27.2f)) },
        ],
        Views = [new ManifestView { Name = "door", Eye = new Position(new CellId(0xA9B4000C), new Vector3(30, 90, 21.9f)), Yaw = 180, Pitch = -10, Fov = 60, Description = "the door" }],
        Scenarios = [new ManifestScenario { Name = "walk", File = "walk.json" }],
    };

    [Fact]
    public void AnImportSaysSoAndKeepsSayingSoThroughASaveAndALoad()
    {
        // `world check` reads stab ids outside an import's cells as notes only when the manifest says "import".
        var path = Path.Combine(_dir, WorldManifest.FileName);
        var m = Sample();
        m.Import = "openac";
        m.Save(path);
        Assert.Equal("openac", WorldManifest.TryLoadFrom(_dir)!.Import);
        Sample().Save(path);
        Assert.Null(WorldManifest.TryLoadFrom(_dir)!.Import);
    }

    [Fact]
    public void WhatIsSavedLoadsBackTypedAndTheFileKeepsItsForm()
    {
        var path = Path.Combine(_dir, WorldManifest.FileName);
        Sample().Save(path);
        var m = WorldManifest.TryLoadFrom(_dir)!;
        Assert.Equal(("test world", 0x02000007u), (m.Name, m.BodySetup));
        var street = m.GetPlace("STREET"); // names are case-insensitive
        Assert.Equal(new Position(new CellId(0xA9B4000C), new Vector3(30.5f, 92.25f, 20.125f)), street.Position);
        Assert.Equal((street.Position.Cell, street.Position.Origin), (street.CellId, street.Point));
        Assert.Equal("on the street", street.Description);
        var door = m.GetView("door");
        Assert.Equal((new CellId(0xA9B4000C), new Vector3(30, 90, 21.9f), 180f, -10f, 60f), (door.CellId, door.Eye.Origin, door.Yaw, door.Pitch, door.Fov));
        Assert.Equal("walk.json", Assert.Single(m.Scenarios).File);

        // The file's form is the documented one: ids as hex strings, points as three numbers.
        var json = JsonNode.Parse(File.ReadAllText(path))!;
        Assert.Equal("0x02000007", json["bodySetup"]!.GetValue<string>());
        Assert.Equal("0xA9B4000C", json["places"]![0]!["cell"]!.GetValue<string>());
        Assert.Equal([30.5f, 92.25f, 20.125f], json["places"]![0]!["position"]!.AsArray().Select(n => n!.GetValue<float>()));
        Assert.Equal(3, json["views"]![0]!["eye"]!.AsArray().Count);
    }

    [Theory]
    [InlineData("place", "places[1].name 'Street' is defined twice")]
    [InlineData("view", "views[1].name 'DOOR' is defined twice")]
    public void TwoNamesThatDifferOnlyInCaseAreRefusedAtLoad(string kind, string expected)
    {
        var path = Path.Combine(_dir, WorldManifest.FileName);
        Sample().Save(path);
        var json = JsonNode.Parse(File.ReadAllText(path))!.AsObject();
        var list = json[kind + "s"]!.AsArray();
        var copy = list[0]!.DeepClone();
        copy["name"] = kind == "place" ? "Street" : "DOOR";
        list.Add(copy);
        if (kind == "place") list.RemoveAt(1); // keep the duplicate at index 1
        File.WriteAllText(path, json.ToJsonString());
        var e = Assert.Throws<WorldDataException>(() => WorldManifest.Load(path));
        Assert.Contains(path, e.Message);
        Assert.Contains(expected, e.Message);
    }

    [Fact]
    public void ABodySetupThatIsNotASetupIdIsRefusedAtLoad()
    {
        var path = Path.Combine(_dir, WorldManifest.FileName);
        Sample().Save(path);
        var json = JsonNode.Parse(File.ReadAllText(path))!.AsObject();
        json["bodySetup"] = "0x01000001";
        File.WriteAllText(path, json.ToJsonString());
        Assert.Contains("bodySetup 0x01000001 is not a Setup id (0x02……)", Assert.Throws<WorldDataException>(() => WorldManifest.Load(path)).Message);
    }

    [Fact]
    public void SaveRefusesWhatLoadWouldRefuseAndWritesNothing()
    {
        var path = Path.Combine(_dir, "bad.json");
        var nan = Sample();
        nan.Places[0].Position = new Position(nan.Places[0].CellId, new Vector3(float.NaN, 0, 0));
        Assert.Contains("places[0] ('street').position must be finite numbers", Assert.Throws<WorldDataException>(() => nan.Save(path)).Message);
        var fov = Sample();
        fov.Views[0].Fov = 180;
        Assert.Contains("views[0] ('door').fov 180 must be a finite number in (1, 179)", Assert.Throws<WorldDataException>(() => fov.Save(path)).Message);
        var unnamed = Sample();
        unnamed.Places.Add(new ManifestPlace());
        Assert.Contains("places[2].name is empty", Assert.Throws<WorldDataException>(() => unnamed.Save(path)).Message);
        Assert.False(File.Exists(path));
        Assert.False(File.Exists(path + ".tmp"));
    }

    [Fact]
    public void AMissingNameIsATypedErrorThatListsWhatTheWorldHas()
    {
        var m = Sample();
        var e = Assert.Throws<WorldDataException>(() => m.GetPlace("cottage.vestibule"));
        Assert.Equal("the world 'test world' has no place 'cottage.vestibule' (places: 'street', 'hall')", e.Message);
        Assert.Contains("has no view 'x' (views: 'door')", Assert.Throws<WorldDataException>(() => m.GetView("x")).Message);
        Assert.Null(m.FindPlace("cottage.vestibule"));
    }

    /// <summary>Flat landblocks 0xA9B4 and 0xAAB4 with one EnvCell, 0xA9B40100; every other landblock is absent.</summary>
    private sealed class SmallWorld : IWorldSource
    {
        public Landblock? LoadLandblock(ushort landblock)
        {
            if (landblock is not (0xA9B4 or 0xAAB4)) return null;
            var id = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, CellId.LandBlockPart);
            var terrain = LandblockTerrain.FromHeights(id, new float[81]);
            EnvCell[] env = landblock == 0xA9B4 ? [LandblockEnvCellLookupTests.Cell(0xA9B40100)] : [];
            return new Landblock(landblock, terrain, CellGraphTests.FlatLandCells(id, terrain), env, [], []);
        }
    }

    [Fact]
    public void APlaceResolvesToTheWorldsCellAndItsPosition()
    {
        var graph = new CellGraph(new SmallWorld());
        var m = Sample();
        var street = graph.ResolvePlace(m, "street");
        var land = Assert.IsType<LandCell>(street.Cell);
        Assert.Equal(new CellId(0xA9B4000C), land.Id); // (30.5, 92.25) is land cell (1, 3): part 1 + 8·1 + 3
        Assert.Equal(m.Places[0].Position, street.Position);
        Assert.Equal("street", street.Name);
        var hall = graph.ResolvePlace(m.GetPlace("hall"));
        Assert.Equal(new CellId(0xA9B40100), Assert.IsType<EnvCell>(hall.Cell).Id);
    }

    [Theory]
    [InlineData(0xA9B4000Cu, 60f, 92f, "the point (60, 92) is not in land cell 0xA9B4000C's square (24..48, 72..96); it is in 0xA9B40014")]
    [InlineData(0xA9B40101u, 30f, 97f, "place 'p': the world has no cell 0xA9B40101")]
    [InlineData(0x11110001u, 1f, 1f, "place 'p': the world has no cell 0x11110001 (no landblock 0x1111)")]
    [InlineData(0xA9B4FFFFu, 1f, 1f, "place 'p': 0xA9B4FFFF is neither a land cell nor an EnvCell")]
    public void APlaceTheWorldCannotHoldIsATypedErrorNamingIt(uint cell, float x, float y, string expected)
    {
        var graph = new CellGraph(new SmallWorld());
        var place = new ManifestPlace { Name = "p", Position = new Position(new CellId(cell), new Vector3(x, y, 0)) };
        Assert.Contains(expected, Assert.Throws<WorldDataException>(() => graph.ResolvePlace(place)).Message);
    }

    [Fact]
    public void APlaceOnItsSquaresEdgeResolves()
    {
        var graph = new CellGraph(new SmallWorld());
        var edge = new ManifestPlace { Name = "edge", Position = new Position(new CellId(0xA9B4000C), new Vector3(48, 96, 0)) };
        Assert.Equal(new CellId(0xA9B4000C), graph.ResolvePlace(edge).Cell.Id);
    }

    [Fact]
    public void LandblocksAndCellsPrintTheirIdsInHex()
    {
        var graph = new CellGraph(new SmallWorld());
        var block = graph.GetLandblock(0xA9B4)!;
        Assert.Equal("Landblock 0xA9B4: 1 EnvCell, 0 buildings, 0 statics, 0 scenery", block.ToString());
        Assert.Equal("EnvCell 0xA9B40100 (environment 0x0D000001, 0 portals)", graph.GetEnvCell(new CellId(0xA9B40100))!.ToString());
        Assert.Equal("LandCell 0xA9B4000C", graph.GetVisible(new CellId(0xA9B4000C))!.ToString());
        Assert.Equal("0xA9B4000C", new CellId(0xA9B4000C).ToString());
    }
}
