using System.Diagnostics;

namespace Lintel.Physics;

/// <summary>
/// How a <see cref="BodyCrowd"/>'s thread starts its helper threads on a phase and waits for them to finish it.
/// A helper that has finished spins for a while before it blocks: a tick runs nine parts back to back (choosing
/// walks, then stepping and re-registering shadows for each of four phases), the caller's thread doing a little
/// serial work before some of them, and a thread that had blocked (its core gone idle) can take several
/// milliseconds to be woken again on a virtual machine — longer than a part itself. Blocking is kept for long
/// gaps (between ticks of a real 30 Hz loop), so an idle crowd costs no CPU.
/// </summary>
internal sealed class PhaseGate(int helpers)
{
    /// <summary>How long a helper spins for the next phase before it blocks.</summary>
    private static readonly long SpinTicks = Stopwatch.Frequency / 200; // 5 ms

    private readonly object _sleep = new();
    private int _generation; // bumped by the caller to open a phase
    private int _wakes; // bumped by the caller to get blocked helpers spinning again
    private int _running; // helpers still in the open phase
    private int _sleepers;

    /// <summary>Caller: lets every helper into the next phase.</summary>
    public void Open()
    {
        Volatile.Write(ref _running, helpers);
        Interlocked.Increment(ref _generation); // publishes everything the caller wrote for the phase
        PulseSleepers();
    }

    /// <summary>Caller: wakes helpers that blocked, so they are spinning by the time the next phase opens.</summary>
    public void WakeSleepers()
    {
        Interlocked.Increment(ref _wakes);
        PulseSleepers();
    }

    // A helper counts itself a sleeper (a full fence) before it looks at the counters, and the caller bumps a
    // counter (a full fence) before it looks for sleepers: one of the two always sees the other.
    private void PulseSleepers()
    {
        if (Volatile.Read(ref _sleepers) == 0) return;
        lock (_sleep) Monitor.PulseAll(_sleep);
    }

    /// <summary>Caller: waits until every helper has finished the open phase (<see cref="Done"/>).</summary>
    public void WaitForHelpers()
    {
        var spin = new SpinWait();
        while (Volatile.Read(ref _running) != 0) spin.SpinOnce(sleep1Threshold: -1);
    }

    /// <summary>Helper: waits for the phase after <paramref name="seen"/> to open; returns its number.</summary>
    public int WaitForPhase(int seen)
    {
        long since = Stopwatch.GetTimestamp();
        while (Volatile.Read(ref _generation) == seen)
        {
            if (Stopwatch.GetTimestamp() - since < SpinTicks)
            {
                Thread.SpinWait(64);
                continue;
            }
            lock (_sleep)
            {
                int wakes = Volatile.Read(ref _wakes);
                Interlocked.Increment(ref _sleepers);
                while (Volatile.Read(ref _generation) == seen && Volatile.Read(ref _wakes) == wakes) Monitor.Wait(_sleep);
                Interlocked.Decrement(ref _sleepers);
            }
            since = Stopwatch.GetTimestamp(); // woken early (WakeSleepers): spin again
        }
        return Volatile.Read(ref _generation);
    }

    /// <summary>Helper: has finished the open phase (publishes what it wrote).</summary>
    public void Done() => Interlocked.Decrement(ref _running);
}
