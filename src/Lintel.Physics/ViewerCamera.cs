using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>
/// The third-person camera (retail <c>SmartBox::update_viewer</c>): every frame a small viewer sphere is swept from
/// the body's head to where the camera wants to be, with the viewer branches of the sweep (path-clipped, perfect
/// clip), so the camera stops short of walls, terrain and objects — it never shows the inside of a wall — and its
/// cell is carried through the sweep from the body's cell, crossing only the portals the boom really crosses.
/// That cell, not one re-derived from the eye, is what PView should be rooted at — in first person too
/// (<see cref="UpdateFirstPerson"/>): the eye's cell, carried from the body's up to the head, not the body's. The camera
/// passes through creatures. One camera per thread: it reuses one transition, so an update allocates nothing once warm.
/// </summary>
public sealed class ViewerCamera
{
    /// <summary>Retail's viewer sphere: centred on the eye, 0.3 m in radius (it does not grow with the body's scale).</summary>
    public static readonly Sphere ViewerSphere = new(Vector3.Zero, 0.3f);

    /// <summary>Retail's pivot: 1.5 m above the body's origin (<c>set_viewer_home</c>).</summary>
    public static readonly Vector3 DefaultPivotOffset = new(0, 0, 1.5f);

    private static readonly Sphere[] ViewerSpheres = [ViewerSphere];
    private static readonly BodyShape ViewerShape = new(ViewerSpheres, 0, 0, 0, ViewerSphere.Radius);

    private readonly CellGraph _graph;
    private readonly Transition _t;

    /// <param name="graph">The world the camera moves in.</param>
    /// <param name="shadows">The bodies it meets (it passes through creatures; null: the world alone).</param>
    public ViewerCamera(CellGraph graph, ObjectShadows? shadows = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        _graph = graph;
        _t = new Transition(graph) { Shadows = shadows };
    }

    /// <summary>Where the boom starts, in the body's frame (rotated with it).</summary>
    public Vector3 PivotOffset { get; set; } = DefaultPivotOffset;

    /// <summary>The eye (the viewer sphere's centre), landblock-local to <see cref="Position"/>'s cell.</summary>
    public Position Position { get; private set; }

    /// <summary>The camera's cell: carried through the sweep, as a body's is (null before the first update, or when no cell holds it).</summary>
    public ObjCell? Cell { get; private set; }

    /// <summary>The camera's cell id (<see cref="CellId.None"/> when it has none).</summary>
    public CellId CellId => Cell?.Id ?? CellId.None;

    /// <summary>The last update stopped short of the sought position (something was in the way).</summary>
    public bool Clipped { get; private set; }

    /// <summary>The normal of what stopped the camera, if anything did.</summary>
    public Vector3? CollisionNormal { get; private set; }

    /// <summary>Raised when the camera's cell changes.</summary>
    public event EventHandler<CellChangedEventArgs>? CellChanged;

