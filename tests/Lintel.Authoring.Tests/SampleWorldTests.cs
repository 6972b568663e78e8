using System.Numerics;
using Lintel.Authoring.Sample;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Xunit;
using Xunit.Abstractions;
using EnvCell = Lintel.World.Cells.EnvCell;

namespace Lintel.Authoring.Tests;

/// <summary>The sample world, built once into a temporary folder and read back through the engine.</summary>
public sealed class SampleWorldFixture : IDisposable
{
    public SampleWorldFixture()
    {
        Directory = Path.Combine(Path.GetTempPath(), $"lintel-sample-{Guid.NewGuid():N}");
        Content = SampleWorld.BuildContent(Directory, new SampleWorldOptions());
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
        Manifest = WorldManifest.TryLoadFrom(Directory) ?? throw new InvalidOperationException("no manifest written");
    }

    public string Directory { get; }
    internal SampleWorldContent Content { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }
    public WorldManifest Manifest { get; }

    internal BuiltStructure Structure(string name) => Content.Structures.Single(s => s.Name == name);

    public Landblock Block(ushort id) => Graph.GetLandblock(id) ?? throw new InvalidOperationException($"no landblock 0x{id:X4}");

    public EnvCell Cell(uint id) => Graph.GetEnvCell(new CellId(id)) ?? throw new InvalidOperationException($"no EnvCell 0x{id:X8}");

    public void Dispose()
    {
        Source.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, recursive: true);
        }
        catch (IOException)
        {
        }
    }
}

public sealed class SampleWorldTests : IClassFixture<SampleWorldFixture>
{
    private const float Street = 26.7f;
    private readonly SampleWorldFixture _w;
    private readonly ITestOutputHelper _out;

    public SampleWorldTests(SampleWorldFixture world, ITestOutputHelper output)
    {
        _w = world;
        _out = output;
    }

    [Fact]
    public void Dats_verify_clean_with_retail_block_sizes()
    {
        using var cell = DatFile.Open(Path.Combine(_w.Directory, DatWorldSource.CellDatName));
        using var portal = DatFile.Open(Path.Combine(_w.Directory, DatWorldSource.PortalDatName));
        Assert.Equal(DatKind.Cell, cell.Kind);
        Assert.Equal(DatKind.Portal, portal.Kind);
        Assert.Equal(256, cell.Header.BlockSize);
        Assert.Equal(1024, portal.Header.BlockSize);
        foreach (var dat in new[] { cell, portal })
        {
            var report = DatVerifier.Verify(dat);
            Assert.True(report.IsClean, string.Join("\n", report.Problems));
            Assert.True(dat.ReadRecord<DatIteration>(DatIteration.RecordId).IsComplete);
        }
        Assert.True(portal.Contains(Region.DefaultId));
        foreach (var b in _w.Content.Landblocks)
            Assert.True(cell.Contains(CellDatIds.LandBlockId((byte)(b.Id >> 8), (byte)b.Id)));
    }

    [Fact]
    public void Two_builds_are_byte_identical()
    {
        var other = Path.Combine(Path.GetTempPath(), $"lintel-sample-{Guid.NewGuid():N}");
        try
        {
            SampleWorld.Build(other);
            foreach (var name in new[] { DatWorldSource.CellDatName, DatWorldSource.PortalDatName, WorldManifest.FileName })
                Assert.True(File.ReadAllBytes(Path.Combine(_w.Directory, name)).AsSpan().SequenceEqual(File.ReadAllBytes(Path.Combine(other, name))), $"{name} differs");
        }
        finally
        {
            Directory.Delete(other, recursive: true);
        }
    }

