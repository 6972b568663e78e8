using System.CommandLine;
using System.Globalization;
using System.Numerics;
using System.Text.Json;
using Lintel.Dat.Textures;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Scenarios;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Cli;

/// <summary>
/// `lintel demo`: the newcomer's tour. Builds the sample world if needed, then walks a physics body from the
/// street into the cottage, through the main room, down the cellar stairs and back out, and then through the
/// dungeon. Two viewer spheres follow the body (<see cref="ViewerCamera"/>): the first-person eye, carried every tick
/// from the body's cell up to its head and eye, and a third-person camera swept on from the head to a boom behind and
/// above it, which stops short of walls; each carries its own cell. Every tick PView runs twice — rooted at the eye's
/// cell (the first-person view; the body's physics cell is the body's, and differs where the eye has crossed a portal
/// the foot has not) and rooted at the camera's cell; each cell change of the body, each crossing of the camera into a
/// cell other than the body's, and each stop is a key frame, rendered to two PNGs, one per root. Writes tour.jsonl and
/// prints a table of cell changes and visible-cell counts.
/// </summary>
internal static class DemoCommand
{
    private sealed record Stop(string Place, bool Teleport = false, float Speed = 4);

    private static readonly Stop[] Tour =
    [
        new("street.cottage-door", Teleport: true),
        new("cottage.vestibule"),
        new("cottage.main"),
        new("cottage.cellar"),
        new("cottage.main"),
        new("street.cottage-door"),
        new("dungeon.entrance", Teleport: true),
        new("dungeon.ramp-top"),
        new("dungeon.far-wing", Speed: 11.8f), // a kilometre of corridor: run (retail's run speed)
    ];

    /// <summary>The first-person eye above the body's origin.</summary>
    private static readonly Vector3 EyeHeight = new(0, 0, 1.6f);

    /// <summary>Where the third-person camera wants to be: this far behind the head along the heading …</summary>
    private const float BoomBack = 3;

    /// <summary>… and this far above it.</summary>
    private const float BoomUp = 0.8f;

    /// <summary>The overlay colour naming a frame's root: the body's cell …</summary>
    private static readonly Rgba BodyRootColor = new(90, 255, 90);

    /// <summary>… or the camera's.</summary>
    private static readonly Rgba CameraRootColor = new(255, 150, 40);

    public static Command Create(CliConsole console)
    {
        var output = new Option<string>("--out") { Description = "Folder for tour.jsonl and the key-frame PNGs.", DefaultValueFactory = _ => "lintel-demo" }.IsPath();
        var world = WorldCommands.WorldOption();
        var size = ViewCommands.SizeOption("640x360");
        var cmd = new Command("demo", "The tour: walk the sample world with the physics body and a third-person camera, run PView every tick from the body's cell and from the camera's, render key frames.") { output, world, size };
        cmd.WithExamples("lintel demo", "lintel demo --out tour --size 1280x720");
        cmd.SetAction(p => LintelCli.Guard(console, () => Run(console, p.GetValue(output)!, p.GetValue(world), p.GetValue(size)!)));
        return cmd;
    }

