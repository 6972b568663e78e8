using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics.X86;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// Many bodies sharing one <see cref="ObjectShadows"/> registry, stepped together on several threads, landblock by
/// landblock. Each tick runs in four phases, one per colour of a 2×2 checkerboard of landblock ids, so no two
/// landblocks stepped at once are neighbours; within a landblock, bodies step one after another in the order they
/// were added, each worker with its own transition. A body reaches at most one land cell beyond its landblock, so
/// bodies of landblocks stepped together never meet — and the crowd checks it: a body that meets another one that
/// is moving in the same phase from another landblock fails the tick (<see cref="InvalidOperationException"/>)
/// rather than give an answer that depends on timing. After each phase's stepping, once every worker has finished
/// it, the workers re-register the phase's shadows, again landblock by landblock, each landblock's bodies in the
/// order they were added: in one phase a land cell's list is written by the bodies of one landblock only (the
/// landblocks that can reach a cell are neighbours, so of different colours), so every list comes out as one thread
/// would leave it; an EnvCell that bodies of two landblocks enter in one phase fails the tick. The walks can be
/// chosen on the workers too (<see cref="Tick(double, ReadOnlyMemory{Vector3}, Action{int, int}?)"/>), so the only
/// serial part of a tick is sorting the bodies into landblocks.
/// The result of a tick does not depend on the number of workers: one worker gives exactly what two give.
/// </summary>
public sealed class BodyCrowd : IDisposable
{
    private readonly CellGraph _graph;
    private readonly List<PhysicsBody> _bodies = [];
    private readonly Transition[] _transitions;
    private readonly Transition _placement; // places the bodies added, so that no body makes a transition of its own (see Add)
    private readonly Thread[] _threads;
    private readonly PhaseGate? _gate;
    // Grouping, rebuilt every tick without allocating (a counting sort of the bodies by landblock):
    private readonly int[] _perLandblock = new int[ushort.MaxValue + 1]; // bodies counted into each landblock, then its bucket's next slot
    private ushort[] _landblockOf = []; // each body's landblock this tick (read on the workers, before grouping)
    private int[] _order = []; // body indices, bucket after bucket, each bucket in body order
    private Bucket[] _buckets = []; // by phase, then landblock id
    private int[] _largestFirst = []; // bucket indices, by phase, then size (largest first), then landblock id
    private readonly int[] _phaseStart = new int[5]; // phase p's buckets are [_phaseStart[p], _phaseStart[p + 1])
    private Part _part; // what the workers are doing
    private int _end; // the work items of the part: body ranges, or the phase's buckets in _largestFirst
    private readonly Comparison<int> _bySize;
    private ReadOnlyMemory<Vector3> _walk;
    private Action<int, int>? _chooseWalks;
    private double _seconds;
    private int _next;
    private int _tickStamp, _phaseStamp; // the crowd check's marks: a body steps in phase _tickStamp + its colour
    private int _nextPhase = -1; // the phase StepPhase steps next; -1 between ticks
    private long _ticks;
    private long _shadowEpoch; // the phase's shadow order, less the body's place: see Part.Apply
    private volatile bool _stopping;
    private Exception? _failure;
    private readonly long[] _allocatedOnWorker; // what each crowd thread allocated in its shares of the ticks

