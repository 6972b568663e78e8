using System.Numerics;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class LandblockTests
{
    [Fact]
    public void Land_block_info_counts_the_cells_of_its_structures_and_lists_buildings()
    {
        var a = Samples.Cottage(); // 0x0130..0x0133 — not contiguous with 0x0100 on its own
        Assert.Throws<InvalidOperationException>(() => new LandBlockInfoBuilder(Samples.Landblock).Add(a).Build());

        var first = new StructureBuilder("house", Samples.Landblock);
        var hall = first.AddRoom("hall", Samples.Box(0, 0, 0, 4, 4, 3));
        first.AddExit(hall, Face.South, Opening.Door());
        first.AsBuilding(new BuildingOptions(0x01000B00));
        var house = first.Build();
        var second = new StructureBuilder("crypt", Samples.Landblock, firstCellPart: 0x0101, environmentId: 0x0D000200);
        second.AddRoom("tomb", Samples.Box(0, 0, -20, 4, 4, -17));
        var crypt = second.Build();

        var info = new LandBlockInfoBuilder(Samples.Landblock).Add(crypt).Add(house).AddObject(0x01000001, Placement.At(new Vector3(5, 5, 0))).Build();
        Assert.Equal(0xA9B4FFFEu, info.Id);
        Assert.Equal(2u, info.NumCells);
        Assert.Single(info.Buildings);
        Assert.Equal(0x01000B00u, info.Buildings[0].ModelId);
        Assert.Single(info.Objects);
        Assert.Throws<ArgumentException>(() => new LandBlockInfoBuilder(0x0102).Add(house));
    }

    [Fact]
    public void Height_table_is_monotonic_non_linear_and_retail_sized()
    {
        var t = LandHeightTables.RetailLike();
        Assert.Equal(256, t.Length);
        Assert.Equal(0, t[0]);
        Assert.InRange(t[255], 350, 450);
        for (int i = 1; i < 256; i++) Assert.True(t[i] > t[i - 1]);
        Assert.True(t[255] - t[254] > 2 * (t[1] - t[0]), "the steps grow with height");
        var region = TerrainAuthoring.CreateRegion();
        Assert.Equal(Region.DefaultId, region.Id);
        Assert.Equal(t, region.LandDefs.LandHeightTable);
        Assert.Equal(32, region.Terrain.TerrainTypes.Count);
        Assert.Equal("WaterDeepSea", region.Terrain.TerrainTypes[0x14].TerrainName);
    }

    [Fact]
    public void Land_blocks_store_the_nearest_table_index_of_the_height_function()
    {
        var t = LandHeightTables.RetailLike();
        Assert.Equal(0, LandHeightTables.NearestIndex(t, -5));
        Assert.Equal(255, LandHeightTables.NearestIndex(t, 10_000));
        for (int i = 0; i < 256; i++) Assert.Equal(i, LandHeightTables.NearestIndex(t, t[i]));
        Func<float, float, float> h = (x, y) => 0.05f * x + 0.02f * y;
        var block = TerrainAuthoring.LandBlock(0x0203, t, h, (x, y) => TerrainWord.Make(1, 3, 2), hasObjects: true);
        Assert.Equal(0x0203FFFFu, block.Id);
        Assert.Equal(1u, block.HasObjects);
        for (int vx = 0; vx < 9; vx++)
            for (int vy = 0; vy < 9; vy++)
            {
                float want = h(2 * 192 + 24 * vx, 3 * 192 + 24 * vy);
                float got = t[block.GetHeight(vx, vy)];
                int i = block.GetHeight(vx, vy);
                Assert.True(MathF.Abs(got - want) <= MathF.Abs(t[Math.Min(255, i + 1)] - want) && MathF.Abs(got - want) <= MathF.Abs(t[Math.Max(0, i - 1)] - want));
                Assert.Equal(3, TerrainWord.Type(block.GetTerrain(vx, vy)));
            }
        // Neighbouring blocks agree along their shared edge.
        var east = TerrainAuthoring.LandBlock(0x0303, t, h);
        for (int vy = 0; vy < 9; vy++) Assert.Equal(block.GetHeight(8, vy), east.GetHeight(0, vy));
    }

    [Fact]
    public void A_dungeon_landblock_is_flat_zero()
    {
        var flat = TerrainAuthoring.FlatLandBlock(0x0101);
        Assert.All(flat.Height, h => Assert.Equal(0, h));
        Assert.All(flat.Terrain, w => Assert.Equal(0, w));
        Assert.Equal(0x0101FFFFu, flat.Id);
        Assert.Equal(1u, flat.HasObjects);
    }
}
