using System.Numerics;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class RecordTests
{
    private static void RoundTrip<T>(T record)
        where T : IDatRecord<T>
    {
        var bytes = DatRecord.ToBytes(record);
        var again = DatRecord.ToBytes(DatRecord.Parse<T>(bytes, record.Id));
        Assert.Equal(bytes, again);
    }

    private static IEnumerable<BuiltStructure> Structures() =>
        Samples.All().Append(Samples.Grid(3)).Append(Samples.Corridor(12)).Append(Samples.Cottage(PortalWinding.TowardNeighbour));

    [Fact]
    public void Every_built_record_round_trips_byte_exact()
    {
        foreach (var s in Structures())
        {
            foreach (var c in s.Cells) RoundTrip(c);
            RoundTrip(s.Environment);
            if (s.Shell is { } shell) RoundTrip(shell);
        }
        var info = new LandBlockInfoBuilder(Samples.Landblock).Add(Samples.Row()).Build();
        RoundTrip(info);
        var cottage = new LandBlockInfoBuilder(Samples.Landblock).Add(Samples.Cottage(firstCellPart: 0x0100)).AddObject(0x02000001, Placement.At(new Vector3(10, 10, 0))).Build();
        RoundTrip(cottage);
        RoundTrip(TerrainAuthoring.CreateRegion());
        var table = LandHeightTables.RetailLike();
        RoundTrip(TerrainAuthoring.LandBlock(0x1234, table, (x, y) => 50 + 20 * MathF.Sin(x / 50) * MathF.Cos(y / 70), (x, y) => TerrainWord.Make(0, (int)(x + y) % 32, 0)));
        RoundTrip(TerrainAuthoring.FlatLandBlock(0x0101));
    }

    [Fact]
    public void Records_parse_back_to_the_same_structure()
    {
        var s = Samples.Cottage();
        var env = DatRecord.Parse<EnvironmentRecord>(DatRecord.ToBytes(s.Environment), s.Environment.Id);
        Assert.Equal(s.Environment.CellStructs.Count, env.CellStructs.Count);
        var cell = DatRecord.Parse<EnvCell>(DatRecord.ToBytes(s.Cells[1]), s.Cells[1].Id);
        Assert.Equal(s.Cells[1].VisibleCells, cell.VisibleCells);
        Assert.Equal(0x0103, cell.EnvironmentId);
        Assert.True(cell.SeenOutside);
    }

    [Fact]
    public void Same_description_gives_the_same_bytes()
    {
        byte[][] Bytes(BuiltStructure s) => [.. s.CellDatRecords.Concat(s.PortalDatRecords).Select(DatRecord.ToBytes)];
        Assert.Equal(Bytes(Samples.Cottage()), Bytes(Samples.Cottage()));
        Assert.Equal(Bytes(Samples.StackedWithStairs()), Bytes(Samples.StackedWithStairs()));
        Assert.Equal(Bytes(Samples.Grid(4)), Bytes(Samples.Grid(4)));
    }

    [Fact]
    public void Cells_are_numbered_from_the_first_cell_part_in_the_order_rooms_are_added()
    {
        var s = Samples.LTurn();
        Assert.Equal(Enumerable.Range(0x0110, 5).Select(i => 0xA9B40000u | (uint)i), s.Cells.Select(c => c.Id));
        Assert.Equal(0xA9B40112u, s.CellId("r2"));
        Assert.Equal(0xA9B40112u, s.QualifiedCellIds["lturn.r2"]);
        Assert.All(s.Cells, c => Assert.Equal(0x0101, c.EnvironmentId));
        Assert.Equal(0x0D000101u, s.Environment.Id);
        Assert.Equal(s.Cells.Select(c => (IDatRecord)c), s.CellDatRecords);
        Assert.Single(s.PortalDatRecords);
    }
}
