using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 24, item 5 and the walk's part of item 4: `lintel walk` checks a scenario's expect (a failing scenario exits 1
/// naming what failed), says whether an ad-hoc walk reached --to, and refuses a speed that is not a positive finite number.
/// </summary>
public class WalkCliTests(BuiltWorld built) : IClassFixture<BuiltWorld>
{
    private readonly string _world = built.Directory;

    private static (int Code, string Out, string Err) Run(params string[] args) => WorldCliTests.Run(args);

    private string Scenario(string name, string expect)
    {
        var path = Path.Combine(_world, name + ".json");
        File.WriteAllText(path, $$"""
            { "name": "{{name}}", "startPlace": "street.cottage-door",
              "legs": [ { "toPlace": "cottage.vestibule", "ticks": 300 } ],
              "expect": {{expect}} }
            """);
        return path;
    }

    [Fact]
    public void AScenarioWhoseExpectationsFailExitsOneNamingEachFailure()
    {
        var path = Scenario("broken-promises", """{ "finalCell": "0xA9B4000C", "minCellChanges": 50, "visitsCells": ["0xA9B40103"], "endsGrounded": false, "maxFinalZ": 1 }""");
        var (code, output, err) = Run("walk", "--scenario", path, "--world", _world);
        Assert.Equal(1, code);
        var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        Assert.StartsWith("lintel: broken-promises: 5 expectation(s) failed: ", line);
        foreach (var field in new[] { "expect.finalCell '0xA9B4000C', but it ended in 0xA9B40100", "expect.minCellChanges 50", "expect.visitsCells '0xA9B40103'", "expect.endsGrounded false", "expect.maxFinalZ 1" })
            Assert.Contains(field, line);
        Assert.Contains("final cell 0xA9B40100", output); // the summary is still printed

        var json = Run("walk", "--scenario", path, "--world", _world, "--json");
        Assert.Equal(1, json.Code);
        using var doc = JsonDocument.Parse(json.Out);
        Assert.False(doc.RootElement.GetProperty("expectationsMet").GetBoolean());
        Assert.Equal(5, doc.RootElement.GetProperty("failedExpectations").GetArrayLength());
    }

    [Fact]
    public void AScenarioWhoseExpectationsHoldExitsZeroAndSaysSo()
    {
        var path = Scenario("kept-promises", """{ "finalCell": "0xA9B40100", "minCellChanges": 1, "visitsCells": ["0xA9B40100"], "endsGrounded": true }""");
        var (code, output, err) = Run("walk", "--scenario", path, "--world", _world);
        Assert.True(code == 0, err);
        Assert.Contains("expectations met", output);
        Assert.Equal("", err);
    }

    [Fact]
    public void AnAdHocWalkSaysWhetherItReachedTheTarget()
    {
        var reached = Run("walk", "--from", "0xA9B40014:70,84,26.7", "--to", "80,84,26.7", "--world", _world);
        Assert.Equal(0, reached.Code);
        Assert.Contains("reached the target (80, 84, 26.7)", reached.Out);

        // Through the crypt's wall: the body stops against it.
        var blocked = Run("walk", "--from", "0x01F00107:44,5.7,0.005", "--to", "44,-60,0.005", "--world", _world);
        Assert.Equal(1, blocked.Code);
        Assert.Contains("did not reach the target (44, -60, 0.005)", blocked.Out);
        var line = Assert.Single(blocked.Err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        Assert.StartsWith("lintel: the walk did not reach --to: it stopped ", line);

        var json = Run("walk", "--from", "0x01F00107:44,5.7,0.005", "--to", "44,-60,0.005", "--world", _world, "--json");
        using var doc = JsonDocument.Parse(json.Out);
        Assert.False(doc.RootElement.GetProperty("targetReached").GetBoolean());
        Assert.True(doc.RootElement.GetProperty("targetDistance").GetSingle() > 50);
    }

    [Theory]
    [InlineData("NaN")]
    [InlineData("-4")]
    [InlineData("0")]
    [InlineData("Infinity")]
    [InlineData("-Infinity")]
    [InlineData("1e39")]
    [InlineData("1001")]
    [InlineData("fast")]
    public void ASpeedThatIsNotAPositiveFiniteNumberIsRefused(string speed)
    {
        var (code, output, err) = Run("walk", "--from", "0xA9B40014:70,84,26.7", "--to", "80,84,26.7", "--speed", speed, "--world", _world);
        Assert.Equal(2, code);
        Assert.Equal("", output);
        var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        Assert.StartsWith("lintel: ", line);
        Assert.Contains("--speed", line);
    }
}
