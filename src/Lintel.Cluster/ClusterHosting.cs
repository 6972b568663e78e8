using Microsoft.Extensions.DependencyInjection;

namespace Lintel.Cluster;

/// <summary>Setting up a silo to host a run's regions.</summary>
public static class ClusterHosting
{
    /// <summary>The grain storage provider the regions save their checkpoints to: register one by this name.</summary>
    public const string StorageName = "lintel-checkpoints";

    /// <summary>Makes this silo able to host regions of runs on <paramref name="world"/> (give every silo the same world).</summary>
    public static ISiloBuilder AddLintelRegions(this ISiloBuilder silo, ClusterWorld world)
    {
        ArgumentNullException.ThrowIfNull(silo);
        ArgumentNullException.ThrowIfNull(world);
        silo.Services.AddSingleton(world);
        return silo;
    }

    /// <summary>Checkpoints in this silo's memory: for tests and single-machine runs (a silo lost takes its share with it).</summary>
    public static ISiloBuilder AddLintelMemoryCheckpoints(this ISiloBuilder silo) => silo.AddMemoryGrainStorage(StorageName);

    /// <summary>Checkpoints in Redis at <paramref name="redis"/> (HOST:PORT, or a StackExchange.Redis configuration string).</summary>
    public static ISiloBuilder AddLintelRedisCheckpoints(this ISiloBuilder silo, string redis)
    {
        ArgumentException.ThrowIfNullOrEmpty(redis);
        return silo.AddRedisGrainStorage(StorageName, options => options.ConfigurationOptions = StackExchange.Redis.ConfigurationOptions.Parse(redis));
    }
}
