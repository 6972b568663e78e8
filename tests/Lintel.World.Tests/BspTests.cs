using System.Numerics;
using CsCheck;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World.Bsp;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>Generators and a deterministic CsCheck runner shared by the BSP and polygon tests.</summary>
internal static class BspProp
{
    /// <summary>Uniform in [a, b) (CsCheck's ranged float generator is biased towards the ends and zero).</summary>
    public static Gen<float> Uniform(float a, float b) => Gen.Float.Unit.Select(u => a + (b - a) * u);

    public static Gen<Vector3> Vec(float a, float b) => Gen.Select(Uniform(a, b), Uniform(a, b), Uniform(a, b), (x, y, z) => new Vector3(x, y, z));

    public static readonly Gen<Vector3> UnitVector =
        Vec(-1, 1).Where(v => v.LengthSquared() is > 0.01f and <= 1f).Select(Vector3.Normalize);

    /// <summary>
    /// Runs <paramref name="check"/> on <paramref name="iter"/> values drawn from one PCG stream seeded with
    /// <paramref name="seed"/>, so a run is reproducible. On a failure CsCheck is re-run from the failing value's seed
    /// (it shrinks and reports a seed for <c>Sample(seed: …)</c>).
    /// </summary>
    public static void ForAll<T>(Gen<T> gen, ulong seed, int iter, Action<T> check)
    {
        var pcg = new PCG(11, seed);
        for (int i = 0; i < iter; i++)
        {
            string valueSeed = pcg.ToString();
            var value = gen.Generate(pcg, null!, out _);
            try
            {
                check(value);
            }
            catch (Exception)
            {
                gen.Sample(check, seed: valueSeed, iter: 2000, threads: 1);
                throw;
            }
        }
    }
}

/// <summary>Builds dat BSP trees and meshes for the tests (there is no authoring code for BSPs yet).</summary>
internal static class BspGeometry
{
    public static DatPlane ToDat(Plane p) => new(p.Normal, p.D);

    public static DatSphere Bound(IEnumerable<Vector3> points)
    {
        var list = points.ToList();
        if (list.Count == 0) return new DatSphere(Vector3.Zero, 0);
        var c = Vector3.Zero;
        foreach (var p in list) c += p;
        c /= list.Count;
        float r = 0;
        foreach (var p in list) r = MathF.Max(r, Vector3.Distance(p, c));
        return new DatSphere(c, r + 1e-3f);
    }

    /// <summary>Inward-facing half-spaces of an axis-aligned box (N·p + D ≥ 0 inside).</summary>
    public static Plane[] BoxPlanes(Vector3 min, Vector3 max) =>
    [
        new(Vector3.UnitX, -min.X), new(-Vector3.UnitX, max.X),
        new(Vector3.UnitY, -min.Y), new(-Vector3.UnitY, max.Y),
        new(Vector3.UnitZ, -min.Z), new(-Vector3.UnitZ, max.Z),
    ];

    public static BspNode Leaf() => new() { Tag = BspTag.LEAF };

    /// <summary>
    /// A cell BSP that is a positive chain of the given planes. <paramref name="leafTerminated"/>: the last node has a
    /// LEAF positive child; otherwise it stores only a negative child. With <paramref name="junk"/> every node also gets
    /// a random negative subtree, which the containment queries must ignore.
    /// </summary>
    public static BspNode CellChain(IReadOnlyList<Plane> planes, bool leafTerminated, Random? junk = null)
    {
        if (planes.Count == 0) return Leaf();
        BspNode? next = null;
        for (int i = planes.Count - 1; i >= 0; i--)
        {
            var node = new BspNode { SplittingPlane = ToDat(planes[i]) };
            bool last = next == null;
            if (last && !leafTerminated)
            {
                node.Tag = BspTag.BpnN;
                node.NegativeChild = junk != null ? JunkTree(junk, 2) : Leaf();
            }
            else
            {
                node.PositiveChild = next ?? Leaf();
                if (junk != null)
                {
                    node.Tag = junk.Next(2) == 0 ? BspTag.BPnN : BspTag.BPIN;
                    node.NegativeChild = JunkTree(junk, 2);
                }
                else
                {
                    node.Tag = i % 2 == 0 ? BspTag.BPnn : BspTag.BPIn; // the I/n letter changes nothing
                }
            }
            next = node;
        }
        return next!;
    }

    private static BspNode JunkTree(Random rng, int depth)
    {
        if (depth == 0 || rng.Next(3) == 0) return Leaf();
        var n = Vector3.Normalize(new Vector3(rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f) + new Vector3(0, 0, 1e-3f));
        return new BspNode
        {
            Tag = BspTag.BPnN,
            SplittingPlane = new DatPlane(n, rng.NextSingle() * 4 - 2),
            PositiveChild = JunkTree(rng, depth - 1),
            NegativeChild = JunkTree(rng, depth - 1),
        };
    }

    /// <summary>Corners in cyclic order, reversed if needed so the retail plane normal points along <paramref name="normal"/>.</summary>
    public static Vector3[] Face(Vector3 normal, params Vector3[] corners)
    {
        if (Vector3.Dot(Plane.FromPolygon(corners).Normal, normal) < 0) Array.Reverse(corners);
        return corners;
    }

    /// <summary>The six faces of a box, normals inward (a room) or outward (a solid block).</summary>
    public static List<Vector3[]> BoxFaces(Vector3 min, Vector3 max, bool inward)
    {
        var faces = new List<Vector3[]>();
        for (int axis = 0; axis < 3; axis++)
        {
            int b = (axis + 1) % 3, c = (axis + 2) % 3;
            for (int side = 0; side < 2; side++)
            {
                float at = side == 0 ? Get(min, axis) : Get(max, axis);
                var corners = new Vector3[4];
                float[][] uv = [[Get(min, b), Get(min, c)], [Get(max, b), Get(min, c)], [Get(max, b), Get(max, c)], [Get(min, b), Get(max, c)]];
                for (int k = 0; k < 4; k++)
                {
                    var p = new float[3];
                    p[axis] = at;
                    p[b] = uv[k][0];
                    p[c] = uv[k][1];
                    corners[k] = new Vector3(p[0], p[1], p[2]);
                }
                var n = new float[3];
                n[axis] = (side == 0) == inward ? 1 : -1;
                faces.Add(Face(new Vector3(n[0], n[1], n[2]), corners));
            }
        }
        return faces;
    }

