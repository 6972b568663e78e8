using System.Numerics;
using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.World;

namespace Lintel.Cluster;

/// <summary>
/// A region of landblocks on some silo: its own bodies in a <see cref="BodyCrowd"/> (one worker: a silo runs many
/// regions at once), stepped phase by phase as the coordinator calls, and mirrors of the neighbours' bodies within
/// reach in the same shadow registry, restored from the snapshots the neighbours send after each phase. Every list
/// of the registry is in shadow order (<see cref="BodySnapshot.ShadowOrder"/>), so a mirror restored at any time
/// takes the place in each list that the body holds in one process: a sweep meets the same bodies in the same order.
/// </summary>
[Orleans.Placement.ActivationCountBasedPlacement] // spread the regions over the silos (the fewest activations of two silos drawn)
internal sealed class RegionGrain : Grain, IRegionGrain
{
    /// <summary>The tick the crowd is stepped by: <see cref="CrowdRun"/>'s 1/30 s, a float widened.</summary>
    private const double TickSeconds = 1 / 30f;

    private readonly IPersistentState<RegionCheckpoint> _saved;
    private readonly ClusterWorld _world;
    private readonly int _self;
    private ClusterScenario? _scenario;
    private RegionMap _map = new(1);
    private HashSet<int> _worldRegions = [];
    private CellGraph? _graph;
    private ClusterScenario? _graphScenario;
    private BodyCrowd? _crowd;
    private CrowdWander? _wander;
    private readonly List<Owned> _own = []; // slot for slot with the crowd's bodies: ascending id
    private readonly Dictionary<int, PhysicsBody> _mirrors = [];
    private readonly List<(long Key, byte[] Bytes)> _inMirrors = [];
    private readonly List<(int From, byte[] Bytes)> _inHandOffs = [];
    private readonly Action<int, int> _chooseWalks;
    private Vector3[] _walks = [];
    private long[] _orderBefore = [];
    private int _generation = -1; // -1: nothing loaded in this activation
    private long _tick;
    private int _nextPhase;

    public RegionGrain([PersistentState("region", ClusterHosting.StorageName)] IPersistentState<RegionCheckpoint> saved, ClusterWorld world)
    {
        _saved = saved;
        _world = world;
        _self = ParseRegion(this.GetPrimaryKeyString());
        _chooseWalks = ChooseWalks;
    }

    /// <summary>A region grain's key: the run's name and the region's number in hex, "name/RRRR".</summary>
    internal static string Key(string run, int region) => $"{run}/{RegionMap.Name(region)}";

    private static int ParseRegion(string key) => Convert.ToInt32(key[(key.LastIndexOf('/') + 1)..], 16);

    private string Name => $"region {RegionMap.Name(_self)}";

    public async Task Load(ClusterScenario scenario, int generation, byte[] bodies)
    {
        Build(scenario, generation, 0, BodyCodec.DecodeOwned(bodies));
        _saved.State.PreviousTick = -1;
        _saved.State.PreviousBodies = [];
        _saved.State.Tick = 0;
        _saved.State.Bodies = bodies;
        await _saved.WriteStateAsync();
    }

    public async Task<RegionReport> Restore(ClusterScenario scenario, int generation, long tick)
    {
        _generation = -1; // whatever happens below, nothing of the old attempt is stepped again
        await _saved.ReadStateAsync();
        var saved = _saved.State;
        byte[] bytes = saved.Tick == tick ? saved.Bodies : saved.PreviousTick == tick ? saved.PreviousBodies
            : throw new InvalidOperationException($"{Name} has no checkpoint of tick {tick} (it holds ticks {saved.Tick} and {saved.PreviousTick})");
        Build(scenario, generation, tick, BodyCodec.DecodeOwned(bytes));
        return new RegionReport { Bodies = _own.Count };
    }

    private void Build(ClusterScenario scenario, int generation, long tick, List<OwnedBody> bodies)
    {
        scenario.Validate();
        _scenario = scenario;
        _map = new RegionMap(scenario.RegionSide);
        _worldRegions = [.. _map.RegionsOf(ClusterWorld.Origin, ClusterWorld.Origin, CrowdRun.ColumnsFor(scenario.Landblocks))];
        if (_graph == null || _graphScenario is not { } built || built.Landblocks != scenario.Landblocks)
        {
            _graph = _world.NewGraph(scenario);
            _graphScenario = scenario;
        }
        _crowd?.Dispose();
        _crowd = new BodyCrowd(_graph, workers: 1) { Ticks = tick };
        _wander = new CrowdWander(CrowdRun.ColumnsFor(scenario.Landblocks), scenario.Seed);
        _own.Clear();
        _mirrors.Clear(); // they were in the old crowd's registry
        _inMirrors.Clear();
        _inHandOffs.Clear();
        foreach (var b in bodies)
        {
            if (_own.Count > 0 && _own[^1].Id >= b.Id) throw new InvalidDataException($"{Name}: bodies out of order ({_own[^1].Id} before {b.Id})");
            _crowd.Insert(_own.Count, _world.Shape, b.Snapshot);
            _own.Add(new Owned(b.Id, b.Heading, [.. b.MirroredBy]));
        }
        _tick = tick;
        _nextPhase = 0;
        _generation = generation;
    }

