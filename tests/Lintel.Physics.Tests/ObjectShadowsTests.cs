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
        // A fresh registry each attempt (an attempt the runtime skewed is set aside, see ThreadAllocations): the room
        // must be enough the first time the registry grows into it.
        for (int attempt = 0; ; attempt++)
        {
            var shadows = new ObjectShadows();
            var b = Bodies(shadows, 40);
            shadows.EnsureCapacity(40);
            // Many cells of one body each, then all forty crowded into one cell, then spread again: the most cells and
            // the longest list come after the room was reserved, never before.
            var (bytes, trusted) = ThreadAllocations.MeasureOnce(() =>
            {
                for (int i = 0; i < b.Length; i++) shadows.Add(CellId.LandCell(0x40, 0x41, i / 8, i % 8), b[i]);
                for (int i = 0; i < b.Length; i++)
                {
                    shadows.Remove(CellId.LandCell(0x40, 0x41, i / 8, i % 8), b[i]);
                    shadows.Add(B, b[i]);
                }
                for (int i = b.Length - 1; i >= 0; i -= 3) shadows.Remove(B, b[i]);
            });
            Assert.Equal(b.Where((_, i) => (b.Length - 1 - i) % 3 != 0), shadows.In(B));
            if (!trusted)
            {
                Assert.True(attempt < 50, "no attempt could be measured without a JIT compile or a GC pause");
                continue;
            }
            Assert.Equal(0, bytes);
            break;
        }
        Assert.Throws<ArgumentOutOfRangeException>(() => new ObjectShadows().EnsureCapacity(-1));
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
    public void TheSweepsViewOfACellGivesTheListFromItsEndAndInAnyOrder()
    {
        // The view FindBodyCollisions walks (from the end, as retail) remembers the chunk it last read: it must give
        // exactly the list however it is read, whatever the length (empty, within one chunk, many chunks).
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 23);
        var expected = new List<PhysicsBody>();
        var rng = new Random(27);
        for (int n = 0; n <= b.Length; n++)
        {
            var view = shadows.BodiesIn(A);
            Assert.Equal(expected.Count, view.Count);
            for (int i = view.Count - 1; i >= 0; i--) Assert.Same(expected[i], view[i]);
            for (int k = 0; k < 3 * view.Count; k++)
            {
                int i = rng.Next(view.Count); // seed 27: any order, chunks revisited
                Assert.Same(expected[i], view[i]);
            }
            Assert.Throws<ArgumentOutOfRangeException>(() => shadows.BodiesIn(A)[expected.Count]);
            Assert.Throws<ArgumentOutOfRangeException>(() => shadows.BodiesIn(A)[-1]);
            if (n == b.Length) break;
            shadows.Add(A, b[n]);
            expected.Add(b[n]);
        }
        Assert.Equal(0, shadows.BodiesIn(B).Count);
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
            RandomEdit(shadows, cell, body, list, rng.Next(3));
            Assert.Equal(list, shadows.In(cell));
        }
        foreach (var cell in cells) Assert.Equal(model[cell], shadows.In(cell));
        Assert.Equal(model.Count(kv => kv.Value.Count > 0), shadows.OccupiedCells);
    }

    /// <summary>
    /// The occupied cells come in the order a dictionary of cells gives (what the registry was before): occupied
    /// first, first; a newly occupied cell in the place of the one emptied last. PView draws land cells' bodies in it.
    /// </summary>
    [Fact]
    public void OccupiedCellsComeInTheOrderADictionaryGives()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 6);
        var cells = Enumerable.Range(0, 40).Select(i => CellId.LandCell((byte)(0x40 + i / 16), 0x40, i % 8, i / 8 % 2)).ToArray();
        var model = new Dictionary<CellId, List<PhysicsBody>>();
        var rng = new Random(9);
        var occupied = new List<CellId>();
        for (int step = 0; step < 4000; step++)
        {
            var cell = cells[rng.Next(cells.Length)];
            var body = b[rng.Next(b.Length)];
            if (model.TryGetValue(cell, out var list) && list.Remove(body))
            {
                shadows.Remove(cell, body);
                if (list.Count == 0) model.Remove(cell);
            }
            else
            {
                shadows.Add(cell, body);
                if (list == null) model[cell] = list = [];
                list.Add(body);
            }
            occupied.Clear();
            shadows.AddOccupiedCells(occupied);
            Assert.Equal(model.Keys, occupied);
        }
    }

    /// <summary>
    /// Bodies of two crowd landblocks stepped in the same phase entering one cell would leave its order to timing:
    /// the second fails, whichever cell; bodies of one landblock, or of another phase, do not.
    /// </summary>
    [Fact]
    public void TwoCrowdLandblocksEnteringOneCellInAPhaseFail()
    {
        var shadows = new ObjectShadows();
        var b = Bodies(shadows, 4);
        var room = CellId.FromParts(0x41, 0x40, 0x0105);
        b[0].Crowd = b[1].Crowd = new CrowdSlot(9, 0x4040);
        b[2].Crowd = new CrowdSlot(9, 0x4240);
        b[3].Crowd = new CrowdSlot(10, 0x4240);
        shadows.BeginConcurrentWrites();
        shadows.Add(room, b[0]);
        shadows.Add(room, b[1]);
        shadows.MoveToEnd(room, b[0]);
        var e = Assert.Throws<InvalidOperationException>(() => shadows.Add(room, b[2]));
        Assert.Contains("0x4040", e.Message);
        Assert.Throws<InvalidOperationException>(() => shadows.MoveToEnd(room, b[2]));
        shadows.Remove(room, b[2]); // not there: nothing to order
        shadows.EndConcurrentWrites();
        shadows.Add(room, b[3]); // a later phase
        Assert.Equal([b[1], b[0], b[3]], shadows.In(room));
    }

    /// <summary>
    /// A crowd's workers re-register shadows at once, each into cells no other is writing: two threads adding, moving
    /// and removing their own bodies in different cells of one landblock (land and EnvCells) and of its neighbours,
    /// cells filling, emptying and crossing chunk ends, the registry growing as they go. Every list ends exactly as
    /// each thread's own model says.
    /// </summary>
    [LongFact]
    public void TwoThreadsWritingDifferentCellsAtOnceLeaveExactlyTheirLists()
    {
        var shadows = new ObjectShadows();
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        // Thread 0: the west half of 0x4040, two of its EnvCells and the east column of 0x3F40; thread 1: the east
        // half, two other EnvCells and the west column of 0x4140. Each has its own bodies and a few busy cells.
        var cells = new CellId[2][];
        for (int w = 0; w < 2; w++)
        {
            var list = new List<CellId>();
            for (int cx = 4 * w; cx < 4 * w + 4; cx++)
                for (int cy = 0; cy < 8; cy++) list.Add(CellId.LandCell(0x40, 0x40, cx, cy));
            list.Add(CellId.FromParts(0x40, 0x40, (ushort)(0x100 + 2 * w)));
            list.Add(CellId.FromParts(0x40, 0x40, (ushort)(0x101 + 2 * w)));
            for (int cy = 0; cy < 8; cy++) list.Add(w == 0 ? CellId.LandCell(0x3F, 0x40, 7, cy) : CellId.LandCell(0x41, 0x40, 0, cy));
            cells[w] = [.. list];
        }
        var bodies = new PhysicsBody[2][];
        var models = new Dictionary<CellId, List<PhysicsBody>>[2];
        for (int w = 0; w < 2; w++)
        {
            bodies[w] = [.. Enumerable.Range(0, 30).Select(_ => new PhysicsBody(graph, TerrainWorld.Person, shadows))];
            models[w] = cells[w].ToDictionary(c => c, _ => new List<PhysicsBody>());
        }
        var rngs = new[] { new Random(1), new Random(2) };
        var name = new Dictionary<PhysicsBody, string>();
        for (int w = 0; w < 2; w++)
            for (int i = 0; i < bodies[w].Length; i++) name[bodies[w][i]] = $"{w}:{i}";

        void Ops(int w, Barrier start)
        {
            var rng = rngs[w];
            var own = cells[w];
            start.SignalAndWait();
            for (int op = 0; op < 600; op++)
            {
                var cell = rng.Next(2) == 0 ? own[rng.Next(3)] : own[rng.Next(own.Length)]; // the first three are busy
                var body = bodies[w][rng.Next(bodies[w].Length)];
                var model = models[w][cell];
                RandomEdit(shadows, cell, body, model, rng.Next(3));
            }
        }

        for (int round = 0; round < 300; round++)
        {
            shadows.BeginConcurrentWrites();
            using (var start = new Barrier(2))
            {
                var threads = new[] { new Thread(() => Ops(0, start)), new Thread(() => Ops(1, start)) };
                foreach (var t in threads) t.Start();
                foreach (var t in threads) t.Join();
            }
            shadows.EndConcurrentWrites();
            int occupied = 0;
            for (int w = 0; w < 2; w++)
                foreach (var (cell, model) in models[w])
                {
                    Assert.Equal(model.Select(b => name[b]), shadows.In(cell).Select(b => name[b]));
                    if (model.Count > 0) occupied++;
                }
            Assert.Equal(occupied, shadows.OccupiedCells);
        }
        Assert.Contains(models[0].Values.Concat(models[1].Values), m => m.Count > 8); // lists three chunks long
    }

    /// <summary>One random edit of a cell's shadow list, applied to the registry and to the model list alike.</summary>
    private static void RandomEdit(ObjectShadows shadows, CellId cell, PhysicsBody body, List<PhysicsBody> model, int choice)
    {
        switch (choice)
        {
            case 0 when !model.Contains(body): // a body enters a cell once
                shadows.Add(cell, body);
                model.Add(body);
                break;
            case 1:
                shadows.Remove(cell, body);
                model.Remove(body);
                break;
            case 2: // re-entered in place: the same as out and back in
                shadows.MoveToEnd(cell, body);
                model.Remove(body);
                model.Add(body);
                break;
        }
    }
}
