using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cluster.Tests;

/// <summary>
/// A silo killed in the middle of a tick: its regions come back on the others from the last checkpoint in Redis,
/// the run steps on, every tick each body is owned by exactly one region, and the end is the single-process result.
/// </summary>
public class FaultTests(ITestOutputHelper output)
{
    /// <summary>Runs of the kill test: 1 by default (CI), LINTEL_CLUSTER_KILL_RUNS=10 for the full check.</summary>
    private static int KillRuns => int.TryParse(Environment.GetEnvironmentVariable("LINTEL_CLUSTER_KILL_RUNS"), out int n) && n > 0 ? n : 1;

    [LongRedisFact]
    public async Task ASiloKilledMidTickLosesNoBodyAndChangesNoResult()
    {
        using var redis = Redis.Start();
        for (int run = 0; run < KillRuns; run++)
        {
            int seed = 100 + run;
            const int ticks = 90;
            var scenario = new ClusterScenario { Bodies = 600, Landblocks = 9, Seed = seed, RegionSide = 1, CheckpointEvery = 10, ReportIds = true, Name = $"kill-{Guid.NewGuid():N}" };
            var expected = Worlds.SingleProcessChecksums(scenario, ticks);
            var cluster = await Silos.Start(3, redis.Endpoint);
            try
            {
                var coordinator = new ClusterRun(cluster.GrainFactory, Worlds.Cluster(), scenario, new ClusterRunOptions { PartTimeout = TimeSpan.FromSeconds(10) });
                await coordinator.StartAsync();
                int killAt = 25 + 7 * run % 30; // varies the tick, and so how far past the last checkpoint
                while (coordinator.Tick < killAt) Assert.False((await coordinator.StepAsync()).RolledBack);
                // The victim: a silo other than the primary (which holds the test cluster's membership) that runs regions.
                var victim = cluster.SecondarySilos.First(s => coordinator.RegionsBySilo.Keys.Any(k => k.Contains(s.SiloAddress.ToString(), StringComparison.Ordinal)));
                int lost = coordinator.RegionsBySilo.First(kv => kv.Key.Contains(victim.SiloAddress.ToString(), StringComparison.Ordinal)).Value.Count;
                var step = coordinator.StepAsync(); // mid-tick:
                await cluster.KillSiloAsync(victim);
                var ticksSeen = new List<ClusterTick> { await step };
                while (coordinator.Tick < ticks) ticksSeen.Add(await coordinator.StepAsync());
                Assert.Equal(expected[ticks - 1], await coordinator.ChecksumAsync());
                Assert.True(coordinator.Rollbacks >= 1, "the kill cost no rollback: it cannot have hit a region");
                Assert.Equal(scenario.Bodies, coordinator.LastIdCount);
                Assert.Equal(2, coordinator.Silos);
                output.WriteLine($"run {run}: killed {victim.SiloAddress} ({lost} regions) in tick {killAt}; {coordinator.Rollbacks} rollback(s), {coordinator.TicksReplayed} ticks stepped again; "
                    + $"failure: {ticksSeen.First(t => t.RolledBack).Failure}; checksum {expected[ticks - 1]:X16} as in one process");
            }
            finally
            {
                await cluster.StopAllSilosAsync();
                await cluster.DisposeAsync();
            }
        }
    }
}
