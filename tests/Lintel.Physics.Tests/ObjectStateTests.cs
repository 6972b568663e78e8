using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.Samples;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>Retail object state in the sweep: ethereal, static, players and PKs, creatures not stood on, missiles ignored.</summary>
public class ObjectStateTests
{
    private const float Ground = 10, Radius = 0.48f;
    private static readonly CellId Cell = CellId.LandCell(0xA9, 0xB4, 2, 2);

    private static PhysicsBody Body(CellGraph graph, ObjectShadows shadows, float x, float y, BodyShape? shape = null)
    {
        var body = new PhysicsBody(graph, shape ?? TerrainWorld.Person, shadows: shadows);
        body.Place(new Position(Cell, new Vector3(x, y, Ground)));
        return body;
    }

    /// <summary>Walks a body 3 m north into another standing 3 m ahead, with the given states; returns how far north it got.</summary>
    private static float WalkInto(Action<PhysicsBody, PhysicsBody> set)
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var shadows = new ObjectShadows();
        var standing = Body(graph, shadows, 60, 60);
        var walker = Body(graph, shadows, 60, 57);
        set(walker, standing);
        for (int i = 0; i < 60; i++) walker.Tick(1 / 30.0, new Vector3(0, 2.5f, 0));
        return walker.Position.Origin.Y;
    }

    private const float Blocked = 60 - 2 * Radius + 0.1f, Through = 61.5f;

    [Fact]
    public void EtherealBodiesPassThroughAndArePassedThrough()
    {
        Assert.True(WalkInto((_, _) => { }) < Blocked);
        Assert.True(WalkInto((w, _) => w.State |= PhysicsState.Ethereal) > Through);
        Assert.True(WalkInto((_, s) => s.State |= PhysicsState.Ethereal) > Through);
        Assert.True(WalkInto((_, s) => s.State |= PhysicsState.Ethereal | PhysicsState.IgnoreCollisions) > Through);
    }

    [Fact]
    public void AnEtherealMoverIsStillBlockedByAStaticObject()
    {
        Assert.True(WalkInto((w, s) =>
        {
            w.State |= PhysicsState.Ethereal;
            s.State |= PhysicsState.Static;
        }) < Blocked);
    }

    [Fact]
    public void PlayersPassThroughPlayersUnlessBothArePKOrOneIsImpenetrable()
    {
        Assert.True(WalkInto((w, s) => w.Kind = s.Kind = ObjectKind.Creature | ObjectKind.Player) > Through);
        Assert.True(WalkInto((w, s) => w.Kind = s.Kind = ObjectKind.Creature | ObjectKind.Player | ObjectKind.PK) < Blocked);
        Assert.True(WalkInto((w, s) => w.Kind = s.Kind = ObjectKind.Creature | ObjectKind.Player | ObjectKind.PKLite) < Blocked);
        Assert.True(WalkInto((w, s) =>
        {
            w.Kind = ObjectKind.Creature | ObjectKind.Player | ObjectKind.PK;
            s.Kind = ObjectKind.Creature | ObjectKind.Player | ObjectKind.PKLite;
        }) > Through);
        Assert.True(WalkInto((w, s) =>
        {
            w.Kind = ObjectKind.Creature | ObjectKind.Player;
            s.Kind = ObjectKind.Creature | ObjectKind.Player | ObjectKind.Impenetrable;
        }) < Blocked);
        Assert.True(WalkInto((w, _) => w.Kind = ObjectKind.Creature | ObjectKind.Player) < Blocked); // a player does not pass a monster
    }

    [Fact]
    public void EveryoneIgnoresAMissile()
    {
        Assert.True(WalkInto((_, s) => s.State |= PhysicsState.Missile) > Through);
    }

    [Fact]
    public void ACreaturesSphereGivesNoLandingButAPlainObjectsDoes()
    {
        // A body dropped from 1 m onto the top of a low sphere (0.8 m tall) standing on the ground.
        var low = new BodyShape([new Sphere(new Vector3(0, 0, 0.4f), 0.4f)], 0, 0, 0.8f, 0.4f);
        PhysicsBody Drop(ObjectKind kind)
        {
            var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
            var shadows = new ObjectShadows();
            var obstacle = Body(graph, shadows, 60, 60, low);
            obstacle.Kind = kind;
            var faller = new PhysicsBody(graph, TerrainWorld.Person, shadows);
            faller.Place(new Position(Cell, new Vector3(60.05f, 60, Ground + 0.8f + 1)));
            for (int i = 0; i < 90; i++) faller.Tick(1 / 30.0, Vector3.Zero);
            return faller;
        }
        // On the object it lands on the sphere's surface: the contact plane is the sphere's tangent there, tilted
        // by the 5 cm the faller is off its top.
        var onObject = Drop(ObjectKind.None);
        Assert.True(onObject.Position.Origin.Z > Ground + 0.7f, $"did not land on the object: {onObject.Position.Origin}");
        Assert.True(onObject.InContact && onObject.Contact.Plane.Normal.X > 0.01f, $"contact {onObject.Contact}");
        // A creature's sphere gives no landing and no step-down: the faller is held only by retail's stationary-fall
        // rule (after three motionless frames, a flat plane under the foot), never by a plane of the sphere.
        var onCreature = Drop(ObjectKind.Creature);
        Assert.Equal(Vector3.UnitZ, onCreature.Contact.Plane.Normal);
    }

    [Fact]
    public void AStaticBodyNeverMoves()
    {
        var graph = new CellGraph(new TerrainWorld((x, y) => Ground));
        var body = Body(graph, new ObjectShadows(), 60, 60);
        body.State |= PhysicsState.Static;
        body.Velocity = new Vector3(3, 0, 5);
        for (int i = 0; i < 10; i++) body.Tick(1 / 30.0, new Vector3(2, 0, 0));
        Assert.Equal(new Vector3(60, 60, Ground), body.Position.Origin);
    }

    [Fact]
    public void HasGravityAndEdgeSlideAreBitsOfTheState()
    {
        var body = new PhysicsBody(new CellGraph(new TerrainWorld((x, y) => Ground)), TerrainWorld.Person);
        Assert.Equal(PhysicsBody.DefaultState, body.State);
        Assert.True(body.HasGravity);
        body.EdgeSlide = true;
        body.HasGravity = false;
        Assert.Equal(PhysicsState.EdgeSlide | PhysicsState.ReportCollisions, body.State);
    }
}