    /// <param name="graph">The world (its cell graph is safe to share between threads).</param>
    /// <param name="workers">Threads to step bodies on (the caller's is one of them); 0 for one per processor.</param>
    public BodyCrowd(CellGraph graph, int workers = 0)
    {
        ArgumentNullException.ThrowIfNull(graph);
        if (workers < 0) throw new ArgumentOutOfRangeException(nameof(workers), workers, "zero (one per processor) or more");
        _graph = graph;
        _bySize = (x, y) =>
        {
            ref readonly var a = ref _buckets[x];
            ref readonly var b = ref _buckets[y];
            return a.Count != b.Count ? b.Count - a.Count : a.Landblock - b.Landblock;
        };
        Workers = workers == 0 ? Environment.ProcessorCount : workers;
        _transitions = new Transition[Workers];
        _allocatedOnWorker = new long[Workers];
        for (int i = 0; i < Workers; i++) _transitions[i] = new Transition(graph) { Crowd = new CrowdWorker() };
        _placement = new Transition(graph);
        _threads = new Thread[Workers - 1];
        if (Workers > 1)
        {
            _gate = new PhaseGate(Workers - 1);
            for (int i = 0; i < _threads.Length; i++)
            {
                int worker = i + 1;
                _threads[i] = new Thread(() => WorkerLoop(worker)) { IsBackground = true, Name = $"lintel-crowd-{worker}" };
                _threads[i].Start();
            }
        }
    }

    /// <summary>Threads the crowd steps bodies on.</summary>
    public int Workers { get; }

    /// <summary>
    /// The bytes the crowd's own threads have allocated while doing their shares of its ticks (choosing walks, stepping
    /// bodies, re-registering shadows), each thread counted by <see cref="GC.GetAllocatedBytesForCurrentThread"/> from the
    /// start to the end of each share: the difference between two readings between ticks is what those ticks allocated,
    /// and nothing the process's other threads (the runtime's compiler among them) or the caller between ticks allocated.
    /// </summary>
    public long AllocatedBytesOnWorkers
    {
        get
        {
            long sum = 0;
            foreach (long bytes in _allocatedOnWorker) sum += bytes;
            return sum;
        }
    }

    /// <summary>The registry the crowd's bodies collide through.</summary>
    public ObjectShadows Shadows { get; } = new();

    /// <summary>The bodies, in the order they were added (the order they step in within a landblock).</summary>
    public IReadOnlyList<PhysicsBody> Bodies => _bodies;

    /// <summary>
    /// Adds a body and places it (retail placement: the nearest clear spot within 4 m). The crowd's own transitions
    /// place and step it: a body of a crowd holds no transition of its own (1.6 KB each, which spread the bodies a tick
    /// walks over across nearly four times the memory), unless something asks it to tick or place itself. Its
    /// <see cref="PhysicsBody.LastSweep"/> reads as a sweep that never ran.
    /// </summary>
    /// <exception cref="ArgumentException">The position is not finite or the cell id is out of range.</exception>
    /// <exception cref="PlacementException">No cell holds the point, or every spot near it is blocked.</exception>
    /// <exception cref="InvalidOperationException">Called in the middle of a tick.</exception>
    public PhysicsBody Add(BodyShape shape, Position at)
    {
        ThrowIfInTick();
        var body = new PhysicsBody(_graph, shape, Shadows);
        body.PlaceWith(_placement, at, keepVelocity: false);
        _placement.Mover = null; // a body taken out of the crowd later is not kept alive by the transition that placed it
        body.ShadowsDeferred = true;
        body.ShadowOrder = ((5 * Ticks) << 32) | (uint)_bodies.Count; // placed between ticks, after every body before it
        _bodies.Add(body);
        EnsureRoom();
        return body;
    }

    /// <summary>The per-body arrays hold every body.</summary>
    private void EnsureRoom()
    {
        if (_order.Length < _bodies.Count)
        {
            int room = Math.Max(16, 2 * _order.Length);
            _order = new int[room];
            _landblockOf = new ushort[room];
            _buckets = new Bucket[Math.Min(room, _perLandblock.Length)];
            _largestFirst = new int[_buckets.Length];
        }
    }

    /// <summary>
    /// Steps every body by <paramref name="seconds"/>, body <c>i</c> walking with <paramref name="walkVelocities"/>[i]
    /// (as <see cref="PhysicsBody.Tick"/>). Allocates nothing once warm.
    /// </summary>
    /// <exception cref="ArgumentException">There is not one walk velocity per body.</exception>
    /// <exception cref="InvalidOperationException">Bodies of two landblocks stepped at once met (see the class remarks).</exception>
    public void Tick(double seconds, ReadOnlyMemory<Vector3> walkVelocities) => Tick(seconds, walkVelocities, null);

