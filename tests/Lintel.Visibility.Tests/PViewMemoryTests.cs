using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Authoring.Synthetic;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Visibility.Tests;

/// <summary>
/// Issue 15: a PView that has looked into thousands of cells across a world keeps neither a state for each of them
/// nor the cells of landblocks the graph has unloaded (its per-cell states are swept by recency).
/// </summary>
public sealed class PViewMemoryTests : IDisposable
{
    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-pview-mem-" + Guid.NewGuid().ToString("N"));

    public PViewMemoryTests() => SyntheticWorld.Write(_dir, new SyntheticWorldOptions { Landblocks = 500, Seed = 11, BuildingKinds = 8, DungeonKinds = 2 });

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void ACameraCrossingTheWorldDoesNotHoldTheCellsOfUnloadedLandblocks()
    {
        using var source = DatWorldSource.Open(_dir);
        var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = 4L << 20 });
        var pview = new PView(graph);
        var first = LookIntoEveryCell(graph, pview, source.LandblockIds().ToList(), out int cells);
        Assert.True(cells > 4_096, $"only {cells} cells looked into");
        GC.Collect();
        GC.WaitForPendingFinalizers();
        GC.Collect();
        Assert.False(first.TryGetTarget(out _), "the first cell looked into is still alive: something outside the graph's budget holds it");
    }

    /// <summary>Builds a frame from every EnvCell; returns a weak reference to the first (kept out of the caller's frame).</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static WeakReference<Lintel.World.Cells.EnvCell> LookIntoEveryCell(CellGraph graph, PView pview, List<ushort> ids, out int cells)
    {
        WeakReference<Lintel.World.Cells.EnvCell>? first = null;
        cells = 0;
        foreach (var id in ids)
        {
            var block = graph.GetLandblock(id)!;
            foreach (var cell in block.EnvCells.ToList())
            {
                first ??= new WeakReference<Lintel.World.Cells.EnvCell>(cell);
                pview.BuildFrame(new Camera(id, cell.Frame.Origin + new Vector3(0, 0, 1.6f), 0, 0, 70, 16f / 9), cell.Id);
                cells++;
            }
        }
        return first!;
    }
}
