using System.Numerics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>The seed's D16 tests 6–8 and more, on rendered frames of the sample world.</summary>
public class RenderConformanceTests : IClassFixture<SampleWorldFixture>
{
    private const int W = 480, H = 270;
    private readonly SampleWorldFixture _w;

    public RenderConformanceTests(SampleWorldFixture w) => _w = w;

    private static Vector2 Ndc(int x, int y) => new((x + 0.5f) / W * 2 - 1, 1 - (y + 0.5f) / H * 2);

    /// <summary>True when the pixel's centre, or a neighbour within <paramref name="slack"/> pixels, is inside the region (edge pixels are shared).</summary>
    private static bool NearRegion(ScreenRegion r, int x, int y, int slack)
    {
        for (int dy = -slack; dy <= slack; dy++)
            for (int dx = -slack; dx <= slack; dx++)
                if (r.Contains(Ndc(x + dx, y + dy))) return true;
        return false;
    }

    private static bool AllNear(ScreenRegion r, int x, int y, int m)
    {
        for (int dy = -m; dy <= m; dy++)
            for (int dx = -m; dx <= m; dx++)
                if (!r.Contains(Ndc(x + dx, y + dy))) return false;
        return true;
    }

    [Fact]
    public void FromInsideTheDoorShowsTheLandscapeClippedExactlyToIt()
    {
        var (plan, frame) = _w.Render("cottage-door-from-inside", W, H);
        Assert.True(plan.Root.IsEnvCell);
        Assert.True(plan.LandscapeDrawn);
        Assert.False(plan.OutsideView.IsEmpty);
        int inside = 0, skyOrTerrain = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                var src = frame.SourceAt(x, y);
                if (src is PixelSource.Sky or PixelSource.Terrain or PixelSource.BuildingExterior)
                {
                    skyOrTerrain++;
                    Assert.True(NearRegion(plan.OutsideView, x, y, 1), $"landscape pixel ({x},{y}) outside the doorway's outside view");
                }
                if (AllNear(plan.OutsideView, x, y, 2))
                {
                    inside++;
                    Assert.NotEqual(PixelSource.Clear, src);
                }
            }
        }
        Assert.True(inside > 500, "the doorway covers a real part of the frame");
        Assert.True(skyOrTerrain > 500, "sky and terrain show through the door");
        Assert.Equal(0, frame.Count(PixelSource.Clear)); // walls, floor and ceiling sealed: no hole anywhere
    }

    [Fact]
    public void InTheDungeonNoSkyOrTerrainIsEverDrawn()
    {
        var (camera, root) = _w.View("dungeon-hall", (float)W / H);
        var pv = new PView(_w.Graph);
        var renderer = new FrameRenderer(_w.Graph, _w.Assets);
        for (int yaw = 0; yaw < 360; yaw += 45)
        {
            var plan = pv.BuildFrame(camera with { YawDegrees = yaw }, root);
            Assert.False(plan.LandscapeDrawn);
            Assert.DoesNotContain(plan.Steps, s => s.Kind == PlanStepKind.Landscape);
            var frame = renderer.Render(plan, W, H);
            Assert.Equal(0, frame.Count(PixelSource.Sky));
            Assert.Equal(0, frame.Count(PixelSource.Terrain));
        }
    }

    [Fact]
    public void FromTheStreetTheInteriorIsDrawnThroughTheDoorAndOnlyThere()
    {
        var (plan, frame) = _w.Render("cottage-door-from-street", W, H);
        Assert.True(plan.Root.IsLandCell);
        Assert.Contains(new CellId(0xA9B40100), plan.VisibleCells);
        var doors = plan.Steps.Where(s => s.Kind == PlanStepKind.ClearDepth).Select(s => s.Region).ToList();
        Assert.NotEmpty(doors);
        int cellPixels = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (frame.SourceAt(x, y) == PixelSource.Cell)
                {
                    cellPixels++;
                    Assert.True(doors.Any(d => NearRegion(d, x, y, 1)), $"interior pixel ({x},{y}) outside every door");
                }
        Assert.True(cellPixels > 200, "the interior is visible through the door");
    }

    [Fact]
    public void ThroughTwoDoorwaysTheFarRoomLiesInsideBoth()
    {
        var (camera, root) = _w.View("inn-two-doorways");
        var plan = new PView(_w.Graph).BuildFrame(camera, root);
        var cells = plan.Steps.Where(s => s.Kind == PlanStepKind.Cell).ToList();
        var room2 = cells.Single(s => s.Cell == new CellId(0xA9B40106)).Region;
        var room3 = cells.Single(s => s.Cell == new CellId(0xA9B40107)).Region;
        Assert.False(room3.IsEmpty);
        foreach (var poly in room3.Polygons)
            foreach (var v in poly.Vertices)
                Assert.True(room2.Polygons.Any(p => Inside(p, v)), $"room 3's view vertex {v} lies outside the first doorway's view");
        Assert.True(room3.Polygons.Sum(p => p.Area) < room2.Polygons.Sum(p => p.Area));
    }

    private static bool Inside(ScreenPolygon p, Vector2 v)
    {
        for (int i = 0; i < p.Vertices.Count; i++)
        {
            var a = p.Vertices[i];
            var b = p.Vertices[(i + 1) % p.Vertices.Count];
            if ((b.X - a.X) * (v.Y - a.Y) - (b.Y - a.Y) * (v.X - a.X) < -1e-4f) return false;
        }
        return true;
    }

    [Fact]
    public void TheLandscapeDrawsTheGeneratedSceneryAtItsPlaceAndScale()
    {
        var (camera, root) = _w.View("grove-from-street", (float)W / H);
        var plan = new PView(_w.Graph).BuildFrame(camera, root);
        var with = new FrameRenderer(_w.Graph, _w.Assets).Render(plan, W, H);
        var without = new FrameRenderer(_w.Graph, _w.Assets).Render(plan, W, H, RenderOptions.Default with { CellStatics = false });
        Assert.Empty(with.Problems);
        int Objects(RenderedFrame f) => f.Source.Count(s => s == PixelSource.BuildingExterior);
        Assert.Equal(0, Objects(without)); // no building in view: every object pixel is scenery
        Assert.True(Objects(with) > 300, $"{Objects(with)} scenery pixels");
        // The nearest tree in view: its trunk, a third of the way up, is drawn as an object where it projects.
        var block = _w.Graph.GetLandblock(camera.Landblock)!;
        var tree = block.Scenery.Where(o => o.ModelId == 0x02000101 && Vector3.Dot(o.Frame.Origin - camera.Eye, camera.Forward) > 1)
            .MinBy(o => Vector3.Distance(o.Frame.Origin, camera.Eye));
        var onScreen = camera.ToScreen(camera.ToCamera(tree.Frame.Origin + new Vector3(0, 0, 0.8f * tree.Scale)));
        int px = (int)((onScreen.X + 1) / 2 * W), py = (int)((1 - onScreen.Y) / 2 * H);
        Assert.Equal(PixelSource.BuildingExterior, with.SourceAt(px, py));
        Assert.Equal(PixelSource.Terrain, without.SourceAt(px, py));
    }
}
