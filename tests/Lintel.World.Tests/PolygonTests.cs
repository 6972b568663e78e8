using System.Numerics;
using CsCheck;
using Lintel.Dat.Records;
using Lintel.World.Bsp;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>The retail CPolygon primitives (physics-algorithms §3.4) against hand-computed cases.</summary>
public class PolygonTests
{
    private const float Eps = Geometry.Epsilon;
    private const float FloorZ = 0.66417414618662751f;
    private const float LandingZ = 0.0871557f;
    private static readonly Vector3 Up = Vector3.UnitZ;

    /// <summary>The unit square in z = 0, counter-clockwise seen from above, so its normal is +Z.</summary>
    private static PhysicsPolygon Square(int sidesType = 0) =>
        new(1, [new(0, 0, 0), new(1, 0, 0), new(1, 1, 0), new(0, 1, 0)], sidesType);

    private static PhysicsPolygon Ceiling() =>
        new(2, [new(0, 0, 0), new(0, 1, 0), new(1, 1, 0), new(1, 0, 0)], 0);

    private static PhysicsPolygon Wall() => // x = 0, facing +X
        new(3, [new(0, 0, 0), new(0, 1, 0), new(0, 1, 1), new(0, 0, 1)], 0);

    [Fact]
    public void Plane_FollowsTheWinding()
    {
        Assert.Equal(Vector3.UnitZ, Square().Plane.Normal);
        Assert.Equal(0, Square().Plane.D);
        Assert.Equal(-Vector3.UnitZ, Ceiling().Plane.Normal);
        Assert.Equal(Vector3.UnitX, Wall().Plane.Normal);
        // N × edge points into the polygon for every edge.
        var sq = Square();
        for (int i = 0, prev = 3; i < 4; prev = i, i++)
        {
            var inward = Vector3.Cross(sq.Plane.Normal, sq.Vertices[i] - sq.Vertices[prev]);
            Assert.True(Vector3.Dot(inward, new Vector3(0.5f, 0.5f, 0) - sq.Vertices[prev]) > 0);
        }
    }

    // ---------------------------------------------------------------- polygon_hits_sphere_slow_but_sure