    private static float Get(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    /// <summary>A vertex array and physics polygon list under construction.</summary>
    public sealed class Mesh
    {
        public VertexArray Vertices { get; } = new();
        public List<Polygon> Polygons { get; } = [];

        public ushort Add(Vector3[] corners, int sidesType = Polygon.SidesLandblock)
        {
            var ids = new List<ushort>();
            foreach (var c in corners)
            {
                var id = (ushort)Vertices.Vertices.Count;
                Vertices.Vertices.Add(new SWVertex { Id = id, Position = c });
                ids.Add(id);
            }
            var pid = (ushort)Polygons.Count;
            Polygons.Add(new Polygon { Id = pid, SidesType = sidesType, Stippling = Polygon.StipplingNoPos, VertexIds = [.. ids] });
            return pid;
        }

        public Vector3[] Corners(ushort id) => [.. Polygons[id].VertexIds.Select(v => Vertices.Vertices[v].Position)];

        public Plane PlaneOf(ushort id) => Plane.FromPolygon(Corners(id));

        public DatSphere Bound(IEnumerable<ushort> ids) => BspGeometry.Bound(ids.SelectMany(Corners));
    }

    public static BspNode PhysicsLeaf(Mesh mesh, IReadOnlyList<ushort> polygons, bool solid, DatSphere? sphere = null) => new()
    {
        Tag = BspTag.LEAF,
        Solid = solid ? 1 : 0,
        BoundingSphere = sphere ?? mesh.Bound(polygons),
        PolygonIds = [.. polygons],
    };

    /// <summary>
    /// A box room the way retail shapes a convex cell: a positive chain over the six inward wall planes; each node's
    /// negative child is a Solid leaf holding that wall, the chain ends in the open interior leaf holding all six.
    /// Every internal node carries the room's bounding sphere.
    /// </summary>
    public static (Mesh Mesh, BspNode Root, ushort[] Walls) ChainRoom(Vector3 min, Vector3 max)
    {
        var mesh = new Mesh();
        var walls = BoxFaces(min, max, inward: true).Select(f => mesh.Add(f)).ToArray();
        var roomSphere = mesh.Bound(walls);
        BspNode next = PhysicsLeaf(mesh, walls, solid: false, roomSphere);
        for (int k = walls.Length - 1; k >= 0; k--)
        {
            next = new BspNode
            {
                Tag = BspTag.BPnN,
                SplittingPlane = ToDat(mesh.PlaneOf(walls[k])),
                PositiveChild = next,
                NegativeChild = PhysicsLeaf(mesh, [walls[k]], solid: true),
                BoundingSphere = roomSphere,
            };
        }
        return (mesh, next, walls);
    }

    /// <summary>
    /// A generic physics BSP over the mesh's polygons: split by polygon planes (each plane used once per path);
    /// polygons on one side go to that child, straddling or coplanar ones to both; leaves are not solid.
    /// </summary>
    public static BspNode LeafyTree(Mesh mesh)
    {
        var all = Enumerable.Range(0, mesh.Polygons.Count).Select(i => (ushort)i).ToList();
        return Build(mesh, all, []);
    }

    private static BspNode Build(Mesh mesh, List<ushort> polys, HashSet<ushort> used)
    {
        foreach (var candidate in polys)
        {
            if (used.Contains(candidate)) continue;
            var plane = mesh.PlaneOf(candidate);
            var pos = new List<ushort>();
            var neg = new List<ushort>();
            foreach (var p in polys)
            {
                float lo = float.MaxValue, hi = float.MinValue;
                foreach (var v in mesh.Corners(p))
                {
                    float d = plane.Distance(v);
                    lo = MathF.Min(lo, d);
                    hi = MathF.Max(hi, d);
                }
                bool coplanar = MathF.Abs(lo) < 1e-4f && MathF.Abs(hi) < 1e-4f;
                if (coplanar || lo >= 0 || !(hi <= 0)) pos.Add(p);
                if (coplanar || hi <= 0 || !(lo >= 0)) neg.Add(p);
            }
            var next = new HashSet<ushort>(used) { candidate };
            if (pos.Count == polys.Count && neg.Count == polys.Count) { used = next; continue; }
            if (polys.Count <= 1) break;
            return new BspNode
            {
                Tag = BspTag.BPnN,
                SplittingPlane = ToDat(plane),
                PositiveChild = Build(mesh, pos, next),
                NegativeChild = Build(mesh, neg, next),
                BoundingSphere = mesh.Bound(polys),
            };
        }
        return PhysicsLeaf(mesh, polys, solid: false);
    }

    /// <summary>A room with a block standing in it, a ramp, and a free-floating two-sided triangle.</summary>
    public static Mesh Scene()
    {
        var mesh = new Mesh();
        foreach (var f in BoxFaces(new Vector3(0, 0, 0), new Vector3(10, 8, 4), inward: true)) mesh.Add(f);
        foreach (var f in BoxFaces(new Vector3(6, 1, 0), new Vector3(8, 3, 2), inward: false)) mesh.Add(f);
        mesh.Add(Face(new Vector3(0, -0.5f, 1), new(1, 2, 0), new(4, 2, 0), new(4, 6, 2), new(1, 6, 2)));
        mesh.Add(Face(new Vector3(1, 1, 0.3f), new(7, 6, 1), new(9, 6.5f, 2), new(7.5f, 7.5f, 3.5f)), Polygon.SidesNone);
        return mesh;
    }
}

/// <summary>CellBsp and PhysicsBsp against physics-algorithms §3.3 / §4.3 and brute-force evaluation.</summary>
public class BspTests
{
    private const float Eps = Geometry.Epsilon;

    // =====================================================================================  CellBsp

    private sealed record ConvexCell(Vector3 Center, Plane[] Planes, bool LeafTerminated, int JunkSeed)
    {
        public CellBsp Build() => CellBsp.FromDat(BspGeometry.CellChain(Planes, LeafTerminated, JunkSeed == 0 ? null : new Random(JunkSeed)));

        public bool InsideBrute(Vector3 p)
        {
            foreach (var pl in Planes)
                if (Vector3.Dot(pl.Normal, p) + pl.D < -Eps) return false; // within ε of a plane counts as inside
            return true;
        }

        public BoundingType SphereBrute(Vector3 c, float r)
        {
            float m = r + Geometry.CellSphereMargin;
            bool entirely = true;
            foreach (var pl in Planes)
            {
                float d = Vector3.Dot(pl.Normal, c) + pl.D;
                if (d <= -m) return BoundingType.Outside;
                if (d < m) entirely = false;
            }
            return entirely ? BoundingType.EntirelyInside : BoundingType.PartiallyInside;
        }
    }

