using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

public class TerrainWalkTests
{
    private static (PhysicsBody Body, CellGraph Graph) Spawn(Func<float, float, float> height, CellId cell, Vector3 at)
    {
        var graph = new CellGraph(new TerrainWorld(height));
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        body.Place(new Position(cell, at));
        return (body, graph);
    }

    [Fact]
    public void PlacementSettlesOnTheGround()
    {
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, 10.5f));
        Assert.Equal(CellId.LandCell(0xA9, 0xB4, 2, 2), body.Cell!.Id);
        Assert.True(body.OnWalkable, "grounded after placement");
        Assert.InRange(body.Position.Origin.Z, 9.99f, 10.01f);
    }

    [Fact]
    public void WalkingOnFlatGroundMovesAndStaysGrounded()
    {
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, 10));
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, new Vector3(4, 0, 0));
        Assert.InRange(body.Position.Origin.X, 63.5f, 64.5f);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z, 9.99f, 10.01f);
    }

    [Fact]
    public void WalkingUpASlopeFollowsTheTerrain()
    {
        Func<float, float, float> h = (x, y) => 10 + 0.3f * (x - 32_000);
        var (body, _) = Spawn(h, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, h(0xA9 * 192 + 60, 0) + 0.2f));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, new Vector3(3, 0, 0));
        float ground = h(0xA9 * 192 + body.Position.Origin.X, 0);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z - ground, -0.05f, 0.05f);
        Assert.InRange(body.Position.Origin.X, 65f, 67f);
    }

    [Fact]
    public void AnUpwardVelocityLiftsTheBodyOffTheGroundAndItComesBackDown()
    {
        // Retail check_contact: moving away from the ground plane, the sweep starts without contact, so the
        // keep-grounded step-down does not pin the body: 4 m/s up rises v²/2g ≈ 0.82 m, plus 0.13 m in the first
        // quantum (still grounded at its start, so without gravity, as retail's calc_acceleration), and lands again.
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, 10));
        body.Velocity = new Vector3(0, 0, 4);
        float top = 0;
        bool left = false;
        for (int i = 0; i < 60; i++)
        {
            body.Tick(1 / 30.0, Vector3.Zero);
            top = MathF.Max(top, body.Position.Origin.Z - 10);
            left |= !body.OnWalkable;
        }
        Assert.True(left, "the body never left the ground");
        Assert.InRange(top, 0.85f, 1.0f);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z, 9.99f, 10.02f);
    }

    [Fact]
    public void ALandingGivesBackOnlyTheElasticShareOfTheFall()
    {
        // Retail handle_all_collisions: landing from the air reflects the speed into the ground times the
        // elasticity (0.05), so a 2 m fall (≈ 6.3 m/s) comes back as ≈ 0.31 m/s up: a hop of under a centimetre.
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, 12.2f));
        float? afterLanding = null;
        for (int i = 0; i < 40 && afterLanding == null; i++)
        {
            body.Tick(1 / 30.0, Vector3.Zero);
            if (body.OnWalkable) afterLanding = body.Velocity.Z;
        }
        Assert.NotNull(afterLanding);
        Assert.InRange(afterLanding!.Value, 0.15f, 0.45f);
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, Vector3.Zero);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z, 9.99f, 10.02f);
        Assert.True(body.Velocity.Length() < 0.01f, $"still moving at {body.Velocity}");
    }

    [Fact]
    public void CrossingALandblockSeamGivesTheNeighboursCellIds()
    {
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 7, 3), new Vector3(190, 80, 10));
        var changes = new List<(CellId, CellId)>();
        body.CellChanged += (_, e) => changes.Add((e.OldCell, e.NewCell));
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, new Vector3(4, 0, 0));
        Assert.Equal(CellId.LandCell(0xAA, 0xB4, 0, 3), body.Cell!.Id);
        Assert.Equal(0xAAB4, body.Position.Cell.Landblock);
        Assert.InRange(body.Position.Origin.X, 1.5f, 2.5f); // rebased into the new landblock's frame
        Assert.Single(changes);
        Assert.Equal((CellId.LandCell(0xA9, 0xB4, 7, 3), CellId.LandCell(0xAA, 0xB4, 0, 3)), changes[0]);
    }

    [Fact]
    public void FallingLandsOnTheGround()
    {
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 2, 2), new Vector3(60, 60, 10));
        // Lift it 5 m into the air and let go.
        body.Place(new Position(body.Position.Cell, new Vector3(60, 60, 15)));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, Vector3.Zero);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z, 9.99f, 10.05f);
    }

    [Fact]
    public void StandingStillNeverChangesTheCell()
    {
        var (body, _) = Spawn((x, y) => 10, CellId.LandCell(0xA9, 0xB4, 1, 1), new Vector3(48, 48, 10)); // on a cell corner
        int changes = 0;
        body.CellChanged += (_, _) => changes++;
        for (int i = 0; i < 300; i++) body.Tick(1 / 30.0, Vector3.Zero);
        Assert.Equal(0, changes);
    }
}

public class BadInputTests
{
    [Fact]
    public void NonFiniteInputsAreRefusedWithoutMovingTheBody()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        Assert.Throws<InvalidOperationException>(() => body.Tick(0.1, Vector3.Zero)); // not placed yet
        Assert.Throws<ArgumentException>(() => body.Place(new Position(new CellId(0xA9B40012), new Vector3(float.NaN, 1, 1))));
        Assert.Throws<ArgumentException>(() => body.Place(new Position(new CellId(0xA9B40041), new Vector3(1, 1, 1))));
        body.Place(new Position(new CellId(0xA9B40012), new Vector3(30, 30, 10)));
        var before = body.Position;
        Assert.Throws<ArgumentException>(() => body.Tick(0.1, new Vector3(float.NaN, 0, 0)));
        Assert.Throws<ArgumentOutOfRangeException>(() => body.Tick(double.PositiveInfinity, Vector3.Zero));
        Assert.Throws<ArgumentOutOfRangeException>(() => body.Tick(-1, Vector3.Zero));
        Assert.Equal(before, body.Position);
    }
}
