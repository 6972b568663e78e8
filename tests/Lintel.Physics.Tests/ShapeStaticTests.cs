using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.Samples;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Static objects whose Setup has no part with a physics BSP collide through the Setup's own shapes (retail
/// <c>CPhysicsObj::FindObjCollisions</c>): its CylSpheres if it has any, else its Spheres, at the object's frame and
/// scale (<c>CCylSphere::intersects_sphere</c>, <c>CSphere::intersects_sphere</c>).
/// </summary>
public sealed class ShapeStaticTests
{
    private const ushort Block = 0x3434;
    private const float Foot = 0.48f;
    private const float SubStep = 2.5f / 30 + 0.001f; // one sub-step at walking speed, 1/30 s ticks
    private static readonly Vector3 Origin = new(99, 99, 0);

    private const uint Post = 0x02000D10;    // a cylsphere 0.3 m wide, 2.5 m tall
    private const uint Ball = 0x02000D20;    // a sphere 0.6 m in radius resting on the floor
    private const uint Stool = 0x02000D30;   // a cylsphere 0.6 m wide, 0.3 m tall: within the step-up height
    private const uint Drum = 0x02000D40;    // a cylsphere 0.6 m wide, 1 m tall
    private const uint Dome = 0x02000D50;    // a sphere 1 m in radius resting on the ground
    private const uint Pillar = 0x01000D60;  // a GfxObj box with a physics BSP
    private const uint Pillared = 0x02000D70; // the pillar as part 0, and a cylsphere 2.5 m west that must not collide
    private const uint Both = 0x02000D80;    // a cylsphere at its origin and a sphere 2.5 m east that must not collide

