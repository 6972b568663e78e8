using System.Globalization;
using System.Numerics;
using Lintel.Render;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>An eye pose: the PView root, a point known to be in the root (the anchor), the eye, and the view.</summary>
/// <param name="Anchor">A point inside <paramref name="Root"/> from which a straight segment reaches the eye through portals only.</param>
public sealed record EyePose(CellId Root, Vector3 Anchor, Vector3 Eye, float Yaw, float Pitch, float Fov, string Kind)
{
    public Camera Camera(float aspect) => new(Root.Landblock, Eye, Yaw, Pitch, Fov, aspect);

    /// <summary>The pose as a command line that renders it.</summary>
    public string Command(string world) =>
        $"lintel render --world {world} --cell {Root} --eye {R(Eye.X)},{R(Eye.Y)},{R(Eye.Z)} --yaw {R(Yaw)} --pitch {R(Pitch)} --fov {R(Fov)} --out hole.png";

    /// <summary>The anchor (with the command line, all the oracle needs to judge the pose again).</summary>
    public string AnchorText => $"{R(Anchor.X)},{R(Anchor.Y)},{R(Anchor.Z)}";

    private static string R(float v) => v.ToString("R", CultureInfo.InvariantCulture);
}

/// <summary>One rendered frame's pixels left at the clear colour, by what the oracle's ray through them meets.</summary>
/// <param name="StaleStabList">Clear pixels whose ray passes through a cell the root's stored stab list lacks but the stab list computed from
/// the portals has: a fault of the world's data (<c>lintel pvs --check</c> reports it), not of the traversal, which retail keeps within the stab list.</param>
/// <param name="Grazing">Clear pixels whose ray runs along the plane of a portal the eye stands in (within <see cref="HoleOracle.InPlane"/>,
/// the ray within <see cref="HoleOracle.GrazingSubpixels"/> of the plane): every edge in that plane projects onto that one screen
/// line, and which side's geometry covers a pixel centre on it is decided below the rasterizer's 1/1024-pixel vertex grid.
/// Reported, not failed.</param>
public readonly record struct FrameHoles(int Geometry, int Landscape, int LandscapeUnlit, int Nothing, int Unlocated, int StaleStabList = 0, int Grazing = 0)
{
    /// <summary>Clear pixels whose ray meets something PView should have drawn.</summary>
    public int Holes => Geometry + Landscape;

    /// <summary>Clear pixels the oracle could not judge (should be none).</summary>
    public int Unjudged => Nothing + Unlocated;

    public static FrameHoles operator +(FrameHoles a, FrameHoles b) =>
        new(a.Geometry + b.Geometry, a.Landscape + b.Landscape, a.LandscapeUnlit + b.LandscapeUnlit, a.Nothing + b.Nothing, a.Unlocated + b.Unlocated, a.StaleStabList + b.StaleStabList, a.Grazing + b.Grazing);

    public override string ToString() =>
        $"{Holes} hole pixels ({Geometry} on cell geometry, {Landscape} on the landscape); {StaleStabList} through a cell missing from the root's stored stab list (pvs --check), {LandscapeUnlit} on the landscape of a cell without seen_outside, {Nothing} rays meeting nothing, {Unlocated} eyes behind a wall, {Grazing} along the plane of a portal the eye is in";
}

/// <summary>The result of a run of poses over a world.</summary>
public sealed record HoleReport(string World, int Seed, int Cells, int Poses, int FramesWithHoles, FrameHoles Pixels, IReadOnlyList<(EyePose Pose, FrameHoles Holes)> Failures, IReadOnlyList<string> ThinCells)
{
    public string Timing { get; init; } = "";

    public override string ToString() =>
        $"{World}: seed {Seed}, {Poses} poses over {Cells} cells, {FramesWithHoles} frames with holes; {Pixels}" +
        (ThinCells.Count > 0 ? $"; cells with fewer poses (no room 0.3 m from walls): {string.Join(", ", ThinCells)}" : "") + $" ({Timing})";
}

