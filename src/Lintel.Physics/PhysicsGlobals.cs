using System.Numerics;

namespace Lintel.Physics;

/// <summary>Retail <c>PhysicsGlobals</c> and the literals of the sweep.</summary>
internal static class PhysicsGlobals
{
    public const float Epsilon = 0.0002f;
    public const float EpsilonSq = Epsilon * Epsilon;
    public const float Gravity = -9.8f;
    public const float DefaultFriction = 0.95f;

    /// <summary>How much of the speed into a surface comes back as a bounce (retail default elasticity).</summary>
    public const float DefaultElasticity = 0.05f;
    public const float MaxVelocity = 50f;
    public const float SmallVelocitySq = 0.0625f;
    public const double MinQuantum = 1.0 / 30.0;
    public const double MaxQuantum = 0.1;
    public const double HugeQuantum = 2.0;

    /// <summary>cos 85°: the least n.z of something to land on; the walkable allowance while airborne.</summary>
    public const float LandingZ = 0.0871557f;

    /// <summary>≈ cos 48.38°: n.z ≥ FloorZ is walkable ground (OnWalkable).</summary>
    public const float FloorZ = 0.66417414618662751f;

    /// <summary>Step depth used when not on walkable ground.</summary>
    public const float SmallStep = 0.04f;

    public const int MaxSubSteps = 1000;
    public const int InsertAttempts = 3;
    public const int StepDownAttempts = 5;

    public static readonly Vector3 Up = Vector3.UnitZ;
}

/// <summary>Retail <c>TransitionState</c>.</summary>
internal enum TransitionState : byte
{
    Invalid = 0,
    OK = 1,
    Collided = 2,
    Adjusted = 3,
    Slid = 4,
}