    [Fact]
    public void The_world_reads_back_as_authored()
    {
        foreach (var b in _w.Content.Landblocks)
        {
            var block = _w.Block(b.Id);
            Assert.Equal(b.Structures.Sum(s => s.Cells.Count), block.EnvCells.Count);
            Assert.Equal(b.Structures.Count(s => s.Building != null), block.Buildings.Count);
            foreach (var s in b.Structures)
            {
                foreach (var rec in s.Cells)
                {
                    var cell = _w.Cell(rec.Id);
                    Assert.Equal(rec.SeenOutside, cell.SeenOutside);
                    Assert.Equal(rec.VisibleCells.Select(v => CellDatIds.CellId(rec.Id, v)), cell.StabList.Select(c => c.Value));
                    Assert.Equal(rec.EnvironmentFullId, cell.EnvironmentId);
                    Assert.Equal(rec.Position.Origin, cell.Frame.Origin);
                    Assert.Equal(rec.Portals.Length, cell.Portals.Count);
                    for (int i = 0; i < rec.Portals.Length; i++)
                    {
                        var (p, q) = (rec.Portals[i], cell.Portals[i]);
                        Assert.Equal(p.ExitsToOutside, q.ExitsToOutside);
                        if (!p.ExitsToOutside) Assert.Equal(CellDatIds.CellId(rec.Id, p.OtherCellId), q.OtherCell.Value);
                        Assert.Equal(p.OtherPortalId, q.OtherPortalIndex);
                        Assert.Equal(p.PolygonId, cell.Structure.PortalPolygons[q.PolygonIndex].PolygonId);
                        Assert.Equal((ushort)p.Flags, q.RawFlags);
                    }
                }
                if (s.Building is { } info)
                {
                    var building = block.Buildings.Single(x => x.ModelId == info.ModelId);
                    Assert.Equal(info.Portals.Count, building.Portals.Count);
                    for (int i = 0; i < info.Portals.Count; i++)
                    {
                        Assert.Equal(CellDatIds.CellId(s.Cells[0].Id, info.Portals[i].OtherCellId), building.Portals[i].OtherCell.Value);
                        Assert.Equal(info.Portals[i].StabList.Select(v => CellDatIds.CellId(s.Cells[0].Id, v)), building.Portals[i].StabList.Select(c => c.Value));
                    }
                }
            }
        }
    }

    [Fact]
    public void Every_cell_alone_contains_its_interior()
    {
        foreach (var b in _w.Content.Landblocks.Where(b => b.Structures.Count > 0))
        {
            var cells = _w.Block(b.Id).EnvCells.ToList();
            var bounds = cells.ToDictionary(c => c.Id, c => WorldBounds(c));
            foreach (var cell in cells)
            {
                var (lo, hi) = LocalBox(cell);
                var rng = new Random((int)cell.Id.Value);
                for (int i = 0; i < 50; i++)
                {
                    var local = new Vector3(Lerp(lo.X + 0.05f, hi.X - 0.05f, rng), Lerp(lo.Y + 0.05f, hi.Y - 0.05f, rng), Lerp(lo.Z + 0.05f, hi.Z - 0.05f, rng));
                    var p = cell.Frame.LocalToGlobal(local);
                    Assert.True(cell.PointInCell(p), $"{cell.Id} does not contain its interior point {p}");
                    foreach (var other in cells)
                    {
                        if (other == cell) continue;
                        var (olo, ohi) = bounds[other.Id];
                        if (Vector3.Min(Vector3.Max(p, olo), ohi) != p) continue;
                        Assert.False(other.PointInCell(p), $"{other.Id} also contains {p}, an interior point of {cell.Id}");
                    }
                }
            }
        }
    }

    [Fact]
    public void Places_and_views_lie_in_their_cells()
    {
        foreach (var place in _w.Manifest.Places)
            AssertContains(place.Name, place.CellId, place.Point);
        foreach (var view in _w.Manifest.Views)
        {
            AssertContains($"view {view.Name}", view.CellId, view.Eye.Origin - new Vector3(0, 0, 1.6f));
            Assert.Equal(70, view.Fov);
        }
    }

    [Fact]
    public void Every_place_resolves_in_the_world_to_its_cell_and_position()
    {
        foreach (var place in _w.Manifest.Places)
        {
            var resolved = _w.Graph.ResolvePlace(_w.Manifest, place.Name);
            Assert.Equal(place.CellId, resolved.Cell.Id);
            Assert.Equal(place.Position, resolved.Position);
        }
    }

