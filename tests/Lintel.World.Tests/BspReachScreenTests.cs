using System.Numerics;
using Lintel.World.Bsp;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.World.Tests;

/// <summary>
/// A leaf's polygons are screened four planes at a time before each is tested (PhysicsBsp.MaybeInReach): the screen
/// sums the plane distance in another order than <see cref="Plane.Distance"/>, so it must let through every polygon the
/// exact test would accept, however far from the origin and however close to the edge of the sphere's reach. Here the
/// sphere sits on that edge, a few float steps either side of it, a few kilometres out, and each query is held
/// against its polygons tested one by one in the leaf's order (nothing of the tree).
/// </summary>
public class BspReachScreenTests(ITestOutputHelper output)
{
    [Theory]
    [InlineData(0.0f, 1)]
    [InlineData(3000f, 2)]
    [InlineData(60_000f, 3)]
    public void OnTheEdgeOfReachTheScreenedLeafAnswersAsItsPolygonsDo(float distanceOut, int seed)
    {
        var rng = new Random(seed);
        output.WriteLine($"seed {seed}, {distanceOut} m out");
        var origin = new Vector3(distanceOut, -0.8f * distanceOut, 0.4f * distanceOut);
        var mesh = new BspGeometry.Mesh();
        var ids = new List<ushort>();
        for (int i = 0; i < 7; i++) // not a multiple of four: the last group of the leaf is partly empty
        {
            var centre = origin + new Vector3(rng.NextSingle() * 4 - 2, rng.NextSingle() * 4 - 2, rng.NextSingle() * 4 - 2);
            var a = RandomUnit(rng);
            var b = Vector3.Normalize(Vector3.Cross(a, RandomUnit(rng)));
            var c = Vector3.Cross(a, b);
            ids.Add(mesh.Add([centre + b * 3, centre - b * 1.5f + c * 2.6f, centre - b * 1.5f - c * 2.6f]));
        }
        var bsp = PhysicsBsp.FromDat(BspGeometry.PhysicsLeaf(mesh, ids, solid: false), mesh.Polygons, mesh.Vertices);
        var polygons = bsp.Polygons;
        int onTheEdge = 0, hits = 0;
        for (int trial = 0; trial < 4_000; trial++)
        {
            var target = polygons[rng.Next(polygons.Count)];
            float radius = 0.05f + rng.NextSingle() * 2;
            float reach = radius - Geometry.Epsilon;
            var v = target.Vertices;
            float u = rng.NextSingle(), w = rng.NextSingle() * (1 - u);
            var on = v[0] + (v[1] - v[0]) * u + (v[2] - v[0]) * w;
            float side = rng.Next(2) == 0 ? 1 : -1;
            // On the edge of the reach: the exact distance, then up to four float steps either way of the centre.
            var centre = on + target.Plane.Normal * (side * reach);
            for (int step = rng.Next(9) - 4; step != 0; step -= Math.Sign(step))
                centre = centre with { X = step > 0 ? MathF.BitIncrement(centre.X) : MathF.BitDecrement(centre.X) };
            var sphere = new Sphere(centre, radius);
            if (MathF.Abs(MathF.Abs(target.Plane.Distance(centre)) - reach) < 1e-3f * (1 + distanceOut / 1000)) onTheEdge++;
            var movement = RandomUnit(rng) * 0.1f;

            bool anyHit = polygons.Any(p => p.HitsSphere(sphere));
            if (anyHit) hits++;
            Assert.Equal(anyHit, bsp.SphereIntersectsSolid(sphere, centerCheck: false));

            PhysicsPolygon? struck = null, first = null;
            foreach (var p in polygons) // the leaf's order
            {
                bool moving = p.PosHitsSphere(sphere, movement, out _, out bool overlaps);
                if (overlaps) struck = p;
                if (moving)
                {
                    first = p;
                    break;
                }
            }
            bool hit = bsp.SphereIntersectsPoly(sphere, movement, out var bspHit, out _, out var negative);
            Assert.Equal(first != null, hit);
            Assert.Same(first, bspHit);
            Assert.Same(first == null ? struck : null, negative);

            var down = -Vector3.UnitZ * 0.3f;
            var moved = sphere;
            float interp = 1;
            PhysicsPolygon? walkedOn = null;
            foreach (var p in polygons)
            {
                if (!(MathF.Abs(p.Plane.Distance(moved.Center)) <= moved.Radius - Geometry.Epsilon)) continue;
                if (p.WalkableHitsSphere(moved, Vector3.UnitZ, 0.66f) && p.AdjustSphereToPlane(ref moved, down, ref interp)) walkedOn = p;
            }
            var bspMoved = sphere;
            float bspInterp = 1;
            bool changed = bsp.FindWalkable(ref bspMoved, down, Vector3.UnitZ, 0.66f, ref bspInterp, out var bspWalked);
            Assert.Equal(walkedOn != null, changed);
            Assert.Same(walkedOn, bspWalked);
            Assert.Equal(moved.Center, bspMoved.Center);
            Assert.Equal(interp, bspInterp);
        }
        output.WriteLine($"{onTheEdge} of 4,000 spheres on the edge of reach (within a millimetre a kilometre), {hits} touching a polygon");
        Assert.True(onTheEdge > 3_000 && hits > 1_000, $"the probes missed the edge: {onTheEdge} on it, {hits} hits");
    }

    private static Vector3 RandomUnit(Random rng)
    {
        while (true)
        {
            var v = new Vector3(rng.NextSingle() * 2 - 1, rng.NextSingle() * 2 - 1, rng.NextSingle() * 2 - 1);
            if (v.LengthSquared() is > 0.01f and <= 1) return Vector3.Normalize(v);
        }
    }
}
