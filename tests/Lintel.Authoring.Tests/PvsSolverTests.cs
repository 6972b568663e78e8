using System.Numerics;
using Lintel.Samples;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Authoring.Tests;

/// <summary>The public stab-list solver on random dungeons of concave cells and on layouts whose answer is known.</summary>
public class PvsSolverTests
{
    private readonly ITestOutputHelper _out;

    public PvsSolverTests(ITestOutputHelper output) => _out = output;

    public static TheoryData<int> Seeds => new(1, 2);

    /// <summary>Four more dungeons (about 10 s each on 2 cores): CI's long step.</summary>
    public static TheoryData<int> MoreSeeds => new(3, 4, 5, 6);

    [LongTheory]
    [MemberData(nameof(MoreSeeds))]
    public void NoRayInMoreRandomConcaveDungeonsReachesACellTheSolverLeftOut(int seed) => NoRayInARandomConcaveDungeonReachesACellTheSolverLeftOut(seed);

    [Theory]
    [MemberData(nameof(Seeds))]
    public void NoRayInARandomConcaveDungeonReachesACellTheSolverLeftOut(int seed)
    {
        var d = GridDungeon.Random(seed, 60);
        var cells = d.ToPvs();
        Assert.True(Enumerable.Range(0, d.CellCount).Count(d.IsConcave) >= 5, $"{Enumerable.Range(0, d.CellCount).Count(d.IsConcave)} concave cells");
        var results = new PvsSolver(cells).FromEveryCell();
        Assert.All(results, r => Assert.False(r.Exhausted));
        var rng = new Random(seed * 7919);
        int hits = 0, exits = 0;
        for (int c = 0; c < d.CellCount; c++)
        {
            var allowed = results[c].Visible.ToHashSet();
            for (int i = 0; i < 600; i++)
            {
                var eye = d.RandomEye(c, rng);
                var dir = Vector3.Normalize(d.RandomPortalPoint(rng) - eye + new Vector3(0, 0, 1e-4f));
                var (reached, outside) = d.Cast(c, eye, dir);
                foreach (var r in reached) Assert.True(allowed.Contains(r), $"seed {seed}: a ray from {eye} in cell {c} reaches cell {r}, not in its stab list");
                if (outside) Assert.True(results[c].SeesOutside, $"seed {seed}: a ray from cell {c} leaves through an exit, but seen_outside is false");
                hits += reached.Count;
                exits += outside ? 1 : 0;
            }
        }
        Assert.True(hits > 2000, $"only {hits} hits");
        double visible = results.Average(r => r.Visible.Count);
        _out.WriteLine($"seed {seed}: {d.CellCount} cells, {Enumerable.Range(0, d.CellCount).Count(d.IsConcave)} concave, {visible:F1} visible on average, {hits} ray hits, {exits} exits");
    }

    [LongFact]
    public void TheAnswerIsTheSameEveryTimeAndOnEveryThread()
    {
        var cells = GridDungeon.Random(11, 80).ToPvs();
        var parallel = new PvsSolver(cells).FromEveryCell();
        var solver = new PvsSolver(cells);
        for (int c = cells.Count - 1; c >= 0; c--)
        {
            var one = solver.FromCell(c);
            Assert.Equal(parallel[c].Visible, one.Visible);
            Assert.Equal(parallel[c].SeesOutside, one.SeesOutside);
        }
    }

    // Tiles 4 m, cells along y = 0..4: A, B, C going east (centred 1 m doors), then D, E going north from C.
    private static GridDungeon Bend()
    {
        var owner = new int[3, 3] { { 0, 5, 6 }, { 1, 7, 8 }, { 2, 3, 4 } }; // [x, y]; 5–8 are closed filler cells
        Vector2[] door = [new(1.5f, 0), new(2.5f, 0), new(2.5f, 2.2f), new(1.5f, 2.2f)];
        return new GridDungeon(3, 3, owner, [new(0, 0, 0, door), new(1, 0, 0, door), new(2, 0, 1, door), new(2, 1, 1, door)]);
    }

    [Fact]
    public void RoundABendOnlyTheCellsSomeLineCanReachAreListed()
    {
        var solver = new PvsSolver(Bend().ToPvs());
        Assert.Equal([1, 2], solver.FromCell(0).Visible); // A sees B and C; no line through both east doors climbs to D's door
        Assert.Equal([0, 2, 3], solver.FromCell(1).Visible); // B: a steep line through C reaches D, none reaches E
        Assert.Equal([0, 1, 3, 4], solver.FromCell(2).Visible);
        Assert.Equal([1, 2, 4], solver.FromCell(3).Visible); // D sees B but not A
        Assert.Equal([2, 3], solver.FromCell(4).Visible); // E sees D and C, not B: the doors do not line up
    }

