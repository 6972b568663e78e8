using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>Per-cell collision dispatch (retail <c>find_collisions</c> of each cell type).</summary>
internal static class CellCollisions
{
    [MethodImpl(SweepCompilation.HotInline)]
    public static TransitionState FindCollisions(Transition t, ObjCell cell) => cell switch
    {
        EnvCell env => FindEnvCellCollisions(t, env),
        LandCell land => FindLandCellCollisions(t, land),
        _ => TransitionState.Invalid,
    };

    /// <summary>Retail <c>CEnvCell::find_collisions</c>: the cell's own geometry, then the objects in it.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private static TransitionState FindEnvCellCollisions(Transition t, EnvCell cell)
    {
        var state = FindEnvCollisions(t, cell);
        if (state == TransitionState.OK) state = FindStaticCollisions(t, cell.StaticPartArray, cell.StaticShapeArray, cell.Id);
        return state == TransitionState.OK ? FindBodyCollisions(t, cell.Id) : state;
    }

    /// <summary>
    /// Retail <c>CObjCell::find_obj_collisions</c> for the moving objects shadowed into a cell: each other body, by
    /// retail <c>CPhysicsObj::FindObjCollisions</c>, skipping the mover itself. Not on initial placement.
    /// </summary>
    private static TransitionState FindBodyCollisions(Transition t, CellId cell)
    {
        if (t.Shadows is not { } shadows || t.SpherePath.InsertType == InsertType.InitialPlacement) return TransitionState.OK;
        var bodies = shadows.BodiesIn(cell);
        for (int i = bodies.Count - 1; i >= 0; i--) // retail walks the shadow list from its end
        {
            var other = bodies[i];
            if (ReferenceEquals(other, t.Mover) || other.Cell == null) continue;
            t.Crowd?.Meet(other);
            var state = FindObjCollisions(t, other);
            if (state != TransitionState.OK) return state;
        }
        return TransitionState.OK;
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::FindObjCollisions</c>: one other body against the mover, in retail's order — an
    /// ethereal target that ignores collisions is skipped; the camera passes through creatures; an ethereal pair
    /// (either side, unless the target is static) only overlaps and never blocks; players pass through players
    /// (unless both are PK, both PK-lite, or one is impenetrable); missiles are ignored by everyone, and a targeted
    /// missile flies through every creature but its target; a creature's spheres cannot be stood on.
    /// </summary>
    private static TransitionState FindObjCollisions(Transition t, PhysicsBody other)
    {
        var path = t.SpherePath;
        var info = t.ObjectInfo;
        var ts = other.State;
        if ((ts & (PhysicsState.Ethereal | PhysicsState.IgnoreCollisions)) == (PhysicsState.Ethereal | PhysicsState.IgnoreCollisions)) return TransitionState.OK;
        bool creature = (other.Kind & ObjectKind.Creature) != 0;
        if (creature && info.Has(ObjectInfoState.IsViewer)) return TransitionState.OK;
        bool isStatic = (ts & PhysicsState.Static) != 0;
        bool ethereal = (ts & PhysicsState.Ethereal) != 0 || (info.Ethereal && !isStatic);
        if (ethereal && path.StepDown) return TransitionState.OK;
        if (PlayersPassThrough(info, other.Kind) || info.MissileIgnore(other)) return TransitionState.OK;
        bool isCreature = creature || (ts & PhysicsState.Missile) != 0;

        path.ObstructionEthereal = ethereal;
        t.CollisionInfo.SetSource(ImpactKind.Body, other);
        var toCandidate = LandDefs.GetBlockOffset(path.CheckPos.Cell, other.Position.Cell);
        var spheres = other.Shape.Spheres;
        var state = TransitionState.OK;
        for (int k = 0; k < spheres.Length && state == TransitionState.OK; k++)
        {
            var center = other.Position.Frame.LocalToGlobal(spheres[k].Center) + toCandidate;
            state = ShapeCollision.SphereIntersectsSphere(t, center, spheres[k].Radius, isCreature);
        }
        if (state != TransitionState.OK && !path.StepDown)
        {
            if (isStatic)
            {
                if (!info.Has(ObjectInfoState.Contact)) t.CollisionInfo.CollidedWithEnvironment = true;
            }
            else if (ethereal || (isCreature && info.Has(ObjectInfoState.IgnoreCreatures)))
            {
                // Retail records the overlap (for collision reports) but does not let it block.
                state = TransitionState.OK;
                t.CollisionInfo.CollisionNormalValid = false;
            }
        }
        path.ObstructionEthereal = false;
        return state;
    }

    /// <summary>The PK exemption of retail <c>FindObjCollisions</c>: two players pass through each other unless both are PK, both PK-lite, or either is impenetrable.</summary>
    private static bool PlayersPassThrough(ObjectInfo mover, ObjectKind target)
    {
        if ((target & ObjectKind.Player) == 0 || !mover.Has(ObjectInfoState.IsPlayer)) return false;
        if (mover.Has(ObjectInfoState.IsImpenetrable) || (target & ObjectKind.Impenetrable) != 0) return false;
        if (mover.Has(ObjectInfoState.IsPK) && (target & ObjectKind.PK) != 0) return false;
        return !(mover.Has(ObjectInfoState.IsPKLite) && (target & ObjectKind.PKLite) != 0);
    }

    /// <summary>Retail <c>CEnvCell::find_env_collisions</c>: the cell's physics BSP in cell space.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private static TransitionState FindEnvCollisions(Transition t, EnvCell cell)
    {
        var path = t.SpherePath;
        path.ObstructionEthereal = false;
        t.CollisionInfo.SetSource(ImpactKind.CellGeometry);
        path.CacheLocalSpaceSphere(cell.Frame, cell.Id, 1);
        var bsp = cell.Structure.PhysicsBsp;
        var state = path.InsertType == InsertType.InitialPlacement ? BspCollision.PlacementInsert(t, bsp) : BspCollision.FindCollisions(t, bsp, 1);
        if (state != TransitionState.OK && !t.ObjectInfo.Has(ObjectInfoState.Contact)) t.CollisionInfo.CollidedWithEnvironment = true;
        return state;
    }

    /// <summary>
    /// Retail <c>CObjCell::find_obj_collisions</c> for the static objects shadowed into a cell: each part's
    /// physics BSP (<c>CPhysicsPart::find_obj_collisions</c>), then the shapes of the objects without one
    /// (<c>CCylSphere::intersects_sphere</c> / <c>CSphere::intersects_sphere</c>); frames are in
    /// <paramref name="cell"/>'s landblock. Objects are not collided on initial placement.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private static TransitionState FindStaticCollisions(Transition t, StaticPart[] parts, StaticShape[] shapes, CellId cell)
    {
        if ((parts.Length == 0 && shapes.Length == 0) || t.SpherePath.InsertType == InsertType.InitialPlacement) return TransitionState.OK;
        t.CollisionInfo.SetSource(ImpactKind.StaticObject);
        for (int i = 0; i < parts.Length; i++)
        {
            var part = parts[i];
            var state = FindPartCollisions(t, part.Bsp, part.Frame, cell, part.Scale);
            if (state != TransitionState.OK) return StaticHit(t, state);
        }
        for (int i = 0; i < shapes.Length; i++)
        {
            var shape = shapes[i];
            // Into the candidate's landblock, where the sweep's spheres are (a step up may have moved the candidate on).
            var center = shape.PlacedCenter + LandDefs.GetBlockOffset(t.SpherePath.CheckPos.Cell, cell);
            var state = shape.Kind == StaticShapeKind.CylSphere
                ? ShapeCollision.CylSphereIntersectsSphere(t, center, shape.PlacedRadius, shape.PlacedHeight)
                : ShapeCollision.SphereIntersectsSphere(t, center, shape.PlacedRadius);
            if (state != TransitionState.OK) return StaticHit(t, state);
        }
        return TransitionState.OK;
    }

    /// <summary>Retail <c>CPhysicsObj::FindObjCollisions_Inner</c> for a static object: a hit counts as the environment.</summary>
    private static TransitionState StaticHit(Transition t, TransitionState state)
    {
        if (!t.SpherePath.StepDown && !t.ObjectInfo.Has(ObjectInfoState.Contact)) t.CollisionInfo.CollidedWithEnvironment = true;
        return state;
    }

    /// <summary>
    /// Retail <c>CGfxObj::find_obj_collisions</c>: a part's physics BSP in the part's frame, tested only when a
    /// sphere reaches the tree's bounding sphere.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    private static TransitionState FindPartCollisions(Transition t, PhysicsBsp bsp, AFrame frame, CellId frameCell, float scale)
    {
        var path = t.SpherePath;
        path.CacheLocalSpaceSphere(frame, frameCell, scale);
        var bound = bsp.BoundingSphere;
        for (int i = 0; i < path.NumSphere; i++)
        {
            var s = path.LocalSpaceSphere[i];
            float r = s.Radius + bound.Radius;
            if (Vector3.DistanceSquared(s.Center, bound.Center) - r * r < PhysicsGlobals.Epsilon)
                return path.InsertType == InsertType.InitialPlacement ? BspCollision.PlacementInsert(t, bsp) : BspCollision.FindCollisions(t, bsp, scale);
        }
        return TransitionState.OK;
    }

    /// <summary>Retail <c>CLandCell::find_collisions</c>: the terrain triangle under the foot, the building shell, then the static objects over the cell.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private static TransitionState FindLandCellCollisions(Transition t, LandCell cell)
    {
        var state = FindTerrainCollisions(t, cell);
        if (state == TransitionState.OK && cell.Building is { } building) state = FindBuildingCollisions(t, cell, building);
        if (state == TransitionState.OK) state = FindStaticCollisions(t, cell.StaticPartArray, cell.StaticShapeArray, cell.Id);
        if (state == TransitionState.OK) state = FindBodyCollisions(t, cell.Id);
        return state;
    }

    /// <summary>Retail <c>CLandCell::find_env_collisions</c>: only the triangle directly under sphere 0's low point counts, less the water depth there.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private static TransitionState FindTerrainCollisions(Transition t, LandCell cell)
    {
        var path = t.SpherePath;
        var toCell = LandDefs.GetBlockOffset(path.CheckPos.Cell, cell.Id);
        var low = path.GlobalLowPoint - toCell;
        // Lintel (issue 14, found by the soak): LandDefs.AdjustToOutside keeps a point less than ε outside a land cell
        // in that cell, so such a point must meet this cell's terrain. Retail's world has no edge there — the next
        // landblock's triangle takes it — but where that landblock is missing a body hovering ε past the edge had no
        // ground at all and fell through the world. Clamp within ε into the square.
        float x0 = cell.Id.LandCellX * LandDefs.CellLength, y0 = cell.Id.LandCellY * LandDefs.CellLength;
        if (low.X < x0 && low.X > x0 - Geometry.Epsilon) low.X = x0;
        else if (low.X > x0 + LandDefs.CellLength && low.X < x0 + LandDefs.CellLength + Geometry.Epsilon) low.X = x0 + LandDefs.CellLength;
        if (low.Y < y0 && low.Y > y0 - Geometry.Epsilon) low.Y = y0;
        else if (low.Y > y0 + LandDefs.CellLength && low.Y < y0 + LandDefs.CellLength + Geometry.Epsilon) low.Y = y0 + LandDefs.CellLength;
        Plane plane;
        if (cell.First.PointInPoly2D(low.X, low.Y)) plane = cell.First.Plane;
        else if (cell.Second.PointInPoly2D(low.X, low.Y)) plane = cell.Second.Plane;
        else return TransitionState.OK;
        // Retail: a flooded landblock cannot be entered (except by the camera or a missile); water lets a body sink.
        var water = cell.Water;
        if (water.BlockFlooded && !t.ObjectInfo.Has(ObjectInfoState.IsViewer) && !t.ObjectInfo.Has(ObjectInfoState.PathClipped))
            return TransitionState.Collided;
        var sphere = new Sphere(path.GlobalSphere[0].Center - toCell, path.GlobalSphere[0].Radius);
        t.CollisionInfo.SetSource(ImpactKind.Terrain);
        // The camera, and any perfect-clip query (retail sets PerfectClip only for the camera), backs out along its step.
        if (t.ObjectInfo.Has(ObjectInfoState.IsViewer) || t.ObjectInfo.Has(ObjectInfoState.PerfectClip))
            return ValidateWalkableViewer(t, sphere, path.GlobalCurrCenter[0] - LandDefs.GetBlockOffset(path.CurPos.Cell, cell.Id), plane);
        return ValidateWalkable(t, sphere, plane, isWater: water.Type != Lintel.World.Terrain.WaterType.NotWater, waterDepth: water.DepthAt(low.X, low.Y), cell.Id);
    }

    /// <summary>
    /// Retail <c>OBJECTINFO::validate_walkable</c> (non-viewer): a vertical correction of the sphere's lowest point
    /// onto the terrain plane.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private static TransitionState ValidateWalkable(Transition t, Sphere sphere, Plane plane, bool isWater, float waterDepth, CellId landCell)
    {
        var path = t.SpherePath;
        var ci = t.CollisionInfo;
        var info = t.ObjectInfo;
        float dist = plane.Distance(sphere.Center - new Vector3(0, 0, sphere.Radius)) + waterDepth;
        bool mayRest = path.StepDown || !info.Has(ObjectInfoState.OnWalkable) || ObjectInfo.IsValidWalkable(plane.Normal);
        if (dist >= -PhysicsGlobals.Epsilon)
        {
            if (dist > PhysicsGlobals.Epsilon) return TransitionState.OK; // airborne over this cell
            if (mayRest) ci.SetContactPlane(plane, landCell, isWater);
            if (!info.Has(ObjectInfoState.Contact) && !path.StepDown)
            {
                ci.SetCollisionNormal(plane.Normal);
                ci.CollidedWithEnvironment = true;
            }
            return TransitionState.OK;
        }
        if (path.CheckWalkable) return TransitionState.Collided; // ground found
        float z = dist / plane.Normal.Z;
        if (mayRest)
        {
            ci.SetContactPlane(plane, landCell, isWater);
            if (path.StepDown)
            {
                float interp = (1 + z / (path.StepDownAmt * path.WalkInterp)) * path.WalkInterp;
                if (interp >= path.WalkInterp || interp < -0.1f) return TransitionState.Collided;
                path.WalkInterp = interp;
            }
            path.AddOffsetToCheckPos(new Vector3(0, 0, -z));
        }
        if (!info.Has(ObjectInfoState.Contact) && !path.StepDown)
        {
            ci.SetCollisionNormal(plane.Normal);
            ci.CollidedWithEnvironment = true;
        }
        return TransitionState.Adjusted;
    }

    /// <summary>
    /// Retail <c>OBJECTINFO::validate_walkable</c>, the viewer's branch: a camera sphere sunk into the terrain is
    /// moved back along its sub-step to where it touches (Adjusted) — unless the sweep began indoors and the
    /// contact lies outside this sub-step (a triangle under a floor or basement that the camera never really crosses).
    /// No contact plane is ever set: the camera never stands on anything.
    /// </summary>
    private static TransitionState ValidateWalkableViewer(Transition t, Sphere sphere, Vector3 currCenter, Plane plane)
    {
        var path = t.SpherePath;
        float dist = plane.Distance(sphere.Center) - sphere.Radius;
        if (dist > -PhysicsGlobals.Epsilon) return TransitionState.OK;
        var move = sphere.Center - currCenter;
        float into = Vector3.Dot(move, plane.Normal);
        float time = dist / into;
        bool outdoorStart = !path.HasBeginPos || path.BeginCell == null || path.BeginCell.Id.IsOutdoor;
        if (!(time > 0 && time <= 1) && !outdoorStart) return TransitionState.OK;
        var ci = t.CollisionInfo;
        ci.SetCollisionNormal(plane.Normal);
        ci.CollidedWithEnvironment = true;
        // A step that does not run into the plane cannot be backed out of it (retail would move by an infinite
        // time here): refuse the step instead, so the camera stays at the last clear point.
        if (!(into < -PhysicsGlobals.Epsilon) || !float.IsFinite(time)) return TransitionState.Collided;
        path.AddOffsetToCheckPos(move * -time);
        return TransitionState.Adjusted;
    }

    /// <summary>Retail <c>CBuildingObj::find_building_collisions</c>: the shell's physics BSP in the building's frame.</summary>
    private static TransitionState FindBuildingCollisions(Transition t, LandCell cell, Building building)
    {
        var bsp = building.Model.PhysicsBsp;
        if (bsp == null) return TransitionState.OK;
        var path = t.SpherePath;
        t.CollisionInfo.SetSource(ImpactKind.BuildingShell);
        path.BuildingCheck = true;
        var state = FindPartCollisions(t, bsp, building.ShellFrame, cell.Id, building.Model.Scale);
        path.BuildingCheck = false;
        if (state != TransitionState.OK && !t.ObjectInfo.Has(ObjectInfoState.Contact)) t.CollisionInfo.CollidedWithEnvironment = true;
        return state;
    }
}
