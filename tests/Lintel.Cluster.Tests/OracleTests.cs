using Xunit;

namespace Lintel.Cluster.Tests;

/// <summary>
/// The oracle: a crowd stepped as regions on 1, 2 and 4 silos gives, after every tick, the checksum the same crowd
/// gives in one process (every body's cell and position bits), with regions of several sizes; and every tick each
/// body is owned by exactly one region.
/// </summary>
public class OracleTests
{
    [LongTheory]
    [InlineData(1, 2)]
    [InlineData(2, 3)]
    [InlineData(4, 2)]
    [InlineData(4, 1)]
    public async Task EveryTickMatchesTheSingleProcessChecksum(int silos, int regionSide)
    {
        // Orleans places the regions (ActivationCountBasedPlacement, from activation counts each silo publishes now
        // and then), so on a fresh cluster it can put all of them on one silo before any count is published (CI,
        // 2026-12-24: 9 regions on 1 of 4 silos). Then the run proved nothing about silos apart: it is made again on a
        // fresh cluster, up to three times. Every check of every attempt still fails the test at once.
        for (int attempt = 1; ; attempt++)
        {
            var (ranOn, regions) = await RunOnce(silos, regionSide);
            bool apart = ranOn >= Math.Min(Math.Min(silos, regions), 2) && ranOn <= silos;
            if (apart || attempt == 3)
            {
                Assert.True(apart, $"the regions ran on {ranOn} of {silos} silos (attempt {attempt})");
                return;
            }
        }
    }

    /// <summary>One run of the oracle on a fresh cluster; returns how many silos the regions ran on, and how many regions.</summary>
    private static async Task<(int Silos, int Regions)> RunOnce(int silos, int regionSide)
    {
        const int ticks = 150;
        var scenario = new ClusterScenario { Bodies = 1000, Landblocks = 9, Seed = 7, RegionSide = regionSide, CheckpointEvery = 50, ReportIds = true, Name = $"oracle-{silos}-{regionSide}" };
        var expected = Worlds.SingleProcessChecksums(scenario, ticks);
        var cluster = await Silos.Start(silos);
        try
        {
            var run = new ClusterRun(cluster.GrainFactory, Worlds.Cluster(), scenario);
            await run.StartAsync();
            int handOffs = 0, mirrors = 0;
            long bytes = 0;
            for (int t = 0; t < ticks; t++)
            {
                var tick = await run.StepAsync();
                Assert.False(tick.RolledBack, tick.Failure);
                handOffs += tick.HandOffs;
                mirrors = Math.Max(mirrors, tick.Mirrors);
                bytes += tick.BytesMoved;
                Assert.Equal(scenario.Bodies, run.LastIdCount);
                Assert.True(expected[t] == await run.ChecksumAsync(), $"tick {t}: the cluster's checksum differs from one process's ({silos} silos, regions of {regionSide} landblocks)");
            }
            Assert.True(handOffs > 10, $"only {handOffs} hand-offs: the run crossed too few region edges to prove them");
            Assert.True(mirrors > 20, $"at most {mirrors} mirrors: too few bodies near region edges");
            Assert.True(bytes > 0);
            // What the oracle needs is that the regions really ran apart: on more than one silo whenever there are
            // several (9 regions may land on 3 of 4 silos); the caller checks it, and retries a run that used one.
            return (run.Silos, run.Regions.Count);
        }
        finally
        {
            await cluster.StopAllSilosAsync();
            await cluster.DisposeAsync();
        }
    }
}
