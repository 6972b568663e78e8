using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// <c>find_cell_list</c> as the sweep runs it — the array reused for the same inputs, each cell's centres computed
/// once, neighbours already listed not tested again, portals followed through their links — against a plain reading
/// of retail's algorithm over the public cell API, at thousands of spots all over the sample world.
/// </summary>
public class CellDiscoveryTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public CellDiscoveryTests(SampleWorldFixture w) => _w = w;

    /// <summary>Candidate positions: inside and around every EnvCell (named by it, by a neighbour and by the land cell under it) and over open ground.</summary>
    private IEnumerable<Position> Spots(int seed)
    {
        var rng = new Random(seed);
        Vector3 Jitter(float xy, float z0, float z1) => new((rng.NextSingle() * 2 - 1) * xy, (rng.NextSingle() * 2 - 1) * xy, z0 + rng.NextSingle() * (z1 - z0));
        foreach (ushort lb in _w.Landblocks)
        {
            var block = _w.Graph.GetLandblock(lb)!;
            foreach (var cell in block.EnvCells)
            {
                for (int i = 0; i < 12; i++)
                {
                    var p = cell.Frame.Origin + Jitter(4, -0.5f, 2.5f);
                    yield return new Position(cell.Id, p);
                    if (cell.Portals.Count > 0 && cell.Portals[rng.Next(cell.Portals.Count)] is { ExitsToOutside: false } portal)
                        yield return new Position(portal.OtherCell, p);
                    var outside = cell.Id;
                    var o = p;
                    if (LandDefs.AdjustToOutside(ref outside, ref o)) yield return new Position(outside, o);
                }
            }
            for (int i = 0; i < 40; i++)
            {
                float x = rng.NextSingle() * LandDefs.BlockLength, y = rng.NextSingle() * LandDefs.BlockLength;
                var id = LandDefs.GetOutsideCellId(block.LandBlockId, new Vector3(x, y, 0));
                yield return new Position(id, new Vector3(x, y, block.Terrain.HeightAt(x, y) + rng.NextSingle() * 2));
            }
        }
    }

    private Sphere[] SpheresAt(Position pos) =>
        [.. _w.Shape.Spheres.Select(s => new Sphere(pos.Frame.LocalToGlobal(s.Center), s.Radius))];

    [Fact]
    public void TheSweepsFindCellListIsRetailsOnEverySpot()
    {
        var discovery = new CellDiscovery(_w.Graph);
        var reused = new CellArray();
        var path = new SpherePath();
        int spots = 0, interiors = 0, withNeighbours = 0;
        foreach (var pos in Spots(5))
        {
            var spheres = SpheresAt(pos);
            var want = Reference(pos, spheres, out var wantContaining, out bool wantInterior);
            // As the sweep asks: picked, asked again for the same spot (reused), then without a pick (reused too).
            foreach (bool pick in new[] { true, true, false })
            {
                path.HitsInteriorCell = false;
                var containing = discovery.FindCellList(reused, pos, spheres.Length, spheres, path, pick);
                Assert.Equal(Sorted(want), Sorted(Ids(reused)));
                Assert.Equal(pick ? wantContaining?.Id : null, containing?.Id);
                Assert.Equal(wantInterior || (pick && wantContaining is EnvCell), path.HitsInteriorCell);
            }
            spots++;
            if (wantContaining is EnvCell) interiors++;
            if (want.Count > 1) withNeighbours++;
        }
        // The spots reach what the test is about: rooms, doorways with several candidates.
        Assert.True(spots > 2000 && interiors > 300 && withNeighbours > 300, $"{spots} spots, {interiors} in a room, {withNeighbours} with several cells");
    }

    [Fact]
    public void ABuildForOneSpotIsNotReusedForAnotherOneMillimetreAway()
    {
        var discovery = new CellDiscovery(_w.Graph);
        var array = new CellArray();
        var path = new SpherePath();
        foreach (var pos in Spots(9).Take(3000))
        {
            var spheres = SpheresAt(pos);
            discovery.FindCellList(array, pos, spheres.Length, spheres, path, pick: true);
            // Step 1 mm towards the cell's neighbours: the array must be what a fresh build gives there.
            var moved = pos with { Frame = pos.Frame with { Origin = pos.Frame.Origin + new Vector3(0.001f, 0, 0) } };
            var movedSpheres = SpheresAt(moved);
            var containing = discovery.FindCellList(array, moved, movedSpheres.Length, movedSpheres, path, pick: true);
            var want = Reference(moved, movedSpheres, out var wantContaining, out _);
            Assert.Equal(Sorted(want), Sorted(Ids(array)));
            Assert.Equal(wantContaining?.Id, containing?.Id);
        }
    }

    [Fact]
    public void EveryPortalsLinkIsTheCellTheGraphHas()
    {
        int links = 0;
        foreach (ushort lb in _w.Landblocks)
        {
            foreach (var cell in _w.Graph.GetLandblock(lb)!.EnvCells)
            {
                for (int p = 0; p < cell.Portals.Count; p++)
                {
                    var portal = cell.Portals[p];
                    var linked = cell.PortalCell(p);
                    if (portal.ExitsToOutside)
                    {
                        Assert.Null(linked);
                        continue;
                    }
                    Assert.True(_w.Graph.TryGetEnvCell(portal.OtherCell, out var graphs));
                    Assert.Same(graphs, linked);
                    links++;
                }
                Assert.Null(cell.PortalCell(cell.Portals.Count));
                Assert.Null(cell.PortalCell(-1));
            }
        }
        Assert.True(links > 50, $"{links} portal links");
    }

    /// <summary>The cells in id order: the reference adds the outdoor neighbourhood in its own order, the array in retail's.</summary>
    private static List<CellId> Sorted(List<CellId> ids) => [.. ids.OrderBy(c => c.Value)];

    private static List<CellId> Ids(CellArray array) => [.. Enumerable.Range(0, array.Count).Select(i => array[i].Id)];

    /// <summary>
    /// Retail <c>CObjCell::find_cell_list</c> read plainly (the study, A2): seed, expand through every portal of every
    /// listed cell (an exit near its plane adds the outdoor neighbourhood; a building's doors add its rooms), pick the
    /// containing cell (interior wins), prune an interior position's list to its stab list.
    /// </summary>
    private List<CellId> Reference(Position pos, Sphere[] spheres, out ObjCell? containing, out bool hitsInterior)
    {
        var graph = _w.Graph;
        var cells = new List<ObjCell>();
        bool addedOutside = false;
        hitsInterior = false;
        void Add(ObjCell c)
        {
            if (!cells.Any(x => x.Id == c.Id)) cells.Add(c);
        }
        void AddOutside()
        {
            if (addedOutside) return;
            // The neighbourhood from geometry (OutdoorReach), not from the code under test.
            foreach (var id in OutdoorReach.Cells(graph, pos, spheres).OrderBy(c => c.Value)) Add(graph.GetLandCell(id)!);
            addedOutside = true;
        }
        Vector3 Offset(ObjCell c) => LandDefs.GetBlockOffset(pos.Cell, c.Id);

        var visible = graph.GetVisible(pos.Cell);
        if (pos.Cell.IsEnvCell)
        {
            hitsInterior = true;
            if (visible != null) Add(visible);
        }
        else AddOutside();

        containing = null;
        if (visible != null)
        {
            for (int i = 0; i < cells.Count; i++)
            {
                if (cells[i] is EnvCell env)
                {
                    bool nearExit = false;
                    for (int p = 0; p < env.Portals.Count; p++)
                    {
                        var portal = env.Portals[p];
                        if (portal.ExitsToOutside)
                        {
                            var plane = env.Structure.PortalPolygons[portal.PolygonIndex].Plane;
                            foreach (var s in spheres)
                            {
                                float d = plane.Distance(env.Frame.GlobalToLocal(s.Center - Offset(env)));
                                if (MathF.Abs(d) < s.Radius + Geometry.Epsilon) nearExit = true;
                            }
                            continue;
                        }
                        if (!graph.TryGetEnvCell(portal.OtherCell, out var other)) continue;
                        if (spheres.Any(s => other.SphereIntersectsCell(new Sphere(s.Center - Offset(other), s.Radius)) != BoundingType.Outside)) Add(other);
                    }
                    if (nearExit) AddOutside();
                }
                else if (cells[i] is LandCell { Building: { } building })
                {
                    foreach (var door in building.Portals)
                    {
                        if (door.OtherPortalIndex == 0xFFFF || !graph.TryGetEnvCell(door.OtherCell, out var room)) continue;
                        if (spheres.Any(s => room.SphereIntersectsCell(new Sphere(s.Center - Offset(room), s.Radius)) != BoundingType.Outside))
                        {
                            hitsInterior = true;
                            Add(room);
                        }
                    }
                }
            }
            foreach (var cell in cells)
            {
                if (!cell.PointInCell(spheres[0].Center - Offset(cell))) continue;
                containing = cell;
                if (cell.Id.IsEnvCell) break;
            }
        }
        if (pos.Cell.IsEnvCell && visible != null) cells.RemoveAll(c => c.Id != visible.Id && !visible.StabListContains(c.Id));
        return [.. cells.Select(c => c.Id)];
    }
}
