using Lintel.Physics.Tests;
using Lintel.Scenarios;

namespace Lintel.Cluster.Tests;

/// <summary>The world of the cluster tests: the crowd tests' rolling terrain, cloned.</summary>
internal static class Worlds
{
    public static Lintel.World.Cells.Landblock Rolling() =>
        new TerrainWorld((x, y) => 10 + 2 * MathF.Sin(x / 30) + MathF.Cos(y / 20)).LoadLandblock(0x4040)!;

    public static ClusterWorld Cluster() => new(Rolling(), TerrainWorld.Person);

    /// <summary>The oracle: the same crowd in one process, its checksum after every tick (index t: after t + 1 ticks).</summary>
    public static ulong[] SingleProcessChecksums(ClusterScenario scenario, int ticks)
    {
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, scenario.Bodies, scenario.Landblocks, workers: 1, scenario.Seed);
        var sums = new ulong[ticks];
        for (int t = 0; t < ticks; t++)
        {
            run.Step();
            sums[t] = run.Checksum();
        }
        return sums;
    }
}
