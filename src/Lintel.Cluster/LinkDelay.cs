using Microsoft.Extensions.DependencyInjection;

namespace Lintel.Cluster;

/// <summary>A slow network link, injected: every grain call a silo receives waits first (for testing how a run copes with one).</summary>
internal sealed class LinkDelay(TimeSpan delay) : IIncomingGrainCallFilter
{
    public async Task Invoke(IIncomingGrainCallContext context)
    {
        await Task.Delay(delay);
        await context.Invoke();
    }
}

public static class ClusterFaults
{
    /// <summary>Delays every grain call this silo receives by <paramref name="delay"/>: a slow link into it, for testing.</summary>
    public static ISiloBuilder AddLintelLinkDelay(this ISiloBuilder silo, TimeSpan delay)
    {
        ArgumentNullException.ThrowIfNull(silo);
        ArgumentOutOfRangeException.ThrowIfNegative(delay.Ticks, nameof(delay));
        silo.Services.AddSingleton<IIncomingGrainCallFilter>(new LinkDelay(delay));
        return silo;
    }
}
