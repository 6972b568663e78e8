using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Scenarios;

/// <summary>
/// Plans a walk between two places through the cell graph: breadth-first over portals (a building's doors
/// from the street, cell portals inside), then waypoints just before and after each portal's centre. Because
/// EnvCells are convex, a straight walk between consecutive waypoints stays in one cell (through a doorway cell
/// thinner than the approaches, one straight walk crosses both of its portals). Points are
/// landblock-local to the start position's landblock; heights are ignored (the body walks on the floor).
/// </summary>
public static class RoutePlanner
{
    /// <summary>How far before and after a portal plane the waypoints sit.</summary>
    public const float Approach = 0.7f;

    public static List<Vector3> Route(CellGraph graph, Position from, CellId toCell, Vector3 toPoint)
    {
        var route = new List<Vector3>();
        var start = from.Cell;
        var block = start.LandBlockId;
        var target = toPoint - LandDefs.GetBlockOffset(toCell.LandBlockId, block);

        List<(EnvCell Cell, EnvCellPortal Portal)> crossings;
        if (start.IsOutdoor && toCell.IsEnvCell)
        {
            // From the street: through the door of the building that holds the target.
            var (entry, exit) = FindDoor(graph, toCell) ?? throw new WorldDataException($"no building door leads to {toCell}");
            AddCrossing(route, entry, exit, inward: true, block);
            crossings = PortalPath(graph, entry, toCell) ?? throw new WorldDataException($"no portal path from {entry.Id} to {toCell}");
        }
        else if (start.IsEnvCell && toCell.IsOutdoor)
        {
            var startCell = graph.GetEnvCell(start) ?? throw new WorldDataException($"{start} is not in the world");
            var exitCell = FindExitCell(graph, startCell) ?? throw new WorldDataException($"no exit from {start}");
            crossings = PortalPath(graph, startCell, exitCell.Cell.Id) ?? [];
            foreach (var (cell, portal) in crossings) AddCrossing(route, cell, portal, inward: false, block);
            AddCrossing(route, exitCell.Cell, exitCell.Portal, inward: false, block);
            route.Add(target);
            return route;
        }
        else if (start.IsEnvCell)
        {
            var startCell = graph.GetEnvCell(start) ?? throw new WorldDataException($"{start} is not in the world");
            crossings = PortalPath(graph, startCell, toCell) ?? throw new WorldDataException($"no portal path from {start} to {toCell}");
        }
        else crossings = [];

        foreach (var (cell, portal) in crossings) AddCrossing(route, cell, portal, inward: false, block);
        route.Add(target);
        return route;
    }

    private static void AddCrossing(List<Vector3> route, EnvCell cell, EnvCellPortal portal, bool inward, CellId block)
    {
        var poly = cell.Structure.PortalPolygons[portal.PolygonIndex];
        var centre = Vector3.Zero;
        foreach (var v in poly.Vertices) centre += v;
        centre /= poly.Vertices.Length;
        var n = poly.Plane.Normal;
        n.Z = 0;
        if (n.LengthSquared() < 1e-6f) n = Vector3.UnitX; // a hatch: walk over it
        n = Vector3.Normalize(n);
        // Which way is "into this cell": towards the cell's interior side of the portal plane.
        var inside = cell.Structure.CellBsp.PointInCell(centre + n * 0.1f) ? n : -n;
        var toBlock = LandDefs.GetBlockOffset(cell.Id.LandBlockId, block);
        var before = cell.Frame.LocalToGlobal(centre + inside * (inward ? -Approach : Approach)) - toBlock;
        var after = cell.Frame.LocalToGlobal(centre + inside * (inward ? Approach : -Approach)) - toBlock;
        // A cell thinner than two approaches (a doorway cell inside a wall): the last crossing's "after" point lies
        // beyond this crossing's "before" point, so walking to both would turn back through the portal. Go straight on.
        if (route.Count > 0 && Vector3.Dot(before - route[^1], after - before) < 0)
        {
            route.RemoveAt(route.Count - 1);
            route.Add(after);
            return;
        }
        route.Add(before);
        route.Add(after);
    }

    /// <summary>A portal one can walk through: it reaches down to the cell's floor (a window has a sill).</summary>
    private static bool IsDoor(EnvCell cell, EnvCellPortal portal)
    {
        float minZ = float.MaxValue;
        foreach (var v in cell.Structure.PortalPolygons[portal.PolygonIndex].Vertices) minZ = MathF.Min(minZ, v.Z);
        return minZ < 0.25f;
    }

    private static List<(EnvCell, EnvCellPortal)>? PortalPath(CellGraph graph, EnvCell from, CellId to)
    {
        var previous = new Dictionary<CellId, (EnvCell Cell, EnvCellPortal Portal)>();
        var queue = new Queue<EnvCell>();
        queue.Enqueue(from);
        previous[from.Id] = default;
        while (queue.Count > 0)
        {
            var cell = queue.Dequeue();
            if (cell.Id == to)
            {
                var path = new List<(EnvCell, EnvCellPortal)>();
                for (var id = to; id != from.Id; id = previous[id].Cell.Id) path.Add(previous[id]);
                path.Reverse();
                return path;
            }
            foreach (var p in cell.Portals)
            {
                if (p.ExitsToOutside || previous.ContainsKey(p.OtherCell)) continue;
                if (!graph.TryGetEnvCell(p.OtherCell, out var next)) continue;
                previous[next.Id] = (cell, p);
                queue.Enqueue(next);
            }
        }
        return null;
    }

    private static (EnvCell Cell, EnvCellPortal Portal)? FindExitCell(CellGraph graph, EnvCell from)
    {
        var seen = new HashSet<CellId> { from.Id };
        var queue = new Queue<EnvCell>([from]);
        while (queue.Count > 0)
        {
            var cell = queue.Dequeue();
            foreach (var p in cell.Portals)
            {
                if (p.ExitsToOutside && IsDoor(cell, p)) return (cell, p);
                if (!p.ExitsToOutside && seen.Add(p.OtherCell) && graph.TryGetEnvCell(p.OtherCell, out var next)) queue.Enqueue(next);
            }
        }
        return null;
    }

    private static (EnvCell Entry, EnvCellPortal Exit)? FindDoor(CellGraph graph, CellId target)
    {
        var block = graph.GetLandblock(target.Landblock);
        if (block == null) return null;
        foreach (var b in block.Buildings)
        {
            foreach (var door in b.Portals)
            {
                if (!graph.TryGetEnvCell(door.OtherCell, out var entry) || door.OtherPortalIndex >= entry.Portals.Count) continue;
                var exit = entry.Portals[door.OtherPortalIndex];
                if (IsDoor(entry, exit) && PortalPath(graph, entry, target) != null) return (entry, exit);
            }
        }
        return null;
    }
}
