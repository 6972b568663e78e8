using System.Text.Json;
using Lintel.Dat.Tests;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>`lintel import openac` and `lintel pvs` on the real Holtburg cells (tests/fixtures/openac-holtburg).</summary>
public class PvsCliTests
{
    private static readonly string Fixture = Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg");

    [Fact]
    public void ImportThenCheckFindsNoHolesInRetailsListsAndReportsTheirLooseness()
    {
        using var dir = new TempDir();
        var world = dir.File("holtburg");
        var (code, output, err) = WorldCliTests.Run("import", "openac", Fixture, "--out", world, "--json");
        Assert.True(code == 0, err);
        using (var import = JsonDocument.Parse(output))
        {
            Assert.Equal(16, import.RootElement.GetProperty("envCells").GetInt32());
            Assert.Equal(4, import.RootElement.GetProperty("buildingPortals").GetInt32());
            Assert.Contains(import.RootElement.GetProperty("places").EnumerateArray(), p => p.GetString() == "street.door");
        }
        (code, output, err) = WorldCliTests.Run("pvs", "--world", world, "--check", "--json");
        Assert.True(code == 0, err);
        using (var check = JsonDocument.Parse(output))
        {
            var root = check.RootElement;
            Assert.Equal(16, root.GetProperty("cells").GetInt32());
            Assert.Equal(0, root.GetProperty("missing").GetInt32());
            Assert.True(root.GetProperty("extra").GetInt32() > 0); // retail lists the whole building everywhere
            foreach (var cell in root.GetProperty("details").EnumerateArray())
                Assert.Empty(cell.GetProperty("missing").EnumerateArray());
        }
    }

    [Fact]
    public void WriteReplacesTheListsSoTheNextCheckIsExactAndTheWorldStillLoads()
    {
        using var dir = new TempDir();
        var world = dir.File("holtburg");
        Assert.Equal(0, WorldCliTests.Run("import", "openac", Fixture, "--out", world).Code);
        var (code, output, err) = WorldCliTests.Run("pvs", "--world", world, "--write");
        Assert.True(code == 0, err);
        Assert.Contains("wrote 16 records", output); // every EnvCell (the import already wrote the computed door lists)
        (code, output, err) = WorldCliTests.Run("pvs", "--world", world, "--check", "--json");
        Assert.True(code == 0, err);
        using var check = JsonDocument.Parse(output);
        Assert.Equal(0, check.RootElement.GetProperty("missing").GetInt32());
        Assert.Equal(0, check.RootElement.GetProperty("extra").GetInt32());
        Assert.Equal(0, WorldCliTests.Run("dat", "verify", Path.Combine(world, "client_cell_1.dat")).Code);
        Assert.Contains("wrote 0 records", WorldCliTests.Run("pvs", "--world", world, "--write").Out); // already exact: nothing rewritten
    }

    [Fact]
    public void AHoleInAStoredListFailsTheCheck()
    {
        using var dir = new TempDir();
        var world = dir.File("holtburg");
        Assert.Equal(0, WorldCliTests.Run("import", "openac", Fixture, "--out", world).Code);
        // Empty one cell's stored stab list with the dat tools: the check must call it a hole and exit 1.
        var cellDat = Path.Combine(world, "client_cell_1.dat");
        using (var editor = Lintel.Dat.Container.DatEditor.Open(cellDat))
        {
            var cell = Lintel.Dat.Records.DatRecord.Parse<Lintel.Dat.Records.EnvCell>(editor.ReadBytes(0xA9B40145), 0xA9B40145);
            cell.VisibleCells = [];
            editor.Put(cell);
            editor.Commit();
        }
        var (code, output, _) = WorldCliTests.Run("pvs", "--world", world, "--check");
        Assert.Equal(1, code);
        Assert.Contains("HOLE  0xA9B40145", output);
    }

