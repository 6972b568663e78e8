using System.Numerics;
using Lintel.Samples;
using Lintel.World;
using Xunit;

namespace Lintel.Visibility.Tests;

/// <summary>A built-once world: the room line building and a sealed dungeon in one landblock.</summary>
public sealed class LineWorld : IDisposable
{
    public const ushort Block = 0xA9B4;

    private readonly TempWorld _world;

    public LineWorld()
    {
        var line = AuthoredWorlds.RoomLine(Block);
        var dungeon = AuthoredWorlds.SealedDungeon(Block, firstCellPart: (ushort)(0x0100 + line.Cells.Count));
        _world = new TempWorld(Block, (x, y) => 0, line, dungeon);
        A = new CellId(line.CellId("a"));
        B = new CellId(line.CellId("b"));
        C = new CellId(line.CellId("c"));
        R1 = new CellId(dungeon.CellId("r1"));
        R2 = new CellId(dungeon.CellId("r2"));
    }

    public CellGraph Graph => _world.Graph;
    public CellId A { get; }
    public CellId B { get; }
    public CellId C { get; }
    public CellId R1 { get; }
    public CellId R2 { get; }

    public static Camera Cam(float x, float y, float z, float yaw, float pitch = 0) => new(Block, new Vector3(x, y, z), yaw, pitch, 70, 16f / 9);

    public void Dispose() => _world.Dispose();
}

public class PViewTests : IClassFixture<LineWorld>
{
    private readonly LineWorld _w;

    public PViewTests(LineWorld w) => _w = w;

    [Fact]
    public void LookingThroughTwoDoorwaysSeesTheFarRoomClippedToBoth()
    {
        var pv = new PView(_w.Graph);
        var plan = pv.BuildFrame(LineWorld.Cam(99, 100, 1.6f, 0), _w.A);
        Assert.Equal(_w.A, plan.Root);
        Assert.Equal([_w.A, _w.B, _w.C], plan.VisibleCells.ToArray());
        var regionB = plan.Steps.Single(s => s.Cell == _w.B).Region;
        var regionC = plan.Steps.Single(s => s.Cell == _w.C).Region;
        Assert.False(regionC.IsEmpty);
        // Every vertex of the far room's view lies inside the near doorway's view (the intersection of both portals).
        foreach (var poly in regionC.Polygons)
            foreach (var v in poly.Vertices)
                Assert.True(Inside(regionB, v), $"{v} of room c's view lies outside room b's view");
        Assert.True(Area(regionC) < Area(regionB));
    }

    [Fact]
    public void FromInsideLookingAtTheStreetDoorTheLandscapeIsDrawnThroughIt()
    {
        var pv = new PView(_w.Graph);
        var plan = pv.BuildFrame(LineWorld.Cam(99, 102, 1.6f, 180), _w.A);
        Assert.True(plan.LandscapeDrawn);
        Assert.False(plan.OutsideView.IsEmpty);
        Assert.Equal(PlanStepKind.Landscape, plan.Steps[0].Kind);
        Assert.Equal(PlanStepKind.ClearDepth, plan.Steps[1].Kind);
        Assert.True(Area(plan.OutsideView) < 1.5f, "the outside view is the doorway, not the screen");
    }

    [Fact]
    public void FacingAwayFromEveryExitTheLandscapeIsNotDrawn()
    {
        var pv = new PView(_w.Graph);
        var plan = pv.BuildFrame(LineWorld.Cam(99, 101, 1.6f, 0), _w.A);
        Assert.False(plan.LandscapeDrawn);
        Assert.True(plan.OutsideView.IsEmpty);
    }

    [Fact]
    public void InASealedDungeonTheLandscapeIsNeverRequested()
    {
        var pv = new PView(_w.Graph);
        var r1 = _w.Graph.GetEnvCell(_w.R1)!;
        Assert.False(r1.SeenOutside);
        for (int yaw = 0; yaw < 360; yaw += 30)
        {
            var plan = pv.BuildFrame(LineWorld.Cam(1100, 43, 1.6f, yaw), _w.R1);
            Assert.False(plan.LandscapeDrawn);
            Assert.DoesNotContain(plan.Steps, s => s.Kind == PlanStepKind.Landscape);
        }
        var north = pv.BuildFrame(LineWorld.Cam(1100, 41, 1.6f, 0), _w.R1);
        Assert.Contains(_w.R2, north.VisibleCells);
    }

    [Fact]
    public void FromTheStreetTheInteriorIsDrawnThroughTheDoor()
    {
        var pv = new PView(_w.Graph);
        var street = LandDefs.GetOutsideCellId(new CellId(0xA9B4FFFF), new Vector3(99, 93, 0));
        var plan = pv.BuildFrame(LineWorld.Cam(99, 93, 1.6f, 0), street);
        Assert.True(plan.LandscapeDrawn);
        Assert.Contains(_w.A, plan.VisibleCells);
        var door = plan.Steps.First(s => s.Kind == PlanStepKind.ClearDepth).Region;
        foreach (var step in plan.Steps.Where(s => s.Kind == PlanStepKind.Cell))
            foreach (var poly in step.Region.Polygons)
                foreach (var v in poly.Vertices)
                    Assert.True(Inside(door, v), "interior drawn outside the door");
        // Facing away, no interior.
        var away = pv.BuildFrame(LineWorld.Cam(99, 93, 1.6f, 180), street);
        Assert.Empty(away.VisibleCells);
    }

