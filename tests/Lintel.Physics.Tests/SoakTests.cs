using System.Numerics;
using Lintel.Scenarios;
using Lintel.Scenarios.Soak;
using Lintel.World;
using Xunit;
using Xunit.Abstractions;
using Plane = Lintel.World.Plane;

namespace Lintel.Physics.Tests;

/// <summary>
/// The soak (issue 14): its invariants catch what they claim to, its captures replay, and the short soak CI runs —
/// 10⁵ body-ticks with a fixed seed and 10⁵ with a fresh one (LINTEL_SOAK_SEED, which .ci/run sets and prints) — has
/// no violation.
/// </summary>
public class SoakTests(SampleWorldFixture w, ITestOutputHelper output) : IClassFixture<SampleWorldFixture>
{
    private static readonly CellId Vestibule = new(0xA9B40100);
    private static readonly CellId MainRoom = new(0xA9B40101);
    private static readonly CellId DoorLandCell = new(0xA9B4000D);
    private static readonly CellId StreetLandCell = new(0xA9B4000C);

    /// <summary>The fixed seed of the short soak (the first day of the soak's own CI run).</summary>
    public const int FixedSeed = 20270114;

    private List<Position> Spawns() => SoakRunner.SpawnPoints(w.Graph, w.Shape, w.Landblocks, w.Manifest);

    private SoakReport Soak(int seed, long bodyTicks, string? captures = null, Func<PhysicsBody, long, string?>? custom = null) =>
        new SoakRunner(w.Graph, w.Shape, Spawns(), new SoakOptions { BodyTicks = bodyTicks, Seed = seed, CaptureDirectory = captures, CustomInvariant = custom }).Run();

    private static string Describe(SoakReport r) =>
        $"seed {r.Seed}: {r.TotalViolations} violations in {r.BodyTicks} body-ticks\n" + string.Join("\n", r.Details.Take(10).Select(d => $"  round {d.Round} group {d.Group} body {d.Body}: {d.Kind}: {d.Detail} ({d.Capture})"));

    [LongFact]
    public void TheShortSoakWithTheFixedSeedHasNoViolation()
    {
        var captures = Path.Combine(Path.GetTempPath(), $"lintel-soak-{FixedSeed}");
        var r = Soak(FixedSeed, 100_000, captures);
        output.WriteLine($"seed {r.Seed}: {r.BodyTicks} body-ticks, {r.CellChanges} cell changes, {r.Placements} placements, {r.Seconds:F1} s");
        Assert.Equal(100_000, r.BodyTicks);
        Assert.True(r.CellChanges > 300, $"only {r.CellChanges} cell changes: the soak is not crossing cells");
        Assert.True(r.TotalViolations == 0, Describe(r));
    }

    [LongFact]
    public void TheShortSoakWithAFreshSeedHasNoViolation()
    {
        int seed = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_SOAK_SEED"), out var s) ? s : Random.Shared.Next(int.MaxValue);
        var captures = Path.Combine(Path.GetTempPath(), $"lintel-soak-{seed}");
        var r = Soak(seed, 100_000, captures);
        output.WriteLine($"seed {seed}: {r.BodyTicks} body-ticks, {r.CellChanges} cell changes, {r.Seconds:F1} s");
        Assert.True(r.TotalViolations == 0, Describe(r));
    }

