using System.CommandLine;
using System.Diagnostics;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>
/// `lintel bench stream`: every landblock of a world through one CellGraph, in id order, as a client crossing the
/// whole map would: the cost of a load at the start and at the end, what the budget keeps, and the live managed heap.
/// </summary>
internal static class StreamBench
{
    public static Command Create(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var budget = new Option<long>("--budget") { Description = "The graph's memory budget in MiB, 1..1048576 (default: CellGraph's, 512).", DefaultValueFactory = _ => new CellGraphOptions().MemoryBudgetBytes >> 20 }.Within(1, 1 << 20);
        var json = WorldCommands.JsonOption();
        var cmd = new Command("stream", "Load every landblock through one CellGraph: per-load cost at the start and the end, evictions, trimming cost and the live heap against the budget.") { world, budget, json };
        cmd.WithExamples("lintel bench stream", "lintel bench stream --world ./synth --budget 256 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            long mib = p.GetValue(budget);
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var ids = opened.Source.LandblockIds().ToArray();
            if (ids.Length == 0) throw new CliUsageException($"{opened.Directory} has no landblocks");
            var r = CliProgress.Run(console, true, $"streaming {ids.Length:N0} landblocks", progress => Run(opened, ids, mib << 20, progress));
            if (p.GetValue(json)) CliJson.Write(console.Out, r);
            else
            {
                var o = console.Out;
                o.WriteLine($"{r.Loads:N0} landblocks streamed in {r.Seconds:F1} s through a {r.BudgetBytes >> 20:N0} MiB budget");
                o.WriteLine($"per load      first 10 %: mean {r.FirstDecileMeanUs:F0} µs, median {r.FirstDecileMedianUs:F0} µs; last 10 %: mean {r.LastDecileMeanUs:F0} µs, median {r.LastDecileMedianUs:F0} µs (end/start {r.EndToStart:F2})");
                o.WriteLine($"per tenth     mean µs {string.Join(" ", r.TenthMeansUs.Select(t => t.ToString("F0", System.Globalization.CultureInfo.InvariantCulture)))}; "
                    + $"CPU µs per load {string.Join(" ", r.TenthCpuUs.Select(t => t.ToString("F0", System.Globalization.CultureInfo.InvariantCulture)))}");
                o.WriteLine($"budget        {r.Evictions:N0} evictions, {r.TrimStepsPerLoad:F2} trim steps per load; {r.LandblocksAtEnd:N0} landblocks and {r.ResidentBytesAtEnd / 1e6:F1} MB estimated at the end");
                o.WriteLine($"live heap     peak {r.PeakLiveHeapBytes / 1e6:F1} MB above the {r.BaselineHeapBytes / 1e6:F1} MB before streaming ({r.PeakLiveHeapBytes / (double)r.BudgetBytes:F2} × the budget); estimate at that sample {r.EstimateAtPeakBytes / 1e6:F1} MB");
                o.WriteLine($"outdoor       {r.OutdoorColliderBuildsPerLandblock:F2} outdoor-collider builds per landblock (1 = each built once, reused by its neighbours); "
                    + $"{r.SceneryObjects:N0} scenery objects generated ({r.SceneryObjects / (double)r.Loads:F1} per landblock), {r.StaticObjects:N0} static objects, {r.Faults:N0} faults");
                o.WriteLine($"lookup        {r.WarmLookupNs:F1} ns per warm GetVisible, {r.WarmLookupBytesPerCall:F3} bytes allocated per call");
            }
            return 0;
        }));
        return cmd;
    }

    /// <summary>The result; times from Stopwatch on this machine (a field check, not a BenchmarkDotNet run).</summary>
    internal sealed record Result(int Loads, double Seconds, long BudgetBytes, double FirstDecileMeanUs, double FirstDecileMedianUs, double LastDecileMeanUs,
        double LastDecileMedianUs, double EndToStart, long Evictions, double TrimStepsPerLoad, int LandblocksAtEnd, long ResidentBytesAtEnd,
        long BaselineHeapBytes, long PeakLiveHeapBytes, long EstimateAtPeakBytes, double OutdoorColliderBuildsPerLandblock, long SceneryObjects, long StaticObjects, long Faults,
        double WarmLookupNs, double WarmLookupBytesPerCall, double[] TenthMeansUs, double[] TenthCpuUs);

    private static Result Run(OpenedWorld opened, ushort[] ids, long budget, IProgress<(int, int)>? progress)
    {
        long baseline = GC.GetTotalMemory(forceFullCollection: true);
        var graph = new CellGraph(opened.Source, new CellGraphOptions { MemoryBudgetBytes = budget });
        var ticks = new long[ids.Length];
        int every = Math.Max(1, ids.Length / 64);
        long peak = 0, estimateAtPeak = 0, scenery = 0, statics = 0, faults = 0;
        // The process's CPU time per load in each tenth (the loads' own thread, the GC's and the JIT's), less the heap
        // samples' forced collections: on a shared machine wall time says how busy the others were, CPU time does not.
        using var self = Process.GetCurrentProcess();
        TimeSpan Cpu()
        {
            self.Refresh();
            return self.TotalProcessorTime;
        }
        var tenthCpu = new double[10];
        var tenthStart = Cpu();
        var sampling = TimeSpan.Zero;
        int tenth = 0;
        var total = Stopwatch.StartNew();
        for (int i = 0; i < ids.Length; i++)
        {
            long t0 = Stopwatch.GetTimestamp();
            var block = graph.GetLandblock(ids[i]);
            ticks[i] = Stopwatch.GetTimestamp() - t0;
            if (block != null) (scenery, statics, faults) = (scenery + block.Scenery.Count, statics + block.Statics.Count, faults + block.Faults.Count);
            if (i % every == every - 1 || i == ids.Length - 1)
            {
                var s0 = Cpu();
                long live = GC.GetTotalMemory(forceFullCollection: true) - baseline; // live objects only, outside the timed loads
                if (live > peak) (peak, estimateAtPeak) = (live, graph.LoadedBytes);
                progress?.Report((i + 1, ids.Length));
                sampling += Cpu() - s0;
            }
            while (tenth < 10 && i + 1 == Math.Max(1, ids.Length * (tenth + 1) / 10))
            {
                var now = Cpu();
                int loads = Math.Max(1, ids.Length * (tenth + 1) / 10 - ids.Length * tenth / 10);
                tenthCpu[tenth++] = Math.Round((now - tenthStart - sampling).TotalMilliseconds * 1000 / loads, 1);
                (tenthStart, sampling) = (now, TimeSpan.Zero);
            }
        }
        total.Stop();
        int decile = Math.Max(1, ids.Length / 10);
        var first = ticks[..decile];
        var last = ticks[^decile..];
        double Us(double t) => t * 1e6 / Stopwatch.Frequency;
        var m = graph.Memory;
        var tenths = new double[10];
        for (int k = 0; k < 10; k++)
        {
            int from = ids.Length * k / 10, to = Math.Max(from + 1, ids.Length * (k + 1) / 10);
            tenths[k] = Math.Round(Us(ticks[from..Math.Min(to, ids.Length)].Average()), 1);
        }

        // A warm lookup: a land cell of the last landblock, resident now.
        var cell = new CellId((uint)ids[^1] << 16 | 0x0001);
        graph.GetVisible(cell);
        const int Lookups = 1_000_000;
        long before = GC.GetAllocatedBytesForCurrentThread();
        long start = Stopwatch.GetTimestamp();
        for (int i = 0; i < Lookups; i++) graph.GetVisible(cell);
        double lookupNs = (Stopwatch.GetTimestamp() - start) * 1e9 / Stopwatch.Frequency / Lookups;
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        return new Result(ids.Length, total.Elapsed.TotalSeconds, budget, Us(first.Average()), Us(Median(first)), Us(last.Average()), Us(Median(last)),
            last.Average() / Math.Max(1, first.Average()), m.Evictions, (double)m.TrimSteps / Math.Max(1, m.Loads), graph.LoadedLandblocks.Count, graph.LoadedBytes,
            baseline, peak, estimateAtPeak, (double)opened.Source.OutdoorColliderBuilds / ids.Length, scenery, statics, faults, lookupNs, (double)allocated / Lookups, tenths, tenthCpu);
    }

    private static double Median(long[] values)
    {
        var sorted = (long[])values.Clone();
        Array.Sort(sorted);
        return sorted[sorted.Length / 2];
    }
}
