using System.Numerics;
using System.Runtime.CompilerServices;

namespace Lintel.World;

/// <summary>The landscape constants and id helpers of retail <c>LandDefs</c>.</summary>
public static class LandDefs
{
    /// <summary>Metres per landblock side.</summary>
    public const float BlockLength = 192f;

    /// <summary>Metres per land cell side.</summary>
    public const float CellLength = 24f;

    public const int CellsPerBlock = 8;
    public const int VerticesPerBlock = 9;

    /// <summary>Land cells per world side (255 landblocks × 8).</summary>
    public const int LandLength = 2040;

    /// <summary>
    /// get_block_offset(from, to): (Δx·192, Δy·192, 0) between the two ids' landblocks. Subtract it from a
    /// point in <paramref name="from"/>'s frame to express it in <paramref name="to"/>'s frame.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public static Vector3 GetBlockOffset(CellId from, CellId to)
    {
        if (from.Landblock == to.Landblock) return Vector3.Zero;
        return new Vector3((to.LandblockX - from.LandblockX) * BlockLength, (to.LandblockY - from.LandblockY) * BlockLength, 0);
    }

    /// <summary>
    /// Retail <c>LandDefs::adjust_to_outside</c>: maps a position (any in-range cell id and a landblock-local
    /// origin, possibly outside 0..192) to the land cell under it, moving the origin into that cell's
    /// landblock. Returns false (and sets the id to 0) when the point is off the map.
    /// </summary>
    [MethodImpl(SweepCompilation.Hot)]
    public static bool AdjustToOutside(ref CellId id, ref Vector3 origin)
    {
        if (!id.IsInRange || id.LandblockX == 0xFF || id.LandblockY == 0xFF)
        {
            id = CellId.None;
            return false;
        }
        if (MathF.Abs(origin.X) < Geometry.Epsilon) origin.X = 0;
        if (MathF.Abs(origin.Y) < Geometry.Epsilon) origin.Y = 0;
        int gx = id.LandblockX * CellsPerBlock + (int)MathF.Floor(origin.X / CellLength);
        int gy = id.LandblockY * CellsPerBlock + (int)MathF.Floor(origin.Y / CellLength);
        if (!CellId.TryFromGlobalCell(gx, gy, out var outside))
        {
            id = CellId.None;
            return false;
        }
        origin.X -= (outside.LandblockX - id.LandblockX) * BlockLength;
        origin.Y -= (outside.LandblockY - id.LandblockY) * BlockLength;
        id = outside;
        return true;
    }

    /// <summary>
    /// Retail <c>Position::get_outside_cell_id</c>: the land cell of the same landblock under a landblock-local
    /// point, without wrapping into a neighbour. Points outside 0..192 clamp to the edge cell.
    /// </summary>
    public static CellId GetOutsideCellId(CellId id, Vector3 origin)
    {
        int cx = Math.Clamp((int)MathF.Floor(origin.X / CellLength), 0, CellsPerBlock - 1);
        int cy = Math.Clamp((int)MathF.Floor(origin.Y / CellLength), 0, CellsPerBlock - 1);
        return CellId.LandCell(id.LandblockX, id.LandblockY, cx, cy);
    }

    /// <summary>ACE <c>inbound_valid_cellid</c>: in range and on the map.</summary>
    public static bool InboundValidCellId(CellId id) => id.IsInRange && id.LandblockX * CellsPerBlock < LandLength;

    /// <summary>r ≤ x &lt; 192 − r and r ≤ y &lt; 192 − r.</summary>
    public static bool InBlock(Vector3 p, float radius) =>
        p.X >= radius && p.X < BlockLength - radius && p.Y >= radius && p.Y < BlockLength - radius;
}