    /// <summary>
    /// <see cref="Tick(double, ReadOnlyMemory{Vector3})"/>, the walks chosen first on the crowd's threads:
    /// <paramref name="chooseWalks"/>(first, end) is called for ranges of body indices that together cover every body
    /// once, before any body moves, and writes the walk velocities of bodies [first, end) into the memory behind
    /// <paramref name="walkVelocities"/>. It may read any body and write its own per-body state for those indices,
    /// nothing else: which thread gets which range changes from tick to tick, so what it writes for a body must depend
    /// on nothing but that body. It should not allocate, or the tick does.
    /// </summary>
    /// <exception cref="ArgumentException">There is not one walk velocity per body.</exception>
    /// <exception cref="InvalidOperationException">Bodies of two landblocks stepped at once met (see the class remarks).</exception>
    /// <exception cref="AggregateException"><paramref name="chooseWalks"/> (or a body's step) threw; the tick is lost.</exception>
    public void Tick(double seconds, ReadOnlyMemory<Vector3> walkVelocities, Action<int, int>? chooseWalks)
    {
        BeginTick(seconds, walkVelocities, chooseWalks);
        for (int phase = 0; phase < 4; phase++) StepPhase(phase);
    }

    /// <summary>
    /// The first part of <see cref="Tick(double, ReadOnlyMemory{Vector3}, Action{int, int}?)"/>, for a caller that
    /// has work of its own between the phases (a cluster region brings in the bodies its neighbours moved): the walks
    /// are chosen and the bodies grouped by landblock; then <see cref="StepPhase"/> is called for phases 0, 1, 2 and 3
    /// in turn, and the tick is whole. <paramref name="walkVelocities"/> is read until the last phase.
    /// </summary>
    /// <exception cref="ArgumentException">There is not one walk velocity per body.</exception>
    /// <exception cref="InvalidOperationException">The last tick's phases were not all stepped.</exception>
    /// <exception cref="AggregateException"><paramref name="chooseWalks"/> threw; the tick is lost.</exception>
    public void BeginTick(double seconds, ReadOnlyMemory<Vector3> walkVelocities, Action<int, int>? chooseWalks)
    {
        if (walkVelocities.Length != _bodies.Count)
            throw new ArgumentException($"{walkVelocities.Length} walk velocities for {_bodies.Count} bodies", nameof(walkVelocities));
        ObjectDisposedException.ThrowIf(_stopping, this);
        if (_nextPhase >= 0) throw new InvalidOperationException($"the tick begun before has phases {_nextPhase} to 3 left to step");
        _walk = walkVelocities;
        _seconds = seconds;
        _chooseWalks = chooseWalks;
        _tickStamp += 4;
        _gate?.WakeSleepers(); // helpers that blocked since the last tick start spinning for the first part
        try
        {
            Run(Part.Prepare, 0, (_bodies.Count + RangeLength - 1) / RangeLength); // choose walks, read each body's landblock
            Group();
            // Room for every entry (a body in the open is in at most four cells) and for the cells a phase's bodies may
            // empty (at most four a body), which stay linked until the phase's writes end: moving never grows the registry.
            Shadows.EnsureCapacity(8 * _bodies.Count);
        }
        finally
        {
            _chooseWalks = null;
        }
        _nextPhase = 0;
    }

