using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;

namespace Lintel.World.Terrain;

/// <summary>
/// A terrain triangle in landblock-local coordinates. Its plane is the retail <c>Polygon::make_plane</c> plane,
/// computed once at construction (the hot paths read it without allocating).
/// </summary>
public readonly record struct TerrainTriangle
{
    public TerrainTriangle(Vector3 a, Vector3 b, Vector3 c)
    {
        A = a;
        B = b;
        C = c;
        Plane = Plane.FromPolygon([a, b, c]);
    }

    public Vector3 A { get; }
    public Vector3 B { get; }
    public Vector3 C { get; }

    /// <summary>Retail <c>make_plane</c>: normalised fan cross product, D = −mean(n·vᵢ). Upward for terrain.</summary>
    public Plane Plane { get; }

    public void Deconstruct(out Vector3 a, out Vector3 b, out Vector3 c)
    {
        a = A;
        b = B;
        c = C;
    }

    /// <summary>
    /// Retail <c>Polygon::point_in_poly2D(point, Sidedness::Positive)</c> for a counter-clockwise (upward)
    /// triangle: the edges are walked backwards from (v0, v2), and the point is rejected as soon as it lies
    /// strictly outside one of them. Points on an edge or a vertex are inside (boundary inclusive).
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool PointInPoly2D(float x, float y) =>
        !OutsideEdge(A, C, x, y) && !OutsideEdge(C, B, x, y) && !OutsideEdge(B, A, x, y);

    /// <summary>
    /// z of the triangle above (x, y), interpolated from the vertex heights with XY barycentric weights: exactly
    /// the vertex height on a vertex, and on the plane to float rounding elsewhere.
    /// </summary>
    public float HeightAt(float x, float y)
    {
        float abx = B.X - A.X, aby = B.Y - A.Y, acx = C.X - A.X, acy = C.Y - A.Y, apx = x - A.X, apy = y - A.Y;
        float den = abx * acy - acx * aby;
        float wb = (apx * acy - acx * apy) / den;
        float wc = (abx * apy - apx * aby) / den;
        return (1f - wb - wc) * A.Z + wb * B.Z + wc * C.Z;
    }

    /// <summary>z of the triangle's plane above (x, y): −(n.x·x + n.y·y + d) / n.z.</summary>
    public float PlaneHeightAt(float x, float y)
    {
        var n = Plane.Normal;
        return -(n.X * x + n.Y * y + Plane.D) / n.Z;
    }

    // The retail edge expression, evaluated in the same order: (cur − prev) ⨯ (p − cur) > 0 means outside.
    private static bool OutsideEdge(Vector3 prev, Vector3 cur, float x, float y)
    {
        float dx = cur.X - prev.X, dy = cur.Y - prev.Y;
        return dy * cur.X - dx * cur.Y + dx * y - dy * x > 0f;
    }
}

/// <summary>
/// A landblock's terrain: the 9×9 height grid through the Region's LandHeightTable, and the two triangles
/// of every 24 m land cell split by the retail formula.
/// </summary>
/// <remarks>
/// Landblock-local coordinates run x east and y north over [0, 192]. Land cell (cx, cy) covers
/// [24cx, 24cx + 24] × [24cy, 24cy + 24]; a point on an interior cell edge belongs to the cell east/north of
/// it (floor), and a point on the 192 edge to the last cell. Within a cell, triangle 0 is chosen first
/// when the point lies on the diagonal (retail <c>find_terrain_poly</c> order).
/// </remarks>
public sealed class LandblockTerrain
{
    /// <summary>Entries in the Region's LandHeightTable.</summary>
    public const int LandHeightTableLength = 256;

    private const int VertexSide = LandDefs.VerticesPerBlock;
    private const int VertexCount = VertexSide * VertexSide;
    private const int CellSide = LandDefs.CellsPerBlock;

    private readonly float[] _heights;
    private readonly ushort[] _terrain;

    // Index (8·cx + cy)·2 + t, t = 0 or 1 — the retail LandCell polygon order.
    private readonly TerrainTriangle[] _triangles;
    private readonly bool[] _swToNe;

