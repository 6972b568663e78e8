using System.Numerics;
using Lintel.World.Cells;

namespace Lintel.World;

/// <summary>The cells containing a point, and which one retail's pick would choose.</summary>
public sealed record CellLocation(Vector3 Point, IReadOnlyList<ObjCell> Containing, ObjCell? Picked);

/// <summary>
/// Resolves a cell from scratch for a landblock-local point: the land cell under it (when the point lies over
/// the block's square) and every EnvCell of the landblock whose cell BSP contains it. This is what placement
/// (spawn, teleport) and tools use; moving objects never re-derive their cell this way.
/// </summary>
public static class CellLocator
{
    /// <summary>All containing cells (EnvCells first, by id, then the land cell) and the retail pick: an interior cell wins.</summary>
    public static CellLocation Locate(CellGraph graph, ushort landblock, Vector3 point)
    {
        var block = graph.GetLandblock(landblock)
            ?? throw new ArgumentException($"landblock 0x{landblock:X4} is not in this world", nameof(landblock));
        var containing = new List<ObjCell>();
        foreach (var cell in block.EnvCells.OrderBy(c => c.Id))
            if (cell.PointInCell(point)) containing.Add(cell);
        ObjCell? picked = containing.Count > 0 ? containing[0] : null;
        if (point.X >= 0 && point.X <= LandDefs.BlockLength && point.Y >= 0 && point.Y <= LandDefs.BlockLength)
        {
            var land = block.GetLandCell(LandDefs.GetOutsideCellId(block.LandBlockId, point))!;
            containing.Add(land);
            picked ??= land;
        }
        return new CellLocation(point, containing, picked);
    }
}
