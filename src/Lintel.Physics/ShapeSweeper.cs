using System.Numerics;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>The outcome of a <see cref="ShapeSweeper"/> query.</summary>
/// <param name="Succeeded">The shape has a valid position (false: no cell holds the start, or it is blocked there).</param>
/// <param name="Position">Where the shape ended (landblock-local to <see cref="Cell"/>); the start when it failed.</param>
/// <param name="Cell">The cell the sweep carried the shape into (the same latch a body uses).</param>
/// <param name="ReachedTarget">It got to the requested point (within 1 mm).</param>
/// <param name="CollisionNormal">The normal of the last thing it hit, if any.</param>
public readonly record struct SweepResult(bool Succeeded, Position Position, CellId Cell, bool ReachedTarget, Vector3? CollisionNormal);

/// <summary>
/// Sweeps a shape through the world without a body: can a sphere of this size get from here to there (and which
/// cell does it end in), and where would a shape placed here stand. Runs the same retail transition a body runs —
/// sub-steps, the cell latch, slides along what it meets — with no gravity and no ground contact. One sweeper per
/// thread: it reuses one transition, so a query allocates nothing once warm.
/// </summary>
public sealed class ShapeSweeper
{
    private readonly CellGraph _graph;
    private readonly Transition _t;

    /// <param name="graph">The world to sweep through.</param>
    /// <param name="shadows">Bodies to collide with (null: the world alone).</param>
    public ShapeSweeper(CellGraph graph, ObjectShadows? shadows = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        _graph = graph;
        _t = new Transition(graph) { Shadows = shadows };
    }

    /// <summary>Where <paramref name="shape"/> placed at <paramref name="requested"/> would stand (retail placement: resolve the cell from scratch, take the nearest clear spot within 4 m, settle onto the ground).</summary>
    public SweepResult Place(BodyShape shape, Position requested)
    {
        Validate(shape, requested, nameof(requested));
        if (PlacementStart.Find(_graph, shape, requested) is not { } start) return Failed(requested);
        Init(shape, null, hasGravity: true);
        _t.SpherePath.InitPath(start.Cell, null, start.Position);
        return Result(_t.FindValidPosition(), requested, requested);
    }

    /// <summary>
    /// Sweeps <paramref name="shape"/> from <paramref name="from"/> towards <paramref name="to"/>, sliding along what it
    /// meets and crossing cells through their portals. The start's cell is resolved from scratch; <paramref name="to"/>
    /// may be in another landblock's frame.
    /// </summary>
    /// <param name="ignore">A body the sweep passes through (the one the query is made for).</param>
    public SweepResult Sweep(BodyShape shape, Position from, Position to, PhysicsBody? ignore = null)
    {
        Validate(shape, from, nameof(from));
        Validate(shape, to, nameof(to));
        if (PlacementStart.Find(_graph, shape, from) is not { } start) return Failed(from);
        Init(shape, ignore, hasGravity: false);
        _t.SpherePath.InitPath(start.Cell, start.Position, to);
        return Result(_t.FindValidPosition(), from, to);
    }

    private void Init(BodyShape shape, PhysicsBody? ignore, bool hasGravity)
    {
        _t.Init(ObjectInfoState.None, 1, shape.StepUpHeight, shape.StepDownHeight, hasGravity);
        _t.Mover = ignore;
        _t.SpherePath.InitSphere(shape.Spheres, 1);
    }

    private SweepResult Result(bool ok, Position start, Position target)
    {
        var path = _t.SpherePath;
        if (!ok || path.CurCell == null) return Failed(start);
        var end = path.CurPos with { Cell = path.CurCell.Id };
        var ci = _t.CollisionInfo;
        bool reached = end.OffsetTo(target).LengthSquared() < 1e-6f;
        return new SweepResult(true, end, end.Cell, reached, ci.CollisionNormalValid ? ci.CollisionNormal : null);
    }

    private static SweepResult Failed(Position start) => new(false, start, CellId.None, false, null);

    private static void Validate(BodyShape shape, Position p, string name)
    {
        ArgumentNullException.ThrowIfNull(shape);
        var o = p.Frame.Origin;
        if (!float.IsFinite(o.X) || !float.IsFinite(o.Y) || !float.IsFinite(o.Z))
            throw new ArgumentException($"position {o} in {p.Cell} is not finite", name);
        if (!p.Cell.IsInRange) throw new ArgumentException($"{p.Cell} is not a valid cell id", name);
    }
}