/// <summary>
/// The pixel-level hole oracle (issue 22 item 3): renders eye poses through PView and the software renderer and
/// counts the pixels left at the clear colour whose ray — cast by <see cref="CellRayWorld"/> through the cells' own
/// polygons, independent of PView and the rasterizer — meets cell geometry or the landscape. Poses keep the eye
/// ≥ 0.3 m (the viewer sphere's radius) from every wall but go anywhere relative to portals: half are anywhere in a
/// cell, half within 5 cm of one of its portals on either side (in the plane, 0.1 mm off it, just past it), many looking
/// along the portal's plane. Works on any world folder.
/// </summary>
public sealed class HoleOracle : IDisposable
{
    /// <summary>How far the eye keeps from walls: the viewer sphere's radius (nearer is ordinary near-plane clipping).</summary>
    public const float WallClearance = 0.3f;

    /// <summary>How far either side of a portal's plane the near-portal poses go: the near plane's distance.</summary>
    public const float PortalBand = Camera.NearPlane;

    /// <summary>How near a portal's plane the eye must be for a ray along it to be below the rasterizer's precision: a few float ulps of a landblock coordinate.</summary>
    public const float InPlane = 1e-5f;

    /// <summary>How close to a plane the eye is in a ray must run, in pixels of angle, to be judged below precision: two steps of the 1/1024-pixel grid.</summary>
    public const float GrazingSubpixels = 2f / 1024;

    private readonly DatWorldSource _source;
    private readonly bool _owned;
    private readonly Dictionary<ushort, CellRayWorld> _rays = [];

    /// <param name="source">The world's dats.</param>
    /// <param name="graph">Its cell graph (one is made when null).</param>
    /// <param name="name">How failures name the world (its folder, for the printed command lines).</param>
    public HoleOracle(DatWorldSource source, CellGraph? graph, string name)
    {
        _source = source;
        Graph = graph ?? new CellGraph(source);
        Assets = new DatAssetSource(source.Records);
        Name = name;
    }

    private HoleOracle(DatWorldSource source, string name)
        : this(source, null, name) => _owned = true;

    /// <summary>The oracle over a world folder (client_cell_1.dat, client_portal.dat): any world Lintel reads.</summary>
    public static HoleOracle Open(string folder) => new(DatWorldSource.Open(folder), folder);

    public CellGraph Graph { get; }
    public DatWorldSource Source => _source;
    public IAssetSource Assets { get; }
    public string Name { get; }

    /// <summary>Every landblock of the world that holds EnvCells.</summary>
    public IEnumerable<ushort> CellLandblocks() =>
        _source.LandblockIds().Where(id => Graph.GetLandblock(id)?.EnvCells.Count > 0).Order();

    public CellRayWorld RaysFor(ushort landblock)
    {
        if (!_rays.TryGetValue(landblock, out var r))
            _rays[landblock] = r = new CellRayWorld(Graph.GetLandblock(landblock)!.EnvCells);
        return r;
    }

