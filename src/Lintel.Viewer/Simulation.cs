using System.Collections.Concurrent;
using System.Diagnostics;
using System.Numerics;
using System.Text.Json;
using Lintel.Physics;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Viewer;

/// <summary>
/// The one simulation loop of a server: every session's body lives in one <see cref="ObjectShadows"/> registry,
/// which is not thread-safe, so everything that touches bodies — joining, leaving, input, teleports, the ticks and
/// the PView of every frame — runs on this loop's thread, in order. Sockets only post commands to it and take the
/// frames it encodes. Each tick steps every body by 1/30 s (retail's minimum quantum) and then builds and encodes
/// one frame per session.
/// </summary>
internal sealed class Simulation : IBodyDirectory, IDisposable
{
    public const double TickSeconds = 1.0 / 30;

    private readonly ViewerWorld _world;
    private readonly ObjectShadows _shadows = new();
    private readonly List<ViewerSession> _sessions = [];
    private readonly Dictionary<object, ViewerSession> _byBody = new(ReferenceEqualityComparer.Instance);
    private readonly ConcurrentQueue<Action> _commands = new();
    private readonly LatencyRecorder _tickTimes = new(8192), _frameTimes = new(65536);
    private readonly CancellationTokenSource _stop = new();
    private Thread? _thread;
    private ushort _nextId = 1;
    private uint _tick;

    public Simulation(ViewerWorld world) => _world = world;

    public ObjectShadows Shadows => _shadows;

    public int SessionCount => Volatile.Read(ref _sessionCount);

    private int _sessionCount;

    /// <summary>Errors answered to clients (malformed or refused messages), over all sessions.</summary>
    public long ClientErrors => Interlocked.Read(ref _clientErrors);

    private long _clientErrors;

    /// <summary>Exceptions a tick caught for one session (the session is dropped; the loop goes on).</summary>
    public long SessionFaults => Interlocked.Read(ref _sessionFaults);

    private long _sessionFaults;

    public uint Ticks => Volatile.Read(ref _tick);

    public void Start()
    {
        _thread = new Thread(Run) { IsBackground = true, Name = "lintel-simulation" };
        _thread.Start();
    }

    /// <summary>Runs <paramref name="action"/> on the loop's thread and waits for it.</summary>
    public Task<T> Invoke<T>(Func<T> action)
    {
        var done = new TaskCompletionSource<T>(TaskCreationOptions.RunContinuationsAsynchronously);
        _commands.Enqueue(() =>
        {
            try
            {
                done.SetResult(action());
            }
            catch (Exception e)
            {
                done.SetException(e);
            }
        });
        if (_thread == null) RunCommands();
        return done.Task;
    }

    /// <summary>A new session with its body placed at <paramref name="place"/> (else the manifest's places in turn, so crowds spread out).</summary>
    public Task<ViewerSession> Join(string? place) => Invoke(() =>
    {
        var body = new PhysicsBody(_world.Graph, _world.BodyShape, _shadows);
        ushort id = _nextId++;
        if (_nextId == 0) _nextId = 1;
        float eye = _world.BodyShape.Height > 0.5f ? _world.BodyShape.Height * 0.9f : 1.6f;
        var session = new ViewerSession(id, body, new PView(_world.Graph, _shadows), new ViewerCamera(_world.Graph, _shadows), eye);
        PlaceAtStart(session, place);
        body.CellChanged += (_, e) =>
        {
            // A teleport says where it went in its own message; a crossing says it in this one.
            if (!session.Teleporting) session.Post(JsonSerializer.Serialize(new { type = "cell", from = e.OldCell.ToString(), to = e.NewCell.ToString(), tick = _tick }));
        };
        _sessions.Add(session);
        _byBody[body] = session;
        Interlocked.Increment(ref _sessionCount);
        return session;
    });

    public void Leave(ViewerSession session) => _commands.Enqueue(() =>
    {
        if (!_sessions.Remove(session)) return;
        _byBody.Remove(session.Body);
        session.Body.RemoveShadows();
        session.Closed = true;
        Interlocked.Decrement(ref _sessionCount);
    });

    /// <summary>Applies a client's message on the loop's thread; a refused one is answered with an error message.</summary>
    public void Post(ViewerSession session, ClientMessage message) => _commands.Enqueue(() =>
    {
        if (session.Closed) return;
        try
        {
            switch (message)
            {
                case ClientMessage.Input i:
                    session.ApplyInput(i.State, _tick);
                    break;
                case ClientMessage.Viewport v:
                    session.Aspect = v.Aspect;
                    session.Fov = v.Fov;
                    break;
                case ClientMessage.Teleport t:
                    Teleport(session, t);
                    break;
            }
        }
        catch (Exception e) when (e is ClientMessageException or PlacementException or ArgumentException or WorldDataException)
        {
            Error(session, e.Message);
        }
    });

    public void Error(ViewerSession session, string message)
    {
        Interlocked.Increment(ref _clientErrors);
        session.Post(JsonSerializer.Serialize(new { type = "error", message }));
    }

    private void Teleport(ViewerSession session, ClientMessage.Teleport t)
    {
        session.Teleporting = true;
        try
        {
            Place(session, t);
        }
        finally
        {
            session.Teleporting = false;
        }
        session.Post(JsonSerializer.Serialize(new { type = "teleported", cell = session.Body.CellId.ToString(), tick = _tick }));
    }

