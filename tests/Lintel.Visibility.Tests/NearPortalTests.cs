using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Visibility.Tests;

/// <summary>
/// Issue 22 item 1: a portal the eye is within the near plane's distance of (or has just crossed) never loses what lies
/// behind it. The region kept is exactly the screen area whose rays pass through the portal polygon, judged here by
/// intersecting rays with the world polygon itself; the degenerate poses (in the plane, on an edge, edge-on) have a
/// defined answer too.
/// </summary>
public class NearPortalTests : IClassFixture<LineWorld>
{
    private readonly LineWorld _w;

    public NearPortalTests(LineWorld w) => _w = w;

    /// <summary>The door from a to b in landblock space (the plane y = 103, 1.2 m wide round x = 99, 2.2 m high).</summary>
    private Vector3[] DoorAB()
    {
        var a = _w.Graph.GetEnvCell(_w.A)!;
        var portal = a.Portals.Single(p => p.OtherCell == _w.B);
        return a.Structure.PortalPolygons[portal.PolygonIndex].Vertices.Select(a.Frame.LocalToGlobal).ToArray();
    }

    /// <summary>The street door of a (the plane y = 99).</summary>
    private Vector3[] StreetDoor()
    {
        var a = _w.Graph.GetEnvCell(_w.A)!;
        var portal = a.Portals.Single(p => p.ExitsToOutside);
        return a.Structure.PortalPolygons[portal.PolygonIndex].Vertices.Select(a.Frame.LocalToGlobal).ToArray();
    }

    private static Vector3 Ray(Camera c, Vector2 ndc)
    {
        float t = c.TanHalfFov;
        return Vector3.Normalize(c.Forward + c.Right * (ndc.X * t * c.Aspect) + c.Up * (ndc.Y * t));
    }

    /// <summary>Does the ray pass through the polygon, by at least <paramref name="margin"/> from its edges (−margin: within margin outside)?</summary>
    private static bool Through(Vector3[] poly, Vector3 eye, Vector3 dir, float margin)
    {
        var n = Vector3.Normalize(Vector3.Cross(poly[1] - poly[0], poly[2] - poly[0]));
        float denom = Vector3.Dot(n, dir);
        if (MathF.Abs(denom) < 1e-9f) return false;
        float t = Vector3.Dot(n, poly[0] - eye) / denom;
        if (t <= 0) return false;
        var p = eye + dir * t;
        for (int i = 0; i < poly.Length; i++)
        {
            var e = poly[(i + 1) % poly.Length] - poly[i];
            var inward = Vector3.Normalize(Vector3.Cross(n, e));
            if (Vector3.Dot(p - poly[i], inward) < margin) return false;
        }
        return true;
    }

    private static IEnumerable<Vector2> ScreenSamples(int n = 41)
    {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                yield return new Vector2(-0.99f + 1.98f * i / (n - 1), -0.99f + 1.98f * j / (n - 1));
    }

    private static ScreenRegion RegionOf(FramePlan plan, CellId cell) =>
        new([.. plan.Steps.Where(s => s.Kind == PlanStepKind.Cell && s.Cell == cell).SelectMany(s => s.Region.Polygons)]);

    /// <summary>Every screen sample whose ray clearly passes through the polygon is in the region, and every one whose ray clearly misses it is not.</summary>
    private static (int Through, int Missed) AssertExact(ScreenRegion region, Camera cam, Vector3[] poly, string what)
    {
        int through = 0, missed = 0;
        foreach (var s in ScreenSamples())
        {
            var dir = Ray(cam, s);
            if (Through(poly, cam.Eye, dir, 2e-3f))
            {
                through++;
                Assert.True(region.Contains(s), $"{what}: the ray through {s} passes through the portal but is outside the region");
            }
            else if (!Through(poly, cam.Eye, dir, -2e-3f))
            {
                missed++;
                Assert.False(region.Contains(s), $"{what}: the ray through {s} misses the portal but is inside the region");
            }
        }
        return (through, missed);
    }

