using System.Diagnostics;
using Lintel.Scenarios;

namespace Lintel.Cli;

/// <summary>
/// `lintel bench walk --cold`: how long a fresh `lintel` takes to reach its first 1,000 and 100,000 transitions of the
/// benchmark walk, counted from the process's start (runtime start, JIT, world open, landblock loads), and how the
/// first 100,000 compare with 100,000 once the process is warm.
/// </summary>
internal static class ColdStart
{
    private const long First = 1_000, Many = 100_000;
    private const int SteadyRuns = 5;
    private static readonly TimeSpan WarmFor = TimeSpan.FromSeconds(3);

    /// <param name="CommandAt">Process start → the command's action (runtime start-up, the command line).</param>
    /// <param name="WalkStartAt">Process start → the first transition (the world opened and the routes planned).</param>
    /// <param name="FirstAt">Process start → the 1,000th transition.</param>
    /// <param name="ManyAt">Process start → the 100,000th transition.</param>
    /// <param name="SteadyMany">100,000 transitions in a warm process (after <see cref="WarmFor"/> more of the walk): the median of <see cref="SteadyRuns"/> runs.</param>
    internal sealed record Result(TimeSpan CommandAt, TimeSpan WalkStartAt, TimeSpan FirstAt, TimeSpan ManyAt, TimeSpan SteadyMany, string Jit)
    {
        /// <summary>The first 100,000 transitions' own time (from the first transition) over their steady-state time.</summary>
        public double Ratio => (ManyAt - WalkStartAt) / SteadyMany;
    }

    /// <summary>Time since this process started (the OS's start time, to its clock tick), read without allocating after the first call.</summary>
    public static Func<TimeSpan> Clock()
    {
        var started = Process.GetCurrentProcess().StartTime.ToUniversalTime();
        var now = Stopwatch.StartNew();
        var offset = DateTime.UtcNow - started;
        return () => offset + now.Elapsed;
    }

    public static Result Measure(MixedWalk walk, Func<TimeSpan> sinceStart, TimeSpan commandAt)
    {
        var walkStart = sinceStart();
        long done = 0;
        while (done < First) done += walk.Run(First - done);
        var first = sinceStart();
        while (done < Many) done += walk.Run(Many - done);
        var many = sinceStart();
        var steady = new TimeSpan[SteadyRuns];
        // Warm for a while before measuring: the framework's precompiled methods tier up in the background over the
        // first seconds, and the steady state is what a long-running process gets.
        var warm = Stopwatch.StartNew();
        do RunMany(walk);
        while (warm.Elapsed < WarmFor);
        for (int i = 0; i < steady.Length; i++)
        {
            var sw = Stopwatch.StartNew();
            RunMany(walk);
            steady[i] = sw.Elapsed;
        }
        Array.Sort(steady);
        return new Result(commandAt, walkStart, first, many, steady[SteadyRuns / 2], JitSettings());
    }

    private static void RunMany(MixedWalk walk)
    {
        long done = 0;
        while (done < Many) done += walk.Run(Many - done);
    }

    /// <summary>The JIT settings this process runs with: the tool's runtimeconfig, or a DOTNET_ variable that overrides it.</summary>
    internal static string JitSettings()
    {
        static string Setting(string label, string config, string env) =>
            Environment.GetEnvironmentVariable("DOTNET_" + env) is string e ? $"{label}={e} (DOTNET_{env})"
            : AppContext.GetData(config) is object v ? $"{label}={v}" : $"{label}=default";
        return string.Join(", ",
            Setting("TieredCompilation", "System.Runtime.TieredCompilation", "TieredCompilation"),
            Setting("QuickJit", "System.Runtime.TieredCompilation.QuickJit", "TC_QuickJit"),
            Setting("QuickJitForLoops", "System.Runtime.TieredCompilation.QuickJitForLoops", "TC_QuickJitForLoops"),
            Setting("TieredPGO", "System.Runtime.TieredPGO", "TieredPGO"),
            Setting("CallCountingDelayMs", "System.Runtime.TieredCompilation.CallCountingDelayMs", "TC_CallCountingDelayMs"),
            Setting("ReadyToRun", "System.Runtime.ReadyToRun", "ReadyToRun"),
            System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription);
    }

    public static void Report(CliConsole console, bool json, Result r)
    {
        static double Ms(TimeSpan t) => Math.Round(t.TotalMilliseconds, 1);
        if (json)
        {
            CliJson.Write(console.Out, new
            {
                commandMs = Ms(r.CommandAt),
                firstTransitionMs = Ms(r.WalkStartAt),
                first1000Ms = Ms(r.FirstAt),
                first100000Ms = Ms(r.ManyAt),
                first100000WalkMs = Ms(r.ManyAt - r.WalkStartAt),
                steady100000Ms = Ms(r.SteadyMany),
                ratio = Math.Round(r.Ratio, 3),
                jit = r.Jit,
            });
            return;
        }
        var o = console.Out;
        o.WriteLine($"from process start: command running at {Ms(r.CommandAt):N0} ms, first transition at {Ms(r.WalkStartAt):N0} ms (world open, routes planned), "
            + $"1,000 transitions at {Ms(r.FirstAt):N0} ms, 100,000 at {Ms(r.ManyAt):N0} ms");
        o.WriteLine($"the first 100,000 transitions took {Ms(r.ManyAt - r.WalkStartAt):N0} ms; warm, 100,000 take {Ms(r.SteadyMany):N0} ms (median of {SteadyRuns}, after {WarmFor.TotalSeconds:N0} s more of the walk): {r.Ratio:F2}× steady state");
        o.WriteLine($"jit: {r.Jit}");
    }
}
