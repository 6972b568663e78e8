using Xunit;
using Xunit.Sdk;

namespace Lintel.Testing;

/// <summary>
/// Tests that run for many seconds by design — soaks, load and concurrency runs, kill and fault runs, clusters of
/// silos — are kept out of the default <c>dotnet test</c> so that it stays fast: they are skipped unless
/// <see cref="Variable"/> is 1. CI's long step runs every one of them with the same assertions:
/// <c>LINTEL_LONG_TESTS=1 dotnet test --filter Duration=Long</c> (the trait <see cref="TraitName"/>=<see cref="TraitValue"/>
/// is what the filter finds).
/// </summary>
public static class LongTests
{
    /// <summary>The environment variable that runs the long tests.</summary>
    public const string Variable = "LINTEL_LONG_TESTS";

    public const string TraitName = "Duration";

    public const string TraitValue = "Long";

    /// <summary>Whether this run includes the long tests.</summary>
    public static bool Enabled => Environment.GetEnvironmentVariable(Variable) == "1";

    /// <summary>Why a long test is skipped in this run, or null when it runs.</summary>
    public static string? SkipReason => Enabled ? null : $"a long test: runs in CI's long step ({Variable}=1 dotnet test --filter {TraitName}={TraitValue})";
}

/// <summary>A <see cref="FactAttribute"/> for a long test (<see cref="LongTests"/>): skipped by default, trait Duration=Long.</summary>
/// <remarks>xunit's own trait discoverer reads the trait from the constructor's two arguments, which the defaults fill.</remarks>
[TraitDiscoverer("Xunit.Sdk.TraitDiscoverer", "xunit.core")]
[AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
public sealed class LongFactAttribute : FactAttribute, ITraitAttribute
{
    public LongFactAttribute(string name = LongTests.TraitName, string value = LongTests.TraitValue)
    {
        _ = (name, value);
        Skip = LongTests.SkipReason;
    }
}

/// <summary>A <see cref="TheoryAttribute"/> for a long test (<see cref="LongTests"/>): skipped by default, trait Duration=Long.</summary>
[TraitDiscoverer("Xunit.Sdk.TraitDiscoverer", "xunit.core")]
[AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
public sealed class LongTheoryAttribute : TheoryAttribute, ITraitAttribute
{
    public LongTheoryAttribute(string name = LongTests.TraitName, string value = LongTests.TraitValue)
    {
        _ = (name, value);
        Skip = LongTests.SkipReason;
    }
}
