using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// A position whose origin lies exactly on a floor is not where retail bodies rest: the human's foot sphere (radius
/// 0.48 at z 0.475) then reaches 5 mm into the floor, and retail placement refuses the spot and searches rings round
/// it. Bodies rest 5 mm up (<c>Lintel.Authoring.SampleBody.RestLift</c>, the 0.005 of retail positions).
/// </summary>
public sealed class PlacementOnFloorTests(SampleWorldFixture world) : IClassFixture<SampleWorldFixture>
{
    private const float CellarFloor = 22.7f;

    [Fact]
    public void AtRestHeightABodyStaysWhereItIsPlaced()
    {
        var cellar = world.Manifest.FindPlace("cottage.cellar")!;
        Assert.Equal(CellarFloor + 0.005f, cellar.Point.Z, 4);
        var body = new PhysicsBody(world.Graph, world.Shape);
        body.Place(new Position(cellar.CellId, cellar.Point));
        Assert.Equal(cellar.CellId, body.CellId.Value);
        Assert.Equal(cellar.Point, body.Position.Origin);
    }

    /// <summary>
    /// Retail's InitialPlacement query (<c>sphere_intersects_solid_poly</c>) accepts the overlapping foot: the sphere
    /// straddles a split, the first side finds the floor polygon, and a straddled node then answers "is the centre in
    /// solid" (no) rather than "hit". The placement check that follows (<c>sphere_intersects_solid</c>) sees the
    /// overlap, so <c>find_placement_pos</c> tries rings of spots at the same height: every one inside the cellar
    /// overlaps its floor too, and the first clear one lies beyond the cellar's walls, in the earth under the land cell.
    /// </summary>
    [Fact]
    public void WithItsOriginOnTheFloorPlaneRetailPlacementMovesTheBodyOutOfTheCellar()
    {
        var cellar = world.Manifest.FindPlace("cottage.cellar")!;
        var onFloor = cellar.Point with { Z = CellarFloor };
        var body = new PhysicsBody(world.Graph, world.Shape);
        body.Place(new Position(cellar.CellId, onFloor));
        Assert.True(body.CellId.IsOutdoor, $"placed in {body.CellId}");
        var moved = body.Position.Origin - onFloor;
        Assert.True(new Vector2(moved.X, moved.Y).Length() > 1, $"moved by {moved}");
    }
}
