using System.Diagnostics;
using Lintel.Scenarios;
using Lintel.World;

namespace Lintel.Cluster;

/// <summary>How a <see cref="ClusterRun"/> waits and recovers.</summary>
public sealed record ClusterRunOptions
{
    /// <summary>How long every region together may take over one part of a tick before the attempt is given up (a silo that hangs).</summary>
    public TimeSpan PartTimeout { get; init; } = TimeSpan.FromSeconds(30);

    /// <summary>How long a recovery may keep trying (the cluster must first declare a lost silo dead) before the run fails.</summary>
    public TimeSpan RecoveryDeadline { get; init; } = TimeSpan.FromMinutes(3);

    /// <summary>How many rollbacks the run may take in all before it fails.</summary>
    public int MaxRollbacks { get; init; } = 20;
}

/// <summary>One tick of a <see cref="ClusterRun"/>, as the coordinator saw it.</summary>
/// <param name="Tick">The tick stepped (0 for the first), or, after a rollback, the tick the run went back to.</param>
/// <param name="Milliseconds">Wall time of the tick: its four phases and its hand-offs, barrier to barrier.</param>
/// <param name="HandOffs">Bodies handed to another region at the end of the tick.</param>
/// <param name="BytesMoved">Bytes of bodies sent between regions (mirrors and hand-offs).</param>
/// <param name="Mirrors">Mirrored bodies held by all regions (at the last phase).</param>
/// <param name="RolledBack">The tick failed (a silo lost or hung) and the run went back to its last checkpoint.</param>
/// <param name="Failure">What failed, when <paramref name="RolledBack"/>.</param>
public sealed record ClusterTick(long Tick, double Milliseconds, int HandOffs, long BytesMoved, int Mirrors, bool RolledBack, string? Failure);

/// <summary>The run failed for good: it could not recover, or its invariants broke (a body lost or held twice).</summary>
public sealed class ClusterRunException(string message, Exception? inner = null) : Exception(message, inner);

/// <summary>
/// The coordinator of a cluster run: it seeds the bodies as <see cref="CrowdRun"/> does, hands each region its own,
/// and steps the ticks as barriers across every silo — phase 0 of every region, then phase 1, 2, 3, then the
/// hand-offs — so no region starts a part before every region has finished the one before. Every
/// <see cref="ClusterScenario.CheckpointEvery"/> ticks each region saves its bodies to grain storage; when a part
/// fails or does not finish in time (a silo killed, hung or cut off), every region goes back to the last checkpoint
/// — the lost silo's regions reactivated on the others — and the run steps on from there. The simulation is
/// deterministic, so the ticks stepped again give what they gave the first time: a failure costs at most
/// <see cref="ClusterScenario.CheckpointEvery"/> ticks of work and changes no result.
/// Runs on a client (or in a silo); one coordinator per run.
/// </summary>
public sealed class ClusterRun
{
    private readonly IGrainFactory _grains;
    private readonly ClusterWorld _world;
    private readonly ClusterRunOptions _options;
    private readonly IReadOnlyList<int> _regions;
    private int _generation;
    private long _committed; // the last checkpoint every region saved
    private bool _started;

    public ClusterRun(IGrainFactory grains, ClusterWorld world, ClusterScenario scenario, ClusterRunOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(grains);
        ArgumentNullException.ThrowIfNull(world);
        ArgumentNullException.ThrowIfNull(scenario);
        scenario.Validate();
        _grains = grains;
        _world = world;
        Scenario = scenario;
        _options = options ?? new ClusterRunOptions();
        Map = new RegionMap(scenario.RegionSide);
        _regions = Map.RegionsOf(ClusterWorld.Origin, ClusterWorld.Origin, CrowdRun.ColumnsFor(scenario.Landblocks));
    }

    public ClusterScenario Scenario { get; }

    public RegionMap Map { get; }

    /// <summary>The regions of the run's world (every one is stepped, empty or not).</summary>
    public IReadOnlyList<int> Regions => _regions;

    /// <summary>Ticks stepped: the next tick to step.</summary>
    public long Tick { get; private set; }

    /// <summary>Rollbacks taken so far.</summary>
    public int Rollbacks { get; private set; }

    /// <summary>Silos the regions ran on in the last tick.</summary>
    public int Silos { get; private set; }

    /// <summary>The regions each silo ran in the last tick (by the silo's runtime identity).</summary>
    public IReadOnlyDictionary<string, IReadOnlyList<int>> RegionsBySilo { get; private set; } = new Dictionary<string, IReadOnlyList<int>>();

