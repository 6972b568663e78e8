using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// Retail <c>CTransition</c>: one movement sweep from the object's position to a requested one, in sub-steps
/// of at most one foot-sphere radius, colliding against every cell in the cell array and carrying the cell
/// membership latch (<see cref="SpherePath.CurCell"/>) through the sweep. Reused between ticks: no allocation
/// per transition once warm.
/// </summary>
internal sealed class Transition
{
    public Transition(CellGraph graph)
    {
        Discovery = new CellDiscovery(graph);
    }

    public ObjectInfo ObjectInfo { get; } = new();
    public SpherePath SpherePath { get; } = new();
    public CollisionInfo CollisionInfo { get; } = new();
    public CellArray CellArray { get; } = new();
    public CellDiscovery Discovery { get; }

    /// <summary>The moving objects to collide with (retail shadow lists), or null for the world alone.</summary>
    public ObjectShadows? Shadows { get; set; }

    /// <summary>The body being moved, skipped among the shadows (retail: the object itself).</summary>
    public PhysicsBody? Mover { get; set; }

    /// <summary>
    /// The crowd worker this transition steps bodies for, or null outside a crowd: the sweep only reports to it the
    /// bodies it meets (<see cref="CrowdWorker.Meet"/>); what that means for the schedule is the crowd's business.
    /// </summary>
    internal CrowdWorker? Crowd;

    /// <summary>Number of sub-steps the last <see cref="FindTransitionalPosition"/> ran (for diagnostics and benchmarks).</summary>
    public int StepsTaken { get; private set; }

    /// <summary>
    /// The candidate position as the last sub-step's collision left it, before <see cref="ValidateTransition"/>
    /// accepted or reset it (of the last <see cref="FindTransitionalPosition"/>; placement does not set it). On a blocked sub-step it is the pushed-back candidate, which membership never sees
    /// (the reset discards it); walk captures record it as <c>probe</c> so a push-back can be inspected.
    /// </summary>
    public Position FinalCheckPos { get; private set; }

    // ---- set-up ----

    [MethodImpl(SweepCompilation.HotInline)]
    public void Init(ObjectInfoState state, float scale, float stepUpHeight, float stepDownHeight, bool hasGravity)
    {
        ObjectInfo.State = state;
        ObjectInfo.Scale = scale;
        ObjectInfo.StepUpHeight = stepUpHeight * scale;
        ObjectInfo.StepDownHeight = stepDownHeight * scale;
        ObjectInfo.HasGravity = hasGravity;
        ObjectInfo.StepDown = true;
        ObjectInfo.VelocityStopped = false;
        ObjectInfo.Ethereal = ObjectInfo.IsMissile = false;
        ObjectInfo.Target = null;
        CollisionInfo.Reset();
        CellArray.Clear();
        CellArray.DoNotLoadCells = true;
    }

    /// <summary>Retail <c>init_contact_plane</c>: both the current and last-known planes.</summary>
    public void InitContactPlane(CellId cell, Plane plane, bool isWater, bool onShape)
    {
        InitLastKnownContactPlane(cell, plane, isWater, onShape);
        CollisionInfo.SetContactPlane(plane, cell, isWater, onShape);
    }

    [MethodImpl(SweepCompilation.Hot)]
    public void InitLastKnownContactPlane(CellId cell, Plane plane, bool isWater, bool onShape)
    {
        CollisionInfo.LastKnownContactPlaneValid = true;
        CollisionInfo.LastKnownContactPlane = plane;
        CollisionInfo.LastKnownContactPlaneCellId = cell;
        CollisionInfo.LastKnownContactPlaneIsWater = isWater;
        CollisionInfo.LastKnownContactPlaneOnShape = onShape;
    }

    public void InitSlidingNormal(Vector3 normal)
    {
        CollisionInfo.SlidingNormalValid = true;
        CollisionInfo.SlidingNormal = CollisionInfo.NormalizeOrZero(normal);
    }

    // ---- the sweep ----

    /// <summary>Retail <c>find_valid_position</c>.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool FindValidPosition() =>
        SpherePath.InsertType == InsertType.Transition ? FindTransitionalPosition() : FindPlacementPosition();

    /// <summary>Retail <c>calc_num_steps</c>: every sub-step moves at most one foot-sphere radius.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private void CalcNumSteps(out Vector3 offset, out Vector3 offsetPerStep, out int numSteps)
    {
        var path = SpherePath;
        offset = path.BeginPos.OffsetTo(path.EndPos);
        float dist = offset.Length();
        float step = dist / path.LocalSphere[0].Radius;
        if (ObjectInfo.Has(ObjectInfoState.IsViewer))
        {
            if (dist <= PhysicsGlobals.Epsilon)
            {
                offsetPerStep = Vector3.Zero;
                numSteps = 0;
            }
            else
            {
                offsetPerStep = offset / step;
                numSteps = (int)MathF.Floor(step) + 1;
            }
            return;
        }
        if (step > 1)
        {
            numSteps = (int)MathF.Ceiling(step);
            offsetPerStep = offset / numSteps;
        }
        else if (offset != Vector3.Zero)
        {
            offsetPerStep = offset;
            numSteps = 1;
        }
        else
        {
            offsetPerStep = Vector3.Zero;
            numSteps = 0;
        }
    }

