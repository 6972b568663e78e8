using System.Numerics;

namespace Lintel.Physics;

/// <summary>
/// Retail <c>CCylSphere::intersects_sphere</c> and <c>CSphere::intersects_sphere</c>: a static object's Setup shape
/// (no physics BSP) against the moving object's spheres, with the same modes as the BSP test — placement,
/// step-down, walkable probe, grounded (step up, else slide), airborne (arm a landing) and landing. Shapes are
/// given in the candidate's landblock frame (<see cref="SpherePath.GlobalSphere"/>'s); the current centres are
/// carried into that frame by the block offset.
/// <para>
/// A path-clipped mover (the camera, a missile) takes <c>collide_with_point</c>: without <c>PerfectClip</c> it
/// stops (the normal, Collided); with it, the candidate is moved back to the time of impact, by retail's formulas
/// (<c>CSphere::find_time_of_collision</c>, <c>CCylSphere::collide_with_point</c>; ACE negates the sphere's time and
/// moves the cylinder's candidate the wrong way, which no server object notices because none has PerfectClip).
/// </para>
/// </summary>
internal static class ShapeCollision
{
    private const float Eps = PhysicsGlobals.Epsilon;

    // ---- CCylSphere ----

    /// <summary>
    /// Retail <c>CCylSphere::intersects_sphere</c>: a vertical cylinder standing on <paramref name="low"/>,
    /// <paramref name="radius"/> wide and <paramref name="height"/> tall.
    /// </summary>
    public static TransitionState CylSphereIntersectsSphere(Transition t, Vector3 low, float radius, float height)
    {
        var path = t.SpherePath;
        var info = t.ObjectInfo;
        var cyl = new Cylinder(low, radius, height);
        var a = path.GlobalSphere[0];
        var dA = a.Center - low;
        bool two = path.NumSphere > 1;
        var b = two ? path.GlobalSphere[1] : default;
        var dB = two ? b.Center - low : default;
        float radsum = radius - Eps + a.Radius; // both spheres are reached with the foot's radius, as retail
        bool hitA = cyl.Collides(a, dA, radsum);
        bool hitB = two && cyl.Collides(b, dB, radsum);

        if (path.InsertType == InsertType.Placement || path.ObstructionEthereal)
            return hitA || hitB ? TransitionState.Collided : TransitionState.OK;
        if (path.StepDown) return hitA || hitB ? CylStepSphereDown(t, cyl, a, dA) : TransitionState.OK;
        if (path.CheckWalkable) return hitA || hitB ? TransitionState.Collided : TransitionState.OK;
        if (!path.Collide)
        {
            if (info.Has(ObjectInfoState.Contact) || info.Has(ObjectInfoState.OnWalkable))
            {
                if (hitA) return CylStepSphereUp(t, cyl, a, dA, radsum);
                // ACE passes the foot's displacement here too; the head's own is what its normal compares against.
                if (hitB) return CylSlideSphere(t, cyl, dB, radsum, 1);
                return TransitionState.OK;
            }
            if (info.Has(ObjectInfoState.PathClipped))
                return hitA ? CylCollideWithPoint(t, cyl, a, dA, radsum, 0) : TransitionState.OK;
            if (hitA) return CylLandOn(t, cyl, dA, radsum);
            if (hitB) return CylCollideWithPoint(t, cyl, b, dB, radsum, 1);
            return TransitionState.OK;
        }
        return hitA || hitB ? CylLand(t, cyl, a, dA, radsum) : TransitionState.OK;
    }