    private static int Run(CliConsole console, string dir, string? worldDir, string sizeText)
    {
        var (width, height) = ViewCommands.ParseSize(sizeText);
        Directory.CreateDirectory(dir);
        using var world = OpenedWorld.Open(worldDir, console);
        var manifest = world.Manifest ?? throw new CliUsageException($"{world.Directory} has no manifest.json: the tour walks between named places");
        // The body is shadowed into its cells so the third-person view draws it; the camera passes through it.
        var shadows = new ObjectShadows();
        var body = new PhysicsBody(world.Graph, WalkCommands.BodyShapeFor(world), shadows);
        var viewer = new ViewerCamera(world.Graph, shadows);
        var eye = new ViewerCamera(world.Graph, shadows); // the first-person eye, its cell carried up from the body's
        var bodyView = new PView(world.Graph); // the first-person eye is inside the body: it is not drawn
        var cameraView = new PView(world.Graph, shadows);
        var o = console.Out;
        o.WriteLine($"Lintel tour of {world.Directory}");
        o.WriteLine("Membership is carried through the sweep: the cell changes only when an accepted sub-step crosses into another cell.");
        o.WriteLine("The third-person camera is swept from the body's head to its boom and carries its own cell the same way.");
        o.WriteLine("Every tick, PView runs from the eye's cell (first person, carried up from the body's) and from the camera's cell (third person).");
        o.WriteLine();
        o.WriteLine($"{"tick",6}  {"event",-34} {"physics cell",-12} {"kind",-8} {"visible",7}  {"landscape",-9}  {"camera cell",-12} {"visible",7}  {"landscape",-9}  frame");

        using var log = new StreamWriter(Path.Combine(dir, "tour.jsonl"));
        int tick = 0, frames = 0, changes = 0, cameraChanges = 0, splitTicks = 0;
        int rootMismatches = 0, cameraRootMismatches = 0, cameraInSolid = 0, cameraWithoutCell = 0, eyeApart = 0;
        var heading = Vector3.UnitY;
        string? pendingEvent = null;
        bool placing = false;
        body.CellChanged += (_, e) =>
        {
            changes++;
            pendingEvent = $"{e.OldCell} → {e.NewCell}";
        };
        viewer.CellChanged += (_, e) =>
        {
            if (placing) return; // a teleport, not a crossing
            cameraChanges++;
            // A key frame when the camera crosses into a cell that is not the body's (catching up with it is not one).
            if (e.NewCell != body.CellId) pendingEvent ??= $"camera {e.OldCell} → {e.NewCell}";
        };

        // One tick's views: the camera swept to its boom, then PView from each root, with the checks.
        (FramePlan Body, FramePlan? Camera) Views()
        {
            var head = body.Position.Origin + ViewerCamera.DefaultPivotOffset;
            var flat = new Vector3(heading.X, heading.Y, 0);
            var back = flat.LengthSquared() > 1e-6f ? Vector3.Normalize(flat) : Vector3.UnitY; // level, even on the stairs
            viewer.Update(body, new Position(body.Position.Cell, head - back * BoomBack + new Vector3(0, 0, BoomUp)));
            eye.UpdateFirstPerson(body, EyeHeight);
            var bodyPlan = bodyView.BuildFrame(FirstPerson(eye, heading, 16f / 9), EyeCell(eye));
            if (bodyPlan.Root != eye.CellId) rootMismatches++;
            if (eye.CellId != body.CellId) eyeApart++;
            FramePlan? cameraPlan = null;
            if (viewer.Cell is { } cameraCell)
            {
                cameraPlan = cameraView.BuildFrame(ThirdPerson(viewer, body, heading, 16f / 9), cameraCell.Id);
                if (cameraPlan.Root != viewer.CellId) cameraRootMismatches++;
                if (EyeInsideSolid(cameraCell, viewer.Position.Origin)) cameraInSolid++;
                if (cameraCell.Id != body.Cell!.Id) splitTicks++;
            }
            else cameraWithoutCell++; // retail draws nothing then; the tour must never get here
            return (bodyPlan, cameraPlan);
        }

        void Frame(string evt)
        {
            var name = $"frame-{++frames:D2}";
            var bodyCell = body.Cell!.Id;
            var bodyPlan = bodyView.BuildFrame(FirstPerson(eye, heading, (float)width / height), EyeCell(eye));
            Write(bodyPlan, $"{name}-body.png", BodyRootColor);
            string cameraColumns = $"{"-",-12} {"",7}  {"",-9}";
            if (viewer.Cell is { } cameraCell)
            {
                var cameraPlan = cameraView.BuildFrame(ThirdPerson(viewer, body, heading, (float)width / height), cameraCell.Id);
                Write(cameraPlan, $"{name}-camera.png", CameraRootColor);
                cameraColumns = $"{cameraCell.Id,-12} {cameraPlan.VisibleCells.Count(),7}  {(cameraPlan.LandscapeDrawn ? "drawn" : "-"),-9}";
            }
            o.WriteLine($"{tick,6}  {Truncate(evt, 34),-34} {bodyCell,-12} {(bodyCell.IsEnvCell ? "EnvCell" : "LandCell"),-8} {bodyPlan.VisibleCells.Count(),7}  {(bodyPlan.LandscapeDrawn ? "drawn" : "-"),-9}  {cameraColumns}  {name}");
        }

        void Write(FramePlan plan, string file, Rgba color)
        {
            var rendered = ViewCommands.RenderPlan(world, plan, width, height, overlay: true);
            LabelRoot(rendered.Color, plan.Root, color);
            Lintel.Render.PngFile.Write(Path.Combine(dir, file), rendered.Color);
        }

        void Log(string? evt, (FramePlan Body, FramePlan? Camera) plans)
        {
            log.WriteLine(JsonSerializer.Serialize(new
            {
                tick,
                physicsCell = body.Cell!.Id.ToString(),
                eyeCell = eye.CellId.ToString(),
                eyePosition = WorldCommands.Vec(eye.Position.Origin), // in the eye cell's landblock frame
                bodyRoot = plans.Body.Root.ToString(),
                position = WorldCommands.Vec(body.Position.Origin),
                visibleCells = plans.Body.VisibleCells.Select(c => c.ToString()),
                landscapeDrawn = plans.Body.LandscapeDrawn,
                cameraCell = viewer.CellId.ToString(),
                cameraRoot = plans.Camera?.Root.ToString(),
                cameraPosition = WorldCommands.Vec(viewer.Position.Origin), // in the camera cell's landblock frame
                cameraClipped = viewer.Clipped,
                cameraVisibleCells = plans.Camera?.VisibleCells.Select(c => c.ToString()),
                cameraLandscapeDrawn = plans.Camera?.LandscapeDrawn,
                @event = evt,
            }));
        }

        foreach (var stop in Tour)
        {
            var place = manifest.FindPlace(stop.Place) ?? throw new CliUsageException($"the world has no place '{stop.Place}'");
            if (stop.Teleport)
            {
                placing = true;
                body.Place(new Position(place.CellId, place.Point));
                var placed = Views();
                placing = false;
                pendingEvent = null; // the placement's own cell changes (the body's and the camera's) are this row
                Log($"placed at {stop.Place}", placed);
                Frame($"placed at {stop.Place}");
                continue;
            }
            var route = new RouteFollower(RoutePlanner.Route(world.Graph, body.Position, place.CellId, place.Point), body.Position.Cell);
            int budget = (int)(route.Length / stop.Speed * 30 * 2) + 600;
            for (int i = 0; i < budget && route.TryNextVelocity(body, stop.Speed, out var walk); i++)
            {
                heading = Vector3.Normalize(walk);
                tick++;
                body.Tick(1 / 30.0, walk);
                var plans = Views();
                Log(pendingEvent, plans);
                if (pendingEvent != null)
                {
                    Frame(pendingEvent);
                    pendingEvent = null;
                }
            }
            Frame(route.Arrived ? $"arrived at {stop.Place}" : $"stopped short of {stop.Place}");
        }
        o.WriteLine();
        o.WriteLine($"{tick} ticks, {changes} body cell changes, {cameraChanges} camera cell changes, {frames} key frames (each frame-NN-body.png and frame-NN-camera.png) in {Path.GetFullPath(dir)}.");
        o.WriteLine(rootMismatches == 0
            ? $"On every tick the first-person PView root was the eye's cell (see tour.jsonl); it was not the body's physics cell on {eyeApart} ticks."
            : $"The first-person PView root differed from the eye's cell on {rootMismatches} ticks.");
        o.WriteLine(cameraRootMismatches == 0 && cameraWithoutCell == 0
            ? $"On every tick the camera-rooted PView root was the camera's cell; it was not the body's on {splitTicks} ticks."
            : $"The camera-rooted PView root differed from the camera's cell on {cameraRootMismatches} ticks, and the camera had no cell on {cameraWithoutCell}.");
        o.WriteLine(cameraInSolid == 0 ? "The camera never ended inside solid." : $"The camera ended inside solid on {cameraInSolid} ticks.");
        return rootMismatches == 0 && cameraRootMismatches == 0 && cameraWithoutCell == 0 && cameraInSolid == 0 ? 0 : LintelCli.Failure;
    }