    /// <summary>Retail <c>CTransition::find_transitional_position</c>: the sub-step loop.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    public bool FindTransitionalPosition()
    {
        var path = SpherePath;
        StepsTaken = 0;
        FinalCheckPos = path.CurPos; // no stale probe from an earlier sweep, whichever way this one ends
        if (path.BeginCell == null) return false;
        CalcNumSteps(out var offset, out var offsetPerStep, out int numSteps);
        // Lintel's bound on a runaway request (retail has none); the camera's boom is never refused (retail too).
        if (numSteps > PhysicsGlobals.MaxSubSteps && !ObjectInfo.Has(ObjectInfoState.IsViewer)) return false;
        bool freeRotate = ObjectInfo.Has(ObjectInfoState.FreeRotate);
        if (freeRotate) path.CurPos = path.CurPos with { Frame = path.CurPos.Frame with { Orientation = path.EndPos.Frame.Orientation } };
        path.SetCheckPos(path.CurPos, path.CurCell);

        if (numSteps <= 0)
        {
            if (!freeRotate) path.CurPos = path.CurPos with { Frame = path.CurPos.Frame with { Orientation = path.EndPos.Frame.Orientation } };
            path.CellArrayValid = true;
            path.HitsInteriorCell = false;
            Discovery.FindCellList(CellArray, path.CheckPos, path.NumSphere, path.GlobalSphere, path, pick: false);
            return true;
        }

        var state = TransitionState.OK;
        for (int step = 0; step < numSteps; step++)
        {
            if (ObjectInfo.Has(ObjectInfoState.IsViewer) && step == numSteps - 1)
            {
                float len = offset.Length();
                if (len > PhysicsGlobals.Epsilon) offsetPerStep = offset * (len - path.LocalSphere[0].Radius * step) / len;
            }
            path.GlobalOffset = AdjustOffset(offsetPerStep);
            if (!ObjectInfo.Has(ObjectInfoState.IsViewer) && path.GlobalOffset.LengthSquared() < PhysicsGlobals.EpsilonSq)
                return step != 0 && state == TransitionState.OK; // fully blocked: keep what was already made
            if (!freeRotate)
            {
                var q = Quaternion.Slerp(path.BeginPos.Frame.Orientation, path.EndPos.Frame.Orientation, (float)(step + 1) / numSteps);
                path.CheckPos = path.CheckPos with { Frame = path.CheckPos.Frame with { Orientation = q } };
            }
            CollisionInfo.SlidingNormalValid = false;
            CollisionInfo.ClearContactPlane();
            StepsTaken++;

            if (path.InsertType != InsertType.Transition)
            {
                state = ValidatePlacementTransition(TransitionalInsert(PhysicsGlobals.InsertAttempts));
                if (state == TransitionState.OK) return true;
                if (!path.PlacementAllowsSliding) return false;
                path.AddOffsetToCheckPos(path.GlobalOffset);
            }
            else
            {
                path.AddOffsetToCheckPos(path.GlobalOffset);
                var inserted = TransitionalInsert(PhysicsGlobals.InsertAttempts);
                FinalCheckPos = path.CheckPos;
                state = ValidateTransition(inserted);
                if (CollisionInfo.FramesStationaryFall > 0) break;
            }
            if (CollisionInfo.CollisionNormalValid && ObjectInfo.Has(ObjectInfoState.PathClipped)) break;
        }
        return state == TransitionState.OK;
    }

    /// <summary>Retail <c>CTransition::adjust_offset</c>: shape a sub-step by the remembered wall and the ground plane, and pre-lift a sunk foot.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public Vector3 AdjustOffset(Vector3 offset)
    {
        var ci = CollisionInfo;
        bool slide = false;
        if (ci.SlidingNormalValid)
        {
            if (Vector3.Dot(offset, ci.SlidingNormal) < 0) slide = true;
            else ci.SlidingNormalValid = false;
        }
        if (!ci.ContactPlaneValid)
        {
            if (slide) offset -= ci.SlidingNormal * Vector3.Dot(offset, ci.SlidingNormal);
            return offset;
        }
        var n = ci.ContactPlane.Normal;
        if (slide)
        {
            var crease = Vector3.Cross(n, ci.SlidingNormal);
            float len = crease.Length();
            offset = len < PhysicsGlobals.Epsilon ? Vector3.Zero : Vector3.Dot(crease / len, offset) * (crease / len);
        }
        else
        {
            float into = Vector3.Dot(offset, n);
            if (into <= 0) offset -= n * into;
            else if (MathF.Abs(n.Z) > PhysicsGlobals.Epsilon) offset.Z = -(offset.X * n.X + offset.Y * n.Y) / n.Z; // snap to plane
        }
        if (ci.ContactPlaneCellId == CellId.None || ci.ContactPlaneIsWater) return offset;

        var sphere = SpherePath.GlobalSphere[0];
        var toPlane = LandDefs.GetBlockOffset(SpherePath.CheckPos.Cell, ci.ContactPlaneCellId);
        float dist = ci.ContactPlane.Distance(sphere.Center - toPlane);
        if (dist >= sphere.Radius - PhysicsGlobals.Epsilon) return offset;
        float z = (sphere.Radius - dist) / n.Z;
        if (sphere.Radius > MathF.Abs(z)) SpherePath.AddOffsetToCheckPos(new Vector3(0, 0, z));
        return offset;
    }

