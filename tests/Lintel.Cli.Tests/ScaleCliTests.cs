using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>A small synthetic world written once by `lintel world synth` (few kinds, so it is quick).</summary>
public sealed class SynthWorld : IDisposable
{
    public SynthWorld()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-cli-synth-" + Guid.NewGuid().ToString("N"));
        var (code, output, err) = WorldCliTests.Run("world", "synth", "--landblocks", "120", "--seed", "5", "--building-kinds", "12", "--dungeon-kinds", "3", "--out", Directory);
        if (code != 0) throw new InvalidOperationException(err);
        Output = output;
    }

    public string Directory { get; }
    public string Output { get; }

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

/// <summary>Issue 15: `world synth`, the streaming `world info`, `world census` and `bench stream`.</summary>
public class ScaleCliTests : IClassFixture<SynthWorld>
{
    private readonly SynthWorld _w;

    public ScaleCliTests(SynthWorld w) => _w = w;

    private JsonElement Json(params string[] args)
    {
        var (code, output, err) = WorldCliTests.Run([.. args, "--world", _w.Directory, "--json"]);
        Assert.True(code == 0, err);
        return JsonDocument.Parse(output).RootElement;
    }

    [Fact]
    public void SynthSaysWhatItWroteAndThatItIsSynthetic()
    {
        Assert.Contains("120 landblocks", _w.Output);
        Assert.Contains("synthetic", _w.Output);
        Assert.True(File.Exists(Path.Combine(_w.Directory, "manifest.json")));
    }

    [Fact]
    public void InfoAndCensusAgreeOnTheWorld()
    {
        var info = Json("world", "info");
        var census = Json("world", "census").GetProperty("census");
        Assert.Equal(120, info.GetProperty("landblocks").GetArrayLength());
        Assert.Equal(120, census.GetProperty("landblocks").GetInt64());
        Assert.Equal(120 * 64, census.GetProperty("landCells").GetInt64());
        Assert.Equal(info.GetProperty("envCells").GetInt64(), census.GetProperty("envCells").GetInt64());
        Assert.Equal(info.GetProperty("buildings").GetInt64(), census.GetProperty("buildings").GetInt64());
        int dungeons = info.GetProperty("landblocks").EnumerateArray().Count(l => l.GetProperty("dungeon").GetBoolean());
        Assert.Equal(dungeons, census.GetProperty("dungeons").GetInt64());
        Assert.Equal(0, census.GetProperty("missingCells").GetInt64());
        Assert.True(census.GetProperty("stabListSizes").GetProperty("count").GetInt64() == census.GetProperty("envCells").GetInt64());
        Assert.Contains(census.GetProperty("recordTypes").EnumerateArray(), t => t.GetProperty("type").GetString() == "EnvCell" && t.GetProperty("count").GetInt64() == census.GetProperty("envCells").GetInt64());
        Assert.Contains(census.GetProperty("bsps").EnumerateArray(), b => b.GetProperty("kind").GetString() == "cell struct: physics" && b.GetProperty("trees").GetInt64() > 0);
        Assert.Contains(info.GetProperty("places").EnumerateArray(), p => p.GetProperty("name").GetString() == "synth.dungeon");
    }

    [Fact]
    public void CensusTextNamesEachCount()
    {
        var (code, output, err) = WorldCliTests.Run("world", "census", "--world", _w.Directory);
        Assert.True(code == 0, err);
        foreach (var word in new[] { "landblocks", "EnvCells", "buildings", "portals", "seen_outside", "dungeons", "stab lists", "BSP", "records" })
            Assert.Contains(word, output);
    }

    [Fact]
    public void BenchStreamStreamsEveryLandblockWithinTheBudget()
    {
        var r = Json("bench", "stream", "--budget", "2");
        Assert.Equal(120, r.GetProperty("loads").GetInt32());
        Assert.True(r.GetProperty("evictions").GetInt64() > 0);
        Assert.True(r.GetProperty("residentBytesAtEnd").GetInt64() <= 2 << 20);
        Assert.Equal(0, r.GetProperty("warmLookupBytesPerCall").GetDouble());
        Assert.True(r.GetProperty("sceneryObjects").GetInt64() > 0, "streaming the synthetic world generates its landscape scenery");
        Assert.Equal(0, r.GetProperty("faults").GetInt64());
        Assert.Equal(10, r.GetProperty("tenthMeansUs").GetArrayLength());
        Assert.Equal(10, r.GetProperty("tenthCpuUs").GetArrayLength());
        Assert.All(r.GetProperty("tenthCpuUs").EnumerateArray(), t => Assert.True(t.GetDouble() >= 0));
    }