    /// <summary>Seeded random poses for one cell (fewer than <paramref name="count"/> only when the cell has no room for the eye).</summary>
    public List<EyePose> Poses(EnvCell cell, int count, Random rng)
    {
        var rays = RaysFor(cell.Id.Landblock);
        int index = rays.IndexOf(cell.Id);
        var portals = rays.Portals(index).ToList();
        var (min, max) = LocalBounds(cell);
        var poses = new List<EyePose>(count);
        for (int attempt = 0; poses.Count < count && attempt < count * 200; attempt++)
        {
            bool nearPortal = portals.Count > 0 && rng.Next(2) == 0;
            Vector3 eye, anchor;
            (Vector3[] Vertices, Vector3 IntoCellNormal, int Behind) portal = default;
            string kind;
            if (nearPortal)
            {
                portal = portals[rng.Next(portals.Count)];
                var on = PolygonRays.PointOn(portal.Vertices, rng);
                float s = rng.Next(10) switch
                {
                    0 => 0, // in the plane
                    1 => (rng.Next(2) * 2 - 1) * 1e-4f, // inside retail's on-plane band
                    2 => (rng.Next(2) * 2 - 1) * 4e-4f, // just outside it
                    _ => (rng.NextSingle() * 2 - 1) * PortalBand, // anywhere within the near distance, either side
                };
                eye = on + portal.IntoCellNormal * s;
                anchor = on + portal.IntoCellNormal * 0.1f;
                if (!cell.PointInCell(anchor)) anchor = on + portal.IntoCellNormal * 0.03f;
                if (!cell.PointInCell(anchor)) continue;
                if (rays.Locate(index, anchor, eye) is null) continue;
                kind = s < 0 ? "past a portal" : s == 0 ? "in a portal's plane" : "before a portal";
            }
            else
            {
                var local = new Vector3(Lerp(min.X, max.X, rng), Lerp(min.Y, max.Y, rng), Lerp(min.Z, max.Z, rng));
                eye = anchor = cell.Frame.LocalToGlobal(local);
                if (!cell.PointInCell(eye)) continue;
                kind = "in the cell";
            }
            if (rays.WallDistance(eye, WallClearance + 0.01) < WallClearance) continue;
            if (!Enclosed(rays, index, anchor, eye)) continue;
            float yaw, pitch;
            if (nearPortal && rng.Next(2) == 0)
            {
                // Look at the portal: from within 5 cm of its plane, along it — the oblique views that lost the doorway.
                var target = PolygonRays.PointOn(portal.Vertices!, rng);
                var f = target - eye;
                if (f.LengthSquared() < 1e-4f) f = -portal.IntoCellNormal;
                f = Vector3.Normalize(f);
                yaw = MathF.Atan2(f.X, f.Y) * 180 / MathF.PI;
                pitch = MathF.Asin(Math.Clamp(f.Z, -1, 1)) * 180 / MathF.PI;
                kind += ", looking at it";
            }
            else
            {
                yaw = rng.NextSingle() * 360;
                pitch = rng.Next(8) == 0 ? (rng.Next(2) * 2 - 1) * (89 + rng.NextSingle() * 0.99f) : rng.NextSingle() * 178 - 89;
            }
            float fov = rng.Next(4) == 0 ? 30 + rng.NextSingle() * 80 : 70;
            poses.Add(new EyePose(cell.Id, anchor, eye, yaw, pitch, fov, kind));
        }
        return poses;
    }

    private static readonly Vector3[] Probes = [.. ProbeDirections()];

    private static IEnumerable<Vector3> ProbeDirections()
    {
        for (int x = -1; x <= 1; x++)
            for (int y = -1; y <= 1; y++)
                for (int z = -1; z <= 1; z++)
                    if (x != 0 || y != 0 || z != 0) yield return Vector3.Normalize(new Vector3(x, y + 0.013f, z + 0.007f)); // off the axes: no ray along a seam
    }

    /// <summary>
    /// The eye sees drawn geometry (or the landscape) every way it looks: a point a cell's containment tree accepts but
    /// its drawn polygons do not close round (under a ramp's one-sided floor) is no place for an eye.
    /// </summary>
    private static bool Enclosed(CellRayWorld rays, int index, Vector3 anchor, Vector3 eye)
    {
        if (rays.Locate(index, anchor, eye) is not int cell) return false;
        foreach (var d in Probes)
            if (rays.Cast(cell, eye, d, out _, out _) == RayHit.Nothing) return false;
        return true;
    }

    /// <summary>
    /// Objects are left out of the oracle's frames: they cover pixels a hole would otherwise show (the oracle is stricter
    /// without them), and the landscape's thousands of scenery objects would dominate its cost.
    /// </summary>
    public static RenderOptions Options { get; } = new() { CellStatics = false };

    /// <summary>Renders one pose and counts its clear pixels by what their rays meet.</summary>
    public FrameHoles Check(PView pview, FrameRenderer renderer, EyePose pose, int width, int height, out RenderedFrame frame)
    {
        var camera = pose.Camera((float)width / height);
        long t0 = System.Diagnostics.Stopwatch.GetTimestamp();
        var plan = pview.BuildFrame(camera, pose.Root);
        frame = renderer.Render(plan, width, height, Options);
        long t1 = System.Diagnostics.Stopwatch.GetTimestamp();
        var holes = Count(frame, camera, pose.Root, pose.Root, pose.Anchor);
        RenderTicks += t1 - t0;
        RayTicks += System.Diagnostics.Stopwatch.GetTimestamp() - t1;
        return holes;
    }

