using Lintel.World;

namespace Lintel.Cluster;

/// <summary>
/// The world cut into regions: squares of <see cref="Side"/>×<see cref="Side"/> landblocks, counted from landblock
/// 0x00 (so a grid that does not start or end on a multiple of the side has smaller regions at its edges). A region
/// owns the bodies whose committed cell is in one of its landblocks; it must also see, read-only, every body shadowed
/// into a cell its own bodies' sweeps can reach: its own cells and the ring of land cells one cell beyond them (a
/// body moves a few centimetres a tick and spans less than a cell), and the EnvCells of its landblocks and of the
/// landblocks round them. That is its <em>interest</em>.
/// </summary>
public sealed class RegionMap
{
    /// <param name="side">Landblocks along each side of a region (1 to 255).</param>
    public RegionMap(int side)
    {
        if (side < 1 || side > 255) throw new ArgumentOutOfRangeException(nameof(side), side, "1 to 255 landblocks");
        Side = side;
    }

    public int Side { get; }

    /// <summary>The region that owns a landblock: its column in the high byte, its row in the low one.</summary>
    public int RegionOf(ushort landblock) => ((landblock >> 8) / Side) << 8 | ((landblock & 0xFF) / Side);

    /// <summary>The region that owns a cell's landblock.</summary>
    public int RegionOf(CellId cell) => RegionOf(cell.Landblock);

    /// <summary>Every region that owns one of the landblocks of a square grid, in ascending order.</summary>
    public IReadOnlyList<int> RegionsOf(byte firstX, byte firstY, int columns)
    {
        var regions = new SortedSet<int>();
        for (int x = 0; x < columns; x++)
            for (int y = 0; y < columns; y++) regions.Add(RegionOf((ushort)((firstX + x) << 8 | (firstY + y))));
        return [.. regions];
    }

    /// <summary>Whether <paramref name="region"/> must see a body shadowed into <paramref name="cell"/> (see the class remarks).</summary>
    public bool Interested(int region, CellId cell)
    {
        int rx = region >> 8, ry = region & 0xFF;
        if (cell.IsLandCell)
        {
            int gx = cell.GlobalCellX, gy = cell.GlobalCellY;
            int loX = rx * Side * 8 - 1, hiX = (rx * Side + Side) * 8, loY = ry * Side * 8 - 1, hiY = (ry * Side + Side) * 8;
            return gx >= loX && gx <= hiX && gy >= loY && gy <= hiY;
        }
        int bx = cell.LandblockX, by = cell.LandblockY;
        return bx >= rx * Side - 1 && bx <= rx * Side + Side && by >= ry * Side - 1 && by <= ry * Side + Side;
    }

    /// <summary>Whether <paramref name="region"/> must see a body shadowed into any of <paramref name="cells"/>.</summary>
    public bool Interested(int region, IReadOnlyList<CellId> cells)
    {
        for (int i = 0; i < cells.Count; i++)
            if (Interested(region, cells[i])) return true;
        return false;
    }

    /// <summary>Adds to <paramref name="into"/> (once each) every region that must see a body shadowed into <paramref name="cells"/>.</summary>
    public void AddInterested(IReadOnlyList<CellId> cells, List<int> into)
    {
        for (int i = 0; i < cells.Count; i++)
        {
            var cell = cells[i];
            if (cell.IsLandCell)
            {
                int gx = cell.GlobalCellX, gy = cell.GlobalCellY;
                for (int dx = -1; dx <= 1; dx++)
                    for (int dy = -1; dy <= 1; dy++)
                    {
                        int x = gx + dx, y = gy + dy;
                        if (x < 0 || y < 0 || x >= 2048 || y >= 2048) continue;
                        AddOnce(into, RegionOf((ushort)((x >> 3) << 8 | (y >> 3))));
                    }
            }
            else
            {
                for (int dx = -1; dx <= 1; dx++)
                    for (int dy = -1; dy <= 1; dy++)
                    {
                        int x = cell.LandblockX + dx, y = cell.LandblockY + dy;
                        if (x < 0 || y < 0 || x > 255 || y > 255) continue;
                        AddOnce(into, RegionOf((ushort)(x << 8 | y)));
                    }
            }
        }
    }

    private static void AddOnce(List<int> into, int region)
    {
        if (!into.Contains(region)) into.Add(region);
    }

    /// <summary>A region's number as text: its column and row, in hex.</summary>
    public static string Name(int region) => $"{region >> 8:X2}{region & 0xFF:X2}";
}
