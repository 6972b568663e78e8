using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>A body's committed cell changed: the cell it left, the cell it entered and where it now is.</summary>
public sealed class CellChangedEventArgs : EventArgs
{
    /// <summary>A change the sweep made (a crossing).</summary>
    public CellChangedEventArgs(CellId oldCell, CellId newCell, Position position)
        : this(oldCell, newCell, position, CellChangeReason.Crossing)
    {
    }

    public CellChangedEventArgs(CellId oldCell, CellId newCell, Position position, CellChangeReason reason)
    {
        OldCell = oldCell;
        NewCell = newCell;
        Position = position;
        Reason = reason;
    }

    /// <summary>The cell the body was in (<see cref="CellId.None"/>, 0x00000000, when it was first placed).</summary>
    public CellId OldCell { get; }

    /// <summary>The cell the body is in now.</summary>
    public CellId NewCell { get; }

    /// <summary>The body's committed position, in the new cell's landblock frame.</summary>
    public Position Position { get; }

    /// <summary>
    /// What changed the cell: a crossing in the sweep (<see cref="PhysicsBody.Tick"/>), a placement
    /// (<see cref="PhysicsBody.Place"/>: the first, from <see cref="CellId.None"/>, or a teleport) or a restore.
    /// A tool that counts crossings counts <see cref="CellChangeReason.Crossing"/> only.
    /// </summary>
    public CellChangeReason Reason { get; }

    public override string ToString() => $"{OldCell} → {NewCell} ({Reason.ToString().ToLowerInvariant()})";
}

/// <summary>Why a body's (or a camera's) cell changed.</summary>
public enum CellChangeReason
{
    /// <summary>The sweep carried it across a portal or a land cell's edge.</summary>
    Crossing,

    /// <summary><see cref="PhysicsBody.Place"/> resolved it from scratch: a spawn (from <see cref="CellId.None"/>) or a teleport.</summary>
    Placement,

    /// <summary><see cref="PhysicsBody.Restore"/> set it from a snapshot.</summary>
    Restore,
}

/// <summary>Why a placement failed.</summary>
public sealed class PlacementException(string message) : Exception(message);

/// <summary>
/// A physics body (retail <c>CPhysicsObj</c>, movement part): a position, the cell it is in, velocity and
/// ground contact. Create it with a shape, <see cref="Place"/> it, <see cref="Tick"/> it and listen to
/// <see cref="CellChanged"/>. Its cell is written in one place only, retail's <c>SetPositionInternal</c>: the
/// transition's swept cell is committed at the end of each tick and changes only when the id differs.
/// Not thread-safe: tick each body (and all bodies sharing an <see cref="ObjectShadows"/>) from one thread.
/// </summary>
public sealed class PhysicsBody
{
    private Transition? _transition; // made on first use: a body ticked by a crowd borrows its worker's
    private readonly CellGraph _graph;
    private ShadowCellSet _shadowCells;
    private ShadowCellSet _pendingShadowCells;
    private bool _shadowsPending;
    private double _pendingTime;

    /// <summary>The state a new body has: it falls and reports collisions (no edge slide: a person walks off a ledge and falls).</summary>
    public const PhysicsState DefaultState = PhysicsState.Gravity | PhysicsState.ReportCollisions;

    /// <param name="graph">The world the body moves in.</param>
    /// <param name="shape">Its collision shape, usually <see cref="BodyShape.FromSetup"/>.</param>
    /// <param name="shadows">A registry shared with the bodies it should collide with; null to meet only the world.</param>
    public PhysicsBody(CellGraph graph, BodyShape shape, ObjectShadows? shadows = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        ArgumentNullException.ThrowIfNull(shape);
        _graph = graph;
        Shape = shape;
        Shadows = shadows;
        LastSweep = new SweepDiagnostics(this);
    }

    /// <summary>The body's own transition, for ticks and placements it runs itself (and for <see cref="LastSweep"/>).</summary>
    internal Transition OwnTransition => _transition ??= new Transition(_graph);

    /// <summary>The body's own transition if it has made one (a body only a crowd has placed and ticked has not).</summary>
    internal Transition? OwnTransitionIfMade => _transition;

    /// <summary>The world the body moves in.</summary>
    internal CellGraph Graph => _graph;