    private LandblockTerrain(CellId id, float[] heights, ushort[] terrain)
    {
        Id = id;
        _heights = heights;
        _terrain = terrain;
        _triangles = new TerrainTriangle[CellSide * CellSide * 2];
        _swToNe = new bool[CellSide * CellSide];
        bool allZero = true;
        foreach (float h in heights)
            allZero &= h == 0f;
        AllHeightsZero = allZero;

        int baseX = id.LandblockX * CellSide, baseY = id.LandblockY * CellSide;
        for (int cx = 0; cx < CellSide; cx++)
        {
            for (int cy = 0; cy < CellSide; cy++)
            {
                var sw = Vertex(cx, cy);
                var se = Vertex(cx + 1, cy);
                var nw = Vertex(cx, cy + 1);
                var ne = Vertex(cx + 1, cy + 1);
                int cell = cx * CellSide + cy;
                bool cut = SplitsSouthWestToNorthEast(baseX + cx, baseY + cy);
                _swToNe[cell] = cut;
                // Retail LandblockStruct::ConstructPolygons vertex orders.
                if (cut)
                {
                    _triangles[2 * cell] = new TerrainTriangle(sw, se, ne);
                    _triangles[2 * cell + 1] = new TerrainTriangle(sw, ne, nw);
                }
                else
                {
                    _triangles[2 * cell] = new TerrainTriangle(sw, se, nw);
                    _triangles[2 * cell + 1] = new TerrainTriangle(ne, nw, se);
                }
            }
        }
    }

    /// <summary>
    /// Builds the terrain of a cell-dat LandBlock (id 0xXXYYFFFF, 81 height indices and 81 terrain words)
    /// with the Region's 256-entry LandHeightTable. Vertex (vx, vy) is (24vx, 24vy, table[height[9vx + vy]]).
    /// </summary>
    /// <exception cref="ArgumentException">Wrong array lengths, an id that is not a LandBlock id, or a non-finite table entry.</exception>
    public static LandblockTerrain FromDat(LandBlock block, ReadOnlySpan<float> landHeightTable)
    {
        ArgumentNullException.ThrowIfNull(block);
        if (landHeightTable.Length != LandHeightTableLength)
            throw new ArgumentException($"the LandHeightTable must have {LandHeightTableLength} entries, has {landHeightTable.Length}", nameof(landHeightTable));
        for (int i = 0; i < landHeightTable.Length; i++)
        {
            if (!float.IsFinite(landHeightTable[i]))
                throw new ArgumentException($"LandHeightTable[{i}] is {landHeightTable[i]}, not a finite height", nameof(landHeightTable));
        }
        if (block.Height is null || block.Height.Length != VertexCount)
            throw new ArgumentException($"LandBlock 0x{block.Id:X8} must have {VertexCount} height indices, has {block.Height?.Length ?? 0}", nameof(block));
        if (block.Terrain is null || block.Terrain.Length != VertexCount)
            throw new ArgumentException($"LandBlock 0x{block.Id:X8} must have {VertexCount} terrain words, has {block.Terrain?.Length ?? 0}", nameof(block));
        var id = new CellId(block.Id);
        if (id.CellPart != CellId.LandBlockPart)
            throw new ArgumentException($"0x{block.Id:X8} is not a LandBlock id (0xXXYYFFFF)", nameof(block));

        var heights = new float[VertexCount];
        for (int i = 0; i < VertexCount; i++)
            heights[i] = landHeightTable[block.Height[i]];
        return new LandblockTerrain(id, heights, (ushort[])block.Terrain.Clone());
    }

    /// <summary>
    /// Builds terrain from world heights directly (81 floats, index 9·vx + vy), for synthetic terrain; the
    /// terrain words default to zero when <paramref name="terrainWords"/> is empty.
    /// </summary>
    /// <exception cref="ArgumentException">Wrong lengths, a non-LandBlock id, or a non-finite height.</exception>
    public static LandblockTerrain FromHeights(CellId landBlockId, ReadOnlySpan<float> vertexHeights, ReadOnlySpan<ushort> terrainWords = default)
    {
        if (landBlockId.CellPart != CellId.LandBlockPart)
            throw new ArgumentException($"{landBlockId} is not a LandBlock id (0xXXYYFFFF)", nameof(landBlockId));
        if (vertexHeights.Length != VertexCount)
            throw new ArgumentException($"terrain needs {VertexCount} vertex heights, got {vertexHeights.Length}", nameof(vertexHeights));
        if (!terrainWords.IsEmpty && terrainWords.Length != VertexCount)
            throw new ArgumentException($"terrain needs {VertexCount} terrain words (or none), got {terrainWords.Length}", nameof(terrainWords));
        for (int i = 0; i < vertexHeights.Length; i++)
        {
            if (!float.IsFinite(vertexHeights[i]))
                throw new ArgumentException($"vertex height {i} is {vertexHeights[i]}, not finite", nameof(vertexHeights));
        }
        var terrain = new ushort[VertexCount];
        terrainWords.CopyTo(terrain);
        return new LandblockTerrain(landBlockId, vertexHeights.ToArray(), terrain);
    }

