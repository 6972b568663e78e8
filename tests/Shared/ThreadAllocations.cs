using System.Runtime;
using System.Text;
using Xunit;

namespace Lintel.Testing;

/// <summary>
/// What a piece of code allocates on the calling thread, counting only measurements the runtime cannot have skewed.
/// <para>
/// <see cref="GC.GetAllocatedBytesForCurrentThread"/> is exact for the thread's own allocations, with two exceptions
/// that have nothing to do with the code measured, and both grow with how busy the machine and the process are:
/// </para>
/// <list type="bullet">
/// <item>A method's first call compiles it on the calling thread (an on-stack replacement too), and what the JIT
/// allocates for that counts as this thread's. Which call that is depends on what the other tests in the process
/// have compiled already.</item>
/// <item>A garbage collection that pauses the process while the code runs retires the thread's allocation context,
/// and the part of it not yet used (up to one 8 KB allocation quantum) is then counted as allocated. A background
/// (concurrent) collection does this without raising <see cref="GC.CollectionCount"/>; only
/// <see cref="GC.GetTotalPauseDuration"/> shows it. Seen as 2.5–8.1 KB "allocated" by a crowd tick that allocated
/// nothing, in about one run in two of the Physics tests with both cores busy; never with
/// <c>DOTNET_gcConcurrent=0</c>.</item>
/// </list>
/// A measurement during which this thread compiled a method or the GC paused the process is set aside and the code
/// run again: the code's own allocations would show in every run, not only in those.
/// </summary>
internal sealed class ThreadAllocations
{
    private readonly StringBuilder _allocating = new();
    private int _trusted, _setAside;

    /// <summary>Measurements kept (neither compiled anything on this thread nor overlapped a GC pause).</summary>
    public int Trusted => _trusted;

    /// <summary>Measurements set aside because this thread compiled a method or the GC paused the process meanwhile.</summary>
    public int SetAside => _setAside;

    /// <summary>Runs <paramref name="action"/> once and records what it allocated on this thread, if the measurement can be trusted.</summary>
    /// <returns>True when the measurement was kept.</returns>
    public bool Measure(Action action)
    {
        var (bytes, trusted) = MeasureOnce(action);
        if (!trusted)
        {
            _setAside++;
            return false;
        }
        _trusted++;
        if (bytes != 0 && _allocating.Length < 2_000) _allocating.Append($"{bytes} B in a run that compiled nothing and overlapped no GC pause; ");
        return true;
    }

    /// <summary>Fails if a kept measurement allocated, or fewer than <paramref name="atLeast"/> were kept.</summary>
    public void AssertNone(int atLeast)
    {
        Assert.True(_allocating.Length == 0, _allocating.ToString());
        Assert.True(_trusted >= atLeast, $"only {_trusted} of {_trusted + _setAside} measurements could be trusted (the others compiled a method or overlapped a GC pause); at least {atLeast} were wanted");
    }

    /// <summary>
    /// Runs <paramref name="action"/> until <paramref name="trusted"/> measurements were kept (at most
    /// <paramref name="maxRuns"/> runs) and fails if any kept one allocated. The action must leave things as it found
    /// them closely enough that running it again exercises the same paths (a lap, a round trip, a batch of queries).
    /// </summary>
    public static void AssertNone(Action action, int trusted = 3, int maxRuns = 200)
    {
        var meter = new ThreadAllocations();
        for (int run = 0; run < maxRuns && meter.Trusted < trusted; run++) meter.Measure(action);
        meter.AssertNone(trusted);
    }

    /// <summary>
    /// Runs rounds of <paramref name="steps"/> steps (<paramref name="step"/>(0) … <paramref name="step"/>(steps − 1)),
    /// each measured on its own, until every step has been measured once without the runtime's interference (at most
    /// <paramref name="maxRounds"/> rounds), and fails if any kept measurement allocated. A round must end where it
    /// began closely enough that the next one takes the same paths (a walk there and back). On a busy machine a GC
    /// pause overlaps a good share of measurements; running the round again measures the steps that one hit.
    /// </summary>
    /// <returns>The rounds run.</returns>
    public static int AssertNoneInEachStep(int steps, Action<int> step, int maxRounds = 50)
    {
        var meter = new ThreadAllocations();
        var measured = new bool[steps];
        int left = steps, rounds = 0;
        while (left > 0 && rounds < maxRounds)
        {
            rounds++;
            for (int i = 0; i < steps; i++)
            {
                int k = i;
                if (meter.Measure(() => step(k)) && !measured[k])
                {
                    measured[k] = true;
                    left--;
                }
            }
        }
        Assert.True(meter._allocating.Length == 0, meter._allocating.ToString());
        Assert.True(left == 0, $"{left} of {steps} steps could not be measured without a JIT compile or a GC pause in {rounds} rounds");
        return rounds;
    }

    /// <summary>One measurement: the bytes this thread allocated, and whether nothing but the code can have caused them.</summary>
    public static (long Bytes, bool Trusted) MeasureOnce(Action action)
    {
        long jit = JitInfo.GetCompiledMethodCount(currentThread: true);
        var paused = GC.GetTotalPauseDuration();
        int collections = GC.CollectionCount(0);
        long before = GC.GetAllocatedBytesForCurrentThread();
        action();
        long bytes = GC.GetAllocatedBytesForCurrentThread() - before;
        bool trusted = JitInfo.GetCompiledMethodCount(currentThread: true) == jit && GC.GetTotalPauseDuration() == paused && GC.CollectionCount(0) == collections;
        return (bytes, trusted);
    }
}