    /// <summary>The first-person eye: where the eye's sweep put it (in its cell's landblock), looking along the body's heading.</summary>
    private static Camera FirstPerson(ViewerCamera eye, Vector3 heading, float aspect) =>
        new(eye.Position.Cell.Landblock, eye.Position.Origin, MathF.Atan2(heading.X, heading.Y) * 180 / MathF.PI, -8, 70, aspect);

    /// <summary>The first-person root: the eye's carried cell (a placed body's eye always has one: its sweep starts inside the body).</summary>
    private static CellId EyeCell(ViewerCamera eye) => eye.Cell?.Id ?? throw new InvalidOperationException($"the first-person eye at {eye.Position.Origin} has no cell");

    /// <summary>The third-person eye: where the swept camera ended (in its cell's landblock), looking at the body's head.</summary>
    private static Camera ThirdPerson(ViewerCamera viewer, PhysicsBody body, Vector3 heading, float aspect)
    {
        var head = body.Position with { Frame = new AFrame(body.Position.Origin + ViewerCamera.DefaultPivotOffset, Quaternion.Identity) };
        var look = viewer.Position.OffsetTo(head);
        float yaw, pitch;
        if (look.LengthSquared() < 0.01f) // pulled all the way in: look along the heading
        {
            yaw = MathF.Atan2(heading.X, heading.Y) * 180 / MathF.PI;
            pitch = -8;
        }
        else
        {
            yaw = MathF.Atan2(look.X, look.Y) * 180 / MathF.PI;
            pitch = MathF.Asin(Math.Clamp(look.Z / look.Length(), -1, 1)) * 180 / MathF.PI;
        }
        return new Camera(viewer.Position.Cell.Landblock, viewer.Position.Origin, yaw, pitch, 70, aspect);
    }

