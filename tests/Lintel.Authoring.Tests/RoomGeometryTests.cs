using System.Numerics;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class RoomGeometryTests
{
    [Fact]
    public void Box_room_faces_point_into_the_room_and_close_it_except_at_the_portals()
    {
        foreach (var s in Samples.All())
            foreach (var cell in s.Cells)
            {
                var cs = s.CellStructOf(cell);
                var pts = cs.Vertices.Vertices.Select(v => v.Position).ToList();
                Vector3 min = pts.Aggregate(Vector3.Min), max = pts.Aggregate(Vector3.Max), centre = (min + max) / 2;
                foreach (var p in cs.PhysicsPolygons.Concat(cs.Polygons.Where(p => !cs.PortalPolygonIds.Contains(p.Id))))
                {
                    var v = Evaluators.Vertices(cs.Vertices, p);
                    Assert.Equal(p.VertexIds.Length, p.PosUVIndices.Length);
                    Assert.Equal(0, p.SidesType);
                    if (!OnBoundary(v, min, max)) continue; // stair treads and ramps lie inside
                    Assert.True(Vector3.Dot(Evaluators.Normal(v), centre - v[0]) > 0, $"{s.Name} 0x{cell.Id:X8}: polygon {p.Id} faces away from the room");
                }
                foreach (var id in cs.PortalPolygonIds)
                {
                    var portal = cs.FindPolygon(id)!.Value;
                    Assert.Equal(1, portal.SidesType);
                    var v = Evaluators.Vertices(cs.Vertices, portal);
                    var mid = v.Aggregate(Vector3.Add) / v.Length;
                    var n = Evaluators.Normal(v);
                    // The portal is a hole: a short segment through its middle crosses no wall polygon.
                    foreach (var wall in cs.Polygons.Where(p => !cs.PortalPolygonIds.Contains(p.Id)))
                        Assert.False(Evaluators.SegmentHits(Evaluators.Vertices(cs.Vertices, wall), mid - n * 0.05f, mid + n * 0.05f), $"{s.Name}: drawing polygon {wall.Id} covers portal {id}");
                }
            }
    }

    private static bool OnBoundary(Vector3[] v, Vector3 min, Vector3 max)
    {
        for (int axis = 0; axis < 3; axis++)
        {
            float lo = axis == 0 ? min.X : axis == 1 ? min.Y : min.Z, hi = axis == 0 ? max.X : axis == 1 ? max.Y : max.Z;
            if (v.All(p => MathF.Abs((axis == 0 ? p.X : axis == 1 ? p.Y : p.Z) - lo) < 1e-4f) || v.All(p => MathF.Abs((axis == 0 ? p.X : axis == 1 ? p.Y : p.Z) - hi) < 1e-4f)) return true;
        }
        return false;
    }

    [Fact]
    public void Stairs_draw_steps_but_collide_with_one_walkable_ramp()
    {
        var s = Samples.StackedWithStairs();
        var cs = s.CellStructOf(s.Cell("stairs"));
        var up = cs.PhysicsPolygons.Select(p => Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p))).Where(n => n.Z > 0.1f).ToList();
        Assert.Single(up);
        Assert.InRange(up[0].Z, 0.66f, 0.999f);
        var treads = cs.Polygons.Count(p => Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p)).Z > 0.99f);
        Assert.Equal(16, treads); // 15 risers of 0.2 m: 16 treads including the two half-treads at the ends
        Assert.All(cs.Polygons.Concat(cs.PhysicsPolygons).Where(p => Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p)).Z > 0.1f), p => Assert.Equal(RoomSurfaces.StairsIndex, p.PosSurface));
        // The ramp meets the lower floor at the low end and the landing's floor at the high end.
        var ramp = cs.PhysicsPolygons.Single(p => Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p)).Z > 0.1f);
        var zs = Evaluators.Vertices(cs.Vertices, ramp).Select(v => Evaluators.ToLandblock(s.Cell("stairs"), v).Z).ToList();
        Assert.Equal(0, zs.Min(), 3);
        Assert.Equal(3, zs.Max(), 3);
    }

    [Fact]
    public void Ramps_draw_the_ramp_itself()
    {
        var b = new StructureBuilder("ramp", Samples.Landblock);
        var low = b.AddRoom("low", Samples.Box(0, 0, 0, 4, 4, 3));
        var ramp = b.AddRamp("ramp", Samples.Box(4, 0, 0, 12, 4, 5), Face.East, 2);
        var high = b.AddRoom("high", Samples.Box(12, 0, 2, 16, 4, 5));
        b.Connect(low, ramp, Opening.Full());
        b.Connect(ramp, high, Opening.Door());
        var s = b.Build();
        var cs = s.CellStructOf(s.Cell("ramp"));
        Assert.Single(cs.Polygons, p => Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p)).Z > 0.1f);
        var door = s.Cell("ramp").Portals[1];
        var poly = Evaluators.PortalPolygon(s, s.Cell("ramp"), 1);
        Assert.Equal(2, poly.Min(v => v.Z), 3);
        Assert.Equal(s.CellId("high") & 0xFFFF, door.OtherCellId);
    }

    [Fact]
    public void Windows_are_blocked_by_an_invisible_pane_doors_are_not()
    {
        var s = Samples.Cottage();
        var main = s.Cell("main");
        var cs = s.CellStructOf(main);
        int window = Array.FindIndex(main.Portals, p => p.ExitsToOutside);
        int door = Array.FindIndex(main.Portals, p => p.OtherCellId == (ushort)s.CellId("vestibule"));
        Assert.True(Crosses(cs, cs.FindPolygon(cs.PortalPolygonIds[window])!.Value), "the window has no pane");
        Assert.False(Crosses(cs, cs.FindPolygon(cs.PortalPolygonIds[door])!.Value), "the door is blocked");
    }

    private static bool Crosses(CellStruct cs, Polygon portal)
    {
        var v = Evaluators.Vertices(cs.Vertices, portal);
        var mid = v.Aggregate(Vector3.Add) / v.Length;
        var n = Evaluators.Normal(v);
        return cs.PhysicsPolygons.Any(p => Evaluators.SegmentHits(Evaluators.Vertices(cs.Vertices, p), mid - n * 0.1f, mid + n * 0.1f));
    }

    [Fact]
    public void Surfaces_follow_the_fixed_slots()
    {
        var s = Samples.Row();
        var cell = s.Cells[0];
        Assert.Equal(new ushort[] { 0x0100, 0x0101, 0x0102, 0x0103 }, cell.Surfaces);
        var cs = s.CellStructOf(cell);
        foreach (var p in cs.Polygons.Where(p => !cs.PortalPolygonIds.Contains(p.Id)))
        {
            var n = Evaluators.Normal(Evaluators.Vertices(cs.Vertices, p));
            short want = n.Z > 0.5f ? RoomSurfaces.FloorIndex : n.Z < -0.5f ? RoomSurfaces.CeilingIndex : RoomSurfaces.WallIndex;
            Assert.Equal(want, p.PosSurface);
        }
    }

    [Fact]
    public void Identical_rooms_share_one_cell_struct_and_far_rooms_keep_small_local_coordinates()
    {
        var corridor = Samples.Corridor(40, x0: 1000);
        Assert.True(corridor.Environment.CellStructs.Count <= 4, $"{corridor.Environment.CellStructs.Count} cell structs");
        var far = corridor.Cells[^1];
        Assert.True(far.Position.Origin.X > 1000);
        Assert.All(corridor.CellStructOf(far).Vertices.Vertices, v => Assert.True(v.Position.Length() < 5));
    }
}
