using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>Retail terrain texture merging, against numbers worked by hand from the retail formulas.</summary>
public class TerrainBlendTests
{
    /// <summary>Four corner maps coded 8 (north-west), one side map coded 9 (north-west + south-west), road maps coded 3 and 6.</summary>
    private static TexMerge Merge() => new()
    {
        CornerTerrainMaps = [.. Enumerable.Range(0, 4).Select(i => new TerrainAlphaMap { TCode = 8, TextureId = 0x05000100u + (uint)i })],
        SideTerrainMaps = [new TerrainAlphaMap { TCode = 9, TextureId = 0x05000200 }],
        RoadMaps = [new RoadAlphaMap { RCode = 3, TextureId = 0x05000300 }, new RoadAlphaMap { RCode = 6, TextureId = 0x05000301 }],
        TerrainDescs = [new TerrainTextureDesc { TerrainType = 1, TerrainTex = new TerrainTex { TextureId = 0x05000001, TexTiling = 2 } }],
    };

    [Fact]
    public void ThePaletteCodePacksRoadsAndTypesAsRetail()
    {
        // 1<<28 | types 1,1,1,1 at 15, 10, 5, 0.
        Assert.Equal(0x10008421u, TerrainBlend.PaletteCode(0, 0, 0, 0, 1, 1, 1, 1));
        Assert.Equal(0x15008421u, TerrainBlend.PaletteCode(1, 1, 0, 0, 1, 1, 1, 1)); // road bits at 26 and 24
        Assert.Equal(0x100190A6u, TerrainBlend.PaletteCode(0, 0, 0, 0, 3, 4, 5, 6));
    }

    [Fact]
    public void ThePickHashesThePaletteCodeIn32BitArithmetic()
    {
        // (1379576222·p − 1372186442) mod 2³², times n, over 2³²: worked for these codes by hand.
        Assert.Equal(1, TerrainBlend.PseudoRandomIndex(0x10008421, 4));
        Assert.Equal(2, TerrainBlend.PseudoRandomIndex(0x100190A6, 4));
        Assert.Equal(1, TerrainBlend.PseudoRandomIndex(0x100190A6, 3));
        Assert.Equal(0, TerrainBlend.PseudoRandomIndex(0x10008841, 1));
        // A quarter turn moves each corner bit on: 8 → 1 → 2 → 4 → 8; a side 9 → 3 → 6 → 12.
        Assert.Equal(1u, TerrainBlend.Rotate(8));
        Assert.Equal(2u, TerrainBlend.Rotate(1));
        Assert.Equal(3u, TerrainBlend.Rotate(9));
        Assert.Equal(12u, TerrainBlend.Rotate(6));
    }

    [Fact]
    public void OneTypeEverywhereIsTheBaseAlone()
    {
        var b = TerrainBlend.Select(Merge(), 0x10008421);
        Assert.Equal(1, b.BaseType);
        Assert.Empty(b.Overlays);
        Assert.Empty(b.Roads);
    }

    [Fact]
    public void FourTypesTakeSouthWestAsTheBaseAndTheOthersThroughCornerMaps()
    {
        var b = TerrainBlend.Select(Merge(), TerrainBlend.PaletteCode(0, 0, 0, 0, 3, 4, 5, 6));
        Assert.Equal(3, b.BaseType);
        // Corner codes 2, 4, 8 through the hashed corner map (index 2 of 4), coded 8: turned 2, 3 and 0 quarters.
        Assert.Equal([new TerrainOverlay(4, 2, 2), new TerrainOverlay(5, 2, 3), new TerrainOverlay(6, 2, 0)], b.Overlays);
    }

    [Fact]
    public void TwoCornersOfOneTypeBesideEachOtherMergeIntoOneSideOverlay()
    {
        // South-west and north-west type 1 (the base), south-east and north-east type 2: the overlay covers corners 2 + 4 = 6,
        // a side code, so the side map (coded 9) turned twice (9 → 3 → 6); side maps come after the four corner maps.
        var b = TerrainBlend.Select(Merge(), TerrainBlend.PaletteCode(0, 0, 0, 0, 1, 2, 2, 1));
        Assert.Equal(1, b.BaseType);
        Assert.Equal([new TerrainOverlay(2, 4, 2)], b.Overlays);
    }

    [Fact]
    public void RoadsPickTheirCodesAndMaps()
    {
        // Road on south-west and south-east: mask 3, one road code 3 → road map 0 (coded 3) unturned, after 4 + 1 terrain maps.
        var b = TerrainBlend.Select(Merge(), 0x15008421);
        Assert.Equal(1, b.BaseType);
        Assert.Equal([new TerrainOverlay(TerrainBlend.RoadType, 5, 0)], b.Roads);
        // Road everywhere: the road texture alone.
        var all = TerrainBlend.Select(Merge(), TerrainBlend.PaletteCode(1, 1, 1, 1, 1, 1, 1, 1));
        Assert.Equal(TerrainBlend.RoadType, all.BaseType);
        Assert.Empty(all.Overlays);
        Assert.Empty(all.Roads);
        // Three road corners (south-east, north-east, north-west: mask 0xE, palette code 0x11508421) draw codes 6 and 12.
        // The hash picks map 0 of 2; retail tries that map's four turns before the next map: 3 → 6 fits at one turn,
        // 3 → 6 → 12 at two.
        Assert.Equal(0x11508421u, TerrainBlend.PaletteCode(0, 1, 1, 1, 1, 1, 1, 1));
        Assert.Equal(0, TerrainBlend.PseudoRandomIndex(0x11508421, 2));
        var three = TerrainBlend.Select(Merge(), 0x11508421);
        Assert.Equal([new TerrainOverlay(TerrainBlend.RoadType, 5, 1), new TerrainOverlay(TerrainBlend.RoadType, 5, 2)], three.Roads);
    }

    [Fact]
    public void TheTextureOfATypeFallsBackToTheFirstDescription()
    {
        var m = Merge();
        Assert.Equal(0x05000001u, TerrainBlend.TerrainTexture(m, 1)!.TextureId);
        Assert.Equal(0x05000001u, TerrainBlend.TerrainTexture(m, 17)!.TextureId); // retail GetTerrainTex: desc 0 when none names the type
        Assert.Null(TerrainBlend.TerrainTexture(new TexMerge(), 1));
        Assert.Equal([0x05000100u, 0x05000101u, 0x05000102u, 0x05000103u, 0x05000200u, 0x05000300u, 0x05000301u], TerrainBlend.AlphaMaps(m));
    }
}
