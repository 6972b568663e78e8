using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// An outdoor static object (the sample street's well-head, a landblock object straddling the land-cell line
/// y = 72) is shadowed into every land cell it reaches over and collides from each of them.
/// </summary>
public class OutdoorStaticTests : IClassFixture<SampleWorldFixture>
{
    private static readonly CellId North = new(0xA9B40014), South = new(0xA9B40013);
    private const float Street = 26.7f;
    private readonly SampleWorldFixture _w;

    public OutdoorStaticTests(SampleWorldFixture w) => _w = w;

    [Fact]
    public void TheWellIsShadowedIntoTheLandCellsItReachesOver()
    {
        Assert.Single(_w.Graph.GetLandCell(North)!.StaticParts);
        Assert.Single(_w.Graph.GetLandCell(South)!.StaticParts);
        Assert.Same(_w.Graph.GetLandCell(North)!.StaticParts[0].Bsp, _w.Graph.GetLandCell(South)!.StaticParts[0].Bsp);
        Assert.Empty(_w.Graph.GetLandCell(new CellId(0xA9B4000C))!.StaticParts); // the cell west of them
    }

    [Fact]
    public void AStoneReachingOverALandblockSeamCollidesFromTheNeighbourBlock()
    {
        // The boundary stone stands in 0xA9B4 (x 190.5..192.5) and reaches 0.5 m over the seam into 0xAAB4.
        var east = _w.Graph.GetLandCell(new CellId(0xAAB40006))!;
        var stone = Assert.Single(east.StaticParts);
        Assert.InRange(stone.Frame.Origin.X, -0.51f, -0.49f); // re-expressed in 0xAAB4's frame
        var start = _w.Manifest.FindPlace("seam.stone")!;
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        body.Place(new Position(start.CellId, start.Point));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, new Vector3(-2.5f, 0, 0));
        Assert.Equal(0xAAB4, body.Position.Cell.Landblock);
        Assert.InRange(body.Position.Origin.X, 0.5f + 0.48f - 0.001f, 0.5f + 0.48f + 0.09f); // stopped at the stone's east face
    }

    [Theory]
    [InlineData(74f, -2.5f, 72.6f + 0.48f)] // from the north, in 0x…14: stops at the well's north face
    [InlineData(70f, 2.5f, 71.4f - 0.48f)]  // from the south, in 0x…13, whose array never holds 0x…14 here
    public void WalkingIntoTheWellStopsAtItsFace(float startY, float vy, float stopY)
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        var start = startY > 72 ? North : South;
        body.Place(new Position(start, new Vector3(60, startY, Street)));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, new Vector3(0, vy, 0));
        float y = body.Position.Origin.Y;
        Assert.InRange(MathF.Abs(y - stopY), 0, 0.09f);
        Assert.True((y - stopY) * vy <= 0.001f, $"went past the face: y {y}");
        Assert.Equal(start, body.Cell!.Id);
    }
}