    [Theory]
    [InlineData(0.049f, 80, 0)] // just inside the near distance, looking almost along the wall
    [InlineData(0.02f, 60, -30)]
    [InlineData(0.005f, 85, 10)]
    [InlineData(0.001f, 30, 0)]
    [InlineData(0.0003f, 89, 0)] // just outside retail's on-plane band
    [InlineData(0.02f, 0, -89)] // looking straight down beside the door
    [InlineData(0.02f, 0, 89)]
    public void AnEyeWithinTheNearDistanceOfADoorwayKeepsExactlyTheRaysThroughIt(float gap, float yaw, float pitch)
    {
        var door = DoorAB();
        var pv = new PView(_w.Graph);
        var cam = LineWorld.Cam(99.3f, 103 - gap, 1.4f, yaw, pitch);
        var plan = pv.BuildFrame(cam, _w.A);
        var (through, _) = AssertExact(RegionOf(plan, _w.B), cam, door, $"gap {gap} yaw {yaw} pitch {pitch}");
        Assert.True(through > 0 || pitch is > 80 or < -80, "the poses look through the door");
    }

    [Fact]
    public void AnEyeInTheDoorwaysPlaneSeesTheNextRoomInTheHalfOfTheScreenFacingIt()
    {
        var pv = new PView(_w.Graph);
        foreach (float yaw in new[] { 0f, 45, 90, 135, 170, 270 })
        {
            foreach (float dy in new[] { 0f, -1e-4f }) // in the plane, and within retail's on-plane band on a's side
            {
                var cam = LineWorld.Cam(99.2f, 103 + dy, 1.1f, yaw, 10);
                var plan = pv.BuildFrame(cam, _w.A);
                var region = RegionOf(plan, _w.B);
                foreach (var s in ScreenSamples())
                {
                    float towardsB = Ray(cam, s).Y;
                    if (towardsB > 1e-3f) Assert.True(region.Contains(s), $"yaw {yaw}, dy {dy}: {s} looks into b but is not in b's region");
                    else if (towardsB < -1e-3f) Assert.False(region.Contains(s), $"yaw {yaw}, dy {dy}: {s} looks back into a but is in b's region");
                }
            }
            // A hair past the plane, b's own walls round the opening are in view at grazing angles on a's side: b gets it all.
            var past = RegionOf(pv.BuildFrame(LineWorld.Cam(99.2f, 103 + 1e-4f, 1.1f, yaw, 10), _w.A), _w.B);
            Assert.All(ScreenSamples(9), s => Assert.True(past.Contains(s), $"yaw {yaw}: 0.1 mm past the plane, {s} is not in b's region"));
        }
    }

    [Fact]
    public void AnEyeOnTheDoorwaysEdgeOrSeeingItEdgeOnGetsADefinedAnswer()
    {
        var pv = new PView(_w.Graph);
        var door = DoorAB();
        float xMin = door.Min(v => v.X), xMax = door.Max(v => v.X), top = door.Max(v => v.Z);
        // On the jamb line and on the lintel line, in the plane: the door's edge counts as the door (the half-screen).
        foreach (var eye in new[] { new Vector3(xMin, 103, 1.2f), new Vector3(xMax, 103, 1.2f), new Vector3(99, 103, top), new Vector3(xMin, 103, top) })
        {
            var plan = pv.BuildFrame(LineWorld.Cam(eye.X, eye.Y, eye.Z, 20, 0), _w.A);
            var region = RegionOf(plan, _w.B);
            Assert.False(region.IsEmpty, $"on the edge at {eye}");
            Assert.All(region.Polygons.SelectMany(p => p.Vertices), v => Assert.True(float.IsFinite(v.X) && float.IsFinite(v.Y) && MathF.Abs(v.X) <= 1 && MathF.Abs(v.Y) <= 1));
        }
        // In the plane beside the door (inside the wall's plane, 0.3 m past the jamb): the door is edge-on, b is not seen.
        foreach (float yaw in new[] { 0f, 30, 90, 270, 330 })
        {
            var plan = pv.BuildFrame(LineWorld.Cam(xMax + 0.3f, 103, 1.2f, yaw, 0), _w.A);
            Assert.DoesNotContain(_w.B, plan.VisibleCells);
        }
    }

    [Fact]
    public void AnEyeJustPastTheDoorwayStillSeesTheNextRoomWhateverItLooksAt()
    {
        var pv = new PView(_w.Graph);
        var rng = new Random(2201);
        for (int i = 0; i < 200; i++)
        {
            float past = 3e-4f + rng.NextSingle() * (Camera.NearPlane - 4e-4f);
            var cam = LineWorld.Cam(98.6f + rng.NextSingle() * 0.8f, 103 + past, 0.3f + rng.NextSingle() * 1.7f, rng.NextSingle() * 360, rng.NextSingle() * 170 - 85);
            var plan = pv.BuildFrame(cam, _w.A); // the root lags the eye by less than the near plane's distance
            var region = RegionOf(plan, _w.B);
            Assert.True(region.Contains(Vector2.Zero) && region.Contains(new Vector2(0.98f, 0.98f)) && region.Contains(new Vector2(-0.98f, -0.98f)), $"pose {i}: {past} m past the door, b does not get the whole view");
        }
        // Well past the door the root is simply wrong: nothing is promised through a portal behind the eye.
        var far = pv.BuildFrame(LineWorld.Cam(99, 103.2f, 1.4f, 0, 0), _w.A);
        Assert.DoesNotContain(_w.B, far.VisibleCells);
    }