    private void Place(ViewerSession session, ClientMessage.Teleport t)
    {
        if (t.Place != null)
        {
            var place = _world.Manifest?.FindPlace(t.Place) ?? throw new ClientMessageException($"no place \"{ClientMessage.Shorten(t.Place)}\" in this world");
            session.Body.Place(place.Position);
        }
        else
        {
            if (_world.Graph.GetVisible(t.Cell) == null && t.Cell.CellPart != CellId.LandBlockPart)
                throw new ClientMessageException($"cell {t.Cell} is not in this world");
            session.Body.Place(new Position(t.Cell, new AFrame(t.Position, Quaternion.Identity)));
        }
    }

    private void PlaceAtStart(ViewerSession session, string? name)
    {
        var places = _world.Manifest?.Places ?? [];
        var requested = name != null ? _world.Manifest?.FindPlace(name) ?? throw new ClientMessageException($"no place \"{ClientMessage.Shorten(name)}\" in this world") : null;
        var order = new List<ManifestPlace>();
        if (requested != null) order.Add(requested);
        for (int k = 0; k < places.Count; k++) order.Add(places[(session.Id + k) % places.Count]);
        foreach (var p in order)
        {
            try
            {
                session.Body.Place(p.Position);
                return;
            }
            catch (PlacementException) when (p != order[^1])
            {
            }
        }
        if (order.Count == 0)
        {
            // A world without a manifest: the middle of the first landblock.
            var lb = _world.Landblocks.Count > 0 ? _world.Landblocks[0] : throw new WorldDataException($"{_world.Directory}: no landblocks");
            var cell = CellId.LandCell((byte)(lb >> 8), (byte)lb, 4, 4);
            var block = _world.Graph.GetLandblock(lb)!;
            session.Body.Place(new Position(cell, new AFrame(new Vector3(100, 100, block.Terrain.HeightAt(100, 100)), Quaternion.Identity)));
        }
    }

    public bool TryGetBody(object? owner, out ushort id, out float yaw)
    {
        if (owner != null && _byBody.TryGetValue(owner, out var s))
        {
            id = s.Id;
            yaw = s.Input.Yaw;
            return true;
        }
        id = 0;
        yaw = 0;
        return false;
    }

    /// <summary>One tick: commands, every body stepped, every session's frame built and handed to its socket.</summary>
    public void Step()
    {
        long start = Stopwatch.GetTimestamp();
        RunCommands();
        _tick++;
        for (int i = _sessions.Count - 1; i >= 0; i--)
        {
            var s = _sessions[i];
            try
            {
                s.Advance(TickSeconds);
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                Fault(s, e);
            }
        }
        foreach (var s in _sessions)
        {
            long f0 = Stopwatch.GetTimestamp();
            try
            {
                var frame = s.BuildFrame(_tick, this, out _);
                _frameTimes.Add(Stopwatch.GetTimestamp() - f0);
                s.Offer(frame);
            }
            catch (Exception e) when (e is not OutOfMemoryException)
            {
                Fault(s, e);
            }
        }
        _tickTimes.Add(Stopwatch.GetTimestamp() - start);
    }

    /// <summary>A session whose body or frame threw is told why and dropped at the next commands; the others go on.</summary>
    private void Fault(ViewerSession s, Exception e)
    {
        Interlocked.Increment(ref _sessionFaults);
        s.Post(JsonSerializer.Serialize(new { type = "error", message = $"server: {e.Message}", fatal = true }));
        Leave(s);
    }

    private void RunCommands()
    {
        while (_commands.TryDequeue(out var c)) c();
    }

    private void Run()
    {
        var clock = Stopwatch.StartNew();
        long tickTicks = (long)(TickSeconds * Stopwatch.Frequency);
        long next = clock.ElapsedTicks;
        while (!_stop.IsCancellationRequested)
        {
            Step();
            next += tickTicks;
            long wait = next - clock.ElapsedTicks;
            if (wait < -tickTicks * 4) next = clock.ElapsedTicks; // fell far behind: do not try to catch up in a burst
            else if (wait > 0) Thread.Sleep(TimeSpan.FromTicks(wait * TimeSpan.TicksPerSecond / Stopwatch.Frequency));
        }
    }

    /// <summary>Forgets the recorded tick and frame times (a load test measures from here on).</summary>
    public void ResetStats() => _commands.Enqueue(() =>
    {
        _tickTimes.Clear();
        _frameTimes.Clear();
    });

    /// <summary>Tick server cost percentiles, in microseconds.</summary>
    public object TickSummary() => _tickTimes.Summary();

    /// <summary>Per-frame (step + PView + encode) server cost percentiles, in microseconds.</summary>
    public object FrameSummary() => _frameTimes.Summary();

    public void Dispose()
    {
        _stop.Cancel();
        _thread?.Join(TimeSpan.FromSeconds(5));
    }
}

/// <summary>A ring of the last N durations (Stopwatch ticks) and their percentiles; written by one thread, read by any.</summary>
internal sealed class LatencyRecorder(int capacity)
{
    private readonly long[] _ring = new long[capacity];
    private long _count;

    public void Add(long ticks)
    {
        _ring[_count % _ring.Length] = ticks;
        Volatile.Write(ref _count, _count + 1);
    }

    public void Clear() => Volatile.Write(ref _count, 0);

    public object Summary()
    {
        long n = Math.Min(Volatile.Read(ref _count), _ring.Length);
        if (n == 0) return new { count = 0L, p50Microseconds = 0.0, p99Microseconds = 0.0, maxMicroseconds = 0.0 };
        var copy = _ring.AsSpan(0, (int)n).ToArray();
        Array.Sort(copy);
        double Us(long t) => Math.Round(t * 1e6 / Stopwatch.Frequency, 1);
        return new { count = Volatile.Read(ref _count), p50Microseconds = Us(copy[n / 2]), p99Microseconds = Us(copy[(int)(n * 99 / 100)]), maxMicroseconds = Us(copy[n - 1]) };
    }
}
