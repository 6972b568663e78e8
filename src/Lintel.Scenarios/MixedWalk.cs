using System.Numerics;
using Lintel.World;

namespace Lintel.Scenarios;

/// <summary>
/// The benchmark walk: legs between named places (terrain, a door, rooms, stairs, a dungeon), routes planned
/// once, then walked one 1/30 s quantum per tick so that what is measured
/// is the sweep itself. Shared by `lintel bench walk` and the BenchmarkDotNet suite.
/// </summary>
public sealed class MixedWalk
{
    private readonly PhysicsBody _body;
    private readonly List<(Position Start, List<Vector3> Route)> _legs = [];

    /// <summary>The default mix on the sample world: street → cellar → street, the landblock seam, the dungeon.</summary>
    public static readonly (string From, string To)[] SampleLegs =
    [
        ("street.cottage-door", "cottage.cellar"),
        ("cottage.cellar", "street.cottage-door"),
        ("seam.west", "seam.east"),
        ("dungeon.entrance", "dungeon.lower-room"),
    ];

    public MixedWalk(CellGraph graph, WorldManifest manifest, BodyShape shape, IEnumerable<(string From, string To)> legs)
    {
        _body = new PhysicsBody(graph, shape);
        foreach (var (from, to) in legs)
        {
            var a = manifest.FindPlace(from) ?? throw new WorldDataException($"the world has no place '{from}'");
            var b = manifest.FindPlace(to) ?? throw new WorldDataException($"the world has no place '{to}'");
            _body.Place(new Position(a.CellId, a.Point));
            _legs.Add((_body.Position, RoutePlanner.Route(graph, _body.Position, b.CellId, b.Point)));
        }
        if (_legs.Count == 0) throw new ArgumentException("a mixed walk needs at least one leg", nameof(legs));
    }

    /// <summary>Walks every leg once; returns the transitions run.</summary>
    public long Run() => Run(long.MaxValue);

    /// <summary>
    /// Walks the legs in order, from the first, and stops after the tick that brings the transitions run to at least
    /// <paramref name="atLeast"/> (or after every leg once); returns the transitions run. For timing a process's
    /// first N transitions (`lintel bench walk --cold`).
    /// </summary>
    public long Run(long atLeast)
    {
        long before = _body.TransitionCount;
        foreach (var (start, route) in _legs)
        {
            _body.Place(start);
            var follower = new RouteFollower(route, start.Cell);
            for (int i = 0; i < 3000 && follower.TryNextVelocity(_body, 4, out var walk); i++)
            {
                _body.Tick(1.0 / 30, walk);
                if (_body.TransitionCount - before >= atLeast) return _body.TransitionCount - before;
            }
        }
        return _body.TransitionCount - before;
    }

    /// <summary>Transitions of the walks alone, excluding placements (for per-transition measures).</summary>
    public long TransitionCount => _body.TransitionCount;
}
