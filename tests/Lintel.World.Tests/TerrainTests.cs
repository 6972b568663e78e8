using System.Numerics;
using CsCheck;
using Lintel.Dat.Records;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>LandblockTerrain against physics-algorithms §3.7 and dat-format §2.1.</summary>
public class TerrainTests
{
    // ---------- helpers ----------

    /// <summary>table[i] = 2i: linear, so byte patterns map to linear heights.</summary>
    private static float[] LinearTable()
    {
        var t = new float[256];
        for (int i = 0; i < 256; i++) t[i] = 2f * i;
        return t;
    }

    /// <summary>table[i] = i²/100: strongly non-linear.</summary>
    private static float[] SquareTable()
    {
        var t = new float[256];
        for (int i = 0; i < 256; i++) t[i] = i * i / 100f;
        return t;
    }

    private static LandBlock Block(uint id, Func<int, int, byte> height, Func<int, int, ushort>? terrain = null)
    {
        var block = new LandBlock { Id = id };
        for (int x = 0; x < 9; x++)
        {
            for (int y = 0; y < 9; y++)
            {
                block.SetHeight(x, y, height(x, y));
                block.SetTerrain(x, y, terrain?.Invoke(x, y) ?? 0);
            }
        }
        return block;
    }

    private static LandBlock RandomBlock(uint id, int seed)
    {
        var rng = new Random(seed);
        return Block(id, (_, _) => (byte)rng.Next(256), (_, _) => (ushort)rng.Next(65536));
    }

    /// <summary>Independent split computation: 64-bit arithmetic masked to 32 bits, then the retail t·2⁻³² ≥ 0.5 test.</summary>
    private static bool ReferenceSplit(int gx, int gy)
    {
        ulong x = (ulong)(uint)gx, y = (ulong)(uint)gy;
        ulong t = unchecked(x * y * 214614067UL + y * 1813693831UL - x * 1109124029UL - 1369149221UL) & 0xFFFF_FFFFUL;
        return t * Math.ScaleB(1.0, -32) >= 0.5;
    }

    /// <summary>Signed XY area ×2 of a triangle; positive = counter-clockwise seen from above.</summary>
    private static float Area2(TerrainTriangle t) =>
        (t.B.X - t.A.X) * (t.C.Y - t.A.Y) - (t.C.X - t.A.X) * (t.B.Y - t.A.Y);

    private static readonly Gen<float> GenCoord = Gen.Float[0f, 192f];

    private static readonly Gen<float> GenCoordWithEdges =
        Gens.Weighted((6, GenCoord), (1, Gen.Int[0, 8].Select(i => i * 24f)));

    // ---------- split direction ----------

