using System.Numerics;
using Xunit;

namespace Lintel.Authoring.Tests;

public class VisibilityTests
{
    public static TheoryData<string> StructureNames => ["row", "lturn", "stack", "cottage"];

    private static BuiltStructure ByName(string name) => name switch
    {
        "row" => Samples.Row(),
        "lturn" => Samples.LTurn(),
        "stack" => Samples.StackedWithStairs(),
        _ => Samples.Cottage(),
    };

    [Theory]
    [MemberData(nameof(StructureNames))]
    public void Stab_lists_contain_every_cell_a_ray_reaches(string name)
    {
        var s = ByName(name);
        var world = new RayWorld(s);
        var rng = new Random(1234);
        int exitsSeen = 0, cellsSeen = 0;
        foreach (var cell in s.Cells)
        {
            var stab = cell.VisibleCells.ToHashSet();
            for (int i = 0; i < 10_000; i++)
            {
                var (cells, outside) = world.March((ushort)cell.Id, world.RandomPoint(cell, rng), RayWorld.RandomDirection(rng));
                foreach (var c in cells)
                    Assert.True(stab.Contains(c), $"{name}: a ray from 0x{cell.Id:X8} reached 0x{c:X4}, missing from its stab list [{string.Join(", ", stab.Select(x => x.ToString("X4")))}]");
                if (outside)
                {
                    Assert.True(cell.SeenOutside, $"{name}: a ray from 0x{cell.Id:X8} left through an exit but seen_outside is false");
                    exitsSeen++;
                }
                cellsSeen += cells.Count;
            }
        }
        Assert.True(cellsSeen > 0 && exitsSeen > 0);
    }

    [Fact]
    public void Stab_lists_exclude_self_and_are_sorted()
    {
        foreach (var s in Samples.All())
            foreach (var cell in s.Cells)
            {
                Assert.DoesNotContain((ushort)cell.Id, cell.VisibleCells);
                Assert.Equal(cell.VisibleCells.Order(), cell.VisibleCells);
            }
    }

    [Fact]
    public void Row_rooms_see_each_other_through_aligned_doors()
    {
        var s = Samples.Row();
        var r0 = s.Cell("r0");
        Assert.Equal(new ushort[] { 0x0101, 0x0102, 0x0103 }, r0.VisibleCells);
        Assert.All(s.Cells, c => Assert.True(c.SeenOutside));
    }

    [Fact]
    public void L_turn_hides_the_rooms_round_the_corner()
    {
        var s = Samples.LTurn();
        var r0 = s.Cell("r0");
        Assert.Contains((ushort)s.CellId("r1"), r0.VisibleCells);
        Assert.Contains((ushort)s.CellId("r2"), r0.VisibleCells);
        Assert.DoesNotContain((ushort)s.CellId("r3"), r0.VisibleCells);
        Assert.DoesNotContain((ushort)s.CellId("r4"), r0.VisibleCells);
        Assert.True(s.Cell("r0").SeenOutside);
        Assert.True(s.Cell("r1").SeenOutside);
        Assert.False(s.Cell("r3").SeenOutside);
        Assert.False(s.Cell("r4").SeenOutside);
    }

    [Fact]
    public void Building_portal_stab_lists_contain_every_cell_a_ray_through_the_opening_reaches()
    {
        var s = Samples.Cottage();
        var world = new RayWorld(s);
        var rng = new Random(99);
        foreach (var bp in s.Building!.Portals)
        {
            var cell = s.Cells.Single(c => (ushort)c.Id == bp.OtherCellId);
            var poly = Evaluators.PortalPolygon(s, cell, bp.OtherPortalId);
            var inward = Evaluators.Normal(poly); // exits face into their cell (LikeWall)
            int inside = 0;
            for (int i = 0; i < 10_000; i++)
            {
                float a = rng.NextSingle(), b = rng.NextSingle();
                var origin = poly[0] + (poly[1] - poly[0]) * a + (poly[3] - poly[0]) * b;
                var dir = RayWorld.RandomDirection(rng);
                if (Vector3.Dot(dir, inward) < 0) dir = -dir;
                var (cells, _) = world.March((ushort)cell.Id, origin + dir * 1e-4f, dir);
                Assert.Contains((ushort)cell.Id, bp.StabList);
                foreach (var c in cells) Assert.Contains(c, bp.StabList);
                inside += cells.Count;
            }
            Assert.True(inside > 0);
        }
    }

    [Fact]
    public void Building_portal_stab_lists_hold_what_the_doors_show()
    {
        var s = Samples.Cottage();
        var b = s.Building!;
        Assert.Equal(2, b.Portals.Count);
        var door = b.Portals[0];
        Assert.Equal((ushort)s.CellId("vestibule"), door.OtherCellId);
        Assert.Equal(0xFFFF, s.Cell("vestibule").Portals[door.OtherPortalId].OtherCellId);
        Assert.Contains((ushort)s.CellId("vestibule"), door.StabList);
        Assert.Contains((ushort)s.CellId("main"), door.StabList);
        Assert.DoesNotContain((ushort)s.CellId("cellar"), door.StabList);
        var window = b.Portals[1];
        Assert.Equal((ushort)s.CellId("main"), window.OtherCellId);
        Assert.Contains((ushort)s.CellId("main"), window.StabList);
    }
}