    [Fact]
    public void APlacementPushedOutOfItsCellIntoTheGroundIsNotASoakStart()
    {
        // Soak seed 1000000, round 17701: a group was placed again where it stood on the mansion's basement stairs.
        // Body 1, placed first, stands where body 3's head was, so placement's ring search (retail find_placement_pos)
        // moved body 3 1.33 m sideways, out of the stairs into the earth beside them, in no cell: it was adjusted to the
        // land cell there and accepted without that cell's terrain ever being collided (the stairs' cell array is
        // pruned to its stab list) — 1.6 m under the ground. Retail places the same way; the soak starts no walk there.
        var capture = Path.Combine(AppContext.BaseDirectory, "captures", "stairs-placement-under-terrain.jsonl");
        var headers = File.ReadAllLines(capture).Where(l => l.Contains("\"kind\":\"header\"", StringComparison.Ordinal))
            .Select(l => System.Text.Json.JsonDocument.Parse(l).RootElement).ToList();
        var shadows = new ObjectShadows();
        var runner = new SoakRunner(w.Graph, w.Shape, Spawns(), new SoakOptions { BodyTicks = 1, Seed = 1 });
        var placed = new List<(PhysicsBody Body, Position Requested)>();
        foreach (var h in headers)
        {
            var at = h.GetProperty("outPosition").EnumerateArray().Select(e => e.GetSingle()).ToArray();
            Assert.True(CellId.TryParse(h.GetProperty("outCell").GetString(), out var cell));
            var requested = new Position(cell, new Vector3(at[0], at[1], at[2]));
            var body = new PhysicsBody(w.Graph, w.Shape, shadows);
            body.Place(requested, keepVelocity: true);
            placed.Add((body, requested));
        }
        var (stairs, asked) = placed[3];
        Assert.True(asked.Cell.IsEnvCell);
        Assert.Equal(new CellId(0xAAB40013), stairs.CellId); // pushed out of the stairs, into the land cell beside them
        Assert.True(new SoakInvariants(w.Graph).DepthBelowTerrain(stairs) > 1); // a metre and more under the ground
        Assert.False(runner.InTheOpen(stairs, asked, mustStand: false));
        // Body 1, placed where it was asked to on the stairs, is a good start.
        Assert.Equal(placed[1].Requested.Cell, placed[1].Body.CellId);
        Assert.True(runner.InTheOpen(placed[1].Body, placed[1].Requested, mustStand: false));
    }

    [Fact]
    public void TheSameSeedGivesTheSameSoak()
    {
        var a = Soak(7, 4_000);
        var b = Soak(7, 4_000);
        var c = Soak(8, 4_000);
        Assert.Equal(a.Fingerprint, b.Fingerprint);
        Assert.Equal(a.CellChanges, b.CellChanges);
        Assert.NotEqual(a.Fingerprint, c.Fingerprint);
    }

    [LongFact]
    public void AViolationWritesACaptureThatReplaysExactly()
    {
        // A custom invariant that fails once a body has been inside for a while: the capture must hold the group's
        // ticks since its placement — several bodies, jumps and shoves included — and replay them identically.
        var dir = Path.Combine(Path.GetTempPath(), $"lintel-soak-capture-{Guid.NewGuid():N}");
        try
        {
            long insideTicks = 0;
            var r = Soak(11, 30_000, dir, (body, round) => body.CellId.IsEnvCell && ++insideTicks % 2_000 == 0 ? $"inside at round {round}" : null);
            var custom = r.Details.Where(d => d.Kind == SoakViolationKind.Custom).ToList();
            Assert.NotEmpty(custom);
            foreach (var v in custom.Take(3))
            {
                Assert.NotNull(v.Capture);
                var lines = File.ReadAllLines(v.Capture!);
                Assert.Contains("\"note\":\"soak seed 11", lines[0]);
                var replay = WalkReplay.Replay(w.Graph, v.Capture!);
                Assert.Null(replay.Divergence);
                Assert.InRange(replay.TicksCompared, 1, new SoakOptions().EpisodeTicks * new SoakOptions().GroupSize);
                Assert.StartsWith($"soak seed 11, round {v.Round}", replay.Note);
                // The capture ends on the violating tick, in the cell the violation names.
                var last = System.Text.Json.JsonSerializer.Deserialize<WalkRecord>(lines[^1], new System.Text.Json.JsonSerializerOptions(System.Text.Json.JsonSerializerDefaults.Web))!;
                Assert.Equal((int)v.Round, last.Tick);
                Assert.Equal(v.Cell.ToString(), last.OutCell);
            }
            Assert.Contains(custom, v => File.ReadAllLines(v.Capture!).Count(l => l.Contains("\"kind\":\"header\"")) > 1);
        }
        finally
        {
            if (Directory.Exists(dir)) Directory.Delete(dir, true);
        }
    }

