using System.Numerics;
using Lintel.Scenarios;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>Every scenario of scenarios/ on the sample world: its expectations, no flicker, no sinking into geometry.</summary>
public class ScenarioTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public ScenarioTests(SampleWorldFixture w) => _w = w;

    /// <summary>The scenarios written for the sample world (those naming another world run with it).</summary>
    public static TheoryData<string> Names => new(Directory.GetFiles(Path.Combine(AppContext.BaseDirectory, "scenarios"), "*.json")
        .Where(f => WalkScenario.Load(f).World == null).Select(Path.GetFileNameWithoutExtension).Order()!);

    [Theory]
    [MemberData(nameof(Names))]
    public void SweptMembershipMeetsTheScenario(string name)
    {
        var scenario = WalkScenario.Load(SampleWorldFixture.ScenarioPath(name));
        var result = new WalkRunner(_w.Graph, _w.Manifest, _w.Shape).Run(scenario, MembershipMode.Swept);
        Assert.Equal(0, result.SpuriousChanges);
        Assert.True(result.MaxPenetration <= 0.001f, $"{name}: penetration {result.MaxPenetration * 1000:F2} mm");
        var e = scenario.Expect;
        if (e == null) return;
        if (e.FinalCell != null) Assert.Equal(e.FinalCell, result.FinalCell.ToString());
        if (e.MinCellChanges is int min) Assert.True(result.CellChanges.Count >= min, $"{name}: {result.CellChanges.Count} cell changes, expected at least {min}");
        if (e.MaxCellChanges is int max) Assert.True(result.CellChanges.Count <= max, $"{name}: {result.CellChanges.Count} cell changes, expected at most {max}");
        foreach (var c in e.VisitsCells ?? []) Assert.Contains(result.VisitedCells, v => v.ToString() == c);
        if (e.EndsGrounded is bool g) Assert.Equal(g, result.EndsGrounded);
        if (e.MinFinalZ is float lo) Assert.True(result.FinalPosition.Z >= lo, $"{name}: final z {result.FinalPosition.Z}");
        if (e.MaxFinalZ is float hi) Assert.True(result.FinalPosition.Z <= hi, $"{name}: final z {result.FinalPosition.Z}");
    }

    [Fact]
    public void PressingIntoTheDoorFramePushesTheCandidateBackEveryTickAndNeverChangesTheCell()
    {
        var scenario = WalkScenario.Load(SampleWorldFixture.ScenarioPath("doorway-pushback"));
        var capture = new StringWriter();
        using (var recorder = new WalkRecorder(capture))
            new WalkRunner(_w.Graph, _w.Manifest, _w.Shape).Run(scenario, MembershipMode.Swept, recorder: recorder);
        var ticks = capture.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1)
            .Select(l => System.Text.Json.JsonSerializer.Deserialize<WalkRecord>(l, new System.Text.Json.JsonSerializerOptions(System.Text.Json.JsonSerializerDefaults.Web))!).ToList();
        Assert.Equal(200, ticks.Count);
        foreach (var t in ticks)
        {
            Assert.Equal("0xA9B40100", t.OutCell);
            Assert.NotNull(t.Probe); // the body pressed, so a transition ran ...
            var pushedBack = Vector3.Distance(ToVector(t.Probe), ToVector(t.OutPosition));
            Assert.InRange(pushedBack, 0.05f, 0.09f); // ... and its candidate, 5–9 cm along the wall, was pushed back
            Assert.True(Vector3.Distance(ToVector(t.InPosition), ToVector(t.OutPosition)) < 1e-4f, $"tick {t.Tick} moved");
        }
    }

    private static Vector3 ToVector(float[]? v) => new(v![0], v[1], v[2]);

    [Fact]
    public void TheStaticBaselineRunsTheSameScenarios()
    {
        // The baseline re-derives the cell from the resting position each tick. With Lintel's retail containment
        // (interior wins) and a sweep whose committed position is always an accepted one, it lands in the same
        // cells on these scenarios — see the physics issue's note for why the seed's flicker needs a resolver
        // that disagrees with the sweep's containment.
        foreach (var name in new[] { "doorway-pushback", "stand-on-threshold", "cottage-door" })
        {
            var scenario = WalkScenario.Load(SampleWorldFixture.ScenarioPath(name));
            var runner = new WalkRunner(_w.Graph, _w.Manifest, _w.Shape);
            var swept = runner.Run(scenario, MembershipMode.Swept);
            var baseline = runner.Run(scenario, MembershipMode.StaticRederive);
            Assert.True(baseline.SpuriousChanges >= swept.SpuriousChanges);
            Assert.Equal(swept.Ticks, baseline.Ticks);
        }
    }

    [Fact]
    public void TheCommittedCellIsAlwaysTheSweptCell()
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        var start = _w.Manifest.FindPlace("street.cottage-door")!;
        body.Place(new Position(start.CellId, start.Point));
        var route = RoutePlanner.Route(_w.Graph, body.Position, _w.Manifest.FindPlace("cottage.cellar")!.CellId, _w.Manifest.FindPlace("cottage.cellar")!.Point);
        int next = 0, checkedTicks = 0;
        var frame = body.Position.Cell;
        for (int tick = 0; tick < 2000 && next < route.Count; tick++)
        {
            var d = route[next] - LandDefs.GetBlockOffset(frame.LandBlockId, body.Position.Cell.LandBlockId) - body.Position.Origin;
            d.Z = 0;
            if (d.Length() < 0.25f)
            {
                next++;
                continue;
            }
            long before = body.TransitionCount;
            body.Tick(1 / 30.0, System.Numerics.Vector3.Normalize(d) * 4);
            if (body.TransitionCount == before) continue;
            Assert.Equal(body.LastSweep.SweptCell, body.Cell!.Id);
            checkedTicks++;
        }
        Assert.Equal(route.Count, next);
        Assert.True(checkedTicks > 100);
        Assert.Equal("0xA9B40103", body.Cell!.Id.ToString());
    }
}
