using System.Numerics;
using CsCheck;
using Lintel.Dat.Textures;
using Lintel.Visibility;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>The rasterizer against ray-cast reference images: texturing, depth, near clipping, region clipping.</summary>
public class RasterizerTests
{
    private const int W = 320, H = 180;
    private static readonly Rgba Light = new(250, 250, 250), Dark = new(10, 10, 10);

    private static Gen<float> Uniform(float a, float b) => Gen.Float.Unit.Select(u => a + (b - a) * u);

    private static SoftwareRasterizer Raster(Camera camera)
    {
        var r = new SoftwareRasterizer(W, H);
        r.SetCamera(camera);
        r.SetRegion(ScreenRegion.FullScreen);
        r.SetWriter(PixelSource.Cell, 7);
        return r;
    }

    private static RasterVertex V(Camera camera, Vector3 world, Vector2 uv = default) => new(camera.ToCamera(world), uv, Vector3.One);

    private static void Draw(SoftwareRasterizer r, Camera camera, Material m, params (Vector3 P, Vector2 UV)[] corners)
    {
        for (int i = 1; i + 1 < corners.Length; i++)
            r.DrawTriangle(V(camera, corners[0].P, corners[0].UV), V(camera, corners[i].P, corners[i].UV), V(camera, corners[i + 1].P, corners[i + 1].UV), m);
    }