    [Fact]
    public void CrossingsAreExplainedOnlyThroughRealPortalsAndEdges()
    {
        // The foot centre sits 0.48 m above the floor (z 26.7).
        const float z = 27.18f;
        // Vestibule → main room through the 1.2 m door in the wall y = 99.
        Assert.True(CellCrossing.Explains(w.Graph, Vestibule, new(30, 98.8f, z), MainRoom, new(30, 99.2f, z), 0.02f));
        // The same change 1.2 m beside the door goes through the wall.
        Assert.False(CellCrossing.Explains(w.Graph, Vestibule, new(28.8f, 98.8f, z), MainRoom, new(28.8f, 99.2f, z), 0.02f));
        // From the street into the vestibule through the street door (y 96.2..96.5), and out again.
        Assert.True(CellCrossing.Explains(w.Graph, DoorLandCell, new(30, 96.3f, z), Vestibule, new(30, 96.7f, z), 0.02f));
        Assert.True(CellCrossing.Explains(w.Graph, Vestibule, new(30, 96.7f, z), DoorLandCell, new(30, 96.3f, z), 0.02f));
        // Into the vestibule from the street through its side wall: no door there.
        Assert.False(CellCrossing.Explains(w.Graph, DoorLandCell, new(27.9f, 97.5f, z), Vestibule, new(28.7f, 97.5f, z), 0.02f));
        // Land cell to land cell across their shared edge (y = 96) ...
        Assert.True(CellCrossing.Explains(w.Graph, StreetLandCell, new(30, 95.9f, z), DoorLandCell, new(30, 96.1f, z), 0.02f));
        // ... but not when the path stays 2 m short of it, nor into a cell the path never reaches.
        Assert.False(CellCrossing.Explains(w.Graph, StreetLandCell, new(30, 93.9f, z), DoorLandCell, new(30, 94.1f, z), 0.02f));
        Assert.False(CellCrossing.Explains(w.Graph, new CellId(0xA9B40001), new(12, 12, z), new CellId(0xA9B40003), new(12, 20, z), 0.02f));
        // A long path through the cell between them does explain the change (two edges in a row).
        Assert.True(CellCrossing.Explains(w.Graph, new CellId(0xA9B40001), new(12, 12, z), new CellId(0xA9B40003), new(12, 60, z), 0.02f));
        // Across a landblock seam: 0xA9B4's last column to 0xAAB4's first.
        Assert.True(CellCrossing.Explains(w.Graph, new CellId(0xA9B4003F), new(191.9f, 150, 25), new CellId(0xAAB40007), new(0.1f, 150, 25), 0.02f));
    }

    [Fact]
    public void TheInvariantsCatchAWrongCellAndAnUnexplainedChange()
    {
        // Commit a cell the sweep never reached: a body in the vestibule told it is in the main room.
        var body = new PhysicsBody(w.Graph, w.Shape);
        body.Place(new Position(Vestibule, new Vector3(30, 97.75f, 26.7f)));
        var start = new SoakTickStart(body.Position, body.Velocity, body.OnWalkable, Vector3.Zero);
        var t = new Transition(w.Graph);
        t.Init(ObjectInfoState.None, 1, w.Shape.StepUpHeight, w.Shape.StepDownHeight, hasGravity: true);
        t.SpherePath.InitSphere(w.Shape.Spheres, 1);
        t.SpherePath.InitPath(w.Graph.GetVisible(MainRoom), body.Position, body.Position);
        t.SpherePath.CurPos = body.Position with { Cell = MainRoom };
        body.SetPositionInternal(t);
        var findings = new List<SoakFinding>();
        new SoakInvariants(w.Graph).Check(body, start, Vestibule, findings);
        var kinds = findings.Select(f => f.Kind).ToHashSet();
        Assert.Contains(SoakViolationKind.CellDoesNotContainFoot, kinds);
        Assert.Contains(SoakViolationKind.ChangeWithoutCrossing, kinds);
        Assert.Contains(SoakViolationKind.StandingChangedCell, kinds); // it was standing still, too
        Assert.Contains(SoakViolationKind.PViewRootMismatch, kinds); // and the viewer still holds the vestibule

        // The honest state passes.
        var good = new PhysicsBody(w.Graph, w.Shape);
        good.Place(new Position(Vestibule, new Vector3(30, 97.75f, 26.7f)));
        findings.Clear();
        new SoakInvariants(w.Graph).Check(good, new SoakTickStart(good.Position, Vector3.Zero, true, Vector3.Zero), good.CellId, findings);
        Assert.Empty(findings);
    }

