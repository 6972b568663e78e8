using System.Numerics;
using Lintel.Scenarios;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>A crowd stepped landblock-parallel gives exactly what one thread gives, and its bodies meet across landblock seams.</summary>
public class CrowdTests
{
    private static Lintel.World.Cells.Landblock Rolling() =>
        new TerrainWorld((x, y) => 10 + 2 * MathF.Sin(x / 30) + MathF.Cos(y / 20)).LoadLandblock(0x4040)!;

    [LongFact]
    public void TwoWorkersGiveExactlyWhatOneGives()
    {
        ulong Run(int workers, int seed = 7)
        {
            using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 600, landblocks: 9, workers, seed);
            for (int i = 0; i < 90; i++) run.Step();
            return run.Checksum();
        }
        ulong one = Run(1);
        Assert.Equal(one, Run(2));
        Assert.Equal(one, Run(2));
        Assert.NotEqual(one, Run(2, seed: 8)); // the checksum is of the run, not a constant
    }

    /// <summary>
    /// <see cref="BodyCrowd.AllocatedBytesOnWorkers"/> counts what the crowd's threads allocate during its ticks — on the
    /// caller's thread and on the helper — and not what another thread of the process allocates meanwhile (the
    /// whole-process count `lintel bench crowd` used to report included a runtime thread's 16 KB in half the runs).
    /// </summary>
    [Fact]
    public void AllocatedBytesOnWorkersCountsTheCrowdsThreadsAndNoOtherThread()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        using var crowd = new BodyCrowd(graph, workers: 2);
        var walk = new Vector3[600];
        for (int i = 0; i < walk.Length; i++)
            crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 7, 4), new Vector3(150 + (i % 30) * 1.5f, 80 + (i / 30) * 1.5f, 10)));
        var threads = new System.Collections.Concurrent.ConcurrentDictionary<int, int>();
        int calls = 0;
        const int Chunk = 4_096;
        var keep = new byte[64][];
        int caller = Environment.CurrentManagedThreadId;
        void Allocating(int first, int end)
        {
            threads[Environment.CurrentManagedThreadId] = 0;
            keep[Interlocked.Increment(ref calls) % keep.Length] = new byte[Chunk];
            if (Environment.CurrentManagedThreadId == caller) Thread.Sleep(2); // leave ranges to the helper, however busy the machine
        }
        for (int i = 0; i < 3; i++) crowd.Tick(1 / 30.0, walk, Allocating); // warm: compiled, the helper running

        long before = crowd.AllocatedBytesOnWorkers;
        calls = 0;
        threads.Clear();
        for (int tick = 0; tick < 20; tick++)
        {
            crowd.Tick(1 / 30.0, walk, Allocating);
            var other = new Thread(() => keep[0] = new byte[1_000_000]); // another thread of the process, between ticks
            other.Start();
            other.Join();
        }
        long counted = crowd.AllocatedBytesOnWorkers - before;
        Assert.True(threads.Count == 2, $"the walks were chosen on {threads.Count} thread(s), not on both of the crowd's");
        long chosen = (long)calls * Chunk;
        // At least what the walk choices allocated on both threads; far less than the other thread's 20 MB (the slack: the
        // arrays' headers, and up to an allocation quantum a thread that a garbage collection may count as used).
        Assert.InRange(counted, chosen, chosen + 20 * 64 * 1024);
    }

    [Fact]
    public void StepUntilJitSettlesStopsAtItsBoundAndStepsTheRun()
    {
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 50, landblocks: 1, workers: 1, seed: 5);
        ulong before = run.Checksum();
        // A quiet spell longer than the bound can never be seen: the bound ends it, after exactly that many ticks.
        Assert.Equal(7, run.StepUntilJitSettles(quietTicks: 1_000, maxTicks: 7));
        Assert.NotEqual(before, run.Checksum());
        Assert.Equal(0, run.StepUntilJitSettles(quietTicks: 0, maxTicks: 7));
        Assert.Throws<ArgumentOutOfRangeException>(() => run.StepUntilJitSettles(-1, 7));
        Assert.Throws<ArgumentOutOfRangeException>(() => run.StepUntilJitSettles(1, -1));
        // The quiet spell must also last long enough (a small crowd's 60 ticks pass before the runtime starts counting
        // calls): it is never shorter than asked, however fast the ticks, and the tick bound still ends it.
        var clock = System.Diagnostics.Stopwatch.StartNew();
        Assert.InRange(run.StepUntilJitSettles(quietTicks: 1, maxTicks: 1_000_000, quietTime: TimeSpan.FromMilliseconds(150)), 1, 1_000_000);
        Assert.True(clock.Elapsed >= TimeSpan.FromMilliseconds(150), $"settled after {clock.Elapsed.TotalMilliseconds} ms");
        Assert.Equal(7, run.StepUntilJitSettles(quietTicks: 1, maxTicks: 7, quietTime: TimeSpan.FromHours(1)));
    }

    /// <summary>
    /// The same run as main gave before the shadows were re-registered in parallel (computed on 61bc54b): every
    /// body's cell and position bits, and every cell's shadow list (which bodies, in which order), on one worker and two.
    /// </summary>
    [LongTheory]
    [InlineData(1)]
    [InlineData(2)]
    public void ACrowdRunGivesWhatItGaveBeforeTheParallelReRegistration(int workers)
    {
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 1000, landblocks: 16, workers, seed: 21);
        for (int i = 0; i < 60; i++) run.Step();
        Assert.Equal(PinnedChecksum, run.Checksum());
        Assert.Equal(PinnedShadows, ShadowFingerprint(run.Crowd));
    }

    private const ulong PinnedChecksum = 13728377933864352502, PinnedShadows = 3920572381013077138;

    [LongFact]
    public void EveryCellsShadowListIsTheSameOnTwoWorkersAsOnOne()
    {
        using var one = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 900, landblocks: 9, workers: 1, seed: 4);
        using var two = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 900, landblocks: 9, workers: 2, seed: 4);
        for (int tick = 1; tick <= 60; tick++)
        {
            one.Step();
            two.Step();
            if (tick % 15 != 0) continue;
            var a = ShadowLists(one.Crowd);
            var b = ShadowLists(two.Crowd);
            Assert.Equal(a.Keys.Order(), b.Keys.Order());
            foreach (var (cell, bodies) in a) Assert.Equal(bodies, b[cell]);
            Assert.True(a.Count > 100, $"only {a.Count} cells occupied");
            Assert.Contains(a.Values, list => list.Count > 2); // some cells hold several bodies
            for (int i = 0; i < one.Crowd.Bodies.Count; i++) Assert.Equal(one.Crowd.Bodies[i].ShadowCells, two.Crowd.Bodies[i].ShadowCells);
        }
    }

    /// <summary>Every occupied cell's shadow list, as body indices in list order.</summary>
    private static Dictionary<CellId, List<int>> ShadowLists(BodyCrowd crowd)
    {
        var index = new Dictionary<PhysicsBody, int>(ReferenceEqualityComparer.Instance);
        for (int i = 0; i < crowd.Bodies.Count; i++) index[crowd.Bodies[i]] = i;
        var cells = new List<CellId>();
        crowd.Shadows.AddOccupiedCells(cells);
        Assert.Equal(cells.Count, crowd.Shadows.OccupiedCells);
        return cells.ToDictionary(c => c, c => crowd.Shadows.In(c).Select(b => index[b]).ToList());
    }

    private static ulong ShadowFingerprint(BodyCrowd crowd)
    {
        ulong h = 1469598103934665603UL;
        void Mix(uint v) => h = (h ^ v) * 1099511628211UL;
        foreach (var (cell, bodies) in ShadowLists(crowd).OrderBy(kv => kv.Key))
        {
            Mix(cell.Value);
            Mix((uint)bodies.Count);
            foreach (int b in bodies) Mix((uint)b);
        }
        return h;
    }

    [Fact]
    public async Task HelpersThatBlockedBetweenTicksComeBackForTheNext()
    {
        ulong Run(bool pauses)
        {
            using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 200, landblocks: 4, workers: 2, seed: 11);
            for (int i = 0; i < 12; i++)
            {
                run.Step();
                if (pauses && i % 3 == 0) Thread.Sleep(40); // longer than the helpers spin: they block, and must be woken
            }
            return run.Checksum();
        }
        var steady = Run(false);
        var pausing = await Task.Run(() => Run(true)).WaitAsync(TimeSpan.FromSeconds(60)); // a lost wake-up would hang here
        Assert.Equal(steady, pausing);
    }

    [Fact]
    public void BodiesEitherSideOfALandblockSeamCollide()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        using var crowd = new BodyCrowd(graph, workers: 2);
        // Landblocks 0x4040 and 0x4140 meet at x = 192 (0x4140-local x = 0): one body 1.5 m west of it, one 1.5 m east.
        var west = crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 7, 4), new Vector3(190.5f, 100, 10)));
        var east = crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x41, 0x40, 0, 4), new Vector3(1.5f, 100, 10)));
        var walk = new[] { new Vector3(2.5f, 0, 0), new Vector3(-2.5f, 0, 0) };
        for (int i = 0; i < 60; i++) crowd.Tick(1 / 30.0, walk);
        float gap = east.Position.Origin.X + 192 - west.Position.Origin.X;
        Assert.InRange(gap, 2 * 0.48f - 0.002f, 2 * 0.48f + 0.2f);
        Assert.Equal(0x4040, west.CellId.Landblock);
        Assert.Equal(0x4140, east.CellId.Landblock);
    }

    /// <summary>
    /// A crowd places and steps its bodies with its own transitions, so 10,000 bodies do not carry 10,000 transitions
    /// of 1.6 KB each that they never tick with. Bytes allocated by adding bodies are counted on this thread; a body's
    /// sweep diagnostics read as a sweep that never ran, without making one; a body placed by itself still makes its
    /// own; and a crowd whose placing transition has placed other bodies first puts a body exactly where it lands alone.
    /// </summary>
    [Fact]
    public void ACrowdsBodiesHoldNoTransitionOfTheirOwn()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10 + 0.1f * x));
        using var crowd = new BodyCrowd(graph, workers: 2);
        Position At(int i) => new(CellId.LandCell(0x40, 0x40, 7, 4), new Vector3(150 + (i % 20) * 1.5f, 80 + (i / 20) * 1.5f, 30));
        crowd.Add(TerrainWorld.Person, At(0)); // compiled and warm
        const int Added = 200;
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 1; i <= Added; i++) crowd.Add(TerrainWorld.Person, At(i));
        double perBody = (GC.GetAllocatedBytesForCurrentThread() - before) / (double)Added;
        Assert.True(perBody < 1_200, $"adding a body to a crowd allocated {perBody:F0} B (580 B without a transition of its own, 2,210 B with one)");

        var walk = new Vector3[crowd.Bodies.Count];
        for (int tick = 0; tick < 10; tick++) crowd.Tick(1 / 30.0, walk);
        Assert.All(crowd.Bodies, b => Assert.Null(b.OwnTransitionIfMade));
        var sweep = crowd.Bodies[5].LastSweep;
        _ = (sweep.Ran, sweep.SubSteps, sweep.CellArrayCount, sweep.SweptCell, sweep.Probe); // compiled
        long read = GC.GetAllocatedBytesForCurrentThread();
        var seen = (sweep.Ran, sweep.SubSteps, sweep.CellArrayCount, sweep.SweptCell, sweep.Probe);
        long readBytes = GC.GetAllocatedBytesForCurrentThread() - read;
        Assert.Equal((false, 0, 0, CellId.None, default(Position)), seen);
        Assert.Equal(0, readBytes);
        Assert.Null(crowd.Bodies[5].OwnTransitionIfMade);
        Assert.Throws<ArgumentOutOfRangeException>(() => sweep.CellArrayAt(0));

        var alone = new PhysicsBody(graph, TerrainWorld.Person);
        alone.Place(At(7));
        Assert.NotNull(alone.OwnTransitionIfMade);
        using var single = new BodyCrowd(graph, workers: 1);
        for (int i = 0; i < 5; i++) // other spots first, far from the one compared (none of them is near enough to meet it)
            single.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 1 + i, 6), new Vector3(30 + 24 * i, 150 + 2 * i, 40)));
        var placedByCrowd = single.Add(TerrainWorld.Person, At(7));
        Assert.Equal(alone.Position, placedByCrowd.Position);
        Assert.Equal(alone.CellId, placedByCrowd.CellId);
        Assert.Equal(alone.Contact, placedByCrowd.Contact);
        Assert.Throws<ArgumentException>(() => crowd.Add(TerrainWorld.Person, new Position(At(0).Cell, new Vector3(float.NaN, 0, 0))));
        var rejected = new PhysicsBody(graph, TerrainWorld.Person);
        Assert.Throws<ArgumentException>(() => rejected.Place(new Position(At(0).Cell, new Vector3(0, float.PositiveInfinity, 0))));
        Assert.Null(rejected.OwnTransitionIfMade); // checked before anything is made
    }

    /// <summary>
    /// What a crowd worker writes for every body it steps lies at least a cache line from either end of its block, so
    /// it cannot share a line with the next worker's transition, made right after it (the crowd's two workers ran 1.2×
    /// one instead of 1.4× while it did). Read from the layout the runtime is given, since no timing belongs in a test.
    /// </summary>
    [Fact]
    public void ACrowdWorkersStateSitsACacheLineFromEitherEndOfItsBlock()
    {
        const int CacheLine = 64;
        const System.Reflection.BindingFlags Fields = System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.NonPublic | System.Reflection.BindingFlags.Public;
        var padded = typeof(CrowdWorker).GetNestedType("Padded", System.Reflection.BindingFlags.NonPublic)!;
        Assert.Single(typeof(CrowdWorker).GetFields(Fields)); // all its state is in the block
        var layout = padded.StructLayoutAttribute!;
        Assert.Equal(System.Runtime.InteropServices.LayoutKind.Explicit, layout.Value);
        int widest = System.Runtime.CompilerServices.Unsafe.SizeOf<CrowdSlot>();
        var fields = padded.GetFields(Fields);
        Assert.NotEmpty(fields);
        foreach (var field in fields)
        {
            int offset = ((System.Runtime.InteropServices.FieldOffsetAttribute)field.GetCustomAttributes(typeof(System.Runtime.InteropServices.FieldOffsetAttribute), false)[0]).Value;
            Assert.True(offset >= CacheLine, $"{field.Name} at {offset}");
            Assert.True(offset + widest <= layout.Size - CacheLine, $"{field.Name} at {offset} of {layout.Size}");
        }
    }

    [Fact]
    public void ACrowdTickAllocatesNothingOnceWarm() => CrowdTicksAllocateNothing();

    /// <summary>
    /// Issue 24 item 8's flake, made to happen: another thread of the process allocates, so background GCs land inside
    /// measured ticks (a GC retires the thread's allocation context, and the per-thread counter then counts its unused
    /// remainder, 5–8 KB). On the main before ThreadAllocations (4663efc^) this failed 5 of 5 runs with the issue's
    /// "8136 B in a tick that compiled nothing"; measured alone, without the noise, it passed there.
    /// </summary>
    [LongFact]
    public void ACrowdTickAllocatesNothingWhileAnotherThreadAllocates()
    {
        using var noise = new AllocatingThread();
        CrowdTicksAllocateNothing();
    }

    /// <summary>A thread that allocates until disposed: small arrays, and a large one every 1,000 (background GCs), paced.</summary>
    private sealed class AllocatingThread : IDisposable
    {
        private volatile bool _stop;
        private readonly Thread _thread;

        public AllocatingThread()
        {
            _thread = new Thread(() =>
            {
                var keep = new byte[64][];
                for (long n = 0; !_stop; n++)
                {
                    keep[n % 64] = new byte[512];
                    if (n % 1000 != 0) continue;
                    keep[(n / 1000) % 64] = new byte[200_000];
                    Thread.Sleep(1); // a GC now and then, not in every tick: most ticks must stay measurable
                }
                GC.KeepAlive(keep);
            })
            { IsBackground = true, Name = "allocating noise" };
            _thread.Start();
        }

        public void Dispose()
        {
            _stop = true;
            _thread.Join();
        }
    }

    private static void CrowdTicksAllocateNothing()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        // One worker, so every allocation is on this thread (xunit runs other test classes in this process at once,
        // which a process-wide counter would see); the per-body path is the same on every worker.
        using var crowd = new BodyCrowd(graph, workers: 1);
        var walk = new Vector3[16];
        for (int i = 0; i < 16; i++)
        {
            crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 7, 4), new Vector3(186 + (i % 4) * 1.5f, 96 + (i / 4) * 1.5f, 10)));
            walk[i] = new Vector3(i % 2 == 0 ? 1 : -1, 0, 0);
        }
        for (int i = 0; i < 60; i++) crowd.Tick(1 / 30.0, walk);
        // Each tick measured on its own; the crowd steps on until 54 ticks could be measured free of the runtime's own work.
        var ticks = new ThreadAllocations();
        for (int i = 0; i < 600 && ticks.Trusted < 54; i++) ticks.Measure(() => crowd.Tick(1 / 30.0, walk));
        ticks.AssertNone(atLeast: 54);

        // A wandering crowd, packed tight (about three bodies per land cell): cells fill and empty, some reach more
        // bodies than ever before, bodies move between landblocks — and still nothing is allocated.
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 800, landblocks: 4, workers: 1, seed: 3);
        for (int i = 0; i < 30; i++) run.Step();
        int peakBefore = PeakBodiesInACell(run.Crowd);
        ticks = new ThreadAllocations();
        int peak = 0;
        for (int i = 0; i < 1_500 && (ticks.Trusted < 135 || i < 150); i++)
        {
            ticks.Measure(run.Step);
            if (i % 10 == 9) peak = Math.Max(peak, PeakBodiesInACell(run.Crowd)); // the look itself is not the crowd's
        }
        ticks.AssertNone(atLeast: 135);
        Assert.True(peak > peakBefore, $"the run should crowd some cell beyond its warm-up peak of {peakBefore} (saw {peak})");
    }

    [Fact]
    public void ACrowdRunWalkingIntoALandblockNoBodyStartedOnAllocatesNothing()
    {
        // Three landblocks on a 2×2 grid: the fourth, 0x4141, starts empty, and the wander's turn from the world's edge
        // aims at the centre, its corner. The world a run walks on is loaded before it steps (a server's is), so the
        // first body to reach the empty landblock finds it loaded; before, that tick loaded it (22 KB).
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 300, landblocks: 3, workers: 1, seed: 9);
        Assert.DoesNotContain(run.Crowd.Bodies, b => b.CellId.Landblock == 0x4141);
        for (int i = 0; i < 30; i++) run.Step();
        var ticks = new ThreadAllocations();
        bool entered = false;
        for (int i = 0; i < 1_500 && (ticks.Trusted < 270 || !entered); i++)
        {
            ticks.Measure(run.Step);
            entered |= run.Crowd.Bodies.Any(b => b.CellId.Landblock == 0x4141);
        }
        Assert.True(entered, "some body should walk into the landblock no body started on");
        ticks.AssertNone(atLeast: 270);
    }

    private static int PeakBodiesInACell(BodyCrowd crowd)
    {
        var cells = new List<CellId>();
        crowd.Shadows.AddOccupiedCells(cells);
        return cells.Max(c => crowd.Shadows.In(c).Count);
    }

    [Fact]
    public void TheWalkChooserSeesEveryBodyOnceBeforeAnyMoves()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        using var crowd = new BodyCrowd(graph, workers: 2);
        const int n = 600; // not a whole number of the chooser's ranges
        for (int i = 0; i < n; i++)
            crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, (byte)(0x40 + i % 2), i / 2 % 8, i / 16 % 8), new Vector3(i / 2 % 8 * 24 + 12, i / 16 % 8 * 24 + 2 + i / 128 * 4, 10)));
        var walk = new Vector3[n];
        var seen = new int[n];
        var before = new Vector3[n];
        for (int tick = 1; tick <= 3; tick++)
        {
            var starts = crowd.Bodies.Select(b => b.Position.Origin).ToArray();
            crowd.Tick(1 / 30.0, walk, (first, end) =>
            {
                for (int i = first; i < end; i++)
                {
                    Interlocked.Increment(ref seen[i]);
                    before[i] = crowd.Bodies[i].Position.Origin;
                    walk[i] = new Vector3(i % 2 == 0 ? 2 : -2, 0, 0);
                }
            });
            Assert.All(seen, s => Assert.Equal(tick, s));
            Assert.Equal(starts, before); // chosen before any body moved
            for (int i = 0; i < n; i++) Assert.Equal(i % 2 == 0, crowd.Bodies[i].Position.Origin.X > starts[i].X);
        }
        var e = Assert.Throws<AggregateException>(() => crowd.Tick(1 / 30.0, walk, (first, _) => throw new FormatException($"range at {first}")));
        Assert.IsType<FormatException>(e.InnerException);
        crowd.Tick(1 / 30.0, walk); // the crowd goes on
    }

    [Fact]
    public void OneWalkVelocityPerBodyIsRequired()
    {
        using var crowd = new BodyCrowd(new CellGraph(new TerrainWorld((x, y) => 10)), workers: 1);
        crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 4, 4), new Vector3(100, 100, 10)));
        Assert.Throws<ArgumentException>(() => crowd.Tick(1 / 30.0, new Vector3[2]));
    }
}

