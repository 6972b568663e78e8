using System.Numerics;
using Lintel.World;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Terrain water (retail calc_water_type / get_water_depth): terrain types 16–20 are water; a body sinks 0.9 m in
/// a flooded cell and 0.45 m (or 0.1 m) in a partly flooded one; a flooded landblock cannot be entered.
/// </summary>
public class WaterTests
{
    private const float Ground = 10;
    private const ushort WaterStandingFresh = 17;

    private static (PhysicsBody Body, CellGraph Graph) Spawn(Func<float, float, ushort> terrainType, Vector3 at)
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground, terrainType));
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        body.Place(new Position(CellId.LandCell(0xA9, 0xB4, (int)(at.X / 24), (int)(at.Y / 24)), at));
        return (body, graph);
    }

    // Water on the vertices x ≥ 0xA9·192 + 96 of landblock 0xA9B4: cells with cx ≥ 4 are flooded, cx = 3 partly.
    private static ushort PondEast(float gx, float gy) => gx >= 0xA9 * 192 + 96 ? WaterStandingFresh : (ushort)1;

    [Fact]
    public void CellsKnowTheirWaterFromTheirCorners()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground, PondEast));
        Assert.Equal(WaterType.EntirelyWater, graph.GetLandCell(CellId.LandCell(0xA9, 0xB4, 5, 2))!.Water.Type);
        Assert.Equal(WaterType.PartiallyWater, graph.GetLandCell(CellId.LandCell(0xA9, 0xB4, 3, 2))!.Water.Type);
        Assert.Equal(WaterType.NotWater, graph.GetLandCell(CellId.LandCell(0xA9, 0xB4, 1, 2))!.Water.Type);
        Assert.False(graph.GetLandCell(CellId.LandCell(0xA9, 0xB4, 5, 2))!.Water.BlockFlooded);
    }

    [Fact]
    public void AWaderSinksByTheRetailDepths()
    {
        var (body, _) = Spawn(PondEast, new Vector3(60, 60, Ground));
        float? edgeNear = null, edgeFar = null;
        for (int i = 0; i < 600; i++) // 50 m at 2.5 m/s
        {
            body.Tick(1 / 30.0, new Vector3(2.5f, 0, 0));
            float x = body.Position.Origin.X;
            if (x is > 78 and < 82) edgeNear = body.Position.Origin.Z;  // cell 3's west half: dry corners, 0.1 m
            if (x is > 90 and < 94) edgeFar = body.Position.Origin.Z;   // cell 3's east half: water corners, 0.45 m
        }
        Assert.InRange(body.Position.Origin.X, 100, 120); // in flooded cell 4
        Assert.InRange(body.Position.Origin.Z, Ground - 0.9f - 0.01f, Ground - 0.9f + 0.01f);
        Assert.InRange(edgeNear!.Value, Ground - 0.1f - 0.01f, Ground - 0.1f + 0.01f);
        Assert.InRange(edgeFar!.Value, Ground - 0.45f - 0.01f, Ground - 0.45f + 0.01f);
        Assert.True(body.OnWalkable);
        Assert.True(body.Contact.IsWater);
    }

    [Fact]
    public void AFloodedLandblockCannotBeEntered()
    {
        // Block 0xAAB4 is all water; walking east across the seam x = 0xAA·192 stops at it.
        var (body, _) = Spawn((gx, gy) => gx >= 0xAA * 192 ? WaterStandingFresh : (ushort)1, new Vector3(188, 60, Ground));
        for (int i = 0; i < 90; i++) body.Tick(1 / 30.0, new Vector3(2.5f, 0, 0));
        Assert.Equal(0xA9B4, body.Position.Cell.Landblock);
        Assert.InRange(body.Position.Origin.X, 190, 192);
        Assert.True(body.OnWalkable);
    }
}
