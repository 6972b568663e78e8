using System.Numerics;
using BenchmarkDotNet.Attributes;
using Lintel.Authoring.Sample;
using Lintel.Physics;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using MixedWalkPass = Lintel.Scenarios.MixedWalk;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Benchmarks;

/// <summary>The sample world with the 32×32 grid, and its body shape.</summary>
internal static class BenchWorld
{
    public static SampleWorldHost Create() => new(new SampleWorldOptions { GridSize = 32 });

    public static BodyShape Shape(SampleWorldHost host) => BodyShape.FromSetup(host.Source.Portal.ReadRecord<Setup>(0x02000001));
}

/// <summary>Issue 3: loading a landblock with its EnvCells from the dats; point-in-cell and sphere-vs-cell on real cells.</summary>
[MemoryDiagnoser]
public class WorldBenchmarks
{
    private SampleWorldHost _host = null!;
    private EnvCell _cell = null!;
    private Vector3 _inside;

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        _cell = _host.Graph.GetEnvCell(new CellId(0xA9B40101))!;
        _inside = _cell.Frame.Origin + new Vector3(0.3f, 0.2f, 1.1f);
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    /// <summary>The town landblock (17 EnvCells, 2 buildings) from the dats, with a fresh source (no geometry cached).</summary>
    [Benchmark]
    public int LoadTownLandblock()
    {
        using var source = DatWorldSource.Open(_host.Directory);
        return source.LoadLandblock(0xA9B4)!.EnvCells.Count;
    }

    [Benchmark]
    public bool PointInCell() => _cell.PointInCell(_inside);

    [Benchmark]
    public BoundingType SphereIntersectsCell() => _cell.SphereIntersectsCell(new Sphere(_inside, 0.48f));
}

/// <summary>Issue 4: transitions per second over a mixed walk (terrain, door, rooms, stairs, dungeon).</summary>
[MemoryDiagnoser]
public class WalkBenchmarks
{
    private SampleWorldHost _host = null!;
    private MixedWalkPass _walk = null!;

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        _walk = new MixedWalkPass(_host.Graph, _host.Manifest, BenchWorld.Shape(_host), MixedWalkPass.SampleLegs);
        Transitions = _walk.Run(); // warm: JIT, landblocks loaded
        Console.WriteLine($"// one pass = {Transitions} transitions");
    }

    /// <summary>Transitions in one pass (to turn time per pass into transitions per second).</summary>
    public long Transitions { get; private set; }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    /// <summary>One pass of the mixed walk (placements included); returns the transitions it ran.</summary>
    [Benchmark]
    public long MixedWalk() => _walk.Run();
}

/// <summary>
/// Sixteen bodies sharing one <see cref="ObjectShadows"/> registry on the town's flat street, each walking at
/// the middle of the group and back, so they press into and slide round one another: the cost of body–body
/// collisions (each tick collides every mover with the others shadowed into its cells).
/// </summary>
[MemoryDiagnoser]
public class CrowdBenchmarks
{
    private SampleWorldHost _host = null!;
    private PhysicsBody[] _bodies = [];
    private Vector3[] _homes = [];
    private int _tick;

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        var shadows = new ObjectShadows();
        var street = _host.Manifest.FindPlace("street.middle")!;
        _bodies = new PhysicsBody[16];
        _homes = new Vector3[16];
        for (int i = 0; i < 16; i++)
        {
            _homes[i] = street.Point + new Vector3(i % 4 * 2.5f - 3.75f, i / 4 * 2.5f - 3.75f, 0);
            _bodies[i] = new PhysicsBody(_host.Graph, BenchWorld.Shape(_host), shadows: shadows);
            _bodies[i].Place(new Position(street.CellId, _homes[i]));
        }
        for (int i = 0; i < 300; i++) CrowdTick(); // warm: JIT, shadow lists grown
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    /// <summary>One 1/30 s tick of all sixteen bodies (16 transitions when all move).</summary>
    [Benchmark]
    public long CrowdTick()
    {
        _tick++;
        var centre = (_homes[5] + _homes[10]) * 0.5f;
        long transitions = 0;
        for (int i = 0; i < _bodies.Length; i++)
        {
            var b = _bodies[i];
            var target = _tick / 60 % 2 == 0 ? centre : _homes[i];
            var d = target - b.Position.Origin;
            d.Z = 0;
            long before = b.TransitionCount;
            b.Tick(1.0 / 30, d.LengthSquared() > 0.04f ? Vector3.Normalize(d) * 3 : Vector3.Zero);
            transitions += b.TransitionCount - before;
        }
        return transitions;
    }
}

/// <summary>Issue 5: ConstructView on the cottage, the inn, the 1,024-cell grid and the 500-cell corridor.</summary>
[MemoryDiagnoser]
public class PViewBenchmarks
{
    private SampleWorldHost _host = null!;
    private PView _pview = null!;
    private (Camera Camera, EnvCell Root)[] _cottage = [], _inn = [], _grid = [], _corridor = [];
    private int _i;

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        _pview = new PView(_host.Graph);
        _cottage = Poses("cottage.vestibule", 1.6f);
        _inn = Poses("inn.room-1", 1.6f);
        _grid = Poses("grid.corner", 1.6f);
        _corridor = [.. Enumerable.Range(0, 64).Select(i => (new Camera(0x10F0, new Vector3(2, 95.5f, 1.6f), 90 + (i % 8 - 4) * 0.5f, 0, 70, 16f / 9), _host.Graph.GetEnvCell(new CellId(0x10F00100))!))];
    }

    private (Camera, EnvCell)[] Poses(string place, float eyeHeight)
    {
        var p = _host.Manifest.FindPlace(place) ?? throw new InvalidOperationException($"no place {place}");
        var root = _host.Graph.GetEnvCell(p.CellId)!;
        var rng = new Random(7);
        return [.. Enumerable.Range(0, 256).Select(_ => (new Camera(p.CellId.Landblock, p.Point + new Vector3(0, 0, eyeHeight), rng.NextSingle() * 360, rng.NextSingle() * 40 - 20, 70, 16f / 9), root))];
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    private int Run((Camera Camera, EnvCell Root)[] poses)
    {
        var (camera, root) = poses[_i++ & (poses.Length - 1)];
        _pview.ConstructView(camera, root);
        return _pview.VisibleCount;
    }

    [Benchmark]
    public int Cottage() => Run(_cottage);

    [Benchmark]
    public int Inn() => Run(_inn);

    [Benchmark]
    public int Grid1024() => Run(_grid);

    /// <summary>Looking down the whole 500-cell corridor (2 km): no depth cap.</summary>
    [Benchmark]
    public int Corridor500() => Run(_corridor);
}
