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

/// <summary>
/// Issue 25 item 4: a change is spurious only when no portal or land-cell edge lies between the two positions — a
/// quick back-and-forth over a real portal is real crossings, however short; a change through a wall is not.
/// </summary>
public class SpuriousChangeTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    private static readonly CellId Vestibule = new(0xA9B40100), Main = new(0xA9B40101);

    private static AFrame At(float x, float y) => new(new Vector3(x, y, 26.705f), Quaternion.Identity);

    [Fact]
    public void AChangeThroughADoorIsRealAndOneThroughAWallIsSpurious()
    {
        // The vestibule's door to the main room is at y = 99, x 29.4..30.6.
        Assert.False(WalkRunner.IsSpurious(w.Graph, w.Shape, Vestibule, At(30, 98.99f), Main, At(30, 99.01f), 0.02f));
        Assert.False(WalkRunner.IsSpurious(w.Graph, w.Shape, Main, At(30, 99.01f), Vestibule, At(30, 98.99f), 0.02f));
        Assert.True(WalkRunner.IsSpurious(w.Graph, w.Shape, Vestibule, At(28.8f, 98.99f), Main, At(28.8f, 99.01f), 0.02f)); // 0.6 m beside it
        Assert.True(WalkRunner.IsSpurious(w.Graph, w.Shape, Vestibule, At(30, 97.5f), Main, At(30, 97.6f), 0.02f)); // 1.5 m short of it
        Assert.False(WalkRunner.IsSpurious(w.Graph, w.Shape, Vestibule, At(30, 97.5f), Vestibule, At(30, 97.6f), 0.02f)); // no change
    }

    [Fact]
    public void BackAndForthOverARealPortalByMillimetresIsNotSpurious()
    {
        // The walk of the issue: every change crossed the plane by 13–20 mm and came straight back. Rock across the
        // vestibule's door 15 mm either side, 40 times.
        var scenario = new WalkScenario
        {
            Name = "rock",
            StartCell = "0xA9B40100",
            StartPosition = [30, 98.985f, 26.705f],
            Repeat = 40,
            Legs = [new WalkLeg { Ticks = 1, Velocity = [0, 0.9f, 0] }, new WalkLeg { Ticks = 1, Velocity = [0, -0.9f, 0] }],
        };
        var r = new WalkRunner(w.Graph, w.Manifest, w.Shape).Run(scenario, MembershipMode.Swept);
        Assert.True(r.CellChanges.Count >= 40, $"{r.CellChanges.Count} changes");
        Assert.All(r.CellChanges, c => Assert.True(Math.Abs(c.Position.Y - 99) < 0.03f, $"a change at {c.Position}"));
        Assert.Equal(0, r.SpuriousChanges);
    }
}