    /// <summary>
    /// Retail <c>PhysicsState</c>: what the sweep reads of this body as a mover (ethereal, missile, gravity, edge
    /// slide) and as something others meet (ethereal, ignore-collisions, static, missile). <see cref="DefaultState"/> to begin with.
    /// </summary>
    public PhysicsState State { get; set; } = DefaultState;

    /// <summary>What kind of game object the body is, for the body-to-body rules (a creature, to begin with).</summary>
    public ObjectKind Kind { get; set; } = ObjectKind.Creature;

    /// <summary>The body a missile is aimed at: a targeted missile flies through every other creature (retail <c>targetID</c>).</summary>
    public PhysicsBody? MissileTarget { get; set; }

    /// <summary>The registry through which this body and others collide with each other (null: it meets only the world).</summary>
    public ObjectShadows? Shadows { get; }

    /// <summary>The cells this body is shadowed into (its transition's cell array at its last commit): a copy, made on each call.</summary>
    public IReadOnlyList<CellId> ShadowCells => _shadowCells.ToArray();

    public BodyShape Shape { get; }

    /// <summary>The committed position (landblock-local to <see cref="Position.Cell"/>).</summary>
    public Position Position { get; private set; }

    /// <summary>The committed cell: the answer to "which cell is this object in" (null until placed).</summary>
    public ObjCell? Cell { get; private set; }

    /// <summary>The committed cell's id (<see cref="CellId.None"/> until placed).</summary>
    public CellId CellId => Cell?.Id ?? CellId.None;

    /// <summary>Velocity in metres per second (gravity, jumps, pushes; walking is the tick's walk velocity).</summary>
    public Vector3 Velocity { get; set; }

    public float Friction { get; set; } = PhysicsGlobals.DefaultFriction;

    /// <summary>How much of the speed into a surface comes back as a bounce.</summary>
    public float Elasticity { get; set; } = PhysicsGlobals.DefaultElasticity;

    /// <summary>The <see cref="PhysicsState.Gravity"/> bit of <see cref="State"/>.</summary>
    public bool HasGravity
    {
        get => (State & PhysicsState.Gravity) != 0;
        set => State = value ? State | PhysicsState.Gravity : State & ~PhysicsState.Gravity;
    }

    /// <summary>The <see cref="PhysicsState.EdgeSlide"/> bit of <see cref="State"/>: refuse to walk off ledges. Off by default: a person walks off and falls.</summary>
    public bool EdgeSlide
    {
        get => (State & PhysicsState.EdgeSlide) != 0;
        set => State = value ? State | PhysicsState.EdgeSlide : State & ~PhysicsState.EdgeSlide;
    }

    /// <summary>Whether the body touches something it rests on, and what (the contact plane).</summary>
    public BodyContact Contact { get; private set; }

    /// <summary>Touching a contact plane.</summary>
    public bool InContact => Contact.InContact;

    /// <summary>Standing on walkable ground (a contact plane no steeper than retail's floor slope).</summary>
    public bool OnWalkable => Contact.OnWalkable;

    /// <summary>The collision normal of the last tick, if it hit something.</summary>
    public Vector3? LastCollisionNormal { get; private set; }

    /// <summary>
    /// Raised when the committed cell changes: on the first placement too, from <see cref="CellId.None"/>
    /// (0x00000000) to the body's cell, and on every later placement that lands in another cell.
    /// <see cref="CellChangedEventArgs.Reason"/> tells a crossing from a placement or a restore.
    /// </summary>
    public event EventHandler<CellChangedEventArgs>? CellChanged;

    /// <summary>Transitions run since creation (one per quantum that moved, plus placements).</summary>
    public long TransitionCount { get; private set; }

    /// <summary>What the last sweep did (its sub-steps, candidate, cell array): read-only, for captures and tools.</summary>
    public SweepDiagnostics LastSweep { get; }

    /// <summary>The contact plane is a sphere's or cylinder's top (retail treats it like water for lifting; see <see cref="CollisionInfo.ContactPlaneOnShape"/>).</summary>
    private bool _contactOnShape;

    private bool SlidingNormalValid { get; set; }
    private Vector3 SlidingNormal { get; set; }
    private int FramesStationaryFall { get; set; }

    /// <summary>
    /// The body's place in the shadow lists it is in (see <see cref="BodySnapshot.ShadowOrder"/>): a crowd sets it
    /// each time it re-registers the body, so it changes exactly when a tick commits a move.
    /// </summary>
    public long ShadowOrder { get; internal set; }