    /// <summary>The LandBlock id 0xXXYYFFFF.</summary>
    public CellId Id { get; }

    /// <summary>The 81 vertex heights (world z), index 9·vx + vy.</summary>
    public ReadOnlySpan<float> Heights => _heights;

    /// <summary>The 81 terrain words (road, type, scenery bits), index 9·vx + vy.</summary>
    public ReadOnlySpan<ushort> TerrainWords => _terrain;

    /// <summary>World z of vertex (vx, vy), each 0..8.</summary>
    public float VertexHeight(int vx, int vy) => _heights[VertexIndex(vx, vy)];

    /// <summary>Vertex (vx, vy), each 0..8: (24vx, 24vy, height).</summary>
    public Vector3 Vertex(int vx, int vy) => new(vx * LandDefs.CellLength, vy * LandDefs.CellLength, _heights[VertexIndex(vx, vy)]);

    /// <summary>Terrain word of vertex (vx, vy), each 0..8.</summary>
    public ushort TerrainWord(int vx, int vy) => _terrain[VertexIndex(vx, vy)];

    /// <summary>Retail <c>calc_water_type</c>: the water of cell (cx, cy), given whether the whole block is flooded.</summary>
    public LandCellWater CellWater(int cx, int cy)
    {
        byte corners = 0;
        if (LandCellWater.IsWaterTerrain(TerrainWord(cx, cy))) corners |= 1;
        if (LandCellWater.IsWaterTerrain(TerrainWord(cx, cy + 1))) corners |= 2;
        if (LandCellWater.IsWaterTerrain(TerrainWord(cx + 1, cy))) corners |= 4;
        if (LandCellWater.IsWaterTerrain(TerrainWord(cx + 1, cy + 1))) corners |= 8;
        return LandCellWater.FromCorners(corners, IsFlooded);
    }

    /// <summary>Every vertex is water (retail: the block's water type is EntirelyWater), so nothing walks here.</summary>
    public bool IsFlooded
    {
        get
        {
            foreach (var w in _terrain)
                if (!LandCellWater.IsWaterTerrain(w)) return false;
            return true;
        }
    }

    /// <summary>
    /// Retail split direction for the cell whose SW corner is global vertex (gx, gy): true = diagonal SW–NE.
    /// t = X·Y·214614067 + Y·1813693831 − X·1109124029 − 1369149221 in unsigned 32-bit wraparound arithmetic;
    /// the diagonal is SW–NE when t·2⁻³² ≥ 0.5, i.e. when t's top bit is set
    /// (retail <c>LandblockStruct::ConstructPolygons</c>).
    /// </summary>
    public static bool SplitsSouthWestToNorthEast(int gx, int gy)
    {
        unchecked
        {
            uint x = (uint)gx, y = (uint)gy;
            uint t = x * y * 214614067u + y * 1813693831u - x * 1109124029u - 1369149221u;
            return (t & 0x8000_0000u) != 0;
        }
    }

    /// <summary>Split direction of this landblock's land cell (cx, cy), each 0..7: true = diagonal SW–NE.</summary>
    public bool CellSplitsSouthWestToNorthEast(int cx, int cy) => _swToNe[CellIndex(cx, cy)];

    /// <summary>
    /// The two triangles of land cell (cx, cy), landblock-local, in retail order. SE–NW cut: (SW, SE, NW) and
    /// (NE, NW, SE); SW–NE cut: (SW, SE, NE) and (SW, NE, NW). Both orders are counter-clockwise seen from above.
    /// </summary>
    public (TerrainTriangle First, TerrainTriangle Second) CellTriangles(int cx, int cy)
    {
        int i = 2 * CellIndex(cx, cy);
        return (_triangles[i], _triangles[i + 1]);
    }

    /// <summary>Triangle <paramref name="index"/> (0 or 1) of land cell (cx, cy).</summary>
    public TerrainTriangle CellTriangle(int cx, int cy, int index)
    {
        if ((uint)index > 1)
            throw new ArgumentOutOfRangeException(nameof(index), $"a land cell has triangles 0 and 1, not {index}");
        return _triangles[2 * CellIndex(cx, cy) + index];
    }

    /// <summary>
    /// The land cell (cx, cy) under a landblock-local (x, y) in [0, 192]: floor(x/24), floor(y/24), with the
    /// 192 edge in cell 7.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">x or y outside [0, 192] or NaN.</exception>
    public static (int Cx, int Cy) CellAt(float x, float y)
    {
        CheckLocal(x, y);
        return (CellCoord(x), CellCoord(y));
    }

