using System.Numerics;
using Lintel.Authoring;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Conformance.Tests;

/// <summary>
/// The sample world's stored stab lists against rays through its real polygons (walls occluding), and against the
/// solver run on the loaded world: the two must agree with the rays and with each other (issue 22 item 6).
/// </summary>
public class SampleStabListTests(SampleWorldFixture w, ITestOutputHelper output) : IClassFixture<SampleWorldFixture>
{
    public static TheoryData<int> Landblocks => new(0xA9B4, 0xAAB4, 0x01F0);

    [Theory]
    [MemberData(nameof(Landblocks))]
    public void NoRayFromACellReachesACellItsStoredStabListLacks(int landblock)
    {
        var block = w.Graph.GetLandblock((ushort)landblock)!;
        var (hits, _, cells) = StabListRays.CastFromEveryCell(block, new Random(landblock));
        Assert.True(hits > 1000 * cells / 10, $"only {hits} cell hits");
        output.WriteLine($"0x{landblock:X4}: {cells} cells, {hits} cell hits, none outside the stored lists");
    }

    [Fact]
    public void TheMansionsStoredListsAreRightAndTheSolverOnTheLoadedWorldAgrees()
    {
        // Issue 22 item 6: a fresh world failed its own pvs --check. The check said the stairs 0x0104 miss the dining
        // room 0x0103, the kitchen 0x0105 misses 0x0103 and 0x0104, the wine cellar 0x0108 misses 0x0104. Each pair's
        // doors open into a shared room from one wall (the back hall's south wall, the basement's north wall), so a line
        // would have to cross that wall's plane twice. Rays from every part of the cell at every point of the claimed
        // cell's doors: none gets there. The solver had taken a 15 µm float sliver between the two doors for a line.
        var block = w.Graph.GetLandblock(0xAAB4)!;
        var (rays, order) = LandblockRays.Of(block);
        int Index(uint id) => order.FindIndex(c => c.Id.Value == id);
        var rng = new Random(22_6);
        foreach (var (from, claimed) in new[] { (0xAAB40104u, 0xAAB40103u), (0xAAB40105u, 0xAAB40103u), (0xAAB40105u, 0xAAB40104u), (0xAAB40108u, 0xAAB40104u) })
        {
            var cell = order[Index(from)];
            var targets = LandblockRays.PortalPolygons(order[Index(claimed)]).ToList();
            int cast = 0;
            for (int i = 0; i < 20_000; i++)
            {
                if (LandblockRays.RandomEye(cell, order, rng) is not { } eye) continue;
                var dir = PolygonRays.PointOn(targets[rng.Next(targets.Count)], rng) - eye;
                if (dir.LengthSquared() < 1e-6f) continue;
                var (reached, _) = rays.Cast(Index(from), eye, Vector3.Normalize(dir));
                Assert.DoesNotContain(Index(claimed), reached);
                cast++;
            }
            Assert.True(cast > 15_000);
            Assert.DoesNotContain(new CellId(claimed), cell.StabList);
        }
        var checks = StabLists.Compare(block, LandblockPvs.Solve(block));
        Assert.All(checks, c => Assert.True(c.Missing.Count == 0 && c.Extra.Count == 0 && c.StoredSeenOutside == c.ComputedSeenOutside,
            $"{c.Cell}: stored [{string.Join(" ", c.Stored)}], computed [{string.Join(" ", c.Computed)}]"));
    }
}

/// <summary>The hostile world's stab lists against rays through its real polygons, walls and panes occluding nothing a pane does not (issue 22 item 4).</summary>
public sealed class HostileStabListTests : IDisposable
{
    private readonly HostileWorldHost _w = new();
    private readonly ITestOutputHelper _out;

    public HostileStabListTests(ITestOutputHelper output) => _out = output;

    public void Dispose() => _w.Dispose();

    [Fact]
    public void NoRayThroughTheHostilePortalsReachesACellItsStabListLacks()
    {
        // Leaning, sloped and 3–12-sided portals, a concave hall, a lip cell: every cell's stored list (from PvsSolver)
        // holds every cell a ray from it reaches, and seen_outside holds where a ray leaves through an exit.
        var block = _w.Graph.GetLandblock(Lintel.Authoring.Hostile.HostileWorld.Landblock)!;
        var (hits, exits, cells) = StabListRays.CastFromEveryCell(block, new Random(22_4));
        Assert.True(hits > 7000 && exits > 700, $"{hits} cell hits, {exits} exits");
        _out.WriteLine($"{cells} cells, {hits} cell hits, {exits} rays out through exits");
    }
}

/// <summary>Rays through a landblock's real polygons against its cells' stored stab lists.</summary>
internal static class StabListRays
{
    /// <summary>
    /// From 1,500 random eyes in each cell, a ray towards a random point of a random portal: every cell it reaches must
    /// be in the start cell's stored stab list, and a ray out through an exit needs seen_outside. Returns the cells
    /// reached in all, the rays that left through an exit, and the landblock's cell count.
    /// </summary>
    public static (int Hits, int Exits, int Cells) CastFromEveryCell(Landblock block, Random rng)
    {
        var (rays, order) = LandblockRays.Of(block);
        var portals = order.SelectMany(LandblockRays.PortalPolygons).ToList();
        int hits = 0, exits = 0;
        for (int c = 0; c < order.Count; c++)
        {
            var cell = order[c];
            var allowed = cell.StabList.Select(id => order.FindIndex(o => o.Id == id)).ToHashSet();
            for (int i = 0; i < 1500; i++)
            {
                if (LandblockRays.RandomEye(cell, order, rng) is not { } eye) continue;
                var dir = PolygonRays.PointOn(portals[rng.Next(portals.Count)], rng) - eye;
                if (dir.LengthSquared() < 1e-6f) continue;
                var (reached, outside) = rays.Cast(c, eye, Vector3.Normalize(dir));
                foreach (var r in reached)
                    Assert.True(allowed.Contains(r), $"a ray from {eye} in {cell.Id} reaches {order[r].Id}, which its stored stab list lacks");
                if (outside)
                {
                    Assert.True(cell.SeenOutside, $"a ray from {eye} in {cell.Id} leaves through an exit but seen_outside is false");
                    exits++;
                }
                hits += reached.Count;
            }
        }
        return (hits, exits, order.Count);
    }
}