    [Fact]
    public void BadArgumentsAndBadDumpsGiveOneLineAndTheRightExitCode()
    {
        using var dir = new TempDir();
        Assert.Equal(2, WorldCliTests.Run("pvs", "--world", dir.Path).Code); // neither --check nor --write
        Assert.Equal(2, WorldCliTests.Run("pvs", "--world", dir.Path, "--check", "--write").Code);
        File.WriteAllText(dir.File("0xA9B40140.json"), "{ \"CellId\": 2847146304, \"WorldTransform\": ");
        var (code, _, err) = WorldCliTests.Run("import", "openac", dir.Path, "--out", dir.File("out"));
        Assert.Equal(1, code);
        Assert.StartsWith("lintel: ", err);
        Assert.Contains("0xA9B40140.json: not valid JSON", err);
        Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        // Several folders are taken together, so each must exist: a stray word is a usage error, not a folder to search.
        (code, _, err) = WorldCliTests.Run("import", "openac", Fixture, "stray-word", "--out", dir.File("out2"));
        Assert.Equal(2, code);
        Assert.Contains("'stray-word': no such folder", err);
        Assert.False(Directory.Exists(dir.File("out2")));
    }
}

/// <summary>
/// Issue 25 items 2–3 through the CLI: an import is retail-shaped (every cell counted, HasObjects set, its terrain's
/// scene slots listed by its Region, the sample world's or --region's) and `world check` calls it clean, stating its
/// notes (stab ids of cells the dumps lack) as notes.
/// </summary>
public class ImportShapeCliTests(BuiltWorld sample) : IClassFixture<BuiltWorld>
{
    private static readonly string Fixture = Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg");

    [Fact]
    public void AnImportIsCleanForWorldCheckWithItsNotesStatedAndWorldInfoCountsNoMissingCell()
    {
        using var dir = new TempDir();
        var world = dir.File("holtburg");
        Assert.Equal(0, WorldCliTests.Run("import", "openac", Fixture, "--out", world).Code);
        var (code, output, err) = WorldCliTests.Run("world", "check", "--world", world);
        Assert.True(code == 0, output + err);
        Assert.Contains(": clean; ", output);
        Assert.Contains("note(s): stab-list ids of cells this openac import does not hold", output);
        Assert.Contains("StabOutsideImport (note)", output);
        (code, output, _) = WorldCliTests.Run("world", "check", "--world", world, "--json");
        Assert.Equal(0, code);
        using (var check = JsonDocument.Parse(output))
        {
            Assert.True(check.RootElement.GetProperty("clean").GetBoolean());
            Assert.Equal("openac", check.RootElement.GetProperty("import").GetString());
            Assert.True(check.RootElement.GetProperty("notes").GetInt32() > 0);
        }
        (code, output, _) = WorldCliTests.Run("world", "info", "--world", world, "--json");
        Assert.Equal(0, code);
        using var info = JsonDocument.Parse(output);
        var block = info.RootElement.GetProperty("landblocks").EnumerateArray().Single(b => b.GetProperty("landblock").GetString() == "0xA9B4");
        Assert.Equal(16, block.GetProperty("envCells").GetInt32());
        Assert.Equal(0, block.GetProperty("missingCells").GetInt32()); // was 112: NumCells from the highest id
    }

    [Fact]
    public void RegionTakesAnotherWorldsRegionWithWhatItNamesAndTheImportStaysClean()
    {
        using var dir = new TempDir();
        var world = dir.File("holtburg");
        var (code, _, err) = WorldCliTests.Run("import", "openac", Fixture, "--out", world, "--region", sample.Directory);
        Assert.True(code == 0, err);
        (code, var output, err) = WorldCliTests.Run("world", "check", "--world", world);
        Assert.True(code == 0, output + err);
        using var mine = Lintel.Dat.Container.DatFile.Open(Path.Combine(world, "client_portal.dat"));
        using var theirs = Lintel.Dat.Container.DatFile.Open(Path.Combine(sample.Directory, "client_portal.dat"));
        Assert.Equal(theirs.ReadBytes(Lintel.Dat.Records.Region.DefaultId), mine.ReadBytes(Lintel.Dat.Records.Region.DefaultId));
        // A folder with no world: one line, exit 1 (not a crash).
        (code, _, err) = WorldCliTests.Run("import", "openac", Fixture, "--out", dir.File("other"), "--region", dir.File("nowhere"));
        Assert.NotEqual(0, code);
        Assert.StartsWith("lintel: ", err);
        Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
    }
}
