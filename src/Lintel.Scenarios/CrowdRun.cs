using System.Diagnostics;
using System.Numerics;
using System.Runtime;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;

namespace Lintel.Scenarios;

/// <summary>
/// A world of many landblocks cloned from one: its terrain (heights and types) mirrored on every other column and
/// row, so neighbouring clones meet edge to edge with no step at the seams. Terrain only: the source's buildings,
/// rooms and static objects are not cloned. Landblocks outside the grid are absent.
/// </summary>
public sealed class ClonedTerrainWorld : IWorldSource
{
    private readonly LandblockTerrain _source;

    /// <param name="source">The landblock whose terrain is cloned.</param>
    /// <param name="firstX">Landblock x of the grid's west column.</param>
    /// <param name="firstY">Landblock y of the grid's south row.</param>
    /// <param name="columns">Columns (and rows) of the grid.</param>
    public ClonedTerrainWorld(Landblock source, byte firstX, byte firstY, int columns)
    {
        ArgumentNullException.ThrowIfNull(source);
        if (columns < 1 || firstX + columns > 256 || firstY + columns > 256) throw new ArgumentOutOfRangeException(nameof(columns), columns, "the grid must fit in the landblock ids");
        _source = source.Terrain;
        FirstX = firstX;
        FirstY = firstY;
        Columns = columns;
    }

    public byte FirstX { get; }
    public byte FirstY { get; }
    public int Columns { get; }

    public Landblock? LoadLandblock(ushort landblock)
    {
        int bx = landblock >> 8, by = landblock & 0xFF, i = bx - FirstX, j = by - FirstY;
        if (i < 0 || j < 0 || i >= Columns || j >= Columns) return null;
        var heights = new float[81];
        var words = new ushort[81];
        for (int vx = 0; vx < 9; vx++)
            for (int vy = 0; vy < 9; vy++)
            {
                int sx = i % 2 == 1 ? 8 - vx : vx, sy = j % 2 == 1 ? 8 - vy : vy; // mirrored: the seams match
                heights[9 * vx + vy] = _source.VertexHeight(sx, sy);
                words[9 * vx + vy] = _source.TerrainWord(sx, sy);
            }
        var terrain = LandblockTerrain.FromHeights(CellId.FromParts((byte)bx, (byte)by, CellId.LandBlockPart), heights, words);
        var cells = new LandCell[64];
        for (int cx = 0; cx < 8; cx++)
            for (int cy = 0; cy < 8; cy++)
            {
                var (a, b) = terrain.CellTriangles(cx, cy);
                cells[cx * 8 + cy] = new LandCell(CellId.LandCell((byte)bx, (byte)by, cx, cy), a, b, null, water: terrain.CellWater(cx, cy));
            }
        return new Landblock(landblock, terrain, cells, [], [], []);
    }
}

/// <summary>The measures of a <see cref="CrowdRun"/>.</summary>
/// <param name="Checksum">A hash of every body's final cell and position bits: equal runs give equal sums.</param>
public sealed record CrowdResult(int Bodies, int Landblocks, int Workers, int Ticks, double TickMedianMs, double TickP99Ms, double BytesPerTick, int CellChanges, ulong Checksum);

/// <summary>
/// A server's worth of bodies: <c>bodies</c> walkers spread over a square of cloned landblocks, each wandering
/// with its own seeded heading (turning off what it hits and back from the world's edge), all stepped every
/// 1/30 s tick by a <see cref="BodyCrowd"/>. Shared by `lintel bench crowd` and the tests.
/// </summary>
public sealed class CrowdRun : IDisposable
{
    private const float Tick = 1 / 30f;
    private readonly BodyCrowd _crowd;
    private readonly float[] _heading;
    private readonly Vector3[] _walk;
    private readonly CrowdWander _wander;
    private readonly ClonedTerrainWorld _world;
    private readonly CellId[] _cells; // each body's cell when its walk was last chosen
    private readonly Action<int, int> _chooseWalks;
    private int _tick, _cellChanges;

