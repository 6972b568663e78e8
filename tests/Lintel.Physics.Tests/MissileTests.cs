using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>Retail's path-clipped projectile sweep with the perfect clip's time of impact, on the sample world.</summary>
public class MissileTests : IClassFixture<SampleWorldFixture>
{
    private const float R = ShapeSweeper.DefaultProjectileRadius;
    private readonly SampleWorldFixture _w;

    public MissileTests(SampleWorldFixture w) => _w = w;

    private Position Place(string name, float lift)
    {
        var p = _w.Manifest.FindPlace(name)!;
        return new Position(p.CellId, p.Point + new Vector3(0, 0, lift));
    }

    [Fact]
    public void AShotIntoTheVestibuleWallStopsTouchingItAtTheTimeOfImpact()
    {
        var from = Place("cottage.vestibule", 1); // x 28.5..31.5: the east wall's face at x 31.5
        var hit = new ShapeSweeper(_w.Graph).Shoot(from, new Vector3(10, 0, 0));
        Assert.True(hit.Hit);
        Assert.Equal(ImpactKind.CellGeometry, hit.What);
        Assert.Equal(from.Cell, hit.Cell);
        Assert.True(hit.Normal.X < -0.99f, $"normal {hit.Normal}");
        Assert.InRange(hit.Point.X, 31.5f - 0.003f, 31.5f + 0.001f);
        Assert.InRange(hit.Position.Origin.X, 31.5f - R - 0.003f, 31.5f - R + 0.001f);
        Assert.Equal((31.5 - R - from.Origin.X) / 10, hit.Time, 3);
    }

    [Fact]
    public void AShotThroughTheDoorCrossesIntoTheMainRoomAndHitsItsFarWall()
    {
        var from = Place("cottage.vestibule", 1.2f);
        var main = _w.Manifest.FindPlace("cottage.main")!.CellId;
        var hit = new ShapeSweeper(_w.Graph).Shoot(from, new Vector3(0, 20, 0));
        Assert.True(hit.Hit);
        Assert.Equal(ImpactKind.CellGeometry, hit.What);
        Assert.Equal(main, hit.Cell);
        Assert.True(hit.Normal.Y < -0.99f, $"normal {hit.Normal}");
        var room = _w.Graph.GetEnvCell(main)!;
        Assert.True(room.PointInCell(hit.Position.Origin));
        // Touching: a hair smaller sphere is clear of the walls, a hair larger one is not.
        var local = room.Frame.GlobalToLocal(hit.Position.Origin);
        Assert.False(room.Structure.PhysicsBsp.SphereIntersectsSolid(new Sphere(local, R - 0.004f), true));
        Assert.True(room.Structure.PhysicsBsp.SphereIntersectsSolid(new Sphere(local + new Vector3(0, 0.006f, 0), R), true)
            || room.Structure.PhysicsBsp.SphereIntersectsSolid(new Sphere(room.Frame.GlobalToLocal(hit.Position.Origin + new Vector3(0, 0.006f, 0)), R), true));
        Assert.Equal((hit.Position.Origin.Y - from.Origin.Y) / 20, hit.Time, 3);
    }

    [Fact]
    public void AShotOverTheLandblockSeamFliesOnInTheNextBlockAndStrikesItsTerrain()
    {
        var from = Place("seam.west", 1.5f); // (188, 150) in 0xA9B4, 4 m west of the seam
        var sweeper = new ShapeSweeper(_w.Graph);
        var level = sweeper.Shoot(from, new Vector3(20, 0, 0), seconds: 0.4);
        Assert.False(level.Hit);
        Assert.True(level.Succeeded);
        Assert.Equal(0xAAB4, level.Cell.Landblock);
        Assert.Equal(188 + 8 - 192, level.Position.Origin.X, 2);

        var down = sweeper.Shoot(from, new Vector3(20, 0, -5), seconds: 1);
        Assert.True(down.Hit);
        Assert.Equal(ImpactKind.Terrain, down.What);
        Assert.Equal(0xAAB4, down.Cell.Landblock);
        var land = _w.Graph.GetLandCell(down.Cell)!;
        var p = down.Point;
        float ground = land.TriangleAt(p.X, p.Y).PlaneHeightAt(p.X, p.Y);
        Assert.InRange(down.Position.Origin.Z - R - ground, -0.01f, 0.01f); // the projectile rests on the terrain where it struck
        Assert.True(down.Normal.Z > 0.9f);
        // Along its straight path (no gravity): x advanced 4 m per metre dropped.
        Assert.Equal((down.Position.Origin.X + 192 - from.Origin.X) / 20, down.Time, 3);
    }