    private static Vector3 Project(Plane p, Vector3 x) => x - p.Normal * p.Distance(x);

    /// <summary>Random convex polyhedra: 1–12 random planes facing a random centre at distances 0.2–5.</summary>
    private static readonly Gen<ConvexCell> GenCell =
        from center in BspProp.Vec(-10, 10)
        from count in Gen.Int[1, 12]
        from normals in BspProp.UnitVector.Array[count]
        from offsets in BspProp.Uniform(0.2f, 5f).Array[count]
        from leaf in Gen.Bool
        from junk in Gen.Int[0, 3]
        select new ConvexCell(
            center,
            [.. normals.Select((n, i) => new Plane(n, offsets[i] - Vector3.Dot(n, center)))],
            leaf,
            junk == 0 ? 0 : junk * 7919 + count);

    /// <summary>Offsets that probe the ε band: exactly ±ε, just inside/outside it, and a uniform spread.</summary>
    private static readonly Gen<float> GenBandOffset = Gens.Either(
        Gens.Values<float>(0f, Eps, -Eps, Eps * 0.999f, -Eps * 0.999f, Eps * 1.001f, -Eps * 1.001f, -2 * Eps, 2 * Eps),
        BspProp.Uniform(-3 * Eps, 3 * Eps));

    private static Gen<Vector3> GenPointNear(ConvexCell cell) => Gens.Weighted(
        (1, BspProp.Vec(-6, 6).Select(v => cell.Center + v)),
        (3, from i in Gen.Int[0, cell.Planes.Length - 1]
            from p in BspProp.Vec(-3, 3).Select(v => cell.Center + v)
            from off in GenBandOffset
            select Project(cell.Planes[i], p) + cell.Planes[i].Normal * off));

    [Fact]
    public void PointInCell_AgreesWithHalfSpaces()
    {
        var gen = GenCell.SelectMany(c => GenPointNear(c).Array[200].Select(points => (c, points)));
        int inside = 0, outside = 0, inBand = 0;
        BspProp.ForAll(gen, 0x5EED_0001, 250, t =>
        {
            var bsp = t.c.Build();
            foreach (var p in t.points)
            {
                bool expected = t.c.InsideBrute(p);
                Assert.True(expected == bsp.PointInCell(p), $"point {p}");
                if (expected) inside++;
                else outside++;
                if (expected && t.c.Planes.Any(pl => pl.Distance(p) is < 0 and >= -Eps)) inBand++;
            }
        });
        // The samples must exercise both answers and the "behind but within ε counts as inside" band.
        Assert.True(inside > 5000 && outside > 5000 && inBand > 2000, $"inside {inside}, outside {outside}, in band {inBand}");
    }

    [Fact]
    public void SphereIntersectsCell_AgreesWithHalfSpaces()
    {
        var genSphere = (ConvexCell c) => Gens.Weighted(
            (1, from p in BspProp.Vec(-6, 6) from r in BspProp.Uniform(0, 4) select (c.Center + p, r)),
            (3, from i in Gen.Int[0, c.Planes.Length - 1]
                from p in BspProp.Vec(-3, 3).Select(v => c.Center + v)
                from r in BspProp.Uniform(0, 3)
                from sign in Gens.Values<float>(-1f, 0f, 1f)
                from jitter in Gens.Either(Gen.Const(0f), BspProp.Uniform(-2e-3f, 2e-3f))
                select (Project(c.Planes[i], p) + c.Planes[i].Normal * (sign * (r + Geometry.CellSphereMargin) + jitter), r)));
        var gen = GenCell.SelectMany(c => genSphere(c).Array[100].Select(spheres => (c, spheres)));
        var counts = new int[3];
        BspProp.ForAll(gen, 0x5EED_0002, 250, t =>
        {
            var bsp = t.c.Build();
            foreach (var (center, r) in t.spheres)
            {
                var expected = t.c.SphereBrute(center, r);
                Assert.True(expected == bsp.SphereIntersectsCell(center, r), $"sphere {center} r={r}");
                counts[(int)expected]++;
            }
        });
        Assert.True(counts.All(c => c > 1000), $"outside/partial/entire {string.Join('/', counts)}");
    }

    [Fact]
    public void BoxIntersectsCell_AgreesWithCorners()
    {
        var genBox =
            from a in BspProp.Vec(-10, 10)
            from size in BspProp.Vec(0, 6)
            select (a, a + size);
        var gen = GenCell.SelectMany(c => genBox.Array[50].Select(boxes => (c, boxes)));
        int intersecting = 0, apart = 0;
        BspProp.ForAll(gen, 0x5EED_0003, 200, t =>
        {
            var bsp = t.c.Build();
            foreach (var (min, max) in t.boxes)
            {
                Vector3[] corners =
                [
                    min, new(max.X, min.Y, min.Z), new(min.X, max.Y, min.Z), new(max.X, max.Y, min.Z),
                    new(min.X, min.Y, max.Z), new(max.X, min.Y, max.Z), new(min.X, max.Y, max.Z), max,
                ];
                bool expected = !t.c.Planes.Any(pl => corners.All(k => Vector3.Dot(pl.Normal, k) + pl.D < -Eps));
                Assert.Equal(expected, bsp.BoxIntersectsCell(min, max));
                Assert.Equal(expected, bsp.BoxIntersectsCell(corners));
                if (expected) intersecting++;
                else apart++;
            }
        });
        Assert.True(intersecting > 1000 && apart > 1000, $"intersecting {intersecting}, apart {apart}");
    }

    private static CellBsp Room(bool leafTerminated = true) =>
        CellBsp.FromDat(BspGeometry.CellChain(BspGeometry.BoxPlanes(Vector3.Zero, new Vector3(4, 4, 4)), leafTerminated));

    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public void PointInCell_EpsilonBand(bool leafTerminated)
    {
        var room = Room(leafTerminated);
        Assert.True(room.PointInCell(new Vector3(2, 2, 2)));
        Assert.True(room.PointInCell(new Vector3(0, 2, 2)));             // on the wall: Close
        Assert.True(room.PointInCell(new Vector3(-Eps * 0.5f, 2, 2)));   // inside the ε band
        Assert.True(room.PointInCell(new Vector3(2, 2, 4 + Eps * 0.5f))); // the last plane of the chain too
        Assert.False(room.PointInCell(new Vector3(-Eps * 2, 2, 2)));     // Behind
        Assert.False(room.PointInCell(new Vector3(2, 2, 4 + Eps * 2)));
        Assert.False(room.PointInCell(new Vector3(9, 9, 9)));
    }