    /// <summary>Ticks stepped again after rollbacks.</summary>
    public long TicksReplayed { get; private set; }

    /// <summary>The ids owned, counted at the start of the last tick (when the scenario reports ids).</summary>
    public int LastIdCount { get; private set; }

    /// <summary>Seeds the bodies, gives every region its own (saved as checkpoint 0) and lets the neighbours see each other.</summary>
    /// <exception cref="InvalidOperationException">Started twice.</exception>
    public async Task StartAsync(CancellationToken cancellationToken = default)
    {
        if (_started) throw new InvalidOperationException("the run has started");
        _started = true;
        var perRegion = _regions.ToDictionary(r => r, _ => new List<OwnedBody>());
        using (var seed = _world.Seed(Scenario))
        {
            var bodies = seed.Crowd.Bodies;
            for (int i = 0; i < bodies.Count; i++)
                perRegion[Map.RegionOf(bodies[i].CellId)].Add(new OwnedBody(i, seed.HeadingOf(i), [], bodies[i].Capture()));
        }
        _generation = 1;
        await Barrier(r => Region(r).Load(Scenario, _generation, BodyCodec.EncodeOwned(perRegion[r])), cancellationToken);
        await Barrier(r => Region(r).SyncMirrors(_generation), cancellationToken);
        Tick = 0;
        _committed = 0;
    }

    /// <summary>
    /// Steps one tick across the cluster (and saves a checkpoint when one is due). If the tick fails, the run goes
    /// back to its last checkpoint instead and says so (<see cref="ClusterTick.RolledBack"/>): call again until
    /// <see cref="Tick"/> reaches the tick wanted.
    /// </summary>
    /// <exception cref="ClusterRunException">The run could not recover, or a body was lost or held twice.</exception>
    public async Task<ClusterTick> StepAsync(CancellationToken cancellationToken = default)
    {
        if (!_started) throw new InvalidOperationException("start the run first (StartAsync)");
        long tick = Tick;
        var clock = Stopwatch.StartNew();
        try
        {
            int handOffs = 0, mirrors = 0;
            long bytes = 0;
            for (int phase = 0; phase < 4; phase++)
            {
                int p = phase;
                var reports = await Barrier(r => Region(r).StepPhase(_generation, tick, p), cancellationToken);
                bytes += reports.Sum(x => x.BytesSent);
                if (phase == 0 && Scenario.ReportIds) CheckIds(tick, reports);
                if (phase == 3)
                {
                    mirrors = reports.Sum(x => x.Mirrors);
                    Silos = reports.Select(x => x.Silo ?? "").Distinct().Count();
                    RegionsBySilo = reports.Zip(_regions).GroupBy(x => x.First.Silo ?? "").ToDictionary(g => g.Key, g => (IReadOnlyList<int>)g.Select(x => x.Second).ToList());
                }
            }
            var ends = await Barrier(r => Region(r).EndTick(_generation, tick), cancellationToken);
            handOffs = ends.Sum(x => x.HandOffs);
            bytes += ends.Sum(x => x.BytesSent);
            double ms = clock.Elapsed.TotalMilliseconds;
            if ((tick + 1) % Scenario.CheckpointEvery == 0)
            {
                await Barrier(r => Region(r).Checkpoint(_generation, tick + 1), cancellationToken);
                _committed = tick + 1;
            }
            Tick = tick + 1;
            if (Tick <= _highest) TicksReplayed++;
            _highest = Math.Max(_highest, Tick);
            return new ClusterTick(tick, ms, handOffs, bytes, mirrors, false, null);
        }
        catch (Exception ex) when (ex is not ClusterRunException && !cancellationToken.IsCancellationRequested)
        {
            await RecoverAsync(ex, cancellationToken);
            return new ClusterTick(Tick, clock.Elapsed.TotalMilliseconds, 0, 0, 0, true, Describe(ex));
        }
    }

    private long _highest;

    /// <summary>Steps until <see cref="Tick"/> is <paramref name="ticks"/>, rolling back and stepping again through failures; every tick's record, rollbacks included.</summary>
    public async Task<IReadOnlyList<ClusterTick>> RunAsync(long ticks, CancellationToken cancellationToken = default)
    {
        var all = new List<ClusterTick>();
        while (Tick < ticks) all.Add(await StepAsync(cancellationToken));
        return all;
    }

