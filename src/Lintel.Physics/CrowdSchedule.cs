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
internal sealed class CrowdWorker
{
    private CrowdSlot _stepping;
    private bool _conflict;

    /// <summary>A body in <paramref name="slot"/> is about to be stepped.</summary>
    public void Begin(CrowdSlot slot)
    {
        _stepping = slot;
        _conflict = false;
    }

    /// <summary>The sweep met <paramref name="other"/> among the shadows (retail's shadow list walk).</summary>
    public void Meet(PhysicsBody other)
    {
        var slot = other.Crowd;
        if (slot.Phase == _stepping.Phase && slot.Bucket != _stepping.Bucket) _conflict = true;
    }

    /// <summary>Whether the body just stepped met a body moving at the same time elsewhere; clears it.</summary>
    public bool TakeConflict()
    {
        bool c = _conflict;
        _conflict = false;
        return c;
    }
}
