using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Issue 15: one bad cell or object never takes its landblock or the neighbours down. Two landblocks side by side
/// (west 0x4040, east 0x4140, flat ground at z = 0) written as real dats with defects planted in the east one: a
/// crypt of three rooms in a line whose middle room's frame is NaN and whose last room's record is absent, and
/// outdoor objects whose models are missing, of the wrong type, or have a broken physics BSP, beside a good pillar
/// standing 1 m from the seam.
/// </summary>
public sealed class DegradeTests : IDisposable
{
    private const ushort West = 0x4040, East = 0x4140;
    private const uint Pillar = 0x01000B10, BrokenBsp = 0x01000B11, MissingModel = 0x01000BFF, Environment = 0x0D000300;

    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-degrade-" + Guid.NewGuid().ToString("N"));
    private readonly DatWorldSource _source;
    private readonly CellGraph _graph;
    private readonly CellId _a, _b, _c;

    public DegradeTests()
    {
        var s = new StructureBuilder("crypt", East, environmentId: Environment, placement: Placement.At(new Vector3(100, 100, -20)));
        var a = s.AddRoom("a", new Box3(new(-2, 0, 0), new(2, 4, 3)));
        var b = s.AddRoom("b", new Box3(new(-2, 4, 0), new(2, 8, 3)));
        var c = s.AddRoom("c", new Box3(new(-2, 8, 0), new(2, 12, 3)));
        s.Connect(a, b, Opening.Door());
        s.Connect(b, c, Opening.Door());
        var crypt = s.Build();
        (_a, _b, _c) = (new CellId(crypt.CellId("a")), new CellId(crypt.CellId("b")), new CellId(crypt.CellId("c")));
        crypt.Cell("b").Position = new Frame(new Vector3(float.NaN, 104, -20), Quaternion.Identity);

        var pillar = Props.Box(Pillar, new Box3(new(-0.5f, -0.5f, 0), new(0.5f, 0.5f, 3)), 0x08000100);
        var broken = Props.Box(BrokenBsp, new Box3(new(-0.5f, -0.5f, 0), new(0.5f, 0.5f, 3)), 0x08000100);
        BreakLeaves(broken.PhysicsBsp!);
        var eastObjects = new[]
        {
            new Stab(Pillar, new Frame(new Vector3(1, 50, 0), Quaternion.Identity)),
            new Stab(MissingModel, new Frame(new Vector3(60, 60, 0), Quaternion.Identity)),
            new Stab(Environment, new Frame(new Vector3(70, 60, 0), Quaternion.Identity)),
            new Stab(BrokenBsp, new Frame(new Vector3(80, 60, 0), Quaternion.Identity)),
        };

        Directory.CreateDirectory(_dir);
        var region = TerrainAuthoring.CreateRegion();
        using (var cell = DatEditor.Create(Path.Combine(_dir, DatWorldSource.CellDatName), DatKind.Cell, 256))
        {
            cell.FixedDate = 1_700_000_000;
            cell.Put(TerrainAuthoring.LandBlock(West, region.LandDefs.LandHeightTable, (_, _) => 0));
            cell.Put(TerrainAuthoring.LandBlock(East, region.LandDefs.LandHeightTable, (_, _) => 0));
            cell.Put(new LandBlockInfoBuilder(West).Build());
            var info = new LandBlockInfoBuilder(East).Add(crypt);
            foreach (var o in eastObjects) info.AddObject(o.Id, o.Frame);
            cell.Put(info.Build());
            foreach (var r in crypt.CellDatRecords)
                if (r.Id != _c.Value) cell.Put(r); // room c is counted by the info but absent
            cell.Commit();
        }
        using (var portal = DatEditor.Create(Path.Combine(_dir, DatWorldSource.PortalDatName), DatKind.Portal, 1024))
        {
            portal.FixedDate = 1_700_000_000;
            portal.Put(region);
            portal.Put(crypt.Environment);
            portal.Put(pillar);
            portal.Put(broken);
            portal.Commit();
        }
        _source = DatWorldSource.Open(_dir);
        _graph = new CellGraph(_source);
    }

    public void Dispose()
    {
        _source.Dispose();
        Directory.Delete(_dir, recursive: true);
    }

    [Fact]
    public void TheNeighbourLoadsCleanAndStillCollidesWithTheGoodObjectOverTheSeam()
    {
        var west = _graph.GetLandblock(West)!;
        Assert.Empty(west.Faults);
        // The pillar stands 1 m east of the seam; its 1.66 m bounding sphere reaches into the west block's last column.
        var seam = west.GetLandCell(7, 2);
        var part = Assert.Single(seam.StaticParts);
        Assert.Equal(Pillar, part.GfxObjId);
        Assert.Equal(192 + 1, part.Frame.Origin.X, 3);
    }