    [Fact]
    public void The_manifest_names_the_required_places_views_and_scenarios()
    {
        string[] places =
        [
            "street.cottage-door", "cottage.door-inside", "cottage.vestibule", "cottage.main", "cottage.stairs-top", "cottage.cellar",
            "inn.hall", "inn.room-1", "inn.room-2", "inn.room-3", "inn.upstairs", "mansion.hall", "mansion.basement",
            "dungeon.entrance", "dungeon.ramp-bottom", "dungeon.ramp-top", "dungeon.upper-room", "dungeon.lower-room", "dungeon.far-wing",
            "seam.west", "seam.east", "ledge.top", "ledge.bottom",
        ];
        foreach (var name in places)
        {
            var p = _w.Manifest.FindPlace(name);
            Assert.True(p != null, $"no place {name}");
            Assert.False(string.IsNullOrWhiteSpace(p!.Description));
        }
        foreach (var name in new[] { "cottage-door-from-inside", "cottage-door-from-street", "cellar-up-stairs", "inn-two-doorways", "dungeon-hall", "mansion-basement", "grove-from-street" })
            Assert.NotNull(_w.Manifest.FindView(name));
        Assert.NotNull(_w.Manifest.FindPlace("grove.tree-north"));
        Assert.Equal(["doorway-pushback", "stand-on-threshold", "cottage-door", "cellar-stairs", "dungeon-walk", "landblock-seam", "wall-slide", "ledge-drop", "street-well", "pond-wade", "crypt-pillar", "grove-tree"], _w.Manifest.Scenarios.Select(s => s.Name));
        Assert.All(_w.Manifest.Scenarios, s => Assert.Equal("", s.File));
        Assert.Equal("Lintel sample world", _w.Manifest.Name);
        Assert.Equal(0x02000001u, _w.Manifest.BodySetup);

        var lower = _w.Manifest.FindPlace("dungeon.lower-room")!.Point;
        var upper = _w.Manifest.FindPlace("dungeon.upper-room")!.Point;
        Assert.Equal(new Vector2(lower.X, lower.Y), new Vector2(upper.X, upper.Y)); // stacked in plan
        Assert.True(upper.Z - lower.Z >= 3);
        Assert.True(_w.Manifest.FindPlace("ledge.top")!.Point.Z - _w.Manifest.FindPlace("ledge.bottom")!.Point.Z >= 1.5f);
        var west = _w.Manifest.FindPlace("seam.west")!;
        var east = _w.Manifest.FindPlace("seam.east")!;
        Assert.Equal(SampleIds.Town, west.CellId.Landblock);
        Assert.Equal(SampleIds.Estate, east.CellId.Landblock);
        Assert.InRange(192 - west.Point.X, 3, 5);
        Assert.InRange(east.Point.X, 3, 5);
    }

    [Fact]
    public void The_dungeon_is_flat_windowless_and_reaches_a_kilometre_out()
    {
        var block = _w.Block(SampleIds.Dungeon);
        Assert.True(block.Terrain.AllHeightsZero);
        Assert.Empty(block.Buildings);
        Assert.True(block.EnvCells.Count >= 40, $"{block.EnvCells.Count} cells");
        Assert.All(block.EnvCells, c => Assert.False(c.SeenOutside, $"{c.Id} sees outside"));
        Assert.All(block.EnvCells, c => Assert.DoesNotContain(c.Portals, p => p.ExitsToOutside));
        Assert.Contains(block.EnvCells, c => c.Frame.Origin.X > 900);
        // Every cell is reachable from the entrance through portals.
        var seen = Reachable(_w.Structure("dungeon").CellId("entrance"));
        Assert.Equal(block.EnvCells.Count, seen.Count);
        var corridor = _w.Block(SampleIds.Corridor);
        Assert.Equal(500, corridor.EnvCells.Count);
        Assert.True(corridor.Terrain.AllHeightsZero);
        Assert.All(corridor.EnvCells, c => Assert.Equal(499, c.StabList.Count));
        Assert.Null(_w.Graph.GetLandblock(SampleIds.Grid));
    }

    [Fact]
    public void The_dungeon_has_a_ramp_and_stacked_rooms_joined_by_a_hatch()
    {
        var d = _w.Structure("dungeon");
        var ramp = _w.Cell(d.CellId("ramp"));
        var rampPolys = ramp.Structure.Source.PhysicsPolygons;
        Assert.Contains(rampPolys, poly => Normal(ramp.Structure.Source, poly) is var n && n.Z is > 0.7f and < 0.99f);
        var upper = _w.Cell(d.CellId("upper"));
        var lower = _w.Cell(d.CellId("lower"));
        Assert.Contains(lower.Portals, p => p.OtherCell == upper.Id);
        var hatch = lower.Portals.Single(p => p.OtherCell == upper.Id);
        Assert.All(lower.Structure.PortalPolygons[hatch.PolygonIndex].Vertices, v => Assert.Equal(LocalBox(lower).Hi.Z, v.Z, 3));
    }

