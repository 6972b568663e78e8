using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>How a body decides which cell it is in after a move.</summary>
public enum MembershipMode
{
    /// <summary>Retail: the cell is carried through the sweep and committed once (the latch).</summary>
    Swept,

    /// <summary>
    /// The bug retail does not have, kept only so tests and benchmarks can show the difference: after every
    /// tick the cell is re-derived from the final resting position by a static point-in-cell search.
    /// </summary>
    StaticRederive,
}

/// <summary>Why a placement failed.</summary>
public sealed class PlacementException(string message) : Exception(message);

/// <summary>
/// A physics body (retail <c>CPhysicsObj</c>, movement part): a position, the cell it is in, velocity and
/// ground contact. <see cref="SetPositionInternal"/> is the one writer of the body's cell: it commits the
/// transition's swept cell at the end of a tick and changes cell only when the id differs.
/// </summary>
public sealed class PhysicsBody
{
    private readonly Transition _transition;
    private readonly CellGraph _graph;
    private double _pendingTime;

    public PhysicsBody(CellGraph graph, BodyShape shape, MembershipMode mode = MembershipMode.Swept, ObjectShadows? shadows = null)
    {
        _graph = graph;
        _transition = new Transition(graph);
        Shape = shape;
        Mode = mode;
        Shadows = shadows;
    }

    /// <summary>The registry through which this body and others collide with each other (null: it meets only the world).</summary>
    public ObjectShadows? Shadows { get; }

    private readonly List<CellId> _shadowCells = [];

    /// <summary>The cells this body is shadowed into (its transition's cell array at its last commit).</summary>
    public IReadOnlyList<CellId> ShadowCells => _shadowCells;

    /// <summary>Takes the body out of every cell's shadow list (despawn); placing it again puts it back.</summary>
    public void RemoveShadows()
    {
        if (Shadows != null)
            foreach (var id in _shadowCells) Shadows.Remove(id, this);
        _shadowCells.Clear();
    }

    /// <summary>Retail <c>remove_shadows_from_cells</c> + <c>add_shadows_to_cell</c>: shadow into the transition's cell array.</summary>
    private void UpdateShadows(Transition t)
    {
        if (Shadows == null) return;
        RemoveShadows();
        var cells = t.CellArray;
        for (int i = 0; i < cells.Count; i++)
        {
            var id = cells[i].Id;
            if (_shadowCells.Contains(id)) continue;
            _shadowCells.Add(id);
            Shadows.Add(id, this);
        }
        if (Cell != null && !_shadowCells.Contains(Cell.Id))
        {
            _shadowCells.Add(Cell.Id);
            Shadows.Add(Cell.Id, this);
        }
    }

    public BodyShape Shape { get; }
    public MembershipMode Mode { get; }

    /// <summary>The committed position (landblock-local to <see cref="Position.Cell"/>).</summary>
    public Position Position { get; private set; }

    /// <summary>The committed cell: the answer to "which cell is this object in".</summary>
    public ObjCell? Cell { get; private set; }

    public Vector3 Velocity;
    public float Friction = PhysicsGlobals.DefaultFriction;
    public float Elasticity = PhysicsGlobals.DefaultElasticity;
    public bool HasGravity = true;

    /// <summary>Retail <c>EdgeSlide</c> state: refuse to walk off ledges. Off by default: a person walks off and falls.</summary>
    public bool EdgeSlide;

    public bool InContact { get; private set; }
    public bool OnWalkable { get; private set; }
    public Plane ContactPlane { get; private set; }
    public CellId ContactPlaneCell { get; private set; }

    /// <summary>The contact plane is a water surface's bed (retail <c>WaterContact</c>).</summary>
    public bool ContactPlaneIsWater { get; private set; }
    public bool SlidingNormalValid { get; private set; }
    public Vector3 SlidingNormal { get; private set; }
    public int FramesStationaryFall { get; private set; }

    /// <summary>The collision normal of the last tick, if any.</summary>
    public Vector3? LastCollisionNormal { get; private set; }

