namespace Lintel.Physics;

/// <summary>Retail <c>OBJECTINFO</c> state flags.</summary>
[Flags]
internal enum ObjectInfoState : uint
{
    None = 0,
    Contact = 0x1,
    OnWalkable = 0x2,
    IsViewer = 0x4,
    PathClipped = 0x8,
    FreeRotate = 0x10,
    PerfectClip = 0x40,
    EdgeSlide = 0x200,
}

/// <summary>Retail <c>OBJECTINFO</c>: what the sweep knows about the moving object.</summary>
internal sealed class ObjectInfo
{
    public ObjectInfoState State;
    public float Scale = 1;
    public float StepUpHeight;
    public float StepDownHeight;

    /// <summary>False for missiles: no keep-grounded step-down.</summary>
    public bool StepDown = true;

    /// <summary>The object has gravity (drives the stationary-fall counter).</summary>
    public bool HasGravity = true;

    /// <summary>Set when the sweep stopped the object's velocity (retail calls set_velocity(0) immediately; the body applies it at commit).</summary>
    public bool VelocityStopped;

    public bool Has(ObjectInfoState flag) => (State & flag) != 0;

    /// <summary>Retail <c>get_walkable_z</c>.</summary>
    public float WalkableZ => PhysicsGlobals.FloorZ;

    /// <summary>Retail <c>is_valid_walkable</c>: n.z ≥ FloorZ.</summary>
    public static bool IsValidWalkable(System.Numerics.Vector3 normal) => normal.Z >= PhysicsGlobals.FloorZ;

    public void StopVelocity() => VelocityStopped = true;
}