    /// <summary>A mismatch is tolerated only where a neighbouring pixel's expected value equals what was drawn.</summary>
    private static int UnexplainedMismatches<T>(Func<int, int, T> expected, Func<int, int, T> actual)
    {
        int bad = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                var a = actual(x, y);
                if (EqualityComparer<T>.Default.Equals(expected(x, y), a)) continue;
                bool explained = false;
                for (int dy = -1; dy <= 1 && !explained; dy++)
                    for (int dx = -1; dx <= 1 && !explained; dx++)
                    {
                        int nx = x + dx, ny = y + dy;
                        explained = nx >= 0 && ny >= 0 && nx < W && ny < H && EqualityComparer<T>.Default.Equals(expected(nx, ny), a);
                    }
                if (!explained) bad++;
            }
        }
        return bad;
    }

    [Fact]
    public void TexturedFloorIsPerspectiveCorrect()
    {
        // A 2×2 checker repeated every 4 m: squares of 2 m. Two huge triangles: affine mapping would bend the squares.
        var checker = new RgbaImage(2, 2);
        checker.SetPixel(0, 0, Light.R, Light.G, Light.B, 255);
        checker.SetPixel(1, 1, Light.R, Light.G, Light.B, 255);
        checker.SetPixel(1, 0, Dark.R, Dark.G, Dark.B, 255);
        checker.SetPixel(0, 1, Dark.R, Dark.G, Dark.B, 255);
        var material = Material.Textured(checker);
        var camera = Scenes.Camera(new Vector3(0, 0, 2), yaw: 10, pitch: -20, aspect: (float)W / H);
        var r = Raster(camera);
        (Vector3, Vector2) C(float x, float y) => (new Vector3(x, y, 0), new Vector2(x, y) / 4);
        Draw(r, camera, material, C(-40, 1), C(40, 1), C(40, 80), C(-40, 80));
        var frame = r.ToFrame();

        Rgba? Expected(int x, int y)
        {
            var dir = Rays.Through(camera, x, y, W, H);
            if (dir.Z >= 0) return null;
            var hit = camera.Eye + dir * (-camera.Eye.Z / dir.Z);
            if (hit.X < -40 || hit.X > 40 || hit.Y < 1 || hit.Y > 80) return null;
            bool light = (((int)MathF.Floor(hit.X / 2) + (int)MathF.Floor(hit.Y / 2)) & 1) == 0;
            return light ? Light : Dark;
        }
        Rgba? Actual(int x, int y) => frame.SourceAt(x, y) == PixelSource.Cell ? frame.ColorAt(x, y) : null;

        int covered = frame.Count(PixelSource.Cell);
        Assert.True(covered > W * H / 3, $"the floor covers {covered} pixels");
        Assert.Equal(0, UnexplainedMismatches(Expected, Actual));
    }

    [Fact]
    public void BilinearFilteringStaysWithinTheTexelRange()
    {
        var image = new RgbaImage(2, 1);
        image.SetPixel(0, 0, 0, 0, 0, 255);
        image.SetPixel(1, 0, 200, 100, 50, 255);
        var m = Material.Textured(image);
        Assert.Equal(new Rgba(100, 50, 25).Packed, m.Sample(0.5f, 0.5f, TextureFilter.Bilinear));
        Assert.Equal(new Rgba(200, 100, 50).Packed, m.Sample(0.75f, 0.5f, TextureFilter.Nearest));
        Assert.Equal(new Rgba(200, 100, 50).Packed, m.Sample(-0.25f, 3.5f, TextureFilter.Nearest)); // repeats
    }

    [Fact]
    public void NearTriangleOccludesFarInEitherOrder()
    {
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var near = Material.Solid(new Rgba(255, 0, 0));
        var far = Material.Solid(new Rgba(0, 255, 0));
        foreach (bool nearFirst in new[] { true, false })
        {
            var r = Raster(camera);
            (Vector3, Vector2)[] Tri(float y) => [(new(-3, y, -2), default), (new(3, y, -2), default), (new(0, y, 3), default)];
            if (nearFirst) Draw(r, camera, near, Tri(5));
            Draw(r, camera, far, Tri(10));
            if (!nearFirst) Draw(r, camera, near, Tri(5));
            var f = r.ToFrame();
            Assert.Equal(new Rgba(255, 0, 0), f.ColorAt(W / 2, H / 2));
            Assert.Equal(5f, f.Depth[H / 2 * W + W / 2], 3);
        }
    }

    [Fact]
    public void TriangleThroughTheEyePlaneIsClippedCleanly()
    {
        // A ground triangle with two corners behind the eye: only the part beyond the near plane may show,
        // and nothing may appear above the horizon (the wrap-around artefact of unclipped projection).
        var camera = Scenes.Camera(new Vector3(0, 0, 1.7f), yaw: 0, pitch: -25, aspect: (float)W / H);
        Vector3 a = new(-30, -30, 0), b = new(30, -30, 0), c = new(5, 60, 0);
        var r = Raster(camera);
        Draw(r, camera, Material.Solid(Light), (a, default), (b, default), (c, default));
        var frame = r.ToFrame();

        bool Expected(int x, int y)
        {
            var dir = Rays.Through(camera, x, y, W, H); // dir·Forward = 1, so the ray parameter is the depth
            return Rays.Hit(camera.Eye, dir, a, b, c) is float s && s >= Camera.NearPlane;
        }
        bool Actual(int x, int y) => frame.SourceAt(x, y) == PixelSource.Cell;

        Assert.Equal(0, UnexplainedMismatches(Expected, Actual));
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (Actual(x, y) && Rays.Through(camera, x, y, W, H).Z >= 0) Assert.Fail($"pixel ({x}, {y}) above the horizon was drawn");
        // Depth is the camera z of the hit point.
        var d = Rays.Through(camera, W / 2, H - 1, W, H);
        float s0 = Rays.Hit(camera.Eye, d, a, b, c)!.Value;
        Assert.Equal(s0, frame.Depth[(H - 1) * W + W / 2], s0 * 1e-3f);
    }

    [Fact]
    public void NothingNearerThanTheNearPlaneIsDrawn()
    {
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var r = Raster(camera);
        // Wholly at depth 0.03, in front of the eye but inside the near plane (0.05).
        Draw(r, camera, Material.Solid(Light), (new(-1, 0.03f, -1), default), (new(1, 0.03f, -1), default), (new(0, 0.03f, 1), default));
        Assert.Equal(0, r.ToFrame().Count(PixelSource.Cell));
        // A wall slanting from depth 0.01 to 2: every depth written is at least the near plane's.
        Draw(r, camera, Material.Solid(Light), (new(-3, 0.01f, -3), default), (new(3, 0.01f, -3), default), (new(0, 2, 3), default));
        var f = r.ToFrame();
        Assert.True(f.Count(PixelSource.Cell) > 0);
        Assert.All(f.Depth.Where(float.IsFinite), d => Assert.True(d >= Camera.NearPlane * 0.999f, $"depth {d}"));
    }

    [Fact]
    public void ATriangleInADiamondRegionWritesOnlyInsideIt()
    {
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var gen = Gen.Select(Uniform(-0.6f, 0.6f), Uniform(-0.6f, 0.6f), Uniform(0.02f, 0.9f), Uniform(0.02f, 0.9f));
        gen.Sample((cx, cy, rx, ry) =>
        {
            // Two diamonds, mirrored left–right: often with a gap between them on the same rows.
            var diamond = new ScreenPolygon([new(cx, cy - ry), new(cx + rx, cy), new(cx, cy + ry), new(cx - rx, cy)]);
            float mx = cx > 0 ? cx - 1 : cx + 1;
            var twin = new ScreenPolygon([new(mx, cy - ry), new(mx + rx, cy), new(mx, cy + ry), new(mx - rx, cy)]);
            var region = new ScreenRegion([diamond, twin]);
            var r = Raster(camera);
            r.SetRegion(region);
            // Covers the whole view.
            Draw(r, camera, Material.Solid(Light), (new(-100, 10, -100), default), (new(100, 10, -100), default), (new(0, 10, 100), default));
            var frame = r.ToFrame();
            for (int y = 0; y < H; y++)
            {
                for (int x = 0; x < W; x++)
                {
                    bool written = frame.SourceAt(x, y) == PixelSource.Cell;
                    var ndc = new Vector2((x + 0.5f) * 2 / W - 1, 1 - (y + 0.5f) * 2 / H);
                    if (written != region.Contains(ndc) && PixelDistanceToBoundary(diamond, ndc) > 1 && PixelDistanceToBoundary(twin, ndc) > 1)
                        return false;
                }
            }
            return true;
        }, iter: 40);
    }

    [Fact]
    public void CoverageOfAUnionIsTheUnionOfCoverages()
    {
        // Random convex polygons (points on ellipses at increasing angles), two per region.
        var genPolygon =
            from cx in Uniform(-0.8f, 0.8f)
            from cy in Uniform(-0.8f, 0.8f)
            from rx in Uniform(0.01f, 1.2f)
            from ry in Uniform(0.01f, 1.2f)
            from n in Gen.Int[3, 9]
            from phase in Uniform(0, 6.283f)
            select new ScreenPolygon(Enumerable.Range(0, n)
                .Select(i => new Vector2(cx + rx * MathF.Cos(phase + i * 6.283f / n), cy + ry * MathF.Sin(phase + i * 6.283f / n))).ToList());
        Gen.Select(genPolygon, genPolygon).Sample((p, q) =>
        {
            var mask = new CoverageMask(W, H);
            mask.Build(new ScreenRegion([p, q]));
            for (int y = 0; y < H; y++)
            {
                for (int x = 0; x < W; x++)
                {
                    var ndc = new Vector2((x + 0.5f) * 2 / W - 1, 1 - (y + 0.5f) * 2 / H);
                    bool inside = p.Contains(ndc) || q.Contains(ndc);
                    if (mask.Covers(x, y) != inside && PixelDistanceToBoundary(p, ndc) > 0.01f && PixelDistanceToBoundary(q, ndc) > 0.01f)
                        return false;
                }
            }
            return true;
        }, iter: 60);
    }

    [Fact]
    public void ClearDepthClearsDepthButNotColour()
    {
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var r = Raster(camera);
        var wall = Material.Solid(new Rgba(255, 0, 0));
        (Vector3, Vector2)[] Tri(float y) => [(new(-100, y, -100), default), (new(100, y, -100), default), (new(0, y, 100), default)];
        Draw(r, camera, wall, Tri(5));
        var before = r.ToFrame();

        var left = new ScreenRegion([new ScreenPolygon([new(-1, -1), new(0, -1), new(0, 1), new(-1, 1)])]);
        r.SetRegion(left);
        r.ClearDepth();
        var cleared = r.ToFrame();
        Assert.Equal(before.Color.Pixels, cleared.Color.Pixels);
        Assert.Equal(before.Source, cleared.Source);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                Assert.Equal(x < W / 2 ? float.PositiveInfinity : before.Depth[y * W + x], cleared.Depth[y * W + x]);

        // A farther surface now shows where depth was cleared, and only there.
        r.SetRegion(ScreenRegion.FullScreen);
        r.SetWriter(PixelSource.Cell, 9);
        Draw(r, camera, Material.Solid(new Rgba(0, 255, 0)), Tri(10));
        var after = r.ToFrame();
        Assert.Equal(new Rgba(0, 255, 0), after.ColorAt(W / 4, H / 2));
        Assert.Equal(9u, after.CellAt(W / 4, H / 2));
        Assert.Equal(new Rgba(255, 0, 0), after.ColorAt(3 * W / 4, H / 2));
        Assert.Equal(7u, after.CellAt(3 * W / 4, H / 2));
    }

    [Fact]
    public void AlphaTestedTexelsLeaveThePixelAlone()
    {
        var image = new RgbaImage(2, 1);
        image.SetPixel(0, 0, 255, 255, 255, 255);
        image.SetPixel(1, 0, 0, 0, 0, 0);
        var m = Material.Textured(image);
        Assert.Equal(MaterialBlend.AlphaTest, m.Blend);
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var r = Raster(camera);
        // u = 0 at the left edge of the view to 1 at the right: left half opaque, right half a hole.
        float half = 10 * camera.TanHalfFov * camera.Aspect, top = 10 * camera.TanHalfFov;
        Draw(r, camera, m, (new(-half, 10, -top), new(0, 0)), (new(half, 10, -top), new(1, 0)), (new(half, 10, top), new(1, 1)), (new(-half, 10, top), new(0, 1)));
        var f = r.ToFrame();
        Assert.Equal(PixelSource.Cell, f.SourceAt(W / 4, H / 2));
        Assert.Equal(PixelSource.Clear, f.SourceAt(3 * W / 4, H / 2));
        Assert.Equal(Rgba.Magenta, f.ColorAt(3 * W / 4, H / 2));
    }

    [Fact]
    public void TranslucentMaterialsBlendAndKeepDepth()
    {
        var camera = Scenes.Camera(Vector3.Zero, aspect: (float)W / H);
        var r = Raster(camera);
        (Vector3, Vector2)[] Tri(float y) => [(new(-100, y, -100), default), (new(100, y, -100), default), (new(0, y, 100), default)];
        Draw(r, camera, Material.Solid(new Rgba(0, 0, 200)), Tri(10));
        Draw(r, camera, Material.Solid(new Rgba(200, 0, 0), MaterialBlend.Translucent, opacity: 0.5f), Tri(5));
        var f = r.ToFrame();
        Assert.Equal(new Rgba(100, 0, 100), f.ColorAt(W / 2, H / 2));
        Assert.Equal(10f, f.Depth[H / 2 * W + W / 2], 3);
    }

    /// <summary>Distance in pixels from an NDC point to the nearest edge line of a polygon.</summary>
    private static float PixelDistanceToBoundary(ScreenPolygon polygon, Vector2 ndc)
    {
        static Vector2 Px(Vector2 p) => new((p.X + 1) * 0.5f * W, (1 - p.Y) * 0.5f * H);
        var p = Px(ndc);
        float best = float.MaxValue;
        var v = polygon.Vertices;
        for (int i = 0; i < v.Count; i++)
        {
            var a = Px(v[i]);
            var b = Px(v[(i + 1) % v.Count]);
            var ab = b - a;
            float t = Math.Clamp(Vector2.Dot(p - a, ab) / MathF.Max(ab.LengthSquared(), 1e-12f), 0, 1);
            best = MathF.Min(best, Vector2.Distance(p, a + t * ab));
        }
        return best;
    }
}
