using System.Numerics;
using BenchmarkDotNet.Attributes;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Bsp;
using Plane = Lintel.World.Plane;

namespace Lintel.Benchmarks;

/// <summary>
/// BSP targets: point-in-cell on a 6-plane room ≤ 100 ns and 0 B; sphere-in-cell; physics sphere_intersects_poly
/// (and friends) on a box room. Each call runs 16 queries (a mix of inside / outside / straddling / hitting), so the
/// reported time is per query.
/// </summary>
[MemoryDiagnoser]
public class BspBenchmarks
{
    private const int Batch = 16;
    private static readonly Vector3 Min = new(0, 0, 0), Max = new(10, 8, 4);

    private CellBsp _cell = null!;
    private PhysicsBsp _room = null!;
    private readonly Vector3[] _points = new Vector3[Batch];
    private readonly Sphere[] _spheres = new Sphere[Batch];
    private readonly Vector3[] _moves = new Vector3[Batch];

    [GlobalSetup]
    public void Setup()
    {
        Plane[] planes =
        [
            new(Vector3.UnitX, -Min.X), new(-Vector3.UnitX, Max.X),
            new(Vector3.UnitY, -Min.Y), new(-Vector3.UnitY, Max.Y),
            new(Vector3.UnitZ, -Min.Z), new(-Vector3.UnitZ, Max.Z),
        ];
        _cell = CellBsp.FromDat(CellChain(planes));
        _room = ChainRoom();

        var rng = new Random(1234);
        for (int i = 0; i < Batch; i++)
        {
            // Points and sphere centres spread a little beyond the room; spheres sized like a person's foot sphere.
            _points[i] = new Vector3(rng.NextSingle() * 12 - 1, rng.NextSingle() * 10 - 1, rng.NextSingle() * 6 - 1);
            var c = i % 2 == 0
                ? new Vector3(rng.NextSingle() * 0.6f, rng.NextSingle() * 8, 0.2f + rng.NextSingle() * 3)   // near the x = 0 wall
                : new Vector3(rng.NextSingle() * 10, rng.NextSingle() * 8, rng.NextSingle() * 0.6f);         // near the floor
            _spheres[i] = new Sphere(c, 0.48f);
            _moves[i] = new Vector3(rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f, rng.NextSingle() - 0.5f) * 0.3f;
        }
    }

    [Benchmark(OperationsPerInvoke = Batch)]
    public int PointInCell()
    {
        int n = 0;
        foreach (var p in _points)
            if (_cell.PointInCell(p)) n++;
        return n;
    }

    [Benchmark(OperationsPerInvoke = Batch)]
    public int SphereIntersectsCell()
    {
        int n = 0;
        foreach (var s in _spheres) n += (int)_cell.SphereIntersectsCell(s.Center, s.Radius);
        return n;
    }

    [Benchmark(OperationsPerInvoke = Batch)]
    public int SphereIntersectsPoly()
    {
        int n = 0;
        for (int i = 0; i < Batch; i++)
        {
            if (_room.SphereIntersectsPoly(_spheres[i], _moves[i], out _, out _, out var negative)) n += 2;
            else if (negative != null) n++;
        }
        return n;
    }

    [Benchmark(OperationsPerInvoke = Batch)]
    public int SphereIntersectsSolid()
    {
        int n = 0;
        foreach (var s in _spheres)
            if (_room.SphereIntersectsSolid(s, true)) n++;
        return n;
    }

    [Benchmark(OperationsPerInvoke = Batch)]
    public float FindWalkable()
    {
        float sum = 0;
        var down = new Vector3(0, 0, -0.3f);
        foreach (var start in _spheres)
        {
            var s = start;
            float interp = 1;
            if (_room.FindWalkable(ref s, down, Vector3.UnitZ, 0.66417414f, ref interp, out _)) sum += s.Center.Z;
        }
        return sum;
    }

    private static BspNode CellChain(Plane[] planes)
    {
        var node = new BspNode { Tag = BspTag.LEAF };
        for (int i = planes.Length - 1; i >= 0; i--)
            node = new BspNode { Tag = BspTag.BPnn, SplittingPlane = new DatPlane(planes[i].Normal, planes[i].D), PositiveChild = node };
        return node;
    }

    /// <summary>Six inward walls; a positive chain over their planes with a Solid leaf per wall and the open interior leaf.</summary>
    private static PhysicsBsp ChainRoom()
    {
        var vertices = new VertexArray();
        var polygons = new List<Polygon>();
        Vector3[][] faces =
        [
            [new(0, 0, 0), new(0, 8, 0), new(0, 8, 4), new(0, 0, 4)],     // x = 0, facing +X
            [new(10, 0, 0), new(10, 0, 4), new(10, 8, 4), new(10, 8, 0)], // x = 10, facing −X
            [new(0, 0, 0), new(0, 0, 4), new(10, 0, 4), new(10, 0, 0)],   // y = 0, facing +Y
            [new(0, 8, 0), new(10, 8, 0), new(10, 8, 4), new(0, 8, 4)],   // y = 8, facing −Y
            [new(0, 0, 0), new(10, 0, 0), new(10, 8, 0), new(0, 8, 0)],   // floor, facing +Z
            [new(0, 0, 4), new(0, 8, 4), new(10, 8, 4), new(10, 0, 4)],   // ceiling, facing −Z
        ];
        foreach (var face in faces)
        {
            var ids = new List<ushort>();
            foreach (var v in face)
            {
                ids.Add((ushort)vertices.Vertices.Count);
                vertices.Vertices.Add(new SWVertex { Id = ids[^1], Position = v });
            }
            polygons.Add(new Polygon { Id = (ushort)polygons.Count, Stippling = Polygon.StipplingNoPos, VertexIds = [.. ids] });
        }

        var roomSphere = new DatSphere((Min + Max) / 2, Vector3.Distance(Min, Max) / 2 + 1e-3f);
        BspNode next = new() { Tag = BspTag.LEAF, BoundingSphere = roomSphere, PolygonIds = [0, 1, 2, 3, 4, 5] };
        for (int k = faces.Length - 1; k >= 0; k--)
        {
            var plane = Plane.FromPolygon(faces[k]);
            var c = Vector3.Zero;
            foreach (var v in faces[k]) c += v / faces[k].Length;
            float r = 0;
            foreach (var v in faces[k]) r = MathF.Max(r, Vector3.Distance(v, c));
            next = new BspNode
            {
                Tag = BspTag.BPnN,
                SplittingPlane = new DatPlane(plane.Normal, plane.D),
                PositiveChild = next,
                NegativeChild = new BspNode { Tag = BspTag.LEAF, Solid = 1, BoundingSphere = new DatSphere(c, r + 1e-3f), PolygonIds = [(ushort)k] },
                BoundingSphere = roomSphere,
            };
        }
        return PhysicsBsp.FromDat(next, polygons, vertices);
    }
}
