using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Engines;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Toolchains.InProcess.Emit;
using Lintel.Authoring.Synthetic;
using Lintel.Dat.Container;
using Lintel.Tools.Survey;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Benchmarks;

/// <summary>Where the synthetic worlds of the growth benchmarks live (written once, reused): $LINTEL_BENCH_WORLDS, else /tmp.</summary>
internal static class GrowthWorlds
{
    public static string Root => Environment.GetEnvironmentVariable("LINTEL_BENCH_WORLDS") ?? Path.Combine(Path.GetTempPath(), "lintel-bench-worlds");

    /// <summary>The synthetic world of <paramref name="landblocks"/> landblocks (seed 1, default kinds), written if absent.</summary>
    public static string Get(int landblocks)
    {
        var dir = Path.Combine(Root, $"synth-{landblocks}");
        if (!File.Exists(Path.Combine(dir, "manifest.json"))) SyntheticWorld.Write(dir, new SyntheticWorldOptions { Landblocks = landblocks });
        return dir;
    }
}

/// <summary>
/// Whole-world runs take seconds to minutes: one cold run per iteration (Monitoring), in the host process (building a
/// separate benchmark project per job is needless for runs this long, and times out on a busy machine).
/// </summary>
public sealed class GrowthConfig : ManualConfig
{
    public GrowthConfig() =>
        AddJob(Job.Default.WithStrategy(RunStrategy.Monitoring).WithLaunchCount(1).WithWarmupCount(1).WithIterationCount(3).WithToolchain(new InProcessEmitToolchain(TimeSpan.FromHours(2), logOutput: true)));
}

/// <summary>
/// Issue 15: whole-world costs at 650, 6,500 and 65,025 landblocks (the retail map) of the synthetic world:
/// writing the world, verifying its cell dat, the census, and streaming every landblock through one CellGraph with
/// the default 512 MiB budget. Linear growth means ×10 per step.
/// </summary>
[Config(typeof(GrowthConfig))]
[MemoryDiagnoser]
public class GrowthBenchmarks
{
    private string _world = "";
    private string _scratch = "";

    [Params(650, 6500, 65025)]
    public int Landblocks { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        _world = GrowthWorlds.Get(Landblocks);
        _scratch = Path.Combine(GrowthWorlds.Root, $"scratch-{Landblocks}");
    }

    [GlobalCleanup]
    public void Cleanup()
    {
        if (Directory.Exists(_scratch)) Directory.Delete(_scratch, true);
    }

    [Benchmark]
    public long Write() => SyntheticWorld.Write(_scratch, new SyntheticWorldOptions { Landblocks = Landblocks }).CellDatBytes;

    [Benchmark]
    public int VerifyCellDat()
    {
        using var dat = DatFile.Open(Path.Combine(_world, DatWorldSource.CellDatName));
        return DatVerifier.Verify(dat).Entries;
    }

    [Benchmark]
    public long Census()
    {
        using var world = DatWorldSource.Open(_world);
        return WorldCensus.Take(world).EnvCells;
    }

    [Benchmark]
    public long StreamGraph()
    {
        using var world = DatWorldSource.Open(_world);
        var graph = new CellGraph(world);
        foreach (var id in world.LandblockIds()) graph.GetLandblock(id);
        return graph.Memory.Loads;
    }
}

/// <summary>Issue 15: a lookup costs the same in a world of 650 or 65,025 landblocks (dat directory and cell graph, warm).</summary>
[MemoryDiagnoser]
[InProcess]
public class GrowthLookupBenchmarks
{
    private DatWorldSource _world = null!;
    private CellGraph _graph = null!;
    private uint[] _envCellIds = [];
    private CellId _cell;
    private int _i;

    [Params(650, 6500, 65025)]
    public int Landblocks { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        _world = DatWorldSource.Open(GrowthWorlds.Get(Landblocks));
        var rng = new Random(5);
        var all = _world.Cell.Entries().Where(e => (e.Id & 0xFFFF) is >= 0x0100 and <= 0xFFFD).Select(e => e.Id).ToArray();
        _envCellIds = [.. Enumerable.Range(0, 1024).Select(_ => all[rng.Next(all.Length)])];
        _graph = new CellGraph(_world);
        _cell = new CellId(_envCellIds[0]);
        _graph.GetVisible(_cell);
    }

    [GlobalCleanup]
    public void Cleanup() => _world.Dispose();

    /// <summary>The directory entry of a random EnvCell (B-tree walk through the cached nodes).</summary>
    [Benchmark]
    public bool DatEntryLookup() => _world.Cell.TryGetEntry(_envCellIds[_i++ & 1023], out _);

    /// <summary>A cell of a loaded landblock through the graph (the sweep's and PView's lookup).</summary>
    [Benchmark]
    public Lintel.World.Cells.ObjCell? GraphLookup() => _graph.GetVisible(_cell);
}