    /// <summary>
    /// Steps the bodies of one colour of landblocks, then re-registers their shadows (see the class remarks): phase
    /// <paramref name="phase"/> of the tick <see cref="BeginTick"/> began. After phase 3, <see cref="Ticks"/> counts the tick.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="phase"/> is not the next phase of a begun tick.</exception>
    /// <exception cref="InvalidOperationException">Bodies of two landblocks stepped at once met; the tick is lost.</exception>
    /// <exception cref="AggregateException">A body's step threw; the tick is lost.</exception>
    public void StepPhase(int phase)
    {
        if (phase != _nextPhase || phase < 0)
            throw new ArgumentOutOfRangeException(nameof(phase), phase, _nextPhase < 0 ? "no tick has been begun (BeginTick)" : $"phase {_nextPhase} is next");
        _nextPhase = -1; // a phase that throws loses the tick
        int first = _phaseStart[phase], end = _phaseStart[phase + 1];
        if (first != end)
        {
            _phaseStamp = _tickStamp + phase;
            _shadowEpoch = ((5 * Ticks) + phase + 1) << 32;
            Run(Part.Step, first, end);
            Shadows.BeginConcurrentWrites();
            try
            {
                Run(Part.Apply, first, end); // the same buckets, the same hand-out: nobody reads the registry meanwhile
            }
            finally
            {
                Shadows.EndConcurrentWrites();
            }
        }
        if (phase < 3) _nextPhase = phase + 1;
        else Ticks++;
    }

    /// <summary>
    /// Ticks stepped whole. A body's place in the shadow lists is ordered by the tick and phase it was last
    /// re-registered in (see <see cref="BodySnapshot.ShadowOrder"/>): a crowd resumed from snapshots taken after tick
    /// <c>t</c> sets this to <c>t</c> before it steps, so the bodies it re-registers come after the restored ones.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">Set to a negative number.</exception>
    /// <exception cref="InvalidOperationException">Set in the middle of a tick.</exception>
    public long Ticks
    {
        get => _ticks;
        set
        {
            ArgumentOutOfRangeException.ThrowIfNegative(value);
            ThrowIfInTick();
            _ticks = value;
        }
    }

    /// <summary>
    /// Puts a body restored from <paramref name="snapshot"/> at place <paramref name="index"/> of <see cref="Bodies"/>
    /// (the order bodies step in within a landblock): a body handed over by another process, or resumed from a save.
    /// Its shadows take their places in the registry's lists by <see cref="BodySnapshot.ShadowOrder"/>. Between ticks.
    /// </summary>
    /// <exception cref="ArgumentException">The snapshot's cell is not in this crowd's world, or a number in it is not finite.</exception>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="index"/> is outside [0, <see cref="Bodies"/>.Count].</exception>
    /// <exception cref="InvalidOperationException">Called in the middle of a tick.</exception>
    public PhysicsBody Insert(int index, BodyShape shape, BodySnapshot snapshot)
    {
        ArgumentNullException.ThrowIfNull(shape);
        ArgumentNullException.ThrowIfNull(snapshot);
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(index, _bodies.Count);
        ThrowIfInTick();
        var body = new PhysicsBody(_graph, shape, Shadows);
        body.Restore(snapshot);
        body.ShadowsDeferred = true;
        _bodies.Insert(index, body);
        EnsureRoom();
        return body;
    }