    [Fact]
    public void TheInvariantsCatchABodyUnderTheTerrainAndInsideAWall()
    {
        var body = new PhysicsBody(w.Graph, w.Shape);
        body.Place(new Position(StreetLandCell, new Vector3(30, 93.7f, 26.7f)));
        var invariants = new SoakInvariants(w.Graph);
        var findings = new List<SoakFinding>();

        // Sunk half a metre into the street: below the terrain and into it.
        var t = new Transition(w.Graph);
        t.Init(ObjectInfoState.None, 1, w.Shape.StepUpHeight, w.Shape.StepDownHeight, hasGravity: true);
        t.SpherePath.InitSphere(w.Shape.Spheres, 1);
        var sunk = new Position(StreetLandCell, new Vector3(30, 93.7f, 26.0f));
        t.SpherePath.InitPath(w.Graph.GetVisible(StreetLandCell), sunk, sunk);
        body.SetPositionInternal(t);
        invariants.Check(body, new SoakTickStart(body.Position, Vector3.Zero, false, Vector3.Zero), body.CellId, findings);
        Assert.Contains(findings, f => f.Kind == SoakViolationKind.BelowTerrain);
        Assert.Contains(findings, f => f.Kind == SoakViolationKind.Penetration);
        Assert.DoesNotContain(findings, f => f.Kind == SoakViolationKind.ChangeWithoutCrossing);
    }
}

/// <summary>Regressions for what the soak found (each from a soak capture, copied into tests/…/captures).</summary>
public class SoakRegressionTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    [Fact]
    public void LeavingADoorFastAndAtAnAngleNeverEndsInsideTheJamb()
    {
        // Captures replay exactly only on the runtime that recorded them (.NET 10 here): .NET 8's JIT rounds some
        // vector arithmetic differently, and a sweep that touches a wall amplifies a last-bit difference within ticks.
        if (!RecordingRuntime()) return;
        // Soak seed 20270114, round 1837: four bodies in the mansion's back hall; body 0 runs at 7.6 m/s out of the
        // back door at an angle. Its last sub-step left the hall for the land cell without colliding the shell's door
        // frame (the hall's cell array is pruned to its stab list) and the tick ended 50 mm inside the west jamb.
        var capture = Path.Combine(AppContext.BaseDirectory, "captures", "mansion-back-door-jamb.jsonl");
        float worst = 0;
        int lastTick = File.ReadAllLines(capture).Length - 4; // four headers
        int ticks = 0;
        var r = WalkReplay.Replay(w.Graph, capture, 1e-4f, (_, body) =>
        {
            ticks++;
            worst = MathF.Max(worst, Penetration.Measure(w.Graph, body));
        });
        // Everything up to the fixed tick replays as recorded; only the exit itself now differs.
        Assert.True(r.Divergence == null || r.TicksCompared == lastTick, $"diverged early, after {r.TicksCompared} of {lastTick} ticks: {r.Divergence}");
        Assert.Equal(lastTick, ticks);
        Assert.True(worst <= SoakInvariants.Tolerance, $"{worst * 1000:F1} mm into geometry");
    }

    /// <summary>The captures in captures/ were recorded on .NET 10.</summary>
    internal static bool RecordingRuntime() => Environment.Version.Major == 10;

    [Fact]
    public void FallingDownAPitNearItsEdgeNeverCatchesTheHeadInTheRim()
    {
        if (!RecordingRuntime()) return; // see LeavingADoorFastAndAtAnAngleNeverEndsInsideTheJamb
        // Soak seed 742622551, round 3755: body 3 runs into the upper room's pit, whose rim is a floor of no thickness
        // (the lower room's ceiling and the upper room's floor share z 0). It catches on the rim and then hangs by its
        // head sphere, which pokes up through the hole, until the stationary-fall rule gives it a ground plane in mid-air.
        // Walking on from there, the head met the upper floor's polygon only edge-on (a negative hit): sliding against
        // a floor facing the ground plane has no crease, and the tick ended with the head 42 mm into the rim. Retail's
        // slide_sphere blocks that step (ACE's port accepted it).
        var capture = Path.Combine(AppContext.BaseDirectory, "captures", "pit-edge-head.jsonl");
        int lastTick = File.ReadAllLines(capture).Count(l => l.Contains("\"kind\":\"tick\"", StringComparison.Ordinal));
        float worst = 0;
        PhysicsBody? head = null;
        var r = WalkReplay.Replay(w.Graph, capture, 1e-4f, (i, body) =>
        {
            worst = MathF.Max(worst, Penetration.Measure(w.Graph, body));
            if (i == 3) head = body;
        });
        // Everything before the step into the rim replays as recorded; only that last tick differs: blocked, not inside.
        Assert.True(r.Divergence == null || (r.TicksCompared == lastTick && r.Divergence.StartsWith("body 3 tick 3755:", StringComparison.Ordinal)),
            $"diverged early, after {r.TicksCompared} of {lastTick} ticks: {r.Divergence}");
        Assert.True(worst <= SoakInvariants.Tolerance, $"{worst * 1000:F1} mm into geometry");
        Assert.Equal(new CellId(0x01F00110), head!.CellId);
        Assert.Equal(new Vector3(62.96492f, 25.774534f, -1.0682001f), head.Position.Origin); // held where it hung
    }

    [Fact]
    public void PenetrationPastAPolygonsEdgeIsMeasuredToTheEdge()
    {
        // A 1 m square in z = 0; a sphere of radius 0.5 centred 0.1 m above the plane but 0.3 m beyond an edge reaches
        // 0.5 − √(0.3² + 0.1²) ≈ 0.184 m over the polygon, not 0.4 m (its distance to the plane alone).
        Vector3[] square = [new(0, 0, 0), new(1, 0, 0), new(1, 1, 0), new(0, 1, 0)];
        var plane = new Plane(Vector3.UnitZ, 0);
        Assert.Equal(MathF.Sqrt(0.1f), CellCrossing.PointPolygonDistance(new Vector3(1.3f, 0.5f, 0.1f), square, plane), 4);
        Assert.Equal(0.1f, CellCrossing.PointPolygonDistance(new Vector3(0.5f, 0.5f, 0.1f), square, plane), 4);
        Assert.Equal(0f, CellCrossing.SegmentPolygonDistance(new Vector3(0.5f, 0.5f, 1), new Vector3(0.5f, 0.5f, -1), square, plane), 4);
        Assert.Equal(0.2f, CellCrossing.SegmentPolygonDistance(new Vector3(1.2f, 0.5f, 1), new Vector3(1.2f, 0.5f, -1), square, plane), 4);
    }
}