    /// <summary>
    /// The checksum of every body's cell and position bits in body order — <see cref="CrowdRun.Checksum"/>'s number
    /// for the same run in one process. Checks on the way that every body is owned by exactly one region.
    /// </summary>
    /// <exception cref="ClusterRunException">A body is missing or held by two regions.</exception>
    public async Task<ulong> ChecksumAsync(CancellationToken cancellationToken = default)
    {
        var parts = await Barrier(r => Region(r).Collect(_generation), cancellationToken);
        var positions = new Position?[Scenario.Bodies];
        foreach (var bytes in parts)
        {
            using var reader = new BinaryReader(new MemoryStream(bytes));
            int n = reader.ReadInt32();
            for (int k = 0; k < n; k++)
            {
                int id = reader.ReadInt32();
                var cell = new CellId(reader.ReadUInt32());
                var origin = new System.Numerics.Vector3(reader.ReadSingle(), reader.ReadSingle(), reader.ReadSingle());
                if ((uint)id >= (uint)positions.Length) throw new ClusterRunException($"a region holds body {id}, which the run never had");
                if (positions[id] != null) throw new ClusterRunException($"body {id} is held by two regions");
                positions[id] = new Position(cell, origin);
            }
        }
        var sum = new CrowdChecksum();
        for (int id = 0; id < positions.Length; id++) sum.Add(positions[id] ?? throw new ClusterRunException($"body {id} is held by no region"));
        return sum.Value;
    }

    private void CheckIds(long tick, IReadOnlyList<RegionReport> reports)
    {
        var seen = new int[Scenario.Bodies];
        int count = 0;
        foreach (var report in reports)
            foreach (int id in report.Ids ?? throw new ClusterRunException($"tick {tick}: a region sent no ids"))
            {
                if ((uint)id >= (uint)seen.Length) throw new ClusterRunException($"tick {tick}: a region owns body {id}, which the run never had");
                if (seen[id]++ > 0) throw new ClusterRunException($"tick {tick}: body {id} is owned by two regions");
                count++;
            }
        if (count != seen.Length)
            throw new ClusterRunException($"tick {tick}: {seen.Length - count} bodies are owned by no region (the first: {Array.IndexOf(seen, 0)})");
        LastIdCount = count;
    }

    /// <summary>Every region back to the last checkpoint: tried until it works or the deadline passes (a lost silo's regions reactivate elsewhere once the cluster has declared it dead).</summary>
    private async Task RecoverAsync(Exception failure, CancellationToken cancellationToken)
    {
        if (++Rollbacks > _options.MaxRollbacks) throw new ClusterRunException($"the run failed {Rollbacks} times; the last: {Describe(failure)}", failure);
        var deadline = Stopwatch.StartNew();
        var delay = TimeSpan.FromMilliseconds(200);
        while (true)
        {
            _generation++;
            try
            {
                await Barrier(r => Region(r).Restore(Scenario, _generation, _committed), cancellationToken);
                await Barrier(r => Region(r).SyncMirrors(_generation), cancellationToken);
                Tick = _committed;
                return;
            }
            catch (Exception ex) when (!cancellationToken.IsCancellationRequested)
            {
                if (deadline.Elapsed > _options.RecoveryDeadline)
                    throw new ClusterRunException($"could not go back to the checkpoint of tick {_committed} within {_options.RecoveryDeadline.TotalSeconds:F0} s: {Describe(ex)} (the failure: {Describe(failure)})", ex);
                await Task.Delay(delay, cancellationToken);
                delay = TimeSpan.FromTicks(Math.Min(delay.Ticks * 2, TimeSpan.FromSeconds(2).Ticks));
            }
        }
    }

    private static string Describe(Exception ex) => ex is AggregateException { InnerException: { } inner } ? Describe(inner) : $"{ex.GetType().Name}: {ex.Message}";

    /// <summary>Calls every region and waits for all of them (at most <see cref="ClusterRunOptions.PartTimeout"/>).</summary>
    private async Task<T[]> Barrier<T>(Func<int, Task<T>> call, CancellationToken cancellationToken) =>
        await Task.WhenAll(_regions.Select(call)).WaitAsync(_options.PartTimeout, cancellationToken);

    private async Task Barrier(Func<int, Task> call, CancellationToken cancellationToken) =>
        await Task.WhenAll(_regions.Select(call)).WaitAsync(_options.PartTimeout, cancellationToken);

    private IRegionGrain Region(int region) => _grains.GetGrain<IRegionGrain>(RegionGrain.Key(Scenario.Name, region));
}
