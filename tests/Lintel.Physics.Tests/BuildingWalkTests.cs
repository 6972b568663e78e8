using System.Numerics;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Physics.Tests;

/// <summary>The room-line building on flat ground: three rooms along +Y behind a street door at y = 99.</summary>
public sealed class BuildingWorld : IDisposable
{
    public const ushort Block = 0xA9B4;

    private readonly TempWorld _world;

    public BuildingWorld()
    {
        var line = AuthoredWorlds.RoomLine(Block);
        _world = new TempWorld(Block, (x, y) => 0, line);
        A = new CellId(line.CellId("a"));
        B = new CellId(line.CellId("b"));
        C = new CellId(line.CellId("c"));
        Shape = BodyShape.FromSetup(Source.Portal.ReadRecord<Setup>(0x02000001));
    }

    public DatWorldSource Source => _world.Source;
    public CellGraph Graph => _world.Graph;
    public CellId A { get; }
    public CellId B { get; }
    public CellId C { get; }
    public BodyShape Shape { get; }
    public CellId Street => LandDefs.GetOutsideCellId(new CellId(0xA9B4FFFF), new Vector3(99, 97, 0)); // the land cell in front of the door (y 96..120)

    public void Dispose() => _world.Dispose();
}

public class BuildingWalkTests : IClassFixture<BuildingWorld>
{
    private readonly BuildingWorld _w;

    public BuildingWalkTests(BuildingWorld w) => _w = w;

    private (PhysicsBody Body, List<(CellId From, CellId To)> Changes) Spawn(CellId cell, Vector3 at)
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        body.Place(new Position(cell, at));
        var changes = new List<(CellId, CellId)>();
        body.CellChanged += (_, e) => changes.Add((e.OldCell, e.NewCell));
        return (body, changes);
    }

    private static void Walk(PhysicsBody body, Vector3 velocity, int ticks)
    {
        for (int i = 0; i < ticks; i++) body.Tick(1 / 30.0, velocity);
    }

    [Fact]
    public void PlacementInsideARoomPicksThatRoom()
    {
        var (body, _) = Spawn(_w.A, new Vector3(99, 101, 0));
        Assert.Equal(_w.A, body.Cell!.Id);
        Assert.True(body.OnWalkable);
        Assert.InRange(body.Position.Origin.Z, -0.01f, 0.01f);
    }

    [Fact]
    public void WalkingInThroughTheDoorEntersEachRoomOnce()
    {
        var (body, changes) = Spawn(_w.Street, new Vector3(99, 97, 0));
        Walk(body, new Vector3(0, 3, 0), 130); // 13 m north: street → a → b → c
        Assert.Equal([(_w.Street, _w.A), (_w.A, _w.B), (_w.B, _w.C)], changes);
        Assert.Equal(_w.C, body.Cell!.Id);
        Assert.True(body.OnWalkable);
    }

    [Fact]
    public void WalkingOutOfTheDoorYieldsTheRightOutdoorCell()
    {
        var (body, changes) = Spawn(_w.A, new Vector3(99, 101, 0));
        Walk(body, new Vector3(0, -3, 0), 30); // 3 m south, out of the door at y = 99
        Assert.Equal(_w.Street, body.Cell!.Id);
        Assert.Equal([(_w.A, _w.Street)], changes);
    }

    [Fact]
    public void AWallStopsTheBody()
    {
        var (body, changes) = Spawn(_w.A, new Vector3(99, 101, 0));
        Walk(body, new Vector3(3, 0, 0), 60); // east wall at x = 101
        Assert.Equal(_w.A, body.Cell!.Id);
        Assert.Empty(changes);
        Assert.InRange(body.Position.Origin.X, 100.3f, 100.6f); // foot sphere radius 0.48 from the wall
    }

    [Fact]
    public void StandingStillOnTheThresholdNeverChangesCell()
    {
        var (body, changes) = Spawn(_w.A, new Vector3(99, 99.1f, 0));
        Walk(body, Vector3.Zero, 300);
        Assert.Empty(changes);
    }
}

public class TransitionAllocationTests : IClassFixture<BuildingWorld>
{
    private readonly BuildingWorld _w;

    public TransitionAllocationTests(BuildingWorld w) => _w = w;

    [Fact]
    public void TransitionsAllocateNothingOnceWarm()
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        body.Place(new Position(_w.Street, new Vector3(99, 97, 0)));
        void Walk(int ticks, Vector3 v)
        {
            for (int i = 0; i < ticks; i++) body.Tick(1 / 30.0, v);
        }
        Walk(130, new Vector3(0, 3, 0));  // in through the door to room c (warms every path)
        Walk(130, new Vector3(0, -3, 0)); // and back out
        Walk(60, new Vector3(3, 0, 0));   // into a wall
        Walk(60, new Vector3(-3, 0, 0));  // and back
        long transitions = body.TransitionCount;
        // In to room c, back out, into a wall and back: each tick measured, the round walked again for the ticks a GC hit.
        int rounds = ThreadAllocations.AssertNoneInEachStep(380, k => body.Tick(1 / 30.0, k < 130 ? new Vector3(0, 3, 0) : k < 260 ? new Vector3(0, -3, 0) : k < 320 ? new Vector3(3, 0, 0) : new Vector3(-3, 0, 0)));
        Assert.True(body.TransitionCount - transitions > 250 * rounds);
    }
}

public class RoutePlannerTests : IClassFixture<BuildingWorld>
{
    private readonly BuildingWorld _w;

    public RoutePlannerTests(BuildingWorld w) => _w = w;

    private static void Follow(PhysicsBody body, List<Vector3> route)
    {
        int next = 0;
        for (int tick = 0; tick < 2000 && next < route.Count; tick++)
        {
            var d = route[next] - body.Position.Origin;
            d.Z = 0;
            if (d.Length() < 0.25f)
            {
                next++;
                continue;
            }
            body.Tick(1 / 30.0, Vector3.Normalize(d) * MathF.Min(3, d.Length() * 30));
        }
        Assert.Equal(route.Count, next);
    }

    [Fact]
    public void ARouteLeadsFromTheStreetThroughEveryDoorAndBack()
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape);
        body.Place(new Position(_w.Street, new Vector3(97.5f, 97, 0))); // off to one side of the door, same land cell
        var changes = new List<CellId>();
        body.CellChanged += (_, e) => changes.Add(e.NewCell);
        Follow(body, Lintel.Scenarios.RoutePlanner.Route(_w.Graph, body.Position, _w.C, new Vector3(99, 109, 0)));
        Assert.Equal(_w.C, body.Cell!.Id);
        Assert.Equal([_w.A, _w.B, _w.C], changes);
        Follow(body, Lintel.Scenarios.RoutePlanner.Route(_w.Graph, body.Position, _w.Street, new Vector3(99, 97, 0)));
        Assert.Equal(_w.Street, body.Cell!.Id);
        Assert.Equal([_w.A, _w.B, _w.C, _w.B, _w.A, _w.Street], changes);
    }
}
