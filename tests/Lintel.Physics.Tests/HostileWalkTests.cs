using System.Numerics;
using System.Text.Json;
using Lintel.Samples;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;
using Xunit.Abstractions;
using Plane = Lintel.World.Plane;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Physics.Tests;

/// <summary>The hostile world, built once, and the body shape of its Setup 0x02000001.</summary>
public sealed class HostileWorldFixture : IDisposable
{
    private readonly HostileWorldHost _host = new();

    public HostileWorldFixture() => Shape = BodyShape.FromSetup(_host.Source.Portal.ReadRecord<Setup>(0x02000001));

    internal HostileWorldHost Host => _host;
    public WorldManifest Manifest => _host.Manifest;
    public CellGraph Graph => _host.Graph;
    public BodyShape Shape { get; }
    public IReadOnlyList<ushort> Landblocks => _host.Landblocks;

    public void Dispose() => _host.Dispose();
}

/// <summary>
/// Walks through every portal of the hostile world (issue 22 item 4), in and out three times, with a geometric oracle on
/// every tick: the committed cell is the one on the foot centre's side of the portal's plane, so the cell changes
/// exactly where the foot centre crosses it — through leaning and 3–12-sided doors, doorway slabs, a doorway cut at 50°,
/// a hatch's lip cell, portals square to a ramp — and no sphere sinks into anything.
/// </summary>
public class HostileWalkTests(HostileWorldFixture w, ITestOutputHelper output) : IClassFixture<HostileWorldFixture>
{
    /// <summary>How far from the portal's plane the foot centre must be before its side decides the cell (the cell trees' ε is 0.2 mm).</summary>
    private const float Band = 0.001f;

    public static TheoryData<string> Names => new(Directory.GetFiles(Path.Combine(AppContext.BaseDirectory, "scenarios"), "hostile-*.json")
        .Select(Path.GetFileNameWithoutExtension).Order()!);

    [Theory]
    [MemberData(nameof(Names))]
    public void EveryPortalIsCrossedWhereItIsAndTheCellChangesExactlyThere(string name)
    {
        var scenario = WalkScenario.Load(SampleWorldFixture.ScenarioPath(name));
        Assert.Equal("hostile", scenario.World);
        var a = w.Manifest.FindPlace(scenario.StartPlace!)!;
        var b = w.Manifest.FindPlace(scenario.Legs[0].ToPlace!)!;
        var (plane, inner) = PortalBetween(a, b);

        var capture = new StringWriter();
        WalkResult result;
        using (var recorder = new WalkRecorder(capture))
            result = new WalkRunner(w.Graph, w.Manifest, w.Shape).Run(scenario, MembershipMode.Swept, recorder: recorder);
        var ticks = capture.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries)
            .Select(l => JsonSerializer.Deserialize<WalkRecord>(l, new JsonSerializerOptions(JsonSerializerDefaults.Web))!).Where(t => t.Kind == "tick").ToList();