    [Theory]
    [InlineData(0.03f, 60, 0)]
    [InlineData(0.004f, 80, -20)]
    [InlineData(0.0003f, 85, 0)]
    public void FromTheStreetADoorWithinTheNearDistanceShowsExactlyTheRaysThroughIt(float gap, float yaw, float pitch)
    {
        var door = StreetDoor();
        var pv = new PView(_w.Graph);
        var street = LandDefs.GetOutsideCellId(new CellId(0xA9B4FFFF), new Vector3(99, 99 - gap, 0));
        var cam = LineWorld.Cam(99.2f, 99 - gap, 1.3f, yaw, pitch);
        var plan = pv.BuildFrame(cam, street);
        Assert.True(plan.Root.IsLandCell);
        var doorRegion = new ScreenRegion([.. plan.Steps.Where(s => s.Kind == PlanStepKind.ClearDepth).SelectMany(s => s.Region.Polygons)]);
        var (through, _) = AssertExact(doorRegion, cam, door, $"street, gap {gap}");
        Assert.True(through > 0);
        AssertExact(RegionOf(plan, _w.A), cam, door, $"street, gap {gap}, the room");
    }

    [Fact]
    public void FromTheStreetAnEyeInOrJustPastTheDoorsPlaneSeesTheRoom()
    {
        var pv = new PView(_w.Graph);
        var street = LandDefs.GetOutsideCellId(new CellId(0xA9B4FFFF), new Vector3(99, 98, 0));
        var inPlane = pv.BuildFrame(LineWorld.Cam(99.1f, 99, 1.3f, 70, 0), street);
        var half = RegionOf(inPlane, _w.A);
        Assert.True(half.Contains(new Vector2(-0.5f, 0)) && !half.Contains(new Vector2(0.9f, 0)), "in the door's plane looking along it, the room fills the part of the screen facing it (left of x ≈ 0.29)");
        var past = pv.BuildFrame(LineWorld.Cam(99.1f, 99.02f, 1.3f, 200, 0), street); // 2 cm inside, root still the street
        Assert.True(RegionOf(past, _w.A).Contains(Vector2.Zero), "just past the door the room fills the view");
    }

    /// <summary>Random eyes within the near distance of the doorway, either side, and random looks: never a ray through the door that b's region lacks.</summary>
    [Fact]
    public void NoRayThroughTheDoorwayFromNearItIsEverLost()
    {
        var door = DoorAB();
        var pv = new PView(_w.Graph);
        var rng = new Random(2202);
        int checkedRays = 0;
        for (int i = 0; i < 3000; i++)
        {
            float s = rng.Next(8) == 0 ? 0 : (rng.NextSingle() * 2 - 1) * Camera.NearPlane;
            var eye = new Vector3(98.4f + rng.NextSingle() * 1.2f, 103 - s, 0.05f + rng.NextSingle() * 2.1f);
            var cam = LineWorld.Cam(eye.X, eye.Y, eye.Z, rng.NextSingle() * 360, rng.NextSingle() * 178 - 89);
            var region = RegionOf(pv.BuildFrame(cam, _w.A), _w.B);
            for (int r = 0; r < 16; r++)
            {
                var ndc = new Vector2(rng.NextSingle() * 1.98f - 0.99f, rng.NextSingle() * 1.98f - 0.99f);
                var dir = Ray(cam, ndc);
                bool intoB = s > 0 ? Through(door, eye, dir, 2e-3f) : dir.Y > 1e-3f; // in or past the plane: every ray into b's side
                if (!intoB) continue;
                checkedRays++;
                Assert.True(region.Contains(ndc), $"pose {i} (eye {eye}, {s} m before the plane, yaw {cam.YawDegrees}, pitch {cam.PitchDegrees}): the ray through {ndc} goes into b, outside b's region");
            }
        }
        Assert.True(checkedRays > 5000, $"{checkedRays} rays");
    }
}
