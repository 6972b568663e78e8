using BenchmarkDotNet.Attributes;
using Lintel.Dat.Records;
using Lintel.World.Terrain;

namespace Lintel.Benchmarks;

/// <summary>Terrain height queries: per-call cost of HeightAt / NormalAt over random landblock-local points (0 B expected).</summary>
[MemoryDiagnoser]
public class TerrainBenchmarks
{
    private const int PointCount = 1024;
    private LandblockTerrain _terrain = null!;
    private readonly float[] _xs = new float[PointCount];
    private readonly float[] _ys = new float[PointCount];
    private readonly LandBlock _block = new() { Id = 0x1234FFFF };
    private readonly float[] _table = new float[256];

    [GlobalSetup]
    public void Setup()
    {
        var rng = new Random(1234);
        var block = new LandBlock { Id = 0xA9B4FFFF };
        for (int i = 0; i < LandBlock.VertexCount; i++)
            block.Height[i] = (byte)rng.Next(256);
        var table = new float[256];
        for (int i = 0; i < table.Length; i++)
            table[i] = i * i / 40f;
        _terrain = LandblockTerrain.FromDat(block, table);
        for (int i = 0; i < PointCount; i++)
        {
            _xs[i] = (float)(rng.NextDouble() * 192);
            _ys[i] = (float)(rng.NextDouble() * 192);
        }
    }

    /// <summary>One HeightAt call at a fixed interior point.</summary>
    [Benchmark]
    public float HeightAtOnePoint() => _terrain.HeightAt(100.5f, 37.25f);

    /// <summary>HeightAt over 1024 random points; reported per call.</summary>
    [Benchmark(OperationsPerInvoke = PointCount)]
    public float HeightAtRandomPoints()
    {
        float sum = 0;
        var xs = _xs;
        var ys = _ys;
        for (int i = 0; i < xs.Length; i++)
            sum += _terrain.HeightAt(xs[i], ys[i]);
        return sum;
    }

    /// <summary>NormalAt over 1024 random points; reported per call.</summary>
    [Benchmark(OperationsPerInvoke = PointCount)]
    public float NormalAtRandomPoints()
    {
        float sum = 0;
        var xs = _xs;
        var ys = _ys;
        for (int i = 0; i < xs.Length; i++)
            sum += _terrain.NormalAt(xs[i], ys[i]).Z;
        return sum;
    }

    /// <summary>Building a terrain from a LandBlock record (81 lookups, 128 triangle planes).</summary>
    [Benchmark]
    public LandblockTerrain FromDat() => LandblockTerrain.FromDat(_block, _table);
}
