using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>Bodies sharing an <see cref="ObjectShadows"/> registry collide with each other's spheres.</summary>
public class BodyCollisionTests
{
    private const float Ground = 10, Radius = 0.48f, SubStep = 2.5f / 30 + 0.001f;
    private static readonly CellId Cell = CellId.LandCell(0xA9, 0xB4, 2, 2);

    private static PhysicsBody Body(CellGraph graph, ObjectShadows shadows, float x, float y)
    {
        var body = new PhysicsBody(graph, TerrainWorld.Person, shadows: shadows);
        body.Place(new Position(Cell, new Vector3(x, y, Ground)));
        return body;
    }

    private static float Horizontal(PhysicsBody a, PhysicsBody b)
    {
        var d = a.Position.Origin - b.Position.Origin;
        return MathF.Sqrt(d.X * d.X + d.Y * d.Y);
    }

    [Fact]
    public void AWalkerStopsAgainstAStandingBody()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var standing = Body(graph, shadows, 60, 60);
        var walker = Body(graph, shadows, 60, 57);
        for (int i = 0; i < 60; i++)
        {
            walker.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
            Assert.True(Horizontal(walker, standing) >= 2 * Radius - 0.002f, $"tick {i}: walked into the other body");
        }
        Assert.InRange(Horizontal(walker, standing), 2 * Radius - 0.002f, 2 * Radius + SubStep);
        Assert.Equal(new Vector3(60, 60, Ground), standing.Position.Origin);
        Assert.True(walker.OnWalkable);
    }

    [Fact]
    public void AWalkerOffCentreSlidesRoundAStandingBody()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var standing = Body(graph, shadows, 60, 60);
        var walker = Body(graph, shadows, 60.3f, 57);
        for (int i = 0; i < 90; i++)
        {
            walker.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
            Assert.True(Horizontal(walker, standing) >= 2 * Radius - 0.002f, $"tick {i}: walked into the other body");
        }
        Assert.True(walker.Position.Origin.Y > 61.5f, $"did not get past: {walker.Position.Origin}");
    }

    [Fact]
    public void WithoutASharedRegistryBodiesPassThroughEachOther()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var standing = Body(graph, new ObjectShadows(), 60, 60);
        var walker = Body(graph, new ObjectShadows(), 60, 57);
        for (int i = 0; i < 60; i++) walker.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        Assert.True(walker.Position.Origin.Y > 61, "separate registries must not see each other");
    }

    [Fact]
    public void ShadowsFollowTheBodyAndARemovedBodyNoLongerBlocks()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var mover = Body(graph, shadows, 70, 60); // cell (2, 2) spans x 48..72; 2 m from its east edge
        Assert.Contains(mover, shadows.In(Cell));
        Assert.Equal([Cell], mover.ShadowCells);
        for (int i = 0; i < 60; i++) mover.Tick(1 / 30.0, new Vector3(4, 0, 0)); // 8 m east, well inside (3, 2)
        Assert.DoesNotContain(mover, shadows.In(Cell));
        Assert.Contains(mover, shadows.In(CellId.LandCell(0xA9, 0xB4, 3, 2)));

        var walker = Body(graph, shadows, mover.Position.Origin.X, mover.Position.Origin.Y - 3);
        mover.RemoveShadows();
        Assert.Equal(0, shadows.In(mover.Cell!.Id).Count(b => b == mover));
        for (int i = 0; i < 60; i++) walker.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        Assert.True(walker.Position.Origin.Y > mover.Position.Origin.Y + 1, "a removed body still blocked");
    }

    [Fact]
    public void PlacingOntoAnotherBodyTakesTheNearestClearSpot()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var first = Body(graph, shadows, 60, 60);
        var second = Body(graph, shadows, 60.2f, 60);
        Assert.True(Horizontal(first, second) >= 2 * Radius - 0.002f, $"placed {Horizontal(first, second)} m apart");
    }

    [Fact]
    public void BodyCollisionsAllocateNothingOnceWarm()
    {
        // Both bodies cross the land-cell line x = 72 and back, so shadow lists empty, go and come back.
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var other = Body(graph, shadows, 70, 60.5f);
        var walker = Body(graph, shadows, 70, 59.5f);
        void Step(int i)
        {
            var v = new Vector3(i < 30 ? 4 : -4, 0, 0);
            walker.Tick(1 / 30.0, v);
            other.Tick(1 / 30.0, v);
        }
        for (int i = 0; i < 60; i++) Step(i); // warm: JIT, the dictionary and the spare lists grown
        Assert.True(walker.Position.Origin.X < 72 && other.Position.Origin.X < 72);
        ThreadAllocations.AssertNoneInEachStep(60, Step);
        Assert.True(Horizontal(walker, other) >= 2 * Radius - 0.002f);
        Assert.Equal(2, shadows.In(walker.Cell!.Id).Count);
    }
}