    [Fact]
    public void TheDamagedLandblockLoadsAndListsExactlyWhatItLeftOut()
    {
        var east = _graph.GetLandblock(East)!;
        Assert.Collection(east.Faults.OrderBy(f => f.Kind).ThenBy(f => f.Message),
            f => (f.Kind, f.Cell, Has: f.Message.Contains("non-finite")).Equals((LandblockFaultKind.UnusableCell, _b, true)).AssertTrue(f),
            f => (f.Kind, f.Cell).Equals((LandblockFaultKind.MissingCell, _c)).AssertTrue(f),
            f => (f.Kind, Has: f.Message.Contains("object 1 (0x01000BFF)") && f.Message.Contains("not in")).Equals((LandblockFaultKind.DroppedObject, true)).AssertTrue(f),
            f => (f.Kind, Has: f.Message.Contains("object 2 (0x0D000300)") && f.Message.Contains("neither a GfxObj")).Equals((LandblockFaultKind.DroppedObject, true)).AssertTrue(f),
            f => (f.Kind, Has: f.Message.Contains("object 3 (0x01000B11)") && f.Message.Contains("polygon 999")).Equals((LandblockFaultKind.DroppedObject, true)).AssertTrue(f));
        // The good parts are all there: room a, the pillar (in its land cell and in Statics), the terrain.
        Assert.Equal(_a, Assert.Single(east.EnvCells).Id);
        Assert.Equal(Pillar, Assert.Single(east.Statics).ModelId);
        Assert.Equal(Pillar, Assert.Single(east.GetLandCell(0, 2).StaticParts).GfxObjId);
        Assert.Null(_graph.GetEnvCell(_c)); // no such cell
    }

    [Fact]
    public void UsingTheUnusableCellIsATypedErrorNamingIt()
    {
        var ex = Assert.Throws<WorldDataException>(() => _graph.GetEnvCell(_b));
        Assert.Contains(_b.ToString(), ex.Message);
        Assert.Contains("non-finite", ex.Message);
        Assert.Throws<WorldDataException>(() => _graph.GetVisible(_b));

        // Room a itself stays usable: a body walks about in it, away from the doorway to b.
        var body = new PhysicsBody(_graph, TerrainWorld.Person);
        body.Place(new Position(_a, new Vector3(100, 100.8f, -20)));
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, new Vector3(2.5f, 0, 0));
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, new Vector3(-2.5f, 0, 0));
        Assert.Equal(_a, body.Cell!.Id);
        // Walking into the doorway of b uses the portal to it: the tick fails with the error naming both cells.
        body.Place(new Position(_a, new Vector3(100, 100.8f, -20)));
        var walk = Assert.Throws<WorldDataException>(() =>
        {
            for (int i = 0; i < 90; i++) body.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        });
        Assert.Contains(_b.ToString(), walk.Message);
        Assert.Contains(_a.ToString(), walk.Message);
    }

    /// <summary>Points every leaf of a physics BSP at polygon 999, which the GfxObj does not have.</summary>
    private static void BreakLeaves(BspNode node)
    {
        if (node.IsLeaf)
        {
            if (node.PolygonIds.Length > 0) node.PolygonIds[0] = 999;
            return;
        }
        if (node.PositiveChild is { } p) BreakLeaves(p);
        if (node.NegativeChild is { } n) BreakLeaves(n);
    }
}

internal static class FaultAssertions
{
    /// <summary>Fails with the fault when a match expected of it does not hold.</summary>
    public static void AssertTrue(this bool matches, LandblockFault fault) => Assert.True(matches, $"unexpected fault {fault.Kind} {fault.Cell}: {fault.Message}");
}

/// <summary>Issue 15: a building whose shell is missing, and an EnvCell whose Environment is missing, leave only themselves out.</summary>
public sealed class DegradedBuildingTests : IDisposable
{
    private const ushort Block = 0x4242;
    private readonly Lintel.Samples.TempWorld _world;
    private readonly CellId _a, _c;

    public DegradedBuildingTests()
    {
        var line = Lintel.Samples.AuthoredWorlds.RoomLine(Block);
        line.Building!.ModelId = 0x01000AFF; // no such shell in the portal dat
        line.Cell("c").EnvironmentId = 0x0999; // no such Environment
        _world = new Lintel.Samples.TempWorld(Block, (_, _) => 0, [], [], audit: false, line); // damaged on purpose
        _a = new CellId(line.CellId("a"));
        _c = new CellId(line.CellId("c"));
    }

    public void Dispose() => _world.Dispose();

    [Fact]
    public void TheBuildingAndTheCellAreLeftOutAndTheRestLoads()
    {
        var block = _world.Graph.GetLandblock(Block)!;
        Assert.Empty(block.Buildings);
        Assert.Equal(2, block.EnvCells.Count); // a and b
        Assert.Collection(block.Faults.OrderBy(f => f.Kind),
            f =>
            {
                Assert.Equal(LandblockFaultKind.UnusableCell, f.Kind);
                Assert.Equal(_c, f.Cell);
                Assert.Contains("Environment 0x0D000999 is not in", f.Message);
            },
            f =>
            {
                Assert.Equal(LandblockFaultKind.DroppedBuilding, f.Kind);
                Assert.Contains("0x01000AFF", f.Message);
            });
        Assert.Equal(LandblockFaultKind.UnusableCell, block.FaultOf(_c)!.Kind);
        Assert.Null(block.FaultOf(_a));
        Assert.True(_world.Graph.TryGetEnvCell(_a, out _));
        Assert.False(_world.Graph.TryGetEnvCell(_c, out _)); // never throws
        Assert.Throws<WorldDataException>(() => _world.Graph.GetEnvCell(_c));
    }
}