    /// <summary>Retail <c>CTransition::transitional_insert</c>: resolve one candidate, with landing, negative hits and keep-grounded step-down.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    public TransitionState TransitionalInsert(int attempts)
    {
        var path = SpherePath;
        if (path.CheckCell == null) return TransitionState.OK;
        if (attempts <= 0) return TransitionState.Invalid;
        var state = TransitionState.Invalid;
        for (int i = 0; i < attempts; i++)
        {
            state = InsertIntoCell(path.CheckCell, attempts);
            switch (state)
            {
                case TransitionState.OK:
                    state = CheckOtherCells(path.CheckCell);
                    if (state != TransitionState.OK) path.NegPolyHit = false;
                    if (state == TransitionState.Collided) return state;
                    break;
                case TransitionState.Collided:
                    return state;
                case TransitionState.Adjusted:
                    path.NegPolyHit = false;
                    break;
                case TransitionState.Slid:
                    CollisionInfo.ClearContactPlane();
                    path.NegPolyHit = false;
                    break;
            }
            if (state != TransitionState.OK) continue;

            if (path.Collide)
            {
                // A landing is pending from an airborne hit: accept it only onto walkable ground that is clear.
                bool reset = false;
                path.Collide = false;
                if (CollisionInfo.ContactPlaneValid && CheckWalkable(PhysicsGlobals.LandingZ))
                {
                    path.Backup = path.InsertType;
                    path.InsertType = InsertType.Placement;
                    state = TransitionalInsert(attempts);
                    path.InsertType = path.Backup;
                    if (state != TransitionState.OK)
                    {
                        state = TransitionState.OK;
                        reset = true;
                    }
                }
                else reset = true;
                path.Walkable = null;
                if (!reset) return state;
                path.RestoreCheckPos();
                CollisionInfo.ClearContactPlane();
                if (CollisionInfo.LastKnownContactPlaneValid)
                {
                    CollisionInfo.LastKnownContactPlaneValid = false;
                    ObjectInfo.StopVelocity();
                }
                else CollisionInfo.SetCollisionNormal(path.StepUpNormal);
                return TransitionState.Collided;
            }

            if (path.NegPolyHit && !path.StepDown && !path.StepUp)
            {
                path.NegPolyHit = false;
                if (path.NegStepUp)
                {
                    if (!StepUp(path.NegCollisionNormal)) state = StepUpSlide();
                }
                else state = SlideSphere(path.NegCollisionNormal, path.GlobalCurrCenter[0]);
                continue;
            }

            if (CollisionInfo.ContactPlaneValid || !ObjectInfo.Has(ObjectInfoState.Contact) || path.StepDown || path.CheckCell == null || !ObjectInfo.StepDown)
                return TransitionState.OK;

            // Keep-grounded: the object was on the ground and this candidate lost it; probe down.
            float zVal = PhysicsGlobals.LandingZ, height = PhysicsGlobals.SmallStep;
            if (ObjectInfo.Has(ObjectInfoState.OnWalkable))
            {
                zVal = ObjectInfo.WalkableZ;
                height = ObjectInfo.StepDownHeight;
            }
            path.WalkableAllowance = zVal;
            path.SaveCheckPos();
            float diameter = path.GlobalSphere[0].Radius * 2;
            if (path.NumSphere < 2 && diameter < height) height = path.GlobalSphere[0].Radius * 0.5f;
            if (diameter >= height)
            {
                if (StepDown(height, zVal))
                {
                    path.Walkable = null;
                    return TransitionState.OK;
                }
            }
            else
            {
                height *= 0.5f; // one full step or two half steps, never three
                if (StepDown(height, zVal) || StepDown(height, zVal))
                {
                    path.Walkable = null;
                    return TransitionState.OK;
                }
            }
            if (EdgeSlide(ref state, height, zVal)) return state;
        }
        return state;
    }

