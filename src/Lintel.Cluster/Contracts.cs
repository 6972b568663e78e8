using Orleans.Concurrency;

namespace Lintel.Cluster;

/// <summary>
/// What a cluster run simulates: <see cref="Lintel.Scenarios.CrowdRun"/>'s crowd (the same bodies, world and walks for the same
/// numbers), cut into regions of <see cref="RegionSide"/>×<see cref="RegionSide"/> landblocks.
/// </summary>
[GenerateSerializer, Immutable, Alias("Lintel.Cluster.ClusterScenario")]
public sealed record ClusterScenario
{
    /// <summary>Bodies walking (1 to 1,000,000).</summary>
    [Id(0)] public int Bodies { get; init; } = 1000;

    /// <summary>Landblocks they are spread over, rounded up to a square (1 to 4,096).</summary>
    [Id(1)] public int Landblocks { get; init; } = 16;

    /// <summary>Seeds the bodies' starts and headings.</summary>
    [Id(2)] public int Seed { get; init; } = 1;

    /// <summary>Landblocks along each side of a region (1 to 255).</summary>
    [Id(3)] public int RegionSide { get; init; } = 2;

    /// <summary>Ticks between checkpoints (a failure rolls the run back to the last one; 1 to 100,000).</summary>
    [Id(4)] public int CheckpointEvery { get; init; } = 30;

    /// <summary>Regions report the ids of the bodies they own every tick, so the coordinator can check that none is lost or held twice.</summary>
    [Id(5)] public bool ReportIds { get; init; }

    /// <summary>A name for the run's grains, so several runs can share a cluster.</summary>
    [Id(6)] public string Name { get; init; } = "run";

    internal void Validate()
    {
        if (Bodies < 1 || Bodies > 1_000_000) throw new ArgumentOutOfRangeException(nameof(Bodies), Bodies, "1 to 1,000,000 bodies");
        if (Landblocks < 1 || Landblocks > 4096) throw new ArgumentOutOfRangeException(nameof(Landblocks), Landblocks, "1 to 4,096 landblocks");
        if (RegionSide < 1 || RegionSide > 255) throw new ArgumentOutOfRangeException(nameof(RegionSide), RegionSide, "1 to 255 landblocks");
        if (CheckpointEvery < 1 || CheckpointEvery > 100_000) throw new ArgumentOutOfRangeException(nameof(CheckpointEvery), CheckpointEvery, "1 to 100,000 ticks");
        if (string.IsNullOrEmpty(Name) || Name.Contains('/')) throw new ArgumentException($"run name '{Name}': give a non-empty name without '/'", nameof(Name));
    }
}

/// <summary>What a region did in one part of a tick.</summary>
[GenerateSerializer, Immutable, Alias("Lintel.Cluster.RegionReport")]
internal sealed record RegionReport
{
    [Id(0)] public long BytesSent { get; init; }
    [Id(1)] public int BodiesSent { get; init; }
    [Id(2)] public int HandOffs { get; init; }
    [Id(3)] public int Bodies { get; init; }
    [Id(4)] public int Mirrors { get; init; }

    /// <summary>The ids of the bodies the region owns (at the start of the tick), when the scenario asks for them.</summary>
    [Id(5)] public int[]? Ids { get; init; }

    /// <summary>The silo the region ran on.</summary>
    [Id(6)] public string? Silo { get; init; }
}

/// <summary>
/// One region of a run: its bodies, stepped as a <see cref="Lintel.Physics.BodyCrowd"/> steps them, and read-only
/// mirrors of its neighbours' bodies within reach. Every call but the two that receive bodies is made by the
/// coordinator, in order; the generation passed names the coordinator's current attempt (it changes with
/// each rollback), and a call or message of another generation is refused or dropped.
/// </summary>
[Alias("Lintel.Cluster.IRegionGrain")]
internal interface IRegionGrain : IGrainWithStringKey
{
    /// <summary>Takes the region's bodies for tick 0 and saves them as checkpoint 0.</summary>
    [Alias("Load")]
    Task Load(ClusterScenario scenario, int generation, byte[] bodies);

    /// <summary>Goes back to the checkpoint of tick <paramref name="tick"/> (its bodies; no mirrors until <see cref="SyncMirrors"/>).</summary>
    [Alias("Restore")]
    Task<RegionReport> Restore(ClusterScenario scenario, int generation, long tick);

    /// <summary>Sends every body within a neighbour's reach to that neighbour (after a load or restore).</summary>
    [Alias("SyncMirrors")]
    Task<RegionReport> SyncMirrors(int generation);

    /// <summary>Steps phase <paramref name="phase"/> of tick <paramref name="tick"/> and sends the moves within neighbours' reach.</summary>
    [Alias("StepPhase")]
    Task<RegionReport> StepPhase(int generation, long tick, int phase);

    /// <summary>Hands the bodies now in other regions' landblocks to those regions.</summary>
    [Alias("EndTick")]
    Task<RegionReport> EndTick(int generation, long tick);

    /// <summary>Saves the region's bodies as the checkpoint of tick <paramref name="tick"/> (between ticks).</summary>
    [Alias("Checkpoint")]
    Task Checkpoint(int generation, long tick);

    /// <summary>The region's bodies: for each, its id, cell and position bits (see <see cref="ClusterRun.ChecksumAsync"/>).</summary>
    [Alias("Collect")]
    Task<byte[]> Collect(int generation);

    [AlwaysInterleave, Alias("ReceiveMirrors")]
    Task ReceiveMirrors(int generation, long tick, int phase, byte[] bodies);

    [AlwaysInterleave, Alias("ReceiveHandOffs")]
    Task ReceiveHandOffs(int generation, long tick, int from, byte[] bodies);
}

/// <summary>What a region keeps in grain storage: its bodies at the last two checkpoints.</summary>
[GenerateSerializer, Alias("Lintel.Cluster.RegionCheckpoint")]
internal sealed class RegionCheckpoint
{
    [Id(0)] public long Tick { get; set; } = -1;
    [Id(1)] public byte[] Bodies { get; set; } = [];
    [Id(2)] public long PreviousTick { get; set; } = -1;
    [Id(3)] public byte[] PreviousBodies { get; set; } = [];
}
