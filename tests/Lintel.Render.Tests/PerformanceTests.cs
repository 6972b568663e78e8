using System.Diagnostics;
using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Terrain;
using Xunit;
using Xunit.Abstractions;
using EnvCell = Lintel.World.Cells.EnvCell;

namespace Lintel.Render.Tests;

/// <summary>Full-size frames of a 3×3-landblock scene: timing, plus preview PNGs for a human to look at.</summary>
public class PerformanceTests(ITestOutputHelper output)
{
    private const int W = 960, H = 540;

    /// <summary>Where preview images go (kept after the run so they can be inspected).</summary>
    public static string PreviewDirectory => Path.Combine(Path.GetTempPath(), "lintel-render-preview");

    private static float Hill(int gx, int gy) => 6 * MathF.Sin(gx * 0.35f) * MathF.Cos(gy * 0.27f) + 3 * MathF.Sin((gx + gy) * 0.9f);

    private static Landblock HillyLandblock(byte bx, byte by, IReadOnlyList<Building> buildings, IEnumerable<EnvCell> cells)
    {
        var id = CellId.FromParts(bx, by, CellId.LandBlockPart);
        var heights = new float[81];
        var words = new ushort[81];
        for (int vx = 0; vx < 9; vx++)
            for (int vy = 0; vy < 9; vy++)
            {
                int gx = bx * 8 + vx, gy = by * 8 + vy;
                // Flat around the room so the floor is not buried.
                bool pad = bx == 0x10 && by == 0x10 && vx is >= 3 and <= 5 && vy is >= 3 and <= 5;
                heights[vx * 9 + vy] = pad ? 0 : Hill(gx, gy);
                int type = ((gx * 7 + gy * 3) % 5) switch { 0 => 1, 1 => 3, 2 => 9, 3 => 7, _ => 4 };
                words[vx * 9 + vy] = TerrainWord.Make(vx == 4 ? 1 : 0, type, 0);
            }
        var terrain = LandblockTerrain.FromHeights(id, heights, words);
        var landCells = new LandCell[64];
        for (int cx = 0; cx < 8; cx++)
            for (int cy = 0; cy < 8; cy++)
            {
                var (a, b) = terrain.CellTriangles(cx, cy);
                landCells[cx * 8 + cy] = new LandCell(CellId.LandCell(bx, by, cx, cy), a, b, null);
            }
        return new Landblock(id.Landblock, terrain, landCells, cells, buildings, []);
    }

