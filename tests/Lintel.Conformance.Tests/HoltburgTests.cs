using System.Numerics;
using Lintel.Authoring;
using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Conformance.Tests;

/// <summary>The real Holtburg cottage as a test world: import, containment, stab lists against retail's and against rays, walks.</summary>
public class HoltburgTests : IClassFixture<HoltburgWorld>
{
    private static readonly CellId[] Exits = [new(0xA9B40145), new(0xA9B4014C), new(0xA9B4014E), new(0xA9B4014F)];
    private readonly HoltburgWorld _w;
    private readonly ITestOutputHelper _out;

    public HoltburgTests(HoltburgWorld w, ITestOutputHelper output)
    {
        _w = w;
        _out = output;
    }

    [Fact]
    public void TheImportMakesEveryDumpedCellWithItsRetailIdAndTheBuildingOfItsExits()
    {
        Assert.Equal(Enumerable.Range(0x140, 16).Select(p => new CellId(0xA9B40000u | (uint)p)), _w.Cells.Select(c => c.Id));
        var building = Assert.Single(_w.Block.Buildings);
        Assert.Equal(0x01000A2Bu, building.ModelId);
        Assert.Equal(Exits, building.Portals.Select(p => p.OtherCell));
        foreach (var door in building.Portals)
            Assert.True(_w.Block.GetEnvCell(door.OtherCell)!.Portals[door.OtherPortalIndex].ExitsToOutside);
        // The four portals naming the missing 0x013F are sealed; every other portal is reciprocal.
        foreach (var cell in _w.Cells)
            foreach (var (p, i) in cell.Portals.Select((p, i) => (p, i)))
            {
                Assert.NotEqual(new CellId(0xA9B4013F), p.OtherCell);
                if (p.ExitsToOutside) continue;
                var back = _w.Block.GetEnvCell(p.OtherCell)!.Portals[p.OtherPortalIndex];
                Assert.Equal(cell.Id, back.OtherCell);
                Assert.Equal(i, back.OtherPortalIndex);
            }
        Assert.Equal(4, _w.Imported.Notes.Count(n => n.Contains("sealed")));
        // Retail's stab lists are stored as they are (0x013F and 0x0150 included).
        foreach (var cell in _w.Cells)
            Assert.Equal(_w.Dumps[cell.Id].VisibleCells.Order(), cell.StabList.Select(s => s.Value).Order());
    }

    [Fact]
    public void TheImportIsRetailShapedAndCleanForWorldCheckAndPvsCheck()
    {
        // Issue 25 item 2: HasObjects set, NumCells the cells written (16, not the highest id's 0x50), every terrain word's
        // scene slot listed by the Region; world check (its notes aside) and pvs --check clean; nothing a load leaves out.
        var problems = Lintel.Samples.WorldAudit.Problems(_w.Directory);
        foreach (var p in problems.Take(20)) _out.WriteLine(p);
        Assert.Empty(problems);
        using var dat = Lintel.Dat.Container.DatFile.Open(Path.Combine(_w.Directory, "client_cell_1.dat"));
        Assert.Equal(16u, dat.ReadRecord<Lintel.Dat.Records.LandBlockInfo>(0xA9B4FFFE).NumCells);
        Assert.Equal(1u, dat.ReadRecord<Lintel.Dat.Records.LandBlock>(0xA9B4FFFF).HasObjects);
        Assert.Empty(_w.Block.Faults);
    }

    [Fact]
    public void TheStreetDoorPlaceStandsOnTheGroundTwoAndAHalfMetresOutsideTheExitOf0145()
    {
        var place = _w.Manifest.FindPlace("street.door")!;
        Assert.True(place.CellId.IsLandCell);
        var door = _w.Block.GetEnvCell(new CellId(0xA9B40145))!;
        var exit = door.Portals.Single(p => p.ExitsToOutside);
        var poly = door.Structure.PortalPolygons[exit.PolygonIndex].Vertices.Select(door.Frame.LocalToGlobal).ToArray();
        var centre = poly.Aggregate(Vector3.Zero, (a, v) => a + v) / poly.Length;
        var bottom = new Vector3(centre.X, centre.Y, poly.Min(v => v.Z));
        Assert.Equal(2.5f, Vector2.Distance(new(bottom.X, bottom.Y), new(place.Point.X, place.Point.Y)), 2);
        Assert.False(door.PointInCell(place.Point + new Vector3(0, 0, 0.48f)));
        Assert.Equal(bottom.Z, _w.Block.Terrain.HeightAt(place.Point.X, place.Point.Y), 3); // terrain at the door's floor
        Assert.Equal(place.Point.Z, bottom.Z, 3);
        foreach (var cell in new[] { 0x0141, 0x0143, 0x0145, 0x0147, 0x0148, 0x0149, 0x014B, 0x014D })
            Assert.NotNull(_w.Manifest.FindPlace($"cell.{cell:X4}"));
    }

