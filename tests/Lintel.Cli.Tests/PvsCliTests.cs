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
            cell.VisibleCells.Clear();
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
    }
}
