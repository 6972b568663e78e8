using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>
/// Retail's per-cell object lists: a frame plan carries, for each visible cell, the bodies shadowed into it, and the
/// renderer draws them in that cell's step, clipped to its region — an object in a cell that is not visible is not drawn.
/// </summary>
public class CellObjectTests : IClassFixture<SampleWorldFixture>
{
    private const int W = 480, H = 270;
    private static readonly CellId Vestibule = new(0xA9B40100), MainRoom = new(0xA9B40101);
    /// <summary>The cottage's and the street's floor (z 26.7) plus the retail human's resting lift (foot sphere r 0.48 at z 0.475): 5 mm.</summary>
    private const float Floor = 26.705f;

    private readonly SampleWorldFixture _w;

    public CellObjectTests(SampleWorldFixture w) => _w = w;

    private PhysicsBody Body(ObjectShadows shadows, CellId cell, Vector3 at)
    {
        var setup = _w.Source.Portal.ReadRecord<Setup>(0x02000001);
        var body = new PhysicsBody(_w.Graph, BodyShape.FromSetup(setup), shadows);
        body.Place(new Position(cell, new AFrame(at, Quaternion.Identity)));
        return body;
    }

    /// <summary>The vestibule, looking north through its 1.2 m door at a body standing in the main room half behind the door's west jamb.</summary>
    private (Camera Camera, PhysicsBody Viewer, PhysicsBody Other, ObjectShadows Shadows) Scene(float otherX)
    {
        var shadows = new ObjectShadows();
        var viewer = Body(shadows, Vestibule, new Vector3(30, 97.2f, Floor));
        var other = Body(shadows, MainRoom, new Vector3(otherX, 101.5f, Floor));
        Assert.Equal(Vestibule, viewer.CellId);
        Assert.Equal(MainRoom, other.CellId);
        var eye = viewer.Position.Frame.Origin + new Vector3(0, 0, 1.6f);
        return (new Camera(Vestibule.Landblock, eye, 0, -5, 70, (float)W / H), viewer, other, shadows);
    }

    [Fact]
    public void TheMainRoomsStepCarriesTheBodyShadowedIntoIt()
    {
        var (camera, viewer, other, shadows) = Scene(30.6f);
        var plan = new PView(_w.Graph, shadows).BuildFrame(camera, viewer.CellId);
        var main = plan.Steps.Single(s => s.Kind == PlanStepKind.Cell && s.Cell == MainRoom);
        var entry = Assert.Single(main.Objects, o => o.Kind == CellObjectKind.Body && ReferenceEquals(o.Owner, other));
        Assert.Equal(0x02000001u, entry.ModelId);
        Assert.Equal(other.Position.Frame.Origin, entry.Frame.Origin);
        // The viewer's own body is in its own cell's list; a first-person client skips it by its owner.
        Assert.Contains(plan.Steps.Single(s => s.Cell == Vestibule).Objects, o => ReferenceEquals(o.Owner, viewer));
        Assert.DoesNotContain(plan.Steps.Where(s => s.Cell != MainRoom).SelectMany(s => s.Objects), o => ReferenceEquals(o.Owner, other) && o.Cell != MainRoom && !other.ShadowCells.Contains(o.Cell));
    }