    /// <summary>The body's state between ticks, to move it to another process or save it (see <see cref="BodySnapshot"/>).</summary>
    /// <exception cref="InvalidOperationException">The body has not been placed, or a crowd is in the middle of a tick with it.</exception>
    public BodySnapshot Capture()
    {
        if (Cell == null) throw new InvalidOperationException("the body has not been placed");
        if (_shadowsPending) throw new InvalidOperationException("the body is in the middle of a crowd's tick: capture it between ticks");
        return new BodySnapshot(Position, Velocity, State, Kind, Friction, Elasticity, Contact, _contactOnShape, SlidingNormalValid ? SlidingNormal : null,
            FramesStationaryFall, LastCollisionNormal, _pendingTime, TransitionCount, ShadowOrder, _shadowCells.ToArray());
    }

    /// <summary>
    /// Makes this body the one <paramref name="snapshot"/> was taken of: its cell, position and all its motion state,
    /// set as they were (no sweep, no placement: the snapshot's cell is the latch the next tick starts from). Its
    /// shadows move to the snapshot's cells, each list taking it at the place its <see cref="BodySnapshot.ShadowOrder"/>
    /// gives. Raises <see cref="CellChanged"/> when the cell differs from the one held.
    /// </summary>
    /// <exception cref="ArgumentException">The snapshot's cell is not in this body's world, or a number in it is not finite.</exception>
    /// <exception cref="InvalidOperationException">A crowd is in the middle of a tick with this body.</exception>
    public void Restore(BodySnapshot snapshot)
    {
        ArgumentNullException.ThrowIfNull(snapshot);
        if (_shadowsPending) throw new InvalidOperationException("the body is in the middle of a crowd's tick: restore it between ticks");
        var p = snapshot.Position;
        if (!Finite(p.Origin) || !Finite(snapshot.Velocity) || !float.IsFinite(p.Frame.Orientation.X + p.Frame.Orientation.Y + p.Frame.Orientation.Z + p.Frame.Orientation.W)
            || !double.IsFinite(snapshot.PendingTime) || snapshot.PendingTime < 0)
            throw new ArgumentException($"the snapshot of a body in {p.Cell} holds a number that is not finite", nameof(snapshot));
        var cell = (p.Cell.IsLandCell || p.Cell.IsEnvCell ? _graph.GetVisible(p.Cell) : null)
            ?? throw new ArgumentException($"the snapshot's cell {p.Cell} is not in this world", nameof(snapshot));
        foreach (var shadow in snapshot.ShadowCells)
            if (!shadow.IsLandCell && !shadow.IsEnvCell) throw new ArgumentException($"the snapshot's shadow cell {shadow} is not a cell id", nameof(snapshot));
        var old = CellId;
        Position = p;
        Cell = cell;
        Velocity = snapshot.Velocity;
        State = snapshot.State;
        Kind = snapshot.Kind;
        Friction = snapshot.Friction;
        Elasticity = snapshot.Elasticity;
        Contact = snapshot.Contact;
        _contactOnShape = snapshot.ContactOnShape;
        SlidingNormalValid = snapshot.SlidingNormal.HasValue;
        SlidingNormal = snapshot.SlidingNormal ?? default;
        FramesStationaryFall = snapshot.FramesStationaryFall;
        LastCollisionNormal = snapshot.LastCollisionNormal;
        _pendingTime = snapshot.PendingTime;
        TransitionCount = snapshot.TransitionCount;
        RemoveShadows();
        ShadowOrder = snapshot.ShadowOrder;
        foreach (var shadow in snapshot.ShadowCells)
        {
            if (_shadowCells.Contains(shadow)) continue;
            _shadowCells.Add(shadow);
            Shadows?.InsertInOrder(shadow, this);
        }
        if (old != cell.Id) CellChanged?.Invoke(this, new CellChangedEventArgs(old, cell.Id, Position, CellChangeReason.Restore));
    }

    private static bool Finite(Vector3 v) => float.IsFinite(v.X) && float.IsFinite(v.Y) && float.IsFinite(v.Z);

