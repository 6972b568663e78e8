using System.CommandLine;
using System.Globalization;
using System.Numerics;
using System.Text.Json;
using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>
/// `lintel demo`: the newcomer's tour. Builds the sample world if needed, then walks a physics body from the
/// street into the cottage, through the main room, down the cellar stairs and back out, and then through the
/// dungeon. Every tick runs PView from the body's physics cell; each cell change and each stop is a key frame,
/// rendered to PNG. Writes tour.jsonl and prints a table of cell changes and visible-cell counts.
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

    public static Command Create(CliConsole console)
    {
        var output = new Option<string>("--out") { Description = "Folder for tour.jsonl and the key-frame PNGs.", DefaultValueFactory = _ => "lintel-demo" };
        var world = WorldCommands.WorldOption();
        var size = new Option<string>("--size") { Description = "Key-frame size WxH.", DefaultValueFactory = _ => "640x360" };
        var cmd = new Command("demo", "The tour: walk the sample world with the physics body, run PView every tick from its cell, render key frames.") { output, world, size };
        cmd.SetAction(p => LintelCli.Guard(console, () => Run(console, p.GetValue(output)!, p.GetValue(world), p.GetValue(size)!)));
        return cmd;
    }

    private static int Run(CliConsole console, string dir, string? worldDir, string sizeText)
    {
        var (width, height) = ViewCommands.ParseSize(sizeText);
        Directory.CreateDirectory(dir);
        using var world = OpenedWorld.Open(worldDir, console);
        var manifest = world.Manifest ?? throw new CliUsageException($"{world.Directory} has no manifest.json: the tour walks between named places");
        var body = new PhysicsBody(world.Graph, WalkCommands.BodyShapeFor(world));
        var pview = new PView(world.Graph);
        var o = console.Out;
        o.WriteLine($"Lintel tour of {world.Directory}");
        o.WriteLine("Membership is carried through the sweep: the cell changes only when an accepted sub-step crosses into another cell.");
        o.WriteLine("Every tick, PView runs from the body's physics cell; the camera eye is only the projection.");
        o.WriteLine();
        o.WriteLine($"{"tick",6}  {"event",-34} {"physics cell",-12} {"kind",-8} {"visible",7}  {"landscape",-9}  frame");

        using var log = new StreamWriter(Path.Combine(dir, "tour.jsonl"));
        int tick = 0, frames = 0, changes = 0, rootMismatches = 0;
        var heading = Vector3.UnitY;
        string? pendingEvent = null;
        body.CellChanged += (_, e) =>
        {
            changes++;
            pendingEvent = $"{e.OldCell} → {e.NewCell}";
        };

        void Frame(string evt)
        {
            var eye = body.Position.Origin + new Vector3(0, 0, 1.6f);
            float yaw = MathF.Atan2(heading.X, heading.Y) * 180 / MathF.PI;
            var camera = new Camera(body.Position.Cell.Landblock, eye, yaw, -8, 70, (float)width / height);
            var rendered = ViewCommands.RenderFrame(world, camera, body.Cell!.Id, width, height, overlay: true, out var plan);
            var file = $"frame-{++frames:D2}.png";
            Lintel.Render.PngFile.Write(Path.Combine(dir, file), rendered.Color);
            var cell = body.Cell!.Id;
            o.WriteLine($"{tick,6}  {Truncate(evt, 34),-34} {cell,-12} {(cell.IsEnvCell ? "EnvCell" : "LandCell"),-8} {plan.VisibleCells.Count(),7}  {(plan.LandscapeDrawn ? "drawn" : "-"),-9}  {file}");
        }

        void Log(string? evt, FramePlan plan)
        {
            log.WriteLine(JsonSerializer.Serialize(new
            {
                tick,
                physicsCell = body.Cell!.Id.ToString(),
                pviewRoot = plan.Root.ToString(),
                position = WorldCommands.Vec(body.Position.Origin),
                visibleCells = plan.VisibleCells.Select(c => c.ToString()),
                landscapeDrawn = plan.LandscapeDrawn,
                @event = evt,
            }));
        }

        foreach (var stop in Tour)
        {
            var place = manifest.FindPlace(stop.Place) ?? throw new CliUsageException($"the world has no place '{stop.Place}'");
            if (stop.Teleport)
            {
                body.Place(new Position(place.CellId, place.Point));
                pendingEvent = null; // the placement's own cell change is this row
                Log($"placed at {stop.Place}", pview.BuildFrame(Cam(body, heading), body.Cell!.Id));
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
                var plan = pview.BuildFrame(Cam(body, heading), body.Cell!.Id);
                if (plan.Root != body.Cell!.Id) rootMismatches++;
                Log(pendingEvent, plan);
                if (pendingEvent != null)
                {
                    Frame(pendingEvent);
                    pendingEvent = null;
                }
            }
            Frame(route.Arrived ? $"arrived at {stop.Place}" : $"stopped short of {stop.Place}");
        }
        o.WriteLine();
        o.WriteLine($"{tick} ticks, {changes} cell changes, {frames} key frames in {Path.GetFullPath(dir)}.");
        o.WriteLine(rootMismatches == 0 ? "On every tick the PView root was the body's physics cell (see tour.jsonl)." : $"PView root differed from the physics cell on {rootMismatches} ticks.");
        return rootMismatches == 0 ? 0 : LintelCli.Failure;
    }

    private static Camera Cam(PhysicsBody body, Vector3 heading) =>
        new(body.Position.Cell.Landblock, body.Position.Origin + new Vector3(0, 0, 1.6f), MathF.Atan2(heading.X, heading.Y) * 180 / MathF.PI, -8, 70, 16f / 9);

    private static string Truncate(string s, int n) => s.Length <= n ? s : s[..(n - 1)] + "…";

    internal static string F(float v) => v.ToString("0.##", CultureInfo.InvariantCulture);
}