    [Fact]
    public void SphereIntersectsCell_MarginBoundaries()
    {
        var room = Room();
        const float r = 0.5f;
        float m = r + Geometry.CellSphereMargin;
        Assert.Equal(BoundingType.EntirelyInside, room.SphereIntersectsCell(new Vector3(2, 2, 2), r));
        Assert.Equal(BoundingType.EntirelyInside, room.SphereIntersectsCell(new Vector3(m, 2, 2), r));      // d = m: continue
        Assert.Equal(BoundingType.PartiallyInside, room.SphereIntersectsCell(new Vector3(m * 0.999f, 2, 2), r));
        Assert.Equal(BoundingType.PartiallyInside, room.SphereIntersectsCell(new Vector3(0, 2, 2), r));     // centre on the wall
        Assert.Equal(BoundingType.PartiallyInside, room.SphereIntersectsCell(new Vector3(-m * 0.999f, 2, 2), r)); // margin reaches in
        Assert.Equal(BoundingType.Outside, room.SphereIntersectsCell(new Vector3(-m, 2, 2), r));            // d = −m: Outside
        Assert.Equal(BoundingType.Outside, room.SphereIntersectsCell(new Vector3(2, 2, 4 + m), r));         // the chain's last plane
        // Straddling one plane and far outside a later one is Outside, not partial.
        Assert.Equal(BoundingType.Outside, room.SphereIntersectsCell(new Vector3(0, 2, 9), r));
    }

    [Fact]
    public void CellBsp_LoneLeaf_ContainsEverything()
    {
        var bsp = CellBsp.FromDat(BspGeometry.Leaf());
        Assert.Equal(0, bsp.Nodes.Length);
        Assert.True(bsp.PointInCell(new Vector3(1e6f, -1e6f, 3)));
        Assert.Equal(BoundingType.EntirelyInside, bsp.SphereIntersectsCell(Vector3.Zero, 100));
        Assert.True(bsp.BoxIntersectsCell(Vector3.Zero, Vector3.One));
        Assert.False(bsp.BoxIntersectsCell(ReadOnlySpan<Vector3>.Empty));
    }

    [Fact]
    public void CellBsp_Flattening_KeepsThePositiveChainFirst()
    {
        var planes = BspGeometry.BoxPlanes(Vector3.Zero, Vector3.One);
        var bsp = CellBsp.FromDat(BspGeometry.CellChain(planes, leafTerminated: true, new Random(3)));
        var nodes = bsp.Nodes;
        int i = 0;
        for (int k = 0; k < planes.Length; k++)
        {
            Assert.Equal(planes[k].Normal, nodes[i].Normal);
            Assert.Equal(planes[k].D, nodes[i].D);
            i = nodes[i].Positive;
        }
        Assert.Equal(CellBsp.LeafChild, i);
    }

    [Fact]
    public void BoxIntersectsCell_HandCases()
    {
        var room = Room();
        Assert.True(room.BoxIntersectsCell(new Vector3(1, 1, 1), new Vector3(2, 2, 2)));
        Assert.True(room.BoxIntersectsCell(new Vector3(-3, 1, 1), new Vector3(0.5f, 2, 2)));      // straddles a wall
        Assert.True(room.BoxIntersectsCell(new Vector3(-3, 1, 1), new Vector3(-Eps * 0.5f, 2, 2))); // touches within ε
        Assert.False(room.BoxIntersectsCell(new Vector3(-3, 1, 1), new Vector3(-Eps * 2, 2, 2)));
        Assert.False(room.BoxIntersectsCell(new Vector3(-3, -3, 1), new Vector3(1, -1, 2))); // wholly behind y = 0
        Assert.True(room.BoxIntersectsCell(new Vector3(-1, -1, 1), new Vector3(0.5f, 5, 2)));  // straddles two walls
    }

    // =====================================================================================  PhysicsBsp

    private static readonly Vector3 Up = Vector3.UnitZ;
    private const float FloorZ = 0.66417414618662751f;
    private const float LandingZ = 0.0871557f;

    [Fact]
    public void FromDat_ResolvesPolygonsInLocalSpace()
    {
        var (mesh, root, walls) = BspGeometry.ChainRoom(new Vector3(1, 2, 3), new Vector3(5, 6, 7));
        var bsp = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        Assert.Equal(6, bsp.Polygons.Count);
        for (int i = 0; i < walls.Length; i++)
        {
            Assert.Equal(walls[i], bsp.Polygons[i].Id);
            Assert.Equal(mesh.Corners(walls[i]), bsp.Polygons[i].Vertices);
        }
        var floor = PolygonFacing(bsp, Vector3.UnitZ);
        Assert.Equal(-3, floor.Plane.D, 5);
        Assert.Equal(root.BoundingSphere.Center, bsp.BoundingSphere.Center);
        Assert.Equal(root.BoundingSphere.Radius, bsp.BoundingSphere.Radius);
        Assert.Equal(13, bsp.NodeCount); // six nodes, six solid leaves, one interior leaf
    }

    [Fact]
    public void FromDat_RejectsDanglingIds()
    {
        var (mesh, root, _) = BspGeometry.ChainRoom(Vector3.Zero, Vector3.One);
        root.NegativeChild!.PolygonIds = [99];
        Assert.Throws<WorldDataException>(() => PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices));

        var (mesh2, root2, _) = BspGeometry.ChainRoom(Vector3.Zero, Vector3.One);
        mesh2.Polygons[0].VertexIds[1] = 999;
        Assert.Throws<WorldDataException>(() => PhysicsBsp.FromDat(root2, mesh2.Polygons, mesh2.Vertices));
    }

    private sealed record Probe(Vector3 Center, float Radius, Vector3 Movement)
    {
        public Sphere Sphere => new(Center, Radius);
    }

