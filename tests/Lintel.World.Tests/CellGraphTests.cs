using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.World.Tests;

public class CellGraphTests
{
    /// <summary>An in-memory source of flat landblocks that counts its loads.</summary>
    private sealed class CountingSource : IWorldSource
    {
        public int Loads;

        public bool Delay { get; init; } = true;

        public Landblock? LoadLandblock(ushort landblock)
        {
            Interlocked.Increment(ref Loads);
            if ((landblock >> 8) > 0xF0) return null; // "the world has no such landblock"
            if (Delay) Thread.Sleep(2); // make concurrent first loads overlap
            var id = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, CellId.LandBlockPart);
            var terrain = LandblockTerrain.FromHeights(id, new float[81]);
            return new Landblock(landblock, terrain, FlatLandCells(id, terrain), [], [], []);
        }
    }

    /// <summary>The 64 land cells of a landblock's terrain, with no buildings.</summary>
    internal static LandCell[] FlatLandCells(CellId id, LandblockTerrain terrain)
    {
        var cells = new LandCell[64];
        for (int cx = 0; cx < 8; cx++)
            for (int cy = 0; cy < 8; cy++)
            {
                var (a, b) = terrain.CellTriangles(cx, cy);
                cells[cx * 8 + cy] = new LandCell(CellId.LandCell(id.LandblockX, id.LandblockY, cx, cy), a, b, null);
            }
        return cells;
    }

    [Fact]
    public void GetVisibleResolvesLandCellsAcrossLandblocks()
    {
        var graph = new CellGraph(new CountingSource());
        var cell = graph.GetVisible(new CellId(0xA9B40012));
        Assert.IsType<LandCell>(cell);
        Assert.Equal(new CellId(0xA9B40012), cell!.Id);
        Assert.NotNull(graph.GetVisible(new CellId(0xAAB40001)));
        Assert.Null(graph.GetVisible(new CellId(0xF5B40001))); // no such landblock
        Assert.Null(graph.GetVisible(new CellId(0xA9B40041))); // not a cell part
        Assert.Null(graph.GetVisible(new CellId(0xA9B40100))); // no EnvCells here
    }

    [Fact]
    public void ConcurrentReadersLoadEachLandblockOnceAndSeeOneObject()
    {
        var source = new CountingSource();
        var graph = new CellGraph(source);
        var seen = new System.Collections.Concurrent.ConcurrentBag<Landblock>();
        Parallel.For(0, 64, new ParallelOptions { MaxDegreeOfParallelism = 8 }, i =>
        {
            for (int k = 0; k < 50; k++)
            {
                var lb = graph.GetLandblock((ushort)(0xA9B4 + (k % 4)))!;
                Assert.Equal((ushort)(0xA9B4 + (k % 4)), lb.Id);
                if (k % 4 == 0) seen.Add(lb);
                Assert.NotNull(graph.GetVisible(new CellId(((uint)(0xA9B4 + (k % 4)) << 16) | 0x0021)));
            }
        });
        Assert.Equal(4, source.Loads);
        Assert.Single(seen.Distinct());
    }

    [Fact]
    public void TheMemoryBudgetUnloadsTheLeastRecentlyUsedLandblocks()
    {
        var source = new CountingSource();
        var probe = new CellGraph(source);
        long one = probe.GetLandblock(0x1010)!.EstimatedBytes;
        var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = one * 3 });
        graph.GetLandblock(0x1010);
        graph.GetLandblock(0x1011);
        graph.GetLandblock(0x1012);
        graph.GetLandblock(0x1010); // touch: 0x1011 is now the least recently used
        graph.GetLandblock(0x1013); // over budget: one must go
        Assert.True(graph.LoadedBytes <= one * 3);
        Assert.True(graph.IsLoaded(0x1010));
        Assert.True(graph.IsLoaded(0x1013));
        Assert.False(graph.IsLoaded(0x1011));
        // An unloaded landblock loads again on demand, as new objects with the same ids.
        int before = source.Loads;
        Assert.Equal(new CellId(0x10110001), graph.GetVisible(new CellId(0x10110001))!.Id);
        Assert.Equal(before + 1, source.Loads);
    }

    [Fact]
    public void TrimmingCostsTheSameNumberOfStepsPerLoadHoweverManyAreLoaded()
    {
        var source = new CountingSource { Delay = false };
        long one = new CellGraph(source).GetLandblock(0x1010)!.EstimatedBytes;
        // Small budget: every load past the tenth evicts one. Counters, not timings: steps per load stay bounded.
        var small = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = one * 10 });
        for (int i = 0; i < 3000; i++)
        {
            small.GetLandblock(Id(i));
            Assert.True(small.LoadedBytes <= one * 10);
        }
        var m = small.Memory;
        Assert.Equal(3000, m.Loads);
        Assert.Equal(3000 - 10, m.Evictions);
        Assert.True(m.TrimSteps <= 2 * m.Loads, $"{m.TrimSteps} trim steps for {m.Loads} loads");
        Assert.Equal(10, small.LoadedLandblocks.Count);

        // Large budget, thousands resident: a load examines nothing, and the running total is exact.
        var large = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = one * 100_000 });
        for (int i = 0; i < 3000; i++) large.GetLandblock(Id(i));
        Assert.Equal(0, large.Memory.TrimSteps);
        Assert.Equal(large.LoadedLandblocks.Sum(l => l.EstimatedBytes), large.LoadedBytes);

        static ushort Id(int i) => (ushort)(0x0100 + (i / 200 << 8) + i % 200);
    }

    [Fact]
    public void ALandblockInUseSurvivesAStreamOfOthers()
    {
        var source = new CountingSource { Delay = false };
        long one = new CellGraph(source).GetLandblock(0x1010)!.EstimatedBytes;
        var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = one * 8 });
        var home = graph.GetLandblock(0x5050);
        for (int i = 0; i < 500; i++)
        {
            graph.GetLandblock((ushort)(0x0100 + (i / 100 << 8) + i % 100));
            Assert.Same(home, graph.GetLandblock(0x5050)); // used between every load: never the least recently used
        }
        Assert.Equal(500 + 1, graph.Memory.Loads);
    }

    [Fact]
    public void UnloadFreesItsShareOfTheBudget()
    {
        var graph = new CellGraph(new CountingSource { Delay = false });
        graph.GetLandblock(0x1010);
        long one = graph.LoadedBytes;
        graph.GetLandblock(0x1011);
        Assert.Equal(2 * one, graph.LoadedBytes);
        Assert.True(graph.Unload(0x1010));
        Assert.False(graph.IsLoaded(0x1010));
        Assert.Equal(one, graph.LoadedBytes);
        Assert.False(graph.Unload(0x1010));
    }

    [Fact]
    public void ALoadFailureIsRetriedLater()
    {
        int calls = 0;
        var graph = new CellGraph(new DelegateSource(lb => ++calls == 1 ? throw new WorldDataException("transient") : new CountingSource().LoadLandblock(lb)));
        Assert.Throws<WorldDataException>(() => graph.GetLandblock(0x2020));
        Assert.NotNull(graph.GetLandblock(0x2020));
    }

    private sealed class DelegateSource(Func<ushort, Landblock?> load) : IWorldSource
    {
        public Landblock? LoadLandblock(ushort landblock) => load(landblock);
    }
}
