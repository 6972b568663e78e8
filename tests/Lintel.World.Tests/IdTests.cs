using System.Numerics;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>CellId and LandDefs against the id rules of dat-format §5 and physics-algorithms §1.1 / §4.6.</summary>
public class IdTests
{
    // ---------- land cell numbering: cell part = 1 + 8·cx + cy ----------

    [Theory]
    [InlineData(0, 0, 0x0001)] // south-west
    [InlineData(0, 7, 0x0008)] // north-west: ids 1..8 are the westmost column, south to north
    [InlineData(1, 0, 0x0009)] // one east of 0x0001
    [InlineData(7, 0, 0x0039)] // south-east
    [InlineData(7, 7, 0x0040)] // north-east
    [InlineData(3, 5, 0x001E)] // 1 + 24 + 5 = 30
    public void LandCell_NumbersCellsColumnMajorFromTheSouthWest(int cx, int cy, int part)
    {
        var id = CellId.LandCell(0xA9, 0xB4, cx, cy);
        Assert.Equal((uint)(0xA9B40000 | part), id.Value);
        Assert.True(id.IsLandCell);
        Assert.True(id.IsOutdoor);
        Assert.False(id.IsEnvCell);
        Assert.Equal(cx, id.LandCellX);
        Assert.Equal(cy, id.LandCellY);
        Assert.Equal(0xA9, id.LandblockX);
        Assert.Equal(0xB4, id.LandblockY);
        Assert.Equal(0xA9B4, id.Landblock);
    }