    /// <summary>Raised by <see cref="SetPositionInternal"/> when the committed cell changes: (old, new).</summary>
    public event Action<CellId, CellId>? CellChanged;

    /// <summary>Transitions run since creation (one per quantum that moved).</summary>
    public long TransitionCount { get; private set; }

    /// <summary>The transition object reused every tick (read-only inspection for tests and tools).</summary>
    public Transition LastTransition => _transition;

    /// <summary>
    /// Spawn or teleport: retail placement, the only place a cell is resolved from scratch. Finds a starting cell
    /// for the point (an EnvCell containing the foot centre, else the land cell under it), then resolves overlaps
    /// and settles onto the ground.
    /// </summary>
    public void Place(Position requested)
    {
        var o = requested.Frame.Origin;
        if (!float.IsFinite(o.X) || !float.IsFinite(o.Y) || !float.IsFinite(o.Z))
            throw new ArgumentException($"position {o} in {requested.Cell} is not finite", nameof(requested));
        if (!requested.Cell.IsInRange) throw new ArgumentException($"{requested.Cell} is not a valid cell id", nameof(requested));
        var start = AdjustPosition(requested) ?? throw new PlacementException($"no cell contains {o} near {requested.Cell}");
        var t = _transition;
        InitTransition();
        t.SpherePath.InitPath(start.Cell, null, start.Position);
        if (!t.FindValidPosition() || t.SpherePath.CurCell == null)
            throw new PlacementException($"cannot place a body at {o} in {start.Cell.Id}: the spot is blocked");
        Velocity = Vector3.Zero;
        SetPositionInternal(t);
    }

    /// <summary>Retail <c>AdjustPosition</c>: pick the starting cell for a placement.</summary>
    private (ObjCell Cell, Position Position)? AdjustPosition(Position p)
    {
        var id = p.Cell;
        var origin = p.Frame.Origin;
        var foot = p.Frame.LocalToGlobal(Shape.Foot.Center);
        if (id.IsEnvCell)
        {
            if (_graph.GetEnvCell(id) is { } env)
            {
                if (env.PointInCell(foot)) return (env, p);
                foreach (var sid in env.StabList)
                    if (_graph.TryGetEnvCell(sid, out var other) && other.PointInCell(foot)) return (other, p with { Cell = sid });
                if (!env.SeenOutside) return null;
            }
            else return null;
        }
        if (!LandDefs.AdjustToOutside(ref id, ref origin)) return null;
        var land = _graph.GetLandCell(id);
        if (land == null) return null;
        // A building's interior may contain the point even when placed by an outdoor id.
        if (land.Building != null)
        {
            foreach (var portal in land.Building.Portals)
                if (_graph.TryGetEnvCell(portal.OtherCell, out var inside) && inside.PointInCell(foot - LandDefs.GetBlockOffset(p.Cell, inside.Id)))
                    return (inside, new Position(inside.Id, new AFrame(origin + LandDefs.GetBlockOffset(inside.Id, id), p.Frame.Orientation)));
        }
        return (land, new Position(id, new AFrame(origin, p.Frame.Orientation)));
    }

    /// <summary>
    /// Retail <c>update_object</c>: advance by <paramref name="seconds"/> of game time in quanta of at most
    /// 0.1 s (a remainder of 1/30 s or less waits for the next call), moving with <paramref name="walkVelocity"/>
    /// (the animation's root motion, horizontal, metres per second; applied only on walkable ground).
    /// </summary>
    public void Update(double seconds, Vector3 walkVelocity)
    {
        if (Cell == null) throw new InvalidOperationException("the body has not been placed");
        if (!double.IsFinite(seconds) || seconds < 0) throw new ArgumentOutOfRangeException(nameof(seconds), seconds, "a finite, non-negative time");
        if (!float.IsFinite(walkVelocity.X) || !float.IsFinite(walkVelocity.Y) || !float.IsFinite(walkVelocity.Z))
            throw new ArgumentException($"walk velocity {walkVelocity} is not finite", nameof(walkVelocity));
        _pendingTime += seconds;
        if (_pendingTime > PhysicsGlobals.HugeQuantum)
        {
            _pendingTime = 0;
            return;
        }
        while (_pendingTime > PhysicsGlobals.MaxQuantum)
        {
            UpdateObjectInternal((float)PhysicsGlobals.MaxQuantum, walkVelocity);
            _pendingTime -= PhysicsGlobals.MaxQuantum;
        }
        if (_pendingTime > PhysicsGlobals.MinQuantum)
        {
            UpdateObjectInternal((float)_pendingTime, walkVelocity);
            _pendingTime = 0;
        }
    }