    [Fact]
    public void ABodyInTheNextRoomShowsOnlyWhereTheDoorwayRevealsIt()
    {
        var (camera, viewer, other, shadows) = Scene(31.5f);
        var renderer = new FrameRenderer(_w.Graph, _w.Assets);
        var plan = new PView(_w.Graph, shadows).BuildFrame(camera, viewer.CellId);
        // First person: the viewer's own body (whose parts reach into the view below the eye) is not drawn.
        plan = plan with { Steps = [.. plan.Steps.Select(s => s with { Objects = [.. s.Objects.Where(o => !ReferenceEquals(o.Owner, viewer))] })] };
        var withBody = renderer.Render(plan, W, H);
        var door = plan.Steps.Single(s => s.Cell == MainRoom).Region;

        // The body alone, unclipped: the main room drawn over the whole screen with only that body.
        var alone = plan with
        {
            Steps = [new PlanStep(PlanStepKind.Cell, MainRoom, ScreenRegion.FullScreen) { Objects = plan.Steps.Single(s => s.Cell == MainRoom).Objects }],
        };
        var silhouette = renderer.Render(alone, W, H);
        if (Environment.GetEnvironmentVariable("LINTEL_TEST_IMAGES") is { Length: > 0 } dir)
        {
            PngFile.Write(Path.Combine(dir, "body-through-door.png"), withBody.Color);
            PngFile.Write(Path.Combine(dir, "body-alone.png"), silhouette.Color);
        }

        int shown = 0, hidden = 0;
        for (int y = 0; y < H; y++)
        {
            for (int x = 0; x < W; x++)
            {
                bool isBody = withBody.SourceAt(x, y) == PixelSource.Body;
                if (isBody)
                {
                    shown++;
                    Assert.True(Near(door, x, y, 1), $"body pixel ({x},{y}) outside the doorway: it shows through the wall");
                    Assert.Equal(MainRoom.Value, withBody.CellAt(x, y));
                }
                if (silhouette.SourceAt(x, y) == PixelSource.Body)
                {
                    if (AllIn(door, x, y, 2)) Assert.True(isBody, $"body pixel ({x},{y}) inside the doorway is not drawn");
                    else if (!Near(door, x, y, 1)) hidden++;
                }
            }
        }
        Assert.True(shown > 200, $"the doorway reveals the body ({shown} pixels)");
        Assert.True(hidden > 200, $"part of the body is behind the wall ({hidden} pixels), so the test can fail");
    }

    [Fact]
    public void ABodyInACellThatIsNotVisibleIsNotDrawn()
    {
        // The cellar (0xA9B40103) is not visible from the vestibule: a body there is in no step and draws nothing.
        var (camera, viewer, _, shadows) = Scene(30.6f);
        var cellarBody = Body(shadows, new CellId(0xA9B40103), new Vector3(42.5f, 101, 22.7f));
        var plan = new PView(_w.Graph, shadows).BuildFrame(camera, viewer.CellId);
        Assert.DoesNotContain(plan.Steps.SelectMany(s => s.Objects), o => ReferenceEquals(o.Owner, cellarBody));
        Assert.DoesNotContain(plan.Steps, s => s.Cell == cellarBody.CellId);
    }

    [Fact]
    public void OutdoorsTheLandscapeStepCarriesTheStreetsBodiesAndStatics()
    {
        var shadows = new ObjectShadows();
        var viewer = Body(shadows, new CellId(0xA9B40014), new Vector3(60, 78, Floor));
        var other = Body(shadows, new CellId(0xA9B40014), new Vector3(60, 75, Floor));
        var camera = new Camera(0xA9B4, viewer.Position.Frame.Origin + new Vector3(0, 0, 1.6f), 180, -10, 70, (float)W / H);
        var plan = new PView(_w.Graph, shadows).BuildFrame(camera, viewer.CellId);
        var landscape = plan.Steps.Single(s => s.Kind == PlanStepKind.Landscape);
        Assert.Contains(landscape.Objects, o => ReferenceEquals(o.Owner, other) && o.Cell.IsLandCell);
        Assert.Contains(landscape.Objects, o => o.Kind == CellObjectKind.Static); // the well-head
        var frame = new FrameRenderer(_w.Graph, _w.Assets).Render(plan, W, H);
        Assert.True(frame.Count(PixelSource.Body) > 500, "the other body stands 3 m in front of the eye");
    }

    private static Vector2 Ndc(int x, int y) => new((x + 0.5f) / W * 2 - 1, 1 - (y + 0.5f) / H * 2);

    private static bool Near(ScreenRegion r, int x, int y, int slack)
    {
        for (int dy = -slack; dy <= slack; dy++)
            for (int dx = -slack; dx <= slack; dx++)
                if (r.Contains(Ndc(x + dx, y + dy))) return true;
        return false;
    }

    private static bool AllIn(ScreenRegion r, int x, int y, int m)
    {
        for (int dy = -m; dy <= m; dy++)
            for (int dx = -m; dx <= m; dx++)
                if (!r.Contains(Ndc(x + dx, y + dy))) return false;
        return true;
    }
}
