using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Plane = Lintel.World.Plane;

namespace Lintel.Scenarios.Soak;

/// <summary>
/// Whether a committed cell change is explained by the geometry between the two positions: the foot centre's
/// straight path from where it was to where it is must pass through a chain of connections from the old cell to
/// the new one — a portal polygon between two EnvCells, an EnvCell's exit portal to the land outside, or the edge
/// (or corner) two land cells share — each within <c>tolerance</c> of the path. The sweep's real path bends
/// (slides, steps), so the tolerance is the length of the move requested; a change with no such chain is a cell
/// change without a crossing (a teleport, a cell picked through a wall, a fall out of an interior).
/// </summary>
public static class CellCrossing
{
    /// <summary>Most connections one tick may cross (a tick moves at most 1.7 m).</summary>
    public const int MaxHops = 3;

    /// <summary>
    /// True when the foot centre's path from <paramref name="from"/> (in <paramref name="fromCell"/>'s landblock
    /// frame) to <paramref name="to"/> (in <paramref name="toCell"/>'s) crosses from the one cell into the other.
    /// </summary>
    public static bool Explains(CellGraph graph, CellId fromCell, Vector3 from, CellId toCell, Vector3 to, float tolerance)
    {
        if (fromCell == toCell) return true;
        // Both ends in the old cell's landblock frame.
        var b = to - LandDefs.GetBlockOffset(toCell, fromCell);
        var frame = fromCell;
        var seen = new HashSet<CellId> { fromCell };
        var layer = new List<CellId> { fromCell };
        for (int hop = 0; hop < MaxHops && layer.Count > 0; hop++)
        {
            var next = new List<CellId>();
            foreach (var id in layer)
            {
                foreach (var n in Neighbours(graph, id, toCell, frame, from, b, tolerance))
                {
                    if (n == toCell) return true;
                    if (seen.Add(n)) next.Add(n);
                }
            }
            layer = next;
        }
        return false;
    }

    /// <summary>The cells reachable from <paramref name="id"/> through a connection within the tolerance of the path a→b.</summary>
    private static IEnumerable<CellId> Neighbours(CellGraph graph, CellId id, CellId target, CellId frame, Vector3 a, Vector3 b, float tol)
    {
        if (id.IsEnvCell)
        {
            if (graph.GetEnvCell(id) is not { } env) yield break;
            bool exitCrossed = false;
            for (int i = 0; i < env.Portals.Count; i++)
            {
                var portal = env.Portals[i];
                if (!PortalNear(env, portal.PolygonIndex, frame, a, b, tol)) continue;
                if (portal.ExitsToOutside) exitCrossed = true;
                else yield return portal.OtherCell;
            }
            if (exitCrossed)
                foreach (var land in LandCellsNear(frame, a, b, tol)) yield return land;
            yield break;
        }
        if (!id.IsLandCell) yield break;
        // Land to land: the shared edge or corner.
        var (x0, y0) = (id.GlobalCellX, id.GlobalCellY);
        for (int dx = -1; dx <= 1; dx++)
        {
            for (int dy = -1; dy <= 1; dy++)
            {
                if ((dx | dy) == 0 || !CellId.TryFromGlobalCell(x0 + dx, y0 + dy, out var n)) continue;
                if (LandBoundaryDistance(frame, a, b, x0, y0, dx, dy) <= tol) yield return n;
            }
        }
        // Land to an interior: through an exit portal of the target, or of the building standing on this cell.
        if (target.IsEnvCell && graph.GetEnvCell(target) is { } t && ExitNear(t, frame, a, b, tol)) yield return target;
        if (graph.GetLandCell(id)?.Building is { } building)
        {
            foreach (var door in building.Portals)
                if (door.OtherCell != target && graph.GetEnvCell(door.OtherCell) is { } inside && ExitNear(inside, frame, a, b, tol)) yield return door.OtherCell;
        }
    }

