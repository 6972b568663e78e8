using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>The sample world written once by `lintel world build` into a temporary folder.</summary>
public sealed class BuiltWorld : IDisposable
{
    public BuiltWorld()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-cli-world-" + Guid.NewGuid().ToString("N"));
        var (code, _, err) = WorldCliTests.Run("world", "build", "--out", Directory);
        if (code != 0) throw new InvalidOperationException(err);
    }

    public string Directory { get; }

    public void Dispose()
    {
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}

public class WorldCliTests : IClassFixture<BuiltWorld>
{
    private readonly string _world;

    public WorldCliTests(BuiltWorld w) => _world = w.Directory;

    internal static (int Code, string Out, string Err) Run(params string[] args)
    {
        var o = new StringWriter();
        var e = new StringWriter();
        int code = LintelCli.Run(args, o, e);
        return (code, o.ToString(), e.ToString());
    }

    private JsonElement Json(params string[] args)
    {
        var (code, output, err) = Run([.. args, "--world", _world, "--json"]);
        Assert.True(code == 0, err);
        return JsonDocument.Parse(output).RootElement;
    }

    [Fact]
    public void TheBuiltDatsVerifyClean()
    {
        foreach (var dat in new[] { "client_cell_1.dat", "client_portal.dat" })
        {
            var (code, output, _) = Run("dat", "verify", Path.Combine(_world, dat));
            Assert.Equal(0, code);
            Assert.Contains("OK", output);
        }
        Assert.Equal(256, JsonDocument.Parse(Run("dat", "info", Path.Combine(_world, "client_cell_1.dat"), "--json").Out).RootElement.GetProperty("blockSize").GetInt32());
    }

    [Fact]
    public void WorldInfoNamesLandblocksCellsAndPlaces()
    {
        var info = Json("world", "info");
        Assert.True(info.GetProperty("envCells").GetInt32() >= 500 + 40);
        Assert.Contains(info.GetProperty("places").EnumerateArray(), p => p.GetProperty("name").GetString() == "cottage.vestibule");
    }

    [Fact]
    public void CellDescribesPortalsStabListAndSeenOutside()
    {
        var cell = Json("cell", "cottage.vestibule");
        Assert.Equal("0xA9B40100", cell.GetProperty("id").GetString());
        Assert.True(cell.GetProperty("seenOutside").GetBoolean());
        Assert.Contains(cell.GetProperty("portals").EnumerateArray(), p => p.GetProperty("to").GetString() == "outside");
        Assert.Contains(cell.GetProperty("stabList").EnumerateArray(), s => s.GetString() == "0xA9B40101");
        var dungeon = Json("cell", "0x01F00100");
        Assert.False(dungeon.GetProperty("seenOutside").GetBoolean());
        // What collides in a cell: the crypt's two pillars; the street's well-head from both land cells it straddles.
        Assert.Equal(2, Json("cell", "0x01F00107").GetProperty("colliders").GetArrayLength());
        foreach (var land in new[] { "0xA9B40013", "0xA9B40014" })
            Assert.Equal("0x01000B02", Json("cell", land).GetProperty("colliders")[0].GetProperty("model").GetString());
    }

    [Fact]
    public void AnOpenGroundLandCellOfTheTownListsItsSceneryColliders()
    {
        var cell = Json("cell", "grove.tree-north");
        var scenery = cell.GetProperty("colliders").EnumerateArray().Where(c => c.GetProperty("scenery").GetBoolean()).ToList();
        Assert.Contains(scenery, c => c.GetProperty("model").GetString() == "0x01000D01"); // the generated tree's trunk
        Assert.Equal(JsonValueKind.Null, cell.GetProperty("building").ValueKind); // open ground
        var (code, text, _) = Run("cell", "grove.tree-north", "--world", _world);
        Assert.Equal(0, code);
        Assert.Contains("(scenery)", text);
    }