    /// <summary>Spheres anywhere around the scene, and spheres placed near a random polygon at a random signed distance.</summary>
    private static Gen<Probe> GenProbe(IReadOnlyList<PhysicsPolygon> polygons, Vector3 lo, Vector3 hi)
    {
        var genMovement = Gens.Weighted(
            (4, from d in BspProp.UnitVector from len in BspProp.Uniform(0, 1) select d * len),
            (1, Gen.Const(Vector3.Zero)));
        var anywhere =
            from x in BspProp.Uniform(lo.X - 1, hi.X + 1)
            from y in BspProp.Uniform(lo.Y - 1, hi.Y + 1)
            from z in BspProp.Uniform(lo.Z - 1, hi.Z + 1)
            from r in BspProp.Uniform(0.05f, 1.5f)
            from mv in genMovement
            select new Probe(new Vector3(x, y, z), r, mv);
        var nearPolygon =
            from i in Gen.Int[0, polygons.Count - 1]
            from weights in BspProp.Uniform(0, 1).Array[polygons[i].Vertices.Length]
            from jitter in BspProp.Vec(-0.6f, 0.6f)
            from r in BspProp.Uniform(0.05f, 1.5f)
            from off in BspProp.Uniform(-1.2f, 1.2f)
            from mv in genMovement
            from parallel in Gen.Bool
            let poly = polygons[i]
            let onPoly = Blend(poly.Vertices, weights) + (jitter - poly.Plane.Normal * Vector3.Dot(jitter, poly.Plane.Normal))
            let move = parallel ? mv - poly.Plane.Normal * Vector3.Dot(mv, poly.Plane.Normal) : mv
            select new Probe(onPoly + poly.Plane.Normal * (off * r), r, move);
        return Gens.Weighted((1, anywhere), (3, nearPolygon));
    }

    private static Vector3 Blend(Vector3[] vertices, float[] weights)
    {
        var sum = Vector3.Zero;
        float total = 0;
        for (int i = 0; i < vertices.Length; i++)
        {
            sum += vertices[i] * (weights[i] + 1e-3f);
            total += weights[i] + 1e-3f;
        }
        return sum / total;
    }

    /// <summary>A random box room (1.5–8 on a side) as a chain-room physics BSP, with 100 probes around it.</summary>
    private static readonly Gen<(PhysicsBsp Bsp, Probe[] Probes)> GenChainRoomProbes = BspProp.Vec(1.5f, 8).SelectMany(size =>
    {
        var (mesh, root, _) = BspGeometry.ChainRoom(Vector3.Zero, size);
        var bsp = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        return GenProbe(bsp.Polygons, Vector3.Zero, size).Array[100].Select(probes => (bsp, probes));
    });

    /// <summary>How often each outcome occurred, so the properties are known not to be vacuous.</summary>
    private sealed class Outcomes
    {
        public int Real, Negative, Clear, Walkable;

        public void AssertCovered(int minimum) =>
            Assert.True(Real >= minimum && Negative >= minimum && Clear >= minimum && Walkable >= minimum,
                $"real {Real}, negative {Negative}, clear {Clear}, walkable {Walkable}");
    }

    private static void CheckPolyQueries(PhysicsBsp bsp, Probe probe, Outcomes outcomes)
    {
        var s = probe.Sphere;
        var polys = bsp.Polygons;

        // sphere_intersects_poly: a real hit iff some polygon pos-hits; otherwise the negative hit exists iff some polygon overlaps.
        bool anyReal = polys.Any(p => p.PosHitsSphere(s, probe.Movement, out _, out _));
        bool anyOverlap = polys.Any(p => p.HitsSphere(s));
        bool hit = bsp.SphereIntersectsPoly(s, probe.Movement, out var hitPoly, out var contact, out var negative);
        Assert.True(anyReal == hit, $"sphere_intersects_poly {probe}");
        if (hit) outcomes.Real++;
        else if (anyOverlap) outcomes.Negative++;
        else outcomes.Clear++;
        if (hit)
        {
            Assert.NotNull(hitPoly);
            Assert.Null(negative);
            Assert.True(hitPoly!.PosHitsSphere(s, probe.Movement, out var expectedContact, out _));
            Assert.Equal(expectedContact, contact);
        }
        else
        {
            Assert.Null(hitPoly);
            Assert.True(anyOverlap == (negative != null), $"negative hit {probe}");
            if (negative != null)
            {
                Assert.True(negative.PolygonHitsSpherePrecise(s, out var expectedContact));
                Assert.True(Vector3.Dot(probe.Movement, negative.Plane.Normal) >= 0);
                Assert.Equal(expectedContact, contact);
            }
        }
        Assert.Equal(hit, bsp.SphereIntersectsPoly(s, probe.Movement, out var hitPoly4, out _));
        Assert.Same(hitPoly, hitPoly4);

        // sphere_intersects_solid without the centre check is "any polygon hits".
        Assert.True(anyOverlap == bsp.SphereIntersectsSolid(s, centerCheck: false), $"sphere_intersects_solid {probe}");

        // hits_walkable at both retail allowances.
        foreach (float allowance in (ReadOnlySpan<float>)[FloorZ, LandingZ])
        {
            bool expected = polys.Any(p => p.WalkableHitsSphere(s, Up, allowance) && p.CheckSmallWalkable(s, Up));
            Assert.True(expected == bsp.HitsWalkable(s, Up, allowance), $"hits_walkable {allowance} {probe}");
            if (expected) outcomes.Walkable++;
        }
    }

    [Fact]
    public void ChainRoom_PolygonQueries_AgreeWithBruteForce()
    {
        var outcomes = new Outcomes();
        BspProp.ForAll(GenChainRoomProbes, 0x5EED_0004, 200, t =>
        {
            foreach (var probe in t.Probes) CheckPolyQueries(t.Bsp, probe, outcomes);
        });
        outcomes.AssertCovered(1000);
    }

    [Fact]
    public void LeafyScene_PolygonQueries_AgreeWithBruteForce()
    {
        var mesh = BspGeometry.Scene();
        var bsp = PhysicsBsp.FromDat(BspGeometry.LeafyTree(mesh), mesh.Polygons, mesh.Vertices);
        Assert.True(bsp.NodeCount > 20);
        var outcomes = new Outcomes();
        BspProp.ForAll(GenProbe(bsp.Polygons, Vector3.Zero, new Vector3(10, 8, 4)), 0x5EED_0005, 25_000, probe => CheckPolyQueries(bsp, probe, outcomes));
        outcomes.AssertCovered(1000);
    }

    /// <summary>In the chain room the centre is in solid exactly when it is behind some wall plane (d &lt; 0).</summary>
    private static bool CenterInSolid(PhysicsBsp bsp, Probe probe)
    {
        var root = bsp.BoundingSphere;
        float reach = root.Radius + probe.Radius;
        if (Vector3.DistanceSquared(root.Center, probe.Center) >= reach * reach) return false;
        return bsp.Polygons.Any(p => p.Plane.Distance(probe.Center) < 0);
    }

