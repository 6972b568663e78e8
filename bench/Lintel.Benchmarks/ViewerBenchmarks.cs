using BenchmarkDotNet.Attributes;
using Lintel.Samples;
using Lintel.Viewer;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Benchmarks;

/// <summary>
/// The viewer server's cost per session per frame: one 1/30 s step of the body (walking), PView from its physics
/// cell into the session's reusable plan, and the binary frame encoding — what the simulation loop does for each
/// session every tick (the socket send excluded). The body walks to and fro inside one cell, turning round every
/// half second, and never leaves it (a tick that crossed into another cell would also format a small cell-change
/// message; the setup checks the grid's body is still in its room).
/// </summary>
[MemoryDiagnoser]
public class ViewerBenchmarks
{
    private SampleWorldHost _host = null!;
    private ViewerWorld _world = null!;
    private Simulation _simulation = null!;
    private ViewerSession _cottage = null!, _grid = null!, _street = null!;
    private uint _cottageTick, _gridTick, _streetTick; // each session's own clock, so its warm-up walks the poses it is measured on

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        _world = ViewerWorld.Open(_host.Directory);
        _simulation = new Simulation(_world);
        _cottage = Join("cottage.main");
        // The middle room under the grid-middle view (a body put at the floor's z 0 instead ends up on the terrain outside).
        _grid = Join("grid.middle");
        _street = Join("street.cottage-door");
        for (int i = 0; i < 600; i++)
        {
            CottageFrame();
            GridFrame();
            StreetFrame();
        }
        if (_grid.Body.CellId != _host.Manifest.FindPlace("grid.middle")!.CellId)
            throw new InvalidOperationException($"the grid body is in {_grid.Body.CellId}, not the grid's middle room");
    }

    private ViewerSession Join(string place) => _simulation.Join(place).GetAwaiter().GetResult();

    /// <summary>
    /// Walks to and fro along a heading (turning round every 15 ticks, the pitch sweeping ±10°) and builds the frame.
    /// The poses repeat every 60 ticks, so the 600 of the setup visit every one the measurement does.
    /// </summary>
    private int Frame(ViewerSession s, ref uint tick, float heading)
    {
        tick++;
        float yaw = (tick / 15 & 1) == 0 ? heading : heading + 180;
        s.Input = new InputState(1, 0, yaw, (tick % 20) - 10, Walk: true, Jump: false);
        s.Advance(Simulation.TickSeconds);
        return s.BuildFrame(tick, _simulation, out _).Length;
    }

    /// <summary>Standing on the street looking north through the cottage's door (turning ±20°), so its interior is drawn through it.</summary>
    private int Street()
    {
        _streetTick++;
        _street.Input = new InputState(0, 0, (_streetTick % 40) - 20, 0, Walk: true, Jump: false);
        _street.Advance(Simulation.TickSeconds);
        return _street.BuildFrame(_streetTick, _simulation, out _).Length;
    }

    [GlobalCleanup]
    public void Cleanup()
    {
        _simulation.Dispose();
        _world.Dispose();
        _host.Dispose();
    }

    [Benchmark]
    public int CottageFrame() => Frame(_cottage, ref _cottageTick, 90);

    [Benchmark]
    public int GridFrame() => Frame(_grid, ref _gridTick, 45);

    [Benchmark]
    public int StreetFrame() => Street();
}

/// <summary>PView's frame from an outdoor view: the street looking north at the cottage, its interior drawn through the door.</summary>
[MemoryDiagnoser]
public class OutdoorPViewBenchmarks
{
    private SampleWorldHost _host = null!;
    private PView _pview = null!;
    private readonly FramePlanBuffer _plan = new();
    private Camera[] _poses = [];
    private CellId _root;
    private int _i;

    [GlobalSetup]
    public void Setup()
    {
        _host = BenchWorld.Create();
        _pview = new PView(_host.Graph);
        var v = _host.Manifest.FindView("cottage-door-from-street")!;
        _root = v.CellId;
        var rng = new Random(7);
        _poses = [.. Enumerable.Range(0, 256).Select(_ => new Camera(_root.Landblock, v.Eye.Origin, v.Yaw + rng.NextSingle() * 40 - 20, v.Pitch + rng.NextSingle() * 20 - 10, v.Fov, 16f / 9))];
        for (int i = 0; i < 1000; i++) Street();
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    [Benchmark]
    public int Street()
    {
        _pview.BuildFrame(_poses[_i++ & 255], _root, _plan);
        return _plan.CellStepCount;
    }
}
