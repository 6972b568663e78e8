using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>`lintel pview` and `lintel bench pview`: portal visibility from a viewpoint.</summary>
internal static class ViewCommands
{
    /// <summary>The viewpoint options shared by pview and render.</summary>
    internal sealed class ViewpointOptions
    {
        public Option<string?> View { get; } = new("--view") { Description = "A named view from the world's manifest (see --list)." };
        public Option<string?> Cell { get; } = new("--cell") { Description = "The viewer's physics cell (the PView root), e.g. 0xA9B40100." };
        public Option<string?> Eye { get; } = new Option<string?>("--eye") { Description = "Eye point X,Y,Z in that cell's landblock frame (projection only)." }
            .Parses(text => CliRules.ParseVector(text, "--eye"));

        public Option<float> Yaw { get; } = new Option<float>("--yaw") { Description = "Heading in degrees, -360..360: 0 = north (+Y), 90 = east (+X)." }.Within(-360, 360);
        public Option<float> Pitch { get; } = new Option<float>("--pitch") { Description = "Degrees up, -90..90 (negative looks down)." }.Within(-90, 90);
        public Option<float?> Fov { get; } = new Option<float?>("--fov") { Description = "Vertical field of view in degrees, in (1, 179) (default 70)." }.Within(1, 179, minExclusive: true, maxExclusive: true);
        public Option<bool> List { get; } = new("--list") { Description = "List the named views." };

        public void AddTo(Command c)
        {
            c.Options.Add(View);
            c.Options.Add(Cell);
            c.Options.Add(Eye);
            c.Options.Add(Yaw);
            c.Options.Add(Pitch);
            c.Options.Add(Fov);
            c.Options.Add(List);
            c.Conflicts(List, "--list only lists the named views", View, Cell, Eye, Yaw, Pitch, Fov);
            c.Conflicts(View, "a named view sets its own cell, eye, yaw and pitch (--fov may override its field of view)", Cell, Eye, Yaw, Pitch);
        }

        /// <summary>The camera and root cell named by the options.</summary>
        public (Camera Camera, CellId Root, string Name) Resolve(ParseResult p, OpenedWorld world, float aspect)
        {
            if (p.GetValue(View) is string name)
            {
                var v = world.Manifest?.FindView(name) ?? throw new CliUsageException($"no view {CliRules.Quote(name)} in this world (try --list)");
                var cell = v.CellId;
                return (new Camera(cell.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, p.GetValue(Fov) ?? v.Fov, aspect), cell, v.Name);
            }
            if (p.GetValue(Cell) is not string cellText || p.GetValue(Eye) is not string eyeText)
                throw new CliUsageException("give --view NAME, or --cell ID --eye X,Y,Z [--yaw D --pitch D]");
            var root = world.ResolveCell(cellText);
            var eye = CliRules.ParseVector(eyeText, "--eye");
            float fov = p.GetValue(Fov) ?? 70;
            if (world.Graph.GetVisible(root) == null) throw new CliUsageException($"cell {root} is not in this world");
            return (new Camera(root.Landblock, eye, p.GetValue(Yaw), p.GetValue(Pitch), fov, aspect), root, "ad-hoc");
        }

        /// <summary>
        /// Whether the eye is in the root cell (PView's root should be the cell holding the eye), and if not, where it
        /// is: the cells whose containment holds it and retail's pick among them (an interior cell wins), in one line.
        /// </summary>
        public static EyeCheck CheckEye(OpenedWorld world, Camera camera, CellId root)
        {
            var at = CellLocator.Locate(world.Graph, root.Landblock, camera.Eye);
            bool contained = at.Containing.Any(c => c.Id == root);
            bool interior = root.IsLandCell && at.Containing.Any(c => c.Id.IsEnvCell);
            string? note = contained && !interior ? null
                : interior ? $"note: the eye ({F(camera.Eye.X)}, {F(camera.Eye.Y)}, {F(camera.Eye.Z)}) is not outdoors in {root}: it is inside {at.Picked!.Id}; PView's root should be the cell holding the eye"
                : $"note: the eye ({F(camera.Eye.X)}, {F(camera.Eye.Y)}, {F(camera.Eye.Z)}) is not in {root}: {(at.Picked is { } p ? $"it is in {p.Id}" : "no cell holds it")}; PView's root should be the cell holding the eye";
            return new EyeCheck(note == null, at.Picked?.Id, [.. at.Containing.Select(c => c.Id)], note);
        }

