using System.Net;
using System.Numerics;
using System.Text.Json;
using Lintel.World;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Viewer.Tests;

/// <summary>The simulation loop's rules, stepped by hand (no sockets): jumps, teleports, the eye's cell, bodies on cell lines.</summary>
public class SimulationTests : IClassFixture<ViewerFixture>
{
    private static readonly HttpClient Http = new();
    private readonly ViewerFixture _f;
    private readonly ITestOutputHelper _out;

    public SimulationTests(ViewerFixture f, ITestOutputHelper output)
    {
        _f = f;
        _out = output;
    }

    private static InputState Held(bool jump, float yaw = 0) => new(0, 0, yaw, 0, Walk: false, Jump: jump);

    private static List<string> Texts(ViewerSession s)
    {
        var list = new List<string>();
        while (s.TryTakeText(out var t)) list.Add(t);
        return list;
    }

    [Fact]
    public async Task APressAndReleaseInsideOneTickStillJumpsAndAPressInTheAirIsDropped()
    {
        using var sim = new Simulation(_f.World);
        var s = await sim.Join("street.middle");
        for (int i = 0; i < 30; i++) sim.Step();
        Assert.True(s.Body.OnWalkable);
        float ground = s.Body.Position.Frame.Origin.Z;
        // Both edges arrive before the next tick (as two messages would): the release still jumps, with the least charge.
        sim.Post(s, new ClientMessage.Input(Held(true)));
        sim.Post(s, new ClientMessage.Input(Held(false)));
        sim.Step();
        Assert.Equal(1, s.Jumps);
        float peak = ground;
        for (int i = 0; i < 30; i++)
        {
            sim.Step();
            peak = MathF.Max(peak, s.Body.Position.Frame.Origin.Z);
            if (i == 3)
            {
                // Pressed and released in the air: retail refuses to charge off the ground, so nothing happens.
                Assert.False(s.Body.OnWalkable);
                sim.Post(s, new ClientMessage.Input(Held(true)));
                sim.Step();
                Assert.Equal(0, s.JumpCharge(sim.Ticks));
                sim.Post(s, new ClientMessage.Input(Held(false)));
            }
        }
        float tapHeight = peak - ground;
        float v = ViewerSession.JumpVelocity(0);
        Assert.Equal(0.35f, v * v / (2 * 9.8f), 3); // the least jump: 0.35 m
        // The rise is the formula's plus one quantum at the take-off speed: the body leaves the ground during its first
        // quantum, which the physics steps without gravity (it starts it in contact).
        Assert.InRange(tapHeight, 0.35f - 0.02f, 0.35f + v / 30 + 0.02f);
        for (int i = 0; i < 60; i++) sim.Step();
        Assert.True(s.Body.OnWalkable);
        Assert.Equal(1, s.Jumps);

        // Held for a second: the charge climbs to 1 over ViewerSession.JumpChargeSeconds, and the jump goes higher.
        ground = s.Body.Position.Frame.Origin.Z;
        sim.Post(s, new ClientMessage.Input(Held(true)));
        sim.Step();
        float last = 0;
        for (int i = 0; i < 30; i++)
        {
            sim.Step();
            float charge = s.JumpCharge(sim.Ticks);
            Assert.True(charge >= last);
            last = charge;
        }
        Assert.Equal(1f, last, 2);
        sim.Post(s, new ClientMessage.Input(Held(false)));
        peak = ground;
        for (int i = 0; i < 60; i++)
        {
            sim.Step();
            peak = MathF.Max(peak, s.Body.Position.Frame.Origin.Z);
        }
        Assert.Equal(2, s.Jumps);
        float full = ViewerSession.JumpVelocity(1);
        float expected = full * full / (2 * 9.8f); // (100/1400 · 22.2 + 0.05) m
        Assert.Equal(100f / 1400 * 22.2f + 0.05f, expected, 3);
        _out.WriteLine($"a tap rose {tapHeight:F2} m, a full charge {peak - ground:F2} m (formula {expected:F2} m)");
        Assert.InRange(peak - ground, expected - 0.02f, expected + full / 30 + 0.02f);
    }