    /// <summary>Time spent rendering and casting rays (Stopwatch ticks), for the report.</summary>
    public long RenderTicks { get; private set; }

    public long RayTicks { get; private set; }

    /// <summary>
    /// The clear pixels of a frame rendered from <paramref name="camera"/> rooted at <paramref name="root"/>, by what
    /// the oracle's ray through each pixel centre meets. <paramref name="anchor"/> (in the camera's landblock frame) is a
    /// point in <paramref name="anchorCell"/> from which the eye is reached in a straight line — the root's own point for a
    /// pose, the centre of a body's foot sphere for a first-person frame: the eye's cell is found by walking that segment
    /// through the cells' polygons, not taken from the code under test.
    /// </summary>
    public FrameHoles Count(RenderedFrame frame, Camera camera, CellId root, CellId anchorCell, Vector3 anchor)
    {
        int geometry = 0, landscape = 0, unlit = 0, nothing = 0, unlocated = 0, stale = 0;
        var rays = root.IsEnvCell ? RaysFor(root.Landblock) : null;
        int anchorIndex = rays == null ? -1 : anchorCell.IsEnvCell && anchorCell.Landblock == root.Landblock ? rays.IndexOf(anchorCell) : -1;
        var rootCell = Graph.GetEnvCell(root);
        bool seenOutside = rootCell?.SeenOutside ?? true;
        var path = new List<CellId>();
        // The planes of the root's portals the eye stands in: a ray along one is below the rasterizer's precision.
        var planesAtEye = new List<Vector3>();
        if (rootCell != null)
            foreach (var portal in rootCell.Portals)
            {
                var v = rootCell.Structure.PortalPolygons[portal.PolygonIndex].Vertices.Select(rootCell.Frame.LocalToGlobal).ToArray();
                var n = Vector3.Cross(v[1] - v[0], v[2] - v[0]);
                if (n.LengthSquared() < 1e-12f) continue;
                n = Vector3.Normalize(n);
                if (MathF.Abs(Vector3.Dot(n, camera.Eye - v[0])) < InPlane) planesAtEye.Add(n);
            }
        float grazing = GrazingSubpixels * 2 * camera.TanHalfFov / frame.Height;
        int along = 0;
        float t = camera.TanHalfFov;
        var (f, r, u) = (camera.Forward, camera.Right, camera.Up);
        for (int y = 0; y < frame.Height; y++)
        {
            for (int x = 0; x < frame.Width; x++)
            {
                if (frame.Source[y * frame.Width + x] != PixelSource.Clear) continue;
                if (rays == null)
                {
                    landscape++; // outdoors the landscape pass covers every pixel (the sky closes it)
                    continue;
                }
                float nx = ((x + 0.5f) * 2 / frame.Width - 1) * t * camera.Aspect, ny = (1 - (y + 0.5f) * 2 / frame.Height) * t;
                var dir = Vector3.Normalize(f + r * nx + u * ny);
                if (planesAtEye.Exists(n => MathF.Abs(Vector3.Dot(n, dir)) < grazing))
                {
                    along++;
                    continue;
                }
                // The ray's own cell: the straight segment from the anchor (in the root) to just past the eye along the
                // ray, through portals only (an eye in a portal's plane belongs to the cell the ray goes into).
                var start = camera.Eye + dir * 1e-4f;
                if (rays.Locate(anchorIndex, anchor, start) is not int cell)
                {
                    unlocated++;
                    continue;
                }
                path.Clear();
                var hit = rays.Cast(cell, start, dir, out _, out _, path);
                if (hit != RayHit.Nothing && rootCell != null && path.Any(c => c != root && !rootCell.StabListContains(c) && ComputedStabList(root).Contains(c)))
                {
                    stale++;
                    continue;
                }
                switch (hit)
                {
                    case RayHit.Geometry: geometry++; break;
                    case RayHit.Landscape when seenOutside: landscape++; break;
                    case RayHit.Landscape: unlit++; break;
                    default: nothing++; break;
                }
            }
        }
        return new FrameHoles(geometry, landscape, unlit, nothing, unlocated, stale, along);
    }