    /// <summary>
    /// The camera tests' check: the viewer sphere (a hair smaller, so touching is allowed) overlaps no solid of its
    /// cell and, indoors, its centre is in the cell; outdoors it is above the terrain.
    /// </summary>
    private static bool EyeInsideSolid(ObjCell cell, Vector3 eye)
    {
        float r = ViewerCamera.ViewerSphere.Radius;
        if (cell is EnvCell env)
            return env.Structure.PhysicsBsp.SphereIntersectsSolid(new Sphere(env.Frame.GlobalToLocal(eye), r - 0.01f), true) || !env.PointInCell(eye);
        if (cell is LandCell land)
        {
            float ground = land.TriangleAt(eye.X, eye.Y).PlaneHeightAt(eye.X, eye.Y);
            return eye.Z - r < ground - 0.01f;
        }
        return false;
    }

    /// <summary>Names the frame's root in its top-left corner: the landblock and the cell, in the root kind's colour.</summary>
    private static void LabelRoot(RgbaImage image, CellId root, Rgba color)
    {
        OverlayPainter.Label(image, 4 + 17, 4 + 7, root.Landblock, color);
        OverlayPainter.Label(image, 4 + 34 + 4 + 17, 4 + 7, root.CellPart, color);
    }

    private static string Truncate(string s, int n) => s.Length <= n ? s : s[..(n - 1)] + "…";

    internal static string F(float v) => v.ToString("0.##", CultureInfo.InvariantCulture);
}