    /// <summary>
    /// The release says how long the page saw the key held (from the key events' own times): a tap whose release reached
    /// the server a second late (a page busy drawing, a slow network) still jumps as a tap, and a hold the page measured
    /// at half a second jumps with half the charge however few ticks lay between the messages.
    /// </summary>
    [Fact]
    public async Task TheChargeIsTheHoldThePageMeasuredNotTheTicksBetweenItsMessages()
    {
        using var sim = new Simulation(_f.World);
        var s = await sim.Join("street.middle");
        for (int i = 0; i < 30; i++) sim.Step();
        Assert.True(s.Body.OnWalkable);
        float Rise(float held, int ticksBetween)
        {
            float ground = s.Body.Position.Frame.Origin.Z, peak = ground;
            sim.Post(s, new ClientMessage.Input(Held(true)));
            for (int i = 0; i < ticksBetween; i++) sim.Step();
            sim.Post(s, new ClientMessage.Input(Held(false) with { JumpHeld = held }));
            for (int i = 0; i < 90; i++)
            {
                sim.Step();
                peak = MathF.Max(peak, s.Body.Position.Frame.Origin.Z);
            }
            Assert.True(s.Body.OnWalkable);
            return peak - ground;
        }
        static float Height(float extent) => ViewerSession.JumpVelocity(extent) * ViewerSession.JumpVelocity(extent) / (2 * 9.8f);
        float lateTap = Rise(0.02f, 30), half = Rise(0.5f, 1);
        Assert.Equal(2, s.Jumps);
        _out.WriteLine($"a tap released 30 ticks late rose {lateTap:F2} m, a half-second hold sent after one tick {half:F2} m");
        Assert.InRange(lateTap, Height(0.02f) - 0.02f, Height(0.02f) + ViewerSession.JumpVelocity(0.02f) / 30 + 0.02f);
        Assert.InRange(half, Height(0.5f) - 0.02f, Height(0.5f) + ViewerSession.JumpVelocity(0.5f) / 30 + 0.02f);
    }

    /// <summary>
    /// The frame bound by counts: a socket that never finishes sending leaves every later frame undelivered (none is
    /// queued), and after <see cref="ViewerSession.MaxFramesBehind"/> of them in a row the session is dropped, with
    /// its reason; the text bound likewise after <see cref="ViewerSession.MaxQueuedTexts"/> unread texts.
    /// </summary>
    [Fact]
    public async Task ASessionWhoseSocketNeverDrainsIsDroppedAtItsBounds()
    {
        using var sim = new Simulation(_f.World);
        var frames = await sim.Join("cottage.main");
        byte[] frame = new byte[300];
        frames.Offer(frame); // taken by the socket, which never says it is done
        for (int i = 1; i < ViewerSession.MaxFramesBehind; i++) frames.Offer(frame);
        Assert.Null(frames.CloseReason);
        frames.Offer(frame);
        Assert.True(frames.SlowReader);
        Assert.Contains("frames behind", frames.CloseReason, StringComparison.Ordinal);
        Assert.Equal(ViewerSession.MaxFramesBehind, frames.DroppedFrames);

        var texts = await sim.Join("cottage.main");
        Texts(texts);
        for (int i = 0; i < ViewerSession.MaxQueuedTexts; i++) texts.Post("{\"type\":\"error\",\"message\":\"x\"}");
        Assert.Null(texts.CloseReason);
        texts.Post("one too many");
        Assert.True(texts.SlowReader);
        Assert.Equal(ViewerSession.MaxQueuedTexts, texts.PeakQueuedTexts);
        Assert.Equal(ViewerSession.MaxQueuedTexts, Texts(texts).Count);
    }

    [Fact]
    public async Task ATeleportIsReportedOnceAsATeleport()
    {
        using var sim = new Simulation(_f.World);
        var s = await sim.Join("cottage.main");
        sim.Step();
        Texts(s);
        sim.Post(s, new ClientMessage.Teleport("cottage.cellar", CellId.None, default));
        sim.Step();
        var texts = Texts(s);
        Assert.Single(texts); // once "teleported" and "cell" both
        Assert.Contains("\"type\":\"teleported\"", texts[0], StringComparison.Ordinal);
        Assert.Equal(0xA9B40103u, s.Body.CellId.Value);
    }

