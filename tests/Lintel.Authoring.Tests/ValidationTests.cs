using Xunit;

namespace Lintel.Authoring.Tests;

public class ValidationTests
{
    private static StructureBuilder New() => new("v", Samples.Landblock);

    [Fact]
    public void Overlapping_rooms_are_rejected()
    {
        var s = New();
        s.AddRoom("a", Samples.Box(0, 0, 0, 4, 4, 3));
        Assert.Throws<ArgumentException>(() => s.AddRoom("b", Samples.Box(3, 0, 0, 7, 4, 3)));
        Assert.Throws<ArgumentException>(() => s.AddRoom("a", Samples.Box(10, 0, 0, 14, 4, 3)));
    }

    [Fact]
    public void Openings_must_fit_a_shared_face()
    {
        var s = New();
        var a = s.AddRoom("a", Samples.Box(0, 0, 0, 4, 4, 3));
        var b = s.AddRoom("b", Samples.Box(4, 0, 0, 8, 4, 3));
        var far = s.AddRoom("far", Samples.Box(20, 0, 0, 24, 4, 3));
        var above = s.AddRoom("above", Samples.Box(0, 0, 3, 4, 4, 6));
        Assert.Throws<ArgumentException>(() => s.Connect(a, far, Opening.Door()));
        Assert.Throws<ArgumentException>(() => s.Connect(a, b, Opening.Door(5, 2)));
        Assert.Throws<ArgumentException>(() => s.Connect(a, b, Opening.Door(1, 3.5f)));
        Assert.Throws<ArgumentException>(() => s.Connect(a, b, Opening.Hatch()));
        Assert.Throws<ArgumentException>(() => s.Connect(a, above, Opening.Door()));
        s.Connect(a, b, Opening.Door(1, 2, offset: -1));
        Assert.Throws<ArgumentException>(() => s.Connect(a, b, Opening.Door(1, 2, offset: -0.5f)));
        s.Connect(a, b, Opening.Door(1, 2, offset: 1));
        s.Connect(a, above, Opening.Hatch());
        Assert.Equal(3, s.Build().Cell("a").Portals.Length);
    }

    [Fact]
    public void Stairs_open_only_at_their_ends_and_must_be_walkable()
    {
        var s = New();
        Assert.Throws<ArgumentException>(() => s.AddStairs("steep", Samples.Box(0, 0, 0, 2, 2, 6), Face.East, 3));
        var stairs = s.AddStairs("stairs", Samples.Box(0, 0, 0, 6, 2, 6), Face.East, 3);
        var side = s.AddRoom("side", Samples.Box(0, 2, 0, 6, 6, 3));
        Assert.Throws<ArgumentException>(() => s.Connect(stairs, side, Opening.Door()));
        Assert.Throws<ArgumentException>(() => s.AddExit(stairs, Face.Down, Opening.Hatch()));
    }

    [Fact]
    public void Building_exits_must_be_in_the_outside_walls()
    {
        var s = New();
        var a = s.AddRoom("a", Samples.Box(0, 0, 0, 4, 4, 3));
        s.AddRoom("b", Samples.Box(4, 0, 0, 8, 6, 3));
        s.AddExit(a, Face.North, Opening.Door()); // y = 4, but the shell's north wall is at y = 6
        s.AsBuilding(new BuildingOptions(0x01000C00));
        Assert.Throws<ArgumentException>(() => s.Build());
        Assert.Throws<ArgumentException>(() => New().AsBuilding(new BuildingOptions(0x02000001)));
    }

    [Fact]
    public void Ids_must_fit_their_fields()
    {
        Assert.Throws<ArgumentException>(() => new StructureBuilder("x", 1, environmentId: 0x0E000001));
        Assert.Throws<ArgumentException>(() => new StructureBuilder("x", 1, firstCellPart: 0x0040));
        var s = new StructureBuilder("x", 1);
        s.AddRoom("a", Samples.Box(0, 0, 0, 4, 4, 3), new RoomSurfaces(0x08010000, 0x08000001, 0x08000002, 0x08000003));
        Assert.Throws<ArgumentException>(() => s.Build());
    }
}
