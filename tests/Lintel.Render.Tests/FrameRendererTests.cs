using System.Numerics;
using CsCheck;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>Executing frame plans: the seal between the outside view and the cells, sources, offsets.</summary>
public class FrameRendererTests
{
    private const int W = 480, H = 270;
    private static readonly RenderOptions Flat = new() { Shading = false };
    private static readonly Vector3 RoomOrigin = new(90, 90, 0);

    private static (CellGraph Graph, EnvCell Room) RoomWorld(int sidesType = 0)
    {
        var room = Scenes.Room(Scenes.BoxRoom(sidesType: sidesType), RoomOrigin);
        var world = new TestWorld().Add(Scenes.FlatLandblock(Scenes.Block, cells: [room]));
        return (world.Graph(), room);
    }

    /// <summary>The door of the room on screen (all four corners are in front of these cameras).</summary>
    private static ScreenRegion DoorView(Camera camera, EnvCell room)
    {
        var door = room.Structure.PortalPolygons[0].Vertices.Select(v => camera.ToScreen(camera.ToCamera(room.Frame.LocalToGlobal(v)))).ToList();
        var polygon = new ScreenPolygon(door);
        if (polygon.Area < 0) polygon = new ScreenPolygon(Enumerable.Reverse(door).ToList());
        return new ScreenRegion([polygon]);
    }

    private static FramePlan IndoorPlan(Camera camera, EnvCell room, bool seenOutside = true)
    {
        var outside = seenOutside ? DoorView(camera, room) : ScreenRegion.Empty;
        var steps = new List<PlanStep>();
        if (seenOutside)
        {
            steps.Add(new PlanStep(PlanStepKind.Landscape, CellId.None, outside));
            steps.Add(new PlanStep(PlanStepKind.ClearDepth, CellId.None, outside));
        }
        steps.Add(new PlanStep(PlanStepKind.Cell, room.Id, ScreenRegion.FullScreen));
        return new FramePlan(camera, room.Id, seenOutside, outside, steps, default);
    }

    private static Vector2 Ndc(int x, int y) => new((x + 0.5f) * 2 / W - 1, 1 - (y + 0.5f) * 2 / H);

    [Fact]
    public void ViewMatrixAgreesWithCameraToCamera()
    {
        Gen.Select(Gen.Float[-180, 180], Gen.Float[-89, 89], Gen.Float[-500, 500], Gen.Float[-500, 500], Gen.Float[-50, 50]).Sample((yaw, pitch, x, y, z) =>
        {
            var camera = Scenes.Camera(new Vector3(x, y, z), yaw, pitch);
            var p = new Vector3(z, x, y);
            return Vector3.Distance(camera.ToCamera(p), Vector3.Transform(p, FrameRenderer.View(camera))) < 1e-2f;
        });
    }

