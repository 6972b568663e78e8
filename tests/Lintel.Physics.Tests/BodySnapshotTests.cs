using System.Numerics;
using Lintel.Scenarios;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// A body captured between ticks and restored elsewhere steps on exactly as it would have; a crowd's shadow lists
/// are in shadow order, so a crowd rebuilt from snapshots, in any order, has the lists it had.
/// </summary>
public class BodySnapshotTests
{
    private static Lintel.World.Cells.Landblock Rolling() =>
        new TerrainWorld((x, y) => 10 + 2 * MathF.Sin(x / 30) + MathF.Cos(y / 20)).LoadLandblock(0x4040)!;

    [LongFact]
    public void EveryShadowListOfACrowdIsInShadowOrder()
    {
        using var run = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 900, landblocks: 9, workers: 2, seed: 4);
        int longLists = 0;
        for (int tick = 1; tick <= 45; tick++)
        {
            run.Step();
            if (tick % 15 != 0) continue;
            var cells = new List<CellId>();
            run.Crowd.Shadows.AddOccupiedCells(cells);
            foreach (var cell in cells)
            {
                var list = run.Crowd.Shadows.In(cell);
                for (int i = 1; i < list.Count; i++) Assert.True(list[i - 1].ShadowOrder < list[i].ShadowOrder, $"cell {cell}: body {i - 1} is not before body {i} in shadow order");
                if (list.Count > 2) longLists++;
            }
        }
        Assert.True(longLists > 10, $"only {longLists} lists of more than two bodies: the check saw too little");
    }

    /// <summary>
    /// The oracle: one run of 80 ticks, against a run stopped at tick 40 whose bodies are captured and restored into a
    /// new crowd on a new world (inserted in a seeded random order, each at its place): the rest of the run is the same,
    /// every body's cell and position bits, and every cell's shadow list.
    /// </summary>
    [LongTheory]
    [InlineData(1, 1)]
    [InlineData(2, 2)]
    [InlineData(1, 3)]
    public void ACrowdRebuiltFromSnapshotsStepsOnAsTheOriginal(int workers, int seed)
    {
        using var whole = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 600, landblocks: 9, workers, seed);
        using var half = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 600, landblocks: 9, workers, seed);
        for (int i = 0; i < 40; i++)
        {
            whole.Step();
            half.Step();
        }
        int n = half.Crowd.Bodies.Count;
        var snapshots = half.Crowd.Bodies.Select(b => b.Capture()).ToArray();
        var headings = Enumerable.Range(0, n).Select(half.HeadingOf).ToArray();

        var graph = new CellGraph(half.World, new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });
        using var rebuilt = new BodyCrowd(graph, workers) { Ticks = 40 };
        var order = Enumerable.Range(0, n).ToArray();
        new Random(seed).Shuffle(order);
        var placed = new List<int>(); // the ids inserted so far, in body order
        foreach (int id in order)
        {
            int at = placed.BinarySearch(id);
            at = ~at;
            rebuilt.Insert(at, TerrainWorld.Person, snapshots[id]);
            placed.Insert(at, id);
        }
        Assert.Equal(ShadowLists(half.Crowd), ShadowLists(rebuilt));

        var walks = new Vector3[n];
        for (int tick = 40; tick < 80; tick++)
        {
            whole.Step();
            for (int i = 0; i < n; i++) walks[i] = half.Wander.Choose(rebuilt.Bodies[i], i, tick, ref headings[i]);
            rebuilt.Tick(1 / 30.0, walks);
        }
        Assert.Equal(whole.Checksum(), Checksum(rebuilt));
        Assert.Equal(ShadowLists(whole.Crowd), ShadowLists(rebuilt));
        for (int i = 0; i < n; i++) Assert.Equal(whole.Crowd.Bodies[i].Capture() with { ShadowCells = [] }, rebuilt.Bodies[i].Capture() with { ShadowCells = [] });
    }

    [Fact]
    public void ABodyTakenOutAndPutBackAtItsPlaceChangesNothing()
    {
        using var a = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 300, landblocks: 4, workers: 1, seed: 9);
        using var b = new CrowdRun(Rolling(), TerrainWorld.Person, bodies: 300, landblocks: 4, workers: 1, seed: 9);
        for (int i = 0; i < 20; i++)
        {
            a.Step();
            b.Step();
        }
        var rng = new Random(9);
        for (int k = 0; k < 50; k++)
        {
            int i = rng.Next(300);
            var s = b.Crowd.Bodies[i].Capture();
            b.Crowd.RemoveAt(i);
            b.Crowd.Insert(i, TerrainWorld.Person, s);
        }
        Assert.Equal(ShadowLists(a.Crowd), ShadowLists(b.Crowd));
        // CrowdRun keeps its own per-body state by index, which the swap above kept: the runs go on alike.
        for (int i = 0; i < 20; i++)
        {
            a.Step();
            b.Step();
        }
        Assert.Equal(a.Checksum(), b.Checksum());
    }

    [Fact]
    public void APhasedTickIsStepsInOrderAndNothingElseMidTick()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        using var crowd = new BodyCrowd(graph, workers: 1);
        var body = crowd.Add(TerrainWorld.Person, new Position(CellId.LandCell(0x40, 0x40, 2, 2), new Vector3(50, 50, 10)));
        var walk = new[] { new Vector3(1, 0, 0) };
        Assert.Throws<ArgumentOutOfRangeException>(() => crowd.StepPhase(0)); // no tick begun
        crowd.BeginTick(1 / 30.0, walk, null);
        Assert.Throws<ArgumentOutOfRangeException>(() => crowd.StepPhase(1)); // phase 0 is next
        crowd.StepPhase(0);
        Assert.Throws<InvalidOperationException>(() => crowd.BeginTick(1 / 30.0, walk, null));
        Assert.Throws<InvalidOperationException>(() => crowd.RemoveAt(0));
        Assert.Throws<InvalidOperationException>(() => crowd.Insert(0, TerrainWorld.Person, body.Capture()));
        Assert.Throws<InvalidOperationException>(() => crowd.Ticks = 3);
        crowd.StepPhase(1);
        crowd.StepPhase(2);
        crowd.StepPhase(3);
        Assert.Equal(1, crowd.Ticks);
        Assert.Throws<ArgumentOutOfRangeException>(() => crowd.Ticks = -1);
    }

    [Fact]
    public void ASnapshotOfAnotherWorldOrWithNaNIsRefusedAndChangesNothing()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => 10));
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        body.Place(new Position(CellId.LandCell(0x40, 0x40, 2, 2), new Vector3(50, 50, 10)));
        var good = body.Capture();
        var small = new CellGraph(new Lintel.Scenarios.ClonedTerrainWorld(Rolling(), 0x10, 0x10, 1));
        var stranger = new PhysicsBody(small, TerrainWorld.Person);
        var e = Assert.Throws<ArgumentException>(() => stranger.Restore(good));
        Assert.Contains("0x40400013", e.Message, StringComparison.OrdinalIgnoreCase);
        Assert.Equal(CellId.None, stranger.CellId);
        Assert.Throws<ArgumentException>(() => body.Restore(good with { Velocity = new Vector3(float.NaN, 0, 0) }));
        Assert.Throws<ArgumentException>(() => body.Restore(good with { PendingTime = -1 }));
        Assert.Throws<ArgumentException>(() => body.Restore(good with { ShadowCells = [CellId.None] }));
        Assert.Equal(good, body.Capture() with { ShadowCells = good.ShadowCells });
        Assert.Equal(good.ShadowCells, body.Capture().ShadowCells);
    }

    private static ulong Checksum(BodyCrowd crowd)
    {
        var sum = new CrowdChecksum();
        foreach (var b in crowd.Bodies) sum.Add(b.Position);
        return sum.Value;
    }

    /// <summary>Every occupied cell's shadow list, as body indices in list order, cells in id order.</summary>
    private static List<string> ShadowLists(BodyCrowd crowd)
    {
        var index = new Dictionary<PhysicsBody, int>(ReferenceEqualityComparer.Instance);
        for (int i = 0; i < crowd.Bodies.Count; i++) index[crowd.Bodies[i]] = i;
        var cells = new List<CellId>();
        crowd.Shadows.AddOccupiedCells(cells);
        return cells.Order().Select(c => $"{c}: {string.Join(' ', crowd.Shadows.In(c).Select(b => index[b]))}").ToList();
    }
}
