using System.Runtime.InteropServices;
using Xunit;

namespace Lintel.Testing;

/// <summary>Each test assembly runs once per target framework; this proves the run is on the runtime it names.</summary>
public class RuntimeTests
{
    [Fact]
    public void TheSuiteRunsOnTheRuntimeItWasBuiltFor()
    {
#if NET10_0_OR_GREATER
        const string expected = ".NET 10.";
#else
        const string expected = ".NET 8.";
#endif
        Assert.StartsWith(expected, RuntimeInformation.FrameworkDescription);
    }
}
