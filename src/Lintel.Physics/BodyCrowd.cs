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
/// rather than give an answer that depends on timing. Shadows are re-registered between phases, in body order.
/// The result of a tick does not depend on the number of workers: one worker gives exactly what two give.
/// </summary>
public sealed class BodyCrowd : IDisposable
{
    private readonly CellGraph _graph;
    private readonly List<PhysicsBody> _bodies = [];
    private readonly Transition[] _transitions;
    private readonly Thread[] _threads;
    private readonly Barrier? _barrier;
    private readonly Dictionary<ushort, List<int>> _byLandblock = [];
    private readonly List<List<int>>[] _phases = [[], [], [], []];
    private List<List<int>> _current = [];
    private ReadOnlyMemory<Vector3> _walk;
    private double _seconds;
    private int _next;
    private int _phaseStamp;
    private volatile bool _stopping;
    private Exception? _failure;

    /// <param name="graph">The world (its cell graph is safe to share between threads).</param>
    /// <param name="workers">Threads to step bodies on (the caller's is one of them); 0 for one per processor.</param>
    public BodyCrowd(CellGraph graph, int workers = 0)
    {
        ArgumentNullException.ThrowIfNull(graph);
        if (workers < 0) throw new ArgumentOutOfRangeException(nameof(workers), workers, "zero (one per processor) or more");
        _graph = graph;
        Workers = workers == 0 ? Environment.ProcessorCount : workers;
        _transitions = new Transition[Workers];
        for (int i = 0; i < Workers; i++) _transitions[i] = new Transition(graph) { CrowdCheck = true };
        _threads = new Thread[Workers - 1];
        if (Workers > 1)
        {
            _barrier = new Barrier(Workers);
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
        Group();
        for (int phase = 0; phase < 4; phase++)
        {
            _current = _phases[phase];
            if (_current.Count == 0) continue;
            _phaseStamp++;
            for (int b = 0; b < _current.Count; b++)
                foreach (int i in _current[b]) _bodies[i].CrowdPhase = _phaseStamp;
            _next = 0;
            if (_barrier != null)
            {
                _barrier.SignalAndWait(); // start
                Work(0);
                _barrier.SignalAndWait(); // done
            }
            else Work(0);
            if (_failure is { } failure)
            {
                _failure = null;
                throw failure is InvalidOperationException ? new InvalidOperationException(failure.Message, failure) : new AggregateException(failure);
            }
            // Between phases, on this thread, in body order: the registry's lists come out the same however the work was shared.
            for (int b = 0; b < _current.Count; b++)
                foreach (int i in _current[b]) _bodies[i].ApplyPendingShadows();
        }
    }

    /// <summary>Buckets the bodies by landblock (where each stands at the start of the tick) and the buckets by colour.</summary>
    private void Group()
    {
        foreach (var list in _byLandblock.Values) list.Clear();
        foreach (var phase in _phases) phase.Clear();
        for (int i = 0; i < _bodies.Count; i++)
        {
            var body = _bodies[i];
            ushort lb = body.Position.Cell.Landblock;
            body.CrowdBucket = lb;
            if (!_byLandblock.TryGetValue(lb, out var list)) _byLandblock[lb] = list = [];
            list.Add(i);
        }
        foreach (var (lb, list) in _byLandblock)
            if (list.Count > 0) _phases[((lb >> 8) & 1) * 2 + (lb & 1)].Add(list);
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
                if (k >= _current.Count) return;
                var bucket = _current[k];
                for (int j = 0; j < bucket.Count; j++)
                {
                    int i = bucket[j];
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
        while (true)
        {
            _barrier!.SignalAndWait();
            if (_stopping) return;
            Work(worker);
            _barrier.SignalAndWait();
        }
    }

    /// <summary>Stops the worker threads.</summary>
    public void Dispose()
    {
        if (_stopping) return;
        _stopping = true;
        if (_barrier != null)
        {
            _barrier.SignalAndWait();
            foreach (var th in _threads) th.Join();
            _barrier.Dispose();
        }
    }
}
