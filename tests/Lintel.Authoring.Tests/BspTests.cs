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
            var rng = new Random(env.Portals.Count);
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
}