    /// <summary>
    /// Retail <c>SmartBox::update_viewer</c>: sweeps the camera from <paramref name="body"/>'s head (its origin plus
    /// <see cref="PivotOffset"/>) towards <paramref name="sought"/> (any landblock's frame). The cell is carried all the
    /// way from the body's: the viewer sphere first rises from the centre of the body's foot sphere — the point the body's
    /// latch keeps inside the body's cell, and the sphere lies within it, so the start is always clear — to the head,
    /// crossing whatever portal lies between (a doorway leaning over the body, a hatch overhead), then goes on to the
    /// sought eye. Nothing is re-derived from the position. For a first-person eye, seek the eye itself (the head plus the
    /// eye's offset): <see cref="CellId"/> is then the cell holding the eye — PView's root — while the body's cell stays
    /// the body's. The camera passes through the body.
    /// </summary>
    /// <exception cref="InvalidOperationException">The body has not been placed.</exception>
    /// <exception cref="ArgumentException"><paramref name="sought"/> is not finite or not a valid cell id.</exception>
    public void Update(PhysicsBody body, Position sought)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (body.Cell is not { } bodyCell) throw new InvalidOperationException("the body has not been placed");
        Validate(sought, nameof(sought));
        var frame = body.Position.Frame;
        var foot = new Position(body.Position.Cell, new AFrame(frame.LocalToGlobal(body.Shape.Foot.Center), frame.Orientation));
        var head = new Position(body.Position.Cell, new AFrame(frame.Origin + Vector3.Transform(PivotOffset, frame.Orientation), frame.Orientation));
        // Foot to head, then head to the eye: the boom starts where the head really is, in the cell that really holds it.
        if (!TrySweep(bodyCell, foot, head, body, out var atHead, out var headCell))
        {
            Commit(foot, bodyCell, clipped: true, null); // cannot happen for a placed body: the sphere starts inside its foot sphere
            return;
        }
        if (!TrySweep(headCell, atHead, sought, body, out var at, out var cell))
        {
            Commit(atHead, headCell, clipped: true, null);
            return;
        }
        var ci = _t.CollisionInfo;
        Commit(at, cell, at.OffsetTo(sought).LengthSquared() > 1e-6f, ci.CollisionNormalValid ? ci.CollisionNormal : null);
    }

    /// <summary>
    /// The first-person eye: <see cref="Update(PhysicsBody, Position)"/> seeking the point <paramref name="eyeOffset"/>
    /// above the body's origin (in its frame), so <see cref="Position"/> is the eye and <see cref="CellId"/> its cell.
    /// </summary>
    public void UpdateFirstPerson(PhysicsBody body, Vector3 eyeOffset)
    {
        ArgumentNullException.ThrowIfNull(body);
        if (body.Cell == null) throw new InvalidOperationException("the body has not been placed");
        var frame = body.Position.Frame;
        Update(body, new Position(body.Position.Cell, new AFrame(frame.Origin + Vector3.Transform(eyeOffset, frame.Orientation), frame.Orientation)));
    }

    /// <summary>
    /// The same sweep from an explicit head position, for tools without a body: the head's cell is resolved from
    /// scratch (the named cell or one of its stab list, else the land cell under the point or its building).
    /// </summary>
    /// <exception cref="ArgumentException">A position is not finite or not a valid cell id.</exception>
    /// <returns>False when no cell holds the head (the camera then has no cell).</returns>
    public bool Update(Position head, Position sought)
    {
        Validate(head, nameof(head));
        Validate(sought, nameof(sought));
        if (PlacementStart.Find(_graph, ViewerShape, head) is not { } start)
        {
            Commit(head, null, clipped: true, null);
            return false;
        }
        Sweep(start.Cell, start.Position, sought, null);
        return true;
    }

    private void Sweep(ObjCell start, Position begin, Position sought, PhysicsBody? body)
    {
        if (TrySweep(start, begin, sought, body, out var at, out var cell))
        {
            var ci = _t.CollisionInfo;
            Commit(at, cell, at.OffsetTo(sought).LengthSquared() > 1e-6f, ci.CollisionNormalValid ? ci.CollisionNormal : null);
        }
        else if (PlacementStart.Find(_graph, ViewerShape, sought) is { } there) Commit(there.Position, there.Cell, clipped: false, null);
        else Commit(begin, null, clipped: true, null); // retail: the viewer at the player, with no cell (nothing is drawn)
    }

    /// <summary>One viewer-sphere sweep from <paramref name="begin"/> in <paramref name="start"/> towards <paramref name="sought"/>: where it stopped and the cell it carried there.</summary>
    private bool TrySweep(ObjCell start, Position begin, Position sought, PhysicsBody? body, out Position at, [System.Diagnostics.CodeAnalysis.NotNullWhen(true)] out ObjCell? cell)
    {
        var t = _t;
        var state = ObjectInfoState.IsViewer | ObjectInfoState.PathClipped | ObjectInfoState.FreeRotate | ObjectInfoState.PerfectClip;
        if (body != null && (body.Kind & ObjectKind.Player) != 0) state |= ObjectInfoState.IsPlayer;
        t.Init(state, 1, body?.Shape.StepUpHeight ?? 0, body?.Shape.StepDownHeight ?? 0, hasGravity: false);
        t.ObjectInfo.Ethereal = body != null && (body.State & PhysicsState.Ethereal) != 0;
        t.Mover = body;
        t.SpherePath.InitSphere(ViewerSpheres, 1);
        // The sought point, re-expressed in the start's landblock; its orientation is kept.
        var end = new Position(begin.Cell, new AFrame(sought.Frame.Origin + LandDefs.GetBlockOffset(begin.Cell, sought.Cell), sought.Frame.Orientation));
        t.SpherePath.InitPath(start, begin, end);
        if (t.FindValidPosition() && t.SpherePath.CurCell is { } c)
        {
            at = t.SpherePath.CurPos with { Cell = c.Id };
            cell = c;
            return true;
        }
        at = begin;
        cell = null;
        return false;
    }

    private void Commit(Position at, ObjCell? cell, bool clipped, Vector3? normal)
    {
        var old = CellId;
        Position = at;
        Cell = cell;
        Clipped = clipped;
        CollisionNormal = normal;
        if (old != CellId) CellChanged?.Invoke(this, new CellChangedEventArgs(old, CellId, at));
    }

    private static void Validate(Position p, string name)
    {
        var o = p.Frame.Origin;
        if (!float.IsFinite(o.X) || !float.IsFinite(o.Y) || !float.IsFinite(o.Z))
            throw new ArgumentException($"position {o} in {p.Cell} is not finite", name);
        if (!p.Cell.IsInRange) throw new ArgumentException($"{p.Cell} is not a valid cell id", name);
    }
}