    [Fact]
    public void WorldCheckIsCleanAndPvsCheckCoversEveryEnvCellOfTheSyntheticWorld()
    {
        var check = Json("world", "check");
        Assert.True(check.GetProperty("clean").GetBoolean());
        Assert.True(check.GetProperty("seconds").GetDouble() > 0);
        var census = Json("world", "census").GetProperty("census");
        var pvs = Json("pvs", "--check");
        Assert.Equal(census.GetProperty("envCells").GetInt64(), pvs.GetProperty("cells").GetInt32());
        Assert.Equal(0, pvs.GetProperty("cellsWithHoles").GetInt32());
        Assert.True(pvs.GetProperty("seconds").GetDouble() > 0);
    }

    [Fact]
    public void BadArgumentsAreOneLineAndExitTwo()
    {
        foreach (var args in new[]
        {
            new[] { "world", "synth", "--landblocks", "0", "--out", Path.Combine(_w.Directory, "x") },
            ["world", "synth", "--landblocks", "65026", "--out", Path.Combine(_w.Directory, "x")],
            ["bench", "stream", "--budget", "0", "--world", _w.Directory],
        })
        {
            var (code, _, err) = WorldCliTests.Run(args);
            Assert.Equal(2, code);
            Assert.StartsWith("lintel: ", err);
        }
    }
}

/// <summary>Issue 15: damaged data on the command line: `lintel cell` says what was left out, and an unusable cell is one line and exit 1.</summary>
public class DamagedWorldCliTests
{
    [Fact]
    public void CellListsWhatWasLeftOutAndAnUnusableCellIsAOneLineError()
    {
        using var dir = new Lintel.Dat.Tests.TempDir();
        const ushort Block = 0x5151;
        var s = new Lintel.Authoring.StructureBuilder("pair", Block, placement: Lintel.Authoring.Placement.At(new System.Numerics.Vector3(96, 96, 0)));
        var a = s.AddRoom("a", new Lintel.Authoring.Box3(new(-2, 0, 0), new(2, 4, 3)));
        var b = s.AddRoom("b", new Lintel.Authoring.Box3(new(-2, 4, 0), new(2, 8, 3)));
        s.Connect(a, b, Lintel.Authoring.Opening.Door());
        s.AddStatic(a, 0x01000BFF, new System.Numerics.Vector3(0, 2, 0)); // no such model
        var built = s.Build();
        built.Cell("b").Position = new Lintel.Dat.Frame(new System.Numerics.Vector3(float.NaN, 0, 0), System.Numerics.Quaternion.Identity);
        var region = Lintel.Authoring.TerrainAuthoring.CreateRegion();
        using (var cell = Lintel.Dat.Container.DatEditor.Create(dir.File("client_cell_1.dat"), Lintel.Dat.Container.DatKind.Cell, 256))
        {
            cell.Put(Lintel.Authoring.TerrainAuthoring.LandBlock(Block, region.LandDefs.LandHeightTable, (_, _) => 0));
            cell.Put(new Lintel.Authoring.LandBlockInfoBuilder(Block).Add(built).Build());
            foreach (var r in built.CellDatRecords) cell.Put(r);
            cell.Commit();
        }
        using (var portal = Lintel.Dat.Container.DatEditor.Create(dir.File("client_portal.dat"), Lintel.Dat.Container.DatKind.Portal, 1024))
        {
            portal.Put(region);
            foreach (var r in built.PortalDatRecords) portal.Put(r);
            portal.Commit();
        }

        var (code, output, err) = WorldCliTests.Run("cell", $"0x{built.CellId("a"):X8}", "--world", dir.Path, "--json");
        Assert.True(code == 0, err);
        var left = Assert.Single(JsonDocument.Parse(output).RootElement.GetProperty("leftOut").EnumerateArray());
        Assert.Equal("DroppedObject", left.GetProperty("kind").GetString());
        Assert.Contains("0x01000BFF", left.GetProperty("message").GetString());

        (code, _, err) = WorldCliTests.Run("cell", $"0x{built.CellId("b"):X8}", "--world", dir.Path);
        Assert.Equal(1, code);
        Assert.StartsWith("lintel: ", err);
        Assert.Contains($"0x{built.CellId("b"):X8} is unusable", err);
        Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
    }
}
