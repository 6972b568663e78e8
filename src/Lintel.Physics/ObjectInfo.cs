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
    IsImpenetrable = 0x80,
    IsPlayer = 0x100,
    EdgeSlide = 0x200,
    IgnoreCreatures = 0x400,
    IsPK = 0x800,
    IsPKLite = 0x1000,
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

    /// <summary>Retail <c>OBJECTINFO::ethereal</c>: the mover passes through every object that is not static.</summary>
    public bool Ethereal;

    /// <summary>The mover is a missile (retail reads the object's Missile state in <c>missile_ignore</c>).</summary>
    public bool IsMissile;

    /// <summary>Retail <c>targetID</c>: the body a missile is aimed at (it flies through other creatures), or null.</summary>
    public PhysicsBody? Target;

    /// <summary>Set when the sweep stopped the object's velocity (retail calls set_velocity(0) immediately; the body applies it at commit).</summary>
    public bool VelocityStopped;

    public bool Has(ObjectInfoState flag) => (State & flag) != 0;

    /// <summary>Retail <c>get_walkable_z</c>.</summary>
    public float WalkableZ => PhysicsGlobals.FloorZ;

    /// <summary>Retail <c>is_valid_walkable</c>: n.z ≥ FloorZ.</summary>
    public static bool IsValidWalkable(System.Numerics.Vector3 normal) => normal.Z >= PhysicsGlobals.FloorZ;

    public void StopVelocity() => VelocityStopped = true;

    /// <summary>
    /// Retail <c>OBJECTINFO::missile_ignore</c>: every mover ignores missiles; a missile ignores ethereal game
    /// objects and, when it has a target, every creature but its target. (ACE's "two-way" rule is not retail.)
    /// </summary>
    public bool MissileIgnore(PhysicsBody other)
    {
        if ((other.State & PhysicsState.Missile) != 0) return true;
        if (!IsMissile || ReferenceEquals(other, Target)) return false;
        if ((other.State & PhysicsState.Ethereal) != 0 && other.Kind != ObjectKind.None) return true;
        return Target != null && (other.Kind & ObjectKind.Creature) != 0;
    }
}