    [Fact]
    public void LandCell_RejectsIndicesOutsideTheBlock()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => CellId.LandCell(0, 0, 8, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => CellId.LandCell(0, 0, 0, 8));
        Assert.Throws<ArgumentOutOfRangeException>(() => CellId.LandCell(0, 0, -1, 0));
    }

    [Fact]
    public void Parts_AndDerivedIds()
    {
        var id = new CellId(0xA9B40170);
        Assert.Equal(0xA9, id.LandblockX);
        Assert.Equal(0xB4, id.LandblockY);
        Assert.Equal(0x0170, id.CellPart);
        Assert.True(id.IsEnvCell);
        Assert.False(id.IsOutdoor);
        Assert.Equal(0xA9B4FFFFu, id.LandBlockId.Value);
        Assert.Equal(0xA9B4FFFEu, id.LandBlockInfoId.Value);
        Assert.Equal(0xA9B40012u, id.WithCellPart(0x0012).Value);
        Assert.Equal(id, CellId.FromParts(0xA9, 0xB4, 0x0170));
        Assert.Equal("0xA9B40170", id.ToString());
    }

    [Theory]
    [InlineData("0xA9B40170", 0xA9B40170u)]
    [InlineData("0XA9B4FFFF", 0xA9B4FFFFu)]
    [InlineData(" 0x00000001 ", 0x00000001u)]
    [InlineData("2847146352", 0xA9B40170u)]
    public void TryParse_AcceptsHexAndDecimal(string text, uint expected)
    {
        Assert.True(CellId.TryParse(text, out var id));
        Assert.Equal(expected, id.Value);
    }

    [Theory]
    [InlineData(null)]
    [InlineData("")]
    [InlineData("0x")]
    [InlineData("0xG0000000")]
    [InlineData("-1")]
    [InlineData("0x1FFFFFFFF")]
    public void TryParse_RejectsGarbage(string? text)
    {
        Assert.False(CellId.TryParse(text, out var id));
        Assert.Equal(CellId.None, id);
    }

    // ---------- global lcoords ----------

    public static TheoryData<int, int> EdgeAndInteriorBlocks => new()
    {
        { 0x00, 0x00 },
        { 0xFE, 0xFE },
        { 0x00, 0xFE },
        { 0xFE, 0x00 },
        { 0xA9, 0xB4 },
        { 0x01, 0x7F },
    };

    [Theory]
    [MemberData(nameof(EdgeAndInteriorBlocks))]
    public void GlobalLCoords_RoundTripForEveryCellOfTheBlock(int bx, int by)
    {
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
            {
                var id = CellId.LandCell((byte)bx, (byte)by, cx, cy);
                Assert.Equal(8 * bx + cx, id.GlobalCellX);
                Assert.Equal(8 * by + cy, id.GlobalCellY);
                Assert.True(CellId.TryFromGlobalCell(id.GlobalCellX, id.GlobalCellY, out var back));
                Assert.Equal(id, back);
                // §1.1 reverse mapping: block = ((gx>>3)<<8) | (gy>>3), cell = 1 + 8·(gx&7) + (gy&7).
                int gx = id.GlobalCellX, gy = id.GlobalCellY;
                uint expected = (uint)((((gx >> 3) << 8) | (gy >> 3)) << 16 | (1 + 8 * (gx & 7) + (gy & 7)));
                Assert.Equal(expected, back.Value);
            }
        }
    }

    [Fact]
    public void TryFromGlobalCell_AcceptsTheLastCellAndRejects2040AndNegatives()
    {
        Assert.True(CellId.TryFromGlobalCell(2039, 2039, out var last));
        Assert.Equal(0xFEFE0040u, last.Value);
        Assert.True(CellId.TryFromGlobalCell(0, 0, out var first));
        Assert.Equal(0x00000001u, first.Value);

        Assert.False(CellId.TryFromGlobalCell(2040, 0, out var a));
        Assert.Equal(CellId.None, a);
        Assert.False(CellId.TryFromGlobalCell(0, 2040, out var b));
        Assert.Equal(CellId.None, b);
        Assert.False(CellId.TryFromGlobalCell(2040, 2040, out _));
        Assert.False(CellId.TryFromGlobalCell(-1, 0, out _));
        Assert.False(CellId.TryFromGlobalCell(0, -1, out _));
    }

    // ---------- cell_in_range ----------

    [Theory]
    [InlineData(0xFFFF, true)]  // the landblock itself
    [InlineData(0x0001, true)]
    [InlineData(0x0040, true)]  // last land cell
    [InlineData(0x0041, false)] // 0x41..0xFF are invalid
    [InlineData(0x00FF, false)]
    [InlineData(0x0100, true)]  // first EnvCell
    [InlineData(0xFFFD, true)]  // last EnvCell
    [InlineData(0xFFFE, false)] // landblock info record: not a cell
    [InlineData(0x0000, false)]
    public void IsInRange_FollowsCellInRange(int part, bool inRange)
    {
        var id = CellId.FromParts(0x12, 0x34, (ushort)part);
        Assert.Equal(inRange, id.IsInRange);
    }

    [Fact]
    public void InboundValidCellId_ChecksOnlyTheXBlock()
    {
        Assert.True(LandDefs.InboundValidCellId(new CellId(0xFE000001)));
        Assert.False(LandDefs.InboundValidCellId(new CellId(0xFF000001)));
        Assert.True(LandDefs.InboundValidCellId(new CellId(0x00FF0001))); // §4.6: Y is not checked
        Assert.False(LandDefs.InboundValidCellId(new CellId(0x00000041)));
    }

    // ---------- get_block_offset ----------

    [Fact]
    public void GetBlockOffset_IsZeroWithinOneLandblock()
    {
        Assert.Equal(Vector3.Zero, LandDefs.GetBlockOffset(new CellId(0xA9B40001), new CellId(0xA9B40040)));
        Assert.Equal(Vector3.Zero, LandDefs.GetBlockOffset(new CellId(0xA9B40170), new CellId(0xA9B4FFFF)));
    }

    [Theory]
    [InlineData(0xA9B40001u, 0xAAB40001u, 192f, 0f)]    // east neighbour
    [InlineData(0xA9B40001u, 0xA8B40001u, -192f, 0f)]   // west neighbour
    [InlineData(0xA9B40001u, 0xA9B50001u, 0f, 192f)]    // north neighbour
    [InlineData(0xA9B40001u, 0xA9B30001u, 0f, -192f)]   // south neighbour
    [InlineData(0xA9B40001u, 0xAAB50040u, 192f, 192f)]  // north-east diagonal
    [InlineData(0x10200005u, 0x131D0100u, 576f, -576f)] // distant: +3 east, −3 north
    [InlineData(0x00000001u, 0xFEFE0001u, 254f * 192f, 254f * 192f)]
    public void GetBlockOffset_IsTheLandblockDeltaTimes192(uint from, uint to, float dx, float dy)
    {
        Assert.Equal(new Vector3(dx, dy, 0), LandDefs.GetBlockOffset(new CellId(from), new CellId(to)));
        Assert.Equal(new Vector3(-dx, -dy, 0), LandDefs.GetBlockOffset(new CellId(to), new CellId(from)));
    }

    [Fact]
    public void GetBlockOffset_ReexpressesAPointInTheOtherFrame()
    {
        // A point 10 m into block 0x05 is 182 m west of block 0x06's origin.
        var from = new CellId(0x05070001);
        var to = new CellId(0x06070001);
        var p = new Vector3(10, 50, 3);
        var q = p - LandDefs.GetBlockOffset(from, to);
        Assert.Equal(new Vector3(-182, 50, 3), q);
        // Same world position: 192·bx + x agrees.
        Assert.Equal(5 * 192 + p.X, 6 * 192 + q.X);
    }

    // ---------- adjust_to_outside ----------

    [Fact]
    public void AdjustToOutside_InteriorIdWithAPointInsideItsBlock_GivesTheLandCellUnderIt()
    {
        var id = new CellId(0xA9B40105);
        var origin = new Vector3(30, 50, 7);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.LandCell(0xA9, 0xB4, 1, 2), id); // floor(30/24) = 1, floor(50/24) = 2 → part 0x000B
        Assert.Equal(0xA9B4000Bu, id.Value);
        Assert.Equal(new Vector3(30, 50, 7), origin);
    }

    [Fact]
    public void AdjustToOutside_LandBlockIdAndLandCellId_AreAccepted()
    {
        var id = new CellId(0xA9B4FFFF);
        var origin = new Vector3(191.5f, 0.5f, 0);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(0xA9B40039u, id.Value); // cell (7, 0)

        id = new CellId(0xA9B40040); // wrong land cell for the point: recomputed
        origin = new Vector3(1, 1, 0);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(0xA9B40001u, id.Value);
    }

    [Fact]
    public void AdjustToOutside_TenMetresEastOfTheEdge_MovesIntoTheEasternNeighbour()
    {
        var id = new CellId(0xA9B40003);
        var origin = new Vector3(192 + 10, 50, 4);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.LandCell(0xAA, 0xB4, 0, 2), id);
        Assert.Equal(new Vector3(10, 50, 4), origin);
    }

    [Fact]
    public void AdjustToOutside_ExactlyOnTheEastEdge_BelongsToTheNeighbour()
    {
        var id = new CellId(0xA9B40001);
        var origin = new Vector3(192, 24, 0);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.LandCell(0xAA, 0xB4, 0, 1), id);
        Assert.Equal(new Vector3(0, 24, 0), origin);
    }

    [Fact]
    public void AdjustToOutside_NegativeCoordinates_MoveSouthAndWest()
    {
        var id = new CellId(0xA9B40001);
        var origin = new Vector3(-5, -30, 1);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        // gx = 8·0xA9 + floor(−5/24) = 8·0xA9 − 1 → block 0xA8, cx 7; gy = 8·0xB4 − 2 → block 0xB3, cy 6.
        Assert.Equal(CellId.LandCell(0xA8, 0xB3, 7, 6), id);
        Assert.Equal(0xA8B3003Fu, id.Value);
        Assert.Equal(new Vector3(187, 162, 1), origin);
    }

    [Fact]
    public void AdjustToOutside_FarAway_MovesSeveralBlocks()
    {
        var id = new CellId(0x10100001);
        var origin = new Vector3(3 * 192 + 100, -2 * 192 + 30, 0);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.LandCell(0x13, 0x0E, 4, 1), id);
        Assert.Equal(100f, origin.X, 3);
        Assert.Equal(30f, origin.Y, 3);
    }

    [Fact]
    public void AdjustToOutside_SnapsWithinEpsilonOfZero()
    {
        // |x| < ε snaps to 0: a hair west of the edge stays in this block.
        var id = new CellId(0xA9B40001);
        var origin = new Vector3(-0.0001f, 0.0001f, 2);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(0xA9B40001u, id.Value);
        Assert.Equal(new Vector3(0, 0, 2), origin);

        // Beyond ε it does not snap and moves west.
        id = new CellId(0xA9B40001);
        origin = new Vector3(-0.0003f, 5, 2);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.LandCell(0xA8, 0xB4, 7, 0), id);
        Assert.Equal(192f - 0.0003f, origin.X, 3);

        // y too.
        id = new CellId(0xA9B40001);
        origin = new Vector3(5, -0.00019f, 0);
        Assert.True(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(0xA9B40001u, id.Value);
        Assert.Equal(0f, origin.Y);
    }

    [Theory]
    [InlineData(0x00000001u, -1f, 10f)]       // west of the map
    [InlineData(0x00000001u, 10f, -1f)]       // south of the map
    [InlineData(0xFEFE0040u, 192f, 10f)]      // east of block 0xFE: lcoord 2040
    [InlineData(0xFEFE0040u, 10f, 200f)]      // north of block 0xFE
    [InlineData(0x7F7F0001u, 200f * 192f, 0f)] // far east
    public void AdjustToOutside_OffTheMap_FailsAndClearsTheId(uint start, float x, float y)
    {
        var id = new CellId(start);
        var origin = new Vector3(x, y, 0);
        Assert.False(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.None, id);
        Assert.Equal(0u, id.Value);
    }

    [Theory]
    [InlineData(0xA9B40041u)]
    [InlineData(0xA9B400FFu)]
    [InlineData(0xA9B4FFFEu)]
    [InlineData(0xA9B40000u)]
    public void AdjustToOutside_CellPartOutOfRange_Fails(uint start)
    {
        var id = new CellId(start);
        var origin = new Vector3(10, 10, 0);
        Assert.False(LandDefs.AdjustToOutside(ref id, ref origin));
        Assert.Equal(CellId.None, id);
    }

    [Fact] // landblock 0xFF is off the map (255 × 8 = 2040 cells): ids naming it are rejected before the offset is applied
    public void AdjustToOutside_FromLandblockFF_FailsLikeAce()
    {
        var id = new CellId(0xFF100001);
        var origin = new Vector3(-10, 10, 0); // would be block 0xFE, cell 7
        Assert.False(LandDefs.AdjustToOutside(ref id, ref origin));
    }

    // ---------- get_outside_cell_id (same block, no wrap) ----------

    [Theory]
    [InlineData(0f, 0f, 0, 0)]
    [InlineData(30f, 50f, 1, 2)]
    [InlineData(23.999f, 24f, 0, 1)]
    [InlineData(191.9f, 0.1f, 7, 0)]
    [InlineData(192f, 192f, 7, 7)]   // the far edge clamps to the last cell
    [InlineData(-5f, 200f, 0, 7)]    // outside the block: clamped, not wrapped
    [InlineData(500f, -500f, 7, 0)]
    public void GetOutsideCellId_IsTheLandCellOfTheSameBlock(float x, float y, int cx, int cy)
    {
        var id = LandDefs.GetOutsideCellId(new CellId(0xA9B40105), new Vector3(x, y, 0));
        Assert.Equal(CellId.LandCell(0xA9, 0xB4, cx, cy), id);
    }

    [Fact]
    public void InBlock_IsTheHalfOpenInsetSquare()
    {
        Assert.True(LandDefs.InBlock(new Vector3(1, 1, 0), 1));
        Assert.False(LandDefs.InBlock(new Vector3(0.99f, 1, 0), 1));
        Assert.False(LandDefs.InBlock(new Vector3(191, 100, 0), 1)); // x < 192 − r is strict
        Assert.True(LandDefs.InBlock(new Vector3(190.99f, 190.99f, 0), 1));
    }
}