    /// <summary>A landing is pending (retail's <c>collide</c> branch): the time back along the step at which the foot clears the top, and rest there.</summary>
    private static TransitionState CylLand(Transition t, Cylinder cyl, Sphere a, Vector3 dA, float radsum)
    {
        var path = t.SpherePath;
        var back = CurrentCenter(path, 0) - a.Center; // from the candidate back to where the step started
        if (MathF.Abs(back.Z) < Eps) return TransitionState.Collided;
        float time = (cyl.Height + a.Radius - dA.Z) / back.Z;
        var offset = back * time;
        var over = offset + dA;
        if (over.X * over.X + over.Y * over.Y > radsum * radsum) return TransitionState.OK; // clear of the top at that height
        float interp = (1 - time) * path.WalkInterp;
        if (interp >= path.WalkInterp || interp < -0.1f) return TransitionState.Collided;
        RestOnTop(t, cyl, interp);
        path.AddOffsetToCheckPos(offset);
        return TransitionState.Adjusted;
    }

    /// <summary>Retail <c>CCylSphere::step_sphere_down</c>: lift the foot onto the top when the lift fits in what is left of the step.</summary>
    private static TransitionState CylStepSphereDown(Transition t, Cylinder cyl, Sphere a, Vector3 dA)
    {
        var path = t.SpherePath;
        float step = path.StepDownAmt * path.WalkInterp;
        if (MathF.Abs(step) < Eps) return TransitionState.Collided;
        float lift = cyl.Height + a.Radius - dA.Z;
        float interp = (1 - lift / step) * path.WalkInterp;
        if (interp >= path.WalkInterp || interp < -0.1f) return TransitionState.Collided;
        RestOnTop(t, cyl, interp);
        path.AddOffsetToCheckPos(new Vector3(0, 0, lift));
        return TransitionState.Adjusted;
    }

    /// <summary>
    /// The top as the contact plane, in the candidate's landblock. It is set with the water flag up, as retail
    /// does (so <see cref="Transition.AdjustOffset"/> does not pre-lift a foot resting on a shape), and marked as a shape's.
    /// </summary>
    private static void RestOnTop(Transition t, Cylinder cyl, float interp)
    {
        var path = t.SpherePath;
        t.CollisionInfo.SetContactPlane(new Plane(Vector3.UnitZ, -(cyl.Low.Z + cyl.Height)), path.CheckPos.Cell, isWater: true, onShape: true);
        path.WalkInterp = interp;
    }

    /// <summary>Retail <c>CCylSphere::step_sphere_up</c>: a top within the step-up height is stepped onto, else the side is slid along.</summary>
    private static TransitionState CylStepSphereUp(Transition t, Cylinder cyl, Sphere a, Vector3 dA, float radsum)
    {
        if (t.ObjectInfo.StepUpHeight < a.Radius + cyl.Height - dA.Z) return CylSlideSphere(t, cyl, dA, radsum, 0);
        var normal = cyl.CollisionNormal(t.SpherePath, dA, radsum, 0);
        if (normal == Vector3.Zero) return TransitionState.Collided;
        // ACE carries this (already global) normal through the object's frame as well; here it is used as it is
        // (the same for an unrotated object).
        return t.StepUp(normal) ? TransitionState.OK : t.StepUpSlide();
    }

    /// <summary>Retail <c>CCylSphere::slide_sphere</c>: slide sphere <paramref name="sphere"/> along the side or the cap it hit.</summary>
    private static TransitionState CylSlideSphere(Transition t, Cylinder cyl, Vector3 disp, float radsum, int sphere)
    {
        var path = t.SpherePath;
        var normal = cyl.CollisionNormal(path, disp, radsum, sphere);
        if (normal == Vector3.Zero) return TransitionState.Collided;
        return t.SlideSphere(normal, path.GlobalCurrCenter[sphere], path.GlobalSphere[sphere].Center);
    }

    /// <summary>Retail <c>CCylSphere::land_on_cylinder</c>: an airborne foot hit arms the landing test of the next attempt.</summary>
    private static TransitionState CylLandOn(Transition t, Cylinder cyl, Vector3 dA, float radsum) =>
        ArmLanding(t, cyl.CollisionNormal(t.SpherePath, dA, radsum, 0));

