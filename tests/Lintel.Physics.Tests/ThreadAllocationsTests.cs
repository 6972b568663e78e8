using Xunit;
using Xunit.Sdk;

namespace Lintel.Physics.Tests;

/// <summary>The allocation meter every "allocates nothing" test relies on catches what it must and sets aside only the runtime's work.</summary>
public class ThreadAllocationsTests
{
    private static object? _sink;

    [Fact]
    public void AStepThatAllocatesFailsEvenWhenOnlyOneStepDoes()
    {
        for (int i = 0; i < 3; i++) _sink = new byte[16]; // compile the lambda's allocation path first
        var e = Assert.Throws<TrueException>(() => ThreadAllocations.AssertNoneInEachStep(50, k =>
        {
            if (k == 37) _sink = new byte[100];
        }));
        Assert.Contains("B in a run that compiled nothing", e.Message);
    }

    [Fact]
    public void StepsThatAllocateNothingPassAndEachIsMeasured()
    {
        int calls = 0;
        int rounds = ThreadAllocations.AssertNoneInEachStep(40, _ => calls++);
        Assert.True(rounds >= 1);
        Assert.Equal(40 * rounds, calls);
    }

    [Fact]
    public void AMeasurementDuringAGcIsSetAsideNotCounted()
    {
        var meter = new ThreadAllocations();
        Assert.False(meter.Measure(() => GC.Collect(0))); // a collection meanwhile: the thread's count cannot be trusted
        Assert.Equal(1, meter.SetAside);
        Assert.Equal(0, meter.Trusted);
        Assert.Throws<TrueException>(() => meter.AssertNone(atLeast: 1));
    }
}
