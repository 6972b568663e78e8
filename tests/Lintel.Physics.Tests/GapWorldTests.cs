using System.Numerics;
using Lintel.Dat.Container;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Real data has gaps: EnvCell ids need not run 0x0100 … 0x0100 + NumCells − 1, and a portal may name a cell the
/// dat lacks. Such a world loads; the missing cell is an error only when its portal is used.
/// </summary>
public sealed class GapWorldTests : IDisposable
{
    private const ushort Block = 0xA9B4;
    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-gap-" + Guid.NewGuid().ToString("N"));

    public void Dispose()
    {
        try
        {
            Directory.Delete(_dir, true);
        }
        catch (IOException)
        {
        }
    }

    private DatWorldSource World(Action<List<Lintel.Dat.Records.EnvCell>, DatEditor> edit) => DatWorldSource.Open(AuthoredWorlds.WriteEditedDungeon(_dir, Block, edit));

    private static CellId Id(ushort part) => new(((uint)Block << 16) | part);

    [Fact]
    public void AWorldWithAGapInItsEnvCellIdsLoadsEveryCellItHas()
    {
        using var source = World(AuthoredWorlds.ShiftDungeonUp);
        var graph = new CellGraph(source);
        var block = graph.GetLandblock(Block)!;
        Assert.Equal([0x0100, 0x0101, 0x0102, 0x0104, 0x0105, 0x0106], block.EnvCells.Select(c => (int)c.Id.CellPart).Order());
        Assert.Null(graph.GetEnvCell(Id(0x0103)));
        var r1 = graph.GetEnvCell(Id(0x0104))!;
        Assert.Equal(Id(0x0105), r1.Portals.Single().OtherCell);
    }

    [Fact]
    public void AWalkThroughTheRenumberedDungeonCrossesItsCellsByTheirRealIds()
    {
        using var source = World(AuthoredWorlds.ShiftDungeonUp);
        var graph = new CellGraph(source);
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        var visited = new List<CellId>();
        body.CellChanged += (_, e) => visited.Add(e.NewCell);
        body.Place(new Position(Id(0x0104), new Vector3(1100, 43, 0)));
        for (int i = 0; i < 200; i++) body.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        Assert.Equal([Id(0x0104), Id(0x0105), Id(0x0106)], visited); // placed, then two crossings
        Assert.Equal(Id(0x0106), body.Cell!.Id);
    }

    [Fact]
    public void APortalToAMissingCellIsAWorldDataExceptionNamingBothCellsOnlyWhenItIsUsed()
    {
        // The corridor 0x0104 is gone; r1 (0x0103) still has a portal to it.
        using var source = World(AuthoredWorlds.DeleteCorridor);
        var graph = new CellGraph(source);
        Assert.Equal(5, graph.GetLandblock(Block)!.EnvCells.Count);
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        body.Place(new Position(Id(0x0103), new Vector3(1100, 42, 0)));
        for (int i = 0; i < 20; i++) body.Tick(1 / 30.0, new Vector3(1, 0, 0)); // in the room, away from the portal
        Assert.Equal(Id(0x0103), body.Cell!.Id);
        var ex = Assert.Throws<WorldDataException>(() =>
        {
            for (int i = 0; i < 200; i++) body.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        });
        Assert.Contains("0xA9B40103", ex.Message);
        Assert.Contains("0xA9B40104", ex.Message);
    }
}
