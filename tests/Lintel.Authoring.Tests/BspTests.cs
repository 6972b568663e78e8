using System.Numerics;
using CsCheck;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class BspTests
{
    private static IEnumerable<(string Name, CellStruct Struct)> AllStructs() =>
        Samples.All().SelectMany(s => s.Environment.CellStructs.Select(cs => ($"{s.Name}/{cs.Id}", cs)));

    [Fact]
    public void Cell_bsp_is_a_positive_chain_of_inward_planes_ending_in_a_leaf()
    {
        foreach (var (name, cs) in AllStructs())
        {
            var node = cs.CellBsp;
            int planes = 0;
            while (!node.IsLeaf)
            {
                Assert.Equal(BspTag.BPnn, node.Tag);
                Assert.Null(node.NegativeChild);
                planes++;
                node = node.PositiveChild!;
            }
            Assert.Equal(6, planes);
            foreach (var v in cs.Vertices.Vertices)
                Assert.True(Evaluators.PointInCell(cs.CellBsp, v.Position), $"{name}: vertex {v.Position} outside its own cell");
        }
    }

    [Fact]
    public void Cell_bsp_contains_exactly_the_points_of_the_hull()
    {
        var rng = new Random(7);
        foreach (var (name, cs) in AllStructs())
        {
            var pts = cs.Vertices.Vertices.Select(v => v.Position).ToList();
            Vector3 min = pts.Aggregate(Vector3.Min), max = pts.Aggregate(Vector3.Max), size = max - min;
            for (int i = 0; i < 2000; i++)
            {
                var p = min - size * 0.25f + new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()) * size * 1.5f;
                bool inside = p.X >= min.X && p.Y >= min.Y && p.Z >= min.Z && p.X <= max.X && p.Y <= max.Y && p.Z <= max.Z;
                bool clearlyOutside = p.X < min.X - 0.01f || p.Y < min.Y - 0.01f || p.Z < min.Z - 0.01f || p.X > max.X + 0.01f || p.Y > max.Y + 0.01f || p.Z > max.Z + 0.01f;
                bool bsp = Evaluators.PointInCell(cs.CellBsp, p);
                if (inside) Assert.True(bsp, $"{name}: {p} is inside the hull but the cell BSP says outside");
                if (clearlyOutside) Assert.False(bsp, $"{name}: {p} is outside the hull but the cell BSP says inside");
            }
        }
    }

    [Fact]
    public void Cell_bsp_property_over_random_rooms() =>
        RandomRooms.Room.Sample(s =>
        {
            var env = s.Cells[0];
            var cs = s.CellStructOf(env);
            var pts = cs.Vertices.Vertices.Select(v => v.Position).ToList();
            Vector3 min = pts.Aggregate(Vector3.Min), max = pts.Aggregate(Vector3.Max);
            var rng = new Random(env.Portals.Length);
            for (int i = 0; i < 200; i++)
            {
                var inside = min + new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()) * (max - min);
                Assert.True(Evaluators.PointInCell(cs.CellBsp, inside));
                var outside = inside + RayWorld.RandomDirection(rng) * (max - min).Length();
                Assert.False(Evaluators.PointInCell(cs.CellBsp, outside));
            }
        }, iter: 60);

    /// <summary>Every physics polygon sits in some leaf, every sphere holds its subtree, and retail's descent finds a touched polygon.</summary>
    private static void CheckPhysicsTree(BspNode root, List<Polygon> polygons, VertexArray vertices, Random rng, string name)
    {
        var leaves = Evaluators.Nodes(root).Where(n => n.IsLeaf).ToList();
        var inLeaves = leaves.SelectMany(l => l.PolygonIds).ToHashSet();
        foreach (var p in polygons) Assert.True(inLeaves.Contains(p.Id), $"{name}: physics polygon {p.Id} is in no leaf");
        Assert.All(leaves, l => Assert.Equal(0, l.Solid));
        Assert.Equal(Enumerable.Range(0, leaves.Count), leaves.Select(l => l.LeafIndex));
        foreach (var node in Evaluators.Nodes(root))
        {
            Assert.Equal(node.IsLeaf ? false : true, node.PositiveChild != null);
            foreach (var id in Evaluators.SubtreePolygons(node))
                foreach (var v in Evaluators.Vertices(vertices, polygons.First(p => p.Id == id)))
                    Assert.True(Vector3.Distance(v, node.BoundingSphere.Center) <= node.BoundingSphere.Radius, $"{name}: node sphere misses a vertex of polygon {id}");
        }
        foreach (var p in polygons)
        {
            var v = Evaluators.Vertices(vertices, p);
            for (int k = 0; k < 10; k++)
            {
                // A random point on the polygon, and a sphere touching it from the front.
                float a = rng.NextSingle(), b = rng.NextSingle() * (1 - a);
                var onPoly = v[0] + (v[1] - v[0]) * a + (v[2] - v[0]) * b;
                float r = 0.1f + rng.NextSingle() * 0.5f;
                var centre = onPoly + Evaluators.Normal(v) * (r * 0.5f);
                var found = new HashSet<ushort>();
                Evaluators.SphereLeaves(root, centre, r, found);
                Assert.True(found.Contains(p.Id), $"{name}: a sphere touching physics polygon {p.Id} never reaches a leaf holding it");
            }
        }
    }

    [Fact]
    public void Physics_bsp_of_every_sample_cell_and_shell()
    {
        var rng = new Random(11);
        foreach (var (name, cs) in AllStructs()) CheckPhysicsTree(cs.PhysicsBsp, cs.PhysicsPolygons, cs.Vertices, rng, name);
        var shell = Samples.Cottage().Shell!;
        CheckPhysicsTree(shell.PhysicsBsp!, shell.PhysicsPolygons, shell.Vertices, rng, "shell");
        Assert.Contains(Evaluators.Nodes(shell.PhysicsBsp!), n => !n.IsLeaf);
    }

    [Fact]
    public void Physics_bsp_property_over_random_rooms_and_openings() =>
        RandomRooms.Room.Sample(s =>
        {
            var cs = s.CellStructOf(s.Cells[0]);
            CheckPhysicsTree(cs.PhysicsBsp, cs.PhysicsPolygons, cs.Vertices, new Random(cs.PhysicsPolygons.Count), "random room");
        }, iter: 60);

    private static void CheckDrawingTree(BspNode root, List<Polygon> polygons, IReadOnlyList<ushort> portalIds, VertexArray vertices, string name)
    {
        var nodes = Evaluators.Nodes(root).ToList();
        var listed = nodes.SelectMany(n => n.PolygonIds).ToHashSet();
        var refs = nodes.Where(n => n.IsPortal).SelectMany(n => n.Portals).ToList();
        foreach (var p in polygons.Where(p => !portalIds.Contains(p.Id)))
            Assert.True(listed.Contains(p.Id), $"{name}: drawing polygon {p.Id} is on no node");
        Assert.DoesNotContain(listed, portalIds.Contains);
        for (int i = 0; i < portalIds.Count; i++)
            Assert.Contains(new BspPortalRef(portalIds[i], (ushort)i), refs);
        foreach (var n in nodes.Where(n => !n.IsLeaf))
        {
            Assert.Equal(BspTag.HasPositiveChild(n.Tag), n.PositiveChild != null);
            Assert.Equal(BspTag.HasNegativeChild(n.Tag), n.NegativeChild != null);
            // In-plane polygons really are in the node's plane.
            foreach (var id in n.PolygonIds.Concat(n.Portals.Select(r => r.PolygonId)))
                foreach (var v in Evaluators.Vertices(vertices, polygons.First(p => p.Id == id)))
                    Assert.True(MathF.Abs(Evaluators.Distance(n.SplittingPlane, v)) < 1e-3f, $"{name}: polygon {id} is not in its node's plane");
            foreach (var id in Evaluators.SubtreePolygons(n).Concat(Evaluators.Nodes(n).SelectMany(x => x.Portals.Select(r => r.PolygonId))))
                foreach (var v in Evaluators.Vertices(vertices, polygons.First(p => p.Id == id)))
                    Assert.True(Vector3.Distance(v, n.BoundingSphere.Center) <= n.BoundingSphere.Radius);
        }
    }

    [Fact]
    public void Drawing_bsp_holds_every_polygon_and_every_portal_in_a_port_node()
    {
        foreach (var (name, cs) in AllStructs()) CheckDrawingTree(cs.DrawingBsp!, cs.Polygons, cs.PortalPolygonIds, cs.Vertices, name);
        RandomRooms.Room.Sample(s =>
        {
            var cs = s.CellStructOf(s.Cells[0]);
            CheckDrawingTree(cs.DrawingBsp!, cs.Polygons, cs.PortalPolygonIds, cs.Vertices, "random room");
        }, iter: 40);
    }

    /// <summary>Retail never writes a leaf root, and physics roots always have both children (readers recurse into both unchecked).</summary>
    private static void AssertRetailRoot(BspNode root, BspTreeKind kind, string name)
    {
        Assert.False(root.IsLeaf, $"{name}: {kind} BSP has a leaf root");
        if (kind == BspTreeKind.Physics)
        {
            Assert.Equal(BspTag.BPnN, root.Tag);
            Assert.NotNull(root.PositiveChild);
            Assert.NotNull(root.NegativeChild);
        }
    }

    [Fact]
    public void Every_tree_the_authoring_writes_has_an_internal_root()
    {
        foreach (var (name, cs) in AllStructs())
        {
            AssertRetailRoot(cs.CellBsp, BspTreeKind.Cell, name);
            AssertRetailRoot(cs.PhysicsBsp, BspTreeKind.Physics, name);
            AssertRetailRoot(cs.DrawingBsp!, BspTreeKind.Drawing, name);
        }
        var shell = Samples.Cottage().Shell!;
        AssertRetailRoot(shell.PhysicsBsp!, BspTreeKind.Physics, "shell");
        AssertRetailRoot(shell.DrawingBsp!, BspTreeKind.Drawing, "shell");
        RandomRooms.Room.Sample(s =>
        {
            var cs = s.CellStructOf(s.Cells[0]);
            AssertRetailRoot(cs.PhysicsBsp, BspTreeKind.Physics, "random room");
            AssertRetailRoot(cs.DrawingBsp!, BspTreeKind.Drawing, "random room");
        }, iter: 40);
    }

    [Fact]
    public void A_small_room_is_retails_convex_chain_with_the_polygons_in_a_non_solid_leaf_behind_every_plane()
    {
        // A plain six-face room: few enough polygons for one leaf, which retail never leaves at the root.
        var b = new StructureBuilder("box", 0xA9B4, 0x0100, 0x0D000200, Placement.At(new Vector3(50, 50, 10)));
        b.AddRoom("room", Samples.Box(0, 0, 0, 4, 4, 3));
        var built = b.Build();
        var cs = built.Environment.CellStructs[0];
        Assert.True(cs.PhysicsPolygons.Count <= new PhysicsBspOptions().MaxLeafPolygons);
        var node = cs.PhysicsBsp;
        int planes = 0;
        while (!node.IsLeaf)
        {
            Assert.Equal(BspTag.BPnN, node.Tag);
            Assert.True(node.PositiveChild!.IsLeaf);
            Assert.Empty(node.PositiveChild.PolygonIds); // the outside
            Assert.Equal(planes, node.PositiveChild.LeafIndex); // pre-order numbering: the root's outside leaf is 0
            // The room's middle lies behind every plane (planes point out of the room).
            var mid = new Vector3(0, 0, 1.5f); // cell frame: the middle of the floor rectangle
            Assert.True(Evaluators.Distance(node.SplittingPlane, mid) < 0);
            planes++;
            node = node.NegativeChild!;
        }
        Assert.Equal(6, planes);
        Assert.Equal(0, node.Solid);
        Assert.Equal(cs.PhysicsPolygons.Select(p => p.Id).Order(), node.PolygonIds);
        CheckPhysicsTree(cs.PhysicsBsp, cs.PhysicsPolygons, cs.Vertices, new Random(3), "box room");
    }

    [Fact]
    public void A_prop_is_a_convex_chain_ending_in_a_solid_leaf_with_its_faces()
    {
        var prop = Props.Box(0x01000B10, new Box3(new Vector3(-0.5f, -0.5f, 0), new Vector3(0.5f, 0.5f, 2)), 0x08000100);
        var node = prop.PhysicsBsp!;
        AssertRetailRoot(node, BspTreeKind.Physics, "prop");
        AssertRetailRoot(prop.DrawingBsp!, BspTreeKind.Drawing, "prop");
        int planes = 0;
        while (!node.IsLeaf)
        {
            Assert.Empty(node.PositiveChild!.PolygonIds);
            Assert.Equal(0, node.PositiveChild.Solid);
            Assert.True(Evaluators.Distance(node.SplittingPlane, new Vector3(0, 0, 1)) < 0); // the inside is behind
            planes++;
            node = node.NegativeChild!;
        }
        Assert.Equal(6, planes);
        Assert.Equal(1, node.Solid); // retail: a solid object's polygons live in solid leaves
        Assert.Equal(6, node.PolygonIds.Length);
        var leaves = Evaluators.Nodes(prop.PhysicsBsp!).Where(n => n.IsLeaf).ToList();
        Assert.Equal(Enumerable.Range(0, leaves.Count), leaves.Select(l => l.LeafIndex));
        foreach (var p in prop.PhysicsPolygons)
        {
            var v = Evaluators.Vertices(prop.Vertices, p);
            var centre = (v[0] + v[2]) * 0.5f + Evaluators.Normal(v) * 0.2f;
            var found = new HashSet<ushort>();
            Evaluators.SphereLeaves(prop.PhysicsBsp!, centre, 0.4f, found);
            Assert.Contains(p.Id, found);
        }
    }

    [Fact]
    public void An_empty_polygon_set_is_an_argument_error_not_a_leaf_root()
    {
        Assert.Throws<ArgumentException>(() => PhysicsBspBuilder.Build([]));
        Assert.Throws<ArgumentException>(() => DrawingBspBuilder.Build([], []));
    }
}
