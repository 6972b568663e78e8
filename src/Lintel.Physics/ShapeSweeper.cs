using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>The outcome of a <see cref="ShapeSweeper"/> query.</summary>
/// <param name="Succeeded">The shape has a valid position (false: no cell holds the start, or it is blocked there).</param>
/// <param name="Position">Where the shape ended (landblock-local to <see cref="Cell"/>); the start when it failed.</param>
/// <param name="Cell">The cell the sweep carried the shape into (the same latch a body uses).</param>
/// <param name="ReachedTarget">It got to the requested point (within 1 mm).</param>
/// <param name="CollisionNormal">The normal of the last thing it hit, if any.</param>
public readonly record struct SweepResult(bool Succeeded, Position Position, CellId Cell, bool ReachedTarget, Vector3? CollisionNormal);

/// <summary>What a shot struck.</summary>
public enum ImpactKind
{
    /// <summary>Nothing: the shot flew its whole time.</summary>
    None,

    /// <summary>An EnvCell's own walls, floor or ceiling (its physics BSP).</summary>
    CellGeometry,
    Terrain,

    /// <summary>A building's outer shell.</summary>
    BuildingShell,

    /// <summary>A static object (a part's physics BSP, or a Setup's cylinders and spheres) — scenery included.</summary>
    StaticObject,

    /// <summary>Another body (see <see cref="ShotResult.Body"/>).</summary>
    Body,
}

/// <summary>The outcome of <see cref="ShapeSweeper.Shoot"/>.</summary>
/// <param name="Succeeded">The shot was fired (false: no cell holds the start, or it starts inside something).</param>
/// <param name="What">What it struck; <see cref="ImpactKind.None"/> when it flew its whole time.</param>
/// <param name="Body">The body it struck, when <paramref name="What"/> is <see cref="ImpactKind.Body"/>.</param>
/// <param name="Position">The projectile's centre where it struck (or where its flight ended), landblock-local to <paramref name="Cell"/>.</param>
/// <param name="Cell">The cell the sweep carried the projectile into.</param>
/// <param name="Point">The point of contact: the centre less the normal times the radius (the centre itself when nothing was struck).</param>
/// <param name="Normal">The struck surface's normal (zero when nothing was struck).</param>
/// <param name="Time">Seconds from the launch to the impact (or the end of the flight).</param>
public readonly record struct ShotResult(bool Succeeded, ImpactKind What, PhysicsBody? Body, Position Position, CellId Cell, Vector3 Point, Vector3 Normal, double Time)
{
    /// <summary>The shot struck something.</summary>
    public bool Hit => What != ImpactKind.None;
}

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

    /// <summary>Radius of <see cref="Shoot"/>'s projectile sphere unless another is given.</summary>
    public const float DefaultProjectileRadius = 0.1f;

    private Sphere[] _projectile = [];
    private BodyShape? _projectileShape; // kept while the radius is the same, so a shot allocates nothing

    /// <summary>
    /// Fires a projectile sphere (centred on <paramref name="from"/>) with <paramref name="velocity"/>: retail's
    /// path-clipped missile sweep, one 1/30 s quantum at a time (falling when <paramref name="gravity"/>), stopping
    /// at the first thing it meets — cell walls, terrain, static objects and scenery, building shells, other bodies
    /// (except the shooter) — with the perfect clip's time of impact (retail <c>collide_with_pt</c> /
    /// <c>collide_with_point</c>), so the reported centre touches what was struck. The projectile carries its cell
    /// through every sub-step, crossing doors and landblock seams as a body does. (A retail missile object does not
    /// ask for the perfect clip: a <see cref="PhysicsBody"/> with <see cref="PhysicsState.Missile"/> stops at its last
    /// clear sub-step instead.)
    /// </summary>
    /// <param name="shooter">A body the shot passes through (who fired it).</param>
    /// <exception cref="ArgumentException">A position, velocity or radius is not finite, or the duration is not positive.</exception>
    public ShotResult Shoot(Position from, Vector3 velocity, float radius = DefaultProjectileRadius, double seconds = 2, bool gravity = false, PhysicsBody? shooter = null)
    {
        if (!float.IsFinite(velocity.X) || !float.IsFinite(velocity.Y) || !float.IsFinite(velocity.Z))
            throw new ArgumentException($"velocity {velocity} is not finite", nameof(velocity));
        if (!(radius > 0) || !float.IsFinite(radius)) throw new ArgumentException($"radius {radius} must be positive and finite", nameof(radius));
        if (!(seconds > 0) || !double.IsFinite(seconds)) throw new ArgumentException($"flight time {seconds} must be positive and finite", nameof(seconds));
        if (_projectileShape == null || _projectileShape.Radius != radius)
        {
            _projectile = [new Sphere(Vector3.Zero, radius)];
            _projectileShape = new BodyShape(_projectile, 0, 0, 0, radius);
        }
        var shape = _projectileShape;
        Validate(shape, from, nameof(from));
        if (PlacementStart.Find(_graph, shape, from) is not { } start) return Missed(from, CellId.None, 0, succeeded: false);
        ObjCell cell = start.Cell;
        var pos = start.Position;
        var v = velocity;
        var g = gravity ? new Vector3(0, 0, PhysicsGlobals.Gravity) : Vector3.Zero;
        double elapsed = 0;
        const float quantum = (float)PhysicsGlobals.MinQuantum;
        while (elapsed < seconds)
        {
            float q = (float)Math.Min(quantum, seconds - elapsed);
            var offset = v * q + 0.5f * g * q * q;
            v += g * q;
            var end = new Position(pos.Cell, new AFrame(pos.Frame.Origin + offset, pos.Frame.Orientation));
            _t.Init(ObjectInfoState.PathClipped | ObjectInfoState.PerfectClip, 1, 0, 0, hasGravity: false);
            _t.ObjectInfo.StepDown = false;
            _t.ObjectInfo.IsMissile = true;
            _t.Mover = shooter;
            _t.SpherePath.InitSphere(_projectile, 1);
            _t.SpherePath.InitPath(cell, pos, end);
            if (!_t.FindValidPosition() || _t.SpherePath.CurCell == null) return Missed(pos, cell.Id, elapsed, succeeded: false);
            var reached = _t.SpherePath.CurPos with { Cell = _t.SpherePath.CurCell.Id };
            var ci = _t.CollisionInfo;
            if (ci.CollisionNormalValid)
            {
                float asked = offset.Length();
                double fraction = asked > 0 ? Math.Clamp(pos.OffsetTo(reached).Length() / asked, 0, 1) : 0;
                var n = ci.CollisionNormal;
                return new ShotResult(true, ci.HitKind == ImpactKind.None ? ImpactKind.CellGeometry : ci.HitKind, ci.HitBody, reached, reached.Cell,
                    reached.Frame.Origin - n * radius, n, elapsed + q * fraction);
            }
            pos = reached;
            cell = _t.SpherePath.CurCell;
            elapsed += q;
        }
        return Missed(pos, cell.Id, elapsed, succeeded: true);
    }

    private static ShotResult Missed(Position at, CellId cell, double time, bool succeeded) =>
        new(succeeded, ImpactKind.None, null, at, cell, at.Frame.Origin, Vector3.Zero, time);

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