    /// <summary>Retail <c>CTransition::insert_into_cell</c>.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public TransitionState InsertIntoCell(ObjCell? cell, int attempts)
    {
        if (cell == null) return TransitionState.Collided;
        var state = TransitionState.OK;
        for (int i = 0; i < attempts; i++)
        {
            state = CellCollisions.FindCollisions(this, cell);
            if (state is TransitionState.OK or TransitionState.Collided) return state;
            if (state == TransitionState.Slid) CollisionInfo.ClearContactPlane();
        }
        return state;
    }

    /// <summary>
    /// Retail <c>CTransition::check_other_cells</c>: collide against every other cell of the array, then retarget
    /// the candidate to the containing cell — this is where a sweep crosses into a new cell. With no containing
    /// cell the object has left the indoor graph: adjust to the outdoor cell under it.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public TransitionState CheckOtherCells(ObjCell? current)
    {
        var path = SpherePath;
        path.CellArrayValid = true;
        path.HitsInteriorCell = false;
        var containing = Discovery.FindCellList(CellArray, path.CheckPos, path.NumSphere, path.GlobalSphere, path, pick: true);
        var picked = path.CheckPos;
        for (int i = 0; i < CellArray.Count; i++)
        {
            var cell = CellArray[i];
            if (current != null && cell.Id == current.Id) continue;
            var result = CellCollisions.FindCollisions(this, cell);
            switch (result)
            {
                case TransitionState.Slid:
                    CollisionInfo.ClearContactPlane();
                    return result;
                case TransitionState.Collided:
                case TransitionState.Adjusted:
                    return result;
            }
        }
        // Lintel (issue 22, found by the soak on the hostile world): a step up onto another cell's polygon (its
        // step_sphere_up, inside that cell's find_collisions above) moves the candidate and has already retargeted it in
        // its own transitional insert. Retail (and ACE) then overwrite that cell with the pick made before the step: a
        // body stepping sideways off the cellar ramp onto the floor above the hatch stood on that floor in the cellar.
        if (path.CheckPos != picked) return TransitionState.OK;
        path.CheckCell = containing;
        if (containing != null)
        {
            path.AdjustCheckPos(containing.Id);
            return LeftTheInterior(current, containing);
        }
        if (path.StepDown) return TransitionState.Collided;

        // Retail adjusts interior ids to the surrounding land cell as well (ACE only outdoor ones).
        var id = path.CheckPos.Cell;
        var origin = path.CheckPos.Frame.Origin;
        if (!LandDefs.AdjustToOutside(ref id, ref origin)) return TransitionState.Collided;
        path.AdjustCheckPos(id);
        var outside = Discovery.Graph.GetLandCell(id);
        if (outside == null) return TransitionState.Collided;
        path.SetCheckPos(path.CheckPos, outside);
        path.CellArrayValid = true;
        return LeftTheInterior(current, outside);
    }

    /// <summary>
    /// Lintel (issue 14, found by the soak): a sweep's candidate that has just left an interior for the outdoors is
    /// collided once more, in the outdoor cell, before it can be accepted (another insert attempt). The interior's cell
    /// array is pruned to its stab list, so the outdoor cell's own geometry — the building shell's door frame — was
    /// never collided, and a body leaving a door fast and at an angle ended the tick 50 mm inside a jamb. Retail leaves
    /// this to the next sub-step; placement keeps retail's order.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private TransitionState LeftTheInterior(ObjCell? from, ObjCell to) =>
        from is EnvCell && to is LandCell && SpherePath.InsertType == InsertType.Transition ? TransitionState.Adjusted : TransitionState.OK;