    /// <summary>
    /// Spawn or teleport: retail placement, the only place a cell is resolved from scratch. Finds a starting cell
    /// for the point (an EnvCell containing the foot centre, else the land cell under it), then resolves overlaps
    /// (the nearest clear spot within 4 m when the requested one is blocked) and settles onto the ground.
    /// </summary>
    /// <param name="requested">Where to put the body: a cell id (an EnvCell, or any land cell of the landblock) and a landblock-local point.</param>
    /// <param name="keepVelocity">Keep the body's velocity (a teleport mid-flight); by default placement stops it.</param>
    /// <exception cref="ArgumentException">The position is not finite or the cell id is out of range.</exception>
    /// <exception cref="PlacementException">No cell holds the point, or every spot near it is blocked.</exception>
    public void Place(Position requested, bool keepVelocity = false) => PlaceWith(null, requested, keepVelocity);

    /// <summary><see cref="Place"/> with a borrowed transition (a crowd's: see <see cref="BodyCrowd.Add"/>), or the body's own when null.</summary>
    internal void PlaceWith(Transition? borrowed, Position requested, bool keepVelocity)
    {
        var o = requested.Frame.Origin;
        if (!float.IsFinite(o.X) || !float.IsFinite(o.Y) || !float.IsFinite(o.Z))
            throw new ArgumentException($"position {o} in {requested.Cell} is not finite", nameof(requested));
        if (!requested.Cell.IsInRange) throw new ArgumentException($"{requested.Cell} is not a valid cell id", nameof(requested));
        var start = PlacementStart.Find(_graph, Shape, requested) ?? throw new PlacementException($"no cell contains {o} near {requested.Cell}");
        var t = borrowed ?? OwnTransition; // made only once the arguments are known good
        InitTransition(t);
        t.SpherePath.InitPath(start.Cell, null, start.Position);
        TransitionCount++;
        if (!t.FindValidPosition() || t.SpherePath.CurCell == null)
            throw new PlacementException($"cannot place a body at {o} in {start.Cell.Id}: the spot is blocked");
        if (!keepVelocity) Velocity = Vector3.Zero;
        SetPositionInternal(t, CellChangeReason.Placement);
    }

    /// <summary>
    /// Advances the body by <paramref name="seconds"/> of game time, walking with <paramref name="walkVelocity"/>
    /// (the animation's root motion, horizontal, metres per second; applied only on walkable ground). Like
    /// <see cref="UpdateObject"/> but a remainder of exactly one minimum quantum (1/30 s) is stepped now rather than
    /// carried over, so a caller at 30 Hz moves every tick (retail's strict test would step every other tick,
    /// with double steps, because 1/30 is not greater than 1/30).
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public void Tick(double seconds, Vector3 walkVelocity) => Advance(OwnTransition, seconds, walkVelocity, PhysicsGlobals.MinQuantum - QuantumTolerance);

    /// <summary><see cref="Tick"/> with a borrowed transition (a crowd worker's).</summary>
    internal void TickWith(Transition t, double seconds, Vector3 walkVelocity) => Advance(t, seconds, walkVelocity, PhysicsGlobals.MinQuantum - QuantumTolerance);

    /// <summary>
    /// Retail <c>CPhysicsObj::update_object</c>'s quantum rule, exactly: time accumulates; more than 2 s at once is
    /// dropped; it is stepped in quanta of at most 0.1 s, and a remainder is stepped only when it is strictly greater
    /// than 1/30 s (else it waits for the next call). Use <see cref="Tick"/> unless you need that rule bit for bit.
    /// </summary>
    public void UpdateObject(double seconds, Vector3 walkVelocity) => Advance(OwnTransition, seconds, walkVelocity, PhysicsGlobals.MinQuantum);

    /// <summary>Slack under which <see cref="Tick"/> treats a remainder as a whole minimum quantum (float time steps rarely sum exactly).</summary>
    private const double QuantumTolerance = 1e-6;

