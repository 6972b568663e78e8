using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;

namespace Lintel.Scenarios;

/// <summary>
/// Walks a body along a route of waypoints given in one landblock's frame (the frame of the position the route
/// was planned from), re-expressing each waypoint in the body's current landblock so routes survive seams.
/// </summary>
public struct RouteFollower
{
    /// <summary>By default, within this horizontal distance a waypoint counts as reached.</summary>
    public const float DefaultArriveDistance = 0.25f;

    private readonly List<Vector3> _route;
    private readonly CellId _frame;
    private readonly float _arrive;
    private int _next;

    public RouteFollower(List<Vector3> route, CellId frame, float arriveDistance = DefaultArriveDistance)
    {
        _route = route;
        _frame = frame;
        _arrive = arriveDistance;
        _next = 0;
    }

    public readonly bool Arrived => _next >= _route.Count;

    /// <summary>The route's total horizontal-and-vertical length, for tick budgets.</summary>
    public readonly float Length
    {
        get
        {
            float length = 0;
            for (int k = 1; k < _route.Count; k++) length += Vector3.Distance(_route[k - 1], _route[k]);
            return length;
        }
    }

    /// <summary>
    /// The walking velocity towards the next unreached waypoint at <paramref name="speed"/>, slowing on arrival;
    /// false when the route is done.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public bool TryNextVelocity(PhysicsBody body, float speed, out Vector3 velocity)
    {
        while (_next < _route.Count)
        {
            var d = ToBody(body, _route[_next]) - body.Position.Origin;
            d.Z = 0;
            float len = d.Length();
            if (len >= _arrive)
            {
                velocity = d / len * MathF.Min(speed, len * 30);
                return true;
            }
            _next++;
        }
        velocity = Vector3.Zero;
        return false;
    }

    /// <summary>A point of the route's frame in the body's current landblock frame.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    private readonly Vector3 ToBody(PhysicsBody body, Vector3 point) =>
        point - LandDefs.GetBlockOffset(_frame.LandBlockId, body.Position.Cell.LandBlockId);
}
