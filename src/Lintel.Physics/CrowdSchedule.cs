using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace Lintel.Physics;

/// <summary>
/// Where a <see cref="BodyCrowd"/> schedules a body within a tick: the phase it steps in (0: not in a crowd) and the
/// landblock whose bucket it belongs to. Bodies of one phase step at once on several threads, so two bodies of
/// different landblocks in one phase must never meet, nor write one cell's shadow list (<see cref="ObjectShadows"/>
/// checks the second, <see cref="CrowdWorker"/> the first).
/// </summary>
internal readonly record struct CrowdSlot(int Phase, ushort Bucket)
{
    public bool InCrowd => Phase != 0;
}

/// <summary>
/// One crowd worker's view of the sweep it runs: the slot of the body being stepped, and whether that body met a body
/// stepping at the same time from another landblock (which would make the result depend on thread timing). The
/// sweep only reports whom it meets; the crowd decides what that means.
/// </summary>
/// <remarks>
/// Written for every body a worker steps, so it must not share a cache line with another worker's state: the workers'
/// objects are made one after another, and this one, small, sat on the line where the next worker's transition began —
/// each write took the line from the other core (the crowd's two workers ran 1.2–1.3× one, against 1.4× before it
/// was split from the transition). Its state sits a cache line in from each end of a padded block.
/// </remarks>
internal sealed class CrowdWorker
{
    private Padded _state;

    // Begin and Meet are a store and a compare, called for every body stepped and every body met: inlined into the
    // crowd's loop and the sweep's shadow walk rather than called.

    /// <summary>A body in <paramref name="slot"/> is about to be stepped.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Begin(CrowdSlot slot)
    {
        _state.Stepping = slot;
        _state.Conflict = false;
    }

    /// <summary>The sweep met <paramref name="other"/> among the shadows (retail's shadow list walk).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Meet(PhysicsBody other)
    {
        var slot = other.Crowd;
        if (slot.Phase == _state.Stepping.Phase && slot.Bucket != _state.Stepping.Bucket) _state.Conflict = true;
    }

    /// <summary>Whether the body just stepped met a body moving at the same time elsewhere; clears it.</summary>
    public bool TakeConflict()
    {
        bool c = _state.Conflict;
        _state.Conflict = false;
        return c;
    }

    private const int CacheLine = 64;

    [StructLayout(LayoutKind.Explicit, Size = 3 * CacheLine)]
    private struct Padded
    {
        [FieldOffset(CacheLine)]
        public CrowdSlot Stepping;

        [FieldOffset(CacheLine + 8)]
        public bool Conflict;
    }
}
