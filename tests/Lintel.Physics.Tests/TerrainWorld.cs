using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;

namespace Lintel.Physics.Tests;

/// <summary>An in-memory world of open terrain (no buildings or rooms) from a height function over global metres.</summary>
internal sealed class TerrainWorld : IWorldSource
{
    private readonly Func<float, float, float> _height;
    private readonly Func<float, float, ushort>? _terrainType;

    /// <param name="terrainType">Terrain type (0..31) of the vertex at global metres; all 0 when null.</param>
    public TerrainWorld(Func<float, float, float> height, Func<float, float, ushort>? terrainType = null)
    {
        _height = height;
        _terrainType = terrainType;
    }

    public Landblock? LoadLandblock(ushort landblock)
    {
        byte bx = (byte)(landblock >> 8), by = (byte)landblock;
        var heights = new float[81];
        var words = new ushort[81];
        for (int vx = 0; vx < 9; vx++)
            for (int vy = 0; vy < 9; vy++)
            {
                heights[9 * vx + vy] = _height(bx * 192f + vx * 24f, by * 192f + vy * 24f);
                words[9 * vx + vy] = (ushort)((_terrainType?.Invoke(bx * 192f + vx * 24f, by * 192f + vy * 24f) ?? 0) << 2);
            }
        var id = CellId.FromParts(bx, by, CellId.LandBlockPart);
        var terrain = LandblockTerrain.FromHeights(id, heights, words);
        var cells = new LandCell[64];
        for (int cx = 0; cx < 8; cx++)
            for (int cy = 0; cy < 8; cy++)
            {
                var (a, b) = terrain.CellTriangles(cx, cy);
                cells[cx * 8 + cy] = new LandCell(CellId.LandCell(bx, by, cx, cy), a, b, null, water: terrain.CellWater(cx, cy));
            }
        return new Landblock(landblock, terrain, cells, [], [], []);
    }

    public static BodyShape Person => new([new Sphere(new Vector3(0, 0, 0.48f), 0.48f), new Sphere(new Vector3(0, 0, 1.2f), 0.48f)], 0.6f, 1.5f, 1.8f, 0.48f);
}