    /// <summary>
    /// Retail <c>CLandCell::find_terrain_poly</c>: the first of land cell (cx, cy)'s two triangles whose XY
    /// contains (x, y) (<see cref="TerrainTriangle.PointInPoly2D"/>, boundary inclusive), or −1 if neither does.
    /// </summary>
    public int FindTerrainPoly(int cx, int cy, float x, float y)
    {
        int i = 2 * CellIndex(cx, cy);
        if (_triangles[i].PointInPoly2D(x, y)) return 0;
        if (_triangles[i + 1].PointInPoly2D(x, y)) return 1;
        return -1;
    }

    /// <summary>
    /// Retail <c>CLandCell::point_in_cell</c>: either of land cell (cx, cy)'s triangles contains the
    /// landblock-local (x, y) in XY, boundary inclusive.
    /// </summary>
    public bool PointInCell(int cx, int cy, float x, float y) => FindTerrainPoly(cx, cy, x, y) >= 0;

    /// <summary><see cref="PointInCell(int, int, float, float)"/> for a land cell id of this landblock.</summary>
    /// <exception cref="ArgumentException">The id is not a land cell of this landblock.</exception>
    public bool PointInCell(CellId landCell, Vector3 landblockPoint)
    {
        if (!landCell.IsLandCell || landCell.Landblock != Id.Landblock)
            throw new ArgumentException($"{landCell} is not a land cell of landblock {Id}", nameof(landCell));
        return PointInCell(landCell.LandCellX, landCell.LandCellY, landblockPoint.X, landblockPoint.Y);
    }

    /// <summary>
    /// Which triangle (0 or 1) of the cell under (x, y) contains the point: 0 if triangle 0 contains it
    /// (boundary inclusive, so the diagonal goes to 0), otherwise 1.
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">x or y outside [0, 192] or NaN.</exception>
    public int TriangleIndexAt(float x, float y)
    {
        CheckLocal(x, y);
        return _triangles[2 * (CellCoord(x) * CellSide + CellCoord(y))].PointInPoly2D(x, y) ? 0 : 1;
    }

    /// <summary>The triangle under a landblock-local (x, y) in [0, 192].</summary>
    public TerrainTriangle TriangleAt(float x, float y) => _triangles[TriangleSlot(x, y)];

    /// <summary>The plane of the triangle under (x, y).</summary>
    public Plane PlaneAt(float x, float y) => _triangles[TriangleSlot(x, y)].Plane;

    /// <summary>
    /// Terrain height at a landblock-local (x, y) in 0..192: the triangle under it, interpolated from its vertices
    /// (<see cref="TerrainTriangle.HeightAt"/>; exactly the table value on a vertex).
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">x or y outside [0, 192] or NaN.</exception>
    public float HeightAt(float x, float y) => _triangles[TriangleSlot(x, y)].HeightAt(x, y);

    /// <summary>Upward unit normal of the triangle under (x, y).</summary>
    /// <exception cref="ArgumentOutOfRangeException">x or y outside [0, 192] or NaN.</exception>
    public Vector3 NormalAt(float x, float y) => _triangles[TriangleSlot(x, y)].Plane.Normal;

    /// <summary>Every height is zero (a dungeon landblock: a fact of the data, not a mode).</summary>
    public bool AllHeightsZero { get; }

    private int TriangleSlot(float x, float y)
    {
        CheckLocal(x, y);
        int slot = 2 * (CellCoord(x) * CellSide + CellCoord(y));
        return _triangles[slot].PointInPoly2D(x, y) ? slot : slot + 1;
    }

    private static int CellCoord(float v) => Math.Min((int)(v / LandDefs.CellLength), CellSide - 1);

    private static void CheckLocal(float x, float y)
    {
        // Written so that NaN fails too.
        if (!(x >= 0f && x <= LandDefs.BlockLength && y >= 0f && y <= LandDefs.BlockLength))
            ThrowOutsideBlock(x, y);
    }

    private static void ThrowOutsideBlock(float x, float y) =>
        throw new ArgumentOutOfRangeException(nameof(x), $"({x}, {y}) is outside the landblock-local square [0, 192]²");

    private static int VertexIndex(int vx, int vy)
    {
        if ((uint)vx >= VertexSide || (uint)vy >= VertexSide)
            throw new ArgumentOutOfRangeException(nameof(vx), $"vertex ({vx}, {vy}) is outside 0..8");
        return vx * VertexSide + vy;
    }

    private static int CellIndex(int cx, int cy)
    {
        if ((uint)cx >= CellSide || (uint)cy >= CellSide)
            throw new ArgumentOutOfRangeException(nameof(cx), $"land cell ({cx}, {cy}) is outside 0..7");
        return cx * CellSide + cy;
    }
}