        public bool ListViews(ParseResult p, OpenedWorld world, CliConsole console)
        {
            if (!p.GetValue(List)) return false;
            foreach (var v in world.Manifest?.Views ?? []) console.Out.WriteLine($"{v.Name,-28} {v.CellId}  {v.Description}");
            return true;
        }
    }

    public static Command PView(CliConsole console)
    {
        var vp = new ViewpointOptions();
        var world = WorldCommands.WorldOption();
        var json = new Option<bool>("--json") { Description = "Machine-readable output." };
        var cmd = new Command("pview", "Portal visibility (PView) from a viewpoint: visible cells in draw order with their exact view polygons, the outside view, whether the landscape is drawn.") { world, json };
        cmd.WithExamples("lintel pview --list", "lintel pview --view cottage-door-from-street", "lintel pview --cell 0xA9B40103 --eye 41,101,24.3 --yaw 270 --pitch 20 --json");
        vp.AddTo(cmd);
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            if (vp.ListViews(p, opened, console)) return 0;
            var (camera, root, name) = vp.Resolve(p, opened, 16f / 9);
            var plan = new Lintel.Visibility.PView(opened.Graph).BuildFrame(camera, root);
            var eye = ViewpointOptions.CheckEye(opened, camera, root);
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    view = name,
                    root = plan.Root.ToString(),
                    rootKind = plan.Root.IsEnvCell ? "EnvCell" : "LandCell",
                    eyeInRoot = eye.InRoot,
                    eyeCell = eye.Cell?.ToString(),
                    eyeCells = eye.Containing.Select(c => c.ToString()),
                    landscapeDrawn = plan.LandscapeDrawn,
                    outsideView = Polys(plan.OutsideView),
                    cells = plan.Steps.Where(s => s.Kind == PlanStepKind.Cell).Select(s => new { id = s.Cell.ToString(), view = Polys(s.Region) }),
                    steps = plan.Steps.Select(s => s.Kind.ToString()),
                    portalsTested = plan.Stats.PortalsTested,
                    clipsMade = plan.Stats.ClipsMade,
                    reprocessed = plan.Stats.Reprocessed,
                });
                return 0;
            }
            var o = console.Out;
            o.WriteLine($"view {name}: root {plan.Root} ({(plan.Root.IsEnvCell ? "EnvCell → DrawInside" : "land cell → landscape pass")}), eye ({F(camera.Eye.X)}, {F(camera.Eye.Y)}, {F(camera.Eye.Z)}) yaw {F(camera.YawDegrees)} pitch {F(camera.PitchDegrees)}");
            if (eye.Note != null) o.WriteLine(eye.Note);
            o.WriteLine($"landscape drawn: {(plan.LandscapeDrawn ? "yes" : "no")}{(plan.Root.IsEnvCell && plan.LandscapeDrawn ? $", through {plan.OutsideView.Polygons.Count} exit-portal region(s) covering {Cover(plan.OutsideView):P1} of the screen" : "")}");
            int i = 0;
            foreach (var step in plan.Steps.Where(s => s.Kind == PlanStepKind.Cell))
                o.WriteLine($"  {++i,3}. {step.Cell}  {step.Region.Polygons.Count} polygon(s), {Cover(step.Region):P1} of the screen");
            o.WriteLine($"{plan.VisibleCells.Count()} cells visible; {plan.Stats.PortalsTested} portals tested, {plan.Stats.ClipsMade} clips, {plan.Stats.Reprocessed} re-entries");
            return 0;
        }));
        return cmd;
    }

    public static Command Render(CliConsole console)
    {
        var vp = new ViewpointOptions();
        var world = WorldCommands.WorldOption();
        var size = SizeOption("960x540");
        var output = new Option<string>("--out") { Description = "PNG file to write.", Required = true }.IsPath();
        var overlay = new Option<bool>("--overlay") { Description = "Outline each cell's clip region and the outside view, and label cells." };
        var cmd = new Command("render", "Render a viewpoint with the headless renderer, executing PView's frame plan.") { world, size, output, overlay };
        cmd.WithExamples("lintel render --view cellar-up-stairs --out cellar.png", "lintel render --cell 0xA9B4000C --eye 30,91.2,28.305 --out door.png --overlay --size 1280x720");
        vp.AddTo(cmd);
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            if (vp.ListViews(p, opened, console)) return 0;
            var (w, h) = ParseSize(p.GetValue(size)!);
            var (camera, root, name) = vp.Resolve(p, opened, (float)w / h);
            var frame = RenderFrame(opened, camera, root, w, h, p.GetValue(overlay), out var plan);
            var path = p.GetValue(output)!;
            Lintel.Render.PngFile.Write(path, frame.Color);
            console.Out.WriteLine($"wrote {path} ({w}×{h}): view {name}, root {plan.Root}, {plan.VisibleCells.Count()} cells, landscape {(plan.LandscapeDrawn ? "drawn" : "not drawn")}");
            if (ViewpointOptions.CheckEye(opened, camera, root).Note is string note) console.Out.WriteLine(note);
            return 0;
        }));
        return cmd;
    }

    /// <summary>PView from the root cell, then the renderer executing the plan.</summary>
    internal static Lintel.Render.RenderedFrame RenderFrame(OpenedWorld world, Camera camera, CellId root, int width, int height, bool overlay, out FramePlan plan)
    {
        plan = new Lintel.Visibility.PView(world.Graph).BuildFrame(camera, root);
        return RenderPlan(world, plan, width, height, overlay);
    }

    /// <summary>The renderer executing a plan PView has already built.</summary>
    internal static Lintel.Render.RenderedFrame RenderPlan(OpenedWorld world, FramePlan plan, int width, int height, bool overlay)
    {
        return new Lintel.Render.FrameRenderer(world.Graph, world.Assets, world.Meshes).Render(plan, width, height, new Lintel.Render.RenderOptions { Overlay = overlay });
    }

    internal static (int W, int H) ParseSize(string text)
    {
        var parts = text.ToLowerInvariant().Split('x');
        if (parts.Length != 2 || !int.TryParse(parts[0], NumberStyles.None, CultureInfo.InvariantCulture, out int w) || !int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int h)
            || w is < 16 or > 8192 || h is < 16 or > 8192)
            throw new CliUsageException($"--size {CliRules.Quote(text)}: use WxH, each 16..8192, e.g. 960x540");
        return (w, h);
    }

    /// <summary>An image size option WxH, each side 16..8192.</summary>
    internal static Option<string> SizeOption(string defaultSize) =>
        new Option<string>("--size") { Description = "Image size WxH, each 16..8192.", DefaultValueFactory = _ => defaultSize }.Parses(text => ParseSize(text));

    public static Command BenchPView(CliConsole console)
    {
        var view = new Option<string?>("--view") { Description = "A named view (default: every view whose root is an EnvCell)." };
        var world = WorldCommands.WorldOption();
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var cmd = new Command("pview", "PView time and bytes allocated per frame (ConstructView from an EnvCell, the landscape pass with its door traversals from a land cell), on this machine and world.") { view, world, json };
        cmd.WithExamples("lintel bench pview", "lintel bench pview --view inn-two-doorways --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var views = (opened.Manifest?.Views ?? []).Where(v => p.GetValue(view) is not string n || string.Equals(v.Name, n, StringComparison.OrdinalIgnoreCase)).ToList();
            if (views.Count == 0) throw new CliUsageException(p.GetValue(view) is string n ? $"no view {CliRules.Quote(n)}" : "this world names no views");
            var pv = new Lintel.Visibility.PView(opened.Graph);
            var plan = new FramePlanBuffer();
            var rng = new Random(42);
            var samples = new List<double>(views.Count * 2000);
            long bytes = 0, traversals = 0;
            foreach (var v in views)
            {
                var cam = new Camera(v.CellId.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, v.Fov, 16f / 9);
                if (opened.Graph.GetVisible(v.CellId) == null) throw new CliUsageException($"view '{v.Name}': cell {v.CellId} is not in this world");
                // From an EnvCell: ConstructView (DrawInside's traversal). From a land cell: the landscape pass's frame,
                // each building interior traversed through its doors (DrawOutside), into a reusable plan.
                var envRoot = opened.Graph.GetEnvCell(v.CellId);
                void Once(Camera c)
                {
                    if (envRoot != null) pv.ConstructView(c, envRoot);
                    else pv.BuildFrame(c, v.CellId, plan);
                }
                // Warm up for half a second so tiered JIT recompilation does not land in the measured samples.
                var warm = Stopwatch.StartNew();
                var warmRng = new Random(7); // the measured poses' distribution, so the plan's storage has grown to fit them
                while (warm.ElapsedMilliseconds < 500) Once(cam with { YawDegrees = v.Yaw + (float)(warmRng.NextDouble() * 90 - 45), PitchDegrees = (float)(warmRng.NextDouble() * 40 - 20) });
                for (int i = 0; i < 2000; i++)
                {
                    var c = cam with { YawDegrees = v.Yaw + (float)(rng.NextDouble() * 90 - 45), PitchDegrees = (float)(rng.NextDouble() * 40 - 20) };
                    long before = GC.GetAllocatedBytesForCurrentThread();
                    long t0 = Stopwatch.GetTimestamp();
                    Once(c);
                    samples.Add((Stopwatch.GetTimestamp() - t0) * 1e6 / Stopwatch.Frequency); // raw ticks: a TimeSpan would round to 0.1 µs
                    bytes += GC.GetAllocatedBytesForCurrentThread() - before;
                    traversals++;
                }
            }
            samples.Sort();
            double median = samples[samples.Count / 2], p99 = samples[(int)(samples.Count * 0.99)];
            if (p.GetValue(json)) CliJson.Write(console.Out, new { medianMicroseconds = Math.Round(median, 2), p99Microseconds = Math.Round(p99, 2), bytesPerTraversal = (double)bytes / traversals, traversals });
            else console.Out.WriteLine($"PView over {traversals:N0} poses: median {median:F2} µs, p99 {p99:F2} µs, {(double)bytes / traversals:F1} bytes allocated per traversal");
            return 0;
        }));
        return cmd;
    }

    /// <summary>Whether a viewpoint's eye lies in its root cell; where it is; the one-line note when it does not.</summary>
    internal sealed record EyeCheck(bool InRoot, CellId? Cell, IReadOnlyList<CellId> Containing, string? Note);

    private static IEnumerable<float[][]> Polys(ScreenRegion r) =>
        r.Polygons.Select(p => p.Vertices.Select(v => new[] { MathF.Round(v.X, 4), MathF.Round(v.Y, 4) }).ToArray());

    /// <summary>Fraction of the screen (NDC area 4) a region covers (its polygons may overlap; clamped at 1).</summary>
    private static float Cover(ScreenRegion r) => MathF.Min(1, r.Polygons.Sum(p => p.Area) / 4);

    private static string F(float v) => WorldCommands.F(v);
}
