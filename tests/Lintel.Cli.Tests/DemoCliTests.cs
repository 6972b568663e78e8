using System.Numerics;
using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>One run of `lintel demo` on a freshly built sample world, shared by the tour's tests.</summary>
public sealed class DemoTour : IDisposable
{
    private readonly BuiltWorld _world = new();

    public DemoTour()
    {
        Directory = Path.Combine(_world.Directory, "tour");
        (Code, Output, Error) = WorldCliTests.Run("demo", "--world", _world.Directory, "--out", Directory, "--size", "160x90");
        Ticks = Code == 0 ? File.ReadAllLines(Path.Combine(Directory, "tour.jsonl")).Select(l => JsonDocument.Parse(l).RootElement).ToList() : [];
    }

    public string Directory { get; }

    public int Code { get; }

    public string Output { get; }

    public string Error { get; }

    /// <summary>tour.jsonl, one element per line.</summary>
    public IReadOnlyList<JsonElement> Ticks { get; }

    public void Dispose() => _world.Dispose();
}

/// <summary>
/// The tour's two PView roots: the body's physics cell (first-person eye) and the third-person camera's cell, the
/// camera swept each tick from the body's head to its boom so it stops short of walls and carries its own cell.
/// </summary>
public class DemoCliTests : IClassFixture<DemoTour>
{
    private const string Vestibule = "0xA9B40100";
    private readonly DemoTour _tour;

    public DemoCliTests(DemoTour tour)
    {
        _tour = tour;
        Assert.True(tour.Code == 0, tour.Error + tour.Output);
    }

    private static string Str(JsonElement e, string name) => e.GetProperty(name).GetString()!;

    private static Vector3 Vec(JsonElement e, string name)
    {
        var a = e.GetProperty(name);
        return new Vector3(a[0].GetSingle(), a[1].GetSingle(), a[2].GetSingle());
    }

    [Fact]
    public void TheDemoTourRootsTheFirstPersonViewAtTheEyesCell()
    {
        Assert.True(_tour.Ticks.Count > 1000);
        var cells = new HashSet<string>();
        foreach (var e in _tour.Ticks)
        {
            Assert.Equal(Str(e, "eyeCell"), Str(e, "bodyRoot")); // the first-person root is the eye's carried cell …
            cells.Add(Str(e, "physicsCell"));
            // … 1.6 m above the body (in the eye cell's landblock; the tour never straddles landblocks).
            if (Str(e, "eyeCell")[..6] == Str(e, "physicsCell")[..6])
                Assert.True(Vector3.Distance(Vec(e, "eyePosition"), Vec(e, "position") + new Vector3(0, 0, 1.6f)) < 0.2f, $"tick {e.GetProperty("tick")}: the eye is not at the head");
        }
        Assert.Contains("0xA9B40103", cells); // the cellar
        Assert.Contains("0x01F00127", cells); // the dungeon's far wing
        Assert.Contains("On every tick the first-person PView root was the eye's cell", _tour.Output);
    }

    [Fact]
    public void OnEveryTickTheCameraRootedPlanIsRootedAtTheCamerasLatchedCell()
    {
        foreach (var e in _tour.Ticks)
        {
            Assert.Equal(JsonValueKind.String, e.GetProperty("cameraRoot").ValueKind); // the camera always has a cell
            Assert.Equal(Str(e, "cameraCell"), Str(e, "cameraRoot"));
            Assert.True(e.GetProperty("cameraVisibleCells").GetArrayLength() > 0 || e.GetProperty("cameraLandscapeDrawn").GetBoolean());
        }
        Assert.Contains("On every tick the camera-rooted PView root was the camera's cell", _tour.Output);
        Assert.Contains("The camera never ended inside solid.", _tour.Output);
    }

    [Fact]
    public void BothRootKindsAppearAndTheCameraCellIsOftenNotTheBodys()
    {
        int split = _tour.Ticks.Count(e => Str(e, "cameraRoot") != Str(e, "bodyRoot"));
        Assert.InRange(split, 1, _tour.Ticks.Count - 1); // mostly the camera shares the body's cell, but it trails behind
        // Every key frame is written once per root, and the overlay colour and file name say which.
        var body = System.IO.Directory.GetFiles(_tour.Directory, "frame-*-body.png").Select(Path.GetFileName).Order().ToList();
        var camera = System.IO.Directory.GetFiles(_tour.Directory, "frame-*-camera.png").Select(Path.GetFileName).Order().ToList();
        Assert.True(body.Count >= 10);
        Assert.Equal(body.Select(f => f!.Replace("-body", "")), camera.Select(f => f!.Replace("-camera", "")));
    }

    [Fact]
    public void WithTheBodyJustInsideTheCottageDoorTheCameraIsOutsideAndFollowsItThroughThePortal()
    {
        // Walking in from the street: the body crosses into the vestibule while the boom still reaches outside.
        var inside = _tour.Ticks.Where(e => Str(e, "physicsCell") == Vestibule).ToList();
        Assert.Contains(inside, e => Str(e, "cameraCell") is "0xA9B4000C" or "0xA9B4000D");
        // The camera is then pulled in through the same door: its cell goes outdoor → vestibule on one tick,
        // with no cell in between, while the body is indoors.
        var entry = Enumerable.Range(1, _tour.Ticks.Count - 1).First(i => Str(_tour.Ticks[i], "cameraCell") == Vestibule);
        Assert.Equal("0xA9B4000D", Str(_tour.Ticks[entry - 1], "cameraCell")); // the land cell in front of the door
        Assert.StartsWith("0xA9B401", Str(_tour.Ticks[entry], "physicsCell"));
        // In the dungeon the camera trails one room behind the body after each crossing, then catches up.
        Assert.Contains(_tour.Ticks, e => Str(e, "physicsCell") == "0x01F00102" && Str(e, "cameraCell") == "0x01F00100");
    }

    [Fact]
    public void TheCameraStopsShortOfWallsAndIsOnItsBoomOtherwise()
    {
        // The boom: 3 m behind the head (1.5 m above the origin), 0.8 m up.
        float boom = new Vector2(3, 0.8f).Length();
        int clipped = 0;
        foreach (var e in _tour.Ticks)
        {
            if (Str(e, "cameraCell")[..6] != Str(e, "physicsCell")[..6]) continue; // the tour never straddles landblocks
            float d = Vector3.Distance(Vec(e, "cameraPosition"), Vec(e, "position") + new Vector3(0, 0, 1.5f));
            if (e.GetProperty("cameraClipped").GetBoolean())
            {
                clipped++;
                Assert.True(d < boom - 0.001f, $"tick {e.GetProperty("tick")}: clipped at {d} m, the whole boom");
            }
            else Assert.InRange(d, boom - 0.005f, boom + 0.005f); // the log keeps millimetres
        }
        Assert.True(clipped > 100, $"clipped on {clipped} ticks"); // the cottage's rooms and the dungeon's corridors are narrow
    }
}
