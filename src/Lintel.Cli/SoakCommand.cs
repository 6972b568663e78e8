using System.CommandLine;
using System.Globalization;
using Lintel.Scenarios.Soak;

namespace Lintel.Cli;

/// <summary>`lintel soak`: many bodies walking at random across a world, with the invariants checked every tick.</summary>
internal static class SoakCommand
{
    public static Command Create(CliConsole console)
    {
        var bodyTicks = new Option<long>("--body-ticks") { Description = "Body-ticks to run (bodies × ticks), 1..10000000000.", Required = true }.Within(1, 10_000_000_000);
        var bodies = new Option<int>("--bodies") { Description = "Bodies at once (in groups of 4 that meet each other), 1..10000.", DefaultValueFactory = _ => 16 }.Within(1, 10_000);
        var seed = new Option<int?>("--seed") { Description = "Seed of every random choice, 0 or more (default: a fresh one, printed)." }.Within(0, int.MaxValue);
        var captures = new Option<string>("--captures") { Description = "Folder for the captures of violations.", DefaultValueFactory = _ => "soak-captures" }.IsPath();
        var json = new Option<bool>("--json") { Description = "Machine-readable result: bodyTicks, violations by kind, cellChanges, seconds." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("soak", "Walk many bodies at random across a world (goals, speeds, turns, jumps, shoves, into walls and each other) and check the invariants every tick; a violation writes a capture that `lintel walk --replay` re-runs.")
        {
            bodyTicks, bodies, seed, captures, world, json,
        };
        cmd.WithExamples("lintel soak --body-ticks 1000000", "lintel soak --body-ticks 100000 --bodies 64 --seed 42 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            long n = p.GetValue(bodyTicks);
            int b = p.GetValue(bodies);
            int s = p.GetValue(seed) ?? Random.Shared.Next(int.MaxValue);
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var shape = WalkCommands.BodyShapeFor(opened);
            var spawns = SoakRunner.SpawnPoints(opened.Graph, shape, opened.Source.LandblockIds(), opened.Manifest);
            if (spawns.Count == 0) throw new CliUsageException($"{opened.Directory}: no place in the world takes a body");
            var dir = Path.GetFullPath(p.GetValue(captures)!);
            console.Error.WriteLine($"soak seed {s}: {n:N0} body-ticks, {b} bodies, {spawns.Count} spawn points");
            var runner = new SoakRunner(opened.Graph, shape, spawns, new SoakOptions { BodyTicks = n, Bodies = b, Seed = s, CaptureDirectory = dir });
            long step = Math.Max(1, n / 20), next = step;
            var report = runner.Run(done =>
            {
                if (done < next) return;
                next = (done / step + 1) * step;
                console.Error.WriteLine($"  {done:N0} body-ticks");
            });
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    seed = report.Seed,
                    bodyTicks = report.BodyTicks,
                    bodies = b,
                    violations = report.Violations.ToDictionary(kv => JsonName(kv.Key), kv => kv.Value),
                    totalViolations = report.TotalViolations,
                    cellChanges = report.CellChanges,
                    placements = report.Placements,
                    seconds = Math.Round(report.Seconds, 2),
                    fingerprint = report.Fingerprint.ToString("X16"),
                    details = report.Details.Select(d => new { kind = JsonName(d.Kind), d.Group, d.Body, d.Round, cell = d.Cell.ToString(), position = WorldCommands.Vec(d.Position), d.Detail, d.Capture }),
                });
            }
            else
            {
                var o = console.Out;
                o.WriteLine($"soak seed {report.Seed}: {report.BodyTicks:N0} body-ticks, {report.CellChanges:N0} cell changes, {report.Placements:N0} placements in {report.Seconds.ToString("F1", CultureInfo.InvariantCulture)} s");
                foreach (var (kind, count) in report.Violations) o.WriteLine($"  {JsonName(kind),-28} {count}");
                foreach (var d in report.Details.Take(10)) o.WriteLine($"  round {d.Round} group {d.Group} body {d.Body}: {JsonName(d.Kind)}: {d.Detail}{(d.Capture != null ? $" (capture {d.Capture})" : "")}");
                o.WriteLine(report.TotalViolations == 0 ? "0 violations" : $"{report.TotalViolations} violations; replay a capture with `lintel walk --replay FILE`");
            }
            return report.TotalViolations == 0 ? 0 : LintelCli.Failure;
        }));
        return cmd;
    }

    /// <summary>PascalCase kind → kebab-case JSON key (CellDoesNotContainFoot → cell-does-not-contain-foot).</summary>
    internal static string JsonName(SoakViolationKind kind) =>
        string.Concat(kind.ToString().Replace("PView", "Pview", StringComparison.Ordinal).Select((c, i) => char.IsUpper(c) && i > 0 ? "-" + char.ToLowerInvariant(c) : char.ToLowerInvariant(c).ToString()));
}
