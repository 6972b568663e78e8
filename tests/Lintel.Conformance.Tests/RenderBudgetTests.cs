using System.Numerics;
using Lintel.Authoring.Synthetic;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Conformance.Tests;

/// <summary>
/// Issue 29, item 3: the graph's memory budget covers what the renderer holds. The portal records it draws are the
/// graph's (parsed once, charged there), and its meshes and materials are charged with the record or landblock they
/// come from, so rendering a whole world through a small budget keeps every estimated byte within it, and the heap
/// the renderer and the graph keep afterwards is bounded by it too.
/// </summary>
public sealed class RenderBudgetTests(ITestOutputHelper output) : IDisposable
{
    private const int Width = 48, Height = 32;
    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-render-budget-" + Guid.NewGuid().ToString("N"));
    private readonly int _landblocks = LongTests.Enabled ? 650 : 120; // CI's long step streams a bigger world

    public void Dispose() => Directory.Delete(_dir, recursive: true);

    [Fact]
    public void RenderingAWorldThroughASmallBudgetKeepsWhatTheRendererHoldsWithinIt()
    {
        SyntheticWorld.Write(_dir, new SyntheticWorldOptions { Landblocks = _landblocks, Seed = 29, BuildingKinds = 8, DungeonKinds = 2 });
        const long Budget = 3L << 20;

        // Unbounded, the renderer's meshes and materials are counted: they add to what loading alone charges.
        long loadedOnly, rendered, unboundedHeap;
        {
            using var source = DatWorldSource.Open(_dir);
            var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });
            foreach (var id in source.LandblockIds()) graph.GetLandblock(id);
            loadedOnly = graph.LoadedBytes;
            var renderer = new FrameRenderer(graph, new DatAssetSource(source.Records));
            int frames = RenderEverywhere(graph, renderer, source.LandblockIds().ToList(), _ => { });
            rendered = graph.LoadedBytes;
            unboundedHeap = RetainedHeap();
            output.WriteLine($"unbounded: {loadedOnly:N0} bytes loaded, {rendered:N0} after {frames} frames, heap {unboundedHeap:N0}");
            GC.KeepAlive(renderer);
        }
        Assert.True(rendered > loadedOnly + (256 << 10), $"rendering charged only {rendered - loadedOnly:N0} bytes for the meshes of {_landblocks} landblocks");
        Assert.True(rendered > 2 * Budget, "the world is bigger than the budget it is streamed through");

        long before = RetainedHeap();
        using var small = DatWorldSource.Open(_dir);
        var bounded = new CellGraph(small, new CellGraphOptions { MemoryBudgetBytes = Budget });
        var boundedRenderer = new FrameRenderer(bounded, new DatAssetSource(small.Records));
        int checkedFrames = RenderEverywhere(bounded, boundedRenderer, small.LandblockIds().ToList(), where =>
            Assert.True(bounded.LoadedBytes <= Budget, $"{bounded.LoadedBytes:N0} bytes charged after a frame {where}"));
        long heap = RetainedHeap() - before;
        var m = bounded.Memory;
        output.WriteLine($"budget {Budget:N0}: {m}; {checkedFrames} frames; {small.Records.Parses} record parses for {small.Records.Count} cached; heap kept {heap:N0}");
        Assert.True(m.Evictions > 0);
        // What the graph and the renderer keep is what the budget counts, give or take the estimates' error, not the whole world.
        Assert.True(heap < 2 * Budget + (2 << 20), $"the graph and the renderer keep {heap:N0} bytes of heap through a {Budget:N0}-byte budget");
        GC.KeepAlive(boundedRenderer);
    }

    /// <summary>A frame above each landblock's middle looking across it, and one from inside each of its first two EnvCells.</summary>
    private static int RenderEverywhere(CellGraph graph, FrameRenderer renderer, List<ushort> ids, Action<string> afterFrame)
    {
        var pview = new PView(graph);
        int frames = 0;
        foreach (var id in ids)
        {
            var camera = new Camera(id, new Vector3(96, 20, 60), 45, -25, 70, (float)Width / Height);
            renderer.Render(pview.BuildFrame(camera, CellId.LandCell((byte)(id >> 8), (byte)id, 4, 0)), Width, Height);
            afterFrame($"over landblock 0x{id:X4}");
            frames++;
            var block = graph.GetLandblock(id);
            foreach (var cell in block?.EnvCells.OrderBy(c => c.Id.Value).Take(2).ToList() ?? [])
            {
                var inside = new Camera(id, cell.Frame.Origin + new Vector3(0, 0, 1.2f), 30, 0, 70, (float)Width / Height);
                renderer.Render(pview.BuildFrame(inside, cell.Id), Width, Height);
                afterFrame($"in {cell.Id}");
                frames++;
            }
        }
        return frames;
    }

    private static long RetainedHeap()
    {
        GC.Collect();
        GC.WaitForPendingFinalizers();
        GC.Collect();
        return GC.GetTotalMemory(true);
    }
}