    public CrowdRun(Landblock source, BodyShape shape, int bodies, int landblocks, int workers, int seed)
    {
        if (bodies < 1) throw new ArgumentOutOfRangeException(nameof(bodies), bodies, "at least one body");
        if (landblocks < 1 || landblocks > 4096) throw new ArgumentOutOfRangeException(nameof(landblocks), landblocks, "1 to 4,096 landblocks");
        int columns = ColumnsFor(landblocks);
        _world = new ClonedTerrainWorld(source, 0x40, 0x40, columns);
        Graph = new CellGraph(_world, new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });
        // A server holds its landblocks before it steps bodies on them: load the grid and the ring round it (absent,
        // but looked up by bodies near the edge) now, or the first body to wander into a landblock no body started
        // on loads it in the middle of a measured tick (22 KB each: the bytes per tick of every grid not filled).
        for (int x = -1; x <= columns; x++)
            for (int y = -1; y <= columns; y++)
                Graph.GetLandblock((ushort)(((0x40 + x) << 8) | (0x40 + y)));
        _crowd = new BodyCrowd(Graph, workers);
        _wander = new CrowdWander(columns, seed);
        Landblocks = landblocks;
        _heading = new float[bodies];
        _cells = new CellId[bodies];
        _walk = new Vector3[bodies];
        var rng = new Random(seed);
        int perBlock = (bodies + landblocks - 1) / landblocks, side = (int)Math.Ceiling(Math.Sqrt(perBlock));
        float spacing = LandDefs.BlockLength / side;
        for (int n = 0; n < bodies; n++)
        {
            int block = n / perBlock, slot = n % perBlock;
            byte bx = (byte)(0x40 + block % columns), by = (byte)(0x40 + block / columns);
            // A jittered grid over the block, reaching its edges, so bodies meet across the seams.
            float x = (slot % side + 0.5f) * spacing + (rng.NextSingle() - 0.5f) * spacing * 0.6f;
            float y = (slot / side + 0.5f) * spacing + (rng.NextSingle() - 0.5f) * spacing * 0.6f;
            var cell = CellId.LandCell(bx, by, (int)(x / LandDefs.CellLength), (int)(y / LandDefs.CellLength));
            var land = Graph.GetLandCell(cell)!;
            float ground = land.TriangleAt(x, y).PlaneHeightAt(x, y);
            _crowd.Add(shape, new Position(cell, new Vector3(x, y, ground + 0.05f)));
            _heading[n] = rng.NextSingle() * MathF.Tau;
            _cells[n] = _crowd.Bodies[n].CellId;
        }
        _chooseWalks = ChooseWalks;
    }

    public CellGraph Graph { get; }
    public int Landblocks { get; }
    public BodyCrowd Crowd => _crowd;

    /// <summary>The world the bodies walk on: the landblocks asked for, rounded up to a square of clones of the source landblock.</summary>
    public ClonedTerrainWorld World => _world;

    /// <summary>How the bodies choose their walks.</summary>
    public CrowdWander Wander => _wander;

    /// <summary>Ticks stepped.</summary>
    public int Ticks => _tick;

    /// <summary>Body <paramref name="body"/>'s heading (radians), the state its walk carries from tick to tick.</summary>
    public float HeadingOf(int body) => _heading[body];

    /// <summary>The columns (and rows) of the square of landblocks a run over <paramref name="landblocks"/> landblocks walks on.</summary>
    public static int ColumnsFor(int landblocks) => (int)Math.Ceiling(Math.Sqrt(landblocks));

    /// <summary>One 1/30 s tick: every body's walk is chosen (deterministically, on the crowd's threads), then the crowd steps.</summary>
    public void Step()
    {
        _crowd.Tick(Tick, _walk, _chooseWalks);
        _tick++;
    }

    /// <summary>The walks of bodies [first, end), by <see cref="CrowdWander"/>; on the way, counts those whose cell changed in the last tick.</summary>
    private void ChooseWalks(int first, int end)
    {
        var bodies = _crowd.Bodies;
        int changed = 0;
        for (int i = first; i < end; i++)
        {
            var body = bodies[i];
            _walk[i] = _wander.Choose(body, i, _tick, ref _heading[i]);
            if (body.CellId != _cells[i]) changed++;
            _cells[i] = body.CellId;
        }
        if (changed > 0) Interlocked.Add(ref _cellChanges, changed);
    }

    /// <summary>Bodies whose cell changed in the ticks stepped so far (counting the last tick's, which the next walk pass would).</summary>
    private int CellChanges()
    {
        var bodies = _crowd.Bodies;
        for (int i = 0; i < bodies.Count; i++)
            if (bodies[i].CellId != _cells[i])
            {
                _cellChanges++;
                _cells[i] = bodies[i].CellId;
            }
        return _cellChanges;
    }

    /// <summary>
    /// Steps until the JIT has compiled no method, on any thread, for <paramref name="quietTicks"/> ticks in a row
    /// (at most <paramref name="maxTicks"/> ticks); returns the ticks stepped. The runtime recompiles hot methods with
    /// their profile for the first seconds of a run, on a background thread that takes a core from the workers: a
    /// run measured meanwhile times the JIT as much as the crowd. Step a scratch crowd through it first (the JIT's
    /// work is per process), and the measured run's results stay those of its own seed and ticks.
    /// </summary>
    public int StepUntilJitSettles(int quietTicks, int maxTicks) => StepUntilJitSettles(quietTicks, maxTicks, TimeSpan.Zero);

    /// <summary>
    /// <see cref="StepUntilJitSettles(int, int)"/>, the quiet spell also lasting at least <paramref name="quietTime"/>.
    /// Counting ticks alone is fooled by a small crowd: the runtime only starts counting calls for recompilation once
    /// 100 ms pass with no new method compiled, so 60 ticks of 1,000 bodies (30 ms) are quiet while every hot method
    /// still runs its first, unoptimised code, and the measured run compiles them (a tick 3–4× as long).
    /// </summary>
    public int StepUntilJitSettles(int quietTicks, int maxTicks, TimeSpan quietTime)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(quietTicks);
        ArgumentOutOfRangeException.ThrowIfNegative(maxTicks);
        long compiled = JitInfo.GetCompiledMethodCount();
        int quiet = 0, stepped = 0;
        long quietSince = Stopwatch.GetTimestamp();
        while (stepped < maxTicks && !(quiet >= quietTicks && Stopwatch.GetElapsedTime(quietSince) >= quietTime))
        {
            Step();
            stepped++;
            long now = JitInfo.GetCompiledMethodCount();
            if (now == compiled) quiet++;
            else
            {
                quiet = 0;
                quietSince = Stopwatch.GetTimestamp();
            }
            compiled = now;
        }
        return stepped;
    }

    /// <summary>Steps <paramref name="warmup"/> ticks, then measures <paramref name="ticks"/> more.</summary>
    /// <remarks>
    /// The bytes per tick are the crowd's threads' own (<see cref="BodyCrowd.AllocatedBytesOnWorkers"/>): counted for
    /// the whole process they included 16,344 B that a runtime thread allocated once in about half the runs (54.5 B a
    /// tick over 300 ticks; with one worker the stepping thread itself allocated nothing; none with dynamic PGO off).
    /// Compiled optimised on its first call, so that its own loop is not recompiled in the middle of the measured ticks.
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    public CrowdResult Measure(int warmup, int ticks)
    {
        for (int i = 0; i < warmup; i++) Step();
        var times = new double[ticks];
        int changesBefore = CellChanges();
        long bytes = _crowd.AllocatedBytesOnWorkers;
        for (int i = 0; i < ticks; i++)
        {
            long start = Stopwatch.GetTimestamp();
            Step();
            times[i] = Stopwatch.GetElapsedTime(start).TotalMilliseconds;
        }
        bytes = _crowd.AllocatedBytesOnWorkers - bytes;
        Array.Sort(times);
        return new CrowdResult(_crowd.Bodies.Count, Landblocks, _crowd.Workers, ticks, times[ticks / 2], times[Math.Min(ticks - 1, (int)Math.Ceiling(ticks * 0.99) - 1)],
            (double)bytes / ticks, CellChanges() - changesBefore, Checksum());
    }

    /// <summary>A hash of every body's cell and position bits.</summary>
    public ulong Checksum()
    {
        var sum = new CrowdChecksum();
        foreach (var b in _crowd.Bodies) sum.Add(b.Position);
        return sum.Value;
    }

    public void Dispose() => _crowd.Dispose();
}

