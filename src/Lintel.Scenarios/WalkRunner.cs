using System.Numerics;
using Lintel.World;

namespace Lintel.Scenarios;

/// <summary>A committed cell change during a walk.</summary>
public sealed record CellChange(int Tick, CellId From, CellId To, Vector3 Position)
{
    /// <summary>
    /// No portal or land-cell edge lies between where the body was before the tick and where it is after it (the
    /// soak's invariant, <see cref="Soak.CellCrossing.Explains"/>): a membership change the geometry does not explain.
    /// </summary>
    public bool Spurious { get; init; }
}

/// <summary>The outcome of a walk.</summary>
public sealed record WalkResult(
    string Scenario,
    MembershipMode Mode,
    int Ticks,
    IReadOnlyList<CellChange> CellChanges,
    int SpuriousChanges,
    CellId FinalCell,
    Vector3 FinalPosition,
    float MaxPenetration,
    bool EndsGrounded,
    IReadOnlyList<CellId> VisitedCells,
    long Transitions,
    Position RequestedStart,
    Position Start)
{
    /// <summary>How far placement moved the start sideways (a blocked spot is replaced by the nearest clear one).</summary>
    public float StartShift
    {
        get
        {
            var d = RequestedStart.OffsetTo(Start);
            return MathF.Sqrt(d.X * d.X + d.Y * d.Y);
        }
    }
}

/// <summary>Runs a <see cref="WalkScenario"/> with a physics body on a world, tick by tick.</summary>
public sealed class WalkRunner
{
    private readonly CellGraph _graph;
    private readonly WorldManifest? _manifest;
    private readonly BodyShape _shape;

    public WalkRunner(CellGraph graph, WorldManifest? manifest, BodyShape shape)
    {
        _graph = graph;
        _manifest = manifest;
        _shape = shape;
    }

    /// <summary>Runs the scenario. <paramref name="onChange"/> sees each cell change as it happens; <paramref name="recorder"/> captures every tick.</summary>
    public WalkResult Run(WalkScenario scenario, MembershipMode mode, Action<CellChange>? onChange = null, WalkRecorder? recorder = null)
    {
        var start = scenario.ResolveStart(_manifest);
        var body = new PhysicsBody(_graph, _shape);
        var baseline = mode == MembershipMode.StaticRederive ? new StaticRederiveBaseline(_graph, body) : null;
        body.Place(start);
        var placed = body.Position;
        var changes = new List<CellChange>();
        var visited = new List<CellId> { body.Cell!.Id };
        int tick = 0;
        Position before = body.Position;
        float requested = 0;
        body.CellChanged += (_, e) =>
        {
            var c = new CellChange(tick, e.OldCell, e.NewCell, e.Position.Origin)
            {
                Spurious = tick > 0 && IsSpurious(_graph, _shape, e.OldCell, before.Frame, e.NewCell, e.Position.Frame,
                    MathF.Max(requested, body.LastSweep.Ran ? body.LastSweep.RequestedOffset.Length() : 0)),
            };
            changes.Add(c);
            if (!visited.Contains(e.NewCell)) visited.Add(e.NewCell);
            onChange?.Invoke(c);
        };
        recorder?.WriteHeader(scenario.Name, mode, _shape, scenario.TickSeconds, body.Position);
        float maxPenetration = Penetration.Measure(_graph, body);
        for (int r = 0; r < scenario.Repeat; r++)
        {
            foreach (var leg in scenario.Legs)
            {
                RouteFollower? route = leg.ToPlace == null ? null
                    : leg.Straight ? StraightTo(leg.ToPlace)
                    : new RouteFollower(PlanRoute(body, leg.ToPlace), body.Position.Cell);
                for (int i = 0; i < leg.Ticks; i++)
                {
                    Vector3 walk;
                    if (route is { } follower)
                    {
                        if (!follower.TryNextVelocity(body, leg.Speed, out walk)) break; // arrived
                        route = follower;
                    }
                    else walk = WalkVelocity(leg, body, start.Cell);
                    tick++;
                    before = body.Position;
                    requested = (body.Velocity * (float)scenario.TickSeconds + walk * (float)scenario.TickSeconds).Length();
                    var velocity = body.Velocity;
                    long transitions = body.TransitionCount;
                    body.Tick(scenario.TickSeconds, walk);
                    baseline?.AfterTick();
                    float pen = Penetration.Measure(_graph, body);
                    if (pen > maxPenetration) maxPenetration = pen;
                    recorder?.WriteTick(tick, before, velocity, walk, body.TransitionCount != transitions, body);
                }
            }
        }
        return new WalkResult(scenario.Name, mode, tick, changes, changes.Count(c => c.Spurious), body.Cell!.Id,
            body.Position.Origin, maxPenetration, body.OnWalkable, visited, body.TransitionCount, start, placed);
    }

    private RouteFollower StraightTo(string placeName)
    {
        var place = _manifest?.FindPlace(placeName) ?? throw new WorldDataException($"the world has no place '{placeName}'");
        return new RouteFollower([place.Point], place.CellId, arriveDistance: 0.05f);
    }

    private List<Vector3> PlanRoute(PhysicsBody body, string placeName)
    {
        var place = _manifest?.FindPlace(placeName) ?? throw new WorldDataException($"the world has no place {WorldDataException.Quote(placeName)}");
        return RoutePlanner.Route(_graph, body.Position, place.CellId, place.Point);
    }

    private static Vector3 WalkVelocity(WalkLeg leg, PhysicsBody body, CellId targetFrame)
    {
        if (leg.Velocity is { } v) return new Vector3(v[0], v[1], v[2]);
        if (leg.Towards is not { } t) return Vector3.Zero;
        var towards = new RouteFollower([new Vector3(t[0], t[1], t[2])], targetFrame, arriveDistance: 0.05f);
        return towards.TryNextVelocity(body, leg.Speed, out var walk) ? walk : Vector3.Zero;
    }

    /// <summary>
    /// Whether a committed change from <paramref name="from"/> to <paramref name="to"/> is spurious: the foot centre's
    /// path from the body's frame before the tick to its frame after it crosses no portal or land-cell edge leading
    /// from the one cell to the other, within the length of the move requested plus 2 cm (the sweep's real path
    /// bends) — as the soak's invariant decides (<see cref="Soak.CellCrossing.Explains"/>). A quick return across a
    /// real portal is two real crossings, however short.
    /// </summary>
    public static bool IsSpurious(CellGraph graph, BodyShape shape, CellId from, AFrame before, CellId to, AFrame after, float requested)
    {
        ArgumentNullException.ThrowIfNull(graph);
        ArgumentNullException.ThrowIfNull(shape);
        if (from == to || from == CellId.None) return false;
        var footBefore = before.LocalToGlobal(shape.Foot.Center);
        var footAfter = after.LocalToGlobal(shape.Foot.Center);
        return !Soak.CellCrossing.Explains(graph, from, footBefore, to, footAfter, requested + 0.02f);
    }
}