    /// <summary>Takes body <paramref name="index"/> out of the crowd and out of every shadow list (handed to another process, or despawned). Between ticks.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="index"/> is outside [0, <see cref="Bodies"/>.Count).</exception>
    /// <exception cref="InvalidOperationException">Called in the middle of a tick.</exception>
    public PhysicsBody RemoveAt(int index)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, _bodies.Count);
        ThrowIfInTick();
        var body = _bodies[index];
        _bodies.RemoveAt(index);
        body.RemoveShadows();
        body.ShadowsDeferred = false;
        body.Crowd = default;
        return body;
    }

    private void ThrowIfInTick()
    {
        if (_nextPhase >= 0) throw new InvalidOperationException($"the crowd is in the middle of a tick (phase {_nextPhase} is next)");
    }

    /// <summary>Bodies in one range handed to <see cref="Part.Prepare"/>.</summary>
    private const int RangeLength = 256;

    /// <summary>Runs work items [first, end) of one part on every worker and waits for all of them.</summary>
    private void Run(Part part, int first, int end)
    {
        _part = part;
        _next = first;
        _end = end;
        _gate?.Open();
        Work(0);
        _gate?.WaitForHelpers();
        if (_failure is { } failure)
        {
            _failure = null;
            throw failure is InvalidOperationException ? new InvalidOperationException(failure.Message, failure) : new AggregateException(failure);
        }
    }

    /// <summary>
    /// Buckets the bodies by landblock (where each stands at the start of the tick, read by <see cref="Part.Prepare"/>)
    /// and the buckets by colour: a counting sort into <see cref="_order"/>, the buckets of each phase in landblock id
    /// order, and the order they are handed out in (largest first, so no worker is left with a big one at the end of a
    /// phase). It reads only this crowd's arrays, not the bodies.
    /// </summary>
    private void Group()
    {
        var count = _perLandblock;
        var landblockOf = _landblockOf.AsSpan(0, _bodies.Count);
        int buckets = 0;
        foreach (ushort lb in landblockOf)
            if (count[lb]++ == 0) _buckets[buckets++] = new Bucket(lb, 0);
        var sorted = _buckets.AsSpan(0, buckets);
        for (int b = 0; b < buckets; b++) sorted[b].Count = count[sorted[b].Landblock];
        sorted.Sort(static (x, y) => x.Phase != y.Phase ? x.Phase - y.Phase : x.Landblock - y.Landblock);
        int start = 0;
        for (int b = 0; b < buckets; b++)
        {
            sorted[b].Start = start;
            count[sorted[b].Landblock] = start; // now the bucket's next free slot
            start += sorted[b].Count;
        }
        for (int i = 0; i < landblockOf.Length; i++) _order[count[landblockOf[i]]++] = i;
        for (int b = 0; b < buckets; b++) count[sorted[b].Landblock] = 0;

        int phase = 0;
        _phaseStart[0] = 0;
        for (int b = 0; b < buckets; b++)
        {
            while (sorted[b].Phase > phase) _phaseStart[++phase] = b;
            _largestFirst[b] = b;
        }
        while (phase < 4) _phaseStart[++phase] = buckets;
        for (int p = 0; p < 4; p++)
            _largestFirst.AsSpan(_phaseStart[p], _phaseStart[p + 1] - _phaseStart[p]).Sort(_bySize);
    }

    private void Work(int worker)
    {
        long allocatedBefore = GC.GetAllocatedBytesForCurrentThread();
        try
        {
            while (true)
            {
                int k = Interlocked.Increment(ref _next) - 1;
                if (k >= _end) return;
                switch (_part)
                {
                    case Part.Prepare:
                        Prepare(k * RangeLength, Math.Min(_bodies.Count, (k + 1) * RangeLength));
                        break;
                    case Part.Step:
                        Step(_transitions[worker], _buckets[_largestFirst[k]]);
                        break;
                    default:
                        var bucket = _buckets[_largestFirst[k]];
                        for (int j = bucket.Start; j < bucket.Start + bucket.Count; j++)
                        {
                            PrefetchNext(bucket, j);
                            _bodies[_order[j]].ApplyPendingShadows(_shadowEpoch | (uint)j); // j: body order within the bucket
                        }
                        break;
                }
            }
        }
        catch (Exception ex)
        {
            Interlocked.CompareExchange(ref _failure, ex, null);
            Interlocked.Exchange(ref _next, int.MaxValue / 2); // the others stop taking work
        }
        finally
        {
            // Read by the caller's thread once every worker has reported the part done (the gate orders the write).
            _allocatedOnWorker[worker] += GC.GetAllocatedBytesForCurrentThread() - allocatedBefore;
        }
    }

    /// <summary>Bodies [first, end): their walks chosen, their landblock (and so their phase) read.</summary>
    private void Prepare(int first, int end)
    {
        _chooseWalks?.Invoke(first, end);
        for (int i = first; i < end; i++)
        {
            var body = _bodies[i];
            ushort lb = body.Position.Cell.Landblock;
            _landblockOf[i] = lb;
            body.Crowd = new CrowdSlot(_tickStamp + Bucket.PhaseOf(lb), lb);
        }
    }

    private void Step(Transition t, Bucket bucket)
    {
        var walk = _walk.Span;
        for (int j = bucket.Start; j < bucket.Start + bucket.Count; j++)
        {
            int i = _order[j];
            var body = _bodies[i];
            PrefetchNext(bucket, j);
            var worker = t.Crowd!;
            worker.Begin(new CrowdSlot(_phaseStamp, body.Crowd.Bucket));
            body.TickWith(t, _seconds, walk[i]);
            if (worker.TakeConflict())
                throw new InvalidOperationException($"body {i} in landblock 0x{body.Crowd.Bucket:X4} met a body moving at the same time from another landblock");
        }
    }

    /// <summary>
    /// Asks the processor to start fetching the next body's fields while this one is worked on. Ten thousand bodies
    /// fit in no cache, and every pass over them (step, shadows) began each body by waiting on memory; the bodies are
    /// taken in landblock order, which is not their order in memory, so the hardware cannot guess the next one.
    /// A prefetch is only a hint: if the object moves meanwhile nothing is wrong, only not sped up. The address is the
    /// body's first field (<see cref="RawData"/> stands for it, as the runtime's own <c>GetRawData</c> does); the
    /// first <see cref="BodyCacheLines"/> lines hold the fields a tick reads. x86 only; elsewhere a no-op.
    /// </summary>
    /// <param name="j">The place in <see cref="_order"/> of the body being worked on; the next one of its bucket is fetched.</param>
    private void PrefetchNext(in Bucket bucket, int j)
    {
        if (j + 1 < bucket.Start + bucket.Count) Prefetch(_bodies[_order[j + 1]]);
    }

    private static unsafe void Prefetch(PhysicsBody body)
    {
        if (!Sse.IsSupported) return;
        byte* p = (byte*)Unsafe.AsPointer(ref Unsafe.As<RawData>(body).First);
        for (int line = 0; line < BodyCacheLines; line++) Sse.Prefetch0(p + line * 64);
    }

    private const int BodyCacheLines = 6;

    private sealed class RawData
    {
        public byte First = 0; // stands for the first field of any object: never read
    }

    private void WorkerLoop(int worker)
    {
        int seen = 0;
        while (true)
        {
            seen = _gate!.WaitForPhase(seen);
            if (_stopping) return;
            Work(worker);
            _gate.Done();
        }
    }

    /// <summary>Stops the worker threads.</summary>
    public void Dispose()
    {
        if (_stopping) return;
        _stopping = true;
        if (_gate != null)
        {
            _gate.Open();
            foreach (var th in _threads) th.Join();
        }
    }

    /// <summary>The parts of a tick the workers share.</summary>
    private enum Part
    {
        /// <summary>Work item k: bodies [k·<see cref="RangeLength"/>, (k + 1)·<see cref="RangeLength"/>), prepared.</summary>
        Prepare,

        /// <summary>Work item k: bucket <see cref="_largestFirst"/>[k]'s bodies, stepped.</summary>
        Step,

        /// <summary>Work item k: bucket <see cref="_largestFirst"/>[k]'s bodies, their shadows re-registered.</summary>
        Apply,
    }

    /// <summary>The bodies of one landblock this tick: <see cref="_order"/>[Start, Start + Count).</summary>
    private struct Bucket(ushort landblock, int start)
    {
        public readonly ushort Landblock = landblock;
        public int Start = start;
        public int Count;

        /// <summary>Its colour on the 2×2 checkerboard of landblock ids: neighbours never share one.</summary>
        public readonly int Phase => PhaseOf(Landblock);

        public static int PhaseOf(ushort landblock) => ((landblock >> 8) & 1) * 2 + (landblock & 1);
    }
}