    public async Task<RegionReport> SyncMirrors(int generation)
    {
        CheckGeneration(generation);
        var outgoing = new Dictionary<int, List<MirroredBody>>();
        var crowd = _crowd!;
        var interested = new List<int>();
        for (int i = 0; i < _own.Count; i++)
        {
            var snapshot = crowd.Bodies[i].Capture();
            Interested(snapshot.ShadowCells, interested);
            _own[i].MirroredBy.Clear();
            _own[i].MirroredBy.AddRange(interested);
            foreach (int region in interested) Batch(outgoing, region).Add(new MirroredBody(_own[i].Id, snapshot));
        }
        return await SendMirrors(outgoing, _tick, -1);
    }

    public async Task<RegionReport> StepPhase(int generation, long tick, int phase)
    {
        CheckGeneration(generation);
        if (tick != _tick || phase != _nextPhase || phase > 3)
            throw new InvalidOperationException($"{Name} was asked for phase {phase} of tick {tick} but is at {(_nextPhase > 3 ? "the end" : $"phase {_nextPhase}")} of tick {_tick}");
        var crowd = _crowd!;
        int[]? ids = null;
        if (phase == 0)
        {
            ApplyMirrors(MessageKey(tick, -1));
            ApplyHandOffs();
            if (_scenario!.ReportIds) ids = _own.Select(o => o.Id).ToArray();
            if (_walks.Length < _own.Count)
            {
                _walks = new Vector3[Math.Max(16, 2 * _own.Count)];
                _orderBefore = new long[_walks.Length];
            }
            crowd.BeginTick(TickSeconds, _walks.AsMemory(0, _own.Count), _chooseWalks);
        }
        else ApplyMirrors(MessageKey(tick, phase - 1));

        var bodies = crowd.Bodies;
        for (int i = 0; i < bodies.Count; i++) _orderBefore[i] = bodies[i].ShadowOrder;
        crowd.StepPhase(phase);
        _nextPhase = phase + 1;

        // The bodies that moved (a commit re-registers a body, changing its shadow order) go to every neighbour that
        // sees them now or saw them before (the last message tells it to let go).
        var outgoing = new Dictionary<int, List<MirroredBody>>();
        var interested = new List<int>();
        for (int i = 0; i < bodies.Count; i++)
        {
            if (bodies[i].ShadowOrder == _orderBefore[i]) continue;
            var snapshot = bodies[i].Capture();
            foreach (var cell in snapshot.ShadowCells)
                if (!_map.Interested(_self, cell))
                    throw new InvalidOperationException($"{Name}: body {_own[i].Id} reached cell {cell}, beyond the cells this region sees (tick {tick}, phase {phase})");
            Interested(snapshot.ShadowCells, interested);
            var mirroredBy = _own[i].MirroredBy;
            foreach (int region in mirroredBy)
                if (!interested.Contains(region)) Batch(outgoing, region).Add(new MirroredBody(_own[i].Id, snapshot));
            foreach (int region in interested) Batch(outgoing, region).Add(new MirroredBody(_own[i].Id, snapshot));
            mirroredBy.Clear();
            mirroredBy.AddRange(interested);
        }
        var report = await SendMirrors(outgoing, tick, phase);
        return report with { Ids = ids, Bodies = _own.Count, Mirrors = _mirrors.Count, Silo = RuntimeIdentity };
    }