    // Worked by hand, mod 2³² = 4294967296; "set" = t ≥ 2³¹ = 2147483648 = diagonal SW–NE.
    // Constants: A = 214614067 (X·Y), B = 1813693831 (Y), C = 1109124029 (X), K = 1369149221.
    [Theory]
    // (0,0): t = −K = 4294967296 − 1369149221 = 2925818075 = 0xAE6470DB ≥ 2³¹ → set.
    [InlineData(0, 0, true)]
    // (1,0): t = −C − K = −2478273250 ≡ 4294967296 − 2478273250 = 1816694046 = 0x6C488D1E < 2³¹ → clear.
    [InlineData(1, 0, false)]
    // (0,1): t = B − K = 1813693831 − 1369149221 = 444544610 = 0x1A7F3662 → clear.
    [InlineData(0, 1, false)]
    // (1,1): t = A + B − C − K = 214614067 + 1813693831 − 1109124029 − 1369149221 = −449965352
    //        ≡ 3845001944 = 0xE52E12D8 → set.
    [InlineData(1, 1, true)]
    // (2,3): X·Y·A = 6·214614067 = 1287684402; Y·B = 3·1813693831 = 5441081493 ≡ 1146114197;
    //        X·C = 2·1109124029 = 2218248058; t = 1287684402 + 1146114197 − 2218248058 − 1369149221
    //        = −1153598680 ≡ 3141368616 = 0xBB3D7B28 → set.
    [InlineData(2, 3, true)]
    // (5,2): X·Y·A = 10·214614067 = 2146140670; Y·B = 2·1813693831 = 3627387662;
    //        X·C = 5·1109124029 = 5545620145 ≡ 1250652849; t = 2146140670 + 3627387662 − 1250652849
    //        − 1369149221 = 3153726262 = 0xBBFA0B36 → set.
    [InlineData(5, 2, true)]
    // (8,0): X·C = 8·1109124029 = 8872992232 ≡ 8872992232 − 2·4294967296 = 283057640;
    //        t = −283057640 − 1369149221 = −1652206861 ≡ 2642760435 = 0x9D8552F3 → set.
    [InlineData(8, 0, true)]
    // (0,8): Y·B = 8·1813693831 = 14509550648 ≡ 14509550648 − 3·4294967296 = 1624648760;
    //        t = 1624648760 − 1369149221 = 255499539 = 0x0F3A9D13 → clear.
    [InlineData(0, 8, false)]
    // (1352,1440) = SW corner of landblock 0xA9B4: X·Y = 1946880; X·Y·A = 417827834760960 ≡ 531304192;
    //        Y·B = 2611719116640 ≡ 379000672; X·C = 1499535687208 ≡ 592100904;
    //        t = 531304192 + 379000672 − 592100904 − 1369149221 = −1050945261 ≡ 3244022035 = 0xC15BD913 → set.
    [InlineData(1352, 1440, true)]
    // (2039,2039): X·Y·A ≡ 214573091; Y·B ≡ 154879553; X·C ≡ 2351097435;
    //        t = 214573091 + 154879553 − 2351097435 − 1369149221 = −3350794012 ≡ 944173284 = 0x3846F0E4 → clear.
    [InlineData(2039, 2039, false)]
    public void SplitDirection_MatchesHandComputedValues(int gx, int gy, bool swToNe)
    {
        Assert.Equal(swToNe, LandblockTerrain.SplitsSouthWestToNorthEast(gx, gy));
        Assert.Equal(swToNe, ReferenceSplit(gx, gy));
    }

    [Fact]
    public void SplitDirection_MatchesTheIndependentComputationOverAWholeRow()
    {
        for (int gx = 0; gx <= 2040; gx++)
        {
            Assert.Equal(ReferenceSplit(gx, 0), LandblockTerrain.SplitsSouthWestToNorthEast(gx, 0));
            Assert.Equal(ReferenceSplit(gx, 1447), LandblockTerrain.SplitsSouthWestToNorthEast(gx, 1447));
            Assert.Equal(ReferenceSplit(777, gx), LandblockTerrain.SplitsSouthWestToNorthEast(777, gx));
        }
    }

    [Fact]
    public void SplitDirection_MatchesTheIndependentComputationAtRandomVertices() =>
        Gen.Select(Gen.Int[0, 2040], Gen.Int[0, 2040])
            .Sample((gx, gy) => LandblockTerrain.SplitsSouthWestToNorthEast(gx, gy) == ReferenceSplit(gx, gy), iter: 20_000);

    [Fact]
    public void SplitDirection_BothDiagonalsOccur()
    {
        int set = 0;
        for (int gx = 0; gx < 64; gx++)
        {
            for (int gy = 0; gy < 64; gy++)
                if (LandblockTerrain.SplitsSouthWestToNorthEast(gx, gy)) set++;
        }
        Assert.InRange(set, 64 * 64 / 4, 3 * 64 * 64 / 4);
    }