    /// <summary>Retail <c>UpdateObjectInternal</c>: one quantum.</summary>
    public void UpdateObjectInternal(float q, Vector3 walkVelocity)
    {
        var frame = Position.Frame;
        var origin = frame.Origin;
        // Root motion only on walkable ground: no steering in the air.
        if (OnWalkable) origin += walkVelocity * q;

        var a = InContact && OnWalkable || !HasGravity ? Vector3.Zero : new Vector3(0, 0, PhysicsGlobals.Gravity);
        float v2 = Velocity.LengthSquared();
        if (v2 > 0)
        {
            if (v2 > PhysicsGlobals.MaxVelocity * PhysicsGlobals.MaxVelocity) Velocity = Vector3.Normalize(Velocity) * PhysicsGlobals.MaxVelocity;
            if (OnWalkable)
            {
                float along = Vector3.Dot(Velocity, ContactPlane.Normal);
                if (along < 0.25f)
                {
                    Velocity -= ContactPlane.Normal * along;
                    Velocity *= MathF.Pow(1 - Friction, q);
                }
            }
            if (v2 - PhysicsGlobals.SmallVelocitySq < PhysicsGlobals.Epsilon) Velocity = Vector3.Zero;
            origin += 0.5f * a * q * q + Velocity * q;
        }
        Velocity += a * q;

        var desired = new Position(Position.Cell, new AFrame(origin, frame.Orientation));
        var delta = origin - frame.Origin;
        if (MathF.Abs(delta.X) < PhysicsGlobals.Epsilon && MathF.Abs(delta.Y) < PhysicsGlobals.Epsilon && MathF.Abs(delta.Z) < PhysicsGlobals.Epsilon)
            return; // no motion this quantum: nothing to sweep, the cell cannot change

        bool wasGrounded = OnWalkable;
        var t = _transition;
        InitTransition();
        t.SpherePath.InitPath(Cell, Position, desired);
        TransitionCount++;
        if (t.FindValidPosition() && t.SpherePath.CurCell != null)
        {
            if (t.ObjectInfo.VelocityStopped) Velocity = Vector3.Zero;
            SetPositionInternal(t);
            if (wasGrounded && !OnWalkable && Velocity.LengthSquared() == 0) Velocity = walkVelocity; // keep running momentum off a ledge
        }
        // A failed move leaves the body where it was; its velocity is kept (only a stop during the sweep clears it).
        else if (t.ObjectInfo.VelocityStopped) Velocity = Vector3.Zero;
    }

