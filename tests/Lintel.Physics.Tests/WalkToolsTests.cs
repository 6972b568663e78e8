using System.Numerics;
using Lintel.Scenarios;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

public class WalkToolsTests
{
    private static WalkScenario Stroll() => new()
    {
        Name = "stroll",
        StartCell = "0xA9B40012",
        StartPosition = [60, 30, 10],
        Legs = [new WalkLeg { Ticks = 40, Velocity = [3, 1, 0] }, new WalkLeg { Ticks = 40, Towards = [190, 100, 0], Speed = 5 }],
    };

    [Fact]
    public void ARecordedWalkReplaysWithoutDivergence()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10 + 0.05f * x));
        var path = Path.Combine(Path.GetTempPath(), $"lintel-walk-{Guid.NewGuid():N}.jsonl");
        try
        {
            WalkResult result;
            using (var rec = WalkRecorder.ToFile(path))
                result = new WalkRunner(graph, null, TerrainWorld.Person).Run(Stroll(), MembershipMode.Swept, recorder: rec);
            Assert.Equal(80, result.Ticks);
            Assert.Equal(81, File.ReadAllLines(path).Length);
            var replay = WalkReplay.Replay(new CellGraph(new TerrainWorld((x, y) => 10 + 0.05f * x)), path);
            Assert.Null(replay.Divergence);
            Assert.Equal(80, replay.TicksCompared);

            // A different world must be reported at the first tick where it shows.
            var other = WalkReplay.Replay(new CellGraph(new TerrainWorld((x, y) => 10 + 0.2f * x)), path);
            Assert.NotNull(other.Divergence);
            Assert.StartsWith("tick ", other.Divergence);
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void SpuriousChangesAreQuickReturnsWithoutDisplacement()
    {
        CellId a = new(0xA9B40170), b = new(0xA9B40031);
        var flicker = new List<CellChange> { new(5, a, b, new Vector3(10, 10, 0)), new(7, b, a, new Vector3(10.05f, 10, 0)) };
        Assert.Equal(1, WalkRunner.CountSpurious(flicker, 0.48f));
        var realReturn = new List<CellChange> { new(5, a, b, new Vector3(10, 10, 0)), new(9, b, a, new Vector3(11, 10, 0)) };
        Assert.Equal(0, WalkRunner.CountSpurious(realReturn, 0.48f));
        var slowReturn = new List<CellChange> { new(5, a, b, new Vector3(10, 10, 0)), new(30, b, a, new Vector3(10, 10, 0)) };
        Assert.Equal(0, WalkRunner.CountSpurious(slowReturn, 0.48f));
    }

    [Fact]
    public void TerrainWalksNeverSinkIntoTheGround()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10 + 8 * MathF.Sin(x / 40) * MathF.Cos(y / 30)));
        var result = new WalkRunner(graph, null, TerrainWorld.Person).Run(Stroll(), MembershipMode.Swept);
        Assert.True(result.MaxPenetration <= 0.001f, $"max penetration {result.MaxPenetration}");
        Assert.True(result.EndsGrounded);
    }
}

/// <summary>What fuzzing the scenario reader found (fuzz/corpus/scenario/crash-*): numbers JSON reads as infinity.</summary>
public class ScenarioFileTests
{
    [Theory]
    [InlineData("""{ "startCell": "0xA9B40012", "startPosition": [61e39, 6.9, 7], "legs": [] }""", "startPosition")]
    [InlineData("""{ "startPlace": "p", "legs": [ { "ticks": 9, "speed": 11e391 } ] }""", "speed")]
    [InlineData("""{ "startPlace": "p", "legs": [ { "ticks": 9, "velocity": [1, -1e40, 0] } ] }""", "velocity")]
    [InlineData("""{ "startPlace": "p", "legs": [], "expect": { "minFinalZ": 1e39 } }""", "minFinalZ")]
    public void AnInfiniteNumberIsABadScenarioNotACrash(string json, string field)
    {
        var ex = Assert.Throws<WorldDataException>(() => WalkScenario.Parse(json, "bad.json"));
        Assert.Contains(field, ex.Message);
        Assert.StartsWith("bad.json: ", ex.Message);
    }
}
