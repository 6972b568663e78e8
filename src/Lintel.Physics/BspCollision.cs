using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Bsp;

namespace Lintel.Physics;

/// <summary>
/// Retail <c>BSPTREE::find_collisions</c> and its responses, run in the local space cached by
/// <see cref="SpherePath.CacheLocalSpaceSphere"/> (a cell's or a building part's frame).
/// </summary>
internal static class BspCollision
{
    /// <summary>Retail <c>BSPTREE::find_collisions</c>: the first matching mode wins (placement, walkable probe, step-down, landing, grounded, airborne).</summary>
    /// <remarks>
    /// The landing, grounded and airborne modes are methods of their own: each inlines its BSP descents, whose locals
    /// (the struck polygons among them) make a frame the runtime must zero on entry. Apart, only the calls in those
    /// modes pay for it — not the placement checks and step-downs, which are two calls in three.
    /// </remarks>
    [MethodImpl(SweepCompilation.HotInline)]
    public static TransitionState FindCollisions(Transition t, PhysicsBsp bsp, float scale)
    {
        var path = t.SpherePath;
        var a = path.LocalSpaceSphere[0];
        if (path.InsertType == InsertType.Placement || path.ObstructionEthereal)
        {
            bool centerCheck = !path.BuildingCheck || !path.HitsInteriorCell;
            return bsp.SphereIntersectsSolid(a, centerCheck) || (path.NumSphere > 1 && bsp.SphereIntersectsSolid(path.LocalSpaceSphere[1], centerCheck))
                ? TransitionState.Collided : TransitionState.OK;
        }
        if (path.CheckWalkable)
            return bsp.HitsWalkable(a, path.LocalSpaceZ, path.WalkableAllowance) ? TransitionState.Collided : TransitionState.OK;
        if (path.StepDown) return StepSphereDown(t, bsp, a, scale);
        if (path.Collide) return LandingCollisions(t, bsp, a, scale);
        if (t.ObjectInfo.Has(ObjectInfoState.Contact)) return GroundedCollisions(t, bsp, a);
        return AirborneCollisions(t, bsp, a, scale);
    }

    /// <summary><c>find_collisions</c> with a landing pending (retail <c>path-&gt;collide</c>): rest on the walkable polygon below, if any.</summary>
    private static TransitionState LandingCollisions(Transition t, PhysicsBsp bsp, Sphere a, float scale)
    {
        var path = t.SpherePath;
        var movement = a.Center - path.LocalSpaceCurrCenter[0];
        var moved = a;
        float interp = path.WalkInterp;
        if (bsp.FindWalkable(ref moved, movement, path.LocalSpaceZ, path.WalkableAllowance, ref interp, out var walkable) && walkable != null)
        {
            path.WalkInterp = interp;
            path.AddOffsetToCheckPos(path.LocalSpaceFrame.LocalToGlobalVector(moved.Center - a.Center) * scale);
            SetContactPlaneFrom(t, walkable, scale);
            path.SetWalkable(moved, walkable, path.LocalSpaceZ, path.LocalSpaceFrame, path.LocalSpaceCell, scale);
            return TransitionState.Adjusted;
        }
        return TransitionState.OK;
    }

    /// <summary><c>find_collisions</c> in contact with the ground: the foot steps up what it strikes, the head slides along it.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private static TransitionState GroundedCollisions(Transition t, PhysicsBsp bsp, Sphere a)
    {
        var path = t.SpherePath;
        var movement = a.Center - path.LocalSpaceCurrCenter[0];
        if (bsp.SphereIntersectsPoly(a, movement, out var hitA, out _, out var negA)) return StepSphereUp(t, hitA!.Plane.Normal);
        if (path.NumSphere > 1)
        {
            if (bsp.SphereIntersectsPoly(path.LocalSpaceSphere[1], movement, out var hitB, out _, out var negB)) return SlideSphere(t, hitB!.Plane.Normal);
            if (negB != null) return NegPolyHit(path, negB, stepUp: false);
            if (negA != null) return NegPolyHit(path, negA, stepUp: true);
        }
        return TransitionState.OK;
    }

    /// <summary>
    /// <c>find_collisions</c> in the air: a hit (a negative one counts too) arms the landing test of the next attempt —
    /// or, for a path-clipped mover (the camera, a missile), stops it at the point of contact; only its foot sphere is tested.
    /// </summary>
    private static TransitionState AirborneCollisions(Transition t, PhysicsBsp bsp, Sphere a, float scale)
    {
        var path = t.SpherePath;
        var movement = a.Center - path.LocalSpaceCurrCenter[0];
        bool footHit = bsp.SphereIntersectsPoly(a, movement, out var hit, out _, out var negFoot);
        if (t.ObjectInfo.Has(ObjectInfoState.PathClipped))
            return footHit || negFoot != null ? CollideWithPoint(t, bsp, a, path.LocalSpaceCurrCenter[0], (hit ?? negFoot)!, scale) : TransitionState.OK;
        if (footHit || negFoot != null)
        {
            path.WalkableAllowance = PhysicsGlobals.LandingZ;
            path.SetCollide(path.LocalSpaceFrame.LocalToGlobalVector((hit ?? negFoot)!.Plane.Normal));
            return TransitionState.Adjusted;
        }
        if (path.NumSphere > 1)
        {
            bool headHit = bsp.SphereIntersectsPoly(path.LocalSpaceSphere[1], movement, out var hitHead, out _, out var negHead);
            if (headHit || negHead != null)
            {
                t.CollisionInfo.SetCollisionNormal(path.LocalSpaceFrame.LocalToGlobalVector((hitHead ?? negHead)!.Plane.Normal));
                return TransitionState.Collided;
            }
        }
        return TransitionState.OK;
    }