    public async Task<RegionReport> EndTick(int generation, long tick)
    {
        CheckGeneration(generation);
        if (tick != _tick || _nextPhase != 4) throw new InvalidOperationException($"{Name} was asked to end tick {tick} but is at phase {_nextPhase} of tick {_tick}");
        var crowd = _crowd!;
        var outgoing = new Dictionary<int, List<OwnedBody>>();
        int handOffs = 0;
        for (int i = _own.Count - 1; i >= 0; i--)
        {
            var body = crowd.Bodies[i];
            int owner = _map.RegionOf(body.CellId);
            if (owner == _self) continue;
            if (!_worldRegions.Contains(owner)) throw new InvalidOperationException($"{Name}: body {_own[i].Id} left the world, into cell {body.CellId}");
            var snapshot = body.Capture();
            var own = _own[i];
            crowd.RemoveAt(i);
            _own.RemoveAt(i);
            if (_map.Interested(_self, snapshot.ShadowCells)) AddMirror(own.Id, snapshot); // still within this region's reach
            Batch(outgoing, owner).Add(new OwnedBody(own.Id, own.Heading, [.. own.MirroredBy], snapshot));
            handOffs++;
        }
        long bytes = 0;
        var sends = new List<Task>();
        foreach (var (region, list) in outgoing)
        {
            list.Reverse(); // ascending id
            var payload = BodyCodec.EncodeOwned(list);
            bytes += payload.Length;
            sends.Add(Region(region).ReceiveHandOffs(_generation, tick, _self, payload));
        }
        await Task.WhenAll(sends);
        _tick = tick + 1;
        _nextPhase = 0;
        return new RegionReport { BytesSent = bytes, BodiesSent = handOffs, HandOffs = handOffs, Bodies = _own.Count, Mirrors = _mirrors.Count };
    }

    public async Task Checkpoint(int generation, long tick)
    {
        CheckGeneration(generation);
        if (tick != _tick || _nextPhase != 0) throw new InvalidOperationException($"{Name} was asked for the checkpoint of tick {tick} but is at phase {_nextPhase} of tick {_tick}");
        ApplyHandOffs(); // all delivered: the coordinator checkpoints once every region has ended the tick
        var crowd = _crowd!;
        var bodies = new List<OwnedBody>(_own.Count);
        for (int i = 0; i < _own.Count; i++) bodies.Add(new OwnedBody(_own[i].Id, _own[i].Heading, [.. _own[i].MirroredBy], crowd.Bodies[i].Capture()));
        var saved = _saved.State;
        if (saved.Tick != tick)
        {
            saved.PreviousTick = saved.Tick;
            saved.PreviousBodies = saved.Bodies;
        }
        saved.Tick = tick;
        saved.Bodies = BodyCodec.EncodeOwned(bodies);
        await _saved.WriteStateAsync();
    }

    public Task<byte[]> Collect(int generation)
    {
        CheckGeneration(generation);
        if (_nextPhase != 0) throw new InvalidOperationException($"{Name} is in the middle of tick {_tick}");
        ApplyHandOffs();
        using var stream = new MemoryStream();
        using var w = new BinaryWriter(stream);
        w.Write(_own.Count);
        var bodies = _crowd!.Bodies;
        for (int i = 0; i < _own.Count; i++)
        {
            var p = bodies[i].Position;
            w.Write(_own[i].Id);
            w.Write(p.Cell.Value);
            w.Write(p.Origin.X);
            w.Write(p.Origin.Y);
            w.Write(p.Origin.Z);
        }
        w.Flush();
        return Task.FromResult(stream.ToArray());
    }

    public Task ReceiveMirrors(int generation, long tick, int phase, byte[] bodies)
    {
        if (generation == _generation) _inMirrors.Add((MessageKey(tick, phase), bodies)); // else: a message of an attempt given up
        return Task.CompletedTask;
    }

    public Task ReceiveHandOffs(int generation, long tick, int from, byte[] bodies)
    {
        if (generation == _generation) _inHandOffs.Add((from, bodies));
        else if (generation > _generation)
            throw new InvalidOperationException($"{Name} is not loaded for attempt {generation} and cannot take bodies handed over by region {RegionMap.Name(from)}");
        return Task.CompletedTask;
    }

    /// <summary>Orders the messages of a tick: a phase's moves after the last phase's, a load's or restore's (phase −1) first.</summary>
    private static long MessageKey(long tick, int phase) => tick * 5 + phase + 1;

    /// <summary>Brings in the neighbours' moves sent up to <paramref name="upTo"/>, oldest first.</summary>
    private void ApplyMirrors(long upTo)
    {
        if (_inMirrors.Count == 0) return;
        var due = _inMirrors.Where(m => m.Key <= upTo).OrderBy(m => m.Key).ToList(); // stable: a phase's messages in any order
        _inMirrors.RemoveAll(m => m.Key <= upTo);
        foreach (var (_, bytes) in due)
            foreach (var m in BodyCodec.DecodeMirrored(bytes))
            {
                if (FindOwn(m.Id) >= 0) continue; // handed over to this region meanwhile: its own state came with it
                if (_map.Interested(_self, m.Snapshot.ShadowCells)) AddMirror(m.Id, m.Snapshot);
                else if (_mirrors.Remove(m.Id, out var gone)) gone.RemoveShadows();
            }
    }

