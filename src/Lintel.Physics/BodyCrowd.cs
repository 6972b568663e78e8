using System.Numerics;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// Many bodies sharing one <see cref="ObjectShadows"/> registry, stepped together on several threads, landblock by
/// landblock. Each tick runs in four phases, one per colour of a 2×2 checkerboard of landblock ids, so no two
/// landblocks stepped at once are neighbours; within a landblock, bodies step one after another in the order they
/// were added, each worker with its own transition. A body reaches at most one land cell beyond its landblock, so
/// bodies of landblocks stepped together never meet — and the crowd checks it: a body that meets another one that
/// is moving in the same phase from another landblock fails the tick (<see cref="InvalidOperationException"/>)
/// rather than give an answer that depends on timing. Shadows are re-registered between phases, landblock by
/// landblock in id order, each landblock's bodies in the order they were added.
/// The result of a tick does not depend on the number of workers: one worker gives exactly what two give.
/// </summary>
public sealed class BodyCrowd : IDisposable
{
    private readonly CellGraph _graph;
    private readonly List<PhysicsBody> _bodies = [];
    private readonly Transition[] _transitions;
    private readonly Thread[] _threads;
    private readonly PhaseGate? _gate;
    // Grouping, rebuilt every tick without allocating (a counting sort of the bodies by landblock):
    private readonly int[] _perLandblock = new int[ushort.MaxValue + 1]; // bodies counted into each landblock, then its bucket's next slot
    private int[] _order = []; // body indices, bucket after bucket, each bucket in body order
    private Bucket[] _buckets = []; // by phase, then landblock id
    private int[] _largestFirst = []; // bucket indices, by phase, then size (largest first), then landblock id
    private readonly int[] _phaseStart = new int[5]; // phase p's buckets are [_phaseStart[p], _phaseStart[p + 1])
    private int _first, _end; // the buckets of the phase being stepped, in _largestFirst
    private readonly Comparison<int> _bySize;
    private ReadOnlyMemory<Vector3> _walk;
    private double _seconds;
    private int _next;
    private int _tickStamp, _phaseStamp; // the crowd check's marks: a body steps in phase _tickStamp + its colour
    private volatile bool _stopping;
    private Exception? _failure;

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
        for (int i = 0; i < Workers; i++) _transitions[i] = new Transition(graph) { CrowdCheck = true };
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

    /// <summary>The registry the crowd's bodies collide through.</summary>
    public ObjectShadows Shadows { get; } = new();

    /// <summary>The bodies, in the order they were added (the order they step in within a landblock).</summary>
    public IReadOnlyList<PhysicsBody> Bodies => _bodies;

    /// <summary>Adds a body and places it (retail placement: the nearest clear spot within 4 m).</summary>
    /// <exception cref="PlacementException">No cell holds the point, or every spot near it is blocked.</exception>
    public PhysicsBody Add(BodyShape shape, Position at)
    {
        var body = new PhysicsBody(_graph, shape, Shadows);
        body.Place(at);
        body.ShadowsDeferred = true;
        _bodies.Add(body);
        if (_order.Length < _bodies.Count)
        {
            int room = Math.Max(16, 2 * _order.Length);
            _order = new int[room];
            _buckets = new Bucket[Math.Min(room, _perLandblock.Length)];
            _largestFirst = new int[_buckets.Length];
        }
        return body;
    }

    /// <summary>
    /// Steps every body by <paramref name="seconds"/>, body <c>i</c> walking with <paramref name="walkVelocities"/>[i]
    /// (as <see cref="PhysicsBody.Tick"/>). Allocates nothing once warm.
    /// </summary>
    /// <exception cref="ArgumentException">There is not one walk velocity per body.</exception>
    /// <exception cref="InvalidOperationException">Bodies of two landblocks stepped at once met (see the class remarks).</exception>
    public void Tick(double seconds, ReadOnlyMemory<Vector3> walkVelocities)
    {
        if (walkVelocities.Length != _bodies.Count)
            throw new ArgumentException($"{walkVelocities.Length} walk velocities for {_bodies.Count} bodies", nameof(walkVelocities));
        ObjectDisposedException.ThrowIf(_stopping, this);
        _walk = walkVelocities;
        _seconds = seconds;
        _gate?.WakeSleepers(); // helpers that blocked since the last tick start spinning while this thread groups
        Shadows.EnsureCapacity(4 * _bodies.Count); // a body in the open is in at most four cells: moving then never grows the registry
        Group();
        for (int phase = 0; phase < 4; phase++)
        {
            _first = _phaseStart[phase];
            _end = _phaseStart[phase + 1];
            if (_first == _end) continue;
            _phaseStamp = _tickStamp + phase;
            var order = _order.AsSpan(_buckets[_first].Start, _buckets[_end - 1].Start + _buckets[_end - 1].Count - _buckets[_first].Start);
            _next = _first;
            _gate?.Open();
            Work(0);
            _gate?.WaitForHelpers();
            if (_failure is { } failure)
            {
                _failure = null;
                throw failure is InvalidOperationException ? new InvalidOperationException(failure.Message, failure) : new AggregateException(failure);
            }
            // Between phases, on this thread, landblock by landblock in id order and each in body order: the
            // registry's lists come out the same however the work was shared.
            foreach (int i in order) _bodies[i].ApplyPendingShadows();
        }
    }

    /// <summary>
    /// Buckets the bodies by landblock (where each stands at the start of the tick) and the buckets by colour: a
    /// counting sort into <see cref="_order"/>, the buckets of each phase in landblock id order, and the order they
    /// are handed out in (largest first, so no worker is left with a big one at the end of a phase).
    /// </summary>
    private void Group()
    {
        var count = _perLandblock;
        int buckets = 0;
        _tickStamp += 4;
        for (int i = 0; i < _bodies.Count; i++)
        {
            var body = _bodies[i];
            ushort lb = body.Position.Cell.Landblock;
            body.CrowdBucket = lb;
            body.CrowdPhase = _tickStamp + Bucket.PhaseOf(lb);
            if (count[lb]++ == 0) _buckets[buckets++] = new Bucket(lb, 0);
        }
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
        for (int i = 0; i < _bodies.Count; i++) _order[count[_bodies[i].CrowdBucket]++] = i;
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
        var t = _transitions[worker];
        var walk = _walk.Span;
        try
        {
            while (true)
            {
                int k = Interlocked.Increment(ref _next) - 1;
                if (k >= _end) return;
                var bucket = _buckets[_largestFirst[k]];
                for (int j = bucket.Start; j < bucket.Start + bucket.Count; j++)
                {
                    int i = _order[j];
                    var body = _bodies[i];
                    t.CrowdPhase = _phaseStamp;
                    t.CrowdBucket = body.CrowdBucket;
                    body.TickWith(t, _seconds, walk[i]);
                    if (t.CrowdConflict)
                    {
                        t.CrowdConflict = false;
                        throw new InvalidOperationException($"body {i} in landblock 0x{body.CrowdBucket:X4} met a body moving at the same time from another landblock");
                    }
                }
            }
        }
        catch (Exception ex)
        {
            Interlocked.CompareExchange(ref _failure, ex, null);
            Interlocked.Exchange(ref _next, int.MaxValue / 2); // the others stop taking work
        }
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
