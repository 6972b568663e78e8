using BenchmarkDotNet.Attributes;
using Lintel.Authoring;
using Lintel.Samples;

namespace Lintel.Benchmarks;

/// <summary>
/// The stab-list solver on random dungeons of concave cells (tests/Shared/GridDungeon.cs): every cell's stab list and
/// seen_outside, from a fresh solver (so the "might see" floods are included). <c>FullEdges</c> is the share of portals
/// that fill their whole 4 × 3 m tile edge; the rest are convex polygons of 3–10 vertices inside it.
/// </summary>
[MemoryDiagnoser]
public class PvsBenchmarks
{
    private List<PvsCell> _cells = [];

    [Params(100, 1000)]
    public int Cells { get; set; }

    [Params(0.0, 0.25)]
    public double FullEdges { get; set; }

    [GlobalSetup]
    public void Setup() => _cells = GridDungeon.Random(1, Cells, 0.04, FullEdges).ToPvs();

    [Benchmark]
    public int SolveEveryCell() => new PvsSolver(_cells).FromEveryCell().Sum(r => r.Visible.Count);
}