/// <summary>A crowd at a building's door: bodies shadowed into its rooms (EnvCells) give the same on one worker and two.</summary>
public class CrowdBuildingTests(BuildingWorld w) : IClassFixture<BuildingWorld>
{
    [LongFact]
    public void ACrowdThroughADoorGivesTheSameOnOneWorkerAndTwo()
    {
        (List<string> Bodies, int RoomEntries) Run(int workers)
        {
            using var crowd = new BodyCrowd(w.Graph, workers);
            var walk = new List<Vector3>();
            for (int i = 0; i < 18; i++)
            {
                // Twelve in single file up to the door (x = 99, y = 99), six more crossing in front of the building.
                var at = i < 12 ? new Vector3(99, 97 - 1.5f * i, 0) : new Vector3(93 + 2 * (i - 12), 95, 0);
                crowd.Add(w.Shape, new Position(LandDefs.GetOutsideCellId(new CellId(0xA9B4FFFF), at), at));
                walk.Add(i < 12 ? new Vector3(0, 2.5f, 0) : new Vector3(i % 2 == 0 ? 2 : -2, 0, 0));
            }
            var forth = walk.ToArray();
            var back = walk.Select(v => -v).ToArray();
            int roomEntries = 0;
            for (int tick = 0; tick < 150; tick++)
            {
                crowd.Tick(1 / 30.0, tick < 100 ? forth : back);
                roomEntries += crowd.Bodies.Sum(b => b.ShadowCells.Count(c => c.IsEnvCell));
            }
            var cells = new List<CellId>();
            crowd.Shadows.AddOccupiedCells(cells);
            var lists = cells.Order().Select(c => $"{c}: {string.Join(",", crowd.Shadows.In(c).Select(b => IndexOf(crowd, b)))}");
            return ([.. crowd.Bodies.Select(b => $"{b.CellId} {b.Position.Origin.X:R} {b.Position.Origin.Y:R} {b.Position.Origin.Z:R}"), .. lists], roomEntries);
        }
        var one = Run(1);
        Assert.True(one.RoomEntries > 100, $"the bodies should reach the rooms ({one.RoomEntries} room entries)");
        var two = Run(2);
        Assert.Equal(one.Bodies, two.Bodies);
        Assert.Equal(one.RoomEntries, two.RoomEntries);
    }

    private static int IndexOf(BodyCrowd crowd, PhysicsBody body)
    {
        for (int i = 0; i < crowd.Bodies.Count; i++)
            if (ReferenceEquals(crowd.Bodies[i], body)) return i;
        return -1;
    }
}