    /// <summary>
    /// Retail <c>CCylSphere::collide_with_point</c>: without <c>PerfectClip</c>, record the normal and stop; with it,
    /// move the candidate back to where it first touches the side or a cap (retail measures the step from sphere 0's
    /// current centre).
    /// </summary>
    private static TransitionState CylCollideWithPoint(Transition t, Cylinder cyl, Sphere s, Vector3 disp, float radsum, int sphere)
    {
        var path = t.SpherePath;
        var normal = cyl.NormalOfCollision(path, s.Radius, disp, radsum, sphere, out bool definite);
        if (normal == Vector3.Zero) return TransitionState.Collided;
        if (!t.ObjectInfo.Has(ObjectInfoState.PerfectClip)) return CollideAlong(t, normal);

        var curr = CurrentCenter(path, 0);
        var m = s.Center - curr;
        var e = CurrentCenter(path, sphere) - cyl.Low;
        float r = s.Radius, rs = radsum + Eps, time;
        if (!definite || normal.Z != 0)
        {
            if (MathF.Abs(m.Z) < Eps) return TransitionState.Collided;
            if (m.Z > 0)
            {
                time = -(e.Z + r) / m.Z; // rising into the base
                normal = new Vector3(0, 0, -1);
            }
            else
            {
                time = (r + cyl.Height - e.Z) / m.Z; // falling onto the top
                normal = Vector3.UnitZ;
            }
            if (!definite)
            {
                float x = e.X + m.X * time, y = e.Y + m.Y * time;
                if (x * x + y * y >= rs * rs)
                {
                    // Clear of the cap at that height: it is the side that is struck.
                    if (!SideTime(e, m, rs, out time)) return TransitionState.Collided;
                    normal = SideNormal(e, m, time, rs);
                }
            }
        }
        else
        {
            if (!SideTime(e, m, rs, out time) || time < 0 || time > 1) return TransitionState.Collided;
            normal = SideNormal(e, m, time, rs);
        }
        if (!(time >= 0 && time <= 1)) return TransitionState.Collided;
        t.CollisionInfo.SetCollisionNormal(normal);
        path.AddOffsetToCheckPos(curr + m * time - s.Center);
        return TransitionState.Adjusted;
    }

    /// <summary>When the centre, moving by <paramref name="m"/> from <paramref name="e"/> (relative to the axis), is <paramref name="rs"/> from the axis: the entry root, else the exit root.</summary>
    private static bool SideTime(Vector3 e, Vector3 m, float rs, out float time)
    {
        time = 0;
        float a = m.X * m.X + m.Y * m.Y;
        if (a < Eps) return false;
        float b = e.X * m.X + e.Y * m.Y;
        float c = e.X * e.X + e.Y * e.Y - rs * rs;
        float disc = b * b - a * c;
        if (disc < 0) return false;
        float root = MathF.Sqrt(disc);
        time = (-b - root) / a;
        if (time < 0) time = (-b + root) / a;
        return true;
    }

    private static Vector3 SideNormal(Vector3 e, Vector3 m, float time, float rs) =>
        new((e.X + m.X * time) / rs, (e.Y + m.Y * time) / rs, 0);

    /// <summary>The landing half of <c>land_on_cylinder</c> / <c>land_on_sphere</c>: remember the normal, expect ground.</summary>
    private static TransitionState ArmLanding(Transition t, Vector3 normal)
    {
        if (normal == Vector3.Zero) return TransitionState.Collided;
        t.SpherePath.SetCollide(normal);
        t.SpherePath.WalkableAllowance = PhysicsGlobals.LandingZ;
        return TransitionState.Adjusted;
    }

    /// <summary>The plain <c>collide_with_point</c> of both shapes: record the normal (if any) and stop.</summary>
    private static TransitionState CollideAlong(Transition t, Vector3 normal)
    {
        if (normal != Vector3.Zero) t.CollisionInfo.SetCollisionNormal(normal);
        return TransitionState.Collided;
    }

