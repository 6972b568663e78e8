using System.Numerics;
using Lintel.Visibility;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>
/// Issue 22 item 5: the rasterizer is watertight. Meshes whose triangles share edges at every angle — fans round a
/// point, tilted in depth, rotated grids with vertices on pixel centres, fans cut by the near plane and the guard band —
/// are drawn with a translucent material over black, so a pixel's brightness counts how many triangles covered it:
/// every pixel inside the mesh exactly once, none outside.
/// </summary>
public class WatertightTests
{
    private const int W = 160, H = 90;
    private const float Fov = 60, Aspect = (float)W / H;

    private static readonly Material Half = Material.Solid(Rgba.White, MaterialBlend.Translucent, 0.5f);

    private static float TanHalf => MathF.Tan(Fov * MathF.PI / 360);

    /// <summary>A camera-space point at depth <paramref name="z"/> that projects to pixel (px, py).</summary>
    private static Vector3 AtPixel(double px, double py, float z) =>
        new((float)((px / W * 2 - 1) * TanHalf * Aspect * z), (float)((1 - py / H * 2) * TanHalf * z), z);

    private static int[,] Coverage(IEnumerable<(Vector3 A, Vector3 B, Vector3 C)> triangles)
    {
        var r = new SoftwareRasterizer(W, H);
        r.SetCamera(new Camera(0xA9B4, Vector3.Zero, 0, 0, Fov, Aspect));
        r.SetRegion(ScreenRegion.FullScreen);
        r.Clear(Rgba.Black);
        foreach (var (a, b, c) in triangles)
            r.DrawTriangle(new RasterVertex(a, default, Vector3.One), new RasterVertex(b, default, Vector3.One), new RasterVertex(c, default, Vector3.One), Half);
        var frame = r.ToFrame();
        var counts = new int[W, H];
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                counts[x, y] = frame.ColorAt(x, y).R switch { 0 => 0, 128 => 1, _ => 2 };
        return counts;
    }

    /// <summary>The screen position (pixels) of a camera-space point.</summary>
    private static Vector2 Screen(Vector3 p) => new((p.X / (p.Z * TanHalf * Aspect) + 1) * 0.5f * W, (1 - p.Y / (p.Z * TanHalf)) * 0.5f * H);

    /// <summary>Signed distance (pixels) of a point from a simple outline: positive inside (crossing number), negative outside.</summary>
    private static double Inside(IReadOnlyList<Vector2> outline, double x, double y)
    {
        bool inside = false;
        double best = double.PositiveInfinity;
        for (int i = 0; i < outline.Count; i++)
        {
            var a = outline[i];
            var b = outline[(i + 1) % outline.Count];
            if ((a.Y > y) != (b.Y > y) && x < a.X + (y - a.Y) * (b.X - a.X) / (b.Y - a.Y)) inside = !inside;
            double dx = b.X - a.X, dy = b.Y - a.Y, len2 = dx * dx + dy * dy;
            double t = len2 < 1e-18 ? 0 : Math.Clamp(((x - a.X) * dx + (y - a.Y) * dy) / len2, 0, 1);
            double ex = a.X + t * dx - x, ey = a.Y + t * dy - y;
            best = Math.Min(best, Math.Sqrt(ex * ex + ey * ey));
        }
        return inside ? best : -best;
    }