    [MethodImpl(SweepCompilation.Hot)]
    private void Advance(Transition t, double seconds, Vector3 walkVelocity, double minQuantum)
    {
        if (Cell == null) throw new InvalidOperationException("the body has not been placed");
        if (!double.IsFinite(seconds) || seconds < 0) throw new ArgumentOutOfRangeException(nameof(seconds), seconds, "a finite, non-negative time");
        if (!float.IsFinite(walkVelocity.X) || !float.IsFinite(walkVelocity.Y) || !float.IsFinite(walkVelocity.Z))
            throw new ArgumentException($"walk velocity {walkVelocity} is not finite", nameof(walkVelocity));
        if ((State & PhysicsState.Static) != 0) return; // static objects never move (retail does not update them)
        _pendingTime += seconds;
        if (_pendingTime > PhysicsGlobals.HugeQuantum)
        {
            _pendingTime = 0;
            return;
        }
        while (_pendingTime > PhysicsGlobals.MaxQuantum)
        {
            UpdateObjectInternal(t, (float)PhysicsGlobals.MaxQuantum, walkVelocity);
            _pendingTime -= PhysicsGlobals.MaxQuantum;
        }
        if (_pendingTime > minQuantum)
        {
            UpdateObjectInternal(t, (float)_pendingTime, walkVelocity);
            _pendingTime = 0;
        }
    }

    /// <summary>Takes the body out of every cell's shadow list (despawn); placing it again puts it back.</summary>
    public void RemoveShadows()
    {
        if (Shadows != null)
            for (int i = 0; i < _shadowCells.Count; i++) Shadows.Remove(_shadowCells[i], this);
        _shadowCells.Clear();
    }

    /// <summary>Retail <c>remove_shadows_from_cells</c> + <c>add_shadows_to_cell</c>: shadow into the transition's cell array.</summary>
    private void UpdateShadows(Transition t)
    {
        if (Shadows == null) return;
        CollectShadowCells(t, ref _pendingShadowCells);
        ApplyShadowCells(in _pendingShadowCells);
    }

    /// <summary>The cells of the transition's cell array and the body's own cell, each once.</summary>
    private void CollectShadowCells(Transition t, ref ShadowCellSet into)
    {
        into.Clear();
        var cells = t.CellArray;
        for (int i = 0; i < cells.Count; i++) into.AddUnique(cells[i].Id);
        if (Cell != null) into.AddUnique(Cell.Id);
    }

    /// <summary>
    /// Retail <c>remove_shadows_from_cells</c> then <c>add_shadows_to_cell</c>: afterwards the body is last in the
    /// list of each of <paramref name="cells"/> and in no other. A cell it stays in is re-entered in place, which
    /// leaves the lists as taking it out of every cell and putting it back would, with one look-up instead of four.
    /// </summary>
    private void ApplyShadowCells(in ShadowCellSet cells)
    {
        var shadows = Shadows!;
        for (int i = 0; i < _shadowCells.Count; i++)
            if (!cells.Contains(_shadowCells[i])) shadows.Remove(_shadowCells[i], this);
        for (int i = 0; i < cells.Count; i++)
            if (_shadowCells.Contains(cells[i])) shadows.MoveToEnd(cells[i], this);
            else shadows.Add(cells[i], this);
        _shadowCells.CopyFrom(cells);
    }

    /// <summary>
    /// Set by a crowd for the bodies it ticks in parallel: a commit records the cells to shadow into instead of
    /// writing the shared registry, which the crowd then applies between phases (<see cref="ApplyPendingShadows"/>).
    /// </summary>
    internal bool ShadowsDeferred
    {
        get => _shadowsDeferred;
        set => _shadowsDeferred = value;
    }

    private bool _shadowsDeferred;

    /// <summary>Where a <see cref="BodyCrowd"/> has scheduled this body this tick (written by the crowd alone).</summary>
    internal CrowdSlot Crowd;

    private void CapturePendingShadows(Transition t)
    {
        if (Shadows == null) return;
        CollectShadowCells(t, ref _pendingShadowCells);
        _shadowsPending = true;
    }