    /// <summary>A placed cylinder in the candidate's landblock frame.</summary>
    private readonly record struct Cylinder(Vector3 Low, float Radius, float Height)
    {
        /// <summary>
        /// Retail <c>CCylSphere::collides_with_sphere</c>: within <paramref name="radsum"/> of the axis, and the
        /// sphere's centre no further than its radius (less ε) below the base or above the top.
        /// </summary>
        public bool Collides(Sphere s, Vector3 disp, float radsum)
        {
            if (disp.X * disp.X + disp.Y * disp.Y > radsum * radsum) return false;
            float half = Height * 0.5f;
            return s.Radius - Eps + half >= MathF.Abs(half - disp.Z);
        }

        /// <summary>
        /// Retail <c>CCylSphere::collision_normal</c>, normalised (zero when degenerate): from the axis towards sphere
        /// <paramref name="sphere"/>'s current centre if that was clear of the side, else up or down the axis —
        /// up when the candidate (<paramref name="checkDisp"/>) is not above the current centre.
        /// </summary>
        /// <summary>
        /// Retail <c>CCylSphere::normal_of_collision</c>: <see cref="CollisionNormal"/>, and whether it is definite —
        /// from the side when the sphere already overlapped the cylinder's height at the start or does not move
        /// vertically; always for a cap.
        /// </summary>
        public Vector3 NormalOfCollision(SpherePath path, float sphereRadius, Vector3 checkDisp, float radsum, int sphere, out bool definite)
        {
            var current = CurrentCenter(path, sphere) - Low;
            if (current.X * current.X + current.Y * current.Y > radsum * radsum)
            {
                float half = Height * 0.5f;
                definite = sphereRadius - Eps + half >= MathF.Abs(half - current.Z) || MathF.Abs(current.Z - checkDisp.Z) <= Eps;
                return CollisionInfo.NormalizeOrZero(new Vector3(current.X, current.Y, 0));
            }
            definite = true;
            return new Vector3(0, 0, checkDisp.Z - current.Z <= 0 ? 1 : -1);
        }

        public Vector3 CollisionNormal(SpherePath path, Vector3 checkDisp, float radsum, int sphere)
        {
            var current = CurrentCenter(path, sphere) - Low;
            if (current.X * current.X + current.Y * current.Y > radsum * radsum)
                return CollisionInfo.NormalizeOrZero(new Vector3(current.X, current.Y, 0));
            return new Vector3(0, 0, checkDisp.Z - current.Z <= 0 ? 1 : -1);
        }
    }

    // ---- CSphere ----

    /// <summary>
    /// Retail <c>CSphere::intersects_sphere</c>: a sphere at <paramref name="center"/>. A creature's sphere (another
    /// body) cannot be stood on: its step-down and landing branches let the mover through.
    /// </summary>
    public static TransitionState SphereIntersectsSphere(Transition t, Vector3 center, float radius, bool isCreature = false)
    {
        var path = t.SpherePath;
        var info = t.ObjectInfo;
        var a = path.GlobalSphere[0];
        var dA = a.Center - center;
        bool two = path.NumSphere > 1;
        var dB = two ? path.GlobalSphere[1].Center - center : default;
        float radsum = a.Radius + radius - Eps;
        bool hitA = dA.LengthSquared() <= radsum * radsum;
        bool hitB = two && dB.LengthSquared() <= radsum * radsum;

        if (path.InsertType == InsertType.Placement || path.ObstructionEthereal)
            return hitA || hitB ? TransitionState.Collided : TransitionState.OK;
        if (path.StepDown) return (hitA || hitB) && !isCreature ? SphereStepSphereDown(t, center, radius, dA, radsum) : TransitionState.OK;
        if (path.CheckWalkable) return hitA || hitB ? TransitionState.Collided : TransitionState.OK;
        if (!path.Collide)
        {
            if (info.Has(ObjectInfoState.Contact) || info.Has(ObjectInfoState.OnWalkable))
            {
                if (hitA) return SphereStepSphereUp(t, center, dA, radsum);
                if (hitB) return SphereSlideSphere(t, center, 1);
                return TransitionState.OK;
            }
            if (info.Has(ObjectInfoState.PathClipped))
                return hitA ? SphereCollideWithPoint(t, center, radius, 0) : TransitionState.OK;
            if (hitA) return SphereLandOn(t, center);
            if (hitB) return SphereCollideWithPoint(t, center, radius, 1);
            return TransitionState.OK;
        }
        return (hitA || hitB) && !isCreature ? SphereLand(t, center, radius, a, dA, radsum) : TransitionState.OK;
    }