    private static readonly IDatRecord[] Models =
    [
        Cyl(Post, 0.3f, 2.5f),
        new Setup { Id = Ball, Spheres = [new DatSphere(new Vector3(0, 0, 0.6f), 0.6f)] },
        Cyl(Stool, 0.6f, 0.3f),
        Cyl(Drum, 0.6f, 1f),
        new Setup { Id = Dome, Spheres = [new DatSphere(new Vector3(0, 0, 1), 1)] },
        Props.Box(Pillar, new Box3(new(-0.3f, -0.3f, 0), new(0.3f, 0.3f, 2.5f)), 0x08000100),
        new Setup
        {
            Id = Pillared,
            Parts = [Pillar],
            PlacementFrames = [new PlacementFrame { Placement = 0x65, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity] } }],
            CylSpheres = [new CylSphere(new Vector3(-2.5f, 0, 0), 0.3f, 2.5f)],
        },
        new Setup
        {
            Id = Both,
            CylSpheres = [new CylSphere(Vector3.Zero, 0.3f, 2.5f)],
            Spheres = [new DatSphere(new Vector3(2.5f, 0, 0.6f), 0.6f)],
        },
    ];

    private static Setup Cyl(uint id, float radius, float height) => new() { Id = id, CylSpheres = [new CylSphere(Vector3.Zero, radius, height)] };

    /// <summary>A 10 × 10 × 3 m room at <see cref="Origin"/> (floor z = 0) with the given statics (structure space).</summary>
    private static TempWorld Hall(out CellId hall, params (uint Model, Vector3 At)[] statics)
    {
        var s = new StructureBuilder("hall", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        var room = s.AddRoom("hall", new Box3(new(-5, 0, 0), new(5, 10, 3)));
        foreach (var (model, at) in statics) s.AddStatic(room, model, at);
        var built = s.Build();
        hall = new CellId(built.CellId("hall"));
        return new TempWorld(Block, (x, y) => 0, Models, built);
    }

    /// <summary>Walks a person from <paramref name="start"/> for <paramref name="ticks"/> ticks of 1/30 s; every committed position, and the deepest penetration seen.</summary>
    private static List<Vector3> Walk(CellGraph graph, Position start, Vector3 velocity, int ticks, out PhysicsBody body, out float deepest)
    {
        body = new PhysicsBody(graph, TerrainWorld.Person);
        body.Place(start);
        var track = new List<Vector3> { body.Position.Origin };
        deepest = Penetration.Measure(graph, body);
        for (int i = 0; i < ticks; i++)
        {
            body.Tick(1 / 30.0, velocity);
            track.Add(body.Position.Origin);
            deepest = MathF.Max(deepest, Penetration.Measure(graph, body));
        }
        return track;
    }

    private static float Across(Vector3 p, Vector3 axis) => new Vector2(p.X - axis.X, p.Y - axis.Y).Length();

    private static float FootDistance(Vector3 p, Vector3 center) => Vector3.Distance(p + new Vector3(0, 0, Foot), center);

    private static float HeadDistance(Vector3 p, Vector3 center) => Vector3.Distance(p + new Vector3(0, 0, 1.2f), center);

    [Fact]
    public void TheCellCarriesTheShapesOfSetupsWithoutAPhysicsBsp()
    {
        using var world = Hall(out var id, (Post, new(0, 5, 0)), (Ball, new(-3, 5, 0)), (Pillared, new(3, 2, 0)), (Both, new(-3, 8, 0)));
        var cell = world.Graph.GetEnvCell(id)!;
        Assert.Single(cell.StaticParts); // the pillar: a Setup with a physics BSP collides by its parts only
        Assert.Equal(3, cell.StaticShapes.Count);
        var post = cell.StaticShapes.Single(s => s.SetupId == Post);
        Assert.Equal(StaticShapeKind.CylSphere, post.Kind);
        Assert.Equal(Origin + new Vector3(0, 5, 0), post.PlacedCenter);
        Assert.Equal((0.3f, 2.5f, 1f), (post.PlacedRadius, post.PlacedHeight, post.Scale));
        var ball = cell.StaticShapes.Single(s => s.SetupId == Ball);
        Assert.Equal(StaticShapeKind.Sphere, ball.Kind);
        Assert.Equal(Origin + new Vector3(-3, 5, 0.6f), ball.PlacedCenter);
        Assert.Equal(StaticShapeKind.CylSphere, cell.StaticShapes.Single(s => s.SetupId == Both).Kind); // CylSpheres win over Spheres
    }

    [Fact]
    public void WalkingIntoACylSphereStopsAtTheRadiusSum()
    {
        using var world = Hall(out var hall, (Post, new(0, 5, 0)));
        var axis = Origin + new Vector3(0, 5, 0);
        var track = Walk(world.Graph, new Position(hall, Origin + new Vector3(0, 8, 0)), new Vector3(0, -2.5f, 0), 60, out var body, out float deepest);
        const float stop = 0.3f + Foot;
        Assert.All(track, p => Assert.True(Across(p, axis) >= stop - 0.001f, $"inside the post at {p}"));
        Assert.InRange(Across(body.Position.Origin, axis), stop - 0.001f, stop + SubStep);
        Assert.True(body.Position.Origin.Y > axis.Y, "went through the post");
        Assert.InRange(deepest, 0, 0.001f);
        Assert.True(body.OnWalkable);
        Assert.Equal(hall, body.Cell!.Id);
    }

    [Fact]
    public void WalkingAtACylSphereOffCentreSlidesRoundIt()
    {
        using var world = Hall(out var hall, (Post, new(0, 5, 0)));
        var axis = Origin + new Vector3(0, 5, 0);
        var track = Walk(world.Graph, new Position(hall, Origin + new Vector3(0.4f, 9, 0)), new Vector3(0, -2.5f, 0), 75, out var body, out float deepest);
        const float stop = 0.3f + Foot;
        Assert.All(track, p => Assert.True(Across(p, axis) >= stop - 0.001f, $"inside the post at {p}"));
        var end = body.Position.Origin - Origin;
        Assert.True(end.Y < 5 - stop - 0.5f, $"did not get round the post: stopped at {end}");
        Assert.InRange(end.X, stop - 0.002f, 1f); // pushed aside to clear it, then on straight
        Assert.InRange(deepest, 0, 0.001f);
        Assert.True(body.OnWalkable);
    }

    [Fact]
    public void ASphereOnlyStaticBlocksTheBody()
    {
        using var world = Hall(out var hall, (Ball, new(0, 5, 0)));
        var center = Origin + new Vector3(0, 5, 0.6f);
        var track = Walk(world.Graph, new Position(hall, Origin + new Vector3(0, 8, 0)), new Vector3(0, -2.5f, 0), 60, out var body, out float deepest);
        const float stop = 0.6f + Foot;
        Assert.All(track, p => Assert.True(FootDistance(p, center) >= stop - 0.001f, $"inside the ball at {p}"));
        Assert.InRange(FootDistance(body.Position.Origin, center), stop - 0.001f, stop + SubStep);
        Assert.InRange(deepest, 0, 0.001f);
        Assert.True(body.OnWalkable);
        Assert.Equal(0, body.Position.Origin.Z, 3); // slid against, not climbed
    }

    [Fact]
    public void ASetupCollidesByItsCylSpheresOverItsSpheresAndByItsBspOverBoth()
    {
        // Both stands at x = −2.5 with its (ignored) sphere at x = 0; Pillared at x = 2.5 with its (ignored) cylsphere at x = 0.
        using var world = Hall(out var hall, (Both, new(-2.5f, 5, 0)), (Pillared, new(2.5f, 5, 0)));
        var through = Walk(world.Graph, new Position(hall, Origin + new Vector3(0, 8, 0)), new Vector3(0, -2.5f, 0), 60, out var free, out _);
        Assert.True(free.Position.Origin.Y - Origin.Y < 5 - 1.5f, $"stopped by a shape that does not collide, at {free.Position.Origin - Origin}");
        Assert.All(through, p => Assert.Equal(Origin.X, p.X, 3));

        var axis = Origin + new Vector3(-2.5f, 5, 0);
        Walk(world.Graph, new Position(hall, Origin + new Vector3(-2.5f, 8, 0)), new Vector3(0, -2.5f, 0), 60, out var blocked, out _);
        Assert.InRange(Across(blocked.Position.Origin, axis), 0.78f - 0.001f, 0.78f + SubStep);
    }

    [Theory]
    [InlineData(StaticShapeKind.CylSphere)]
    [InlineData(StaticShapeKind.Sphere)]
    public void TheObjectsScaleIsApplied(StaticShapeKind kind)
    {
        // Dat static objects carry no scale (1); a scaled one (scenery, a caller's own world) collides at its size.
        var at = new Vector3(100, 100, 0);
        var shape = kind == StaticShapeKind.CylSphere
            ? new StaticShape(Post, kind, Vector3.Zero, 0.3f, 2.5f, new AFrame(at, Quaternion.Identity), 2)
            : new StaticShape(Ball, kind, new Vector3(0, 0, 0.6f), 0.6f, 0, new AFrame(at, Quaternion.Identity), 2);
        var graph = new CellGraph(new FlatWorldWith(shape));
        var start = new Position(CellId.LandCell(0x34, 0x34, 4, 4), at + new Vector3(0, 4, 0));
        var track = Walk(graph, start, new Vector3(0, -2.5f, 0), 60, out var body, out float deepest);
        var ballCenter = at + new Vector3(0, 0, 1.2f); // level with the head sphere, which meets it first
        Func<Vector3, float> distance = kind == StaticShapeKind.CylSphere ? p => Across(p, at) : p => MathF.Min(FootDistance(p, ballCenter), HeadDistance(p, ballCenter));
        float stop = 2 * (kind == StaticShapeKind.CylSphere ? 0.3f : 0.6f) + Foot;
        Assert.All(track, p => Assert.True(distance(p) >= stop - 0.001f, $"inside the scaled {kind} at {p}"));
        Assert.InRange(distance(body.Position.Origin), stop - 0.001f, stop + SubStep);
        Assert.InRange(deepest, 0, 0.001f);
    }

    [Fact]
    public void PenetrationMeasuresHowDeepABodySitsInAShape()
    {
        using var empty = Hall(out var hall);
        using var world = Hall(out var same, (Post, new(0, 5, 0)), (Ball, new(-3, 5, 0)));
        Assert.Equal(hall, same);
        // Bodies placed where the statics stand in the other world, then measured against it.
        var inPost = new PhysicsBody(empty.Graph, TerrainWorld.Person);
        inPost.Place(new Position(hall, Origin + new Vector3(0, 5.5f, 0)));
        Assert.Equal(0, Penetration.Measure(empty.Graph, inPost), 4);
        Assert.Equal(Foot - (0.5f - 0.3f), Penetration.Measure(world.Graph, inPost), 3); // 0.2 m from the post's side

        var inBall = new PhysicsBody(empty.Graph, TerrainWorld.Person);
        inBall.Place(new Position(hall, Origin + new Vector3(-3, 5.9f, 0)));
        float footToCenter = new Vector2(0.9f, Foot - 0.6f).Length();
        Assert.Equal(0.6f + Foot - footToCenter, Penetration.Measure(world.Graph, inBall), 3);
    }

    [Theory]
    [InlineData(94f, 100f, 2.5f, 0f)] // from the west, in land cell (3, 4), whose array need not hold (4, 4)
    [InlineData(96.2f, 103f, 0f, -2.5f)] // from the north, in land cell (4, 4)
    public void AnOutdoorCylSphereStaticCollidesFromEveryLandCellItReachesOver(float x, float y, float vx, float vy)
    {
        var axis = new Vector3(96.2f, 100, 0); // straddling the land-cell line x = 96
        using var world = new TempWorld(Block, (_, _) => 0, Models, [new Stab(Post, new Frame(axis, Quaternion.Identity))]);
        Assert.Single(world.Graph.GetLandCell(CellId.LandCell(0x34, 0x34, 3, 4))!.StaticShapes);
        Assert.Single(world.Graph.GetLandCell(CellId.LandCell(0x34, 0x34, 4, 4))!.StaticShapes);
        Assert.Empty(world.Graph.GetLandCell(CellId.LandCell(0x34, 0x34, 5, 4))!.StaticShapes);

        var startCell = CellId.LandCell(0x34, 0x34, x < 96 ? 3 : 4, 4);
        var track = Walk(world.Graph, new Position(startCell, new Vector3(x, y, 0)), new Vector3(vx, vy, 0), 60, out var body, out float deepest);
        const float stop = 0.3f + Foot;
        Assert.All(track, p => Assert.True(Across(p, axis) >= stop - 0.001f, $"inside the post at {p}"));
        Assert.InRange(Across(body.Position.Origin, axis), stop - 0.001f, stop + SubStep);
        Assert.InRange(deepest, 0, 0.001f);
        Assert.Equal(startCell, body.Cell!.Id);
        Assert.True(body.OnWalkable);
    }

    [Fact]
    public void ABodyStepsUpOntoALowCylSphereAndDownOffIt()
    {
        using var world = Hall(out var hall, (Stool, new(0, 5, 0)));
        var track = Walk(world.Graph, new Position(hall, Origin + new Vector3(0, 8, 0)), new Vector3(0, -2.5f, 0), 75, out var body, out float deepest);
        Assert.InRange(track.Max(p => p.Z), 0.3f - 0.001f, 0.3f + 0.001f); // stood on its top
        var end = body.Position.Origin - Origin;
        Assert.True(end.Y < 5 - 0.6f - Foot, $"did not cross the stool: stopped at {end}");
        Assert.Equal(0, end.Z, 3);
        Assert.Equal(0, end.X, 3);
        Assert.InRange(deepest, 0, 0.001f);
        Assert.True(body.OnWalkable);
    }

    [Theory]
    [InlineData(Drum, 1f)] // onto the cylinder's flat top
    [InlineData(Dome, 2f)] // onto the sphere's crown
    public void AFallingBodyLandsOnTopOfAShape(uint model, float top)
    {
        var at = new Vector3(100, 100, 0);
        using var world = new TempWorld(Block, (_, _) => 0, Models, [new Stab(model, new Frame(at, Quaternion.Identity))]);
        var body = new PhysicsBody(world.Graph, TerrainWorld.Person);
        body.Place(new Position(CellId.LandCell(0x34, 0x34, 4, 4), at + new Vector3(0, 0, 4)));
        Assert.True(body.Position.Origin.Z > 3.9f, "placement settled the body already");
        for (int i = 0; i < 60; i++) body.Tick(1 / 30.0, Vector3.Zero);
        Assert.InRange(body.Position.Origin.Z, top - 0.001f, top + 0.01f);
        Assert.True(body.InContact);
        Assert.True(body.OnWalkable);
        Assert.False(body.Contact.IsWater, "standing on a barrel is not standing in water");
        Assert.InRange(Penetration.Measure(world.Graph, body), 0, 0.001f);
    }

    [Fact]
    public void ShapeCollisionsAllocateNothingOnceWarm()
    {
        using var world = Hall(out var hall, (Post, new(0, 5, 0)), (Stool, new(-3, 5, 0)), (Ball, new(3, 5, 0)));
        var body = new PhysicsBody(world.Graph, TerrainWorld.Person);
        float[] lanes = [0.4f, -3f, 3.3f]; // round the post, over the stool, round the ball
        // A lap is three lanes of 61 steps: placed at the lane's start, then 60 ticks down it.
        void Step(int k)
        {
            if (k % 61 == 0) body.Place(new Position(hall, Origin + new Vector3(lanes[k / 61], 8, 0)));
            else body.Tick(1 / 30.0, new Vector3(0, -2.5f, 0));
        }
        for (int k = 0; k < 183; k++) Step(k);
        long transitions = body.TransitionCount;
        int rounds = ThreadAllocations.AssertNoneInEachStep(183, Step);
        Assert.True(body.TransitionCount - transitions > 150 * rounds);
    }

    [Fact]
    public void ASetupShapeWithANegativeRadiusLeavesTheObjectOutAndIsReported()
    {
        var bad = new Setup { Id = 0x02000D90, CylSpheres = [new CylSphere(Vector3.Zero, -0.3f, 2.5f)] };
        var s = new StructureBuilder("hall", Block, environmentId: 0x0D000300, placement: Placement.At(Origin));
        s.AddStatic(s.AddRoom("hall", new Box3(new(-5, 0, 0), new(5, 10, 3))), bad.Id, new Vector3(0, 5, 0));
        var built = s.Build();
        using var world = new TempWorld(Block, (_, _) => 0, [bad], [], audit: false, built); // damaged on purpose
        var id = new CellId(built.CellId("hall"));
        Assert.Empty(world.Graph.GetEnvCell(id)!.StaticShapes);
        var fault = Assert.Single(world.Graph.GetLandblock(Block)!.Faults);
        Assert.Equal(LandblockFaultKind.DroppedObject, fault.Kind);
        Assert.Contains("0x02000D90 cylsphere 0", fault.Message);
        Assert.Contains(id.ToString(), fault.Message);
    }

    /// <summary>Flat open terrain at z = 0 whose every land cell carries the given shapes.</summary>
    private sealed class FlatWorldWith(params StaticShape[] shapes) : IWorldSource
    {
        public Landblock? LoadLandblock(ushort landblock)
        {
            byte bx = (byte)(landblock >> 8), by = (byte)landblock;
            var terrain = LandblockTerrain.FromHeights(CellId.FromParts(bx, by, CellId.LandBlockPart), new float[81]);
            var cells = new LandCell[64];
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++)
                {
                    var (a, b) = terrain.CellTriangles(cx, cy);
                    cells[cx * 8 + cy] = new LandCell(CellId.LandCell(bx, by, cx, cy), a, b, null, null, shapes);
                }
            return new Landblock(landblock, terrain, cells, [], [], []);
        }
    }
}