/// <summary>
/// The contact plane on a scaled part, as retail computes it: <c>Plane::localtoglobal</c> and then the whole distance
/// times the scale, d = s·(d_l − n·o). The exact plane of the scaled surface is s·d_l − n·o: the two differ whenever
/// the part is scaled and its origin lies off the plane through the landblock's origin — a scaled object on high
/// ground. Retail's sweep lifts a foot against that plane only when the lift is smaller than the sphere, so the body
/// still stands on the real surface; what differs is the plane it reports.
/// </summary>
public sealed class ScaledContactPlaneTests : IDisposable
{
    private const ushort Block = 0x3232;
    private const uint Crate = 0x01000B30, BigCrate = 0x02000B31;
    private const float Terrain = 20, Scale = 2, Half = 0.5f; // a 1 m crate (top at local z 1), twice the size: 2 m tall
    private static readonly Vector3 At = new(96, 96, Terrain);
    private readonly TempWorld _world;

    public ScaledContactPlaneTests()
    {
        var crate = Props.Box(Crate, new Box3(new(-Half, -Half, 0), new(Half, Half, 2 * Half)), 0x08000100);
        var big = new Setup
        {
            Id = BigCrate,
            Parts = [Crate],
            Flags = SetupFlags.HasDefaultScale,
            DefaultScales = [new Vector3(Scale)],
            PlacementFrames = [new PlacementFrame { Placement = 0x65, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity] } }],
        };
        _world = new TempWorld(Block, (_, _) => Terrain, [crate, big], [new Stab(BigCrate, new Frame(At, Quaternion.Identity))]);
    }

    public void Dispose() => _world.Dispose();

    [Fact]
    public void ABodyOnAScaledCrateOnHighGroundReportsRetailsPlaneButStandsOnTheRealTop()
    {
        var cell = _world.Graph.GetLandCell(Lintel.World.LandDefs.GetOutsideCellId(CellId.FromParts(0x32, 0x32, 0xFFFF), At))!;
        var body = new PhysicsBody(_world.Graph, TerrainWorld.Person);
        float top = Terrain + Scale * 2 * Half; // 22
        body.Place(new Position(cell.Id, At + new Vector3(0, 0, Scale * 2 * Half + 0.5f)));
        for (int i = 0; i < 10; i++) body.Tick(1 / 30.0, Vector3.Zero);
        Assert.True(body.OnWalkable);
        Assert.Equal(top, body.Position.Origin.Z, 3); // standing on the real top of the scaled crate
        var plane = body.Contact.Plane;
        Assert.Equal(Vector3.UnitZ, plane.Normal);
        float retail = Scale * (-2 * Half - Terrain), exact = Scale * (-2 * Half) - Terrain;
        Assert.Equal(retail, plane.D, 3); // −42: the plane z = 42, not the crate's top at z = 22
        Assert.NotEqual(exact, plane.D, 1);
        for (int i = 0; i < 30; i++) body.Tick(1 / 30.0, new Vector3(0.5f, 0, 0)); // walking on it: the odd plane lifts nothing
        Assert.Equal(top, body.Position.Origin.Z, 3);
    }

    [Fact]
    public void AtScaleOneOrOnTheOriginPlaneRetailsPlaneIsTheExactOne()
    {
        var path = new SpherePath { LocalSpaceFrame = new AFrame(new Vector3(5, 5, 0), Quaternion.Identity) };
        var local = new Lintel.World.Plane(Vector3.UnitZ, -1);
        Assert.Equal(-2, BspCollision.ContactPlaneOf(path, local, 2).D, 5); // n·o = 0
        path.LocalSpaceFrame = new AFrame(new Vector3(5, 5, 20), Quaternion.Identity);
        Assert.Equal(-21, BspCollision.ContactPlaneOf(path, local, 1).D, 5);
        Assert.Equal(-42, BspCollision.ContactPlaneOf(path, local, 2).D, 5);
    }
}