    [Fact]
    public void ChainRoom_SolidQueries_AgreeWithBruteForce()
    {
        int hits = 0, solidOnly = 0, clear = 0;
        BspProp.ForAll(GenChainRoomProbes, 0x5EED_0006, 200, t =>
        {
            var bsp = t.Bsp;
            foreach (var probe in t.Probes)
            {
                var s = probe.Sphere;
                bool anyHit = bsp.Polygons.Any(p => p.HitsSphere(s));
                bool inSolid = CenterInSolid(bsp, probe);
                if (anyHit) hits++;
                else if (inSolid) solidOnly++;
                else clear++;
                Assert.True((anyHit || inSolid) == bsp.SphereIntersectsSolid(s, centerCheck: true), $"centre check {probe}");
                Assert.True(anyHit == bsp.SphereIntersectsSolid(s, centerCheck: false), $"no centre check {probe}");

                foreach (bool cc in (ReadOnlySpan<bool>)[true, false])
                {
                    bool result = bsp.SphereIntersectsSolidPoly(s, s.Radius, cc, out bool centerSolid, out var hitPoly);
                    Assert.True(anyHit == (hitPoly != null), $"solid_poly hit {probe} cc={cc}");
                    if (hitPoly != null) Assert.True(hitPoly.HitsSphere(s));
                    else
                    {
                        Assert.True(centerSolid == (cc && inSolid), $"solid_poly centre {probe} cc={cc}");
                        Assert.Equal(centerSolid, result);
                    }
                }
            }
        });
        Assert.True(hits > 1000 && solidOnly > 1000 && clear > 1000, $"hits {hits}, solid only {solidOnly}, clear {clear}");
    }

    private static PhysicsBsp ChainRoom(out ushort[] walls)
    {
        var (mesh, root, w) = BspGeometry.ChainRoom(Vector3.Zero, new Vector3(4, 4, 4));
        walls = w;
        return PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
    }

    private static PhysicsPolygon PolygonFacing(PhysicsBsp bsp, Vector3 normal) => bsp.Polygons.Single(p => Vector3.Dot(p.Plane.Normal, normal) > 0.999f);

    [Fact]
    public void SphereIntersectsPoly_TouchingAWall()
    {
        var bsp = ChainRoom(out _);
        var wallX0 = PolygonFacing(bsp, Vector3.UnitX);
        var s = new Sphere(new Vector3(0.4f, 2, 2), 0.5f);

        Assert.True(bsp.SphereIntersectsPoly(s, new Vector3(-0.1f, 0, 0), out var hit, out var contact, out var negative));
        Assert.Same(wallX0, hit);
        Assert.Null(negative);
        Assert.Equal(new Vector3(0, 2, 2), contact);

        // Moving away from the wall (or along it) is a negative hit: no collision, but the wall is reported.
        Assert.False(bsp.SphereIntersectsPoly(s, new Vector3(0.1f, 0, 0), out hit, out _, out negative));
        Assert.Null(hit);
        Assert.Same(wallX0, negative);
        Assert.False(bsp.SphereIntersectsPoly(s, new Vector3(0, 0.1f, 0), out _, out _, out negative));
        Assert.Same(wallX0, negative);

        // Out of reach (|d| > r − ε): nothing at all.
        var far = new Sphere(new Vector3(0.5f - Eps * 0.5f, 2, 2), 0.5f);
        Assert.False(bsp.SphereIntersectsPoly(far, new Vector3(-0.1f, 0, 0), out _, out _, out negative));
        Assert.Null(negative);
    }

    [Fact]
    public void SphereIntersectsSolid_CentreCheck()
    {
        var bsp = ChainRoom(out _);
        var inRoom = new Sphere(new Vector3(2, 2, 2), 0.5f);
        var behindWall = new Sphere(new Vector3(-1, 2, 2), 0.5f);   // outside the room, clear of every polygon
        var straddling = new Sphere(new Vector3(-0.1f, 2, 2), 0.5f);
        var farAway = new Sphere(new Vector3(-50, 2, 2), 0.5f);      // beyond the root's bounding sphere

        Assert.False(bsp.SphereIntersectsSolid(inRoom, true));
        Assert.True(bsp.SphereIntersectsSolid(behindWall, true));
        Assert.False(bsp.SphereIntersectsSolid(behindWall, false));
        Assert.True(bsp.SphereIntersectsSolid(straddling, false));
        Assert.False(bsp.SphereIntersectsSolid(farAway, true));
    }

    [Fact]
    public void SphereIntersectsSolidPoly_RetailReturnValue()
    {
        var bsp = ChainRoom(out _);
        var wallX0 = PolygonFacing(bsp, Vector3.UnitX);

        // Overlapping a wall from inside the room: the wall is found, but the straddled node returns centre_solid (false).
        var inside = new Sphere(new Vector3(0.3f, 2, 2), 0.5f);
        Assert.False(bsp.SphereIntersectsSolidPoly(inside, inside.Radius, true, out bool centerSolid, out var hitPoly));
        Assert.False(centerSolid);
        Assert.Same(wallX0, hitPoly);

        // Overlapping it from behind: centre in the Solid leaf, queried first, so true with the wall and centre_solid.
        var behind = new Sphere(new Vector3(-0.3f, 2, 2), 0.5f);
        Assert.True(bsp.SphereIntersectsSolidPoly(behind, behind.Radius, true, out centerSolid, out hitPoly));
        Assert.True(centerSolid);
        Assert.Same(wallX0, hitPoly);

        // Without the centre check the same sphere reports the polygon but not the solid.
        Assert.False(bsp.SphereIntersectsSolidPoly(behind, behind.Radius, false, out centerSolid, out hitPoly));
        Assert.False(centerSolid);
        Assert.Same(wallX0, hitPoly);

        // In solid, touching nothing: true, no polygon. (Farther out the root's bounding sphere rejects it: false.)
        var deep = new Sphere(new Vector3(-1, 2, 2), 0.5f);
        Assert.True(bsp.SphereIntersectsSolidPoly(deep, deep.Radius, true, out centerSolid, out hitPoly));
        Assert.True(centerSolid);
        Assert.Null(hitPoly);
        Assert.False(bsp.SphereIntersectsSolidPoly(new Sphere(new Vector3(-2, 2, 2), 0.5f), 0.5f, true, out centerSolid, out _));
        Assert.False(centerSolid);

        // A larger descent radius sends a sphere near (but clear of) the wall into both children.
        var near = new Sphere(new Vector3(-0.6f, 2, 2), 0.5f);
        Assert.True(bsp.SphereIntersectsSolidPoly(near, 0.5f, true, out centerSolid, out _));
        Assert.True(bsp.SphereIntersectsSolidPoly(near, 1.0f, true, out centerSolid, out _));
        Assert.True(centerSolid);
    }

