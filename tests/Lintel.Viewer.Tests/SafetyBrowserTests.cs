using System.Net;
using System.Net.Sockets;
using System.Text;
using Lintel.Samples;
using Microsoft.Playwright;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>
/// What a person sharing the viewer, or a hostile page, does in a real browser: the network mode's printed link,
/// a page from another origin, shutdown and refusals as the page shows them, jumps, colours and the wireframe.
/// </summary>
[Collection("browser")]
public class SafetyBrowserTests : IClassFixture<ViewerFixture>, IClassFixture<BrowserFixture>
{
    private readonly ViewerFixture _server;
    private readonly BrowserFixture _browser;

    public SafetyBrowserTests(ViewerFixture server, BrowserFixture browser)
    {
        _server = server;
        _browser = browser;
    }

    private static string Shots => Path.Combine(Path.GetTempPath(), "lintel-viewer-shots");

    private static async Task Shot(IPage page, string name)
    {
        Directory.CreateDirectory(Shots);
        await page.ScreenshotAsync(new PageScreenshotOptions { Path = Path.Combine(Shots, name + ".png") });
    }

    [BrowserFact]
    public async Task OpenToTheNetworkThePrintedLinkAloneBringsUpTheWholePage()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0, OpenToNetwork = true });
        await server.StartAsync();
        // The printed link, on this machine's loopback address (the printed host name is this machine's).
        var link = new Uri(server.LocalUrl!, "?token=" + server.Token + "&place=cottage.main");
        await using var context = await _browser.Browser.NewContextAsync(new BrowserNewContextOptions { ViewportSize = new ViewportSize { Width = ViewerPage.Width, Height = ViewerPage.Height } });
        var page = await context.NewPageAsync();
        var failed = new List<string>();
        page.Response += (_, r) => { if (r.Status >= 400) failed.Add($"{r.Status} {r.Url}"); };
        await page.GotoAsync(link.ToString());
        var viewer = new ViewerPage(page);
        try
        {
            await viewer.WaitAsync("() => window.lintel.frames > 3 && window.lintel.self > 0", 10_000);
        }
        catch (TimeoutException)
        {
            await Shot(page, "network-mode-failed");
            throw new InvalidOperationException($"refused: {string.Join("; ", failed)}; page: {await page.EvaluateAsync<string>("() => JSON.stringify({ f: window.lintel?.failure, e: window.lintel?.errors, c: window.lintel?.connected, r: window.lintel?.closeReason })")}");
        }
        // The world's data arrives over the same authenticated link; on a loaded machine that may take a while.
        try
        {
            await viewer.WaitAsync("() => window.lintel.drawCalls > 1", 20_000);
        }
        catch (TimeoutException)
        {
            // The assertion below says what the page drew and what was refused.
        }
        await Shot(page, "network-mode");
        Assert.True(await page.EvaluateAsync<int>("() => window.lintel.drawCalls") > 1, $"draws {await page.EvaluateAsync<int>("() => window.lintel.drawCalls")}; refused {string.Join("; ", failed)}");
        Assert.Empty(failed); // viewer.css, main.js and its modules, the API and the socket: none was refused
        // The stylesheet applied (it was a 401 before: the page had no HUD panel).
        Assert.Equal("absolute", await page.EvalOnSelectorAsync<string>("#hud", "e => getComputedStyle(e).position"));
        // The token's cookie is HttpOnly: the page's scripts cannot read it.
        Assert.DoesNotContain(server.Token!, await page.EvaluateAsync<string>("() => document.cookie"), StringComparison.Ordinal);
        // A browser without the link gets nothing.
        await using var stranger = await _browser.Browser.NewContextAsync();
        var other = await stranger.NewPageAsync();
        var response = await other.GotoAsync(server.LocalUrl!.ToString());
        Assert.Equal(401, response!.Status);
        var css = await other.GotoAsync(new Uri(server.LocalUrl!, "viewer.css").ToString());
        Assert.Equal(401, css!.Status);
    }

    [BrowserFact]
    public async Task APageFromAnotherOriginOnLoopbackCanNeitherOpenASessionNorReadTheApi()
    {
        // The hostile page: served by a listener of its own on another loopback port (another origin).
        int port = FreePort();
        using var listener = new HttpListener();
        listener.Prefixes.Add($"http://127.0.0.1:{port}/");
        listener.Start();
        string target = $"127.0.0.1:{_server.Url.Port}";
        string html = $$"""
            <!doctype html><title>elsewhere</title><script>
            window.result = { opened: false, closed: false, frames: 0, api: 'pending', img: 'pending' };
            const ws = new WebSocket('ws://{{target}}/ws?place=cottage.main');
            ws.onopen = () => { window.result.opened = true; ws.send(JSON.stringify({ type: 'teleport', place: 'cottage.cellar' })); };
            ws.onmessage = () => { window.result.frames++; };
            ws.onclose = () => { window.result.closed = true; };
            fetch('http://{{target}}/api/world').then(r => r.text()).then(t => { window.result.api = 'read ' + t.length; }, e => { window.result.api = 'refused'; });
            fetch('http://{{target}}/api/world', { mode: 'no-cors' }).then(() => {}, () => {});
            </script>
            """;
        var serve = Task.Run(async () =>
        {
            var ctx = await listener.GetContextAsync();
            var bytes = Encoding.UTF8.GetBytes(html);
            ctx.Response.ContentType = "text/html";
            await ctx.Response.OutputStream.WriteAsync(bytes);
            ctx.Response.Close();
        });
        int sessionsBefore = _server.Server.Sessions;
        long refusedBefore = _server.Server.Refused;
        var page = await _browser.Browser.NewPageAsync();
        await page.GotoAsync($"http://127.0.0.1:{port}/");
        await serve;
        await page.WaitForFunctionAsync("() => window.result.closed && window.result.api !== 'pending'", null, new() { Timeout = 15_000 });
        var result = await page.EvaluateAsync<System.Text.Json.JsonElement>("() => window.result");
        Assert.False(result.GetProperty("opened").GetBoolean(), "the foreign page opened a session");
        Assert.Equal(0, result.GetProperty("frames").GetInt32());
        Assert.Equal("refused", result.GetProperty("api").GetString());
        Assert.Equal(sessionsBefore, _server.Server.Sessions);
        // The server itself said no (403) to the socket and to both fetches, not only the browser's CORS rule.
        Assert.True(_server.Server.Refused >= refusedBefore + 3, $"{_server.Server.Refused - refusedBefore} refusals");
        await page.CloseAsync();
    }

    /// <summary>
    /// The page shows the server's reason when it shuts down. The server sends it before it waits for anything (about a
    /// second of deadlines at most: SafetyTests); the bound here is generous so a busy machine does not fail it.
    /// </summary>
    [BrowserFact]
    public async Task OnShutdownThePageSaysTheServerIsShuttingDown()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        var server = new ViewerServer(world, new ViewerOptions { Port = 0 });
        await server.StartAsync();
        var page = await ViewerPage.OpenAsync(_browser.Browser, server.LocalUrl!, "place=cottage.main");
        var clock = System.Diagnostics.Stopwatch.StartNew();
        await server.DisposeAsync();
        var message = page.Page.Locator("#message");
        await message.WaitForAsync(new() { State = WaitForSelectorState.Visible, Timeout = 10_000 });
        clock.Stop();
        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5.5), $"the page learnt of the shutdown after {clock.ElapsedMilliseconds} ms");
        Assert.Contains("the server is shutting down", await message.TextContentAsync(), StringComparison.Ordinal);
        await page.DisposeAsync();
    }

    [BrowserFact]
    public async Task ARefusedPlaceShowsTheServersReason()
    {
        var page = await _browser.Browser.NewPageAsync();
        await page.GotoAsync(new Uri(_server.Url, "?place=nowhere-at-all").ToString());
        var message = page.Locator("#message");
        await message.WaitForAsync(new() { State = WaitForSelectorState.Visible, Timeout = 10_000 });
        string text = (await message.TextContentAsync())!;
        Assert.Contains("no place \"nowhere-at-all\" in this world", text, StringComparison.Ordinal);
        Assert.DoesNotContain("went away", text, StringComparison.Ordinal);
        await page.CloseAsync();
    }

    /// <summary>
    /// Twelve quick taps of space (each press and release well inside one 33 ms tick): twelve jumps, each seen by the
    /// server and in the frames the page received; then a held space (real key events) charges a higher jump. The
    /// charge is the hold the page measured between its key events, so a loaded machine that delivers a tap's release
    /// late no longer jumps it as a charged one (CI saw a "tap" rise 1.71 m). The heights come from every
    /// frame the page took in, not from polling its latest one: a loaded machine can deliver a whole hop's frames between
    /// two polls.
    /// </summary>
    [BrowserFact]
    public async Task EveryTapOfSpaceJumpsAndAHeldSpaceChargesAHigherJump()
    {
        // Every text the page sends, kept: each release must say how long the page saw the key held.
        await using var page = await ViewerPage.OpenAsync(_browser.Browser, _server.Url, "place=street.middle&yaw=0&pitch=0&hud=1", p => p.AddInitScriptAsync("""
            (() => { const send = WebSocket.prototype.send; window.sent = [];
                     WebSocket.prototype.send = function (d) { if (typeof d === 'string') window.sent.push(JSON.parse(d)); return send.call(this, d); }; })()
            """));
        int self = await page.EvalAsync<int>("() => window.lintel.self");
        var session = _server.Server.SocketSessions.Single(s => s.Id == self);
        await page.WaitAsync("() => window.lintel.frame.onWalkable");
        // The hold the page sent with its last release of the jump key.
        const string lastHeld = "() => { const r = window.sent.filter(m => m.type === 'input' && m.jumpHeld !== undefined); return r.length ? r[r.length - 1].jumpHeld : -1; }";
        // Every frame the page decodes goes through this setter: keep its height and ground flag.
        await page.EvalAsync<bool>("""
            () => {
              const s = window.lintel; let f = s.frame; s.hops = [];
              Object.defineProperty(s, 'frame', { configurable: true, get: () => f,
                set: v => { f = v; if (s.hops.length < 10000) s.hops.push({ z: v.position[2], walk: v.onWalkable }); } });
              return true;
            }
            """);
        // Landed: a frame off the ground, then one on it again.
        const string landed = "() => { const h = window.lintel.hops; const up = h.findIndex(x => !x.walk); return up >= 0 && h.slice(up).some(x => x.walk); }";
        const string rise = "() => { const h = window.lintel.hops; const up = h.findIndex(x => !x.walk); return Math.max(...h.slice(up).map(x => x.z)) - h[0].z; }";
        int before = session.Jumps;
        float lowPeak = 0;
        for (int i = 0; i < 12; i++)
        {
            await page.WaitAsync("() => window.lintel.frame.onWalkable", 10_000);
            await page.EvalAsync<bool>("() => { const s = window.lintel; s.hops = [{ z: s.frame.position[2], walk: true }]; return true; }");
            // Down and up in one task: a tap shorter than a tick whatever the load (Playwright's key press waits for the
            // page to take the down before it sends the up, which a page busy drawing holds back for a second).
            await page.EvalAsync<bool>("() => { for (const type of ['keydown', 'keyup']) dispatchEvent(new KeyboardEvent(type, { code: 'Space', key: ' ' })); return true; }");
            await UntilJumps(session, before + i + 1);
            float held = await page.EvalAsync<float>(lastHeld);
            Assert.True(held is >= 0 and < 0.05f, $"tap {i}: the page sent a hold of {held} s");
            await page.WaitAsync(landed, 10_000);
            lowPeak = MathF.Max(lowPeak, await page.EvalAsync<float>(rise));
        }
        Assert.Equal(before + 12, session.Jumps);
        Assert.True(lowPeak > 0.3f, $"a tap rose only {lowPeak:F2} m"); // at least retail's 0.35 m minimum, less a tick's sampling
        // Held a second: the HUD's bar fills, and the jump goes higher than a tap's.
        await page.WaitAsync("() => window.lintel.frame.onWalkable", 10_000);
        await page.EvalAsync<bool>("() => { const s = window.lintel; s.hops = [{ z: s.frame.position[2], walk: true }]; return true; }");
        await page.KeyDownAsync("Space");
        await page.WaitAsync("() => window.lintel.frame.charging && window.lintel.frame.jumpCharge > 0.9", 10_000);
        // The HUD's bar shows it (drawn at the page's next animation frame, which a loaded machine delays).
        await page.WaitAsync("() => parseInt(document.getElementById('hud-jump').style.width) > 80 && document.getElementById('hud-jump-bar').classList.contains('charging')", 10_000);
        await Shot(page.Page, "jump-charging");
        await page.KeyUpAsync("Space");
        await UntilJumps(session, before + 13);
        float heldLong = await page.EvalAsync<float>(lastHeld);
        Assert.True(heldLong >= 0.9f, $"the held jump: the page sent a hold of {heldLong} s");
        await page.WaitAsync(landed, 10_000);
        float high = await page.EvalAsync<float>(rise);
        Assert.True(high > lowPeak + 0.5f, $"a charged jump rose {high:F2} m, a tap {lowPeak:F2} m");
    }

    /// <summary>Waits (up to 10 s) until the server has counted <paramref name="jumps"/> jumps for the session.</summary>
    private static async Task UntilJumps(Lintel.Viewer.ViewerSession session, int jumps)
    {
        var clock = System.Diagnostics.Stopwatch.StartNew();
        while (Volatile.Read(ref session.Jumps) < jumps)
        {
            if (clock.Elapsed > TimeSpan.FromSeconds(10)) Assert.Fail($"the server counted {Volatile.Read(ref session.Jumps)} jumps, not {jumps}");
            await Task.Delay(10);
        }
    }

    /// <summary>
    /// No surface the view shows is black unless it is black: not the solid-coloured ones (their colour once went as
    /// base64 and read NaN), and not the textured ones while their textures are still on the way (here: never come).
    /// </summary>
    [BrowserFact]
    public async Task NoVisibleSurfaceRendersBlackEvenWithItsTextureStillPending()
    {
        foreach (bool pending in new[] { false, true })
        {
            var context = await _browser.Browser.NewContextAsync(new BrowserNewContextOptions { ViewportSize = new ViewportSize { Width = ViewerPage.Width, Height = ViewerPage.Height } });
            if (pending) await context.RouteAsync("**/api/texture/0x08*", route => Task.Delay(60_000).ContinueWith(_ => route.AbortAsync()));
            var p = await context.NewPageAsync();
            await p.GotoAsync(new Uri(_server.Url, "?place=street.middle&yaw=0&pitch=-8&hud=0").ToString());
            var page = new ViewerPage(p);
            await page.WaitAsync("() => window.lintel.frames > 3 && window.lintel.self > 0");
            foreach (var (place, yaw, pitch) in new[] { ("street.middle", 0f, -8f), ("cottage.main", 90f, -10f) })
            {
                await page.EvalAsync<bool>($"() => {{ window.lintel.send({{ type: 'teleport', place: '{place}' }}); return true; }}");
                try
                {
                    await page.WaitAsync($"() => window.lintel.cellChanges.some(c => c.type === 'teleported' && window.lintel.frame.tick > c.tick)");
                }
                catch (TimeoutException)
                {
                    throw new InvalidOperationException($"no teleport to {place}: {await page.EvalAsync<string>("() => JSON.stringify({ failure: window.lintel.failure, errors: window.lintel.errors, closed: window.lintel.closeReason, frames: window.lintel.frames })")}");
                }
                await page.EvalAsync<bool>("() => { window.lintel.cellChanges.length = 0; return true; }");
                await page.LookAsync(yaw, pitch);
                await p.WaitForTimeoutAsync(1000); // models and surfaces loaded
                var (rgba, _) = await page.CaptureAsync();
                await Shot(p, $"colours-{place}-{yaw}{(pending ? "-pending" : "")}");
                int black = 0;
                for (int i = 0; i < ViewerPage.Width * ViewerPage.Height; i++)
                    if (rgba[4 * i] < 6 && rgba[4 * i + 1] < 6 && rgba[4 * i + 2] < 6) black++;
                // The sample world has no black surface: a black pixel is a surface drawn without its colour.
                Assert.True(black == 0, $"{place} at {yaw}°{(pending ? ", textures pending" : "")}: {black} black pixels");
            }
            await context.DisposeAsync();
        }
    }

    /// <summary>
    /// In wireframe every side of every terrain triangle shows (lines over the triangle list itself skipped the land
    /// cells' north–south sides). The oracle projects the land cells' sides itself, from the frame's camera and the
    /// world's heights (on a side the terrain is the straight line between its two vertices), and looks for a line
    /// pixel at each point sampled along them.
    /// </summary>
    [BrowserFact]
    public async Task TheWireframeDrawsEverySideOfTheTerrainsTriangles()
    {
        await using var page = await ViewerPage.OpenAsync(_browser.Browser, _server.Url, "place=street.middle&yaw=30&pitch=-35&hud=0");
        await page.EvalAsync<bool>("() => { window.lintel.opts.wireframe = true; return true; }");
        await page.LookAsync(30, -35);
        await page.Page.WaitForTimeoutAsync(500);
        var (rgba, frame) = await page.CaptureAsync();
        await Shot(page.Page, "wireframe");
        var cam = frame.GetProperty("camera");
        ushort lb = (ushort)cam.GetProperty("landblock").GetInt32();
        var e = cam.GetProperty("eye");
        var eye = new System.Numerics.Vector3(e[0].GetSingle(), e[1].GetSingle(), e[2].GetSingle());
        float yaw = cam.GetProperty("yaw").GetSingle() * MathF.PI / 180, pitch = cam.GetProperty("pitch").GetSingle() * MathF.PI / 180;
        float tan = MathF.Tan(cam.GetProperty("fov").GetSingle() * MathF.PI / 360), aspect = (float)ViewerPage.Width / ViewerPage.Height;
        var f = new System.Numerics.Vector3(MathF.Sin(yaw) * MathF.Cos(pitch), MathF.Cos(yaw) * MathF.Cos(pitch), MathF.Sin(pitch));
        var r = System.Numerics.Vector3.Normalize(new System.Numerics.Vector3(f.Y, -f.X, 0));
        var u = System.Numerics.Vector3.Cross(r, f);
        var heights = _server.World.Graph.GetLandblock(lb)!.Terrain.Heights.ToArray();
        System.Numerics.Vector3 V(int vx, int vy) => new(vx * 24, vy * 24, heights[vx * 9 + vy]);
        int hit = 0, miss = 0;
        var missed = new List<string>();
        void Side(System.Numerics.Vector3 a, System.Numerics.Vector3 b, string what)
        {
            foreach (float t in new[] { 0.3f, 0.5f, 0.7f })
            {
                var d = System.Numerics.Vector3.Lerp(a, b, t) - eye;
                float z = System.Numerics.Vector3.Dot(d, f);
                if (z < 3 || z > 150) continue; // near the eye a line is steep on screen; far ones crowd
                float sx = (System.Numerics.Vector3.Dot(d, r) / (z * tan * aspect) + 1) / 2 * ViewerPage.Width;
                float sy = (1 - System.Numerics.Vector3.Dot(d, u) / (z * tan)) / 2 * ViewerPage.Height;
                if (sx < 4 || sy < 4 || sx > ViewerPage.Width - 5 || sy > ViewerPage.Height - 5) continue;
                bool found = false;
                for (int dy = -2; dy <= 2 && !found; dy++)
                    for (int dx = -2; dx <= 2 && !found; dx++)
                    {
                        int i = 4 * (((int)sy + dy) * ViewerPage.Width + (int)sx + dx);
                        found = rgba[i] is > 100 and < 130 && rgba[i + 1] > 240 && rgba[i + 2] is > 100 and < 130; // the terrain's line colour
                    }
                if (found) hit++;
                else
                {
                    miss++;
                    if (missed.Count < 10) missed.Add($"{what} at ({sx:F0},{sy:F0})");
                }
            }
        }
        for (int vx = 0; vx < 8; vx++)
            for (int vy = 0; vy < 8; vy++)
            {
                Side(V(vx, vy), V(vx + 1, vy), $"east-west side {vx},{vy}");
                Side(V(vx, vy), V(vx, vy + 1), $"north-south side {vx},{vy}");
            }
        Assert.True(hit > 40, $"{hit} sampled points on screen");
        Assert.True(miss <= hit / 50, $"{miss} of {hit + miss} points on the cells' sides have no line: {string.Join("; ", missed)}");
    }

    private static int FreePort()
    {
        var l = new TcpListener(IPAddress.Loopback, 0);
        l.Start();
        int port = ((IPEndPoint)l.LocalEndpoint).Port;
        l.Stop();
        return port;
    }
}