    [Fact]
    public void CellSplit_UsesGlobalVertexIndices()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0xA9B4FFFF, 1), SquareTable());
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
            {
                Assert.Equal(LandblockTerrain.SplitsSouthWestToNorthEast(8 * 0xA9 + cx, 8 * 0xB4 + cy),
                    terrain.CellSplitsSouthWestToNorthEast(cx, cy));
            }
        }
    }

    // ---------- triangles ----------

    [Fact]
    public void CellTriangles_SouthWestToNorthEastCut_UseTheRetailOrder()
    {
        // Block 0x0000, cell (0,0): global (0,0), split set (see above).
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x0000FFFF, 2), SquareTable());
        Assert.True(terrain.CellSplitsSouthWestToNorthEast(0, 0));
        var (first, second) = terrain.CellTriangles(0, 0);
        Vector3 sw = terrain.Vertex(0, 0), se = terrain.Vertex(1, 0), nw = terrain.Vertex(0, 1), ne = terrain.Vertex(1, 1);
        Assert.Equal(new TerrainTriangle(sw, se, ne), first);
        Assert.Equal(new TerrainTriangle(sw, ne, nw), second);
        Assert.True(first.Plane.Normal.Z > 0);
        Assert.True(second.Plane.Normal.Z > 0);
        Assert.Equal(first, terrain.CellTriangle(0, 0, 0));
        Assert.Equal(second, terrain.CellTriangle(0, 0, 1));
    }

    [Fact]
    public void CellTriangles_SouthEastToNorthWestCut_UseTheRetailOrder()
    {
        // Block 0x0000, cell (1,0): global (1,0), split clear.
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x0000FFFF, 3), SquareTable());
        Assert.False(terrain.CellSplitsSouthWestToNorthEast(1, 0));
        var (first, second) = terrain.CellTriangles(1, 0);
        Vector3 sw = terrain.Vertex(1, 0), se = terrain.Vertex(2, 0), nw = terrain.Vertex(1, 1), ne = terrain.Vertex(2, 1);
        Assert.Equal(new TerrainTriangle(sw, se, nw), first);
        Assert.Equal(new TerrainTriangle(ne, nw, se), second);
        Assert.True(first.Plane.Normal.Z > 0);
        Assert.True(second.Plane.Normal.Z > 0);
    }

    [Theory]
    [InlineData(0x0000FFFFu, 4)]
    [InlineData(0xA9B4FFFFu, 5)]
    [InlineData(0xFEFEFFFFu, 6)]
    [InlineData(0x7F3CFFFFu, 7)]
    public void CellTriangles_EveryCell_CoversTheSquareCounterClockwiseWithUpwardUnitNormals(uint id, int seed)
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(id, seed), SquareTable());
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
            {
                var (first, second) = terrain.CellTriangles(cx, cy);
                Vector3 sw = terrain.Vertex(cx, cy), se = terrain.Vertex(cx + 1, cy), nw = terrain.Vertex(cx, cy + 1), ne = terrain.Vertex(cx + 1, cy + 1);
                bool cut = terrain.CellSplitsSouthWestToNorthEast(cx, cy);
                var expected = cut
                    ? (new TerrainTriangle(sw, se, ne), new TerrainTriangle(sw, ne, nw))
                    : (new TerrainTriangle(sw, se, nw), new TerrainTriangle(ne, nw, se));
                Assert.Equal(expected, (first, second));
                foreach (var t in new[] { first, second })
                {
                    Assert.Equal(24f * 24f, Area2(t)); // CCW, half the 24 m square
                    Assert.True(t.Plane.Normal.Z > 0, $"cell ({cx},{cy}) normal {t.Plane.Normal}");
                    Assert.Equal(1f, t.Plane.Normal.Length(), 5);
                    foreach (var v in new[] { t.A, t.B, t.C })
                        Assert.True(MathF.Abs(t.Plane.Distance(v)) < 1e-3f, $"vertex {v} off its plane");
                }
            }
        }
    }

    [Fact]
    public void CellTriangles_RejectBadIndices()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x0000FFFF, 8), LinearTable());
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.CellTriangles(8, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.CellTriangles(0, -1));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.CellTriangle(0, 0, 2));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.VertexHeight(9, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.VertexHeight(0, -1));
    }

    // ---------- containment ----------

    [Fact]
    public void TriangleIndexAt_FollowsTheDiagonal()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x0000FFFF, 9), SquareTable());
        // Cell (0,0) is cut SW–NE: triangle 0 = (SW, SE, NE) is below the diagonal y = x.
        Assert.Equal(0, terrain.TriangleIndexAt(20, 2));
        Assert.Equal(1, terrain.TriangleIndexAt(2, 20));
        Assert.Equal(0, terrain.TriangleIndexAt(12, 12)); // on the diagonal: the first triangle wins
        // Cell (1,0) is cut SE–NW: triangle 0 = (SW, SE, NW) is below u + v = 24.
        Assert.Equal(0, terrain.TriangleIndexAt(26, 2));
        Assert.Equal(1, terrain.TriangleIndexAt(46, 22));
        Assert.Equal(0, terrain.TriangleIndexAt(36, 12));
        Assert.Equal(0, terrain.FindTerrainPoly(1, 0, 36, 12));
    }

    [Fact]
    public void PointInCell_IsTheClosedSquare()
    {
        // Retail's float edge test is the closed square except within rounding of the boundary: next to a
        // corner, the diagonal edge's large terms absorb a ~1e-9 m excursion (e.g. (24, −9.3e-10) is accepted
        // by triangle (SW, NE, NW) of a SW–NE cell). Exact-boundary points are covered by the test below.
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x3344FFFF, 10), SquareTable());
        Gen.Select(Gen.Int[0, 7], Gen.Int[0, 7], Gen.Float[-10f, 202f], Gen.Float[-10f, 202f]).Sample((cx, cy, x, y) =>
        {
            float x0 = 24 * cx, y0 = 24 * cy;
            bool inSquare = x >= x0 && x <= x0 + 24 && y >= y0 && y <= y0 + 24;
            float margin = MathF.Min(MathF.Min(MathF.Abs(x - x0), MathF.Abs(x - x0 - 24)), MathF.Min(MathF.Abs(y - y0), MathF.Abs(y - y0 - 24)));
            return margin < 1e-4f || terrain.PointInCell(cx, cy, x, y) == inSquare;
        }, iter: 20_000);
    }

    [Fact]
    public void PointInCell_KeepsRetailRoundingNextToACorner()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x3344FFFF, 10), SquareTable());
        Assert.True(terrain.CellSplitsSouthWestToNorthEast(1, 0));
        Assert.Equal(1, terrain.FindTerrainPoly(1, 0, 24, -9.328e-10f));
        Assert.Equal(-1, terrain.FindTerrainPoly(1, 0, 24, -1e-3f));
    }

    [Fact]
    public void PointInCell_IncludesCornersEdgesAndTheDiagonal()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x3344FFFF, 11), SquareTable());
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
            {
                float x0 = 24 * cx, y0 = 24 * cy;
                foreach (var (x, y) in new[] { (x0, y0), (x0 + 24, y0), (x0, y0 + 24), (x0 + 24, y0 + 24), (x0 + 12, y0), (x0, y0 + 12), (x0 + 12, y0 + 12), (x0 + 5, y0 + 19) })
                    Assert.True(terrain.PointInCell(cx, cy, x, y), $"({x},{y}) in cell ({cx},{cy})");
                Assert.False(terrain.PointInCell(cx, cy, x0 - 0.01f, y0 + 12));
                Assert.False(terrain.PointInCell(cx, cy, x0 + 24.01f, y0 + 12));
                Assert.False(terrain.PointInCell(cx, cy, x0 + 12, y0 - 0.01f));
                Assert.False(terrain.PointInCell(cx, cy, x0 + 12, y0 + 24.01f));
                Assert.Equal(-1, terrain.FindTerrainPoly(cx, cy, x0 - 1, y0 - 1));
            }
        }
    }

    [Fact]
    public void PointInCell_ById_ChecksTheId()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x3344FFFF, 12), SquareTable());
        Assert.True(terrain.PointInCell(CellId.LandCell(0x33, 0x44, 1, 2), new Vector3(30, 50, 0)));
        Assert.False(terrain.PointInCell(CellId.LandCell(0x33, 0x44, 1, 3), new Vector3(30, 50, 0)));
        Assert.Throws<ArgumentException>(() => terrain.PointInCell(CellId.LandCell(0x33, 0x45, 1, 2), new Vector3(30, 50, 0)));
        Assert.Throws<ArgumentException>(() => terrain.PointInCell(new CellId(0x33440100), new Vector3(30, 50, 0)));
    }

    [Fact]
    public void TriangleAt_ContainsThePoint()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x5566FFFF, 13), SquareTable());
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
        {
            var (cx, cy) = LandblockTerrain.CellAt(x, y);
            int index = terrain.TriangleIndexAt(x, y);
            return terrain.TriangleAt(x, y).PointInPoly2D(x, y)
                && terrain.TriangleAt(x, y) == terrain.CellTriangle(cx, cy, index)
                && terrain.FindTerrainPoly(cx, cy, x, y) == index;
        }, iter: 5_000);
    }

    [Fact]
    public void CellAt_PutsThe192EdgeInTheLastCell()
    {
        Assert.Equal((0, 0), LandblockTerrain.CellAt(0, 0));
        Assert.Equal((1, 0), LandblockTerrain.CellAt(24, 23.99f));
        Assert.Equal((7, 7), LandblockTerrain.CellAt(192, 192));
        Assert.Equal((7, 3), LandblockTerrain.CellAt(192, 72));
        Assert.Equal((7, 7), LandblockTerrain.CellAt(191.99f, 191.99f));
    }

    // ---------- heights ----------

    [Fact]
    public void HeightAt_OnVertices_IsTheTableValue()
    {
        var table = SquareTable();
        var block = RandomBlock(0xA9B4FFFF, 14);
        var terrain = LandblockTerrain.FromDat(block, table);
        for (int vx = 0; vx < 9; vx++)
        {
            for (int vy = 0; vy < 9; vy++)
            {
                float expected = table[block.GetHeight(vx, vy)];
                Assert.Equal(expected, terrain.VertexHeight(vx, vy)); // stored exactly
                Assert.Equal(new Vector3(24 * vx, 24 * vy, expected), terrain.Vertex(vx, vy));
                // Barycentric interpolation is exact on a vertex (the weights are exactly 0 and 1).
                Assert.Equal(expected, terrain.HeightAt(24 * vx, 24 * vy));
                // The plane evaluation agrees to float rounding.
                float p = terrain.TriangleAt(24 * vx, 24 * vy).PlaneHeightAt(24 * vx, 24 * vy);
                Assert.True(MathF.Abs(p - expected) <= 1e-4f * MathF.Max(1, MathF.Abs(expected)), $"vertex ({vx},{vy}): {p} vs {expected}");
            }
        }
    }

    [Fact]
    public void HeightAt_FlatBlock_IsTheConstant()
    {
        var table = SquareTable();
        var terrain = LandblockTerrain.FromDat(Block(0x1234FFFF, (_, _) => 77), table);
        float level = table[77];
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
            MathF.Abs(terrain.HeightAt(x, y) - level) <= 1e-5f * level && terrain.NormalAt(x, y) == Vector3.UnitZ, iter: 5_000);
    }

    [Fact]
    public void HeightAt_TiltedPlane_MatchesThePlaneEverywhere()
    {
        // Linear table 2i, bytes 3vx + 10: z = 2(3·x/24 + 10) = x/4 + 20.
        var terrain = LandblockTerrain.FromDat(Block(0x2040FFFF, (vx, _) => (byte)(3 * vx + 10)), LinearTable());
        var expectedNormal = Vector3.Normalize(new Vector3(-0.25f, 0, 1));
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
        {
            float z = x / 4 + 20;
            var n = terrain.NormalAt(x, y);
            return MathF.Abs(terrain.HeightAt(x, y) - z) <= 1e-4f && Vector3.Distance(n, expectedNormal) < 1e-6f;
        }, iter: 5_000);
    }

    [Fact]
    public void HeightAt_PlaneInBothAxes_MatchesThePlaneEverywhere()
    {
        // Linear table 2i, bytes 2vx + 5vy + 3: z = 2(2x/24 + 5y/24 + 3) = x/6 + 5y/12 + 6.
        var terrain = LandblockTerrain.FromDat(Block(0x6060FFFF, (vx, vy) => (byte)(2 * vx + 5 * vy + 3)), LinearTable());
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
            MathF.Abs(terrain.HeightAt(x, y) - (x / 6 + 5 * y / 12 + 6)) <= 2e-4f, iter: 5_000);
    }

    [Fact]
    public void HeightAt_IsContinuousAcrossEachCellDiagonal()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x8181FFFF, 15), SquareTable());
        Gen.Select(Gen.Int[0, 7], Gen.Int[0, 7], Gen.Float[0f, 24f]).Sample((cx, cy, s) =>
        {
            float x0 = 24 * cx, y0 = 24 * cy;
            bool cut = terrain.CellSplitsSouthWestToNorthEast(cx, cy);
            // A point on the diagonal: SW–NE runs (x0 + s, y0 + s); SE–NW runs (x0 + s, y0 + 24 − s).
            float x = x0 + s, y = cut ? y0 + s : y0 + 24 - s;
            var (first, second) = terrain.CellTriangles(cx, cy);
            float a = first.HeightAt(x, y), b = second.HeightAt(x, y), h = terrain.HeightAt(x, y);
            return MathF.Abs(a - b) <= 2e-3f && MathF.Abs(h - a) <= 2e-3f;
        }, iter: 5_000);
    }

    [Fact]
    public void HeightAt_IsContinuousAcrossCellEdges()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x8181FFFF, 16), SquareTable());
        Gen.Select(Gen.Int[1, 7], Gen.Float[0f, 192f]).Sample((k, s) =>
        {
            float edge = 24 * k;
            // Vertical edge x = 24k: the western cell's triangle under (edge, s) against HeightAt (eastern cell).
            int cyW = Math.Min((int)(s / 24), 7);
            int tW = terrain.FindTerrainPoly(k - 1, cyW, edge, s);
            float west = terrain.CellTriangle(k - 1, cyW, tW).HeightAt(edge, s);
            // Horizontal edge y = 24k: the southern cell's triangle under (s, edge) against HeightAt (northern cell).
            int cxS = Math.Min((int)(s / 24), 7);
            int tS = terrain.FindTerrainPoly(cxS, k - 1, s, edge);
            float south = terrain.CellTriangle(cxS, k - 1, tS).HeightAt(s, edge);
            return tW >= 0 && tS >= 0
                && MathF.Abs(west - terrain.HeightAt(edge, s)) <= 2e-3f
                && MathF.Abs(south - terrain.HeightAt(s, edge)) <= 2e-3f;
        }, iter: 5_000);
    }

    [Fact]
    public void HeightAt_StaysWithinTheCellsVertexHeights()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x4242FFFF, 17), SquareTable());
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
        {
            var (cx, cy) = LandblockTerrain.CellAt(x, y);
            float lo = float.MaxValue, hi = float.MinValue;
            foreach (var (vx, vy) in new[] { (cx, cy), (cx + 1, cy), (cx, cy + 1), (cx + 1, cy + 1) })
            {
                lo = MathF.Min(lo, terrain.VertexHeight(vx, vy));
                hi = MathF.Max(hi, terrain.VertexHeight(vx, vy));
            }
            float h = terrain.HeightAt(x, y);
            return h >= lo - 2e-3f && h <= hi + 2e-3f;
        }, iter: 5_000);
    }

    [Fact]
    public void HeightAt_OnThe192Edge_UsesTheLastCell()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x9999FFFF, 18), SquareTable());
        for (float s = 0; s <= 192; s += 3)
        {
            int c = Math.Min((int)(s / 24), 7);
            int t = terrain.FindTerrainPoly(7, c, 192, s);
            Assert.True(t >= 0);
            Assert.Equal(terrain.CellTriangle(7, c, t).HeightAt(192, s), terrain.HeightAt(192, s));
            t = terrain.FindTerrainPoly(c, 7, s, 192);
            Assert.Equal(terrain.CellTriangle(c, 7, t).HeightAt(s, 192), terrain.HeightAt(s, 192));
        }
        Assert.Equal(terrain.VertexHeight(8, 8), terrain.HeightAt(192, 192));
    }

    [Fact]
    public void HeightAt_UsesTheLandHeightTable()
    {
        // Bytes linear in vx (0, 10, 20, …) through the square table: heights 0, 1, 4, 9, … — not linear.
        var terrain = LandblockTerrain.FromDat(Block(0x0101FFFF, (vx, _) => (byte)(10 * vx)), SquareTable());
        for (int vx = 0; vx < 9; vx++)
            Assert.Equal(vx * vx, terrain.HeightAt(24 * vx, 100), 3);
        // The midpoint of two vertex heights is not the height at the doubled byte.
        Assert.NotEqual(2 * terrain.HeightAt(24, 100), terrain.HeightAt(48, 100), 1);

        // Same bytes, a table that reverses the order: the terrain follows the table, not the bytes.
        var reversed = new float[256];
        for (int i = 0; i < 256; i++) reversed[i] = 500 - i;
        var down = LandblockTerrain.FromDat(Block(0x0101FFFF, (vx, _) => (byte)(10 * vx)), reversed);
        Assert.Equal(500f, down.HeightAt(0, 100), 3);
        Assert.Equal(420f, down.HeightAt(192, 100), 3);
        Assert.True(down.NormalAt(100, 100).X > 0);
    }

    [Fact]
    public void NormalAt_IsAnUpwardUnitVector()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x7777FFFF, 19), SquareTable());
        Gen.Select(GenCoordWithEdges, GenCoordWithEdges).Sample((x, y) =>
        {
            var n = terrain.NormalAt(x, y);
            return MathF.Abs(n.Length() - 1) < 1e-5f && n.Z > 0 && n == terrain.PlaneAt(x, y).Normal;
        }, iter: 5_000);
    }

    [Fact]
    public void HeightAt_AgreesWithThePlaneUsedForContact()
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x7777FFFF, 20), SquareTable());
        Gen.Select(GenCoord, GenCoord).Sample((x, y) =>
        {
            var p = new Vector3(x, y, terrain.HeightAt(x, y));
            return MathF.Abs(terrain.PlaneAt(x, y).Distance(p)) < 1e-3f
                && MathF.Abs(terrain.TriangleAt(x, y).PlaneHeightAt(x, y) - p.Z) < 2e-3f;
        }, iter: 5_000);
    }

    [Theory]
    [InlineData(-0.001f, 10f)]
    [InlineData(10f, -0.001f)]
    [InlineData(192.001f, 10f)]
    [InlineData(10f, 192.01f)]
    [InlineData(float.NaN, 10f)]
    [InlineData(10f, float.PositiveInfinity)]
    public void HeightAt_OutsideTheBlock_Throws(float x, float y)
    {
        var terrain = LandblockTerrain.FromDat(RandomBlock(0x7777FFFF, 21), SquareTable());
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.HeightAt(x, y));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.NormalAt(x, y));
        Assert.Throws<ArgumentOutOfRangeException>(() => terrain.TriangleIndexAt(x, y));
        Assert.Throws<ArgumentOutOfRangeException>(() => LandblockTerrain.CellAt(x, y));
    }

    // ---------- construction ----------

    [Fact]
    public void FromDat_StoresIdTerrainWordsAndHeights()
    {
        var block = RandomBlock(0xA9B4FFFF, 22);
        var table = SquareTable();
        var terrain = LandblockTerrain.FromDat(block, table);
        Assert.Equal(new CellId(0xA9B4FFFF), terrain.Id);
        for (int vx = 0; vx < 9; vx++)
        {
            for (int vy = 0; vy < 9; vy++)
            {
                Assert.Equal(block.GetTerrain(vx, vy), terrain.TerrainWord(vx, vy));
                Assert.Equal(block.GetTerrain(vx, vy), terrain.TerrainWords[9 * vx + vy]);
                Assert.Equal(table[block.GetHeight(vx, vy)], terrain.Heights[9 * vx + vy]);
            }
        }
        // The terrain owns copies: later edits of the record or the table do not leak in.
        ushort word = terrain.TerrainWord(3, 4);
        float height = terrain.VertexHeight(3, 4);
        block.SetTerrain(3, 4, (ushort)(word ^ 0xFFFF));
        block.SetHeight(3, 4, (byte)(block.GetHeight(3, 4) ^ 0xFF));
        table[block.GetHeight(3, 4)] = -1234;
        Assert.Equal(word, terrain.TerrainWord(3, 4));
        Assert.Equal(height, terrain.VertexHeight(3, 4));
    }

    [Fact]
    public void AllHeightsZero_IsAFactOfTheHeights()
    {
        var table = SquareTable(); // table[0] = 0
        Assert.True(LandblockTerrain.FromDat(Block(0x0102FFFF, (_, _) => 0), table).AllHeightsZero);
        Assert.False(LandblockTerrain.FromDat(Block(0x0102FFFF, (x, y) => (byte)(x == 8 && y == 8 ? 1 : 0)), table).AllHeightsZero);
        // Non-zero bytes that the table maps to zero still count as zero heights.
        var zeros = new float[256];
        Assert.True(LandblockTerrain.FromDat(RandomBlock(0x0102FFFF, 23), zeros).AllHeightsZero);
    }

    [Fact]
    public void FromHeights_BuildsTheSameTerrainAsFromDat()
    {
        var block = RandomBlock(0x2233FFFF, 24);
        var table = SquareTable();
        var a = LandblockTerrain.FromDat(block, table);
        var heights = block.Height.Select(h => table[h]).ToArray();
        var b = LandblockTerrain.FromHeights(new CellId(0x2233FFFF), heights, block.Terrain);
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
                Assert.Equal(a.CellTriangles(cx, cy), b.CellTriangles(cx, cy));
        }
        Assert.Equal(0, LandblockTerrain.FromHeights(new CellId(0x2233FFFF), heights).TerrainWord(4, 4));
    }

    [Theory]
    [InlineData(80)]
    [InlineData(82)]
    [InlineData(0)]
    public void FromDat_WrongHeightCount_Throws(int count)
    {
        var block = new LandBlock { Id = 0x1234FFFF, Height = new byte[count] };
        var e = Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(block, LinearTable()));
        Assert.Contains("81", e.Message);
    }

    [Fact]
    public void FromDat_WrongTerrainCount_Throws()
    {
        var block = new LandBlock { Id = 0x1234FFFF, Terrain = new ushort[80] };
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(block, LinearTable()));
        block.Terrain = null!;
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(block, LinearTable()));
        block = new LandBlock { Id = 0x1234FFFF, Height = null! };
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(block, LinearTable()));
    }

    [Theory]
    [InlineData(0)]
    [InlineData(255)]
    [InlineData(257)]
    public void FromDat_WrongTableLength_Throws(int length)
    {
        var e = Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(new LandBlock { Id = 0x1234FFFF }, new float[length]));
        Assert.Contains("256", e.Message);
    }

    [Fact]
    public void FromDat_OtherBadInputs_Throw()
    {
        var table = LinearTable();
        Assert.Throws<ArgumentNullException>(() => LandblockTerrain.FromDat(null!, table));
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(new LandBlock { Id = 0x1234FFFE }, table));
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(new LandBlock { Id = 0x12340001 }, table));
        table[3] = float.NaN;
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(new LandBlock { Id = 0x1234FFFF }, table));
        table[3] = float.PositiveInfinity;
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromDat(new LandBlock { Id = 0x1234FFFF }, table));
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromHeights(new CellId(0x1234FFFF), new float[80]));
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromHeights(new CellId(0x1234FFFF), new float[81], new ushort[3]));
        Assert.Throws<ArgumentException>(() => LandblockTerrain.FromHeights(new CellId(0x12340100), new float[81]));
    }
}