    [Fact]
    public void WorldCheckIsCleanOnTheSampleWorld()
    {
        var (code, output, err) = Run("world", "check", "--world", _world);
        Assert.True(code == 0, output + err);
        Assert.Contains("clean", output);
        var json = Json("world", "check");
        Assert.True(json.GetProperty("clean").GetBoolean());
        Assert.Equal(0, json.GetProperty("count").GetInt32());
    }

    [Fact]
    public void WorldCheckReportsAPlantedDefectAndExitsOne()
    {
        var dir = Path.Combine(Path.GetTempPath(), "lintel-cli-check-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        try
        {
            foreach (var f in Directory.GetFiles(_world)) File.Copy(f, Path.Combine(dir, Path.GetFileName(f)));
            // Delete the cottage's cellar: the stairs' portal now leads nowhere.
            Assert.Equal(0, Run("dat", "rm", Path.Combine(dir, "client_cell_1.dat"), "0xA9B40103").Code);
            var (code, output, _) = Run("world", "check", "--world", dir);
            Assert.Equal(1, code);
            Assert.Contains("0xA9B40102: MissingCell: portal", output);
            Assert.Contains("0xA9B40103", output);
            var (jsonCode, json, _) = Run("world", "check", "--world", dir, "--json");
            Assert.Equal(1, jsonCode);
            var findings = JsonDocument.Parse(json).RootElement.GetProperty("findings").EnumerateArray().ToList();
            Assert.Contains(findings, f => f.GetProperty("record").GetString() == "0xA9B40102" && f.GetProperty("kind").GetString() == "MissingCell");
            Assert.Equal(1, Run("world", "check", "--world", Path.Combine(dir, "nowhere")).Code); // a missing folder: one line, exit 1
        }
        finally
        {
            Directory.Delete(dir, true);
        }
    }

    [Fact]
    public void DatShowOfEveryEnvironmentAndGfxObjShowsNoLeafRoot()
    {
        var portal = Path.Combine(_world, "client_portal.dat");
        var ids = new List<string>();
        foreach (var type in new[] { "Environment", "GfxObj" })
            ids.AddRange(JsonDocument.Parse(Run("dat", "ls", portal, "--type", type, "--json").Out).RootElement.EnumerateArray().Select(e => e.GetProperty("id").GetString()!));
        Assert.True(ids.Count > 20, $"{ids.Count} records");
        foreach (var id in ids)
        {
            var (code, output, err) = Run("dat", "show", portal, id);
            Assert.True(code == 0, err);
            var record = JsonDocument.Parse(output).RootElement.GetProperty("record");
            var roots = new List<JsonElement>();
            if (record.TryGetProperty("cellStructs", out var structs))
                foreach (var cs in structs.EnumerateArray())
                    roots.AddRange(new[] { "cellBsp", "physicsBsp", "drawingBsp" }.Select(k => cs.GetProperty(k)));
            else roots.AddRange(new[] { "physicsBsp", "drawingBsp" }.Select(k => record.GetProperty(k)));
            foreach (var root in roots.Where(r => r.ValueKind != JsonValueKind.Null))
                Assert.NotEqual("LEAF", root.GetProperty("tagName").GetString());
        }
    }

    [Fact]
    public void TheHumanSetupHasPartsAndTheRetailHumansShape()
    {
        var (code, output, _) = Run("dat", "show", Path.Combine(_world, "client_portal.dat"), "0x02000001");
        Assert.Equal(0, code);
        var setup = JsonDocument.Parse(output).RootElement.GetProperty("record");
        Assert.Equal(15, setup.GetProperty("parts").GetArrayLength());
        Assert.Equal(2, setup.GetProperty("spheres").GetArrayLength());
        Assert.Equal(0, setup.GetProperty("cylSpheres").GetArrayLength());
        Assert.Equal(1.835f, setup.GetProperty("height").GetSingle());
        Assert.Equal(0.6788225f, setup.GetProperty("radius").GetSingle());
        Assert.Equal(0.475f, setup.GetProperty("spheres")[0].GetProperty("center").GetProperty("z").GetSingle());
        Assert.Equal(1.35f, setup.GetProperty("spheres")[1].GetProperty("center").GetProperty("z").GetSingle());
    }

    [Fact]
    public void LocateAnswersWhichCellsContainAPointAndWhichOneIsPicked()
    {
        // Just inside the vestibule: both the door's land cell and the vestibule contain it; the interior wins.
        var loc = Json("locate", "30", "97", "27.2", "--landblock", "0xA9B4");
        Assert.Equal("0xA9B40100", loc.GetProperty("picked").GetString());
        Assert.Contains(loc.GetProperty("containing").EnumerateArray(), c => c.GetString() == "0xA9B4000D");
        var street = Json("locate", "70", "84", "27.2", "--landblock", "0xA9B4");
        Assert.Equal("0xA9B40014", street.GetProperty("picked").GetString());
    }

    [Fact]
    public void WalkReportsTheScenarioSummary()
    {
        var walk = Json("walk", "--scenario", "cellar-stairs");
        Assert.Equal("cellar-stairs", walk.GetProperty("scenario").GetString());
        Assert.Equal("swept", walk.GetProperty("mode").GetString());
        Assert.Equal(0, walk.GetProperty("spuriousChanges").GetInt32());
        Assert.Equal("0xA9B40101", walk.GetProperty("finalCell").GetString());
        Assert.True(walk.GetProperty("maxPenetration").GetSingle() <= 0.001f);
        var list = Run("walk", "--list");
        Assert.Contains("doorway-pushback", list.Out);
        var adHoc = Json("walk", "--from", "0xA9B40014:70,84,26.7", "--to", "80,84,26.7");
        Assert.Equal("0xA9B4001C", adHoc.GetProperty("finalCell").GetString());
    }

    [Fact]
    public void AWalkStartingInsideAPillarIsPlacedBesideItAndSaysSo()
    {
        // (44, 5.7) is on the south face of the crypt's pillar: placement moves the body to the nearest clear spot. At rest the
        // human's foot sphere dips 5 mm below its origin, so a foot on the floor is at z 0.005 (retail's positions are too).
        var (code, output, _) = Run("walk", "--from", "0x01F00107:44,5.7,0.005", "--to", "44,3,0.005", "--world", _world);
        Assert.Equal(0, code);
        Assert.Contains("start moved", output);
        var json = Json("walk", "--from", "0x01F00107:44,5.7,0.005", "--to", "44,3,0.005");
        var start = json.GetProperty("startPosition").EnumerateArray().Select(e => e.GetSingle()).ToArray();
        Assert.True(MathF.Abs(start[0] - 44) >= 0.78f - 0.01f || 5.7f - start[1] >= 0.48f - 0.01f, $"placed at {start[0]}, {start[1]}, inside the pillar");
        Assert.Equal("0x01F00107", json.GetProperty("finalCell").GetString());
    }

    [Fact]
    public void ARecordedWalkReplaysIdentically()
    {
        var capture = Path.Combine(_world, "walk.jsonl");
        Assert.Equal(0, Run("walk", "--scenario", "landblock-seam", "--world", _world, "--record", capture).Code);
        var replay = Run("walk", "--replay", capture, "--world", _world);
        Assert.Equal(0, replay.Code);
        Assert.Contains("identical", replay.Out);
    }

    [Fact]
    public void PViewAndRenderWorkForEveryNamedView()
    {
        foreach (var view in new[] { "cottage-door-from-inside", "cottage-door-from-street", "cellar-up-stairs", "inn-two-doorways", "dungeon-hall", "mansion-basement" })
        {
            var pv = Json("pview", "--view", view);
            Assert.True(pv.GetProperty("cells").GetArrayLength() >= 1 || pv.GetProperty("rootKind").GetString() == "LandCell");
            var png = Path.Combine(_world, view + ".png");
            var (code, _, err) = Run("render", "--view", view, "--world", _world, "--size", "160x90", "--out", png, "--overlay");
            Assert.True(code == 0, err);
            Assert.True(new FileInfo(png).Length > 100);
        }
        var dungeon = Json("pview", "--view", "dungeon-hall");
        Assert.False(dungeon.GetProperty("landscapeDrawn").GetBoolean());
        var inside = Json("pview", "--view", "cottage-door-from-inside");
        Assert.True(inside.GetProperty("landscapeDrawn").GetBoolean());
        Assert.True(inside.GetProperty("outsideView").GetArrayLength() > 0);
        var adHoc = Json("pview", "--cell", "0xA9B40100", "--eye", "30,98.6,28.3", "--yaw", "0");
        Assert.Equal("0xA9B40100", adHoc.GetProperty("root").GetString());
    }

    /// <summary>Issue 22 item 7: an ad-hoc eye that is not in the named root cell is said so, in one line and in the JSON.</summary>
    [Fact]
    public void AnEyeOutsideTheRootCellIsNamedInOneLine()
    {
        // In the vestibule, rooted there: nothing to say.
        var fine = Json("pview", "--cell", "0xA9B40100", "--eye", "30,98.6,28.3", "--yaw", "180");
        Assert.True(fine.GetProperty("eyeInRoot").GetBoolean());
        Assert.Equal("0xA9B40100", fine.GetProperty("eyeCell").GetString());
        var (code, text, _) = Run("pview", "--world", _world, "--cell", "0xA9B40100", "--eye", "30,98.6,28.3", "--yaw", "180");
        Assert.Equal(0, code);
        Assert.DoesNotContain("note:", text);
        // The same eye rooted at the street's land cell: it is inside the vestibule.
        var street = Json("pview", "--cell", "0xA9B4000C", "--eye", "30,98.6,28.3", "--yaw", "180");
        Assert.False(street.GetProperty("eyeInRoot").GetBoolean());
        Assert.Equal("0xA9B40100", street.GetProperty("eyeCell").GetString());
        (code, text, _) = Run("pview", "--world", _world, "--cell", "0xA9B4000C", "--eye", "30,98.6,28.3", "--yaw", "180");
        Assert.Equal(0, code);
        var notes = text.Split('\n').Where(l => l.StartsWith("note:", StringComparison.Ordinal)).ToList();
        Assert.Equal("note: the eye (30, 98.6, 28.3) is not outdoors in 0xA9B4000C: it is inside 0xA9B40100; PView's root should be the cell holding the eye", Assert.Single(notes).TrimEnd());
        // Rooted in the vestibule with the eye out on the street: not in the root, and where it is.
        var png = Path.Combine(_world, "eye-outside.png");
        (code, text, _) = Run("render", "--world", _world, "--cell", "0xA9B40100", "--eye", "30,92,28.3", "--yaw", "0", "--size", "64x36", "--out", png);
        Assert.Equal(0, code);
        Assert.Single(text.Split('\n'), l => l.StartsWith("note: the eye (30, 92, 28.3) is not in 0xA9B40100: it is in 0xA9B4", StringComparison.Ordinal));
        var json = Json("pview", "--cell", "0xA9B40100", "--eye", "30,92,28.3", "--yaw", "0");
        Assert.False(json.GetProperty("eyeInRoot").GetBoolean());
        Assert.StartsWith("0xA9B400", json.GetProperty("eyeCell").GetString()); // a land cell of the street
    }

    [Fact]
    public void BadArgumentsAreOneLineErrors()
    {
        foreach (var args in new[]
        {
            new[] { "cell", "no.such.place", "--world", _world },
            ["locate", "1", "2", "3", "--landblock", "0x7777", "--world", _world],
            ["walk", "--scenario", "nope", "--world", _world],
            ["walk", "--from", "0xA9B40014:1,2", "--to", "3,4,5", "--world", _world],
            ["pview", "--view", "nope", "--world", _world],
            ["render", "--view", "dungeon-hall", "--size", "9x9", "--out", "x.png", "--world", _world],
            ["world", "info", "--world", Path.Combine(_world, "missing")],
        })
        {
            var (code, _, err) = Run(args);
            Assert.NotEqual(0, code);
            Assert.StartsWith("lintel: ", err);
            Assert.DoesNotContain("   at ", err);
        }
    }
}