    private static (CellGraph Graph, EnvCell Room, SolidMaterialSource Materials) Scene()
    {
        var room = Scenes.Room(Scenes.BoxRoom(), new Vector3(90, 90, 0));
        var world = new TestWorld();
        var materials = Scenes.RoomMaterials();
        for (byte bx = 0x0F; bx <= 0x11; bx++)
        {
            for (byte by = 0x0F; by <= 0x11; by++)
            {
                var buildings = new List<Building>();
                for (int i = 0; i < 6; i++)
                {
                    uint surface = 0x08000100u + (uint)i;
                    var shell = Scenes.Box(0x01000100u + (uint)i, new Vector3(8 + i, 6 + i, 5 + i), surface);
                    var at = new Vector3(20 + 28 * i, 30 + 25 * (i % 3) + (bx - 0x10) * 40, 0);
                    if (bx == 0x10 && by == 0x10 && Vector2.Distance(new(at.X, at.Y), new(94, 95)) < 25) continue;
                    buildings.Add(new Building(i, shell.Id, new AFrame(at, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.3f * i)), new BuildingModel(shell.Id, null, shell), [],
                        World.LandDefs.GetOutsideCellId(CellId.FromParts(bx, by, 0xFFFF), at), 0));
                }
                world.Add(HillyLandblock(bx, by, buildings, bx == 0x10 && by == 0x10 ? [room] : []));
            }
        }
        return (world.Graph(), room, materials);
    }

    private static FramePlan Outdoor(Camera camera) =>
        new(camera, CellId.LandCell(0x10, 0x10, 3, 1), true, ScreenRegion.FullScreen, [new PlanStep(PlanStepKind.Landscape, CellId.None, ScreenRegion.FullScreen)], default);

    private static FramePlan Indoor(Camera camera, EnvCell room)
    {
        var door = room.Structure.PortalPolygons[0].Vertices.Select(v => camera.ToScreen(camera.ToCamera(room.Frame.LocalToGlobal(v)))).ToList();
        var polygon = new ScreenPolygon(door);
        if (polygon.Area < 0) polygon = new ScreenPolygon(Enumerable.Reverse(door).ToList());
        var outside = new ScreenRegion([polygon]);
        return new FramePlan(camera, room.Id, true, outside,
            [new PlanStep(PlanStepKind.Landscape, CellId.None, outside), new PlanStep(PlanStepKind.ClearDepth, CellId.None, outside), new PlanStep(PlanStepKind.Cell, room.Id, ScreenRegion.FullScreen)], default);
    }

    [Fact]
    public void FullSizeFramesRenderWellUnderASecond()
    {
        var (graph, room, materials) = Scene();
        var outdoor = Outdoor(Scenes.Camera(new Vector3(94, 40, 12), yaw: 10, pitch: -8, aspect: (float)W / H));
        var indoor = Indoor(Scenes.Camera(new Vector3(93.5f, 91.5f, 1.6f), yaw: 8, pitch: 4, fov: 70, aspect: (float)W / H), room);
        var renderer = new FrameRenderer(graph, materials);
        var options = new RenderOptions { Overlay = false };

        foreach (var (name, plan) in new[] { ("outdoor", outdoor), ("indoor", indoor) })
        {
            var frame = renderer.Render(plan, W, H, options); // warm-up: meshes, JIT
            Assert.Empty(frame.Problems);
            Assert.Equal(0, frame.Count(PixelSource.Clear));
            // The best of several runs: the machine may be shared, and the minimum is the renderer's own cost.
            double ms = double.MaxValue, total = 0;
            const int runs = 8;
            for (int i = 0; i < runs; i++)
            {
                var watch = Stopwatch.StartNew();
                renderer.Render(plan, W, H, options);
                ms = Math.Min(ms, watch.Elapsed.TotalMilliseconds);
                total += watch.Elapsed.TotalMilliseconds;
            }
            output.WriteLine($"{name}: best {ms:F1} ms, mean {total / runs:F1} ms per {W}×{H} frame");
            Assert.True(ms < 1000, $"{name} frame took {ms:F0} ms");

            PngFile.Write(Path.Combine(PreviewDirectory, $"{name}.png"), frame.Color);
            var overlaid = renderer.Render(plan, W, H, options with { Overlay = true });
            PngFile.Write(Path.Combine(PreviewDirectory, $"{name}-overlay.png"), overlaid.Color);
        }

        // Textured walls, bilinear: for the eye (checker squares must stay square and straight).
        var textured = new SolidMaterialSource()
            .Add(Scenes.FloorSurface, Material.Textured(Checker(new Rgba(180, 60, 50), new Rgba(90, 30, 25))))
            .Add(Scenes.WallSurface, Material.Textured(Checker(new Rgba(70, 170, 70), new Rgba(30, 90, 30))))
            .Add(Scenes.CeilingSurface, Material.Textured(Checker(new Rgba(200, 200, 80), new Rgba(120, 120, 40))));
        var texturedFrame = new FrameRenderer(graph, textured).Render(indoor, W, H, options with { Filter = TextureFilter.Bilinear });
        PngFile.Write(Path.Combine(PreviewDirectory, "indoor-textured.png"), texturedFrame.Color);
    }

    private static Lintel.Dat.Textures.RgbaImage Checker(Rgba a, Rgba b)
    {
        var image = new Lintel.Dat.Textures.RgbaImage(8, 8);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++)
            {
                var c = ((x / 4) + (y / 4)) % 2 == 0 ? a : b;
                image.SetPixel(x, y, c.R, c.G, c.B, 255);
            }
        return image;
    }
}