    [Fact]
    public void ModelToCameraShiftsOtherLandblocksByTheirOffset()
    {
        var camera = Scenes.Camera(new Vector3(10, 20, 3), 30, -10);
        var frame = new AFrame(new Vector3(5, 6, 7), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.7f));
        var local = new Vector3(1, 2, 3);
        // The landblock one east and one south of the camera's: (+192, −192) in the camera's frame.
        var m = FrameRenderer.ModelToCamera(camera, 0x110F, frame);
        var expected = camera.ToCamera(frame.LocalToGlobal(local) + new Vector3(192, -192, 0));
        Assert.True(Vector3.Distance(expected, Vector3.Transform(local, m)) < 1e-3f);
        // The same through Camera.InLandblock.
        var there = camera.InLandblock(0x110F);
        Assert.True(Vector3.Distance(there.ToCamera(frame.LocalToGlobal(local)), Vector3.Transform(local, m)) < 1e-3f);
    }

    [Fact]
    public void FromInsideTheOutsideShowsOnlyThroughTheDoor()
    {
        var (graph, room) = RoomWorld();
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 1.7f), yaw: 5, pitch: 5, aspect: (float)W / H);
        var plan = IndoorPlan(camera, room);
        var frame = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat);

        Assert.Empty(frame.Problems);
        int outsidePixels = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                var source = frame.SourceAt(x, y);
                bool inDoor = plan.OutsideView.Contains(Ndc(x, y));
                Assert.NotEqual(PixelSource.Clear, source); // sealed: no hole anywhere
                if (source is PixelSource.Sky or PixelSource.Terrain)
                {
                    outsidePixels++;
                    Assert.True(inDoor || NearEdge(plan.OutsideView, x, y), $"outdoor pixel ({x}, {y}) outside the door's view");
                }
                else
                {
                    Assert.Equal(PixelSource.Cell, source);
                    Assert.Equal(room.Id.Value, frame.CellAt(x, y));
                    Assert.True(!inDoor || NearEdge(plan.OutsideView, x, y), $"cell pixel ({x}, {y}) inside the door's view");
                }
                if (source == PixelSource.Sky) Assert.True(SkyGradient.IsSkyBlue(frame.ColorAt(x, y)), $"sky pixel ({x}, {y}) is {frame.ColorAt(x, y)}");
            }
        }
        Assert.True(outsidePixels > 1000, $"only {outsidePixels} outdoor pixels");
        Assert.True(frame.Count(PixelSource.Sky) > 0 && frame.Count(PixelSource.Terrain) > 0);
        // Walls, floor and ceiling keep their exact colours without shading.
        var colours = new HashSet<Rgba>();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (frame.SourceAt(x, y) == PixelSource.Cell) colours.Add(frame.ColorAt(x, y));
        Assert.Equal(new HashSet<Rgba> { Scenes.Floor, Scenes.Wall, Scenes.Ceiling }, colours);
    }

    [Fact]
    public void ADungeonPlanDrawsNoSkyOrTerrain()
    {
        var (graph, room) = RoomWorld();
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 1.7f), aspect: (float)W / H);
        var frame = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(IndoorPlan(camera, room, seenOutside: false), W, H, Flat);
        Assert.Equal(0, frame.Count(PixelSource.Sky));
        Assert.Equal(0, frame.Count(PixelSource.Terrain));
        // Nothing is drawn in the door: the renderer adds nothing the plan does not ask for.
        var door = DoorView(camera, room).Polygons[0].Vertices;
        var centre = door.Aggregate(Vector2.Zero, (s, v) => s + v) / door.Count;
        int cx = (int)((centre.X + 1) / 2 * W), cy = (int)((1 - centre.Y) / 2 * H);
        Assert.Equal(PixelSource.Clear, frame.SourceAt(cx, cy));
        Assert.Equal(Rgba.Magenta, frame.ColorAt(cx, cy));
    }

    [Fact]
    public void CellStepIsClippedToItsRegion()
    {
        var (graph, room) = RoomWorld();
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 1.7f), aspect: (float)W / H);
        var strip = new ScreenRegion([new ScreenPolygon([new(-0.2f, -1), new(0.3f, -1), new(0.3f, 1), new(-0.2f, 1)])]);
        var plan = new FramePlan(camera, room.Id, false, ScreenRegion.Empty, [new PlanStep(PlanStepKind.Cell, room.Id, strip)], default);
        var frame = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat);
        var door = DoorView(camera, room);
        int drawn = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                bool cell = frame.SourceAt(x, y) == PixelSource.Cell;
                if (NearEdge(strip, x, y) || NearEdge(door, x, y)) continue;
                // Inside the strip everything but the door opening is the room; outside it nothing is.
                Assert.Equal(strip.Contains(Ndc(x, y)) && !door.Contains(Ndc(x, y)), cell);
                if (cell) drawn++;
            }
        }
        Assert.True(drawn > 1000);
    }

    [Fact]
    public void OutdoorsTheLandscapeHasSkyTerrainAndBuildingShells()
    {
        var shell = Scenes.Box(0x01000001, new Vector3(10, 10, 6), 0x08000010);
        var model = new BuildingModel(shell.Id, null, shell);
        var building = new Building(0, shell.Id, new AFrame(new Vector3(96, 120, 0), Quaternion.Identity), model, [], CellId.LandCell(0x10, 0x10, 4, 5), 0);
        var graph = new TestWorld().Add(Scenes.FlatLandblock(Scenes.Block, buildings: [building])).Graph();
        var camera = Scenes.Camera(new Vector3(96, 80, 2), aspect: (float)W / H);
        var plan = new FramePlan(camera, CellId.LandCell(0x10, 0x10, 4, 3), true, ScreenRegion.FullScreen,
            [new PlanStep(PlanStepKind.Landscape, CellId.None, ScreenRegion.FullScreen)], default);
        var materials = new SolidMaterialSource().Add(0x08000010, new Rgba(120, 60, 30));
        var frame = new FrameRenderer(graph, materials).Render(plan, W, H, Flat);

        Assert.Equal(0, frame.Count(PixelSource.Clear));
        Assert.Equal(PixelSource.BuildingExterior, frame.SourceAt(W / 2, H / 2 - 5));
        Assert.Equal(new Rgba(120, 60, 30), frame.ColorAt(W / 2, H / 2 - 5));
        Assert.Equal(PixelSource.Sky, frame.SourceAt(5, 5));
        Assert.Equal(PixelSource.Terrain, frame.SourceAt(5, H - 5));
        Assert.Equal(TerrainPalette.Default.For(Lintel.Dat.Records.TerrainWord.Make(0, 1, 0)), frame.ColorAt(5, H - 5));
    }

    [Fact]
    public void NeighbourLandblocksAreDrawnInPlace()
    {
        // Standing near the north edge of 0x1010 looking north: the ground ahead belongs to 0x1011.
        var camera = Scenes.Camera(new Vector3(96, 186, 3), pitch: -10, aspect: (float)W / H);
        var plan = new FramePlan(camera, CellId.LandCell(0x10, 0x10, 4, 7), true, ScreenRegion.FullScreen,
            [new PlanStep(PlanStepKind.Landscape, CellId.None, ScreenRegion.FullScreen)], default);
        var near = Scenes.FlatLandblock(0x1010, type: 1);
        var north = Scenes.FlatLandblock(0x1011, type: 15);
        var frame = new FrameRenderer(new TestWorld().Add(near).Add(north).Graph(), new SolidMaterialSource()).Render(plan, W, H, Flat);

        // A pixel whose ray meets the ground 30 m ahead (y = 216, inside 0x1011).
        int y = Enumerable.Range(0, H).First(py =>
        {
            var d = Rays.Through(camera, W / 2, py, W, H);
            return d.Z < 0 && camera.Eye.Y + d.Y * (-camera.Eye.Z / d.Z) < 220;
        });
        Assert.Equal(PixelSource.Terrain, frame.SourceAt(W / 2, y));
        Assert.Equal(TerrainPalette.Default.For(Lintel.Dat.Records.TerrainWord.Make(0, 15, 0)), frame.ColorAt(W / 2, y));
        Assert.Equal(TerrainPalette.Default.For(Lintel.Dat.Records.TerrainWord.Make(0, 1, 0)), frame.ColorAt(W / 2, H - 1));

        // Without the neighbour there is only sky there.
        var alone = new FrameRenderer(new TestWorld().Add(near).Graph(), new SolidMaterialSource()).Render(plan, W, H, Flat);
        Assert.Equal(PixelSource.Sky, alone.SourceAt(W / 2, y));
    }

    [Fact]
    public void ACellOfAnotherLandblockIsOffsetIntoTheCameraFrame()
    {
        // The room lives in 0x1010; the camera stands in 0x1110 (one block east) at the same place minus 192 in x.
        var (graph, room) = RoomWorld();
        var inside = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 1.7f), aspect: (float)W / H);
        var east = inside.InLandblock(0x1110);
        var renderer = new FrameRenderer(graph, Scenes.RoomMaterials());
        var a = renderer.Render(IndoorPlan(inside, room, seenOutside: false), W, H, Flat);
        var b = renderer.Render(IndoorPlan(east, room, seenOutside: false), W, H, Flat);
        Assert.True(ImageComparison.Compare(a.Color, b.Color, new ImageComparisonOptions { ChannelTolerance = 0, MaxDifferingFraction = 0.001 }).Passed);
        Assert.Equal(a.Count(PixelSource.Cell), b.Count(PixelSource.Cell), (double)W * H / 1000);
    }

    [Fact]
    public void CellStaticsAreDrawnAsPartOfTheirCell()
    {
        // A 1 m crate in the middle of the room (static frames are landblock-local, like the cell's).
        var crate = Scenes.Box(0x01000050, new Vector3(1, 1, 1), 0x08000050);
        var room = Scenes.Room(Scenes.BoxRoom(), RoomOrigin, statics: [new StaticObject(crate.Id, new AFrame(RoomOrigin + new Vector3(4, 6, 0), Quaternion.Identity))]);
        var graph = new TestWorld().Add(Scenes.FlatLandblock(Scenes.Block, cells: [room])).Graph();
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 0.5f), aspect: (float)W / H);
        var plan = new PView(graph).BuildFrame(camera, room.Id); // the plan lists the cell's statics in its step
        Assert.Contains(plan.Steps, s => s.Cell == room.Id && s.Objects.Any(o => o.ModelId == crate.Id && o.Kind == CellObjectKind.Static));
        var materials = Scenes.RoomMaterials().Add(0x08000050, new Rgba(20, 20, 200));

        var withStatics = new FrameRenderer(graph, materials, new TestModels(crate)).Render(plan, W, H, Flat);
        Assert.Equal(new Rgba(20, 20, 200), withStatics.ColorAt(W / 2, H / 2));
        Assert.Equal(PixelSource.Cell, withStatics.SourceAt(W / 2, H / 2));
        Assert.Equal(room.Id.Value, withStatics.CellAt(W / 2, H / 2));
        Assert.Equal(3.5f, withStatics.Depth[H / 2 * W + W / 2], 2);

        var without = new FrameRenderer(graph, materials).Render(plan, W, H, Flat);
        // Without a model source the ray runs on through the door, to what the plan draws there.
        Assert.NotEqual(PixelSource.Cell, without.SourceAt(W / 2, H / 2));
        Assert.NotEqual(new Rgba(20, 20, 200), without.ColorAt(W / 2, H / 2));
    }

    [Fact]
    public void MissingCellsAreReportedNotThrown()
    {
        var (graph, _) = RoomWorld();
        var camera = Scenes.Camera(RoomOrigin, aspect: (float)W / H);
        var ghost = CellId.FromParts(0x10, 0x10, 0x0177);
        var plan = new FramePlan(camera, ghost, false, ScreenRegion.Empty, [new PlanStep(PlanStepKind.Cell, ghost, ScreenRegion.FullScreen)], default);
        var frame = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat);
        Assert.Single(frame.Problems);
        Assert.Equal(W * H, frame.Count(PixelSource.Clear));
    }

    [Fact]
    public void OverlayOutlinesRegionsWithoutTouchingSources()
    {
        var (graph, room) = RoomWorld();
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, 2, 1.7f), aspect: (float)W / H);
        var plan = IndoorPlan(camera, room);
        var plain = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat);
        var overlaid = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat with { Overlay = true });
        Assert.Equal(plain.Source, overlaid.Source);
        Assert.Equal(plain.CellIds, overlaid.CellIds);
        var cmp = ImageComparison.Compare(plain.Color, overlaid.Color, new ImageComparisonOptions { ChannelTolerance = 0, MaxDifferingFraction = 0 });
        Assert.False(cmp.Passed);
        int cyan = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (overlaid.ColorAt(x, y) == OverlayPainter.OutsideViewColor) cyan++;
        Assert.True(cyan > 50, $"{cyan} outline pixels");
    }

    [Fact]
    public void OneSidedWallsAreCulledFromBehindTwoSidedAreNot()
    {
        // From outside the room, south of it and looking north: the south wall's back faces the camera.
        var camera = Scenes.Camera(RoomOrigin + new Vector3(4, -6, 3.5f), aspect: (float)W / H);
        foreach (var (sides, visible) in new[] { (0, false), (1, true) })
        {
            var (graph, room) = RoomWorld(sides);
            var plan = new FramePlan(camera, room.Id, false, ScreenRegion.Empty, [new PlanStep(PlanStepKind.Cell, room.Id, ScreenRegion.FullScreen)], default);
            var frame = new FrameRenderer(graph, Scenes.RoomMaterials()).Render(plan, W, H, Flat);
            // The centre ray meets the back of the south wall 6 m ahead, then the north wall's lintel 16 m ahead.
            Assert.Equal(PixelSource.Cell, frame.SourceAt(W / 2, H / 2));
            Assert.Equal(Scenes.Wall, frame.ColorAt(W / 2, H / 2));
            Assert.Equal(visible ? 6f : 16f, frame.Depth[H / 2 * W + W / 2], 2);
        }
    }

    private static bool NearEdge(ScreenRegion region, int x, int y)
    {
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++)
                if (region.Contains(Ndc(x + dx, y + dy)) != region.Contains(Ndc(x, y))) return true;
        return false;
    }
}