    /// <summary>
    /// A body standing exactly on a land-cell line is shadowed into both cells; the landscape step (which holds every
    /// land cell) once listed it twice, and the page drew it twice.
    /// </summary>
    [Fact]
    public async Task ABodyOnALandCellLineIsListedOnceInTheLandscapeStep()
    {
        using var sim = new Simulation(_f.World);
        var watcher = await sim.Join("street.middle");
        var other = await sim.Join("street.middle");
        for (int i = 0; i < 5; i++) sim.Step();
        var p = watcher.Body.Position;
        // The nearest land-cell line x = 24k to the north-east of the watcher, 6 m away.
        float x = MathF.Round((p.Frame.Origin.X + 6) / 24) * 24;
        var at = new Vector3(x, p.Frame.Origin.Y + 6, p.Frame.Origin.Z + 0.5f);
        var cell = CellId.LandCell((byte)(p.Cell.Landblock >> 8), (byte)p.Cell.Landblock, (int)(x / 24) - 1, (int)(at.Y / 24));
        sim.Post(other, new ClientMessage.Teleport(null, cell, at));
        for (int i = 0; i < 20; i++) sim.Step();
        Assert.Equal(x, other.Body.Position.Frame.Origin.X, 3);
        float yaw = MathF.Atan2(other.Body.Position.Frame.Origin.X - p.Frame.Origin.X, other.Body.Position.Frame.Origin.Y - p.Frame.Origin.Y) * 180 / MathF.PI;
        watcher.Input = Held(false, (yaw + 360) % 360);
        var frame = WireFrame.Decode(watcher.BuildFrame(sim.Ticks, sim, out _));
        var landscape = Assert.Single(frame.Steps, st => st.Kind == 0);
        Assert.Equal(1, landscape.Bodies.Count(b => b.Id == other.Id));
    }

    /// <summary>
    /// First person roots PView at the eye's cell (carried by ViewerCamera from the body's), not at the body's: for
    /// seeded random poses round the cottage, its cellar stairs and the dungeon, the eye the frame projects from lies in
    /// the frame's root cell, whichever cell the feet are in (the eye is the body's, or below it where a ceiling is lower).
    /// </summary>
    [Fact]
    public async Task PViewIsRootedAtTheCellThatHoldsTheEye()
    {
        using var sim = new Simulation(_f.World);
        var s = await sim.Join("cottage.main");
        var rng = new Random(10);
        int checkedPoses = 0, apart = 0;
        foreach (var place in new[] { "cottage.main", "cottage.cellar", "cottage.door-inside", "inn.hall", "dungeon.crossing" })
        {
            var at = _f.World.Manifest!.FindPlace(place)!;
            for (int k = 0; k < 25; k++)
            {
                var point = at.Point + new Vector3((float)(rng.NextDouble() * 6 - 3), (float)(rng.NextDouble() * 6 - 3), (float)rng.NextDouble() * 2);
                sim.Post(s, new ClientMessage.Teleport(null, at.CellId, point));
                sim.Post(s, new ClientMessage.Input(Held(false, (float)rng.NextDouble() * 360)));
                sim.Step();
                if (!s.Body.OnWalkable) for (int i = 0; i < 20 && !s.Body.OnWalkable; i++) sim.Step();
                var frame = WireFrame.Decode(s.BuildFrame(sim.Ticks, sim, out _));
                var eyeCell = _f.World.Graph.GetVisible(new CellId(frame.EyeCell))!;
                // The eye the frame projects from: the viewer sphere's centre, swept up from the body to its eye height
                // and stopped short only by what is over the body (a ceiling lower than the eye).
                var cameraBlock = new CellId((uint)frame.CameraLandblock << 16 | 0xFFFF);
                var eye = frame.Eye + LandDefs.GetBlockOffset(eyeCell.Id, cameraBlock);
                var head = s.Body.Position.Frame.Origin + new Vector3(0, 0, s.EyeHeight) + LandDefs.GetBlockOffset(cameraBlock, s.Body.CellId);
                Assert.True(Vector2.Distance(new Vector2(frame.Eye.X, frame.Eye.Y), new Vector2(head.X, head.Y)) < 1e-3f && frame.Eye.Z <= head.Z + 1e-3f && frame.Eye.Z > head.Z - s.EyeHeight,
                    $"{place} #{k}: the camera's eye {frame.Eye} is not on the way up to the body's eye {head}");
                Assert.True(eyeCell.PointInCell(eye), $"{place} #{k}: the eye {eye} is not in the root {eyeCell.Id} (body in {s.Body.CellId})");
                checkedPoses++;
                if (frame.EyeCell != frame.Cell) apart++;
            }
        }
        _out.WriteLine($"{checkedPoses} poses, {apart} with the eye in another cell than the feet");
        Assert.True(checkedPoses > 100);
    }

