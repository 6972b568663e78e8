using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 22 items 4 and 6: a fresh `lintel world build` — the sample world, with a grid, and the hostile world — passes
/// its own `world check` and `pvs --check` (exit 0), and --hostile is deterministic and refuses what it cannot take.
/// </summary>
public class WorldBuildCheckCliTests
{
    public static TheoryData<string[]> Builds => new(["--grid", "6", "--corridor", "30"], ["--hostile"]);

    [Theory]
    [MemberData(nameof(Builds))]
    public void AFreshWorldPassesWorldCheckAndPvsCheck(string[] options)
    {
        var dir = Path.Combine(Path.GetTempPath(), "lintel-cli-build-" + Guid.NewGuid().ToString("N"));
        try
        {
            var (code, output, err) = WorldCliTests.Run(["world", "build", "--out", dir, .. options]);
            Assert.True(code == 0, output + err);
            (code, output, err) = WorldCliTests.Run("world", "check", "--world", dir);
            Assert.True(code == 0, output + err);
            Assert.Contains("clean", output);
            (code, output, err) = WorldCliTests.Run("pvs", "--world", dir, "--check");
            Assert.True(code == 0, output + err);
            Assert.Contains(" 0 with visibility holes", output);
            Assert.DoesNotContain("HOLE", output);
        }
        finally
        {
            if (Directory.Exists(dir)) Directory.Delete(dir, true);
        }
    }

    [Fact]
    public void TheSampleWorldBuiltByDefaultPassesPvsCheck()
    {
        // The very world of the issue: `lintel world build` then `lintel pvs --check` exited 1 on three mansion cells.
        var dir = Path.Combine(Path.GetTempPath(), "lintel-cli-build-" + Guid.NewGuid().ToString("N"));
        try
        {
            Assert.Equal(0, WorldCliTests.Run("world", "build", "--out", dir).Code);
            var (code, output, err) = WorldCliTests.Run("pvs", "--world", dir, "--check", "--landblock", "0xAAB4");
            Assert.True(code == 0, output + err);
            foreach (var cell in new[] { "0xAAB40104", "0xAAB40105", "0xAAB40108" }) Assert.Contains($"ok    {cell}", output);
        }
        finally
        {
            if (Directory.Exists(dir)) Directory.Delete(dir, true);
        }
    }

    [Fact]
    public void TheHostileWorldIsTheSameBytesEveryTimeAndNeedsAnOutFolder()
    {
        var a = Path.Combine(Path.GetTempPath(), "lintel-cli-hostile-" + Guid.NewGuid().ToString("N"));
        var b = Path.Combine(Path.GetTempPath(), "lintel-cli-hostile-" + Guid.NewGuid().ToString("N"));
        try
        {
            Assert.Equal(0, WorldCliTests.Run("world", "build", "--hostile", "--out", a).Code);
            Assert.Equal(0, WorldCliTests.Run("world", "build", "--hostile", "--out", b).Code);
            foreach (var f in new[] { "client_cell_1.dat", "client_portal.dat", "manifest.json" })
                Assert.Equal(File.ReadAllBytes(Path.Combine(a, f)), File.ReadAllBytes(Path.Combine(b, f)));
            foreach (var args in new[] { new[] { "world", "build", "--hostile" }, ["world", "build", "--hostile", "--grid", "4", "--out", a] })
            {
                var (code, _, err) = WorldCliTests.Run(args);
                Assert.Equal(2, code);
                Assert.StartsWith("lintel: ", err);
            }
        }
        finally
        {
            foreach (var d in new[] { a, b })
                if (Directory.Exists(d)) Directory.Delete(d, true);
        }
    }
}
