using System.Numerics;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>Retail <c>COLLISIONINFO</c>: contact plane, last-known plane, sliding and collision normals.</summary>
public sealed class CollisionInfo
{
    public bool ContactPlaneValid;
    public Plane ContactPlane;
    public CellId ContactPlaneCellId;
    public bool ContactPlaneIsWater;

    public bool LastKnownContactPlaneValid;
    public Plane LastKnownContactPlane;
    public CellId LastKnownContactPlaneCellId;
    public bool LastKnownContactPlaneIsWater;

    public bool SlidingNormalValid;
    public Vector3 SlidingNormal;

    public bool CollisionNormalValid;
    public Vector3 CollisionNormal;

    public bool CollidedWithEnvironment;
    public int FramesStationaryFall;

    public void Reset()
    {
        ContactPlaneValid = LastKnownContactPlaneValid = SlidingNormalValid = CollisionNormalValid = false;
        ContactPlaneIsWater = LastKnownContactPlaneIsWater = CollidedWithEnvironment = false;
        ContactPlane = LastKnownContactPlane = default;
        ContactPlaneCellId = LastKnownContactPlaneCellId = CellId.None;
        SlidingNormal = CollisionNormal = Vector3.Zero;
        FramesStationaryFall = 0;
    }

    public void SetContactPlane(Plane plane, CellId cell, bool isWater)
    {
        ContactPlaneValid = true;
        ContactPlane = plane;
        ContactPlaneCellId = cell;
        ContactPlaneIsWater = isWater;
    }

    public void ClearContactPlane()
    {
        ContactPlaneValid = false;
        ContactPlaneIsWater = false;
    }

    /// <summary>Retail <c>set_collision_normal</c> (normalised; a degenerate normal becomes zero).</summary>
    public void SetCollisionNormal(Vector3 normal)
    {
        CollisionNormalValid = true;
        CollisionNormal = NormalizeOrZero(normal);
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
