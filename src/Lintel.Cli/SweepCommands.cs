using System.CommandLine;
using System.Globalization;
using System.Numerics;
using Lintel.Physics;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>`lintel camera` and `lintel shoot`: the viewer sweep and the missile sweep, without a body.</summary>
internal static class SweepCommands
{
    public static Command Camera(CliConsole console)
    {
        var cell = CellOption("The cell the head is in (its landblock's frame holds --head and --eye).");
        var head = VectorOption("--head", "Where the boom starts: X,Y,Z landblock-local metres.");
        var eye = VectorOption("--eye", "Where the camera wants to be: X,Y,Z in the same frame.");
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("camera", "Sweep the camera's viewer sphere from a head to an eye: where it stops and which cell it is in.") { cell, head, eye, world, json };
        cmd.WithExamples("lintel camera --cell 0xA9B40100 --head 30,97.2,28.3 --eye 30,93,29.5", "lintel camera --cell 0x01F00100 --head 13,16,1.6 --eye 13,12,2.5 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var id = new CellId(CliIds.Parse(p.GetValue(cell)!, "--cell"));
            var h = Vector(p.GetValue(head)!, "--head");
            var e = Vector(p.GetValue(eye)!, "--eye");
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var camera = new ViewerCamera(opened.Graph);
            if (!camera.Update(new Position(id, h), new Position(id, e)))
                throw new WorldDataException($"no cell holds the head {WorldCommands.F(h.X)},{WorldCommands.F(h.Y)},{WorldCommands.F(h.Z)} near {id}");
            var at = camera.Position.Origin;
            if (p.GetValue(json))
                CliJson.Write(console.Out, new { cell = camera.CellId.ToString(), position = WorldCommands.Vec(at), clipped = camera.Clipped, normal = camera.CollisionNormal is { } n ? WorldCommands.Vec(n) : null });
            else
                console.Out.WriteLine($"camera in {camera.CellId} at ({string.Join(", ", WorldCommands.Vec(at).Select(WorldCommands.F))}){(camera.Clipped ? ", clipped short of the eye" : "")}");
            return 0;
        }));
        return cmd;
    }

    public static Command Shoot(CliConsole console)
    {
        var cell = CellOption("The cell the shot starts in.");
        var from = VectorOption("--from", "Launch point: X,Y,Z landblock-local metres.");
        var velocity = VectorOption("--velocity", "X,Y,Z metres per second, each within ±10000.", 10_000);
        var radius = new Option<float>("--radius") { Description = "The projectile sphere's radius, metres, in (0, 10].", DefaultValueFactory = _ => ShapeSweeper.DefaultProjectileRadius }
            .Within(0, 10, minExclusive: true);
        var seconds = new Option<double>("--seconds") { Description = "Longest flight, seconds, in (0, 60].", DefaultValueFactory = _ => 2.0 }.Within(0, 60, minExclusive: true);
        var gravity = new Option<bool>("--gravity") { Description = "Let the shot fall." };
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("shoot", "Fire a projectile (retail's path-clipped missile sweep) and report what it hits, where and when.") { cell, from, velocity, radius, seconds, gravity, world, json };
        cmd.WithExamples("lintel shoot --cell 0xA9B40101 --from 30,102,28 --velocity 0,-20,0", "lintel shoot --cell 0xA9B40014 --from 60,74,28 --velocity 15,0,10 --gravity --seconds 5 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var id = new CellId(CliIds.Parse(p.GetValue(cell)!, "--cell"));
            var f = Vector(p.GetValue(from)!, "--from");
            var v = Vector(p.GetValue(velocity)!, "--velocity", 10_000);
            float r = p.GetValue(radius);
            double s = p.GetValue(seconds);
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var shot = new ShapeSweeper(opened.Graph).Shoot(new Position(id, f), v, r, s, p.GetValue(gravity));
            if (!shot.Succeeded) throw new WorldDataException($"cannot fire from {WorldCommands.F(f.X)},{WorldCommands.F(f.Y)},{WorldCommands.F(f.Z)} near {id}: no cell holds it, or it starts inside something");
            string what = shot.What switch
            {
                ImpactKind.None => "none",
                ImpactKind.CellGeometry => "cell",
                ImpactKind.Terrain => "terrain",
                ImpactKind.BuildingShell => "building",
                ImpactKind.StaticObject => "static",
                _ => "body",
            };
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    hit = shot.Hit,
                    what,
                    cell = shot.Cell.ToString(),
                    position = WorldCommands.Vec(shot.Position.Origin),
                    point = WorldCommands.Vec(shot.Point),
                    normal = WorldCommands.Vec(shot.Normal),
                    time = Math.Round(shot.Time, 5),
                });
            }
            else if (shot.Hit)
                console.Out.WriteLine($"hit {what} in {shot.Cell} at ({string.Join(", ", WorldCommands.Vec(shot.Point).Select(WorldCommands.F))}) after {shot.Time.ToString("0.000", CultureInfo.InvariantCulture)} s, normal ({string.Join(", ", WorldCommands.Vec(shot.Normal).Select(WorldCommands.F))})");
            else
                console.Out.WriteLine($"no hit in {shot.Time.ToString("0.###", CultureInfo.InvariantCulture)} s; the shot ended in {shot.Cell} at ({string.Join(", ", WorldCommands.Vec(shot.Position.Origin).Select(WorldCommands.F))})");
            return 0;
        }));
        return cmd;
    }

    private static Vector3 Vector(string text, string what, float limit = 1e6f) => CliRules.ParseVector(text, what, limit);

    private static Option<string> VectorOption(string name, string description, float limit = 1e6f) =>
        new Option<string>(name) { Description = description, Required = true }.Parses(text => CliRules.ParseVector(text, name, limit));

    /// <summary>A land cell or EnvCell id.</summary>
    private static Option<string> CellOption(string description) =>
        new Option<string>("--cell") { Description = description, Required = true }.Parses(text =>
        {
            if (!new CellId(CliIds.Parse(text, "--cell")).IsInRange) throw new CliUsageException($"--cell {CliRules.Quote(text)}: not a land cell or EnvCell id");
        });
}