    [Fact]
    public void TheVisibleSetStaysWithinTheRootsStabList()
    {
        var pv = new PView(_w.Graph);
        var rng = new Random(5);
        for (int i = 0; i < 500; i++)
        {
            var cam = LineWorld.Cam(97.5f + rng.NextSingle() * 3, 99.5f + rng.NextSingle() * 3, 0.5f + rng.NextSingle() * 2, rng.NextSingle() * 360, rng.NextSingle() * 60 - 30);
            var plan = pv.BuildFrame(cam, _w.A);
            var root = _w.Graph.GetEnvCell(_w.A)!;
            Assert.All(plan.VisibleCells, c => Assert.True(c == root.Id || root.StabListContains(c)));
            Assert.Equal(_w.A, plan.VisibleCells.First());
        }
    }

    [Fact]
    public void TraversalsAllocateNothingOnceWarm()
    {
        var pv = new PView(_w.Graph);
        var root = _w.Graph.GetEnvCell(_w.A)!;
        var cam = LineWorld.Cam(99, 100, 1.6f, 0);
        for (int i = 0; i < 50; i++) pv.ConstructView(cam, root);
        ThreadAllocations.AssertNoneInEachStep(360, i => pv.ConstructView(cam with { YawDegrees = i }, root));
        Assert.True(pv.VisibleCount >= 1);
    }

    private static bool Inside(ScreenRegion region, Vector2 v)
    {
        foreach (var p in region.Polygons)
        {
            bool inside = true;
            for (int i = 0; i < p.Vertices.Count && inside; i++)
            {
                var a = p.Vertices[i];
                var b = p.Vertices[(i + 1) % p.Vertices.Count];
                if ((b.X - a.X) * (v.Y - a.Y) - (b.Y - a.Y) * (v.X - a.X) < -1e-4f) inside = false;
            }
            if (inside) return true;
        }
        return false;
    }

    private static float Area(ScreenRegion r) => r.Polygons.Sum(p => p.Area);
}

public class PViewConservativeTests : IClassFixture<LineWorld>
{
    private readonly LineWorld _w;

    public PViewConservativeTests(LineWorld w) => _w = w;

    /// <summary>No cell a ray through the real portal polygons reaches is missing from the PView set, and an exit a ray leaves through means the landscape is drawn.</summary>
    [Fact]
    public void EveryCellARayCanSeeIsInThePViewSet()
    {
        var pv = new PView(_w.Graph);
        var rng = new Random(1234);
        var reached = new List<CellId>();
        int poses = 0, rays = 0;
        var rooms = new[] { (_w.A, 99f, 101f), (_w.B, 99f, 105f), (_w.C, 99f, 109f) };
        for (int i = 0; i < 10_000; i++)
        {
            var (cell, cx, cy) = rooms[i % rooms.Length];
            var eye = new Vector3(cx + (rng.NextSingle() * 3 - 1.5f), cy + (rng.NextSingle() * 3 - 1.5f), 0.3f + rng.NextSingle() * 2.4f);
            var cam = LineWorld.Cam(eye.X, eye.Y, eye.Z, rng.NextSingle() * 360, rng.NextSingle() * 120 - 60);
            var root = _w.Graph.GetEnvCell(cell)!;
            if (!root.PointInCell(eye)) continue;
            var plan = pv.BuildFrame(cam, cell);
            var visible = plan.VisibleCells.ToHashSet();
            poses++;
            for (int r = 0; r < 12; r++)
            {
                reached.Clear();
                PortalRays.Cast(_w.Graph, root, eye, PortalRays.RandomViewRay(cam, rng), reached, out bool outside);
                rays++;
                foreach (var c in reached) Assert.True(visible.Contains(c), $"pose {i}: a ray reaches {c} but PView from {cell} at {eye} did not list it");
                if (outside) Assert.True(plan.LandscapeDrawn, $"pose {i}: a ray leaves through an exit but the landscape is not drawn");
            }
        }
        Assert.True(poses > 9_000 && rays > 100_000, $"{poses} poses, {rays} rays");
    }
}

public class PViewInputTests : IClassFixture<LineWorld>
{
    private readonly LineWorld _w;

    public PViewInputTests(LineWorld w) => _w = w;

    [Fact]
    public void BadCamerasAndUnknownCellsAreRefused()
    {
        var pv = new PView(_w.Graph);
        Assert.Throws<ArgumentException>(() => pv.BuildFrame(LineWorld.Cam(float.NaN, 100, 1.6f, 0), _w.A));
        Assert.Throws<ArgumentException>(() => pv.BuildFrame(LineWorld.Cam(99, 100, 1.6f, 0) with { FovYDegrees = 0 }, _w.A));
        Assert.Throws<ArgumentException>(() => pv.BuildFrame(LineWorld.Cam(99, 100, 1.6f, 0) with { Aspect = -1 }, _w.A));
        Assert.Throws<ArgumentException>(() => pv.BuildFrame(LineWorld.Cam(99, 100, 1.6f, 0), new CellId(0xA9B40FFF)));
    }
}
