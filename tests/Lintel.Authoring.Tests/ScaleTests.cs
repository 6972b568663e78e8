using Xunit;

namespace Lintel.Authoring.Tests;

public class ScaleTests
{
    [LongFact]
    public void A_500_cell_straight_corridor_sees_end_to_end()
    {
        var s = Samples.Corridor(500);
        Assert.Equal(500, s.Cells.Count);
        Assert.True(s.Environment.CellStructs.Count <= 4);
        Assert.All(s.Cells, c => Assert.Equal(499, c.VisibleCells.Length));
    }

    [Fact]
    public void Room_grid_stab_lists_hold_what_rays_see_and_not_everything()
    {
        var s = Samples.Grid(8);
        var world = new RayWorld(s);
        var rng = new Random(5);
        foreach (var cell in s.Cells)
        {
            var stab = cell.VisibleCells.ToHashSet();
            for (int i = 0; i < 1000; i++)
                foreach (var c in world.March((ushort)cell.Id, world.RandomPoint(cell, rng), RayWorld.RandomDirection(rng)).Cells)
                    Assert.Contains(c, stab);
        }
        Assert.True(s.Cells.Average(c => c.VisibleCells.Length) < 63);
        Assert.All(s.Cells, c => Assert.False(c.SeenOutside));
    }
}