/// <summary>
/// The wander of a <see cref="CrowdRun"/>'s bodies: each walks at 2.5 m/s with its own heading, turning off what it
/// hit and drifting a little otherwise, by a hash of its index, the tick and the seed; within 10 m of the world's
/// edge it aims at the centre. A body's walk depends on nothing but its own state, its index and the tick, so the
/// bodies can be walked on any thread, or on any machine that holds them.
/// </summary>
/// <param name="columns">Columns (and rows) of the square of landblocks, whose south-west one is 0x4040.</param>
/// <param name="seed">The run's seed.</param>
public sealed class CrowdWander(int columns, int seed)
{
    private const float Speed = 2.5f;
    private readonly uint _seed = (uint)seed;
    private readonly float _extent = columns * LandDefs.BlockLength;

    /// <summary>Body <paramref name="index"/>'s walk velocity for tick <paramref name="tick"/> (0 for the first), turning <paramref name="heading"/>.</summary>
    public Vector3 Choose(PhysicsBody body, int index, int tick, ref float heading)
    {
        ArgumentNullException.ThrowIfNull(body);
        float h = heading;
        if (body.LastCollisionNormal is { } n && (n.X != 0 || n.Y != 0)) h = MathF.Atan2(n.Y, n.X) + (Hash(index, tick) - 0.5f); // off what it hit
        else h += (Hash(index, tick) - 0.5f) * 0.2f;
        // Back from the world's edge: aim at the centre when within 10 m of it.
        var g = body.Position.Origin + new Vector3((body.Position.Cell.LandblockX - 0x40) * LandDefs.BlockLength, (body.Position.Cell.LandblockY - 0x40) * LandDefs.BlockLength, 0);
        if (g.X < 10 || g.Y < 10 || g.X > _extent - 10 || g.Y > _extent - 10) h = MathF.Atan2(_extent / 2 - g.Y, _extent / 2 - g.X);
        heading = h;
        return new Vector3(MathF.Cos(h) * Speed, MathF.Sin(h) * Speed, 0);
    }

