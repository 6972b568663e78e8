using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// The third-person camera (retail update_viewer) on the sample world: pulled back frame by frame from the body's
/// head, it stops short of walls, its cell changes exactly where the eye crosses a portal, and it never ends inside solid.
/// </summary>
public class CameraTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public CameraTests(SampleWorldFixture w) => _w = w;

    private PhysicsBody BodyAt(CellId cell, Vector3 at, ObjectShadows? shadows = null)
    {
        var body = new PhysicsBody(_w.Graph, _w.Shape, shadows);
        body.Place(new Position(cell, at));
        return body;
    }

    private Position Head(PhysicsBody body) => new(body.Position.Cell, body.Position.Origin + ViewerCamera.DefaultPivotOffset);

    /// <summary>The cell holding a landblock-local point as retail's pick chooses it (an interior cell wins), among a cell and its neighbours.</summary>
    private CellId ContainingCell(CellId near, Vector3 point)
    {
        var start = _w.Graph.GetVisible(near)!;
        foreach (var id in start.StabList.Prepend(start.Id))
            if (_w.Graph.GetEnvCell(id) is { } env && env.PointInCell(point - LandDefs.GetBlockOffset(near, id))) return id;
        var outside = near;
        var p = point;
        Assert.True(LandDefs.AdjustToOutside(ref outside, ref p));
        var land = _w.Graph.GetLandCell(outside)!;
        if (land.Building != null)
            foreach (var portal in land.Building.Portals)
                if (_w.Graph.GetEnvCell(portal.OtherCell) is { } inside && inside.PointInCell(point - LandDefs.GetBlockOffset(near, inside.Id))) return inside.Id;
        return outside;
    }

    /// <summary>The viewer sphere (a hair smaller, so touching is allowed) overlaps no solid of its own cell.</summary>
    private void AssertNotInsideSolid(ViewerCamera camera, string where)
    {
        Assert.NotNull(camera.Cell);
        var eye = camera.Position.Origin;
        if (camera.Cell is EnvCell env)
        {
            var local = new Sphere(env.Frame.GlobalToLocal(eye), ViewerCamera.ViewerSphere.Radius - 0.01f);
            Assert.False(env.Structure.PhysicsBsp.SphereIntersectsSolid(local, true), $"{where}: the eye {eye} is inside {env.Id}'s walls");
            Assert.True(env.PointInCell(eye), $"{where}: the eye {eye} is not in its cell {env.Id}");
        }
        else if (camera.Cell is LandCell land)
        {
            float ground = land.TriangleAt(eye.X, eye.Y).PlaneHeightAt(eye.X, eye.Y);
            Assert.True(eye.Z - ViewerCamera.ViewerSphere.Radius >= ground - 0.01f, $"{where}: the eye {eye} is under the terrain ({ground})");
        }
    }

    /// <summary>Pulls the camera from the head towards head + direction·d for d = 0 … length, one frame per step, and checks every frame.</summary>
    private List<(float D, CellId Cell, Vector3 Eye, bool Clipped)> Pull(PhysicsBody body, Vector3 direction, float length, ViewerCamera? camera = null)
    {
        camera ??= new ViewerCamera(_w.Graph);
        var frames = new List<(float, CellId, Vector3, bool)>();
        var head = Head(body);
        for (float d = 0.05f; d <= length; d += 0.05f)
        {
            var sought = new Position(head.Cell, head.Origin + direction * d);
            camera.Update(body, sought);
            AssertNotInsideSolid(camera, $"d {d}");
            // Its cell is the one holding the eye: it changes exactly where the eye crosses a portal.
            Assert.Equal(ContainingCell(camera.Position.Cell, camera.Position.Origin), camera.CellId);
            frames.Add((d, camera.CellId, camera.Position.Origin + LandDefs.GetBlockOffset(head.Cell, camera.Position.Cell), camera.Clipped));
        }
        return frames;
    }

    private static List<(CellId From, CellId To)> Changes(List<(float D, CellId Cell, Vector3 Eye, bool Clipped)> frames)
    {
        var changes = new List<(CellId, CellId)>();
        for (int i = 1; i < frames.Count; i++)
            if (frames[i].Cell != frames[i - 1].Cell) changes.Add((frames[i - 1].Cell, frames[i].Cell));
        return changes;
    }

    [Fact]
    public void PulledBackThroughTheVestibuleWallTheCameraStopsShortOfItAndStaysInside()
    {
        var vestibule = _w.Manifest.FindPlace("cottage.vestibule")!; // x 28.5..31.5
        var body = BodyAt(vestibule.CellId, vestibule.Point);
        var frames = Pull(body, Vector3.UnitX, 4);
        Assert.All(frames, f => Assert.Equal(vestibule.CellId, f.Cell));
        var last = frames[^1];
        Assert.True(last.Clipped);
        Assert.InRange(last.Eye.X, 31.5f - 0.3f - 0.02f, 31.5f - 0.3f + 0.001f); // the perfect clip: touching the wall
        Assert.Equal(vestibule.Point.Y, last.Eye.Y, 3);
        Assert.False(frames[0].Clipped);
    }

    [Fact]
    public void PulledOutOfTheStreetDoorTheCellChangesWhereTheEyeCrossesThePortalAndTheLandCellLine()
    {
        var inside = _w.Manifest.FindPlace("cottage.door-inside")!; // (30, 97.2), facing the door at y 96.2..96.5
        var body = BodyAt(inside.CellId, inside.Point);
        var frames = Pull(body, -Vector3.UnitY, 5);
        // Out through the door into the land cell in front of it (y 96..120), then over the land-cell line y = 96.
        Assert.Equal([(inside.CellId, new CellId(0xA9B4000D)), (new CellId(0xA9B4000D), new CellId(0xA9B4000C))], Changes(frames));
        float doorway = frames.First(f => f.Cell.IsOutdoor).Eye.Y, line = frames.First(f => f.Cell == new CellId(0xA9B4000C)).Eye.Y;
        Assert.InRange(doorway, 96.2f - 0.05f, 96.5f); // left the vestibule in the door frame (outer face y 96.2)
        Assert.InRange(line, 96 - 0.05f, 96);
        Assert.False(frames[^1].Clipped); // the doorway is wide and tall enough for the viewer sphere
        Assert.Equal(inside.Point.Y - frames[^1].D, frames[^1].Eye.Y, 3);
    }

    [Fact]
    public void PulledBackRoundTheDungeonCornerTheCameraCrossesIntoTheHallAndStopsAtItsWall()
    {
        // In the entrance corridor just east of the hall (x 10..22, y 10..22; the corridor leaves it at y 14..18).
        var hall = _w.Manifest.FindPlace("dungeon.entrance")!;
        var body = BodyAt(hall.CellId, new Vector3(24, 16, 0.005f)); // the foot at rest: the human's foot sphere dips 5 mm below it
        Assert.NotEqual(hall.CellId, body.CellId);
        var corridor = body.CellId;
        var direction = Vector3.Normalize(new Vector3(-1, 0.8f, 0)); // back and to the left, round the corner into the hall
        var frames = Pull(body, direction, 12);
        var changes = Changes(frames);
        Assert.Equal([(corridor, hall.CellId)], changes);
        var last = frames[^1];
        Assert.True(last.Clipped);
        Assert.Equal(hall.CellId, last.Cell);
        Assert.InRange(last.Eye.Y, 22 - 0.3f - 0.02f, 22 - 0.3f + 0.001f); // against the hall's north wall
    }

    [Fact]
    public void TheCameraStartsFromTheBodysCellAndMovesWithIt()
    {
        var main = _w.Manifest.FindPlace("cottage.main")!;
        var body = BodyAt(main.CellId, main.Point);
        var camera = new ViewerCamera(_w.Graph);
        var cells = new List<CellChangedEventArgs>();
        camera.CellChanged += (_, e) => cells.Add(e);
        camera.Update(body, Head(body));
        Assert.Equal(main.CellId, camera.CellId);
        Assert.False(camera.Clipped);
        Assert.Equal(CellId.None, Assert.Single(cells).OldCell);
        // Towards the vestibule, through the 1.2 m door at y 99: the camera follows into it.
        var sought = new Position(main.CellId, Head(body).Origin + new Vector3(0, -4, 0));
        camera.Update(body, sought);
        Assert.Equal(_w.Manifest.FindPlace("cottage.vestibule")!.CellId, camera.CellId);
        Assert.Equal(2, cells.Count);
    }

    [Fact]
    public void TheCameraPassesThroughCreaturesButStopsAtOtherObjects()
    {
        var street = _w.Manifest.FindPlace("street.middle")!;
        var shadows = new ObjectShadows();
        var body = BodyAt(street.CellId, street.Point, shadows);
        var other = BodyAt(street.CellId, street.Point + new Vector3(0, -2, 0), shadows); // 2 m behind
        var camera = new ViewerCamera(_w.Graph, shadows);
        var sought = new Position(street.CellId, Head(body).Origin + new Vector3(0, -4, -0.3f));
        camera.Update(body, sought);
        Assert.False(camera.Clipped, $"stopped at {camera.Position.Origin}");

        other.Kind = ObjectKind.None; // a plain object, not a creature: it blocks the boom
        camera.Update(body, sought);
        Assert.True(camera.Clipped);
        Assert.True(camera.Position.Origin.Y > other.Position.Origin.Y, "went through the object");
    }

    [Fact]
    public void AnUpdateAllocatesNothingOnceWarm()
    {
        var inside = _w.Manifest.FindPlace("cottage.door-inside")!;
        var body = BodyAt(inside.CellId, inside.Point);
        var camera = new ViewerCamera(_w.Graph);
        var near = new Position(inside.CellId, Head(body).Origin + new Vector3(0, -1, 0));
        var far = new Position(inside.CellId, Head(body).Origin + new Vector3(0, -4, 0));
        for (int i = 0; i < 20; i++) camera.Update(body, i % 2 == 0 ? near : far);
        ThreadAllocations.AssertNoneInEachStep(100, i => camera.Update(body, i % 2 == 0 ? near : far));
    }

    [Fact]
    public void BadInputIsAClearError()
    {
        var camera = new ViewerCamera(_w.Graph);
        var unplaced = new PhysicsBody(_w.Graph, _w.Shape);
        var p = new Position(new CellId(0xA9B40100), new Vector3(30, 98, 28));
        Assert.Throws<InvalidOperationException>(() => camera.Update(unplaced, p));
        Assert.Throws<ArgumentException>(() => camera.Update(p, new Position(p.Cell, new Vector3(float.NaN, 0, 0))));
        Assert.False(camera.Update(new Position(new CellId(0xA9B401F0), p.Origin), p)); // no such EnvCell
        Assert.Null(camera.Cell);
    }
}