    [Fact]
    public void HitsSpherePrecise_TouchingThePlane()
    {
        var sq = Square();
        const float r = 0.5f;
        float reach = r - Eps;
        Assert.True(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.5f, 0.5f, 0.3f), r), out var contact));
        Assert.Equal(new Vector3(0.5f, 0.5f, 0), contact);
        Assert.True(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.5f, 0.5f, reach), r), out _));    // |d| = r − ε: still a hit
        Assert.False(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.5f, 0.5f, r - Eps * 0.5f), r), out _)); // within ε of touching: no
        Assert.False(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.5f, 0.5f, r), r), out _));       // geometrically touching: no
        Assert.True(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.5f, 0.5f, -0.3f), r), out contact)); // from behind too
        Assert.Equal(new Vector3(0.5f, 0.5f, 0), contact);
        Assert.True(sq.HitsSphere(new Sphere(new Vector3(0.5f, 0.5f, 0.3f), r)));
    }

    [Fact]
    public void HitsSpherePrecise_CentreOnThePlane()
    {
        var sq = Square();
        Assert.True(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(0.25f, 0.75f, 0), 0.1f), out var contact));
        Assert.Equal(new Vector3(0.25f, 0.75f, 0), contact);
        Assert.True(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(1.4f, 0.5f, 0), 0.5f), out _));   // disk of radius r − ε reaches the edge
        Assert.False(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(1.5f, 0.5f, 0), 0.5f), out _));  // exactly r away: ε short
        Assert.False(sq.PolygonHitsSpherePrecise(new Sphere(new Vector3(2, 2, 0), 0.5f), out _));
    }

    // Sphere r = 0.5 at height 0.2 cuts a disk of radius √((0.5 − ε)² − 0.04) ≈ 0.45804 from the plane.
    [Theory]
    [InlineData(1.30f, 0.50f, true)]   // disk overlaps the x = 1 edge (0.30 beyond it)
    [InlineData(1.45f, 0.50f, true)]   // 0.45 beyond
    [InlineData(1.46f, 0.50f, false)]  // 0.46 beyond: farther than the disk radius
    [InlineData(-0.40f, 0.20f, true)]  // the x = 0 edge
    [InlineData(0.50f, 1.45f, true)]   // the y = 1 edge
    [InlineData(1.30f, 1.30f, true)]   // near the (1, 1) vertex: 0.424 from it, beside neither edge segment
    [InlineData(1.33f, 1.33f, false)]  // 0.467 from the vertex
    [InlineData(-0.30f, -0.30f, true)] // the (0, 0) vertex
    [InlineData(0.50f, 0.50f, true)]   // over the interior
    public void HitsSpherePrecise_DiskAgainstEdgesAndVertices(float x, float y, bool expected)
    {
        Assert.Equal(expected, Square().PolygonHitsSpherePrecise(new Sphere(new Vector3(x, y, 0.2f), 0.5f), out var contact));
        Assert.Equal(new Vector3(x, y, 0), contact);
    }

    /// <summary>For a convex polygon the disk test is "some point of the polygon lies within r − ε of the centre".</summary>
    [Fact]
    public void HitsSpherePrecise_AgreesWithClosestPoint()
    {
        var polygons = new[]
        {
            Square(),
            new PhysicsPolygon(4, BspGeometry.Face(new Vector3(-0.3f, 0.2f, 1), new(0, 0, 0), new(2, 0, 0.6f), new(2.5f, 1.5f, 0.45f), new(0.5f, 2, -0.25f)), 0), // z = 0.3x − 0.2y
            new PhysicsPolygon(5, BspGeometry.Face(new Vector3(-1, 1, 0.2f), new(0, 0, 0), new(1, 1, 0), new(0.5f, 0.5f, 1.5f)), 0),
        };
        var gen =
            from i in Gen.Int[0, polygons.Length - 1]
            from c in BspProp.Vec(-1.5f, 3f)
            from r in BspProp.Uniform(0.01f, 1.5f)
            select (polygons[i], new Sphere(c, r));
        int hits = 0, misses = 0;
        BspProp.ForAll(gen, 0x5EED_0101, 30_000, t =>
        {
            var (poly, s) = t;
            double distance = ClosestDistance(poly, s.Center);
            double reach = s.Radius - Eps;
            if (Math.Abs(distance - reach) < 1e-4) return; // too close to call in float
            bool expected = distance <= reach;
            Assert.Equal(expected, poly.PolygonHitsSpherePrecise(s, out _));
            if (expected) hits++;
            else misses++;
        });
        Assert.True(hits > 3000 && misses > 3000, $"hits {hits}, misses {misses}");
    }

    private static double ClosestDistance(PhysicsPolygon poly, Vector3 p)
    {
        var n = poly.Plane.Normal;
        var onPlane = p - n * poly.Plane.Distance(p);
        if (poly.PointInPolygon(onPlane)) return Math.Abs(poly.Plane.Distance(p));
        double best = double.MaxValue;
        var v = poly.Vertices;
        for (int i = 0, prev = v.Length - 1; i < v.Length; prev = i, i++)
        {
            var a = v[prev];
            var edge = v[i] - a;
            float t = Math.Clamp(Vector3.Dot(p - a, edge) / edge.LengthSquared(), 0, 1);
            best = Math.Min(best, Vector3.Distance(p, a + edge * t));
        }
        return best;
    }

    // ---------------------------------------------------------------- pos_hits_sphere

    [Fact]
    public void PosHitsSphere_OnlyMovingIntoTheFrontFace()
    {
        var sq = Square();
        var s = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);
        Assert.True(sq.PosHitsSphere(s, new Vector3(0, 0, -0.1f), out var contact, out bool overlaps));
        Assert.True(overlaps);
        Assert.Equal(new Vector3(0.5f, 0.5f, 0), contact);

        // Moving away, or along the plane: a negative hit — not a hit, but the overlap is reported.
        Assert.False(sq.PosHitsSphere(s, new Vector3(0, 0, 0.1f), out _, out overlaps));
        Assert.True(overlaps);
        Assert.False(sq.PosHitsSphere(s, new Vector3(0.1f, 0, 0), out _, out overlaps));
        Assert.True(overlaps);
        Assert.False(sq.PosHitsSphere(s, Vector3.Zero, out _, out overlaps));
        Assert.True(overlaps);

        // No overlap: neither.
        Assert.False(sq.PosHitsSphere(new Sphere(new Vector3(0.5f, 0.5f, 0.6f), 0.5f), new Vector3(0, 0, -0.1f), out _, out overlaps));
        Assert.False(overlaps);
    }

    [Theory]
    [InlineData(Polygon.SidesLandblock)]
    [InlineData(Polygon.SidesNone)]
    [InlineData(Polygon.SidesClockwise)]
    public void PosHitsSphere_IgnoresTheSidesType(int sidesType)
    {
        // Retail's sphere tests read only the movement against the normal: a sphere behind a polygon, moving further
        // behind it (against the normal), is a hit; moving up into its back face is a negative hit — for every sides type.
        var sq = Square(sidesType);
        var below = new Sphere(new Vector3(0.5f, 0.5f, -0.3f), 0.5f);
        Assert.True(sq.PosHitsSphere(below, new Vector3(0, 0, -0.1f), out _, out _));
        Assert.False(sq.PosHitsSphere(below, new Vector3(0, 0, 0.1f), out _, out bool overlaps));
        Assert.True(overlaps);
        Assert.True(sq.HitsSphere(below));
    }

    [Fact]
    public void PolygonHitsRay_CullsBackFacesOfSidesTypeZeroOnly()
    {
        var down = new Vector3(0, 0, -1);
        var up = new Vector3(0, 0, 1);
        foreach (int sides in (ReadOnlySpan<int>)[0, 1, 2, 3])
        {
            var sq = Square(sides);
            Assert.True(sq.PolygonHitsRay(new Vector3(0.5f, 0.5f, 1), down, out float t));
            Assert.Equal(1, t);
            Assert.Equal(sides != 0, sq.PolygonHitsRay(new Vector3(0.5f, 0.5f, -1), up, out _));
            Assert.False(sq.PolygonHitsRay(new Vector3(0.5f, 0.5f, -1), down, out _));  // behind the origin (t < 0)
            Assert.False(sq.PolygonHitsRay(new Vector3(0.5f, 0.5f, 1), Vector3.UnitX, out _)); // parallel
            Assert.False(sq.PolygonHitsRay(new Vector3(1.5f, 0.5f, 1), down, out _));   // misses the polygon
        }
    }

    // ---------------------------------------------------------------- walkable_hits_sphere, check_walkable

    private static PhysicsPolygon Slope(float nz)
    {
        // A plane through the origin with normal (√(1 − nz²), 0, nz).
        var n = new Vector3(MathF.Sqrt(1 - nz * nz), 0, nz);
        var along = Vector3.Normalize(Vector3.Cross(Vector3.UnitY, n));
        return new PhysicsPolygon(6, BspGeometry.Face(n, -along - Vector3.UnitY, along - Vector3.UnitY, along + Vector3.UnitY, -along + Vector3.UnitY), 0);
    }

    [Fact]
    public void WalkableHitsSphere_GatesOnTheAllowance()
    {
        var s = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);
        Assert.True(Square().WalkableHitsSphere(s, Up, FloorZ));
        Assert.False(Square().WalkableHitsSphere(s, Up, 1.0f));   // strictly greater than the allowance
        Assert.False(Square().WalkableHitsSphere(new Sphere(new Vector3(0.5f, 0.5f, 0.6f), 0.5f), Up, FloorZ));
        Assert.False(Wall().WalkableHitsSphere(new Sphere(new Vector3(0.3f, 0.5f, 0.5f), 0.5f), Up, LandingZ));
        Assert.False(Ceiling().WalkableHitsSphere(s, Up, LandingZ));

        var slope = Slope(0.6f); // steeper than FloorZ, flatter than LandingZ
        var onSlope = new Sphere(slope.Plane.Normal * 0.3f, 0.5f);
        Assert.True(slope.HitsSphere(onSlope));
        Assert.False(slope.WalkableHitsSphere(onSlope, Up, FloorZ));
        Assert.True(slope.WalkableHitsSphere(onSlope, Up, LandingZ));
    }

    [Theory]
    [InlineData(0.50f, 0.50f, true, true)]   // over the interior
    [InlineData(1.20f, 0.50f, true, true)]   // 0.2 beyond the x = 1 edge: within r/2
    [InlineData(1.30f, 0.50f, true, false)]  // 0.3 beyond: within r, not within r/2
    [InlineData(1.60f, 0.50f, false, false)] // beyond r
    [InlineData(1.20f, 1.10f, true, true)]   // beside no edge segment, 0.224 from the (1, 1) vertex: retail keeps scanning
    [InlineData(1.40f, 1.30f, true, false)]  // 0.5 from the vertex (√0.25): within r (≤), not r/2
    [InlineData(1.40f, 1.40f, false, false)]
    public void CheckWalkable_ProjectsAlongUp(float x, float y, bool walkable, bool small)
    {
        var sq = Square();
        foreach (float z in (ReadOnlySpan<float>)[0.3f, 5f, -2f]) // the height does not matter: the centre is projected along up
        {
            var s = new Sphere(new Vector3(x, y, z), 0.5f);
            Assert.Equal(walkable, sq.CheckWalkable(s, Up));
            Assert.Equal(small, sq.CheckSmallWalkable(s, Up));
        }
    }

    [Fact]
    public void CheckWalkable_GateIsOnTheUnsignedAngle()
    {
        var s = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);
        Assert.False(Wall().CheckWalkable(new Sphere(new Vector3(0.3f, 0.5f, 0.5f), 0.5f), Up)); // N·up = 0
        Assert.False(Square().CheckWalkable(s, new Vector3(1, 0, Eps * 0.5f)));                  // |N·up| < ε
        // Retail tests |N·up| ≥ ε (ACE: N·up ≥ ε), so a downward-facing polygon passes this check on its own;
        // walkable_hits_sphere's allowance is what keeps ceilings out of hits_walkable.
        Assert.True(Ceiling().CheckWalkable(s, Up));
        Assert.True(Ceiling().CheckSmallWalkable(s, Up));
    }

    [Fact]
    public void CheckWalkable_OnASlopeProjectsVertically()
    {
        var slope = Slope(0.8f);
        // The slope's edges at ±along are 1 unit from the origin in-plane; a point straight above the origin projects to it.
        Assert.True(slope.CheckSmallWalkable(new Sphere(new Vector3(0, 0, 3), 0.5f), Up));
        Assert.True(slope.CheckWalkable(new Sphere(new Vector3(0, 1.3f, 3), 0.5f), Up));
        Assert.False(slope.CheckSmallWalkable(new Sphere(new Vector3(0, 1.3f, 3), 0.5f), Up));
    }

    // ---------------------------------------------------------------- adjust_sphere_to_plane

    [Fact]
    public void AdjustSphereToPlane_BacksOutAlongTheMovement()
    {
        var sq = Square();
        // Penetrating 0.2, moving (0.3, 0, −0.4): t = −0.2 / −0.4 = 0.5, centre −= movement·t, interp 1 → 0.5.
        var s = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);
        float interp = 1;
        Assert.True(sq.AdjustSphereToPlane(ref s, new Vector3(0.3f, 0, -0.4f), ref interp));
        Assert.Equal(0.35f, s.Center.X, 5);
        Assert.Equal(0.5f, s.Center.Y);
        Assert.Equal(0.5f, s.Center.Z, 5);
        Assert.Equal(0.5f, s.Radius);
        Assert.Equal(0.5f, interp, 5);

        // The remaining fraction scales the current interpolation.
        s = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);
        interp = 0.5f;
        Assert.True(sq.AdjustSphereToPlane(ref s, new Vector3(0, 0, -0.4f), ref interp));
        Assert.Equal(0.25f, interp, 5);
    }

    [Fact]
    public void AdjustSphereToPlane_Rejections()
    {
        var sq = Square();
        var start = new Sphere(new Vector3(0.5f, 0.5f, 0.3f), 0.5f);

        void Refused(Sphere sphere, Vector3 movement)
        {
            var s = sphere;
            float interp = 1;
            Assert.False(sq.AdjustSphereToPlane(ref s, movement, ref interp));
            Assert.Equal(sphere, s);
            Assert.Equal(1, interp);
        }

        Refused(start, new Vector3(0.3f, 0, 0));               // parallel: |m| ≤ ε
        Refused(start, new Vector3(0.3f, 0, -Eps));            // |m| = ε exactly
        Refused(new Sphere(new Vector3(0.5f, 0.5f, 0.6f), 0.5f), new Vector3(0, 0, -0.4f)); // not penetrating: f = 1.25 ≥ 1
        Refused(start, new Vector3(0, 0, -0.1f));              // t = 2, f = −1 < −0.5
        Refused(new Sphere(new Vector3(0.5f, 0.5f, 0.0625f), 0.5f), new Vector3(0, 0, -0.25f)); // t = 1.75, f = −0.75

        // f = −0.5 exactly is accepted (t = 1.5).
        var s = new Sphere(new Vector3(0.5f, 0.5f, 0.125f), 0.5f);
        float interp = 1;
        Assert.True(sq.AdjustSphereToPlane(ref s, new Vector3(0, 0, -0.25f), ref interp));
        Assert.Equal(-0.5f, interp);
        Assert.Equal(0.5f, s.Center.Z);
        Assert.Equal(PhysicsPolygon.MinWalkInterp, interp);

        // Just past ε the movement counts.
        s = start;
        interp = 1;
        Assert.True(sq.AdjustSphereToPlane(ref s, new Vector3(0, 0, -0.4f), ref interp));
    }

    [Fact]
    public void AdjustSphereToPlane_MovingAlongTheNormalUsesMinusRMinusP()
    {
        // m > 0: retail uses the penetration −r − p. Centre 0.75 behind, r = 0.5, moving +0.5 along N:
        // t = (−0.5 + 0.75) / 0.5 = 0.5, so the centre moves back along the movement to z = −1 (plane distance 2p + r).
        var sq = Square();
        var s = new Sphere(new Vector3(0.5f, 0.5f, -0.75f), 0.5f);
        float interp = 1;
        Assert.True(sq.AdjustSphereToPlane(ref s, new Vector3(0, 0, 0.5f), ref interp));
        Assert.Equal(-1.0f, s.Center.Z);
        Assert.Equal(0.5f, interp);

        // A sphere in reach of the plane (|p| < r) moving along N is never adjusted (t < 0, so f > interp).
        s = new Sphere(new Vector3(0.5f, 0.5f, -0.3f), 0.5f);
        interp = 1;
        Assert.False(sq.AdjustSphereToPlane(ref s, new Vector3(0, 0, 0.5f), ref interp));
    }

    // ---------------------------------------------------------------- find_crossed_edge

    [Fact]
    public void FindCrossedEdge_ReturnsTheInwardEdgeNormal()
    {
        var sq = Square();
        Assert.True(sq.FindCrossedEdge(new Sphere(new Vector3(1.3f, 0.5f, 2), 0.5f), Up, out var normal));
        Assert.Equal(-Vector3.UnitX, normal);                                    // N × (edge (1,0)→(1,1)), normalised
        Assert.True(sq.FindCrossedEdge(new Sphere(new Vector3(0.5f, -0.2f, 0), 0.5f), Up, out normal));
        Assert.Equal(Vector3.UnitY, normal);
        // Outside two edges: the first in vertex order (last→first, then 0→1, …) wins.
        Assert.True(sq.FindCrossedEdge(new Sphere(new Vector3(1.3f, 1.3f, 0), 0.5f), Up, out normal));
        Assert.Equal(-Vector3.UnitX, normal);
        Assert.False(sq.FindCrossedEdge(new Sphere(new Vector3(0.5f, 0.5f, 9), 0.5f), Up, out _));
        Assert.False(sq.FindCrossedEdge(new Sphere(new Vector3(1.3f, 0.5f, 0), 0.5f), Vector3.UnitX, out _)); // up in the plane
        // A ceiling still projects (|N·up| ≥ ε); its N × edge is also inward.
        Assert.True(Ceiling().FindCrossedEdge(new Sphere(new Vector3(1.3f, 0.5f, 2), 0.5f), Up, out normal));
        Assert.Equal(-Vector3.UnitX, normal);
    }

    // ---------------------------------------------------------------- point_in_poly2D, point_in_polygon

    [Fact]
    public void PointInPoly2D_BoundaryInclusive_SideSelectsWinding()
    {
        var ccw = Square();
        Assert.True(ccw.PointInPoly2D(new Vector3(0.5f, 0.5f, 0), Sidedness.Front));
        Assert.True(ccw.PointInPoly2D(new Vector3(0.5f, 0.5f, 100), Sidedness.Front)); // z ignored
        Assert.True(ccw.PointInPoly2D(new Vector3(1, 0.5f, 0), Sidedness.Front));      // on an edge
        Assert.True(ccw.PointInPoly2D(new Vector3(1, 1, 0), Sidedness.Front));         // on a vertex
        Assert.False(ccw.PointInPoly2D(new Vector3(1.01f, 0.5f, 0), Sidedness.Front));
        Assert.False(ccw.PointInPoly2D(new Vector3(0.5f, 0.5f, 0), Sidedness.Behind)); // wrong winding for that side

        var cw = Ceiling(); // same square, clockwise seen from +Z
        Assert.True(cw.PointInPoly2D(new Vector3(0.5f, 0.5f, 0), Sidedness.Behind));
        Assert.True(cw.PointInPoly2D(new Vector3(0, 0.5f, 0), Sidedness.Close));
        Assert.False(cw.PointInPoly2D(new Vector3(-0.01f, 0.5f, 0), Sidedness.Behind));
        Assert.False(cw.PointInPoly2D(new Vector3(0.5f, 0.5f, 0), Sidedness.Front));

        // A triangle.
        var tri = new PhysicsPolygon(7, [new(0, 0, 0), new(2, 0, 1), new(0, 2, 3)], 0);
        Assert.True(tri.PointInPoly2D(new Vector3(0.9f, 0.9f, -5), Sidedness.Front));
        Assert.True(tri.PointInPoly2D(new Vector3(1, 1, 0), Sidedness.Front));
        Assert.False(tri.PointInPoly2D(new Vector3(1.1f, 1, 0), Sidedness.Front));
    }

    [Fact]
    public void PointInPolygon_BoundaryInclusive()
    {
        var sq = Square();
        Assert.True(sq.PointInPolygon(new Vector3(0.5f, 0.5f, 0)));
        Assert.True(sq.PointInPolygon(new Vector3(1, 1, 0)));
        Assert.True(sq.PointInPolygon(new Vector3(0, 0.3f, 0)));
        Assert.False(sq.PointInPolygon(new Vector3(1.1f, 0.5f, 0)));
        Assert.False(sq.PointInPolygon(new Vector3(0.5f, -0.001f, 0)));
    }

    // ---------------------------------------------------------------- adjust_to_placement_poly

    [Theory]
    [InlineData(0.2f, false, false, 0.5f)]  // no solid check: always +radius
    [InlineData(-0.2f, false, false, 0.5f)]
    [InlineData(0.2f, false, true, 0.5f)]   // in front, centre not in solid: +radius
    [InlineData(-0.2f, false, true, -0.5f)] // behind: −radius
    [InlineData(0f, false, true, -0.5f)]    // on the plane counts as behind
    [InlineData(0.2f, true, true, -0.5f)]   // centre in solid: −radius
    [InlineData(-0.2f, true, true, 0.5f)]   // in solid and behind: the two flips cancel (retail)
    public void AdjustToPlacementPoly_PushesAlongTheNormal(float z, bool centerSolid, bool solidCheck, float expectedZ)
    {
        var sq = Square();
        var struck = new Sphere(new Vector3(0.5f, 0.5f, z), 0.3f);
        var other = new Sphere(new Vector3(2, 3, z + 1), 0.4f);
        sq.AdjustToPlacementPoly(ref struck, ref other, 0.5f, centerSolid, solidCheck);
        Assert.Equal(new Vector3(0.5f, 0.5f, expectedZ), struck.Center);
        Assert.Equal(0.3f, struck.Radius);
        Assert.Equal(new Vector3(2, 3, z + 1 + (expectedZ - z)), other.Center);
        Assert.Equal(0.4f, other.Radius);
    }

    // ---------------------------------------------------------------- FromDat

    [Fact]
    public void FromDat_ResolvesVertexIds()
    {
        var vertices = new VertexArray();
        vertices.Vertices.Add(new SWVertex { Id = 10, Position = new Vector3(0, 0, 1) });
        vertices.Vertices.Add(new SWVertex { Id = 11, Position = new Vector3(1, 0, 1) });
        vertices.Vertices.Add(new SWVertex { Id = 12, Position = new Vector3(0, 1, 1) });
        var dat = new Polygon { Id = 7, SidesType = Polygon.SidesNone, VertexIds = [10, 11, 12] };
        var p = PhysicsPolygon.FromDat(dat, vertices);
        Assert.Equal(7, p.Id);
        Assert.Equal(Polygon.SidesNone, p.SidesType);
        Assert.Equal(new Vector3[] { new(0, 0, 1), new(1, 0, 1), new(0, 1, 1) }, p.Vertices);
        Assert.Equal(Vector3.UnitZ, p.Plane.Normal);
        Assert.Equal(-1, p.Plane.D, 6);

        dat.VertexIds[2] = 13;
        Assert.Throws<WorldDataException>(() => PhysicsPolygon.FromDat(dat, vertices));
    }
}
