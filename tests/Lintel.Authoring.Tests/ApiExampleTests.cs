using System.Numerics;
using Xunit;

namespace Lintel.Authoring.Tests;

public class ApiExampleTests
{
    /// <summary>The example of src/Lintel.Authoring/README.md, kept compiling.</summary>
    [Fact]
    public void The_readme_example_builds_a_cottage()
    {
        var s = new StructureBuilder("cottage", landblock: 0xA9B4, firstCellPart: 0x0100, environmentId: 0x0D000100,
            placement: Placement.At(new Vector3(96, 90, 40), yawDegrees: 30));
        var vestibule = s.AddRoom("vestibule", new Box3(new(-1.5f, 0, 0), new(1.5f, 3, 3)));
        var main = s.AddRoom("main", new Box3(new(-4, 3, 0), new(4, 9, 3.2f)));
        var stairs = s.AddStairs("stairs", new Box3(new(4, 5, -3), new(9, 7, 3.2f)), highEnd: Face.West, rise: 3);
        var cellar = s.AddRoom("cellar", new Box3(new(9, 3, -3), new(15, 9, 0)));
        s.Connect(vestibule, main, Opening.Door());
        s.Connect(main, stairs, Opening.Door());
        s.Connect(stairs, cellar, Opening.Door());
        s.AddExit(vestibule, Face.South, Opening.Door());
        s.AddExit(main, Face.West, Opening.Window(1.2f, 1.0f, sill: 1.0f));
        s.AsBuilding(new BuildingOptions(ShellId: 0x01000A00));
        BuiltStructure cottage = s.Build();

        Assert.Equal(0xA9B40100u, cottage.CellId("vestibule"));
        Assert.Equal(0xA9B40100u, cottage.QualifiedCellIds["cottage.vestibule"]);
        var info = new LandBlockInfoBuilder(0xA9B4).Add(cottage).Build();
        Assert.Equal(4u, info.NumCells);
        Assert.Single(info.Buildings);
        Assert.Equal(4, cottage.CellDatRecords.Count());
        Assert.Equal(2, cottage.PortalDatRecords.Count());
    }
}
