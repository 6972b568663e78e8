using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>The shadow registry keeps each cell's bodies in the order they entered, however long the list, and moving allocates nothing.</summary>
public class ObjectShadowsTests
{
    private static readonly CellId A = CellId.LandCell(0x40, 0x40, 1, 1), B = CellId.LandCell(0x40, 0x40, 1, 2);

    private static PhysicsBody[] Bodies(ObjectShadows shadows, int n)
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        return [.. Enumerable.Range(0, n).Select(_ => new PhysicsBody(graph, TerrainWorld.Person, shadows))];
    }

    [Fact]
    public void ACellsListKeepsEntryOrderAcrossRemovalsFromAnywhere()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 11);
        var expected = new List<PhysicsBody>();
        foreach (var body in b)
        {
            shadows.Add(A, body);
            expected.Add(body);
        }
        Assert.Equal(expected, shadows.In(A));
        foreach (int k in new[] { 0, 4, 8, 3, 10 }) // the first, across chunk ends, the last
        {
            shadows.Remove(A, b[k]);
            expected.Remove(b[k]);
            Assert.Equal(expected, shadows.In(A));
            var list = shadows.In(A);
            Assert.Equal(expected.Count, list.Count);
            for (int i = list.Count - 1; i >= 0; i--) Assert.Same(expected[i], list[i]); // as the sweep walks it, from its end
        }
        shadows.Remove(A, b[0]); // not there any more: nothing changes
        Assert.Equal(expected, shadows.In(A));
        shadows.Add(A, b[0]);
        expected.Add(b[0]);
        Assert.Equal(expected, shadows.In(A));
        Assert.Throws<ArgumentOutOfRangeException>(() => shadows.In(A)[expected.Count]);
        Assert.Equal(1, shadows.OccupiedCells);
        foreach (var body in expected) shadows.Remove(A, body);
        Assert.Empty(shadows.In(A));
        Assert.Equal(0, shadows.OccupiedCells);
    }

    [Fact]
    public void MovingBodiesBetweenCellsAllocatesNothingWithinTheReservedRoom()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 40);
        shadows.EnsureCapacity(40);
        // Many cells of one body each, then all forty crowded into one cell, then spread again: the most cells and
        // the longest list come after the room was reserved, never before.
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 0; i < b.Length; i++) shadows.Add(CellId.LandCell(0x40, 0x41, i / 8, i % 8), b[i]);
        for (int i = 0; i < b.Length; i++)
        {
            shadows.Remove(CellId.LandCell(0x40, 0x41, i / 8, i % 8), b[i]);
            shadows.Add(B, b[i]);
        }
        for (int i = b.Length - 1; i >= 0; i -= 3) shadows.Remove(B, b[i]);
        Assert.Equal(0, GC.GetAllocatedBytesForCurrentThread() - before);
        Assert.Equal(b.Where((_, i) => (b.Length - 1 - i) % 3 != 0), shadows.In(B));
        Assert.Throws<ArgumentOutOfRangeException>(() => shadows.EnsureCapacity(-1));
    }

    [Fact]
    public void WithoutAReservationTheRoomGrowsAsTheTotalDoes()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 100);
        for (int i = 0; i < b.Length; i++) shadows.Add(CellId.LandCell(0x40, 0x40, i % 8, i / 8 % 8), b[i]);
        Assert.Equal(64, shadows.OccupiedCells);
        for (int i = 0; i < b.Length; i++) Assert.Contains(b[i], shadows.In(CellId.LandCell(0x40, 0x40, i % 8, i / 8 % 8)));
    }

    [Fact]
    public void RandomAddsRemovesAndReentriesMatchPlainLists()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 14);
        CellId[] cells = [A, B, CellId.LandCell(0x40, 0x40, 2, 2)];
        var model = cells.ToDictionary(c => c, _ => new List<PhysicsBody>());
        var rng = new Random(5);
        for (int step = 0; step < 3000; step++)
        {
            var cell = cells[rng.Next(cells.Length)];
            var body = b[rng.Next(b.Length)];
            var list = model[cell];
            switch (rng.Next(3))
            {
                case 0 when !list.Contains(body): // a body enters a cell once
                    shadows.Add(cell, body);
                    list.Add(body);
                    break;
                case 1:
                    shadows.Remove(cell, body);
                    list.Remove(body);
                    break;
                case 2: // re-entered in place: the same as out and back in
                    shadows.MoveToEnd(cell, body);
                    list.Remove(body);
                    list.Add(body);
                    break;
            }
            Assert.Equal(list, shadows.In(cell));
        }
        foreach (var cell in cells) Assert.Equal(model[cell], shadows.In(cell));
        Assert.Equal(model.Count(kv => kv.Value.Count > 0), shadows.OccupiedCells);
    }
}
