using Lintel.Scenarios.Soak;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Physics.Tests;

/// <summary>
/// Concurrency (issue 14): eight threads walk bodies and run PView (every soak tick does) over one CellGraph whose
/// memory budget is so small that landblocks are unloaded and loaded again all the time, for
/// LINTEL_CONCURRENCY_SECONDS (default 60 s); every walk must come out exactly as the same seed's walk run alone on a
/// thread of its own. Each walk has its own bodies and ObjectShadows (a registry is single-threaded by design).
/// </summary>
public class ConcurrencyTests(SampleWorldFixture w, ITestOutputHelper output) : IClassFixture<SampleWorldFixture>
{
    private static readonly double Seconds = double.TryParse(Environment.GetEnvironmentVariable("LINTEL_CONCURRENCY_SECONDS"), out var s) ? s : 60;

    /// <summary>Counts loads, to show the budget really forces reloading.</summary>
    private sealed class CountingSource(IWorldSource inner) : IWorldSource
    {
        private long _loads;

        public long Loads => Interlocked.Read(ref _loads);

        public Landblock? LoadLandblock(ushort landblock)
        {
            Interlocked.Increment(ref _loads);
            return inner.LoadLandblock(landblock);
        }
    }

    private ulong Walk(CellGraph graph, IReadOnlyList<Position> spawns, int seed)
    {
        var r = new SoakRunner(graph, w.Shape, spawns, new SoakOptions { BodyTicks = 1_200, Bodies = 4, Seed = seed, EpisodeTicks = 150 }).Run();
        Assert.True(r.TotalViolations == 0, $"seed {seed}: {r.TotalViolations} violations");
        return r.Fingerprint;
    }

    [LongFact]
    public void EightThreadsUnderAnUnloadingBudgetWalkExactlyAsOneThreadDoes()
    {
        var spawns = SoakRunner.SpawnPoints(w.Graph, w.Shape, w.Landblocks, w.Manifest);
        int[] seeds = Enumerable.Range(1, 16).ToArray();

        // Alone: one thread, a roomy graph.
        var expected = seeds.ToDictionary(seed => seed, seed => Walk(new CellGraph(w.Source), spawns, seed));
        Assert.True(expected.Values.Distinct().Count() > 12, "the seeds do not give different walks");

        // Together: eight threads over one graph whose budget holds less than one landblock.
        var counting = new CountingSource(w.Source);
        var shared = new CellGraph(counting, new CellGraphOptions { MemoryBudgetBytes = 1 });
        var failures = new System.Collections.Concurrent.ConcurrentQueue<string>();
        long walks = 0;
        var until = DateTime.UtcNow + TimeSpan.FromSeconds(Seconds);
        var threads = Enumerable.Range(0, 8).Select(t => new Thread(() =>
        {
            for (int i = t; DateTime.UtcNow < until && failures.IsEmpty; i += 8)
            {
                int seed = seeds[i % seeds.Length];
                try
                {
                    var got = Walk(shared, spawns, seed);
                    if (got != expected[seed]) failures.Enqueue($"thread {t}, seed {seed}: fingerprint {got:X16}, alone {expected[seed]:X16}");
                }
                catch (Exception ex)
                {
                    failures.Enqueue($"thread {t}, seed {seed}: {ex}");
                }
                Interlocked.Increment(ref walks);
            }
        })).ToList();
        foreach (var thread in threads) thread.Start();
        foreach (var thread in threads) thread.Join();
        output.WriteLine($"{walks} walks on 8 threads in {Seconds} s, {counting.Loads} landblock loads");
        Assert.True(failures.IsEmpty, string.Join("\n", failures.Take(5)));
        Assert.True(walks >= 8, $"only {walks} walks finished");
        Assert.True(counting.Loads > 10 * walks, $"{counting.Loads} loads for {walks} walks: the budget did not force reloading");
    }
}