    [Fact]
    public void AShotIntoAnotherBodyNamesItButPassesThroughTheShooter()
    {
        var street = _w.Manifest.FindPlace("street.middle")!;
        var shadows = new ObjectShadows();
        var shooter = new PhysicsBody(_w.Graph, _w.Shape, shadows);
        shooter.Place(new Position(street.CellId, street.Point));
        var target = new PhysicsBody(_w.Graph, _w.Shape, shadows);
        target.Place(new Position(street.CellId, street.Point + new Vector3(0, 6, 0)));
        var from = new Position(street.CellId, street.Point + new Vector3(0, 0, 0.48f)); // inside the shooter's foot sphere
        var hit = new ShapeSweeper(_w.Graph, shadows).Shoot(from, new Vector3(0, 30, 0), shooter: shooter);
        Assert.Equal(ImpactKind.Body, hit.What);
        Assert.Same(target, hit.Body);
        float expectY = target.Position.Origin.Y - 0.48f - R; // touching the target's foot sphere, centre to centre
        Assert.InRange(hit.Position.Origin.Y, expectY - 0.003f, expectY + 0.001f);
        Assert.True(hit.Normal.Y < -0.99f);
        Assert.Equal((expectY - from.Origin.Y) / 30, hit.Time, 3);

        target.State |= PhysicsState.Ethereal; // an ethereal body is flown through
        var through = new ShapeSweeper(_w.Graph, shadows).Shoot(from, new Vector3(0, 30, 0), seconds: 0.3, shooter: shooter);
        Assert.NotEqual(ImpactKind.Body, through.What);
    }

    [Fact]
    public void AMissileBodyStopsAtItsLastClearSubStepAndIsAMissileNoMore()
    {
        var from = Place("cottage.vestibule", 1);
        var arrow = new PhysicsBody(_w.Graph, new BodyShape([new Sphere(Vector3.Zero, R)], 0, 0, 0, R))
        {
            State = PhysicsState.Missile | PhysicsState.ReportCollisions,
        };
        arrow.Place(from);
        arrow.Velocity = new Vector3(10, 0, 0);
        for (int i = 0; i < 12 && (arrow.State & PhysicsState.Missile) != 0; i++) arrow.Tick(1 / 30.0, Vector3.Zero);
        Assert.Equal(PhysicsState.ReportCollisions, arrow.State);
        Assert.NotNull(arrow.LastCollisionNormal);
        // No perfect clip for a retail missile: it stops at the last sub-step (≤ one radius) short of the wall.
        Assert.InRange(arrow.Position.Origin.X, 31.5f - 2 * R - 0.001f, 31.5f - R + 0.001f);
        Assert.Equal(from.Cell, arrow.CellId);
    }

    [Fact]
    public void ShotsAllocateNothingOnceWarmAndBadInputIsAClearError()
    {
        var sweeper = new ShapeSweeper(_w.Graph);
        var from = Place("cottage.vestibule", 1);
        for (int i = 0; i < 5; i++) sweeper.Shoot(from, new Vector3(0, 20, 0));
        ThreadAllocations.AssertNoneInEachStep(20, i => sweeper.Shoot(from, new Vector3(i % 2 == 0 ? 10 : -10, 20, 0)));
        Assert.Throws<ArgumentException>(() => sweeper.Shoot(from, new Vector3(float.NaN, 0, 0)));
        Assert.Throws<ArgumentException>(() => sweeper.Shoot(from, Vector3.UnitX, radius: 0));
        Assert.Throws<ArgumentException>(() => sweeper.Shoot(from, Vector3.UnitX, seconds: -1));
        Assert.False(sweeper.Shoot(new Position(new CellId(0xA9B401F0), from.Origin), Vector3.UnitX).Succeeded);
    }
}
