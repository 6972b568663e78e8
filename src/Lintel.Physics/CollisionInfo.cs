using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>Retail <c>COLLISIONINFO</c>: contact plane, last-known plane, sliding and collision normals.</summary>
internal sealed class CollisionInfo
{
    public bool ContactPlaneValid;
    public Plane ContactPlane;
    public CellId ContactPlaneCellId;
    public bool ContactPlaneIsWater;

    /// <summary>
    /// The plane is the top of a sphere or cylinder shape. Retail raises <see cref="ContactPlaneIsWater"/> for those
    /// too (so the sweep never pre-lifts against them); this says which it was, so a body on a barrel is not reported as standing in water.
    /// </summary>
    public bool ContactPlaneOnShape;

    public bool LastKnownContactPlaneValid;
    public Plane LastKnownContactPlane;
    public CellId LastKnownContactPlaneCellId;
    public bool LastKnownContactPlaneIsWater;
    public bool LastKnownContactPlaneOnShape;

    public bool SlidingNormalValid;
    public Vector3 SlidingNormal;

    public bool CollisionNormalValid;
    public Vector3 CollisionNormal;

    public bool CollidedWithEnvironment;
    public int FramesStationaryFall;

    /// <summary>What the sweep is testing now (set by the per-cell dispatch), so a collision normal can say what it came from.</summary>
    public ImpactKind SourceKind;
    public PhysicsBody? SourceBody;

    /// <summary>What the last collision normal came from (retail keeps only the collided object list; a missile query wants the one hit).</summary>
    public ImpactKind HitKind;
    public PhysicsBody? HitBody;

    [MethodImpl(SweepCompilation.Hot)]
    public void Reset()
    {
        ContactPlaneValid = LastKnownContactPlaneValid = SlidingNormalValid = CollisionNormalValid = false;
        ContactPlaneIsWater = LastKnownContactPlaneIsWater = CollidedWithEnvironment = false;
        ContactPlaneOnShape = LastKnownContactPlaneOnShape = false;
        ContactPlane = LastKnownContactPlane = default;
        ContactPlaneCellId = LastKnownContactPlaneCellId = CellId.None;
        SlidingNormal = CollisionNormal = Vector3.Zero;
        FramesStationaryFall = 0;
        SourceKind = HitKind = ImpactKind.None;
        SourceBody = HitBody = null;
    }

    /// <summary>Names what the following collision tests are against.</summary>
    public void SetSource(ImpactKind kind, PhysicsBody? body = null)
    {
        SourceKind = kind;
        SourceBody = body;
    }

    public void SetContactPlane(Plane plane, CellId cell, bool isWater, bool onShape = false)
    {
        ContactPlaneValid = true;
        ContactPlane = plane;
        ContactPlaneCellId = cell;
        ContactPlaneIsWater = isWater;
        ContactPlaneOnShape = onShape;
    }

    /// <summary>Whether the contact plane is the bed under water (terrain water), as a body reports it.</summary>
    public bool ContactPlaneIsWaterBed => ContactPlaneIsWater && !ContactPlaneOnShape;

    public void ClearContactPlane()
    {
        ContactPlaneValid = false;
        ContactPlaneIsWater = false;
        ContactPlaneOnShape = false;
    }

    /// <summary>Retail <c>set_collision_normal</c> (normalised; a degenerate normal becomes zero).</summary>
    public void SetCollisionNormal(Vector3 normal)
    {
        CollisionNormalValid = true;
        CollisionNormal = NormalizeOrZero(normal);
        HitKind = SourceKind;
        HitBody = SourceBody;
    }

    /// <summary>Retail <c>set_sliding_normal</c>: the horizontal part of the normal, normalised.</summary>
    public void SetSlidingNormal(Vector3 normal)
    {
        SlidingNormalValid = true;
        SlidingNormal = NormalizeOrZero(new Vector3(normal.X, normal.Y, 0));
    }

    internal static Vector3 NormalizeOrZero(Vector3 v)
    {
        float len = v.Length();
        return len < PhysicsGlobals.Epsilon ? Vector3.Zero : v / len;
    }
}