/// <summary>The world-edge fall the 10⁶ soak found (seed 1000000, round 6536).</summary>
public class WorldEdgeTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    [Fact]
    public void ABodyAtTheEdgeOfTheLoadedWorldNeverFallsThroughIt()
    {
        if (!SoakRegressionTests.RecordingRuntime()) return; // see LeavingADoorFastAndAtAnAngleNeverEndsInsideTheJamb
        // Landblock 0xAAB4 has no southern neighbour. A body sliding along its edge was accepted 0.12 mm past it — inside
        // the cell by AdjustToOutside's ε, outside both its terrain triangles — and fell with no ground under it.
        var capture = Path.Combine(AppContext.BaseDirectory, "captures", "world-edge-fall.jsonl");
        var invariants = new SoakInvariants(w.Graph);
        float worst = 0;
        int lastTick = File.ReadAllLines(capture).Count(l => l.Contains("\"kind\":\"tick\""));
        var r = WalkReplay.Replay(w.Graph, capture, 1e-4f, (_, body) => worst = MathF.Max(worst, invariants.DepthBelowTerrain(body)));
        // It now keeps its ground from the tick it first hovered past the edge (round 6524): only body 3's last rounds differ.
        Assert.True(r.Divergence == null || (r.TicksCompared > lastTick - 80 && r.Divergence.StartsWith("body 3 ", StringComparison.Ordinal)), $"diverged early, after {r.TicksCompared} of {lastTick} ticks: {r.Divergence}");
        Assert.True(worst <= SoakInvariants.Tolerance, $"{worst * 1000:F1} mm under the terrain");
    }
}