    [Fact]
    public async Task TheDataApiSpeaksNumbersAndNamesTheIdItWasGiven()
    {
        var bad = await Http.GetAsync(new Uri(_f.Url, "api/landblock/0xFFFF"));
        Assert.Equal(HttpStatusCode.BadRequest, bad.StatusCode);
        string text = await bad.Content.ReadAsStringAsync();
        Assert.Contains("0xFFFF", text, StringComparison.Ordinal);
        Assert.DoesNotContain("0x0000", text, StringComparison.Ordinal);
        // A surface's colour is three numbers (it went as base64, "////", and the page read NaN).
        var cell = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, "api/cell/0xA9B40100"))).RootElement;
        foreach (var id in cell.GetProperty("surfaces").EnumerateArray())
        {
            var surface = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, $"api/surface/{id.GetString()}"))).RootElement;
            var color = surface.GetProperty("color");
            Assert.Equal(JsonValueKind.Array, color.ValueKind);
            Assert.All(color.EnumerateArray(), c => Assert.InRange(c.GetInt32(), 0, 255));
            if (surface.GetProperty("texture").GetBoolean()) Assert.Equal(3, surface.GetProperty("average").GetArrayLength());
        }
        Assert.Equal(HttpStatusCode.NotFound, (await Http.GetAsync(new Uri(_f.Url, "api/surface/0x08FFFFF0"))).StatusCode);
        Assert.Equal(HttpStatusCode.NotFound, (await Http.GetAsync(new Uri(_f.Url, "api/texture/0x08FFFFF0"))).StatusCode);
    }

    /// <summary>
    /// Terrain normals are the heightfield's, shared across cell and landblock edges: the seam vertices of 0xA9B4 and
    /// 0xAAB4 have one normal in both, and every normal is the central difference of the heights round it.
    /// </summary>
    [Fact]
    public async Task TerrainNormalsAreSharedAcrossCellAndLandblockEdges()
    {
        var west = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, "api/landblock/0xA9B4"))).RootElement;
        var east = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, "api/landblock/0xAAB4"))).RootElement;
        float[] N(JsonElement lb) => lb.GetProperty("normals").EnumerateArray().Select(e => e.GetSingle()).ToArray();
        float[] H(JsonElement lb) => lb.GetProperty("heights").EnumerateArray().Select(e => e.GetSingle()).ToArray();
        var nw = N(west);
        var ne = N(east);
        var hw = H(west);
        for (int vy = 0; vy <= 8; vy++)
            for (int k = 0; k < 3; k++) Assert.Equal(nw[(8 * 9 + vy) * 3 + k], ne[(0 * 9 + vy) * 3 + k]); // x = 192 in the west is x = 0 in the east
        for (int vx = 1; vx < 8; vx++)
            for (int vy = 1; vy < 8; vy++)
            {
                var n = Vector3.Normalize(new Vector3(-(hw[(vx + 1) * 9 + vy] - hw[(vx - 1) * 9 + vy]) / 48, -(hw[vx * 9 + vy + 1] - hw[vx * 9 + vy - 1]) / 48, 1));
                Assert.True(Vector3.Distance(n, new Vector3(nw[(vx * 9 + vy) * 3], nw[(vx * 9 + vy) * 3 + 1], nw[(vx * 9 + vy) * 3 + 2])) < 2e-4f, $"normal at {vx},{vy}");
            }
    }
}
