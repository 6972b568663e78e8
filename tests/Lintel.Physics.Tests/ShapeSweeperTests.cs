using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>Sweeping a shape without a body, on the sample cottage.</summary>
public class ShapeSweeperTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public ShapeSweeperTests(SampleWorldFixture w) => _w = w;

    private Position Place(string name)
    {
        var p = _w.Manifest.FindPlace(name)!;
        return new Position(p.CellId, p.Point);
    }

    private static Position Moved(Position p, Vector3 by) => new(p.Cell, p.Origin + by);

    [Fact]
    public void ASweepThroughTheDoorEndsInTheVestibuleAndReachesTheTarget()
    {
        var sweeper = new ShapeSweeper(_w.Graph);
        var street = Place("street.cottage-door");
        var to = Place("cottage.vestibule");
        var lift = new Vector3(0, 0, 0.3f);
        var r = sweeper.Sweep(_w.Shape, Moved(street, lift), Moved(to, lift));
        Assert.True(r.Succeeded);
        Assert.True(r.ReachedTarget, $"stopped at {r.Position.Origin} in {r.Cell}");
        Assert.Equal(to.Cell, r.Cell);
    }

    [Fact]
    public void ASweepIntoAWallIsBlockedAndStaysInItsCell()
    {
        var sweeper = new ShapeSweeper(_w.Graph);
        var vestibule = Place("cottage.vestibule");
        var start = Moved(vestibule, new Vector3(0, 0, 0.3f));
        var r = sweeper.Sweep(_w.Shape, start, Moved(start, new Vector3(6, 0, 0))); // east, through the side wall
        Assert.True(r.Succeeded);
        Assert.False(r.ReachedTarget);
        Assert.Equal(vestibule.Cell, r.Cell);
        Assert.NotNull(r.CollisionNormal);
        Assert.True(r.CollisionNormal!.Value.X < -0.9f, $"normal {r.CollisionNormal}"); // the wall faces back west
        Assert.True(r.Position.Origin.X - start.Origin.X < 1.5f, "went through the wall");
    }

    [Fact]
    public void PlacementResolvesTheCellFromScratchAndSettlesOnTheFloor()
    {
        var sweeper = new ShapeSweeper(_w.Graph);
        var vestibule = Place("cottage.vestibule");
        // Asked for by the outdoor land cell's id, the point is inside the building: the vestibule holds it.
        var outdoor = new Position(new CellId(0xA9B4000D), vestibule.Origin + new Vector3(0, 0, 0.5f));
        var r = sweeper.Place(_w.Shape, outdoor);
        Assert.True(r.Succeeded);
        Assert.Equal(vestibule.Cell, r.Cell);
        Assert.Equal(vestibule.Origin.Z, r.Position.Origin.Z, 2);
    }

    [Fact]
    public void BadPositionsAreRefusedWithArgumentErrors()
    {
        var sweeper = new ShapeSweeper(_w.Graph);
        var p = Place("cottage.vestibule");
        Assert.Throws<ArgumentException>(() => sweeper.Sweep(_w.Shape, new Position(p.Cell, new Vector3(float.NaN, 0, 0)), p));
        Assert.Throws<ArgumentException>(() => sweeper.Place(_w.Shape, new Position(new CellId(0xA9B40000), Vector3.Zero)));
        Assert.False(sweeper.Place(_w.Shape, new Position(new CellId(0xA9B401F0), p.Origin)).Succeeded); // an EnvCell the world does not have
    }
}
