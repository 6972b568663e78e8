using System.Numerics;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class BuildingTests
{
    private static readonly BuiltStructure Cottage = Samples.Cottage();

    private static GfxObj Shell => Cottage.Shell!;

    /// <summary>The cell's exit portal polygon, in structure space (the shell's local space).</summary>
    private static Vector3[] ExitInStructureSpace(string room, int buildingPortal)
    {
        var cell = Cottage.Cell(room);
        var bp = Cottage.Building!.Portals[buildingPortal];
        var frame = Cottage.Building.Frame;
        return [.. Evaluators.PortalPolygon(Cottage, cell, bp.OtherPortalId).Select(v => Vector3.Transform(v - frame.Origin, Quaternion.Conjugate(frame.Orientation)))];
    }

    private static bool PhysicsHit(Vector3 a, Vector3 b) =>
        Shell.PhysicsPolygons.Any(p => Evaluators.SegmentHits(Evaluators.Vertices(Shell.Vertices, p), a, b));

    [Fact]
    public void The_door_is_open_in_the_shell_physics_and_the_wall_beside_it_is_not()
    {
        var exit = ExitInStructureSpace("vestibule", 0);
        var mid = exit.Aggregate(Vector3.Add) / exit.Length;
        var outward = -Vector3.UnitY; // the vestibule's door is in its south wall
        Assert.False(PhysicsHit(mid + outward * 1.5f, mid - outward * 0.5f), "a ray through the door centre hits the shell");
        Assert.False(PhysicsHit(mid + outward * 1.5f + new Vector3(0.5f, 0, 0.9f), mid - outward * 0.5f + new Vector3(0.5f, 0, 0.9f)));
        Assert.True(PhysicsHit(mid + outward * 1.5f + new Vector3(2.5f, 0, 0), mid - outward * 0.5f + new Vector3(2.5f, 0, 0)), "the wall beside the door is open");
        Assert.True(PhysicsHit(mid + outward * 1.5f + new Vector3(0, 0, 1.5f), mid - outward * 0.5f + new Vector3(0, 0, 1.5f)), "the wall above the door is open");
    }

    [Fact]
    public void The_window_is_blocked_by_a_pane_but_is_a_portal()
    {
        var exit = ExitInStructureSpace("main", 1);
        var mid = exit.Aggregate(Vector3.Add) / exit.Length;
        Assert.True(PhysicsHit(mid - Vector3.UnitX * 1.5f, mid + Vector3.UnitX * 0.5f));
    }

    [Fact]
    public void Port_nodes_reference_the_door_and_window_polygons()
    {
        var ports = Evaluators.Nodes(Shell.DrawingBsp!).Where(n => n.IsPortal).ToList();
        var refs = ports.SelectMany(n => n.Portals).OrderBy(r => r.PortalIndex).ToList();
        Assert.Equal(2, refs.Count);
        Assert.Equal(new ushort[] { 0, 1 }, refs.Select(r => r.PortalIndex));
        Assert.All(ports, n => Assert.True(n.PositiveChild != null && n.NegativeChild != null));
        for (int k = 0; k < 2; k++)
        {
            var poly = Shell.FindPolygon(refs[k].PolygonId)!.Value;
            var v = Evaluators.Vertices(Shell.Vertices, poly);
            var exit = ExitInStructureSpace(k == 0 ? "vestibule" : "main", k);
            var n = Evaluators.Normal(exit);
            // The shell's opening is the cell's exit pushed out through the wall thickness.
            Assert.All(exit, e => Assert.Contains(v, w => Vector3.Distance(w, e + Vector3.Dot(w - e, n) * n) < 1e-3f));
            Assert.All(v, w => Assert.InRange(MathF.Abs(Vector3.Dot(w - exit[0], n)), 0.29f, 0.31f));
            var port = ports.Single(p => p.Portals.Contains(refs[k]));
            Assert.All(v, w => Assert.True(MathF.Abs(Evaluators.Distance(port.SplittingPlane, w)) < 1e-3f));
        }
    }

    [Fact]
    public void Build_info_places_the_shell_and_lists_the_exits()
    {
        var b = Cottage.Building!;
        Assert.Equal(0x01000A00u, b.ModelId);
        Assert.Equal(Shell.Id, b.ModelId);
        Assert.Equal(GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing, Shell.Flags);
        Assert.Equal(ShellSurfaces.Default.Wall, Shell.Surfaces[ShellSurfaces.WallIndex]);
        Assert.True(b.NumLeaves > 0);
        Assert.Equal(new Vector3(96, 90, 40), b.Frame.Origin);
        // Everything the shell wraps is inside it: the above-ground cells' vertices lie within the shell's physics sphere.
        var sphere = Shell.PhysicsBsp!.BoundingSphere;
        foreach (var name in new[] { "vestibule", "main" })
        {
            var cell = Cottage.Cell(name);
            foreach (var v in Cottage.CellStructOf(cell).Vertices.Vertices)
            {
                var local = Vector3.Transform(Evaluators.ToLandblock(cell, v.Position) - b.Frame.Origin, Quaternion.Conjugate(b.Frame.Orientation));
                Assert.True(Vector3.Distance(local, sphere.Center) <= sphere.Radius);
            }
        }
    }

    [Fact]
    public void Shell_faces_point_outwards()
    {
        var centre = Shell.SortCenter;
        foreach (var p in Shell.Polygons.Where(p => p.SidesType == 0))
        {
            var v = Evaluators.Vertices(Shell.Vertices, p);
            var n = Evaluators.Normal(v);
            var mid = v.Aggregate(Vector3.Add) / v.Length;
            bool reveal = p.PosSurface == ShellSurfaces.TrimIndex;
            if (!reveal) Assert.True(Vector3.Dot(n, mid - centre) > 0, $"shell polygon {p.Id} faces inwards");
        }
    }

    [Fact]
    public void Cellars_below_the_ground_stay_outside_the_shell()
    {
        var sphere = Shell.PhysicsBsp!.BoundingSphere;
        var cellar = Cottage.Cell("cellar");
        var b = Cottage.Building!;
        var far = Cottage.CellStructOf(cellar).Vertices.Vertices
            .Select(v => Vector3.Transform(Evaluators.ToLandblock(cellar, v.Position) - b.Frame.Origin, Quaternion.Conjugate(b.Frame.Orientation)))
            .Max(v => v.X);
        Assert.True(far > Shell.Vertices.Vertices.Max(v => v.Position.X));
        Assert.True(sphere.Radius > 0);
    }
}