    /// <summary>Every pixel whose centre is inside the outline by a margin is covered once, every one outside by it never, none twice.</summary>
    private static void AssertOnce(int[,] counts, IReadOnlyList<Vector2> outline, string what)
    {
        int inside = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                double d = Inside(outline, x + 0.5, y + 0.5);
                Assert.True(counts[x, y] <= 1, $"{what}: pixel ({x},{y}) drawn {counts[x, y]} times");
                if (d > 1e-3)
                {
                    inside++;
                    Assert.True(counts[x, y] == 1, $"{what}: pixel ({x},{y}), {d:F4} px inside, is a crack");
                }
                else if (d < -1e-3) Assert.True(counts[x, y] == 0, $"{what}: pixel ({x},{y}), {-d:F4} px outside, is drawn");
            }
        }
        Assert.True(inside > 50, $"{what}: only {inside} pixels inside");
    }

    [Fact]
    public void FansRoundAPointShareEveryEdgeExactlyOnce()
    {
        var rng = new Random(2205);
        for (int trial = 0; trial < 60; trial++)
        {
            // A convex fan (a regular polygon with jittered angles), tilted in depth about a random axis.
            int n = 5 + rng.Next(40);
            double cx = 30 + rng.NextDouble() * 100, cy = 20 + rng.NextDouble() * 50, radius = 8 + rng.NextDouble() * 35;
            var tilt = Quaternion.CreateFromAxisAngle(Vector3.Normalize(new Vector3(rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f, 0.01f)), rng.NextSingle() * 1.2f);
            var centre = AtPixel(cx, cy, 3);
            Vector3 Tilted(double px, double py) => centre + Vector3.Transform(AtPixel(px, py, 3) - centre, tilt);
            // Every other fan flat and on pixel centres: its spokes run through rows of centres, where the fill rule decides.
            bool onCentres = trial % 2 == 0;
            if (onCentres)
            {
                (cx, cy) = (Math.Floor(cx) + 0.5, Math.Floor(cy) + 0.5);
                centre = AtPixel(cx, cy, 3);
            }
            var rim = new List<Vector3>();
            double phase = rng.NextDouble() * Math.Tau;
            for (int i = 0; i < n; i++)
            {
                double a = phase + Math.Tau * (i + 0.3 * rng.NextDouble()) / n;
                double x = cx + radius * Math.Cos(a), y = cy + radius * Math.Sin(a);
                rim.Add(onCentres ? AtPixel(Math.Floor(x) + 0.5, Math.Floor(y) + 0.5, 3) : Tilted(x, y));
            }
            if (onCentres) rim = [.. rim.Distinct().OrderBy(p => MathF.Atan2(Screen(p).Y - (float)cy, Screen(p).X - (float)cx))]; // rounding must not cross spokes
            n = rim.Count;
            var hub = rng.Next(3) == 0 ? rim[0] : centre; // from the centre, or from a rim vertex (long thin triangles)
            var tris = new List<(Vector3, Vector3, Vector3)>();
            for (int i = 0; i < n; i++)
            {
                var a = rim[i];
                var b = rim[(i + 1) % n];
                if (a == hub || b == hub) continue;
                tris.Add((hub, a, b));
            }
            AssertOnce(Coverage(tris), [.. rim.Select(Screen)], $"fan {trial} ({n} spokes)");
        }
    }

    [Fact]
    public void RotatedGridsWithVerticesOnPixelCentresHaveNoCrackOrOverlap()
    {
        var rng = new Random(2206);
        for (int trial = 0; trial < 40; trial++)
        {
            int cells = 2 + rng.Next(9);
            double size = 40 + rng.NextDouble() * 30, step = size / cells, angle = trial % 4 == 0 ? 0 : rng.NextDouble() * Math.PI;
            double ox = 80, oy = 45;
            // Axis-aligned grids land every vertex on a pixel centre, and their edges through rows and columns of centres.
            bool onCentres = trial % 4 == 0;
            Vector2 P(int i, int j)
            {
                double u = -size / 2 + i * step, v = -size / 2 + j * step;
                double x = ox + u * Math.Cos(angle) - v * Math.Sin(angle), y = oy + u * Math.Sin(angle) + v * Math.Cos(angle);
                if (onCentres) (x, y) = (Math.Floor(x) + 0.5, Math.Floor(y) + 0.5);
                return new Vector2((float)x, (float)y);
            }
            float z = 1 + rng.NextSingle() * 4;
            var tris = new List<(Vector3, Vector3, Vector3)>();
            for (int i = 0; i < cells; i++)
            {
                for (int j = 0; j < cells; j++)
                {
                    Vector3 Q(int a, int b) => AtPixel(P(a, b).X, P(a, b).Y, z);
                    if (rng.Next(2) == 0)
                    {
                        tris.Add((Q(i, j), Q(i + 1, j), Q(i + 1, j + 1)));
                        tris.Add((Q(i, j), Q(i + 1, j + 1), Q(i, j + 1)));
                    }
                    else
                    {
                        tris.Add((Q(i, j), Q(i + 1, j), Q(i, j + 1)));
                        tris.Add((Q(i + 1, j), Q(i + 1, j + 1), Q(i, j + 1)));
                    }
                }
            }
            AssertOnce(Coverage(tris), [P(0, 0), P(cells, 0), P(cells, cells), P(0, cells)], $"grid {trial} ({cells}², {angle:F3} rad)");
        }
    }

    [Fact]
    public void AFanCutByTheNearPlaneAndTheGuardBandCoversTheScreenOnce()
    {
        var rng = new Random(2207);
        for (int trial = 0; trial < 30; trial++)
        {
            // A plane in front of the eye, far wider than the view and reaching behind the eye: every triangle that
            // shows is clipped against the near plane or the guard band, and the screen must be covered once.
            var normal = Vector3.Normalize(new Vector3(rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f, -1.5f));
            var point = new Vector3(0, 0, 0.5f + rng.NextSingle());
            var u = Vector3.Normalize(Vector3.Cross(normal, Vector3.UnitY));
            var v = Vector3.Cross(normal, u);
            int n = 6 + rng.Next(30);
            var hub = point + (u * (rng.NextSingle() - 0.5f) + v * (rng.NextSingle() - 0.5f)) * 0.5f;
            var rim = Enumerable.Range(0, n).Select(i => point + (u * MathF.Cos(MathF.Tau * i / n) + v * MathF.Sin(MathF.Tau * i / n)) * 60).ToList();
            var tris = Enumerable.Range(0, n).Select(i => (hub, rim[i], rim[(i + 1) % n])).ToList();
            var counts = Coverage(tris);
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                {
                    // The pixel's ray meets the plane in front of the near plane only at the screen's edge for these planes;
                    // everywhere it meets the plane beyond it, inside the fan.
                    var ray = AtPixel(x + 0.5, y + 0.5, 1);
                    float t = Vector3.Dot(normal, point) / Vector3.Dot(normal, ray);
                    if (t <= Camera.NearPlane * 1.01f || t > 50) continue;
                    Assert.True(counts[x, y] == 1, $"trial {trial}: pixel ({x},{y}) drawn {counts[x, y]} times");
                }
        }
    }
}