/// <summary>
/// The soak on the hostile world (issue 22 item 4): spawns at every place of its buildings' landblock — both sides of
/// every portal, every room — so the bodies run through leaning, sloped and 3–12-sided portals, doorway slabs, the
/// hatch's lip cell and the ramps, into panes and each other; no violation with the fixed seed and with CI's fresh one.
/// Long tests, as the sample world's soaks: CI runs them in its long step (LINTEL_LONG_TESTS=1).
/// </summary>
public class HostileSoakTests(HostileWorldFixture w, ITestOutputHelper output) : IClassFixture<HostileWorldFixture>
{
    private SoakReport Soak(int seed, long bodyTicks)
    {
        var spawns = SoakRunner.SpawnPoints(w.Graph, w.Shape, [Lintel.Authoring.Hostile.HostileWorld.Landblock], w.Manifest);
        var r = new SoakRunner(w.Graph, w.Shape, spawns, new SoakOptions { BodyTicks = bodyTicks, Seed = seed, CaptureDirectory = Path.Combine(Path.GetTempPath(), $"lintel-hostile-soak-{seed}") }).Run();
        output.WriteLine($"seed {seed}: {r.BodyTicks} body-ticks over {spawns.Count} spawns, {r.CellChanges} cell changes, {r.Placements} placements, {r.Seconds:F1} s");
        return r;
    }

    private static string Describe(SoakReport r) =>
        $"seed {r.Seed}: {r.TotalViolations} violations in {r.BodyTicks} body-ticks\n" + string.Join("\n", r.Details.Take(10).Select(d => $"  round {d.Round} group {d.Group} body {d.Body}: {d.Kind}: {d.Detail} ({d.Capture})"));

    [LongFact]
    public void TheHostileSoakWithTheFixedSeedHasNoViolation()
    {
        var r = Soak(SoakTests.FixedSeed, 100_000);
        Assert.True(r.CellChanges > 400, $"only {r.CellChanges} cell changes: the soak is not crossing the hostile portals");
        Assert.True(r.TotalViolations == 0, Describe(r));
    }

    // Seed 203255078 once failed here: a teleport put a body under the tower's east ramp, inside the shell but in no
    // cell, and it rose into the ramp cell from below (ChangeWithoutCrossing). The soak no longer places bodies inside a
    // shell solid (SoakRunner.InTheOpen); HostileSoakSpawnTests pins the spot.
    [LongFact]
    public void TheHostileSoakWithAFreshSeedHasNoViolation()
    {
        int seed = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_SOAK_SEED"), out var s) ? s : Random.Shared.Next(int.MaxValue);
        var r = Soak(seed, 50_000);
        Assert.True(r.TotalViolations == 0, Describe(r));
    }
}

/// <summary>The soak's placements on the hostile world: none inside a building's shell solid.</summary>
public class HostileSoakSpawnTests(HostileWorldFixture w) : IClassFixture<HostileWorldFixture>
{
    [Fact]
    public void ASpotUnderTheTowersRampIsNoPlaceToSpawn()
    {
        // Hostile soak seed 203255078, round 2401: a teleport placed body 0 here, under the tower's east upper landing,
        // inside the shell and in no cell; placement resolved it to the land cell 0xB0B0002D, and 100 ticks later it
        // walked under the ramp into the ramp cell's volume from below. The soak must refuse such a spot.
        var street = w.Manifest.Places.First(p => p.CellId.IsOutdoor && p.Name.StartsWith("tower", StringComparison.Ordinal));
        var outside = new Position(street.CellId, street.Point);
        var runner = new SoakRunner(w.Graph, w.Shape, [outside], new SoakOptions { BodyTicks = 1, Seed = 1 });
        var under = new Position(new CellId(0xB0B0002D), new Vector3(136.47878f, 108.72222f, 36.855f));
        var body = new PhysicsBody(w.Graph, w.Shape);
        body.Place(under, keepVelocity: false);
        Assert.Equal(new CellId(0xB0B0002D), body.CellId); // placement puts it in the land cell: the spot is in no interior
        Assert.False(runner.InTheOpen(body, under, mustStand: false), "a spot inside the tower's shell solid was taken as in the open");

        // The street just outside the tower's door is in the open.
        var walker = new PhysicsBody(w.Graph, w.Shape);
        walker.Place(outside, keepVelocity: false);
        Assert.True(runner.InTheOpen(walker, outside, mustStand: true), $"the street place {street.Name} is not in the open");
    }
}
