using System.Numerics;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// Everything a <see cref="PhysicsBody"/> carries from one tick to the next, taken between ticks by
/// <see cref="PhysicsBody.Capture"/> and put back by <see cref="PhysicsBody.Restore"/>: its committed cell (the
/// latch a tick starts from), position, velocity, contact plane, sliding normal, the stationary-fall count, the
/// time not yet stepped, its state bits and kind, and the cells it is shadowed into with its place in their lists.
/// A body restored from a snapshot steps on exactly as the body it was taken from would (on the same world), so a
/// snapshot is what a server moves when it hands a body to another process, or saves to resume from.
/// Not captured: the shape (the restoring side makes the body with it) and <see cref="PhysicsBody.MissileTarget"/>
/// (a reference to another body: re-link it by the caller's own ids).
/// </summary>
/// <param name="ShadowOrder">
/// Where the body stands in the shadow lists of its <paramref name="ShadowCells"/>: a <see cref="BodyCrowd"/> keeps
/// every list in ascending order of it, and <see cref="PhysicsBody.Restore"/> puts the body back at that place, so
/// the lists (which bodies a sweep meets, and in which order) come out as they were.
/// </param>
public sealed record BodySnapshot(
    Position Position,
    Vector3 Velocity,
    PhysicsState State,
    ObjectKind Kind,
    float Friction,
    float Elasticity,
    BodyContact Contact,
    bool ContactOnShape,
    Vector3? SlidingNormal,
    int FramesStationaryFall,
    Vector3? LastCollisionNormal,
    double PendingTime,
    long TransitionCount,
    long ShadowOrder,
    IReadOnlyList<CellId> ShadowCells);