    private void AddMirror(int id, BodySnapshot snapshot)
    {
        if (!_mirrors.TryGetValue(id, out var mirror))
        {
            mirror = new PhysicsBody(_graph!, _world.Shape, _crowd!.Shadows);
            _mirrors.Add(id, mirror);
        }
        mirror.Restore(snapshot);
    }

    /// <summary>Takes in the bodies handed over at the end of the last tick, each at its place in body order.</summary>
    private void ApplyHandOffs()
    {
        if (_inHandOffs.Count == 0) return;
        var arrivals = _inHandOffs.SelectMany(h => BodyCodec.DecodeOwned(h.Bytes).Select(b => (h.From, Body: b))).OrderBy(a => a.Body.Id).ToList();
        _inHandOffs.Clear();
        foreach (var (from, body) in arrivals)
        {
            int at = FindOwn(body.Id);
            if (at >= 0) throw new InvalidOperationException($"{Name}: body {body.Id} handed over by region {RegionMap.Name(from)} is already here");
            at = ~at;
            if (_mirrors.Remove(body.Id, out var mirror)) mirror.RemoveShadows();
            _crowd!.Insert(at, _world.Shape, body.Snapshot);
            var mirroredBy = new List<int>(body.MirroredBy);
            mirroredBy.Remove(_self);
            if (_map.Interested(from, body.Snapshot.ShadowCells) && !mirroredBy.Contains(from)) mirroredBy.Add(from); // the region it left kept a mirror
            _own.Insert(at, new Owned(body.Id, body.Heading, mirroredBy));
        }
    }

    /// <summary>The index of body <paramref name="id"/> among the region's own, or the complement of where it would go.</summary>
    private int FindOwn(int id)
    {
        int lo = 0, hi = _own.Count - 1;
        while (lo <= hi)
        {
            int mid = (lo + hi) >>> 1;
            int c = _own[mid].Id.CompareTo(id);
            if (c == 0) return mid;
            if (c < 0) lo = mid + 1;
            else hi = mid - 1;
        }
        return ~lo;
    }

    /// <summary>The regions other than this one that must see a body shadowed into <paramref name="cells"/>.</summary>
    private void Interested(IReadOnlyList<CellId> cells, List<int> into)
    {
        into.Clear();
        _map.AddInterested(cells, into);
        into.Remove(_self);
        into.RemoveAll(r => !_worldRegions.Contains(r));
    }

    private async Task<RegionReport> SendMirrors(Dictionary<int, List<MirroredBody>> outgoing, long tick, int phase)
    {
        long bytes = 0;
        int sent = 0;
        var sends = new List<Task>(outgoing.Count);
        foreach (var (region, list) in outgoing)
        {
            var payload = BodyCodec.EncodeMirrored(list);
            bytes += payload.Length;
            sent += list.Count;
            sends.Add(Region(region).ReceiveMirrors(_generation, tick, phase, payload));
        }
        await Task.WhenAll(sends);
        return new RegionReport { BytesSent = bytes, BodiesSent = sent, Bodies = _own.Count, Mirrors = _mirrors.Count };
    }

    private static List<T> Batch<T>(Dictionary<int, List<T>> batches, int region)
    {
        if (!batches.TryGetValue(region, out var list)) batches[region] = list = [];
        return list;
    }

    private IRegionGrain Region(int region) => GrainFactory.GetGrain<IRegionGrain>(Key(_scenario!.Name, region));

    private void ChooseWalks(int first, int end)
    {
        var bodies = _crowd!.Bodies;
        int tick = (int)_tick;
        for (int i = first; i < end; i++) _walks[i] = _wander!.Choose(bodies[i], _own[i].Id, tick, ref _own[i].Heading);
    }

    private void CheckGeneration(int generation)
    {
        if (_generation < 0) throw new InvalidOperationException($"{Name} has no bodies loaded in this activation (it was restarted): restore it from its checkpoint");
        if (generation != _generation) throw new InvalidOperationException($"{Name} is loaded for attempt {_generation}, not {generation}");
    }

    public override Task OnDeactivateAsync(DeactivationReason reason, CancellationToken cancellationToken)
    {
        _crowd?.Dispose();
        return base.OnDeactivateAsync(reason, cancellationToken);
    }

    /// <summary>A body the region owns: its id, its walk's heading, and the neighbours that hold a mirror of it.</summary>
    private sealed class Owned(int id, float heading, List<int> mirroredBy)
    {
        public readonly int Id = id;
        public float Heading = heading;
        public readonly List<int> MirroredBy = mirroredBy;
    }
}
