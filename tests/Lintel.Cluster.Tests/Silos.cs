using Orleans.Configuration;
using Orleans.TestingHost;

namespace Lintel.Cluster.Tests;

/// <summary>In-process test clusters: every silo hosts regions on the test world, with checkpoints in memory or in Redis.</summary>
internal static class Silos
{
    public static async Task<TestCluster> Start(int silos, string? redis = null)
    {
        var builder = new TestClusterBuilder((short)silos);
        builder.Properties["redis"] = redis ?? "";
        builder.AddSiloBuilderConfigurator<Configurator>();
        var cluster = builder.Build();
        await cluster.DeployAsync();
        return cluster;
    }

    private sealed class Configurator : ISiloConfigurator
    {
        public void Configure(ISiloBuilder silo)
        {
            var redis = silo.Configuration["redis"];
            {
                silo.AddLintelRegions(Worlds.Cluster());
                if (string.IsNullOrEmpty(redis)) silo.AddLintelMemoryCheckpoints();
                else silo.AddLintelRedisCheckpoints(redis);
                // A silo killed is declared dead in a few seconds, not the default half minute.
                silo.Configure<ClusterMembershipOptions>(o =>
                {
                    o.ProbeTimeout = TimeSpan.FromSeconds(1);
                    o.NumMissedProbesLimit = 2;
                    o.NumVotesForDeathDeclaration = 1;
                    o.TableRefreshTimeout = TimeSpan.FromSeconds(1);
                    o.IAmAliveTablePublishTimeout = TimeSpan.FromSeconds(2);
                });
            }
        }
    }
}
