using System.Numerics;
using BenchmarkDotNet.Attributes;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Scenery;
using Lintel.World.Terrain;

namespace Lintel.Benchmarks;

/// <summary>
/// Issue 9: retail scenery generation (<see cref="LandScenes.GetLandScenes"/>), which runs on every landblock load
/// (and for each neighbour whose colliders reach over the seam). The sample world's town (8 objects) and its wooded
/// northern block (56), through the world source's caches, and a dense synthetic block: every one of the 81 vertices
/// offering five objects that always pass the frequency draw. The caller's list is reused, so the allocation column is
/// the generator's own.
/// </summary>
[MemoryDiagnoser]
public class SceneryBenchmarks
{
    private SampleWorldHost _host = null!;
    private LandblockTerrain _town = null!, _woods = null!, _dense = null!;
    private ulong _townBuildings;
    private SceneTables _denseTables = null!;
    private readonly DenseSource _denseSource = new();
    private readonly List<SceneryObject> _into = new(512);

    [GlobalSetup]
    public void Setup()
    {
        _host = new SampleWorldHost();
        var town = _host.Graph.GetLandblock(0xA9B4)!;
        _town = town.Terrain;
        _townBuildings = LandScenes.BuildingCells(town.Buildings.Select(b => b.ShellFrame.Origin));
        _woods = _host.Graph.GetLandblock(0xA9B5)!.Terrain;
        var heights = new float[81];
        var words = new ushort[81];
        for (int i = 0; i < 81; i++)
        {
            heights[i] = 40 + 3 * MathF.Sin(i * 0.7f);
            words[i] = TerrainWord.Make(0, 1, 1);
        }
        _dense = LandblockTerrain.FromHeights(new CellId(0x7070FFFF), heights, words);
        var region = new Region { PartsMask = RegionParts.HasSceneInfo, Scene = new SceneDesc { SceneTypes = [new SceneType(), new SceneType { Scenes = [DenseSource.SceneId] }] } };
        for (int t = 0; t < 32; t++) region.Terrain.TerrainTypes.Add(new TerrainTypeInfo { SceneTypes = [0, 1] });
        _denseTables = new SceneTables(region);
        Town(); // warm the source's Scene and footprint caches
        Woods();
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    [Benchmark]
    public int Town()
    {
        _into.Clear();
        LandScenes.GetLandScenes(_town, _host.Source.SceneTables, _townBuildings, _host.Source, _into);
        return _into.Count;
    }

    [Benchmark]
    public int Woods()
    {
        _into.Clear();
        LandScenes.GetLandScenes(_woods, _host.Source.SceneTables, 0, _host.Source, _into);
        return _into.Count;
    }

    [Benchmark]
    public int DenseBlock()
    {
        _into.Clear();
        LandScenes.GetLandScenes(_dense, _denseTables, 0, _denseSource, _into);
        return _into.Count;
    }

    /// <summary>One Scene of five always-placed, rotated, scaled, displaced objects; a small footprint.</summary>
    private sealed class DenseSource : IScenerySource
    {
        public const uint SceneId = 0x12000100;
        private readonly Scene _scene = new()
        {
            Id = SceneId,
            Objects = [.. Enumerable.Range(0, 5).Select(k => new ObjectDesc
            {
                ObjectId = 0x02000200,
                BaseLoc = new Frame(new Vector3(k, -k, 0), Quaternion.Identity),
                Frequency = 1,
                DisplaceX = 10,
                DisplaceY = 10,
                MinScale = 0.8f,
                MaxScale = 1.2f,
                MaxRotation = 360,
                MinSlope = 0,
                MaxSlope = 1,
                Align = (uint)(k & 1),
            })],
        };
        private readonly Sphere[] _spheres = [new Sphere(new Vector3(0, 0, 1), 0.5f)];

        public Scene? GetScene(uint sceneId) => sceneId == SceneId ? _scene : null;

        public Sphere[]? GetWithinBlockSpheres(uint modelId) => _spheres;
    }
}