    /// <summary>
    /// A landing is pending (retail's <c>collide</c> branch): the time back along the step at which the foot
    /// touches the sphere; rest on the tangent plane there if it is walkable enough.
    /// </summary>
    private static TransitionState SphereLand(Transition t, Vector3 center, float radius, Sphere a, Vector3 dA, float radsum)
    {
        var path = t.SpherePath;
        var back = CurrentCenter(path, 0) - a.Center;
        float rs = radsum + Eps;
        float lenSq = back.LengthSquared();
        if (lenSq < Eps) return TransitionState.Collided;
        float diff = -Vector3.Dot(back, dA);
        float disc = diff * diff - (dA.LengthSquared() - rs * rs) * lenSq;
        if (disc < 0) return TransitionState.OK; // only the head reaches it and the foot's path misses it: nothing to land on
        float time = (diff + MathF.Sqrt(disc)) / lenSq;
        if (time > 1) return TransitionState.Collided; // the step started inside it: the other root lies behind, which retail rejects
        float interp = (1 - time) * path.WalkInterp;
        if (interp >= path.WalkInterp || interp < -0.1f) return TransitionState.Collided;
        var offset = back * time;
        var normal = (dA + offset) / rs;
        if (!(normal.Z > path.WalkableAllowance)) return TransitionState.OK;
        RestOn(t, center, radius, normal, interp);
        path.AddOffsetToCheckPos(offset);
        return TransitionState.Adjusted;
    }

    /// <summary>Retail <c>CSphere::step_sphere_down</c>: lift the foot straight up onto the sphere's surface when the lift fits and the surface there is walkable enough.</summary>
    private static TransitionState SphereStepSphereDown(Transition t, Vector3 center, float radius, Vector3 dA, float radsum)
    {
        var path = t.SpherePath;
        float step = path.StepDownAmt * path.WalkInterp;
        if (MathF.Abs(step) < Eps) return TransitionState.Collided;
        float rs = radsum + Eps;
        float across = dA.X * dA.X + dA.Y * dA.Y;
        if (across >= rs * rs) return TransitionState.Collided; // only the head reaches it: the foot cannot rest on it
        float onSurface = MathF.Sqrt(rs * rs - across); // the foot centre's height over the centre, touching
        float lift = onSurface - dA.Z;
        float interp = (1 - lift / step) * path.WalkInterp;
        if (interp >= path.WalkInterp || interp < -0.1f) return TransitionState.Collided;
        var normal = new Vector3(dA.X, dA.Y, onSurface) / rs;
        if (normal.Z <= path.WalkableAllowance) return TransitionState.OK;
        RestOn(t, center, radius, normal, interp);
        path.AddOffsetToCheckPos(new Vector3(0, 0, lift));
        return TransitionState.Adjusted;
    }

    /// <summary>The sphere's tangent plane at <c>center + normal·radius</c> as the contact plane (water flag up, as for a cylinder's top).</summary>
    private static void RestOn(Transition t, Vector3 center, float radius, Vector3 normal, float interp)
    {
        var path = t.SpherePath;
        var touch = center + normal * radius;
        t.CollisionInfo.SetContactPlane(new Plane(normal, -Vector3.Dot(normal, touch)), path.CheckPos.Cell, isWater: true, onShape: true);
        path.WalkInterp = interp;
    }

