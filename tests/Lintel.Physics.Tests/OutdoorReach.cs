using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Physics.Tests;

/// <summary>
/// The land cells a sphere reaches, from geometry alone (the oracle for retail <c>CLandCell::add_all_outside_cells</c>,
/// study A2 and physics-algorithms 4.4): every loaded land cell on the map whose 24 m square the sphere's horizontal
/// bounding square overlaps, edges open — a sphere exactly r from an edge does not reach across it. Worked in global
/// metres, in double, from the landblock coordinates of the position's id; it shares no code with
/// <see cref="CellDiscovery"/>. Retail's rule is the bounding square, not the disc: a sphere near a cell's corner
/// reaches the diagonal neighbour even where the disc would not. The rule covers the 3×3 block around the centre's
/// cell, which is the bounding square for every radius under a cell (24 m).
/// </summary>
internal static class OutdoorReach
{
    private const double Cell = 24, Block = 192;
    private const int MapCells = 2040;

    /// <summary>
    /// The set of land cells <paramref name="spheres"/> (centres in the landblock frame of <paramref name="pos"/>'s id)
    /// reach; with no sphere, the cell under the position's origin. Retail stops at the first sphere whose centre is off
    /// the map (adjust_to_outside fails): the spheres after it add nothing.
    /// </summary>
    public static HashSet<CellId> Cells(CellGraph graph, Position pos, ReadOnlySpan<Sphere> spheres)
    {
        var reached = new HashSet<CellId>();
        var id = pos.Cell;
        // adjust_to_outside refuses ids off the map and the 0xFF landblock row and column.
        if (!id.IsInRange || id.LandblockX == 0xFF || id.LandblockY == 0xFF) return reached;
        double blockX = id.LandblockX * Block, blockY = id.LandblockY * Block;
        if (spheres.Length == 0)
        {
            var o = pos.Frame.Origin;
            if (CellAt(blockX + o.X, blockY + o.Y) is var (gx, gy)) AddIfLoaded(graph, reached, gx, gy);
            return reached;
        }
        foreach (var s in spheres)
        {
            double wx = blockX + s.Center.X, wy = blockY + s.Center.Y, r = s.Radius;
            if (CellAt(wx, wy) is not var (cx, cy)) break;
            for (int gx = cx - 1; gx <= cx + 1; gx++)
            {
                if (!(gx * Cell < wx + r && (gx + 1) * Cell > wx - r)) continue;
                for (int gy = cy - 1; gy <= cy + 1; gy++)
                    if (gy * Cell < wy + r && (gy + 1) * Cell > wy - r) AddIfLoaded(graph, reached, gx, gy);
            }
        }
        return reached;
    }

    /// <summary>The land cell whose square holds the global point (x, y), or null off the map.</summary>
    public static (int X, int Y)? CellAt(double x, double y)
    {
        int gx = (int)Math.Floor(x / Cell), gy = (int)Math.Floor(y / Cell);
        return gx is >= 0 and < MapCells && gy is >= 0 and < MapCells ? (gx, gy) : null;
    }

    /// <summary>The id of global land cell (gx, gy): landblock (gx / 8, gy / 8), cell part 1 + 8·(gx % 8) + gy % 8 (format spec §2.3).</summary>
    public static CellId IdOf(int gx, int gy) => new(((uint)(gx / 8) << 24) | ((uint)(gy / 8) << 16) | (uint)(1 + 8 * (gx % 8) + gy % 8));

    private static void AddIfLoaded(CellGraph graph, HashSet<CellId> reached, int gx, int gy)
    {
        if (gx < 0 || gy < 0 || gx >= MapCells || gy >= MapCells) return;
        var id = IdOf(gx, gy);
        if (graph.GetLandCell(id) != null) reached.Add(id);
    }

    /// <summary>
    /// The smallest distance, over the spheres, from a sphere's bounding-square edge (x ± r, y ± r) or centre to a cell
    /// edge: a sample whose distance is tiny is one where float rounding in the code under test may decide what double
    /// geometry here decides otherwise (the tests choose exact boundary cases deliberately instead).
    /// </summary>
    public static double Margin(Position pos, ReadOnlySpan<Sphere> spheres)
    {
        double m = double.MaxValue;
        double blockX = pos.Cell.LandblockX * Block, blockY = pos.Cell.LandblockY * Block;
        foreach (var s in spheres)
        {
            foreach (double v in new[] { blockX + s.Center.X, blockY + s.Center.Y })
                foreach (double e in new[] { v, v - s.Radius, v + s.Radius })
                    m = Math.Min(m, Math.Abs(e - Math.Round(e / Cell) * Cell));
        }
        return m;
    }
}

/// <summary>A world of flat terrain in which only the landblocks a predicate admits exist.</summary>
internal sealed class PatchWorld : World.Sources.IWorldSource
{
    private readonly TerrainWorld _terrain = new((x, y) => 10);
    private readonly Func<ushort, bool> _exists;

    public PatchWorld(Func<ushort, bool> exists) => _exists = exists;

    public Landblock? LoadLandblock(ushort landblock) => _exists(landblock) ? _terrain.LoadLandblock(landblock) : null;
}