    /// <summary>
    /// A tree whose negative leaf holds a polygon that lies on the positive side ("misfiled"): the polygon is only
    /// reached when the query descends into the negative child, which exposes the ρ = r − ε rule exactly.
    /// </summary>
    [Fact]
    public void Descent_UsesRadiusMinusEpsilon()
    {
        var mesh = new BspGeometry.Mesh();
        // Polygon in the plane x = 0.25, facing −X, spanning y,z ∈ [−1, 1].
        var poly = mesh.Add(BspGeometry.Face(-Vector3.UnitX, new(0.25f, -1, -1), new(0.25f, 1, -1), new(0.25f, 1, 1), new(0.25f, -1, 1)));
        var big = new DatSphere(Vector3.Zero, 100);
        var root = new BspNode
        {
            Tag = BspTag.BPnN,
            SplittingPlane = new DatPlane(Vector3.UnitX, 0),            // split x = 0
            PositiveChild = BspGeometry.PhysicsLeaf(mesh, [], solid: false, big),
            NegativeChild = BspGeometry.PhysicsLeaf(mesh, [poly], solid: false, big),
            BoundingSphere = big,
        };
        var bsp = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        const float r = 0.5f;
        float rho = r - Eps;
        var movement = new Vector3(1, 0, 0);   // into the polygon's front face (−X)

        var up = -Vector3.UnitX;              // so that the polygon counts as walkable
        // d = ρ exactly: positive only, the polygon is missed by every query; just inside ρ: both children, it is found.
        foreach (var (x, found) in (ReadOnlySpan<(float, bool)>)[(rho, false), (rho * 0.999f, true)])
        {
            var s = new Sphere(new Vector3(x, 0, 0), r);
            Assert.Equal(found, bsp.SphereIntersectsPoly(s, movement, out _, out _));
            Assert.Equal(found, bsp.SphereIntersectsSolid(s, false));
            bsp.SphereIntersectsSolidPoly(s, r, false, out _, out var hitPoly);
            Assert.Equal(found, hitPoly != null);
            Assert.Equal(found, bsp.HitsWalkable(s, up, FloorZ));
            float interp = 1;
            Assert.Equal(found, bsp.FindWalkable(ref s, movement, up, FloorZ, ref interp, out _));
        }
        // sphere_intersects_solid_poly descends with its radius argument, not the sphere's.
        var beyond = new Sphere(new Vector3(rho, 0, 0), r);
        bsp.SphereIntersectsSolidPoly(beyond, r * 1.01f, false, out _, out var viaRadius);
        Assert.NotNull(viaRadius);
    }

    [Fact]
    public void BoundingSphere_RejectsBeforePolygons()
    {
        var mesh = new BspGeometry.Mesh();
        var floor = mesh.Add(BspGeometry.Face(Vector3.UnitZ, new(0, 0, 0), new(4, 0, 0), new(4, 4, 0), new(0, 4, 0)));
        // A leaf whose (wrong) sphere only covers one corner of its polygon.
        var root = BspGeometry.PhysicsLeaf(mesh, [floor], solid: false, new DatSphere(new Vector3(0, 0, 0), 0.5f));
        var bsp = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        var nearCorner = new Sphere(new Vector3(0.2f, 0.2f, 0.3f), 0.5f);
        var farCorner = new Sphere(new Vector3(3.8f, 3.8f, 0.3f), 0.5f);
        Assert.True(bsp.SphereIntersectsSolid(nearCorner, false));
        Assert.False(bsp.SphereIntersectsSolid(farCorner, false));
        Assert.True(farCorner.Radius > 0 && bsp.Polygons[0].HitsSphere(farCorner));

        // The test is strict: a sphere exactly touching the bounding sphere (distance = r₁ + r₂) is rejected even
        // though it overlaps the polygon; a hair closer it is accepted.
        var tight = PhysicsBsp.FromDat(BspGeometry.PhysicsLeaf(mesh, [floor], solid: false, new DatSphere(Vector3.Zero, 1.5f)), mesh.Polygons, mesh.Vertices);
        var touching = new Sphere(new Vector3(2, 0, 0), 0.5f);
        Assert.True(tight.Polygons[0].HitsSphere(touching));
        Assert.False(tight.SphereIntersectsSolid(touching, false));
        Assert.True(tight.SphereIntersectsSolid(touching with { Center = new Vector3(1.999f, 0, 0) }, false));
    }

    [Fact]
    public void HitsWalkable_UsesSmallWalkable()
    {
        var bsp = ChainRoom(out _);
        // Resting on the floor, centre well inside.
        Assert.True(bsp.HitsWalkable(new Sphere(new Vector3(2, 2, 0.45f), 0.5f), Up, FloorZ));
        // Out of reach of the floor.
        Assert.False(bsp.HitsWalkable(new Sphere(new Vector3(2, 2, 0.6f), 0.5f), Up, FloorZ));

        // A floor-only mesh: a sphere overlapping the edge counts only while its centre is within r/2 of the polygon.
        var mesh = new BspGeometry.Mesh();
        var floor = mesh.Add(BspGeometry.Face(Vector3.UnitZ, new(0, 0, 0), new(4, 0, 0), new(4, 4, 0), new(0, 4, 0)));
        var floorOnly = PhysicsBsp.FromDat(BspGeometry.PhysicsLeaf(mesh, [floor], solid: false), mesh.Polygons, mesh.Vertices);
        var overEdge = new Sphere(new Vector3(-0.3f, 2, 0.2f), 0.5f);
        Assert.True(floorOnly.Polygons[0].HitsSphere(overEdge));
        Assert.False(floorOnly.HitsWalkable(overEdge, Up, FloorZ));
        Assert.True(floorOnly.HitsWalkable(new Sphere(new Vector3(-0.2f, 2, 0.2f), 0.5f), Up, FloorZ));
        // Walls are never walkable; the ceiling faces down.
        Assert.False(bsp.HitsWalkable(new Sphere(new Vector3(0.3f, 2, 2), 0.5f), Up, LandingZ));
        Assert.False(bsp.HitsWalkable(new Sphere(new Vector3(2, 2, 3.7f), 0.5f), Up, LandingZ));
    }