    [Fact]
    public void ALineOfSightThatLeavesAndReentersAConcaveCellIsCovered()
    {
        // X is a U (tiles (1,0),(2,0),(3,0),(1,1),(3,1)) around Y at (2,1); W is west of X's west arm, Z north of its east arm.
        // A line from W crosses X's west arm, Y, X's east arm again, then reaches Z; full-edge portals everywhere on that path.
        var owner = new int[4, 3]
        {
            { 4, 0, 5 },   // x = 0: filler, W, filler
            { 1, 1, 6 },   // x = 1: X, X, filler
            { 1, 2, 7 },   // x = 2: X, Y, filler
            { 1, 1, 3 },   // x = 3: X, X, Z
        };
        Vector2[] full = [new(0, 0), new(GridDungeon.Tile, 0), new(GridDungeon.Tile, GridDungeon.Height), new(0, GridDungeon.Height)];
        var d = new GridDungeon(4, 3, owner, [new(0, 1, 0, full), new(1, 1, 0, full), new(2, 1, 0, full), new(3, 1, 1, full)]);
        Assert.True(d.IsConcave(1));
        var w = new PvsSolver(d.ToPvs()).FromCell(0);
        // The ray really goes X, Y, X again, Z; the flow never re-enters X, but the same line stabs W→X→Z, which it follows.
        var (reached, _) = d.Cast(0, new Vector3(3.5f, 4.1f, 1.5f), Vector3.Normalize(new Vector3(1, 0.35f, 0)));
        Assert.Equal([1, 2, 3], reached);
        Assert.Equal([1, 2, 3], w.Visible);
    }

    public static TheoryData<int> TurnSeeds => new(1, 2, 3);

    [Theory]
    [MemberData(nameof(TurnSeeds))]
    public void DoorsInOneWallStayUnseenFromEachOtherWhenTheBuildingIsTurnedAndMovedInFloats(int seed)
    {
        // Issue 22 item 6: the sample mansion (turned 195°, at x ≈ 60 m) failed its own pvs --check: in the landblock's
        // float coordinates its stairs' and dining room's doors into the back hall — one wall, one plane when authored —
        // disagree by 15 µm, and the flow took the sliver between them for a line of sight. A hall with three doors in its
        // south wall (rooms a, b, c behind them) turned to random yaws and moved to random places up to 190 m out: from a
        // room behind one door the others can only be seen by lines crossing that wall twice, which no line does.
        var rng = new Random(seed);
        _out.WriteLine($"seed {seed}");
        for (int round = 0; round < 12; round++)
        {
            float yaw = rng.NextSingle() * 360;
            var origin = new Vector3(10 + rng.NextSingle() * 180, 10 + rng.NextSingle() * 180, rng.NextSingle() * 60);
            var s = new StructureBuilder("hall", 0xA9B4, placement: Placement.At(origin, yaw));
            var hall = s.AddRoom("hall", new Box3(new(-6, 4, 0), new(6, 8, 3)));
            var rooms = new[] { -6f, -2f, 2f }.Select((x, i) => s.AddRoom($"r{i}", new Box3(new(x, 0, 0), new(x + 4, 4, 3)))).ToList();
            foreach (var r in rooms) s.Connect(r, hall, Opening.Door(1.1f, 2.2f, offset: rng.NextSingle() - 0.5f));
            s.AddExit(hall, Face.North, Opening.Door());
            var built = s.Build();

            // The cells as a loaded landblock holds them: each cell's local portal vertices through its own float frame.
            var index = built.Cells.Select((c, i) => (c.Id, i)).ToDictionary(x => (ushort)x.Id, x => x.i);
            var cells = built.Cells.Select(c => new PvsCell([.. c.Portals.Select((p, i) =>
            {
                var polygon = Evaluators.PortalPolygon(built, c, i);
                if (!p.PortalSide) Array.Reverse(polygon);
                return p.OtherCellId == Lintel.Dat.Records.CellDatIds.OutsideCell ? new PvsPortal(polygon, -1) : new PvsPortal(polygon, index[p.OtherCellId], p.OtherPortalId);
            })])).ToList();
            var solved = new PvsSolver(cells).FromEveryCell();
            for (int c = 0; c < built.Cells.Count; c++)
                Assert.True(built.Cells[c].VisibleCells.Select(v => index[v]).Order().SequenceEqual(solved[c].Visible),
                    $"seed {seed} round {round} (yaw {yaw}, origin {origin}): cell {c} authored [{string.Join(" ", built.Cells[c].VisibleCells.Select(v => index[v]))}], in floats [{string.Join(" ", solved[c].Visible)}]");
            // And what that is: each side room sees the hall only; the hall sees all three.
            Assert.Equal([0], solved[1].Visible);
            Assert.Equal([1, 2, 3], solved[0].Visible);
        }
    }

    [Fact]
    public void BadCellsAreRejectedWithTheCellAndPortalNamed()
    {
        Vector3[] square = [new(0, 0, 0), new(0, 1, 0), new(0, 1, 1), new(0, 0, 1)];
        var ex = Assert.Throws<ArgumentException>(() => new PvsSolver([new PvsCell([new PvsPortal(square, 5)])]));
        Assert.Contains("cell 0 portal 0", ex.Message);
        Assert.Throws<ArgumentException>(() => new PvsSolver([new PvsCell([new PvsPortal([new(0, 0, 0), new(1, 0, 0), new(2, 0, 0)], -1)])]));
        Assert.Throws<ArgumentException>(() => new PvsSolver([new PvsCell([new PvsPortal([new(0, 0, 0), new(float.NaN, 0, 0), new(0, 1, 0)], -1)])]));
        Assert.Throws<ArgumentOutOfRangeException>(() => new PvsSolver([]).FromCell(0));
    }
}