    /// <summary>Retail <c>CSphere::step_sphere_up</c>: a top within the step-up height is stepped onto, else the sphere is slid round.</summary>
    private static TransitionState SphereStepSphereUp(Transition t, Vector3 center, Vector3 dA, float radsum)
    {
        if (t.ObjectInfo.StepUpHeight < radsum + Eps - dA.Z) return SphereSlideSphere(t, center, 0);
        // ACE hands step_up the raw offset; it is normalised here like every other collision normal.
        var normal = CollisionInfo.NormalizeOrZero(CurrentCenter(t.SpherePath, 0) - center);
        return t.StepUp(normal) ? TransitionState.OK : t.StepUpSlide();
    }

    /// <summary>Retail <c>CSphere::slide_sphere</c> (the object's form): slide sphere <paramref name="sphere"/> round the centre.</summary>
    private static TransitionState SphereSlideSphere(Transition t, Vector3 center, int sphere)
    {
        var path = t.SpherePath;
        var normal = CollisionInfo.NormalizeOrZero(CurrentCenter(path, sphere) - center);
        if (normal == Vector3.Zero) return TransitionState.Collided;
        return t.SlideSphere(normal, path.GlobalCurrCenter[sphere], path.GlobalSphere[sphere].Center);
    }

    /// <summary>Retail <c>CSphere::land_on_sphere</c>: an airborne foot hit arms the landing test of the next attempt.</summary>
    private static TransitionState SphereLandOn(Transition t, Vector3 center) =>
        ArmLanding(t, CollisionInfo.NormalizeOrZero(CurrentCenter(t.SpherePath, 0) - center));

    /// <summary>
    /// Retail <c>CSphere::collide_with_point</c>: without <c>PerfectClip</c>, record the normal and stop; with it, move
    /// the candidate back along the step to the time the two spheres touch (<see cref="FindTimeOfCollision"/>).
    /// </summary>
    private static TransitionState SphereCollideWithPoint(Transition t, Vector3 center, float radius, int sphere)
    {
        var path = t.SpherePath;
        var curr = CurrentCenter(path, sphere);
        if (!t.ObjectInfo.Has(ObjectInfoState.PerfectClip)) return CollideAlong(t, CollisionInfo.NormalizeOrZero(curr - center));
        var s = path.GlobalSphere[sphere];
        float rs = s.Radius + radius; // retail's radsum + ε
        var m = s.Center - curr;
        float time = FindTimeOfCollision(m, curr - center, rs);
        if (time < Eps || time > 1) return TransitionState.Collided;
        var offset = m * time - m;
        t.CollisionInfo.SetCollisionNormal((s.Center + offset - center) / rs);
        path.AddOffsetToCheckPos(offset);
        return TransitionState.Adjusted;
    }

    /// <summary>
    /// Retail <c>CSphere::find_time_of_collision</c>: when a centre starting <paramref name="start"/> from the other's
    /// and moving by <paramref name="m"/> comes within <paramref name="reach"/> — the entry root, or the exit root when
    /// the entry lies behind; −1 when it starts within reach, does not move, or never comes close enough.
    /// </summary>
    internal static float FindTimeOfCollision(Vector3 m, Vector3 start, float reach)
    {
        float a = m.LengthSquared();
        float b = -Vector3.Dot(start, m);
        float c = start.LengthSquared() - reach * reach;
        float disc = b * b - a * c;
        if (c < Eps || a < Eps || disc < 0) return -1;
        float root = MathF.Sqrt(disc);
        return (b - root < 0 ? b + root : b - root) / a;
    }

    /// <summary>Sphere <paramref name="sphere"/>'s current centre, carried into the candidate's landblock frame.</summary>
    private static Vector3 CurrentCenter(SpherePath path, int sphere) => path.GlobalCurrCenter[sphere] - path.CurToCheckBlockOffset;
}