    private static bool ExitNear(EnvCell env, CellId frame, Vector3 a, Vector3 b, float tol)
    {
        for (int i = 0; i < env.Portals.Count; i++)
            if (env.Portals[i].ExitsToOutside && PortalNear(env, env.Portals[i].PolygonIndex, frame, a, b, tol)) return true;
        return false;
    }

    private static bool PortalNear(EnvCell env, int polygonIndex, CellId frame, Vector3 a, Vector3 b, float tol)
    {
        var poly = env.Structure.PortalPolygons[polygonIndex];
        var toCell = LandDefs.GetBlockOffset(frame, env.Id);
        var la = env.Frame.GlobalToLocal(a - toCell);
        var lb = env.Frame.GlobalToLocal(b - toCell);
        return SegmentPolygonDistance(la, lb, poly.Vertices, poly.Plane) <= tol;
    }

    /// <summary>The land cells whose squares lie within the tolerance of the path (in <paramref name="frame"/>'s landblock).</summary>
    private static IEnumerable<CellId> LandCellsNear(CellId frame, Vector3 a, Vector3 b, float tol)
    {
        var ga = Global(frame, a);
        var gb = Global(frame, b);
        int x0 = (int)MathF.Floor((MathF.Min(ga.X, gb.X) - tol) / LandDefs.CellLength), x1 = (int)MathF.Floor((MathF.Max(ga.X, gb.X) + tol) / LandDefs.CellLength);
        int y0 = (int)MathF.Floor((MathF.Min(ga.Y, gb.Y) - tol) / LandDefs.CellLength), y1 = (int)MathF.Floor((MathF.Max(ga.Y, gb.Y) + tol) / LandDefs.CellLength);
        for (int x = x0; x <= x1; x++)
            for (int y = y0; y <= y1; y++)
                if (CellId.TryFromGlobalCell(x, y, out var id)) yield return id;
    }

    /// <summary>A landblock-local point on the global map (x, y in metres from the map's corner).</summary>
    public static Vector2 Global(CellId cell, Vector3 p) => new(cell.LandblockX * LandDefs.BlockLength + p.X, cell.LandblockY * LandDefs.BlockLength + p.Y);

    /// <summary>Distance in the plan from the path to the boundary between global land cell (x, y) and its neighbour (x+dx, y+dy).</summary>
    private static float LandBoundaryDistance(CellId frame, Vector3 a, Vector3 b, int x, int y, int dx, int dy)
    {
        var pa = Global(frame, a);
        var pb = Global(frame, b);
        float l = LandDefs.CellLength;
        float ex = (dx > 0 ? x + 1 : x) * l, ey = (dy > 0 ? y + 1 : y) * l;
        if (dx != 0 && dy != 0) return PointSegmentDistance(new Vector2(ex, ey), pa, pb); // a corner
        if (dx != 0) return SegmentSegmentDistance(pa, pb, new Vector2(ex, y * l), new Vector2(ex, (y + 1) * l));
        return SegmentSegmentDistance(pa, pb, new Vector2(x * l, ey), new Vector2((x + 1) * l, ey));
    }

    // ---------------------------------------------------------------- plain geometry

    /// <summary>Distance between the segment a→b and a convex planar polygon.</summary>
    public static float SegmentPolygonDistance(Vector3 a, Vector3 b, ReadOnlySpan<Vector3> polygon, Plane plane)
    {
        float da = plane.Distance(a), db = plane.Distance(b);
        if ((da <= 0 && db >= 0) || (da >= 0 && db <= 0))
        {
            float t = da == db ? 0 : da / (da - db);
            if (InsidePolygon(a + (b - a) * t, polygon, plane.Normal)) return 0;
        }
        float best = MathF.Min(PointPolygonDistance(a, polygon, plane), PointPolygonDistance(b, polygon, plane));
        for (int i = 0; i < polygon.Length; i++)
            best = MathF.Min(best, SegmentSegmentDistance(a, b, polygon[i], polygon[(i + 1) % polygon.Length]));
        return best;
    }

