using System.Numerics;
using BenchmarkDotNet.Attributes;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.Benchmarks;

/// <summary>
/// Issue 5: ConstructView costs the same whether ~1,000 or ~100,000 cells are loaded. The 32×32 grid landblock
/// is loaded once and then cloned under other landblock ids (same geometry, renamed cells), so one graph holds
/// 1 or 100 grids; the traversal runs in the first.
/// </summary>
[MemoryDiagnoser]
public class ScaleBenchmarks
{
    private sealed class ClonedGrids(DatWorldSource source, ushort grid) : IWorldSource
    {
        private readonly Landblock _original = source.LoadLandblock(grid)!;

        public Landblock? LoadLandblock(ushort landblock)
        {
            if (landblock == grid) return _original;
            if ((landblock >> 8) != 0x30) return source.LoadLandblock(landblock);
            var block = CellId.FromParts(0x30, (byte)landblock, 0);
            CellId Map(CellId id) => id == CellId.None ? id : block.WithCellPart(id.CellPart);
            var cells = _original.EnvCells.Select(c => new EnvCell(Map(c.Id), c.Frame, c.StabList.Select(Map).ToArray(), c.SeenOutside, c.Structure,
                c.Portals.Select(p => p with { OtherCell = Map(p.OtherCell) }).ToArray(), c.Statics, c.SurfaceIds, c.EnvironmentId));
            var land = Enumerable.Range(0, 64).Select(i => _original.GetLandCell(i / 8, i % 8)).ToArray();
            return new Landblock(landblock, _original.Terrain, land, cells, [], []);
        }
    }

    private SampleWorldHost _host = null!;
    private CellGraph _graph = null!;
    private PView _pview = null!;
    private EnvCell _root = null!;
    private Camera[] _poses = [];
    private int _i;

    /// <summary>How many 1,024-cell grids are loaded in the graph.</summary>
    [Params(1, 100)]
    public int LoadedGrids { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        var corner = _host.Manifest.FindPlace("grid.corner")!;
        _graph = new CellGraph(new ClonedGrids(_host.Source, corner.CellId.Landblock), new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });
        _graph.GetLandblock(corner.CellId.Landblock);
        for (int i = 1; i < LoadedGrids; i++) _graph.GetLandblock((ushort)(0x3000 | i));
        Console.WriteLine($"// {_graph.LoadedLandblocks.Sum(l => l.EnvCells.Count):N0} EnvCells loaded");
        _root = _graph.GetEnvCell(corner.CellId)!;
        var rng = new Random(3);
        _poses = [.. Enumerable.Range(0, 256).Select(_ => new Camera(corner.CellId.Landblock, corner.Point + new Vector3(0, 0, 1.6f), rng.NextSingle() * 360, rng.NextSingle() * 40 - 20, 70, 16f / 9))];
        _pview = new PView(_graph);
        // Traverse every loaded grid once, so PView's per-cell state is as large as the loaded world.
        foreach (var lb in _graph.LoadedLandblocks)
            if (lb.EnvCells.FirstOrDefault() is { } c) _pview.ConstructView(_poses[0] with { Landblock = lb.Id }, c);
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    [Benchmark]
    public int GridTraversal()
    {
        _pview.ConstructView(_poses[_i++ & 255], _root);
        return _pview.VisibleCount;
    }
}
