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
        var cell = new Option<string>("--cell") { Description = "The cell the head is in (its landblock's frame holds --head and --eye).", Required = true };
        var head = new Option<string>("--head") { Description = "Where the boom starts: X,Y,Z landblock-local metres.", Required = true };
        var eye = new Option<string>("--eye") { Description = "Where the camera wants to be: X,Y,Z in the same frame.", Required = true };
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("camera", "Sweep the camera's viewer sphere from a head to an eye: where it stops and which cell it is in.") { cell, head, eye, world, json };
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var id = new CellId(CliIds.Parse(p.GetValue(cell)!, "--cell"));
            if (!id.IsInRange) throw new CliUsageException($"--cell {p.GetValue(cell)}: not a land cell or EnvCell id");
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
        var cell = new Option<string>("--cell") { Description = "The cell the shot starts in.", Required = true };
        var from = new Option<string>("--from") { Description = "Launch point: X,Y,Z landblock-local metres.", Required = true };
        var velocity = new Option<string>("--velocity") { Description = "X,Y,Z metres per second.", Required = true };
        var radius = new Option<float>("--radius") { Description = "The projectile sphere's radius, metres.", DefaultValueFactory = _ => ShapeSweeper.DefaultProjectileRadius };
        var seconds = new Option<double>("--seconds") { Description = "Longest flight, seconds.", DefaultValueFactory = _ => 2.0 };
        var gravity = new Option<bool>("--gravity") { Description = "Let the shot fall." };
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("shoot", "Fire a projectile (retail's path-clipped missile sweep) and report what it hits, where and when.") { cell, from, velocity, radius, seconds, gravity, world, json };
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var id = new CellId(CliIds.Parse(p.GetValue(cell)!, "--cell"));
            if (!id.IsInRange) throw new CliUsageException($"--cell {p.GetValue(cell)}: not a land cell or EnvCell id");
            var f = Vector(p.GetValue(from)!, "--from");
            var v = Vector(p.GetValue(velocity)!, "--velocity");
            float r = p.GetValue(radius);
            double s = p.GetValue(seconds);
            if (!(r > 0) || r > 10) throw new CliUsageException("--radius must be in (0, 10]");
            if (!(s > 0) || s > 60) throw new CliUsageException("--seconds must be in (0, 60]");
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

    private static Vector3 Vector(string text, string what)
    {
        var parts = text.Split(',');
        var v = new float[3];
        if (parts.Length != 3 || !parts.Select((x, i) => float.TryParse(x, NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) && float.IsFinite(v[i])).All(ok => ok))
            throw new CliUsageException($"{what} '{text}': use three finite numbers X,Y,Z");
        return new Vector3(v[0], v[1], v[2]);
    }
}