    [Fact]
    public void The_cottage_has_a_door_stairs_and_a_cellar_under_the_ground()
    {
        var s = _w.Structure("cottage");
        Assert.True(s.Cells.Count >= 4);
        var block = _w.Block(SampleIds.Town);
        var building = block.Buildings.Single(b => b.ModelId == SampleIds.CottageShell);
        var vestibule = _w.Cell(s.CellId("vestibule"));
        Assert.Contains(vestibule.Portals, p => p.ExitsToOutside);
        Assert.Contains(building.Portals, p => p.OtherCell == vestibule.Id);
        var stairs = _w.Cell(s.CellId("stairs"));
        Assert.True(stairs.Structure.Source.Polygons.Count > 40, "stairs are drawn as steps");
        var slopes = stairs.Structure.Source.PhysicsPolygons.Where(p => Normal(stairs.Structure.Source, p) is var n && n.Z is > 0.7f and < 0.99f).ToList();
        Assert.Single(slopes); // one walkable ramp for physics
        var cellar = _w.Cell(s.CellId("cellar"));
        AssertBuried(cellar, SampleIds.Town, 0.3f);
        // The door sits where the street is smooth: flat level ground in front of it.
        var door = _w.Manifest.FindPlace("street.cottage-door")!.Point;
        Assert.Equal(1, block.Terrain.NormalAt(door.X, door.Y).Z, 5);
        // Visibly sloped ground under the cottage.
        var origin = building.Frame.Origin;
        Assert.True(block.Terrain.NormalAt(origin.X, origin.Y + 5).Z < 0.995f);
        Assert.True(block.Terrain.HeightAt(origin.X, origin.Y + 8) < origin.Z - 0.8f);
    }

    [Fact]
    public void The_inn_has_two_storeys_many_exits_and_three_rooms_in_a_line()
    {
        var s = _w.Structure("inn");
        Assert.True(s.Cells.Count >= 8);
        var cells = s.Cells.Select(c => _w.Cell(c.Id)).ToList();
        var exits = cells.SelectMany(c => c.Portals.Where(p => p.ExitsToOutside).Select(p => (Cell: c, Portal: p))).ToList();
        Assert.True(exits.Count >= 4, $"{exits.Count} exits");
        Assert.Contains(exits, e => e.Cell.Structure.PortalPolygons[e.Portal.PolygonIndex].Vertices.Min(v => v.Z) > 0.5f); // a window
        Assert.True(exits.Count(e => e.Cell.Structure.PortalPolygons[e.Portal.PolygonIndex].Vertices.Min(v => v.Z) < 0.01f) >= 2); // doors
        Assert.Contains(cells, c => c.Frame.Origin.Z >= Street + 3);
        Assert.Equal(exits.Count, _w.Block(SampleIds.Town).Buildings.Single(b => b.ModelId == SampleIds.InnShell).Portals.Count);

        // The view from room-1 runs through two doorways into room-3.
        var view = _w.Manifest.FindView("inn-two-doorways")!;
        var eye = view.Eye.Origin;
        float yaw = view.Yaw * MathF.PI / 180;
        var dir = new Vector3(MathF.Sin(yaw), MathF.Cos(yaw), 0);
        var path = new List<CellId>();
        for (float d = 0; d < 20; d += 0.05f)
        {
            var inside = cells.Where(c => c.PointInCell(eye + dir * d)).Select(c => c.Id).ToList();
            if (inside.Count != 1) continue; // outside, or on a doorway's plane (both cells hold it)
            if (path.Count == 0 || path[^1] != inside[0]) path.Add(inside[0]);
        }
        Assert.Equal([s.CellId("room-1"), s.CellId("room-2"), s.CellId("room-3")], path.Take(3).Select(c => c.Value));
        for (int i = 0; i + 1 < 3; i++)
        {
            var a = _w.Cell(path[i]);
            var portal = a.Portals.Single(p => p.OtherCell == path[i + 1]);
            var poly = a.Structure.PortalPolygons[portal.PolygonIndex];
            var local = a.Frame.GlobalToLocal(eye);
            var plane = poly.Plane;
            var localDir = a.Frame.GlobalToLocalVector(dir);
            float t = -plane.Distance(local) / Vector3.Dot(plane.Normal, localDir);
            var hit = local + localDir * t;
            var (lo, hi) = (poly.Vertices.Aggregate(Vector3.Min), poly.Vertices.Aggregate(Vector3.Max));
            Assert.True(Vector3.Min(Vector3.Max(hit, lo - new Vector3(1e-3f)), hi + new Vector3(1e-3f)) == hit, $"the sight line misses doorway {i} ({hit} not in {lo}..{hi})");
        }
    }