    private readonly Dictionary<ushort, Dictionary<CellId, HashSet<CellId>>> _computed = [];

    /// <summary>The stab list the PVS solver computes for a cell from its landblock's portals (what <c>lintel pvs --check</c> compares with).</summary>
    private HashSet<CellId> ComputedStabList(CellId cell)
    {
        if (!_computed.TryGetValue(cell.Landblock, out var block))
            _computed[cell.Landblock] = block = Lintel.Authoring.LandblockPvs.Solve(Graph.GetLandblock(cell.Landblock)!).Cells.ToDictionary(c => c.Cell, c => c.StabList.ToHashSet());
        return block.TryGetValue(cell, out var list) ? list : [];
    }

    /// <summary>
    /// Runs <paramref name="posesPerCell"/> poses in every EnvCell the filter keeps and reports the holes. Failing poses
    /// (and their frames as PNG) are saved under <paramref name="saveFolder"/> when given.
    /// </summary>
    public HoleReport Run(int seed, int posesPerCell, int width, int height, Func<EnvCell, bool>? keep = null, string? saveFolder = null)
    {
        var rng = new Random(seed);
        var pview = new PView(Graph);
        var renderer = new FrameRenderer(Graph, Assets);
        var failures = new List<(EyePose, FrameHoles)>();
        var thin = new List<string>();
        var total = default(FrameHoles);
        int cells = 0, poses = 0, failed = 0;
        long poseTicks = 0;
        RenderTicks = RayTicks = 0;
        foreach (ushort lb in CellLandblocks())
        {
            foreach (var cell in Graph.GetLandblock(lb)!.EnvCells.OrderBy(c => c.Id))
            {
                if (keep != null && !keep(cell)) continue;
                cells++;
                long p0 = System.Diagnostics.Stopwatch.GetTimestamp();
                var list = Poses(cell, posesPerCell, rng);
                poseTicks += System.Diagnostics.Stopwatch.GetTimestamp() - p0;
                if (list.Count < posesPerCell) thin.Add($"{cell.Id} ({list.Count})");
                foreach (var pose in list)
                {
                    poses++;
                    var holes = Check(pview, renderer, pose, width, height, out var frame);
                    total += holes;
                    if (holes.Holes == 0 && holes.Unjudged == 0 && holes.StaleStabList == 0) continue;
                    failed++;
                    if (failures.Count < 200) failures.Add((pose, holes));
                    if (saveFolder != null && failures.Count <= 20) Save(saveFolder, failures.Count, frame);
                }
            }
        }
        if (saveFolder != null && failures.Count > 0)
            File.WriteAllLines(Path.Combine(saveFolder, "hole-poses.txt"), failures.Select(f => $"{f.Item2.Holes,6} px ({f.Item2.Unjudged} unjudged, {f.Item2.StaleStabList} stale stab list)  {f.Item1.Kind,-32} {f.Item1.Command(Name)}  # anchor {f.Item1.AnchorText}"));
        double S(long ticks) => (double)ticks / System.Diagnostics.Stopwatch.Frequency;
        return new HoleReport(Name, seed, cells, poses, failed, total, failures, thin) { Timing = $"poses {S(poseTicks):F1} s, render {S(RenderTicks):F1} s, rays {S(RayTicks):F1} s" };
    }

    private static void Save(string folder, int n, RenderedFrame frame)
    {
        Directory.CreateDirectory(folder);
        PngFile.Write(Path.Combine(folder, $"hole-{n:D2}.png"), frame.Color);
    }

    private static (Vector3 Min, Vector3 Max) LocalBounds(EnvCell cell)
    {
        var min = new Vector3(float.MaxValue);
        var max = new Vector3(float.MinValue);
        foreach (var v in cell.Structure.Source.Vertices.Vertices)
        {
            min = Vector3.Min(min, v.Position);
            max = Vector3.Max(max, v.Position);
        }
        return (min, max);
    }

    private static float Lerp(float a, float b, Random rng) => a + (b - a) * rng.NextSingle();

    public void Dispose()
    {
        if (_owned) _source.Dispose();
    }
}
