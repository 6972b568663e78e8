using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>`lintel soak`: its JSON, its seed, its captures and its argument errors.</summary>
public class SoakCliTests(BuiltWorld w) : IClassFixture<BuiltWorld>
{
    [Fact]
    public void ASoakReportsItsTicksViolationsChangesAndSeed()
    {
        var captures = Path.Combine(w.Directory, "captures");
        var (code, output, err) = WorldCliTests.Run("soak", "--body-ticks", "3000", "--bodies", "8", "--seed", "42", "--world", w.Directory, "--captures", captures, "--json");
        Assert.True(code == 0, err + output);
        using var doc = JsonDocument.Parse(output);
        var root = doc.RootElement;
        Assert.Equal(42, root.GetProperty("seed").GetInt32());
        Assert.Equal(3000, root.GetProperty("bodyTicks").GetInt64());
        Assert.Equal(0, root.GetProperty("totalViolations").GetInt32());
        var kinds = root.GetProperty("violations").EnumerateObject().Select(p => p.Name).ToList();
        Assert.Contains("change-without-crossing", kinds);
        Assert.Contains("pview-root-mismatch", kinds);
        Assert.True(root.GetProperty("cellChanges").GetInt64() >= 0);
        Assert.True(root.GetProperty("seconds").GetDouble() > 0);
        Assert.False(Directory.Exists(captures)); // nothing to capture

        // The same seed, the same soak.
        var again = WorldCliTests.Run("soak", "--body-ticks", "3000", "--bodies", "8", "--seed", "42", "--world", w.Directory, "--json");
        using var doc2 = JsonDocument.Parse(again.Out);
        Assert.Equal(root.GetProperty("fingerprint").GetString(), doc2.RootElement.GetProperty("fingerprint").GetString());
    }

    [Fact]
    public void WithoutASeedTheSoakPrintsTheOneItChose()
    {
        var (code, output, err) = WorldCliTests.Run("soak", "--body-ticks", "200", "--world", w.Directory);
        Assert.Equal(0, code);
        Assert.Matches(@"soak seed \d+", err);
        Assert.Contains("0 violations", output);
    }

    [Theory]
    [InlineData("soak")]
    [InlineData("soak", "--body-ticks", "0")]
    [InlineData("soak", "--body-ticks", "10", "--bodies", "0")]
    [InlineData("soak", "--body-ticks", "10", "--seed", "-3")]
    public void BadArgumentsExitWithTwoAndOneLine(params string[] args)
    {
        var (code, _, err) = WorldCliTests.Run([.. args, "--world", w.Directory]);
        Assert.Equal(2, code);
        Assert.StartsWith("lintel: ", err);
    }
}