    [Fact]
    public void The_mansion_has_a_basement_below_the_terrain()
    {
        var s = _w.Structure("mansion");
        var block = _w.Block(SampleIds.Estate);
        Assert.Single(block.Buildings);
        var basement = _w.Cell(s.CellId("basement"));
        AssertBuried(basement, SampleIds.Estate, 0.3f);
        AssertBuried(_w.Cell(s.CellId("wine-cellar")), SampleIds.Estate, 0.3f);
        Assert.Contains(s.Cells.Select(c => _w.Cell(c.Id)), c => c.Frame.Origin.Z >= Street - 0.01f && c.Portals.Any(p => p.ExitsToOutside));
        Assert.Contains(basement.Id, Reachable(s.CellId("hall")));
    }

    [Fact]
    public void Terrain_is_walkable_continuous_across_seams_and_below_every_floor()
    {
        foreach (var id in SampleIds.OutdoorBlocks)
        {
            var t = _w.Block(id).Terrain;
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++)
                {
                    var (a, b) = t.CellTriangles(cx, cy);
                    Assert.True(a.Plane.Normal.Z >= 0.85f && b.Plane.Normal.Z >= 0.85f, $"0x{id:X4} cell ({cx}, {cy}) is steep");
                }
        }
        var town = _w.Block(SampleIds.Town).Terrain;
        var estate = _w.Block(SampleIds.Estate).Terrain;
        var north = _w.Block(SampleIds.NorthWest).Terrain;
        for (int v = 0; v < 9; v++)
        {
            Assert.Equal(town.VertexHeight(8, v), estate.VertexHeight(0, v));
            Assert.Equal(town.VertexHeight(v, 8), north.VertexHeight(v, 0));
        }
        Assert.Contains(_w.Block(SampleIds.NorthWest).Terrain.Heights.ToArray(), h => MathF.Abs(h - Street) > 2); // rolling, not flat