    /// <summary>A repeatable number in [0, 1) for body <paramref name="i"/> at tick <paramref name="tick"/> (the run's seed mixed in).</summary>
    private float Hash(int i, int tick)
    {
        uint x = (uint)i * 0x9E3779B1u ^ (uint)tick * 0x85EBCA77u ^ _seed * 0xC2B2AE3Du;
        x ^= x >> 15;
        x *= 0x2C1B3C6Du;
        x ^= x >> 12;
        return (x >> 8) / 16777216f;
    }
}

/// <summary>
/// The checksum of a crowd's state: an FNV-1a hash of every body's cell and position bits, added in body order
/// (what <see cref="CrowdRun.Checksum"/> and a cluster's run report: equal runs give equal sums).
/// </summary>
public struct CrowdChecksum
{
    private ulong _h;

    public CrowdChecksum() => _h = 1469598103934665603UL;

    /// <summary>Adds the next body's committed position (cell and origin bits).</summary>
    public void Add(Position position)
    {
        var o = position.Origin;
        foreach (uint v in (ReadOnlySpan<uint>)[position.Cell.Value, BitConverter.SingleToUInt32Bits(o.X), BitConverter.SingleToUInt32Bits(o.Y), BitConverter.SingleToUInt32Bits(o.Z)])
            _h = (_h ^ v) * 1099511628211UL;
    }

    public readonly ulong Value => _h;
}