    /// <summary>Writes the shadows a deferred commit recorded (between a crowd's phases, by its workers at once: see <see cref="ObjectShadows"/>).</summary>
    /// <param name="order">The body's new <see cref="ShadowOrder"/>: later than every other body's in the cells it enters.</param>
    internal void ApplyPendingShadows(long order)
    {
        if (!_shadowsPending) return;
        _shadowsPending = false;
        ShadowOrder = order;
        ApplyShadowCells(in _pendingShadowCells);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private static ObjectInfoState KindState(ObjectKind kind)
    {
        var s = ObjectInfoState.None;
        if ((kind & ObjectKind.Player) != 0) s |= ObjectInfoState.IsPlayer;
        if ((kind & ObjectKind.PK) != 0) s |= ObjectInfoState.IsPK;
        if ((kind & ObjectKind.PKLite) != 0) s |= ObjectInfoState.IsPKLite;
        if ((kind & ObjectKind.Impenetrable) != 0) s |= ObjectInfoState.IsImpenetrable;
        return s;
    }

    /// <summary>Retail <c>UpdateObjectInternal</c>: one quantum.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    internal void UpdateObjectInternal(Transition t, float q, Vector3 walkVelocity)
    {
        LastSweep.Ran = false;
        var frame = Position.Frame;
        var origin = frame.Origin;
        // Root motion only on walkable ground: no steering in the air.
        if (OnWalkable) origin += walkVelocity * q;

        var a = InContact && OnWalkable || !HasGravity ? Vector3.Zero : new Vector3(0, 0, PhysicsGlobals.Gravity);
        var velocity = Velocity;
        float v2 = velocity.LengthSquared();
        if (v2 > 0)
        {
            if (v2 > PhysicsGlobals.MaxVelocity * PhysicsGlobals.MaxVelocity) velocity = Vector3.Normalize(velocity) * PhysicsGlobals.MaxVelocity;
            if (OnWalkable)
            {
                var normal = Contact.Plane.Normal;
                float along = Vector3.Dot(velocity, normal);
                if (along < 0.25f)
                {
                    velocity -= normal * along;
                    velocity *= MathF.Pow(1 - Friction, q);
                }
            }
            if (v2 - PhysicsGlobals.SmallVelocitySq < PhysicsGlobals.Epsilon) velocity = Vector3.Zero;
            origin += 0.5f * a * q * q + velocity * q;
        }
        Velocity = velocity + a * q;

        var desired = new Position(Position.Cell, new AFrame(origin, frame.Orientation));
        var delta = origin - frame.Origin;
        if (MathF.Abs(delta.X) < PhysicsGlobals.Epsilon && MathF.Abs(delta.Y) < PhysicsGlobals.Epsilon && MathF.Abs(delta.Z) < PhysicsGlobals.Epsilon)
            return; // no motion this quantum: nothing to sweep, the cell cannot change

        bool wasGrounded = OnWalkable;
        InitTransition(t);
        t.SpherePath.InitPath(Cell, Position, desired);
        TransitionCount++;
        LastSweep.Ran = ReferenceEquals(t, _transition);
        if (t.FindValidPosition() && t.SpherePath.CurCell != null)
        {
            if (t.ObjectInfo.VelocityStopped) Velocity = Vector3.Zero;
            SetPositionInternal(t);
            if (wasGrounded && !OnWalkable && Velocity.LengthSquared() == 0) Velocity = walkVelocity; // keep running momentum off a ledge
        }
        // A failed move leaves the body where it was; its velocity is kept (only a stop during the sweep clears it).
        else if (t.ObjectInfo.VelocityStopped) Velocity = Vector3.Zero;
    }

    /// <summary>Retail <c>get_object_info</c> and <c>OBJECTINFO::init</c>: the body's state as the sweep sees it.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private void InitTransition(Transition t)
    {
        var state = ObjectInfoState.None;
        if (EdgeSlide) state |= ObjectInfoState.EdgeSlide;
        bool missile = (State & PhysicsState.Missile) != 0;
        if (missile) state |= ObjectInfoState.PathClipped; // retail takes path clipping from Missile, not from PathClipped
        state |= KindState(Kind);
        t.Init(state, 1, Shape.StepUpHeight, Shape.StepDownHeight, HasGravity);
        t.ObjectInfo.StepDown = !missile;
        t.ObjectInfo.IsMissile = missile;
        t.ObjectInfo.Target = missile ? MissileTarget : null;
        t.ObjectInfo.Ethereal = (State & PhysicsState.Ethereal) != 0;
        t.Shadows = Shadows;
        t.Mover = this;
        var contact = Contact;
        if (contact.InContact)
        {
            // Retail get_object_info / check_contact: moving away from the plane, the body starts the sweep
            // without contact and only remembers the plane.
            if (Vector3.Dot(Velocity, contact.Plane.Normal) > PhysicsGlobals.Epsilon) t.InitLastKnownContactPlane(contact.PlaneCell, contact.Plane, contact.IsWater || _contactOnShape, _contactOnShape);
            else
            {
                state |= ObjectInfoState.Contact;
                if (contact.OnWalkable) state |= ObjectInfoState.OnWalkable;
                t.ObjectInfo.State = state;
                t.InitContactPlane(contact.PlaneCell, contact.Plane, contact.IsWater || _contactOnShape, _contactOnShape);
            }
        }
        if (SlidingNormalValid) t.InitSlidingNormal(SlidingNormal);
        t.CollisionInfo.FramesStationaryFall = FramesStationaryFall;
        t.SpherePath.InitSphere(Shape.Spheres, 1);
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::SetPositionInternal(CTransition*)</c>: commit the transition. The cell comes from
    /// the sweep (<c>sphere_path.curr_cell</c>) and is changed only when it differs from the held one. The one
    /// writer of <see cref="Cell"/>.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    internal void SetPositionInternal(Transition t, CellChangeReason reason = CellChangeReason.Crossing)
    {
        var path = t.SpherePath;
        var newCell = path.CurCell!;
        var old = Cell?.Id ?? CellId.None;
        Position = path.CurPos with { Cell = newCell.Id };
        Cell = newCell;

        var ci = t.CollisionInfo;
        bool wasOnWalkable = OnWalkable;
        Contact = ci.ContactPlaneValid
            ? new BodyContact(true, ObjectInfo.IsValidWalkable(ci.ContactPlane.Normal), ci.ContactPlane, ci.ContactPlaneCellId, ci.ContactPlaneIsWaterBed)
            : new BodyContact(false, false, ci.ContactPlane, ci.ContactPlaneCellId, false);
        _contactOnShape = ci.ContactPlaneValid && ci.ContactPlaneOnShape;
        SlidingNormalValid = ci.SlidingNormalValid;
        SlidingNormal = ci.SlidingNormal;
        LastCollisionNormal = ci.CollisionNormalValid ? ci.CollisionNormal : null;
        FramesStationaryFall = ci.FramesStationaryFall >= 3 ? 0 : ci.FramesStationaryFall;
        HandleAllCollisions(ci, wasOnWalkable);
        if (_shadowsDeferred) CapturePendingShadows(t);
        else UpdateShadows(t);
        // Last, once the body's state and shadows are whole: a handler may move other bodies or despawn this one.
        if (old != newCell.Id) CellChanged?.Invoke(this, new CellChangedEventArgs(old, newCell.Id, Position, reason));
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::handle_all_collisions</c>, the velocity part: a hit that is not walking on from
    /// ground to ground takes the speed into the surface away and gives back <see cref="Elasticity"/> of it; a
    /// stationary fall stops the body.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    private void HandleAllCollisions(CollisionInfo ci, bool wasOnWalkable)
    {
        // A missile that hit something is a missile no more (retail, unless what it hit ignores collisions).
        if ((State & PhysicsState.Missile) != 0 && ci.CollisionNormalValid && (ci.HitBody == null || (ci.HitBody.State & PhysicsState.IgnoreCollisions) == 0))
            State &= ~(PhysicsState.Missile | PhysicsState.AlignPath | PhysicsState.PathClipped);
        if (ci.FramesStationaryFall > 1)
        {
            Velocity = Vector3.Zero;
            return;
        }
        bool bounce = !(wasOnWalkable && OnWalkable);
        if (!bounce || !ci.CollisionNormalValid) return;
        if ((State & PhysicsState.Inelastic) != 0)
        {
            Velocity = Vector3.Zero;
            return;
        }
        float into = Vector3.Dot(Velocity, ci.CollisionNormal);
        if (into < 0) Velocity -= ci.CollisionNormal * (into * (Elasticity + 1));
    }
}

/// <summary>What a body rests on: its contact plane, whether that is walkable ground, and whether it is a water bed.</summary>
/// <param name="InContact">Touching the plane.</param>
/// <param name="OnWalkable">The plane is walkable ground (n.z at least retail's floor slope).</param>
/// <param name="Plane">The contact plane, in the frame of <paramref name="PlaneCell"/>'s landblock.</param>
/// <param name="PlaneCell">The cell whose frame the plane is expressed in.</param>
/// <param name="IsWater">The plane is the bed under water (retail <c>WaterContact</c>): the body stands in water.</param>
public readonly record struct BodyContact(bool InContact, bool OnWalkable, Plane Plane, CellId PlaneCell, bool IsWater);
