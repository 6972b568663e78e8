using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>The cells a body is shadowed into, held in the body: past the inline eight too.</summary>
public class ShadowCellSetTests
{
    private static CellId Cell(int i) => new(0xA9B40100u + (uint)i);

    [Theory]
    [InlineData(3)]
    [InlineData(ShadowCellSet.InlineCount)]
    [InlineData(ShadowCellSet.InlineCount + 5)]
    public void CellsKeepTheirOrderAndAreEachHeldOnce(int cells)
    {
        var set = default(ShadowCellSet);
        for (int round = 0; round < 2; round++) // the second round re-adds every cell: no duplicates
            for (int i = 0; i < cells; i++) set.AddUnique(Cell(i));
        Assert.Equal(cells, set.Count);
        Assert.Equal(Enumerable.Range(0, cells).Select(Cell), set.ToArray());
        for (int i = 0; i < cells; i++) Assert.True(set.Contains(Cell(i)));
        Assert.False(set.Contains(Cell(cells)));

        var copy = default(ShadowCellSet);
        copy.AddUnique(Cell(99));
        copy.CopyFrom(set);
        Assert.Equal(set.ToArray(), copy.ToArray());
        Assert.False(copy.Contains(Cell(99)));

        set.Clear();
        Assert.Equal(0, set.Count);
        Assert.False(set.Contains(Cell(0)));
        Assert.False(set.Contains(Cell(cells - 1)));
    }

    [Fact]
    public void RefillingASetThatOverflowedOnceAllocatesNothing()
    {
        var set = default(ShadowCellSet);
        for (int i = 0; i < 20; i++) set.AddUnique(Cell(i));
        ThreadAllocations.AssertNone(() =>
        {
            for (int round = 0; round < 100; round++)
            {
                set.Clear();
                for (int i = 0; i < 20; i++) set.AddUnique(Cell(i));
            }
        });
        Assert.Equal(20, set.Count);
    }
}
