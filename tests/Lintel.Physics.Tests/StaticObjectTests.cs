using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Static objects in an EnvCell collide through their parts' physics BSPs (retail find_obj_collisions): a GfxObj
/// at the object's frame, a Setup's parts at their resting placement and default scale.
/// </summary>
public sealed class StaticObjectTests : IDisposable
{
    private const ushort Block = 0x3030;
    private const uint Pillar = 0x01000B10, Pair = 0x02000B20;
    private static readonly Vector3 Origin = new(99, 99, 0);
    private readonly TempWorld _world;
    private readonly CellId _hall;

    public StaticObjectTests()
    {
        var s = new StructureBuilder("hall", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        var hall = s.AddRoom("hall", new Box3(new(-5, 0, 0), new(5, 10, 3)));
        s.AddStatic(hall, Pillar, new Vector3(0, 5, 0));
        s.AddStatic(hall, Pair, new Vector3(-3, 2, 0));
        var built = s.Build();
        _hall = new CellId(built.CellId("hall"));
        var pillar = Props.Box(Pillar, new Box3(new(-0.3f, -0.3f, 0), new(0.3f, 0.3f, 2.5f)), 0x08000100);
        // Two pillars: part 0 at the object's origin, part 1 two metres east and twice the size (resting placement 0x65).
        var pair = new Setup
        {
            Id = Pair,
            Parts = [Pillar, Pillar],
            Flags = SetupFlags.HasDefaultScale,
            DefaultScales = [Vector3.One, new Vector3(2, 2, 2)],
            PlacementFrames =
            [
                new PlacementFrame { Placement = 0x65, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, new Frame(new Vector3(2, 0, 0), Quaternion.Identity)] } },
                new PlacementFrame { Placement = 0, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, Frame.Identity] } },
            ],
        };
        _world = new TempWorld(Block, (x, y) => 0, [pillar, pair], built);
    }

    public void Dispose() => _world.Dispose();

    private PhysicsBody Walk(Vector3 structureStart, Vector3 velocity, int ticks)
    {
        var body = new PhysicsBody(_world.Graph, TerrainWorld.Person);
        body.Place(new Position(_hall, Origin + structureStart));
        for (int i = 0; i < ticks; i++) body.Tick(1 / 30.0, velocity);
        return body;
    }

    [Fact]
    public void TheCellCarriesItsStaticsColliderParts()
    {
        var cell = _world.Graph.GetEnvCell(_hall)!;
        Assert.Equal(2, cell.Statics.Count);
        Assert.Equal(3, cell.StaticParts.Count);
        var big = cell.StaticParts.Single(p => p.Scale == 2);
        Assert.Equal(Origin + new Vector3(-1, 2, 0), big.Frame.Origin);
    }

    [Fact]
    public void AGfxObjStaticStopsTheBodyAtItsFace()
    {
        var body = Walk(new Vector3(0, 8, 0), new Vector3(0, -2.5f, 0), 60);
        float y = body.Position.Origin.Y - Origin.Y;
        Assert.InRange(y, 5.3f + 0.48f - 0.001f, 5.3f + 0.48f + 0.09f); // the pillar's north face at y 5.3, within one sub-step
        Assert.Equal(_hall, body.Cell!.Id);
        Assert.True(body.OnWalkable);
    }

    [Fact]
    public void ASetupStaticCollidesWithEachPartAtItsPlacementAndScale()
    {
        // Part 1 stands at x = −1 (placement) with half-width 0.6 (scale 2): its east face is at x = −0.4.
        var body = Walk(new Vector3(1.5f, 2, 0), new Vector3(-2.5f, 0, 0), 60);
        float x = body.Position.Origin.X - Origin.X;
        Assert.InRange(x, -0.4f + 0.48f - 0.001f, -0.4f + 0.48f + 0.09f);
    }

    [Fact]
    public void PlacementOnAStaticIsPushedOffIt()
    {
        var body = new PhysicsBody(_world.Graph, TerrainWorld.Person);
        body.Place(new Position(_hall, Origin + new Vector3(0, 5.6f, 0))); // overlapping the pillar's north face by 0.18 m
        Assert.Equal(_hall, body.Cell!.Id);
        var d = body.Position.Origin - (Origin + new Vector3(0, 5, 0));
        Assert.True(MathF.Abs(d.Y) >= 0.3f + 0.48f - 0.002f || MathF.Abs(d.X) >= 0.3f + 0.48f - 0.002f, $"placed inside the pillar at {d}");
    }

    [Fact]
    public void AStaticReachingThroughAnOpeningCollidesFromTheNextRoomToo()
    {
        // Room a x −5..0, room b x 0..5, one wide opening; a's pillar spans x −0.5..0.1, 0.1 m into b.
        var s = new StructureBuilder("pair", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        var a = s.AddRoom("a", new Box3(new(-5, 0, 0), new(0, 10, 3)));
        var b = s.AddRoom("b", new Box3(new(0, 0, 0), new(5, 10, 3)));
        s.Connect(a, b, Opening.Full());
        s.AddStatic(a, Pillar, new Vector3(-0.2f, 5, 0));
        var built = s.Build();
        var pillar = Props.Box(Pillar, new Box3(new(-0.3f, -0.3f, 0), new(0.3f, 0.3f, 2.5f)), 0x08000100);
        using var world = new TempWorld(Block, (x, y) => 0, [pillar], built);
        var roomB = new CellId(built.CellId("b"));
        Assert.Single(world.Graph.GetEnvCell(roomB)!.StaticParts);
        var body = new PhysicsBody(world.Graph, TerrainWorld.Person);
        body.Place(new Position(roomB, Origin + new Vector3(2, 5, 0)));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, new Vector3(-2.5f, 0, 0));
        // Stopped by the 0.1 m that reaches into b, before the body's sphere even touches room a.
        Assert.InRange(body.Position.Origin.X - Origin.X, 0.1f + 0.48f - 0.001f, 0.1f + 0.48f + 0.09f);
        Assert.Equal(roomB, body.Cell!.Id);
    }

    [Fact]
    public void AStaticWithANonFiniteFrameIsLeftOutAndReported()
    {
        var s = new StructureBuilder("hall", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        var room = s.AddRoom("hall", new Box3(new(-5, 0, 0), new(5, 10, 3)));
        s.AddStatic(room, Pillar, new Vector3(0, 5, 0));
        var built = s.Build();
        built.Cells[0].StaticObjects[0].Frame = new Frame(new Vector3(float.NaN, 0, 0), Quaternion.Identity);
        var pillar = Props.Box(Pillar, new Box3(new(-0.3f, -0.3f, 0), new(0.3f, 0.3f, 2.5f)), 0x08000100);
        using var world = new TempWorld(Block, (x, y) => 0, [pillar], [], audit: false, built); // damaged on purpose
        var id = new CellId(built.CellId("hall"));
        // Only the object is unusable: the cell loads without it, and the landblock says why.
        var hall = world.Graph.GetEnvCell(id)!;
        Assert.Empty(hall.StaticParts);
        Assert.Empty(hall.Statics);
        var fault = Assert.Single(world.Graph.GetLandblock(Block)!.Faults);
        Assert.Equal(LandblockFaultKind.DroppedObject, fault.Kind);
        Assert.Equal(id, fault.Cell);
        Assert.Contains("non-finite", fault.Message);
        Assert.Contains(id.ToString(), fault.Message);
    }

    [Fact]
    public void AStaticNamingAMissingModelIsLeftOutAndReported()
    {
        var s = new StructureBuilder("hall", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        s.AddStatic(s.AddRoom("hall", new Box3(new(-5, 0, 0), new(5, 10, 3))), 0x01000BFF, new Vector3(0, 5, 0));
        var built = s.Build();
        using var world = new TempWorld(Block, (x, y) => 0, [], [], audit: false, built); // damaged on purpose
        var id = new CellId(built.CellId("hall"));
        Assert.Empty(world.Graph.GetEnvCell(id)!.StaticParts);
        var fault = Assert.Single(world.Graph.GetLandblock(Block)!.Faults);
        Assert.Equal(LandblockFaultKind.DroppedObject, fault.Kind);
        Assert.Contains("0x01000BFF", fault.Message);
        Assert.Contains(id.ToString(), fault.Message);
    }
}

/// <summary>A building whose model is a Setup: its shell is part 0 at the Setup's resting placement.</summary>
public sealed class SetupBuildingTests
{
    [Fact]
    public void TheShellCollidesWherePartZeroStands()
    {
        const ushort block = 0x3131;
        var built = Lintel.Samples.AuthoredWorlds.RoomLine(block); // shell 0x01000A00 at (99, 99, 0); street door in room a's south wall
        var setup = new Setup
        {
            Id = 0x02000C00,
            Parts = [0x01000A00],
            PlacementFrames = [new PlacementFrame { Placement = 0x65, AnimationFrame = new AnimationFrame { Frames = [new Frame(new Vector3(0, 1, 0), Quaternion.Identity)] } }],
        };
        // The same shell, now placed through the Setup: the building frame 1 m south, part 0 1 m north of it.
        built.Building!.ModelId = setup.Id;
        built.Building.Frame = new Frame(built.Building.Frame.Origin - new Vector3(0, 1, 0), built.Building.Frame.Orientation);
        using var world = new TempWorld(block, (x, y) => 0, [setup], built);
        var land = world.Graph.GetLandCell(Lintel.World.LandDefs.GetOutsideCellId(CellId.FromParts(0x31, 0x31, 0xFFFF), new Vector3(99, 99, 0)))!;
        Assert.Equal(new Vector3(99, 99, 0), land.Building!.ShellFrame.Origin);

        // Walking north along x = 100.6 (beside the door) into the shell's south wall stops in front of it, as with the GfxObj.
        var body = new PhysicsBody(world.Graph, TerrainWorld.Person);
        body.Place(new Position(land.Id, new Vector3(100.6f, 96, 0)));
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        Assert.True(body.Position.Origin.Y < 99 - 0.48f + 0.01f, $"walked into the shell to y {body.Position.Origin.Y}");
        Assert.True(body.Position.Origin.Y > 97.5f, $"stopped early at y {body.Position.Origin.Y}");
    }
}