        int sideA = 0, sideB = 0;
        foreach (var t in ticks)
        {
            Assert.True(CellId.TryParse(t.OutCell, out var cell));
            var foot = new Vector3(t.OutPosition![0], t.OutPosition[1], t.OutPosition[2]) + w.Shape.Foot.Center;
            float d = plane.Distance(foot);
            if (d < -Band)
            {
                sideA++;
                Assert.True(cell == a.CellId, $"{name} tick {t.Tick}: the foot centre {foot} is {-d * 1000:F1} mm on {a.Name}'s side of the portal, but the body is in {cell}");
            }
            else if (d > Band)
            {
                sideB++;
                Assert.True(b.CellId.IsLandCell ? cell.IsLandCell : cell == b.CellId, $"{name} tick {t.Tick}: the foot centre {foot} is {d * 1000:F1} mm on {b.Name}'s side of the portal, but the body is in {cell}");
            }
        }
        Assert.True(sideA >= scenario.Repeat && sideB >= scenario.Repeat, $"{name}: {sideA} ticks on one side, {sideB} on the other: the walk does not cross");
        Assert.True(result.MaxPenetration <= 0.001f, $"{name}: penetration {result.MaxPenetration * 1000:F2} mm");
        Assert.Equal(0, result.SpuriousChanges); // every change crosses the portal (the old quick-return rule flagged the slab's)
        var e = scenario.Expect!;
        Assert.Equal(e.FinalCell, result.FinalCell.ToString());
        Assert.InRange(result.CellChanges.Count, e.MinCellChanges ?? 0, e.MaxCellChanges ?? int.MaxValue);
        foreach (var c in e.VisitsCells ?? []) Assert.Contains(result.VisitedCells, v => v.ToString() == c);
        if (e.EndsGrounded is bool g) Assert.Equal(g, result.EndsGrounded);
        Assert.True(result.StartShift < 0.01f, $"{name}: the start was moved {result.StartShift:F3} m");
        output.WriteLine($"{name}: {inner.Cell.Id} portal {inner.Index} ({inner.Vertices} vertices), {result.CellChanges.Count} changes, {sideA}/{sideB} ticks either side");
    }

    [Fact]
    public void RandomCrossingsOfEveryDoorChangeCellExactlyAtItsPlane()
    {
        // Each door crossed 8 times from a random spot on one side to a random spot on the other and back, at a random
        // angle (up to ±0.4 m off its axis at either end) and speed (1.5–7 m/s); seeded, printed, LINTEL_HOSTILE_SEED to rerun.
        int seed = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_HOSTILE_SEED"), out var s) ? s : 22_4;
        output.WriteLine($"seed {seed} (LINTEL_HOSTILE_SEED={seed} to rerun)");
        var rng = new Random(seed);
        int crossings = 0;
        foreach (var (portal, a, b) in w.Host.PortalSides())
        {
            if (a.Description!.Contains("pane", StringComparison.Ordinal)) continue;
            var (plane, _) = PortalBetween(a, b);
            // Sideways along the portal's plane (so a spot inside a doorway slab stays between its two portals); across the
            // walk for a hatch.
            var along = Vector3.Cross(plane.Normal, Vector3.UnitZ);
            var across = Vector3.Normalize(along.LengthSquared() > 1e-4f ? along : Vector3.Cross((b.Point - a.Point) with { Z = 0 }, Vector3.UnitZ));
            for (int k = 0; k < 8; k++)
            {
                Vector3 Jitter(Vector3 p) => p + across * ((rng.NextSingle() * 2 - 1) * 0.4f);
                var from = Jitter(a.Point);
                var to = Jitter(b.Point);
                float speed = 1.5f + rng.NextSingle() * 5.5f;
                var body = new PhysicsBody(w.Graph, w.Shape);
                try
                {
                    body.Place(new Position(a.CellId, from));
                }
                catch (PlacementException)
                {
                    continue; // a jittered start inside a jamb
                }
                if (body.CellId != a.CellId || Vector3.Distance(body.Position.Origin, from) > 0.01f) continue;
                int sideB = 0;
                foreach (var goal in new[] { to, from })
                {
                    var follow = new RouteFollower([goal], a.CellId, 0.05f);
                    for (int tick = 0; tick < 150 && follow.TryNextVelocity(body, speed, out var walk); tick++)
                    {
                        body.Tick(1 / 30.0, walk);
                        var foot = body.Position.Frame.LocalToGlobal(w.Shape.Foot.Center);
                        float d = plane.Distance(foot);
                        string at = $"{portal} (seed {seed}, walk {k}, {speed:F1} m/s, {from} → {to})";
                        if (d < -Band) Assert.True(body.CellId == a.CellId, $"{at}: foot {foot} {-d * 1000:F1} mm on {a.Name}'s side, body in {body.CellId}");
                        if (d > Band)
                        {
                            Assert.True(b.CellId.IsLandCell ? body.CellId.IsLandCell : body.CellId == b.CellId, $"{at}: foot {foot} {d * 1000:F1} mm on {b.Name}'s side, body in {body.CellId}");
                            sideB++;
                        }
                        float pen = Penetration.Measure(w.Graph, body);
                        Assert.True(pen <= 0.001f, $"{at}: {pen * 1000:F2} mm into geometry at {body.Position.Origin}");
                    }
                }
                if (sideB > 0) crossings++;
            }
        }
        output.WriteLine($"{crossings} random walks crossed their door");
        Assert.True(crossings > 100, $"only {crossings} random walks crossed");
    }

    [Fact]
    public void EveryDoorHasItsWalkAndEveryPaneStopsTheBody()
    {
        var names = Directory.GetFiles(Path.Combine(AppContext.BaseDirectory, "scenarios"), "hostile-*.json").Select(Path.GetFileNameWithoutExtension).ToHashSet();
        int doors = 0, panes = 0;
        foreach (var (portal, a, b) in w.Host.PortalSides())
        {
            bool pane = a.Description!.Contains("pane", StringComparison.Ordinal);
            if (!pane)
            {
                Assert.Contains("hostile-" + portal.Replace('.', '-'), names);
                doors++;
                continue;
            }
            // Press through the window from inside for 3 s: the pane holds; nothing moves the body out of its cell.
            var scenario = new WalkScenario { Name = portal, StartPlace = a.Name, Legs = [new WalkLeg { ToPlace = b.Name, Straight = true, Ticks = 90 }] };
            var r = new WalkRunner(w.Graph, w.Manifest, w.Shape).Run(scenario, MembershipMode.Swept);
            Assert.Empty(r.CellChanges);
            Assert.True(r.MaxPenetration <= 0.001f, $"{portal}: {r.MaxPenetration * 1000:F2} mm into the pane");
            panes++;
        }
        Assert.True(doors >= 20 && panes >= 3, $"{doors} doors, {panes} panes");
    }

    [Fact]
    public void SteppingSidewaysOffTheCellarRampOntoTheFloorAboveTheHatchTakesTheFloorsCell()
    {
        // Soak seed 2, round 264 (and seed 5): a body on the ramp under the hatch, its foot centre just below the lip
        // cell, ran sideways into the lip's wall and stepped up 0.67 m onto the back room's floor. The step up came from
        // the lip's polygon, inside check_other_cells' loop over the other cells; its own transitional insert put the
        // candidate in the back room, and check_other_cells then overwrote that with the cellar it had picked before the
        // step. The body stood on the back room's floor in the cellar, 630 mm outside it, for a tick.
        var body = new PhysicsBody(w.Graph, w.Shape);
        var cellar = w.Manifest.FindPlace("house.cellar")!.CellId;
        var back = w.Manifest.FindPlace("house.back-room")!.CellId;
        body.Place(new Position(cellar, new Vector3(54.32522f, 61.63282f, 36.15389f)));
        Assert.Equal(cellar, body.CellId);
        body.Tick(1 / 30.0, new Vector3(6.412176f, 0.9424471f, 0));
        Assert.True(body.Position.Origin.Z > 36.8f, $"no step up: {body.Position.Origin}"); // it did step up onto the floor (z 36.82)
        Assert.Equal(back, body.CellId);
        Assert.True(new Lintel.Scenarios.Soak.SoakInvariants(w.Graph).OutsideDistance(body.CellId, body.Position.Frame.LocalToGlobal(w.Shape.Foot.Center)) <= 0.001f);
    }

    /// <summary>The portal the walk between two places crosses, as a plane in landblock space whose front is <paramref name="b"/>'s side.</summary>
    private (Plane Plane, (EnvCell Cell, int Index, int Vertices) Portal) PortalBetween(ManifestPlace a, ManifestPlace b)
    {
        var inside = a.CellId.IsEnvCell ? a : b;
        var other = inside == a ? b : a;
        var cell = w.Graph.GetEnvCell(inside.CellId)!;
        var middle = (a.Point + b.Point) / 2;
        var best = cell.Portals.Select((p, i) => (p, i))
            .Where(x => other.CellId.IsEnvCell ? x.p.OtherCell == other.CellId : x.p.ExitsToOutside)
            .Select(x => (x.i, Polygon: cell.Structure.PortalPolygons[x.p.PolygonIndex].Vertices.Select(cell.Frame.LocalToGlobal).ToArray()))
            .OrderBy(x => Vector3.Distance(x.Polygon.Aggregate(Vector3.Zero, (s, v) => s + v) / x.Polygon.Length, middle)).First();
        var plane = Plane.FromPolygon(best.Polygon);
        if (plane.Distance(b.Point + w.Shape.Foot.Center) < 0) plane = new Plane(-plane.Normal, -plane.D);
        return (plane, (cell, best.i, best.Polygon.Length));
    }
}