    private void InitTransition()
    {
        var t = _transition;
        var state = ObjectInfoState.None;
        if (EdgeSlide) state |= ObjectInfoState.EdgeSlide;
        t.Init(state, 1, Shape.StepUpHeight, Shape.StepDownHeight, HasGravity);
        t.Shadows = Shadows;
        t.Mover = this;
        if (InContact)
        {
            // Retail get_object_info / check_contact: moving away from the plane, the body starts the sweep
            // without contact and only remembers the plane.
            if (Vector3.Dot(Velocity, ContactPlane.Normal) > PhysicsGlobals.Epsilon) t.InitLastKnownContactPlane(ContactPlaneCell, ContactPlane, ContactPlaneIsWater);
            else
            {
                state |= ObjectInfoState.Contact;
                if (OnWalkable) state |= ObjectInfoState.OnWalkable;
                t.ObjectInfo.State = state;
                t.InitContactPlane(ContactPlaneCell, ContactPlane, ContactPlaneIsWater);
            }
        }
        if (SlidingNormalValid) t.InitSlidingNormal(SlidingNormal);
        t.CollisionInfo.FramesStationaryFall = FramesStationaryFall;
        t.SpherePath.InitSphere(Shape.Spheres, 1);
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::SetPositionInternal(CTransition*)</c>: commit the transition. The cell comes from
    /// the sweep (<c>sphere_path.curr_cell</c>) and is changed only when it differs from the held one.
    /// </summary>
    public void SetPositionInternal(Transition t)
    {
        var path = t.SpherePath;
        var newCell = path.CurCell!;
        var newPos = path.CurPos;
        if (Mode == MembershipMode.StaticRederive)
        {
            // The baseline bug: ignore the swept cell and re-derive it from where the body came to rest.
            var rederived = StaticCellAt(newPos);
            if (rederived != null)
            {
                newPos = new Position(rederived.Id, new AFrame(newPos.Frame.Origin - LandDefs.GetBlockOffset(newPos.Cell, rederived.Id), newPos.Frame.Orientation));
                newCell = rederived;
            }
        }
        var old = Cell?.Id ?? CellId.None;
        Position = newPos with { Cell = newCell.Id };
        Cell = newCell;

        var ci = t.CollisionInfo;
        bool wasOnWalkable = OnWalkable;
        InContact = ci.ContactPlaneValid;
        ContactPlane = ci.ContactPlane;
        ContactPlaneCell = ci.ContactPlaneCellId;
        ContactPlaneIsWater = ci.ContactPlaneIsWater;
        OnWalkable = InContact && ObjectInfo.IsValidWalkable(ci.ContactPlane.Normal);
        SlidingNormalValid = ci.SlidingNormalValid;
        SlidingNormal = ci.SlidingNormal;
        LastCollisionNormal = ci.CollisionNormalValid ? ci.CollisionNormal : null;
        FramesStationaryFall = ci.FramesStationaryFall >= 3 ? 0 : ci.FramesStationaryFall;
        HandleAllCollisions(ci, wasOnWalkable);
        UpdateShadows(t);
        // Last, once the body's state and shadows are whole: a handler may move other bodies or despawn this one.
        if (old != newCell.Id) CellChanged?.Invoke(old, newCell.Id);
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::handle_all_collisions</c>, the velocity part: a hit that is not walking on from
    /// ground to ground takes the speed into the surface away and gives back <see cref="Elasticity"/> of it; a
    /// stationary fall stops the body.
    /// </summary>
    private void HandleAllCollisions(CollisionInfo ci, bool wasOnWalkable)
    {
        if (ci.FramesStationaryFall > 1)
        {
            Velocity = Vector3.Zero;
            return;
        }
        bool bounce = !(wasOnWalkable && OnWalkable);
        if (!bounce || !ci.CollisionNormalValid) return;
        float into = Vector3.Dot(Velocity, ci.CollisionNormal);
        if (into < 0) Velocity -= ci.CollisionNormal * (into * (Elasticity + 1));
    }

    /// <summary>The baseline's static resolution: an EnvCell of the landblock containing the foot centre, else the land cell under it.</summary>
    private ObjCell? StaticCellAt(Position p)
    {
        var foot = p.Frame.LocalToGlobal(Shape.Foot.Center);
        var block = _graph.GetLandblock(p.Cell.Landblock);
        if (block == null) return null;
        foreach (var env in block.EnvCells)
            if (env.PointInCell(foot)) return env;
        var id = p.Cell;
        var origin = p.Frame.Origin;
        return LandDefs.AdjustToOutside(ref id, ref origin) ? _graph.GetLandCell(id) : null;
    }
}
