using System.CommandLine;
using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>`lintel walk` and `lintel bench walk`: the physics body on a world.</summary>
internal static class WalkCommands
{
    public static Command Walk(CliConsole console)
    {
        var scenario = new Option<string?>("--scenario") { Description = "A scenario by name (see --list) or a scenario .json file." };
        var list = new Option<bool>("--list") { Description = "List the built-in scenarios." };
        var from = new Option<string?>("--from") { Description = "Ad-hoc walk start: CELL:X,Y,Z (landblock-local metres)." }.Parses(text => ParseStart(text));
        var to = new Option<string?>("--to") { Description = "Ad-hoc walk target: X,Y,Z in the start cell's landblock frame; the walk reports whether it got there (exit 1 if not)." }
            .Parses(text => CliRules.ParseVector(text, "--to"));
        var speed = new Option<float>("--speed") { Description = "Walking speed for --to, m/s, in (0, 1000].", DefaultValueFactory = _ => 4f }.Within(0, 1000, minExclusive: true);
        var mode = new Option<string>("--mode") { Description = "swept (retail) or static (the re-derive bug, for comparison).", DefaultValueFactory = _ => "swept" };
        mode.AcceptOnlyFromAmong("swept", "static");
        var record = new Option<string?>("--record") { Description = "Write every tick as JSON lines to this file." }.IsPath();
        var replay = new Option<string?>("--replay") { Description = "Replay a recorded walk and report the first divergence." }.IsPath();
        var json = new Option<bool>("--json") { Description = "Machine-readable summary." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("walk", "Walk a physics body through a world and report every cell change.") { scenario, list, from, to, speed, mode, record, replay, world, json };
        cmd.Conflicts(list, "--list only lists the scenarios", scenario, from, to, speed, mode, record, replay);
        cmd.Conflicts(replay, "a replay re-runs the capture's own start, route and mode", scenario, from, to, speed, mode, record);
        cmd.Conflicts(scenario, "a scenario has its own start, route and speed", from, to, speed);
        cmd.WithExamples("lintel walk --list", "lintel walk --scenario cottage-door", "lintel walk --from 0xA9B4000C:30,93.7,26.705 --to 30,102,26.705", "lintel walk --scenario cottage-door --mode static", "lintel walk --scenario cellar-stairs --record cellar.jsonl", "lintel walk --replay cellar.jsonl");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            if (p.GetValue(list))
            {
                foreach (var s in Scenarios.All()) console.Out.WriteLine($"{s.Name,-22} {s.Description}");
                return 0;
            }
            var m = p.GetValue(mode) switch
            {
                "swept" => MembershipMode.Swept,
                "static" => MembershipMode.StaticRederive,
                var other => throw new CliUsageException($"--mode {other}: use swept or static"),
            };
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            if (p.GetValue(replay) is string capture)
            {
                var r = WalkReplay.Replay(opened.Graph, capture);
                if (p.GetValue(json)) CliJson.Write(console.Out, new { ticks = r.TicksCompared, divergence = r.Divergence, note = r.Note });
                else
                {
                    console.Out.WriteLine(r.Divergence == null ? $"replayed {r.TicksCompared} ticks: identical" : $"diverged after {r.TicksCompared} ticks: {r.Divergence}");
                    if (r.Note != null) console.Out.WriteLine($"the capture was written for: {r.Note}");
                }
                return r.Divergence == null ? 0 : LintelCli.Failure;
            }
            WalkScenario sc;
            Vector3? target = null;
            if (p.GetValue(scenario) is string name) sc = Scenarios.Find(name);
            else if (p.GetValue(from) is string f && p.GetValue(to) is string t)
            {
                sc = AdHoc(f, t, p.GetValue(speed));
                target = CliRules.ParseVector(t, "--to");
            }
            else throw new CliUsageException("give --scenario NAME, --list, --replay FILE, or --from CELL:X,Y,Z --to X,Y,Z");
            var shape = BodyShapeFor(opened);
            var runner = new WalkRunner(opened.Graph, opened.Manifest, shape);
            bool quiet = p.GetValue(json);
            using var recorder = p.GetValue(record) is string path ? WalkRecorder.ToFile(path) : null;
            var result = runner.Run(sc, m, c =>
            {
                if (!quiet) console.Out.WriteLine($"tick {c.Tick,5}: {c.From} → {c.To}  at ({F(c.Position.X)}, {F(c.Position.Y)}, {F(c.Position.Z)}){(c.Spurious ? "  spurious: no portal or land-cell edge between the two positions" : "")}");
            }, recorder);
            var broken = sc.Expect?.Check(result) ?? [];
            // The ad-hoc walk's target, reached when the body stands within ReachedWithin of it across the ground.
            float? missedBy = target is { } goal ? Vector2.Distance(new Vector2(result.FinalPosition.X, result.FinalPosition.Y), new Vector2(goal.X, goal.Y)) : null;
            bool reached = missedBy is not float d || d <= ReachedWithin;
            if (quiet)
            {
                CliJson.Write(console.Out, new
                {
                    scenario = result.Scenario,
                    startCell = result.Start.Cell.ToString(),
                    startPosition = WorldCommands.Vec(result.Start.Origin),
                    mode = m == MembershipMode.Swept ? "swept" : "static",
                    ticks = result.Ticks,
                    cellChanges = result.CellChanges.Count,
                    spuriousChanges = result.SpuriousChanges,
                    finalCell = result.FinalCell.ToString(),
                    finalPosition = WorldCommands.Vec(result.FinalPosition),
                    maxPenetration = result.MaxPenetration,
                    grounded = result.EndsGrounded,
                    visitedCells = result.VisitedCells.Select(c => c.ToString()),
                    expectationsMet = sc.Expect == null ? (bool?)null : broken.Count == 0,
                    failedExpectations = broken,
                    targetReached = target == null ? (bool?)null : reached,
                    targetDistance = missedBy is float md ? MathF.Round(md, 3) : (float?)null,
                });
            }
            else
            {
                if (result.StartShift > 0.01f)
                    console.Out.WriteLine($"start moved {F(result.StartShift)} m to ({string.Join(", ", WorldCommands.Vec(result.Start.Origin).Select(F))}) in {result.Start.Cell}: the requested spot is blocked");
                console.Out.WriteLine($"{result.Scenario} ({(m == MembershipMode.Swept ? "swept" : "static")}): {result.Ticks} ticks, {result.CellChanges.Count} cell changes, {result.SpuriousChanges} spurious");
                console.Out.WriteLine($"final cell {result.FinalCell} at ({string.Join(", ", WorldCommands.Vec(result.FinalPosition).Select(F))}), {(result.EndsGrounded ? "grounded" : "airborne")}, max penetration {result.MaxPenetration * 1000:F2} mm");
                if (target is { } g && missedBy is float miss)
                    console.Out.WriteLine(reached
                        ? $"reached the target ({F(g.X)}, {F(g.Y)}, {F(g.Z)}): {F(miss)} m from it"
                        : $"did not reach the target ({F(g.X)}, {F(g.Y)}, {F(g.Z)}): stopped {F(miss)} m from it after {result.Ticks} ticks");
                if (sc.Expect != null && broken.Count == 0) console.Out.WriteLine("expectations met");
            }
            if (broken.Count > 0)
            {
                console.Error.WriteLine($"lintel: {result.Scenario}: {broken.Count} expectation(s) failed: {string.Join("; ", broken)}");
                return LintelCli.Failure;
            }
            if (!reached)
            {
                console.Error.WriteLine($"lintel: the walk did not reach --to: it stopped {F(missedBy!.Value)} m away, in {result.FinalCell}");
                return LintelCli.Failure;
            }
            return 0;
        }));
        return cmd;
    }

    public static Command BenchWalk(CliConsole console)
    {
        var seconds = new Option<double>("--seconds") { Description = "How long to measure, in (0, 3600].", DefaultValueFactory = _ => 3.0 }.Within(0, 3600, minExclusive: true);
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cold = new Option<bool>("--cold") { Description = "Time this process's start instead: from process start to the first 1,000 and 100,000 transitions, against the steady-state time of 100,000 (run it as a fresh process)." };
        var cmd = new Command("walk", "Transitions per second and bytes allocated per transition, on this machine and world.") { seconds, cold, world, json };
        cmd.Conflicts(cold, "a cold run measures fixed counts of transitions, not a time", seconds);
        cmd.WithExamples("lintel bench walk", "lintel bench walk --seconds 10 --json", "lintel bench walk --cold");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            double s = p.GetValue(seconds);
            var sinceStart = p.GetValue(cold) ? ColdStart.Clock() : null;
            var commandAt = sinceStart?.Invoke() ?? TimeSpan.Zero;
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var manifest = opened.Manifest ?? throw new CliUsageException($"{opened.Directory} has no manifest.json naming the places of the benchmark walk");
            var walk = new MixedWalk(opened.Graph, manifest, BodyShapeFor(opened), MixedWalk.SampleLegs);
            if (sinceStart != null)
            {
                ColdStart.Report(console, p.GetValue(json), ColdStart.Measure(walk, sinceStart, commandAt));
                return 0;
            }
            walk.Run(); // warm up: landblocks loaded, JIT
            long transitions = 0, bytes = 0;
            var sw = Stopwatch.StartNew();
            while (sw.Elapsed.TotalSeconds < s)
            {
                long before = GC.GetAllocatedBytesForCurrentThread();
                transitions += walk.Run();
                bytes += GC.GetAllocatedBytesForCurrentThread() - before;
            }
            double tps = transitions / sw.Elapsed.TotalSeconds;
            double bpt = transitions == 0 ? 0 : (double)bytes / transitions;
            if (p.GetValue(json)) CliJson.Write(console.Out, new { transitionsPerSecond = Math.Round(tps), bytesPerTransition = Math.Round(bpt, 1), transitions, seconds = sw.Elapsed.TotalSeconds });
            else console.Out.WriteLine($"{tps:N0} transitions/s, {bpt:N1} bytes allocated per transition, over {transitions:N0} transitions of a mixed walk (terrain, a door, rooms, stairs, a dungeon)");
            return 0;
        }));
        return cmd;
    }

    public static Command BenchCrowd(CliConsole console)
    {
        var bodies = new Option<int>("--bodies") { Description = "How many bodies (1..1000000).", DefaultValueFactory = _ => 10_000 }.Within(1, 1_000_000);
        var landblocks = new Option<int>("--landblocks") { Description = "How many landblocks they are spread over (cloned from --landblock), 1..4096.", DefaultValueFactory = _ => 100 }.Within(1, 4096);
        var source = new Option<string>("--landblock") { Description = "The landblock whose terrain is cloned.", DefaultValueFactory = _ => "0xA9B4" }.Parses(text => CliIds.Parse(text, "--landblock"));
        var workers = new Option<int>("--workers") { Description = "Threads (0: one per processor; at most 256).", DefaultValueFactory = _ => 0 }.Within(0, 256);
        var ticks = new Option<int>("--ticks") { Description = "Ticks measured (after --warmup ticks), 1..100000.", DefaultValueFactory = _ => 300 }.Within(1, 100_000);
        var warmup = new Option<int>("--warmup") { Description = "Ticks stepped before measuring (the checksum counts them), 0..100000.", DefaultValueFactory = _ => 30 }.Within(0, 100_000);
        var jitSettle = new Option<int>("--jit-settle")
        {
            Description = "First step a scratch crowd of the same size until the JIT has compiled nothing for this many ticks and at least 0.5 s (at most 5,000 ticks); 0: measure at once.",
            DefaultValueFactory = _ => 60,
        }.Within(0, 1_000);
        var seed = new Option<int>("--seed") { Description = "Seeds the bodies' starts and headings.", DefaultValueFactory = _ => 1 };
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("crowd", "A server's worth of bodies stepped every 1/30 s tick on every core: tick time and bytes allocated per tick.") { bodies, landblocks, source, workers, ticks, warmup, jitSettle, seed, world, json };
        cmd.WithExamples("lintel bench crowd", "lintel bench crowd --bodies 100000 --landblocks 1000 --workers 2 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            int n = p.GetValue(bodies), m = p.GetValue(landblocks), w = p.GetValue(workers), t = p.GetValue(ticks);
            int warm = p.GetValue(warmup), settle = p.GetValue(jitSettle);
            uint lbId = CliIds.Parse(p.GetValue(source)!, "--landblock");
            if (lbId > 0xFFFF) lbId >>= 16;
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var lb = opened.Graph.GetLandblock((ushort)lbId) ?? throw new CliUsageException($"--landblock 0x{lbId:X4}: the world has no such landblock");
            var shape = BodyShapeFor(opened);
            int jitTicks = settle > 0 ? SettleJit(lb, shape, n, m, w, p.GetValue(seed), settle) : 0;
            using var run = new CrowdRun(lb, shape, n, m, w, p.GetValue(seed));
            var r = run.Measure(warm, t);
            if (p.GetValue(json))
                CliJson.Write(console.Out, new { bodies = r.Bodies, landblocks = r.Landblocks, workers = r.Workers, ticks = r.Ticks, warmupTicks = warm, jitWarmupTicks = jitTicks, tickMedianMs = Math.Round(r.TickMedianMs, 3), tickP99Ms = Math.Round(r.TickP99Ms, 3), bytesPerTick = Math.Round(r.BytesPerTick, 1), cellChanges = r.CellChanges, checksum = $"{r.Checksum:X16}" });
            else
                console.Out.WriteLine($"{r.Bodies:N0} bodies over {r.Landblocks} landblocks on {r.Workers} threads: tick median {r.TickMedianMs:F2} ms, p99 {r.TickP99Ms:F2} ms, {r.BytesPerTick:N1} bytes allocated per tick, {r.CellChanges:N0} cell changes in {r.Ticks} ticks after {warm} of warm-up (checksum {r.Checksum:X16}; the JIT settled on a scratch crowd in {jitTicks} ticks)");
            return 0;
        }));
        return cmd;
    }

    /// <summary>
    /// Steps a scratch crowd like the measured one until the runtime's compiler has settled (`bench crowd --jit-settle`);
    /// returns the ticks it took. A method of its own so the scratch crowd is unreachable once it returns: in the
    /// command's handler (compiled once, without optimisation) a local would keep its bodies alive through the run.
    /// </summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static int SettleJit(Lintel.World.Cells.Landblock source, BodyShape shape, int bodies, int landblocks, int workers, int seed, int settle)
    {
        using var scratch = new CrowdRun(source, shape, bodies, landblocks, workers, seed);
        return scratch.StepUntilJitSettles(settle, 5_000, TimeSpan.FromSeconds(0.5));
    }

    /// <summary>How close across the ground an ad-hoc walk must end to its --to target to have reached it, metres.</summary>
    internal const float ReachedWithin = 0.25f;

    internal static BodyShape BodyShapeFor(OpenedWorld world)
    {
        var setupId = new CellId(world.Manifest?.BodySetup ?? WorldManifest.DefaultBodySetup);
        if (!world.Source.Portal.Contains(setupId.Value))
            throw new CliUsageException($"the world has no body Setup 0x{setupId.Value:X8} in client_portal.dat");
        return BodyShape.FromSetup(world.Source.Records.Get<Setup>(setupId.Value));
    }

    private static WalkScenario AdHoc(string from, string to, float speed)
    {
        var (cell, start) = ParseStart(from);
        var target = CliRules.ParseVector(to, "--to");
        var dist = Vector2.Distance(new Vector2(start.X, start.Y), new Vector2(target.X, target.Y));
        int ticks = (int)Math.Clamp(MathF.Ceiling(dist / MathF.Max(speed, 0.1f) * 30) + 30, 1, 100_000);
        return new WalkScenario
        {
            Name = "ad-hoc",
            StartCell = cell,
            StartPosition = [start.X, start.Y, start.Z],
            Legs = [new WalkLeg { Ticks = ticks, Towards = [target.X, target.Y, target.Z], Speed = speed }],
        };
    }

    /// <summary>--from CELL:X,Y,Z: a cell id and a finite point.</summary>
    private static (string Cell, Vector3 Point) ParseStart(string from)
    {
        int colon = from.IndexOf(':');
        if (colon < 0 || !CellId.TryParse(from[..colon], out _)) throw new CliUsageException($"--from {CliRules.Quote(from)}: use CELL:X,Y,Z, e.g. 0xA9B40031:84,24,94");
        return (from[..colon], CliRules.ParseVector(from[(colon + 1)..], "--from"));
    }

    private static string F(float v) => WorldCommands.F(v);
}

/// <summary>The scenarios shipped with Lintel (the repository's scenarios/ folder, embedded), or a file.</summary>
internal static class Scenarios
{
    public static IEnumerable<WalkScenario> All()
    {
        var asm = typeof(Scenarios).Assembly;
        foreach (var name in asm.GetManifestResourceNames().Where(n => n.StartsWith("scenarios/", StringComparison.Ordinal)).Order())
        {
            using var stream = asm.GetManifestResourceStream(name)!;
            using var reader = new StreamReader(stream);
            yield return WalkScenario.Parse(reader.ReadToEnd(), name);
        }
    }

    public static WalkScenario Find(string nameOrPath)
    {
        if (nameOrPath.EndsWith(".json", StringComparison.OrdinalIgnoreCase) && File.Exists(nameOrPath)) return WalkScenario.Load(nameOrPath);
        return All().FirstOrDefault(s => string.Equals(s.Name, nameOrPath, StringComparison.OrdinalIgnoreCase))
            ?? throw new CliUsageException($"no scenario {CliRules.Quote(nameOrPath)} (try lintel walk --list)");
    }
}