    [Fact]
    public void FindWalkable_LiftsOntoTheFloor()
    {
        var bsp = ChainRoom(out _);
        var floor = PolygonFacing(bsp, Vector3.UnitZ);

        // Step-down probe: penetrating 0.2, moving down 0.4 → t = 0.5, rests at z = r, walk_interp 1 → 0.5.
        var s = new Sphere(new Vector3(2, 2, 0.3f), 0.5f);
        float interp = 1;
        Assert.True(bsp.FindWalkable(ref s, new Vector3(0, 0, -0.4f), Up, FloorZ, ref interp, out var polygon));
        Assert.Same(floor, polygon);
        Assert.Equal(0.5f, s.Center.Z, 5);
        Assert.Equal(new Vector2(2, 2), new Vector2(s.Center.X, s.Center.Y));
        Assert.Equal(0.5f, interp, 5);

        // Exactly t = 1.5 (f = −0.5) is still accepted; t = 1.75 (f = −0.75) is refused and nothing moves.
        s = new Sphere(new Vector3(2, 2, 0.125f), 0.5f);
        interp = 1;
        Assert.True(bsp.FindWalkable(ref s, new Vector3(0, 0, -0.25f), Up, FloorZ, ref interp, out _));
        Assert.Equal(-0.5f, interp);
        Assert.Equal(0.5f, s.Center.Z);
        s = new Sphere(new Vector3(2, 2, 0.0625f), 0.5f);
        interp = 1;
        Assert.False(bsp.FindWalkable(ref s, new Vector3(0, 0, -0.25f), Up, FloorZ, ref interp, out polygon));
        Assert.Null(polygon);
        Assert.Equal(1, interp);
        Assert.Equal(0.0625f, s.Center.Z);

        // A sphere against a wall only: the wall is not walkable.
        s = new Sphere(new Vector3(0.3f, 2, 2), 0.5f);
        interp = 1;
        Assert.False(bsp.FindWalkable(ref s, new Vector3(-0.2f, 0, -0.2f), Up, LandingZ, ref interp, out _));
        Assert.Equal(new Vector3(0.3f, 2, 2), s.Center);
    }

    [Fact]
    public void PointIntersectsSolid_FollowsTheSign()
    {
        var bsp = ChainRoom(out _);
        // Every leaf of the chain room holds polygons, so any point lands in a leaf with polygons.
        Assert.True(bsp.PointIntersectsSolid(new Vector3(2, 2, 2)));
        Assert.True(bsp.PointIntersectsSolid(new Vector3(-2, 2, 2)));

        var mesh = new BspGeometry.Mesh();
        var poly = mesh.Add(BspGeometry.Face(Vector3.UnitZ, new(0, 0, 0), new(1, 0, 0), new(1, 1, 0)));
        var root = new BspNode
        {
            Tag = BspTag.BPnN,
            SplittingPlane = new DatPlane(Vector3.UnitZ, 0),
            PositiveChild = BspGeometry.PhysicsLeaf(mesh, [], solid: false, new DatSphere(Vector3.Zero, 10)),
            NegativeChild = BspGeometry.PhysicsLeaf(mesh, [poly], solid: true),
            BoundingSphere = new DatSphere(Vector3.Zero, 10),
        };
        var tree = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        Assert.False(tree.PointIntersectsSolid(new Vector3(0, 0, 0)));        // d = 0 goes positive
        Assert.True(tree.PointIntersectsSolid(new Vector3(0, 0, -1e-6f)));
    }

    [Fact]
    public void MissingChildren_AreEmpty()
    {
        // A node that serialises only its negative child: the positive side answers nothing.
        var mesh = new BspGeometry.Mesh();
        var poly = mesh.Add(BspGeometry.Face(Vector3.UnitZ, new(-1, -1, 0), new(1, -1, 0), new(1, 1, 0), new(-1, 1, 0)));
        var root = new BspNode
        {
            Tag = BspTag.BpnN,
            SplittingPlane = new DatPlane(Vector3.UnitX, 0),
            NegativeChild = BspGeometry.PhysicsLeaf(mesh, [poly], solid: true),
            BoundingSphere = new DatSphere(Vector3.Zero, 10),
        };
        var bsp = PhysicsBsp.FromDat(root, mesh.Polygons, mesh.Vertices);
        Assert.False(bsp.SphereIntersectsSolid(new Sphere(new Vector3(0.8f, 0, 0.1f), 0.2f), true));
        Assert.True(bsp.SphereIntersectsSolid(new Sphere(new Vector3(-0.8f, 0, 0.1f), 0.2f), false));
        Assert.False(bsp.PointIntersectsSolid(new Vector3(0.5f, 0, 0)));
    }

    // =====================================================================================  allocations

    [Fact]
    public void Queries_AllocateNothing()
    {
        var cell = Room();
        var bsp = ChainRoom(out _);
        var mesh = BspGeometry.Scene();
        var scene = PhysicsBsp.FromDat(BspGeometry.LeafyTree(mesh), mesh.Polygons, mesh.Vertices);
        var points = new Vector3[64];
        var rng = new Random(5);
        for (int i = 0; i < points.Length; i++) points[i] = new Vector3(rng.NextSingle() * 6 - 1, rng.NextSingle() * 6 - 1, rng.NextSingle() * 6 - 1);

        int sink = 0;
        void Run(int n)
        {
            for (int i = 0; i < n; i++)
            {
                var p = points[i & 63];
                var s = new Sphere(p, 0.5f);
                var move = new Vector3(0.1f, -0.2f, -0.3f);
                if (cell.PointInCell(p)) sink++;
                sink += (int)cell.SphereIntersectsCell(p, 0.5f);
                if (cell.BoxIntersectsCell(p, p + Vector3.One)) sink++;
                foreach (var tree in (ReadOnlySpan<PhysicsBsp>)[bsp, scene])
                {
                    if (tree.SphereIntersectsPoly(s, move, out var hit, out _, out var neg)) sink += hit!.Id;
                    else if (neg != null) sink++;
                    if (tree.SphereIntersectsSolid(s, true)) sink++;
                    if (tree.SphereIntersectsSolidPoly(s, 0.5f, true, out bool cs, out var hp) || cs || hp != null) sink++;
                    if (tree.HitsWalkable(s, Up, FloorZ)) sink++;
                    var moved = s;
                    float interp = 1;
                    if (tree.FindWalkable(ref moved, move, Up, LandingZ, ref interp, out _)) sink++;
                    if (tree.PointIntersectsSolid(p)) sink++;
                }
            }
        }

        Run(20_000); // warm-up (tiering)
        ThreadAllocations.AssertNone(() => Run(1_000), trusted: 10);
        Assert.NotEqual(0, sink);
    }
}