    /// <summary>Retail <c>BSPTREE::step_sphere_down</c>: probe down by StepDownAmt·WalkInterp for a walkable polygon and rest on it.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private static TransitionState StepSphereDown(Transition t, PhysicsBsp bsp, Sphere a, float scale)
    {
        var path = t.SpherePath;
        var movement = path.LocalSpaceZ * (-(path.StepDownAmt * path.WalkInterp) / scale);
        var moved = a;
        float interp = path.WalkInterp;
        if (!bsp.FindWalkable(ref moved, movement, path.LocalSpaceZ, path.WalkableAllowance, ref interp, out var walkable) || walkable == null)
            return TransitionState.OK;
        path.WalkInterp = interp;
        path.AddOffsetToCheckPos(path.LocalSpaceFrame.LocalToGlobalVector(moved.Center - a.Center) * scale);
        SetContactPlaneFrom(t, walkable, scale);
        path.SetWalkable(moved, walkable, path.LocalSpaceZ, path.LocalSpaceFrame, path.LocalSpaceCell, scale);
        return TransitionState.Adjusted;
    }

    /// <summary>
    /// The polygon's plane, from local space into the candidate's landblock frame, as the contact plane — as retail
    /// computes it (<c>Plane::localtoglobal</c>, then the whole distance times the part's scale): d = s·(d_l − n·o),
    /// with o the part's origin in the candidate's landblock. The plane of the scaled surface is s·d_l − n·o; the two
    /// agree only at scale 1 or with o along the plane. Retail's value is what its sweep lifts a foot against
    /// (<see cref="Transition.AdjustOffset"/>) and restores as the last-known plane, so it is kept, not corrected.
    /// </summary>
    internal static Plane ContactPlaneOf(SpherePath path, Plane local, float scale)
    {
        var n = path.LocalSpaceFrame.LocalToGlobalVector(local.Normal);
        // The frame is landblock-local to the cell that was tested; re-express the plane in the candidate's landblock.
        var origin = path.LocalSpaceFrame.Origin - LandDefs.GetBlockOffset(path.LocalSpaceCell, path.CheckPos.Cell);
        return new Plane(n, (local.D - Vector3.Dot(n, origin)) * scale);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private static void SetContactPlaneFrom(Transition t, PhysicsPolygon polygon, float scale) =>
        t.CollisionInfo.SetContactPlane(ContactPlaneOf(t.SpherePath, polygon.Plane, scale), t.SpherePath.CheckPos.Cell, isWater: false);

    /// <summary>
    /// Retail <c>BSPTREE::collide_with_pt</c>: a path-clipped mover's foot struck <paramref name="hitPoly"/>. Without
    /// PerfectClip it stops (the normal, Collided: the sub-step is rejected). With it, the candidate is moved back to
    /// where it first touches (<see cref="AdjustToPlane"/>) and the sub-step is accepted there (Adjusted); when no
    /// touching point is found it stops short, without a normal.
    /// </summary>
    private static TransitionState CollideWithPoint(Transition t, PhysicsBsp bsp, Sphere check, Vector3 curr, PhysicsPolygon hitPoly, float scale)
    {
        var path = t.SpherePath;
        if (!t.ObjectInfo.Has(ObjectInfoState.PerfectClip))
        {
            t.CollisionInfo.SetCollisionNormal(path.LocalSpaceFrame.LocalToGlobalVector(hitPoly.Plane.Normal));
            return TransitionState.Collided;
        }
        var valid = check;
        if (!AdjustToPlane(bsp, ref valid, curr, ref hitPoly)) return TransitionState.Collided;
        t.CollisionInfo.SetCollisionNormal(path.LocalSpaceFrame.LocalToGlobalVector(hitPoly.Plane.Normal));
        path.AddOffsetToCheckPos(path.LocalSpaceFrame.LocalToGlobalVector(valid.Center - check.Center) * scale);
        return TransitionState.Adjusted;
    }

    private const int AdjustToPlaneRounds = 15;
    private const float AdjustToPlaneTolerance = 0.02f;

    /// <summary>
    /// Retail <c>BSPTREE::adjust_to_plane</c>: the latest time along the step (from <paramref name="curr"/> to the
    /// candidate) at which the sphere touches nothing. First the plane of the struck polygon gives a time directly
    /// (re-aimed at whatever polygon is struck there), then bisection to 2 % of the step; 15 rounds in all.
    /// ACE inverts the first test and reports the converged search as a failure; this follows retail.
    /// </summary>
    internal static bool AdjustToPlane(PhysicsBsp bsp, ref Sphere check, Vector3 curr, ref PhysicsPolygon hitPoly)
    {
        var movement = check.Center - curr;
        float lo = 0, hi = 1;
        int round = 0;
        while (true)
        {
            float time = AdjustSphereToPoly(hitPoly.Plane, check.Radius, curr, movement);
            if (time == 1) break; // the step starts on the plane: search the whole step
            var at = new Sphere(curr + movement * time, check.Radius);
            if (!bsp.SphereIntersectsPoly(at, movement, out var struck, out _))
            {
                lo = time;
                break;
            }
            hi = time;
            hitPoly = struck!;
            if (++round >= AdjustToPlaneRounds) return false;
        }
        for (; round < AdjustToPlaneRounds; round++)
        {
            float mid = (lo + hi) * 0.5f;
            if (bsp.SphereIntersectsPoly(new Sphere(curr + movement * mid, check.Radius), movement, out _, out _)) hi = mid;
            else lo = mid;
            if (hi - lo < AdjustToPlaneTolerance)
            {
                check = new Sphere(curr + movement * lo, check.Radius);
                return true;
            }
        }
        return false;
    }

    /// <summary>
    /// Retail <c>CPolygon::adjust_sphere_to_poly</c>: the time along <paramref name="movement"/> from
    /// <paramref name="curr"/> at which the sphere's centre is one radius in front of the plane (behind it, when the
    /// start is behind); 1 when the start already touches the plane, 0 when the step runs along it.
    /// </summary>
    internal static float AdjustSphereToPoly(Plane plane, float radius, Vector3 curr, Vector3 movement)
    {
        float p = plane.Distance(curr);
        if (MathF.Abs(p) < radius) return 1;
        float m = Vector3.Dot(plane.Normal, movement);
        if (MathF.Abs(m) < PhysicsGlobals.Epsilon) return 0;
        float target = p < 0 ? -radius : radius;
        return (target - p) / m;
    }

    /// <summary>Retail <c>BSPTREE::step_sphere_up</c>.</summary>
    private static TransitionState StepSphereUp(Transition t, Vector3 localNormal)
    {
        var global = t.SpherePath.LocalSpaceFrame.LocalToGlobalVector(localNormal);
        return t.StepUp(global) ? TransitionState.OK : t.StepUpSlide();
    }

    /// <summary>Retail <c>BSPTREE::slide_sphere</c>.</summary>
    private static TransitionState SlideSphere(Transition t, Vector3 localNormal) =>
        t.SlideSphere(t.SpherePath.LocalSpaceFrame.LocalToGlobalVector(localNormal), t.SpherePath.GlobalCurrCenter[0]);

    private static TransitionState NegPolyHit(SpherePath path, PhysicsPolygon polygon, bool stepUp)
    {
        path.SetNegPolyHit(stepUp, path.LocalSpaceFrame.LocalToGlobalVector(polygon.Plane.Normal));
        return TransitionState.OK;
    }

    /// <summary>Retail <c>BSPTREE::placement_insert</c>: push the spheres out of whatever solid they start in (up to 20 rounds).</summary>
    public static TransitionState PlacementInsert(Transition t, PhysicsBsp bsp)
    {
        var path = t.SpherePath;
        var a = path.LocalSpaceSphere[0];
        var b = path.NumSphere > 1 ? path.LocalSpaceSphere[1] : default;
        float rad = a.Radius;
        bool centerCheck = !path.BuildingCheck || !path.HitsInteriorCell;
        for (int i = 0; i < 20; i++)
        {
            if (bsp.SphereIntersectsSolidPoly(a, rad, centerCheck, out bool centerSolid, out var hit))
            {
                if (hit != null)
                {
                    hit.AdjustToPlacementPoly(ref a, ref b, rad, centerSolid, centerCheck);
                    continue;
                }
            }
            else if (path.NumSphere < 2)
            {
                return Placed(path, a, i);
            }
            else if (bsp.SphereIntersectsSolidPoly(b, rad, centerCheck, out centerSolid, out hit))
            {
                if (hit != null)
                {
                    hit.AdjustToPlacementPoly(ref b, ref a, rad, centerSolid, centerCheck);
                    continue;
                }
            }
            else return Placed(path, a, i);
            rad *= 2;
        }
        return TransitionState.Collided;
    }

    private static TransitionState Placed(SpherePath path, Sphere a, int round)
    {
        if (round == 0) return TransitionState.OK;
        path.AddOffsetToCheckPos(path.LocalSpaceFrame.LocalToGlobalVector(a.Center - path.LocalSpaceSphere[0].Center));
        return TransitionState.Adjusted;
    }
}