    [Fact]
    public void EveryImportedPlaceResolvesInTheWorld()
    {
        Assert.NotEmpty(_w.Manifest.Places);
        foreach (var place in _w.Manifest.Places)
            Assert.Equal(place.CellId, _w.Graph.ResolvePlace(place).Cell.Id);
    }

    [Fact]
    public void ExactlyOneCellClaimsEachPointExceptWithinThePlaneTolerance()
    {
        var cells = _w.Cells;
        var rng = new Random(1234);
        int checkedPoints = 0, ambiguousNearPlanes = 0;
        foreach (var cell in cells)
        {
            var verts = cell.Structure.Source.Vertices.Vertices.Select(v => v.Position).ToArray();
            var min = verts.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
            var max = verts.Aggregate(new Vector3(float.MinValue), Vector3.Max);
            var samples = new List<Vector3>();
            for (int i = 0; i < 1500; i++) samples.Add(min + (max - min) * new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()));
            // Dense near every portal plane: both sides, a few tolerances away and inside the tolerance.
            foreach (var p in cell.Portals)
            {
                var poly = cell.Structure.PortalPolygons[p.PolygonIndex];
                foreach (float off in new[] { -0.01f, -0.001f, -0.0001f, 0f, 0.0001f, 0.001f, 0.01f })
                    for (int i = 0; i < 60; i++)
                        samples.Add(Lintel.Samples.PolygonRays.PointOn(poly.Vertices, rng) + poly.Plane.Normal * off);
            }
            foreach (var local in samples)
            {
                var point = cell.Frame.LocalToGlobal(local);
                var claims = cells.Where(c => c.PointInCell(point)).ToList();
                if (claims.Count <= 1) continue;
                // Two cells may both claim a point only within the 0.0002 tolerance of a plane they share.
                float nearest = claims.Min(c => Clearance(c, point));
                Assert.True(nearest <= Geometry.Epsilon * 1.5f, $"{point} is claimed by {string.Join(", ", claims.Select(c => c.Id))}, {nearest * 1000:F3} mm from the nearest boundary");
                ambiguousNearPlanes++;
            }
            checkedPoints += samples.Count;
        }
        Assert.True(checkedPoints > 30_000);
        _out.WriteLine($"{checkedPoints} points, {ambiguousNearPlanes} claimed twice (all within the tolerance of a shared portal plane)");
    }

    // How far a point lies inside the cell's chain (the smallest plane distance).
    private static float Clearance(EnvCell cell, Vector3 point)
    {
        var local = cell.Frame.GlobalToLocal(point);
        float d = float.MaxValue;
        foreach (var n in cell.Structure.CellBsp.Nodes) d = MathF.Min(d, Vector3.Dot(n.Normal, local) + n.D);
        return d;
    }

    [Fact]
    public void TheComputedStabListsLieWithinRetailsListsAndTheStoredListsHaveNoHoles()
    {
        var seen = LandblockPvs.Solve(_w.Block);
        var checks = StabLists.Compare(_w.Block, seen);
        Assert.Equal(16, checks.Count);
        foreach (var c in checks)
        {
            Assert.Empty(c.Missing); // nothing the geometry shows is missing from retail's list
            Assert.DoesNotContain(c.Cell, c.Computed);
            Assert.Subset(_w.Dumps[c.Cell].VisibleCells.Select(v => new CellId(v)).ToHashSet(), c.Computed.ToHashSet());
            _out.WriteLine($"{c.Cell}: computed {c.Computed.Count}, retail {c.Stored.Count}; retail is looser by {string.Join(" ", c.Extra)}");
        }
        // The geometry, not the lists, says who sees out: the door, its room, the window's room, the upper floor.
        Assert.All(Exits, e => Assert.True(seen.Cells.Single(c => c.Cell == e).SeenOutside));
        Assert.Contains(seen.Cells, c => c.Cell == new CellId(0xA9B40143) && c.SeenOutside);
        Assert.Empty(seen.Warnings);
    }

    [Fact]
    public void NoRayThroughTheRealPortalPolygonsReachesACellOutsideTheComputedStabList()
    {
        var seen = LandblockPvs.Solve(_w.Block);
        var (rays, order) = _w.RayWorld();
        var portals = order.SelectMany(c => c.Portals.Select(p => c.Structure.PortalPolygons[p.PolygonIndex].Vertices.Select(c.Frame.LocalToGlobal).ToArray())).ToList();
        var rng = new Random(99);
        int reachedTotal = 0, exitsSeen = 0;
        for (int c = 0; c < order.Count; c++)
        {
            var cell = order[c];
            var visible = seen.Cells.Single(v => v.Cell == cell.Id);
            var allowed = visible.StabList.Select(id => order.FindIndex(o => o.Id == id)).ToHashSet();
            var verts = cell.Structure.Source.Vertices.Vertices.Select(v => cell.Frame.LocalToGlobal(v.Position)).ToArray();
            var min = verts.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
            var max = verts.Aggregate(new Vector3(float.MinValue), Vector3.Max);
            for (int i = 0; i < 4000; i++)
            {
                var eye = min + (max - min) * new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle());
                if (!cell.PointInCell(eye) || order.Any(o => o != cell && o.PointInCell(eye))) continue;
                // Aim through a random point of a random portal of the building, or in a random direction.
                var target = i % 4 == 0 ? eye + RandomDirection(rng) : Lintel.Samples.PolygonRays.PointOn(portals[rng.Next(portals.Count)], rng);
                var dir = target - eye;
                if (dir.LengthSquared() < 1e-6f) continue;
                var (reached, outside) = rays.Cast(c, eye, Vector3.Normalize(dir));
                foreach (var r in reached)
                    Assert.True(allowed.Contains(r), $"a ray from {eye} in {cell.Id} reaches {order[r].Id}, which its computed stab list lacks");
                if (outside)
                {
                    Assert.True(visible.SeenOutside, $"a ray from {eye} in {cell.Id} leaves through an exit but seen_outside is false");
                    exitsSeen++;
                }
                reachedTotal += reached.Count;
            }
        }
        Assert.True(reachedTotal > 5000, $"only {reachedTotal} cell hits");
        Assert.True(exitsSeen > 500);
    }

    private static Vector3 RandomDirection(Random rng)
    {
        while (true)
        {
            var v = new Vector3(rng.NextSingle() * 2 - 1, rng.NextSingle() * 2 - 1, rng.NextSingle() * 2 - 1);
            if (v.LengthSquared() is > 1e-3f and <= 1) return Vector3.Normalize(v);
        }
    }

    public static TheoryData<string> Scenarios => new(Directory.GetFiles(Path.Combine(AppContext.BaseDirectory, "scenarios"), "holtburg-*.json").Select(Path.GetFileNameWithoutExtension).Order()!);

    [Theory]
    [MemberData(nameof(Scenarios))]
    public void TheWalkThroughTheRealCottageMeetsItsScenario(string name)
    {
        var scenario = WalkScenario.Load(Path.Combine(AppContext.BaseDirectory, "scenarios", name + ".json"));
        Assert.Equal("openac-holtburg", scenario.World);
        var shape = BodyShape.FromSetup(_w.Source.Portal.ReadRecord<Lintel.Dat.Records.Setup>(0x02000001));
        var result = new WalkRunner(_w.Graph, _w.Manifest, shape).Run(scenario, MembershipMode.Swept);
        Assert.Equal(0, result.SpuriousChanges);
        Assert.True(result.MaxPenetration <= 0.001f, $"{name}: penetration {result.MaxPenetration * 1000:F2} mm");
        var e = scenario.Expect!;
        Assert.Equal(e.FinalCell, result.FinalCell.ToString());
        Assert.InRange(result.CellChanges.Count, e.MinCellChanges ?? 0, e.MaxCellChanges ?? int.MaxValue);
        foreach (var c in e.VisitsCells ?? []) Assert.Contains(result.VisitedCells, v => v.ToString() == c);
        if (e.EndsGrounded is bool g) Assert.Equal(g, result.EndsGrounded);
        if (e.MinFinalZ is float lo) Assert.True(result.FinalPosition.Z >= lo, $"{name}: final z {result.FinalPosition.Z}");
        if (e.MaxFinalZ is float hi) Assert.True(result.FinalPosition.Z <= hi, $"{name}: final z {result.FinalPosition.Z}");
    }
}