    /// <summary>Distance from a point to a convex planar polygon.</summary>
    public static float PointPolygonDistance(Vector3 p, ReadOnlySpan<Vector3> polygon, Plane plane)
    {
        float d = plane.Distance(p);
        if (InsidePolygon(p - plane.Normal * d, polygon, plane.Normal)) return MathF.Abs(d);
        float best = float.MaxValue;
        for (int i = 0; i < polygon.Length; i++)
            best = MathF.Min(best, PointSegmentDistance(p, polygon[i], polygon[(i + 1) % polygon.Length]));
        return best;
    }

    /// <summary>Whether a point on the polygon's plane lies inside it (either winding; the boundary counts).</summary>
    private static bool InsidePolygon(Vector3 p, ReadOnlySpan<Vector3> polygon, Vector3 normal)
    {
        bool anyPositive = false, anyNegative = false;
        for (int i = 0; i < polygon.Length; i++)
        {
            var e = polygon[(i + 1) % polygon.Length] - polygon[i];
            float s = Vector3.Dot(Vector3.Cross(e, p - polygon[i]), normal);
            if (s > 1e-6f) anyPositive = true;
            else if (s < -1e-6f) anyNegative = true;
            if (anyPositive && anyNegative) return false;
        }
        return true;
    }

    public static float PointSegmentDistance(Vector3 p, Vector3 a, Vector3 b)
    {
        var ab = b - a;
        float len2 = ab.LengthSquared();
        float t = len2 == 0 ? 0 : Math.Clamp(Vector3.Dot(p - a, ab) / len2, 0, 1);
        return Vector3.Distance(p, a + ab * t);
    }

    public static float PointSegmentDistance(Vector2 p, Vector2 a, Vector2 b)
    {
        var ab = b - a;
        float len2 = ab.LengthSquared();
        float t = len2 == 0 ? 0 : Math.Clamp(Vector2.Dot(p - a, ab) / len2, 0, 1);
        return Vector2.Distance(p, a + ab * t);
    }

    /// <summary>Closest distance between segments p1→q1 and p2→q2 (the standard clamped closest-points solution).</summary>
    public static float SegmentSegmentDistance(Vector3 p1, Vector3 q1, Vector3 p2, Vector3 q2)
    {
        var d1 = q1 - p1;
        var d2 = q2 - p2;
        var r = p1 - p2;
        float a = d1.LengthSquared(), e = d2.LengthSquared(), f = Vector3.Dot(d2, r);
        float s, t;
        if (a <= 1e-12f && e <= 1e-12f) return r.Length();
        if (a <= 1e-12f)
        {
            s = 0;
            t = Math.Clamp(f / e, 0, 1);
        }
        else
        {
            float c = Vector3.Dot(d1, r);
            if (e <= 1e-12f)
            {
                t = 0;
                s = Math.Clamp(-c / a, 0, 1);
            }
            else
            {
                float b = Vector3.Dot(d1, d2);
                float denom = a * e - b * b;
                s = denom > 1e-12f ? Math.Clamp((b * f - c * e) / denom, 0, 1) : 0;
                t = (b * s + f) / e;
                if (t < 0)
                {
                    t = 0;
                    s = Math.Clamp(-c / a, 0, 1);
                }
                else if (t > 1)
                {
                    t = 1;
                    s = Math.Clamp((b - c) / a, 0, 1);
                }
            }
        }
        return Vector3.Distance(p1 + d1 * s, p2 + d2 * t);
    }

    public static float SegmentSegmentDistance(Vector2 p1, Vector2 q1, Vector2 p2, Vector2 q2) =>
        SegmentSegmentDistance(new Vector3(p1, 0), new Vector3(q1, 0), new Vector3(p2, 0), new Vector3(q2, 0));
}