    /// <summary>
    /// Retail <c>CTransition::validate_transition</c>: the anti-flicker latch. An accepted move advances
    /// CurCell to the candidate cell; a blocked sub-step resets the candidate to (CurPos, CurCell), so a
    /// push-back never changes membership; a motionless one changes nothing.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public TransitionState ValidateTransition(TransitionState state)
    {
        var path = SpherePath;
        var ci = CollisionInfo;
        bool redo = true;
        if (state != TransitionState.OK || SamePosition(path.CheckPos, path.CurPos))
        {
            redo = false;
            if (state != TransitionState.OK)
            {
                if (state != TransitionState.Invalid)
                {
                    if (ci.LastKnownContactPlaneValid)
                    {
                        ObjectInfo.StopVelocity();
                        float d = ci.LastKnownContactPlane.Distance(path.GlobalCurrCenter[0]);
                        if (path.GlobalSphere[0].Radius + PhysicsGlobals.Epsilon > MathF.Abs(d))
                        {
                            ci.SetContactPlane(ci.LastKnownContactPlane, ci.LastKnownContactPlaneCellId, ci.LastKnownContactPlaneIsWater, ci.LastKnownContactPlaneOnShape);
                            if (ObjectInfo.Has(ObjectInfoState.OnWalkable)) redo = true;
                        }
                    }
                    if (!ci.CollisionNormalValid) ci.SetCollisionNormal(Vector3.UnitZ);
                    path.SetCheckPos(path.CurPos, path.CurCell); // RESET: the candidate returns to the accepted cell
                    BuildCellArray();
                    state = TransitionState.OK;
                }
            }
            else AcceptCheckPos();
        }
        else AcceptCheckPos(); // ADVANCE: CurCell = CheckCell

        if (ci.CollisionNormalValid) ci.SetSlidingNormal(ci.CollisionNormal);

        if (!ObjectInfo.Has(ObjectInfoState.IsViewer) && ObjectInfo.HasGravity)
        {
            if (!redo)
            {
                if (ci.FramesStationaryFall > 1)
                {
                    ci.FramesStationaryFall = 3;
                    var s = path.GlobalSphere[0];
                    ci.SetContactPlane(new Plane(Vector3.UnitZ, s.Radius - s.Center.Z), path.CheckPos.Cell, false);
                    if (!ObjectInfo.Has(ObjectInfoState.Contact))
                    {
                        ci.SetCollisionNormal(Vector3.UnitZ);
                        ci.CollidedWithEnvironment = true;
                    }
                }
                else ci.FramesStationaryFall++;
            }
            else ci.FramesStationaryFall = 0;
        }

        ci.LastKnownContactPlaneValid = ci.ContactPlaneValid;
        if (ci.ContactPlaneValid)
        {
            ci.LastKnownContactPlane = ci.ContactPlane;
            ci.LastKnownContactPlaneCellId = ci.ContactPlaneCellId;
            ci.LastKnownContactPlaneIsWater = ci.ContactPlaneIsWater;
            ci.LastKnownContactPlaneOnShape = ci.ContactPlaneOnShape;
            ObjectInfo.State |= ObjectInfoState.Contact;
            if (ObjectInfo.IsValidWalkable(ci.ContactPlane.Normal)) ObjectInfo.State |= ObjectInfoState.OnWalkable;
            else ObjectInfo.State &= ~ObjectInfoState.OnWalkable;
        }
        else ObjectInfo.State &= ~(ObjectInfoState.Contact | ObjectInfoState.OnWalkable);
        return state;
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private void AcceptCheckPos()
    {
        var path = SpherePath;
        path.CurPos = path.CheckPos;
        path.CurCell = path.CheckCell;
        path.CacheGlobalCurrCenter();
        path.SetCheckPos(path.CurPos, path.CurCell);
    }

    /// <summary>Retail position equality: origins within ε per axis (orientation ignored), same cell id.</summary>
    private static bool SamePosition(Position a, Position b)
    {
        if (a.Cell != b.Cell) return false;
        var d = a.Frame.Origin - b.Frame.Origin;
        return MathF.Abs(d.X) < PhysicsGlobals.Epsilon && MathF.Abs(d.Y) < PhysicsGlobals.Epsilon && MathF.Abs(d.Z) < PhysicsGlobals.Epsilon;
    }

    /// <summary>
    /// The cell array the sweep ended with, for <see cref="SweepDiagnostics"/>. A sweep blocked before its first sub-step
    /// collided anything (the remembered wall turns its whole offset away) built none — retail's stays empty too — so the
    /// array at the position it kept is built then: the cells that sweep would have collided with.
    /// </summary>
    internal CellArray CellArrayUsed()
    {
        if (CellArray.Count == 0 && SpherePath.CurCell != null && SpherePath.NumSphere > 0)
            Discovery.FindCellList(CellArray, SpherePath.CurPos, SpherePath.NumSphere, SpherePath.GlobalSphere, null, pick: false);
        return CellArray;
    }

    /// <summary>Retail <c>build_cell_array</c> at the candidate, without a pick.</summary>
    public void BuildCellArray()
    {
        var path = SpherePath;
        path.CellArrayValid = true;
        path.HitsInteriorCell = false;
        Discovery.FindCellList(CellArray, path.CheckPos, path.NumSphere, path.GlobalSphere, path, pick: false);
    }

    // ---- steps, slides and probes ----

    /// <summary>Retail <c>CTransition::step_down</c>.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    public bool StepDown(float height, float zVal)
    {
        var path = SpherePath;
        path.NegPolyHit = false;
        path.StepDown = true;
        path.StepDownAmt = height;
        path.WalkInterp = 1;
        if (!path.StepUp) path.AddOffsetToCheckPos(new Vector3(0, 0, -height));
        var state = TransitionalInsert(PhysicsGlobals.StepDownAttempts);
        path.StepDown = false;
        if (state == TransitionState.OK && CollisionInfo.ContactPlaneValid && CollisionInfo.ContactPlane.Normal.Z >= zVal
            && (!ObjectInfo.Has(ObjectInfoState.EdgeSlide) || path.StepUp || CheckWalkable(zVal)))
        {
            path.Backup = path.InsertType;
            path.InsertType = InsertType.Placement;
            state = TransitionalInsert(1); // the raised/lowered spot must be clear
            path.InsertType = path.Backup;
            return state == TransitionState.OK;
        }
        return false;
    }

    /// <summary>Retail <c>CTransition::step_up</c>: a step down of up to StepUpHeight that starts from the blocked spot.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool StepUp(Vector3 collisionNormal)
    {
        var path = SpherePath;
        CollisionInfo.ClearContactPlane();
        path.StepUp = true;
        path.StepUpNormal = collisionNormal;
        float height = PhysicsGlobals.SmallStep, zLanding = PhysicsGlobals.LandingZ;
        if (ObjectInfo.Has(ObjectInfoState.OnWalkable))
        {
            zLanding = ObjectInfo.WalkableZ;
            height = ObjectInfo.StepUpHeight;
        }
        path.WalkableAllowance = zLanding;
        path.SaveCheckPos();
        bool ok = StepDown(height, zLanding);
        path.StepUp = false;
        path.Walkable = null;
        if (!ok) path.RestoreCheckPos();
        return ok;
    }

    /// <summary>Retail <c>SPHEREPATH::step_up_slide</c>.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public TransitionState StepUpSlide()
    {
        CollisionInfo.ClearContactPlane();
        return SlideSphere(SpherePath.StepUpNormal, SpherePath.GlobalCurrCenter[0]);
    }

    /// <summary>Retail <c>CTransition::check_walkable</c>: is there walkable ground below the candidate? (true also when not on walkable ground).</summary>
    public bool CheckWalkable(float zCheck)
    {
        var path = SpherePath;
        if (!ObjectInfo.Has(ObjectInfoState.OnWalkable) || path.CheckWalkables()) return true;
        path.SaveCheckPos();
        path.WalkableAllowance = zCheck;
        path.CheckWalkable = true;
        float height = ObjectInfo.StepDownHeight, r = path.GlobalSphere[0].Radius;
        if (path.NumSphere < 2 && height > r * 2) height = r * 0.5f;
        if (height > r * 2) height *= 0.5f;
        path.AddOffsetToCheckPos(new Vector3(0, 0, -height));
        var state = TransitionalInsert(1);
        path.CheckWalkable = false;
        path.RestoreCheckPos();
        return state != TransitionState.OK;
    }

    /// <summary>
    /// Retail <c>CSphere::slide_sphere</c> on global sphere 0: move along the crease of the hit surface and the
    /// ground, or along the surface itself.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public TransitionState SlideSphere(Vector3 collisionNormal, Vector3 currCenter) =>
        SlideSphere(collisionNormal, currCenter, SpherePath.GlobalSphere[0].Center);

    /// <summary>
    /// Retail <c>CSphere::slide_sphere</c> on the global sphere whose candidate centre is <paramref name="center"/>
    /// (candidate's landblock) and current centre <paramref name="currCenter"/> (current position's landblock).
    /// </summary>
    /// <remarks>
    /// A surface facing straight against the ground (a ceiling over a floor, or a floor seen from below by a head
    /// poking up through a hole) leaves no crease to slide along: retail blocks the step (<c>COLLIDED</c>) with the
    /// reversed step as the collision normal. ACE's port returns OK there, which accepts the overlapping candidate —
    /// a grounded head then walks into a floor's edge (issue 14, the pit rim).
    /// </remarks>
    [MethodImpl(SweepCompilation.HotInline)]
    public TransitionState SlideSphere(Vector3 collisionNormal, Vector3 currCenter, Vector3 center)
    {
        var path = SpherePath;
        var ci = CollisionInfo;
        var delta = path.CurToCheckBlockOffset + (center - currCenter); // the step, in the candidate's landblock
        if (collisionNormal == Vector3.Zero)
        {
            path.AddOffsetToCheckPos(delta * -0.5f); // back half-way
            return TransitionState.Adjusted;
        }
        ci.SetCollisionNormal(collisionNormal);
        var groundNormal = ci.ContactPlaneValid ? ci.ContactPlane.Normal : ci.LastKnownContactPlane.Normal;
        var direction = Vector3.Cross(collisionNormal, groundNormal);
        float dirLenSq = direction.LengthSquared();
        if (dirLenSq >= PhysicsGlobals.Epsilon)
        {
            var along = direction * (Vector3.Dot(direction, delta) / dirLenSq);
            if (along.LengthSquared() < PhysicsGlobals.Epsilon) return TransitionState.Collided;
            path.AddOffsetToCheckPos(along - delta);
            return TransitionState.Slid;
        }
        if (Vector3.Dot(collisionNormal, groundNormal) >= 0)
        {
            path.AddOffsetToCheckPos(-collisionNormal * Vector3.Dot(collisionNormal, delta));
            return TransitionState.Slid;
        }
        var back = CollisionInfo.NormalizeOrZero(-delta);
        if (back != Vector3.Zero) ci.SetCollisionNormal(back);
        return TransitionState.Collided;
    }

    /// <summary>Retail <c>CTransition::edge_slide</c>: a grounded object that lost its floor either walks off (falls) or slides along the edge.</summary>
    private bool EdgeSlide(ref TransitionState state, float height, float zVal)
    {
        var path = SpherePath;
        var ci = CollisionInfo;
        if (!ObjectInfo.Has(ObjectInfoState.OnWalkable) || !ObjectInfo.Has(ObjectInfoState.EdgeSlide))
        {
            state = FinishEdgeSlide(clearWalkable: true, validCell: true, TransitionState.OK);
            return true;
        }
        if (ci.ContactPlaneValid && ci.ContactPlane.Normal.Z < zVal)
        {
            state = FinishEdgeSlide(clearWalkable: true, validCell: false, CliffSlide(ci.ContactPlane));
            return false;
        }
        if (path.Walkable != null)
        {
            state = FinishEdgeSlide(clearWalkable: false, validCell: false, PrecipiceSlide());
            return state == TransitionState.Collided;
        }
        if (ci.ContactPlaneValid)
        {
            state = FinishEdgeSlide(clearWalkable: true, validCell: true, TransitionState.OK);
            return true;
        }
        // Rediscover the floor under the current position, then slide along its edge.
        path.AddOffsetToCheckPos(path.GlobalCurrCenter[0] - path.GlobalSphere[0].Center);
        StepDown(height, zVal);
        ci.ClearContactPlane();
        path.RestoreCheckPos();
        if (path.Walkable != null)
        {
            path.CacheLocalSpaceSphere(path.WalkableFrame, path.WalkableFrameCell, path.WalkableScale); // the walkable's own landblock frame
            path.WalkableCheckPos = path.LocalSpaceSphere[0];
            state = PrecipiceSlide();
            return state == TransitionState.Collided;
        }
        path.Walkable = null;
        path.CellArrayValid = true;
        state = TransitionState.Collided;
        return true;
    }

    private TransitionState FinishEdgeSlide(bool clearWalkable, bool validCell, TransitionState state)
    {
        if (clearWalkable) SpherePath.Walkable = null;
        SpherePath.RestoreCheckPos();
        CollisionInfo.ClearContactPlane();
        if (validCell) SpherePath.CellArrayValid = true;
        return state;
    }

    /// <summary>Retail <c>SPHEREPATH::precipice_slide</c>: slide along the edge of the walkable polygon the sphere is leaving.</summary>
    private TransitionState PrecipiceSlide()
    {
        var path = SpherePath;
        var walkable = path.Walkable!;
        if (!walkable.FindCrossedEdge(path.WalkableCheckPos, path.WalkableUp, out var normal))
        {
            path.Walkable = null;
            return TransitionState.Collided;
        }
        path.Walkable = null;
        path.StepUp = false;
        normal = path.WalkableFrame.LocalToGlobalVector(normal);
        var offset = path.GlobalSphere[0].Center - path.GlobalCurrCenter[0] + path.CurToCheckBlockOffset;
        if (Vector3.Dot(normal, offset) > 0) normal = -normal;
        return SlideSphere(normal, path.GlobalCurrCenter[0]);
    }

    /// <summary>Retail <c>CTransition::cliff_slide</c>.</summary>
    private TransitionState CliffSlide(Plane contactPlane)
    {
        var path = SpherePath;
        var crease = Vector3.Cross(contactPlane.Normal, CollisionInfo.LastKnownContactPlane.Normal);
        crease.Z = 0;
        var normal = CollisionInfo.NormalizeOrZero(new Vector3(crease.Z - crease.Y, crease.X - crease.Z, 0));
        if (normal == Vector3.Zero) return TransitionState.OK;
        var offset = path.GlobalSphere[0].Center - path.GlobalCurrCenter[0];
        float angle = Vector3.Dot(normal, offset + path.CurToCheckBlockOffset);
        if (angle <= 0)
        {
            path.AddOffsetToCheckPos(normal * angle);
            CollisionInfo.SetCollisionNormal(normal);
        }
        else
        {
            path.AddOffsetToCheckPos(normal * -angle);
            CollisionInfo.SetCollisionNormal(-normal);
        }
        return TransitionState.Adjusted;
    }

    // ---- placement ----

    /// <summary>
    /// Retail <c>find_placement_position</c>: spawn and teleport — the only place a cell is resolved from scratch.
    /// Initial overlap resolution, then settling onto the ground below.
    /// </summary>
    public bool FindPlacementPosition()
    {
        var path = SpherePath;
        path.SetCheckPos(path.CurPos, path.CurCell);
        path.InsertType = InsertType.InitialPlacement;
        TransitionState state;
        if (path.CheckCell != null)
        {
            state = InsertIntoCell(path.CheckCell, PhysicsGlobals.InsertAttempts);
            if (state == TransitionState.OK) state = CheckOtherCells(path.CheckCell);
        }
        else state = TransitionState.Collided;
        if (ValidatePlacement(state, adjust: true) != TransitionState.OK) return false;

        path.InsertType = InsertType.Placement;
        if (!FindPlacementPos()) return false;

        if (!ObjectInfo.StepDown) return ValidatePlacement(TransitionState.OK, adjust: true) == TransitionState.OK;
        path.WalkableAllowance = PhysicsGlobals.LandingZ;
        path.SaveCheckPos();
        path.Backup = path.InsertType;
        path.InsertType = InsertType.Transition;
        float height = ObjectInfo.StepDownHeight, r = path.GlobalSphere[0].Radius;
        if (path.NumSphere < 2 && r * 2 < height) height = r * 0.5f;
        bool settled = height <= r * 2 ? StepDown(height, PhysicsGlobals.LandingZ)
            : StepDown(height * 0.5f, PhysicsGlobals.LandingZ) || StepDown(height * 0.5f, PhysicsGlobals.LandingZ);
        if (!settled)
        {
            path.RestoreCheckPos();
            CollisionInfo.ClearContactPlane();
        }
        path.InsertType = path.Backup;
        path.Walkable = null;
        return ValidatePlacement(TransitionState.OK, adjust: true) == TransitionState.OK;
    }

    /// <summary>
    /// Retail <c>CTransition::find_placement_pos</c>: the requested spot, else the nearest clear one on rings
    /// around it out to 4 m (2 m for a tiny sphere), each ring a sphere radius (at least 0.48 m) further out and
    /// tried clockwise from north, with about one spot per radius of arc.
    /// </summary>
    private bool FindPlacementPos()
    {
        var path = SpherePath;
        if (TryPlacementAt(Vector3.Zero, moved: false)) return true;
        if (!path.PlacementAllowsSliding) return false;

        float reach = 4f, radius = path.LocalSphere[0].Radius;
        bool tiny = radius < 0.125f;
        if (tiny) reach = 2f;
        else if (radius < 0.48f) radius = 0.48f;
        float rings = 4f / radius;
        if (tiny) rings *= 0.5f;
        if (rings <= 1) return false;
        int numRings = (int)MathF.Ceiling(rings);
        float step = reach / numRings, arcPerRing = MathF.PI * step / radius;
        float distance = 0, arc = 0;
        for (int ring = 0; ring < numRings; ring++)
        {
            distance += step;
            arc += arcPerRing;
            int spots = (int)MathF.Ceiling(arc) * 2;
            for (int j = 0; j < spots; j++)
            {
                float heading = 2 * MathF.PI * j / spots; // AC headings: 0 = north (+y), clockwise
                if (TryPlacementAt(new Vector3(MathF.Sin(heading), MathF.Cos(heading), 0) * distance, moved: true)) return true;
            }
        }
        return false;
    }

    /// <summary>One placement try at the requested spot plus <paramref name="offset"/>.</summary>
    private bool TryPlacementAt(Vector3 offset, bool moved)
    {
        var path = SpherePath;
        path.SetCheckPos(path.CurPos, path.CurCell);
        if (moved)
        {
            path.GlobalOffset = AdjustOffset(offset);
            if (path.GlobalOffset.Length() < PhysicsGlobals.Epsilon) return false;
            path.AddOffsetToCheckPos(path.GlobalOffset);
        }
        CollisionInfo.SlidingNormalValid = false;
        CollisionInfo.ClearContactPlane();
        return ValidatePlacementTransition(TransitionalInsert(PhysicsGlobals.InsertAttempts)) == TransitionState.OK;
    }

    private TransitionState ValidatePlacement(TransitionState state, bool adjust)
    {
        var path = SpherePath;
        if (path.CheckCell == null) return TransitionState.Collided;
        switch (state)
        {
            case TransitionState.OK:
                path.CurPos = path.CheckPos;
                path.CurCell = path.CheckCell;
                path.CacheGlobalCurrCenter();
                break;
            case TransitionState.Adjusted:
            case TransitionState.Slid:
                if (adjust) return ValidatePlacement(PlacementInsert(), adjust: false);
                break;
        }
        return state;
    }

    private TransitionState ValidatePlacementTransition(TransitionState state)
    {
        var path = SpherePath;
        if (path.CheckCell == null) return TransitionState.Collided;
        if (state == TransitionState.OK)
        {
            path.CurPos = path.CheckPos;
            path.CurCell = path.CheckCell;
            path.CacheGlobalCurrCenter();
        }
        return state;
    }

    private TransitionState PlacementInsert()
    {
        var path = SpherePath;
        if (path.CheckCell == null) return TransitionState.Collided;
        var state = InsertIntoCell(path.CheckCell, PhysicsGlobals.InsertAttempts);
        if (state == TransitionState.OK) state = CheckOtherCells(path.CheckCell);
        return state;
    }
}
