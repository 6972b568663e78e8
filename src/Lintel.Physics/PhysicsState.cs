namespace Lintel.Physics;

/// <summary>
/// Retail <c>PhysicsState</c>: the object-state bits of a <c>CPhysicsObj</c>, with retail's values. The sweep reads
/// <see cref="Static"/>, <see cref="Ethereal"/>, <see cref="IgnoreCollisions"/>, <see cref="Missile"/>,
/// <see cref="Gravity"/> and <see cref="EdgeSlide"/>; the others are carried for callers (and for files that store
/// them) and mean nothing to Lintel's physics.
/// </summary>
[Flags]
public enum PhysicsState : uint
{
    None = 0,

    /// <summary>Never moves. An ethereal mover is still blocked by it, and a hit on it counts as the environment.</summary>
    Static = 0x1,
    Unused1 = 0x2,

    /// <summary>Passes through other objects and is passed through (never through the world's own geometry or static objects).</summary>
    Ethereal = 0x4,
    ReportCollisions = 0x8,

    /// <summary>With <see cref="Ethereal"/>: skipped entirely by other movers' sweeps.</summary>
    IgnoreCollisions = 0x10,
    NoDraw = 0x20,

    /// <summary>A projectile: its sweep is path-clipped (it stops at the first contact), it never steps down to keep grounded and it may cross flooded landblocks; other movers ignore it.</summary>
    Missile = 0x40,
    Pushable = 0x80,
    AlignPath = 0x100,

    /// <summary>Not read by retail's sweep (which takes path clipping from <see cref="Missile"/>).</summary>
    PathClipped = 0x200,

    /// <summary>Falls.</summary>
    Gravity = 0x400,
    LightingOn = 0x800,
    ParticleEmitter = 0x1000,
    Unused2 = 0x2000,
    Hidden = 0x4000,
    ScriptedCollision = 0x8000,
    HasPhysicsBSP = 0x10000,
    Inelastic = 0x20000,
    HasDefaultAnim = 0x40000,
    HasDefaultScript = 0x80000,
    Cloaked = 0x100000,
    ReportCollisionsAsEnvironment = 0x200000,

    /// <summary>Refuses to walk off ledges (retail edge slide).</summary>
    EdgeSlide = 0x400000,
    Sledding = 0x800000,
    Frozen = 0x1000000,
}

/// <summary>
/// What kind of game object a body is, as retail's body-to-body rules ask its weenie (<c>IsCreature</c>,
/// <c>IsPlayer</c>, <c>IsPK</c>, <c>IsPKLite</c>, <c>IsImpenetrable</c>). <see cref="None"/> is an object with no
/// weenie: a plain physics object.
/// </summary>
[Flags]
public enum ObjectKind
{
    None = 0,

    /// <summary>Cannot be stood on by a sphere-shaped mover; the camera passes through it; a targeted missile flies through it unless it is the target.</summary>
    Creature = 0x1,

    /// <summary>Players pass through players, unless both are <see cref="PK"/>, both <see cref="PKLite"/>, or one is <see cref="Impenetrable"/>.</summary>
    Player = 0x2,
    PK = 0x4,
    PKLite = 0x8,
    Impenetrable = 0x10,
}