        foreach (var id in new[] { SampleIds.Town, SampleIds.Estate })
        {
            var block = _w.Block(id);
            foreach (var b in block.Buildings)
            {
                var verts = b.Model.Source.Vertices.Vertices.Select(v => v.Position).ToList();
                float floor = b.Frame.Origin.Z, bottom = verts.Min(v => v.Z);
                var world = verts.Select(v => b.Frame.LocalToGlobal(v)).ToList();
                // The whole shell stands in the land cell holding the building's origin.
                float x0 = b.LandCell.LandCellX * 24, y0 = b.LandCell.LandCellY * 24;
                Assert.All(world, p => Assert.True(p.X > x0 + 0.1f && p.X < x0 + 23.9f && p.Y > y0 + 0.1f && p.Y < y0 + 23.9f, $"building 0x{b.ModelId:X8} reaches out of its land cell at {p}"));
                // Terrain inside the footprint is at or below the floor; the foundation reaches below it along the walls.
                var lo = verts.Aggregate(Vector3.Min);
                var hi = verts.Aggregate(Vector3.Max);
                for (float u = 0; u <= 1; u += 0.05f)
                    for (float v = 0; v <= 1; v += 0.05f)
                    {
                        var p = b.Frame.LocalToGlobal(new Vector3(lo.X + (hi.X - lo.X) * u, lo.Y + (hi.Y - lo.Y) * v, 0));
                        float ground = block.Terrain.HeightAt(p.X, p.Y);
                        Assert.True(ground <= floor + 1e-3f, $"terrain {ground} above the floor {floor} of 0x{b.ModelId:X8} at {p}");
                        if (u == 0 || v == 0 || u > 0.99f || v > 0.99f)
                            Assert.True(ground > floor + bottom + 0.2f, $"the foundation of 0x{b.ModelId:X8} does not reach the ground at {p}");
                    }
            }
        }
    }

    [Fact]
    public void Every_door_has_clear_level_walkable_ground_in_front()
    {
        int doors = 0;
        foreach (var id in new[] { SampleIds.Town, SampleIds.Estate })
        {
            var block = _w.Block(id);
            foreach (var b in block.Buildings)
                foreach (var bp in b.Portals)
                {
                    var cell = _w.Cell(bp.OtherCell);
                    var portal = cell.Portals[bp.OtherPortalIndex];
                    Assert.True(portal.ExitsToOutside);
                    var poly = cell.Structure.PortalPolygons[portal.PolygonIndex];
                    if (poly.Vertices.Min(v => v.Z) > 0.01f) continue; // a window
                    doors++;
                    var centre = cell.Frame.LocalToGlobal(poly.Vertices.Aggregate(Vector3.Add) / poly.Vertices.Length);
                    var outward = -cell.Frame.LocalToGlobalVector(poly.Plane.Normal); // portals face into their cell
                    var side = new Vector3(-outward.Y, outward.X, 0);
                    float floor = cell.Frame.Origin.Z;
                    for (float d = 0.5f; d <= 5.3f; d += 0.4f)
                        for (float s = -0.8f; s <= 0.8f; s += 0.4f)
                        {
                            var p = centre + outward * d + side * s;
                            float ground = block.Terrain.HeightAt(p.X, p.Y);
                            Assert.True(ground <= floor + 0.01f && ground >= floor - 0.15f, $"ground {ground} in front of a door of 0x{b.ModelId:X8} at {p} (floor {floor})");
                            Assert.True(block.Terrain.NormalAt(p.X, p.Y).Z > 0.98f);
                            Assert.DoesNotContain(block.EnvCells, c => c.PointInCell(p with { Z = floor + 1 }));
                            foreach (var other in block.Buildings)
                            {
                                var local = other.Frame.GlobalToLocal(p with { Z = other.Frame.Origin.Z });
                                var verts = other.Model.Source.Vertices.Vertices.Select(v => v.Position).ToList();
                                var (lo, hi) = (verts.Aggregate(Vector3.Min), verts.Aggregate(Vector3.Max));
                                Assert.False(local.X > lo.X && local.X < hi.X && local.Y > lo.Y && local.Y < hi.Y, $"a door of 0x{b.ModelId:X8} faces building 0x{other.ModelId:X8} at {p}");
                            }
                        }
                }
        }
        Assert.Equal(6, doors); // cottage 1, inn 3, mansion 2
    }

    [Fact]
    public void The_body_setup_surfaces_and_textures_are_in_the_portal_dat()
    {
        var portal = _w.Source.Portal;
        var setup = portal.ReadRecord<Setup>(0x02000001);
        // The retail human's collision numbers.
        Assert.Equal(2, setup.Spheres.Count);
        Assert.Equal(new DatSphere(new Vector3(0, 0, 0.475f), 0.48f), setup.Spheres[0]);
        Assert.Equal(new DatSphere(new Vector3(0, 0, 1.35f), 0.48f), setup.Spheres[1]);
        Assert.Empty(setup.CylSpheres);
        Assert.Equal(0.6f, setup.StepUpHeight);
        Assert.Equal(1.5f, setup.StepDownHeight);
        Assert.Equal(1.835f, setup.Height);
        Assert.Equal(0.6788225f, setup.Radius);
        // A body of parts: drawing-only GfxObjs, default scales, a rest pose equal to the default placement.
        Assert.Equal(15, setup.Parts.Count);
        Assert.Equal(setup.Parts.Count, setup.DefaultScales.Count);
        var rest = setup.PlacementFrames.Single(p => p.Placement == 0x65).AnimationFrame;
        var standing = setup.PlacementFrames.Single(p => p.Placement == 0).AnimationFrame;
        Assert.Equal(standing.Frames, rest.Frames);
        Assert.Empty(rest.Hooks);
        foreach (var part in setup.Parts.Distinct())
        {
            var gfx = portal.ReadRecord<GfxObj>(part);
            Assert.Null(gfx.PhysicsBsp); // creatures collide by their spheres
            Assert.False(gfx.DrawingBsp!.IsLeaf);
        }
        var lowest = rest.Frames.Select((f, i) => f.Origin.Z + portal.ReadRecord<GfxObj>(setup.Parts[i]).Vertices.Vertices.Min(v => v.Position.Z)).Min();
        var highest = rest.Frames.Select((f, i) => f.Origin.Z + portal.ReadRecord<GfxObj>(setup.Parts[i]).Vertices.Vertices.Max(v => v.Position.Z)).Max();
        Assert.InRange(lowest, -0.01f, 0.01f); // feet on the ground
        Assert.InRange(highest, 1.75f, setup.Height); // the head within the height

        var used = new SortedSet<uint>();
        foreach (var b in _w.Content.Landblocks)
        {
            var block = _w.Block(b.Id);
            foreach (var c in block.EnvCells) used.UnionWith(c.SurfaceIds);
            foreach (var x in block.Buildings) used.UnionWith(x.Model.Source.Surfaces);
        }
        Assert.True(used.Count >= 10);
        var colours = new HashSet<(int, int, int)>();
        foreach (var id in used)
        {
            var surface = portal.ReadRecord<Surface>(id);
            Assert.True(surface.HasTexture, $"surface 0x{id:X8} has no texture");
            var texture = portal.ReadRecord<SurfaceTexture>(surface.OrigTextureId);
            var render = portal.ReadRecord<RenderSurface>(texture.RenderSurfaceIds[0]);
            var palette = TextureDecoder.RequiresPalette(render.Format) ? portal.ReadRecord<Palette>(render.DefaultPaletteId!.Value) : null;
            var image = TextureDecoder.Decode(render, palette, TextureDecodeOptions.For(surface));
            Assert.Equal(64, image.Width);
            Assert.Equal(64, image.Height);
            Assert.True(colours.Add(AverageColour(image)), $"surface 0x{id:X8} looks like another");
        }
        Assert.Equal(used.Count, colours.Count); // every surface looks different
    }

    [Fact]
    public void The_region_has_a_sky_by_time_of_day_whose_objects_are_in_the_portal_dat_and_its_closure()
    {
        var portal = _w.Source.Portal;
        var region = portal.ReadRecord<Region>(Region.DefaultId);
        Assert.True(region.PartsMask.HasFlag(RegionParts.HasSkyInfo));
        var day = Assert.Single(region.Sky!.DayGroups);
        // Keyframes round the whole day, in order, each with its own sky (fog) colour, none black.
        Assert.True(day.SkyTimes.Count >= 4, $"{day.SkyTimes.Count} keyframes");
        Assert.Equal(0f, day.SkyTimes[0].Begin);
        Assert.True(day.SkyTimes.Zip(day.SkyTimes.Skip(1)).All(p => p.First.Begin < p.Second.Begin && p.Second.Begin < 1), "keyframes in order within the day");
        Assert.Equal(day.SkyTimes.Count, day.SkyTimes.Select(t => t.WorldFogColor.Value).Distinct().Count());
        Assert.All(day.SkyTimes, t => Assert.True(Math.Max(t.WorldFogColor.R, Math.Max(t.WorldFogColor.G, t.WorldFogColor.B)) > 16, $"the sky at {t.Begin} is black"));
        // The sky objects (a sun by day, a moon by night) are drawable models in the dat, and go with the Region when
        // another world takes it (import openac --region).
        Assert.Equal(2, day.SkyObjects.Count);
        var closure = DatClosure.Of(portal, Region.DefaultId).Select(r => r.Id).ToHashSet();
        foreach (var o in day.SkyObjects)
        {
            var gfx = portal.ReadRecord<GfxObj>(o.DefaultGfxObjId);
            Assert.NotEmpty(gfx.Polygons);
            Assert.Contains(o.DefaultGfxObjId, closure);
            Assert.All(gfx.Surfaces, s => Assert.Contains(s, closure));
        }
        Assert.True(day.SkyObjects[0].BeginTime < 0.5f && 0.5f < day.SkyObjects[0].EndTime, "the sun is up at noon");
        Assert.True(day.SkyObjects[1].BeginTime > day.SkyObjects[1].EndTime, "the moon's window wraps past midnight");
    }

    [Fact]
    public void The_grid_option_adds_an_n_by_n_grid_in_its_own_landblock()
    {
        var dir = Path.Combine(Path.GetTempPath(), $"lintel-sample-grid-{Guid.NewGuid():N}");
        try
        {
            var manifest = SampleWorld.Build(dir, new SampleWorldOptions { GridSize = 4, CorridorLength = 2 });
            Assert.NotNull(manifest.FindPlace("grid.corner"));
            Assert.Equal(manifest.FindView("grid-middle")!.CellId, manifest.FindPlace("grid.middle")!.CellId);
            using var source = DatWorldSource.Open(dir);
            var graph = new CellGraph(source);
            var grid = graph.GetLandblock(SampleIds.Grid)!;
            Assert.Equal(16, grid.EnvCells.Count);
            Assert.Equal(2, graph.GetLandblock(SampleIds.Corridor)!.EnvCells.Count);
            Assert.Equal(_w.Block(SampleIds.Dungeon).EnvCells.Count, graph.GetLandblock(SampleIds.Dungeon)!.EnvCells.Count);
            var byPos = grid.EnvCells.ToDictionary(c => ((int)MathF.Floor(c.Frame.Origin.X / 4), (int)MathF.Floor(c.Frame.Origin.Y / 4)));
            foreach (var ((x, y), cell) in byPos)
            {
                var want = new[] { (x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1) }.Where(byPos.ContainsKey).Select(k => byPos[k].Id).OrderBy(i => i.Value);
                Assert.Equal(want, cell.Portals.Select(p => p.OtherCell).OrderBy(i => i.Value));
                Assert.False(cell.SeenOutside);
            }
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    private void AssertContains(string what, CellId id, Vector3 foot)
    {
        var cell = _w.Graph.GetVisible(id);
        Assert.True(cell != null, $"{what}: no cell {id}");
        var block = _w.Block(id.Landblock);
        if (cell is EnvCell env)
        {
            var p = foot + new Vector3(0, 0, 0.05f);
            Assert.True(env.PointInCell(p), $"{what}: {id} does not contain {p}");
            Assert.DoesNotContain(block.EnvCells, c => c != env && c.PointInCell(p));
            var (lo, _) = LocalBox(env);
            Assert.True(env.Frame.GlobalToLocal(foot).Z >= lo.Z - 1e-3f, $"{what}: foot below the floor");
        }
        else
        {
            var land = (LandCell)cell!;
            Assert.True(land.PointInCell(foot), $"{what}: {id} does not hold {foot}");
            Assert.DoesNotContain(block.EnvCells, c => c.PointInCell(foot + new Vector3(0, 0, 0.05f)));
            float ground = block.Terrain.HeightAt(foot.X, foot.Y);
            Assert.InRange(foot.Z, ground - 1e-3f, ground + 0.05f);
        }
    }

    private void AssertBuried(EnvCell cell, ushort landblock, float earth)
    {
        var t = _w.Block(landblock).Terrain;
        var (lo, hi) = LocalBox(cell);
        for (float u = 0; u <= 1; u += 0.1f)
            for (float v = 0; v <= 1; v += 0.1f)
            {
                var top = cell.Frame.LocalToGlobal(new Vector3(lo.X + (hi.X - lo.X) * u, lo.Y + (hi.Y - lo.Y) * v, hi.Z));
                Assert.True(top.Z < t.HeightAt(top.X, top.Y) - earth, $"{cell.Id}'s ceiling {top.Z} is not below the terrain {t.HeightAt(top.X, top.Y)} at {top}");
            }
    }

    private HashSet<CellId> Reachable(uint start)
    {
        var seen = new HashSet<CellId> { new(start) };
        var queue = new Queue<CellId>(seen);
        while (queue.Count > 0)
            foreach (var p in _w.Cell(queue.Dequeue()).Portals)
                if (!p.ExitsToOutside && seen.Add(p.OtherCell)) queue.Enqueue(p.OtherCell);
        return seen;
    }

    private static (Vector3 Lo, Vector3 Hi) LocalBox(EnvCell cell)
    {
        var verts = cell.Structure.Source.Vertices.Vertices.Select(v => v.Position).ToList();
        return (verts.Aggregate(Vector3.Min), verts.Aggregate(Vector3.Max));
    }

    private static (Vector3 Lo, Vector3 Hi) WorldBounds(EnvCell cell)
    {
        var (lo, hi) = LocalBox(cell);
        var corners = Enumerable.Range(0, 8).Select(i => cell.Frame.LocalToGlobal(new Vector3((i & 1) == 0 ? lo.X : hi.X, (i & 2) == 0 ? lo.Y : hi.Y, (i & 4) == 0 ? lo.Z : hi.Z))).ToList();
        return (corners.Aggregate(Vector3.Min) - new Vector3(0.01f), corners.Aggregate(Vector3.Max) + new Vector3(0.01f));
    }

    private static Vector3 Normal(CellStruct cs, Polygon poly)
    {
        var v = poly.VertexIds.Select(i => cs.Vertices.Find(i)!.Value.Position).ToArray();
        return Vector3.Normalize(Vector3.Cross(v[1] - v[0], v[2] - v[0]));
    }

    private static (int, int, int) AverageColour(RgbaImage image)
    {
        long r = 0, g = 0, b = 0;
        var px = image.Pixels;
        for (int i = 0; i < px.Length; i += 4)
        {
            r += px[i];
            g += px[i + 1];
            b += px[i + 2];
        }
        long n = px.Length / 4;
        return ((int)(r / n / 8), (int)(g / n / 8), (int)(b / n / 8));
    }

    private static float Lerp(float a, float b, Random rng) => a + (b - a) * (float)rng.NextDouble();
}
