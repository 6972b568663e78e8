using System.Numerics;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>What a person checks in the viewer, in a real browser (chromium + WebGL2 through SwiftShader).</summary>
[Collection("browser")]
public class BrowserTests : IClassFixture<ViewerFixture>, IClassFixture<BrowserFixture>
{
    private readonly ViewerFixture _server;
    private readonly BrowserFixture _browser;

    public BrowserTests(ViewerFixture server, BrowserFixture browser)
    {
        _server = server;
        _browser = browser;
    }

    private Task<ViewerPage> Open(string query, Func<Microsoft.Playwright.IPage, Task>? prepare = null) => ViewerPage.OpenAsync(_browser.Browser, _server.Url, query, prepare);

    /// <summary>The number of pixels that match once more than <paramref name="least"/> do (or after at least 15 s): see <see cref="ViewerPage.CaptureUntilAsync"/>.</summary>
    private static async Task<int> UntilPixels(ViewerPage page, Func<byte[], int, bool> match, int least)
    {
        int Count(byte[] rgba) => Enumerable.Range(0, ViewerPage.Width * ViewerPage.Height).Count(k => match(rgba, k));
        var (rgba, _) = await page.CaptureUntilAsync(rgba => Count(rgba) > least);
        return Count(rgba);
    }

    /// <summary>Holds every Surface the page asks for until <paramref name="release"/> completes (a slow link, or a slow server).</summary>
    private static Func<Microsoft.Playwright.IPage, Task> HoldSurfaces(Task release) => page => page.RouteAsync("**/api/surface/**", async route =>
    {
        await release;
        try { await route.ContinueAsync(); }
        catch (Microsoft.Playwright.PlaywrightException) { } // the page closed while its request was held
    });

    [BrowserFact]
    public async Task WalkingThroughTheCottageDoorChangesTheHudsCellOncePerCrossing()
    {
        await using var page = await Open("place=street.cottage-door&yaw=0&pitch=0");
        // Record every value the HUD's cell shows, as a person watching it would.
        await page.EvalAsync<bool>("() => { const e = document.getElementById('hud-cell'); window.hudCells = [e.textContent]; new MutationObserver(() => window.hudCells.push(e.textContent)).observe(e, { childList: true, characterData: true, subtree: true }); return true; }");
        await page.KeyDownAsync("KeyW");
        await page.WaitAsync("() => window.lintel.frame.cell === 0xA9B40101", 20_000); // through the vestibule into the main room
        await page.KeyUpAsync("KeyW");
        await page.Page.WaitForTimeoutAsync(500);
        await page.LookAsync(180, 0);
        await page.KeyDownAsync("KeyW");
        await page.WaitAsync("() => (window.lintel.frame.cell & 0xffff) < 0x100 && window.lintel.frame.position[1] < 94.5", 20_000); // back out onto the street
        await page.KeyUpAsync("KeyW");
        await page.Page.WaitForTimeoutAsync(300);

        var hud = await page.EvalAsync<string[]>("() => window.hudCells");
        var server = await page.EvalAsync<string[]>("() => window.lintel.cellChanges.filter(c => c.type === 'cell').map(c => c.to)");
        // Each value the HUD showed is a cell the server's body entered, in order, each exactly once per crossing.
        Assert.Equal("0xA9B4000C", hud[0]);
        Assert.Equal(server, hud.Skip(1).ToArray());
        Assert.Contains("0xA9B40100", hud);
        Assert.Contains("0xA9B40101", hud);
        for (int i = 1; i < hud.Length; i++) Assert.NotEqual(hud[i - 1], hud[i]);
        // In and out again: street → vestibule → main room → vestibule → street, no flicker on the way.
        int vestibule = hud.Count(c => c == "0xA9B40100"), main = hud.Count(c => c == "0xA9B40101");
        Assert.Equal(2, vestibule);
        Assert.Equal(1, main);
        for (int i = 2; i < hud.Length; i++) Assert.False(hud[i] == hud[i - 2] && hud[i - 1] != "0xA9B40101", $"flicker {hud[i - 2]} → {hud[i - 1]} → {hud[i]}");
    }

    [BrowserFact]
    public async Task FromInsideAtTheDoorTheSkyShowsThroughTheDoorwayAndNowhereElse()
    {
        await using var page = await Open("place=cottage.door-inside&yaw=180&pitch=12&sources=1&hud=0");
        await page.LookAsync(180, 12);
        var (rgba, frame) = await page.CaptureAsync();
        Assert.True(frame.GetProperty("landscapeDrawn").GetBoolean());
        var outside = Pixels.Regions(frame, 0);
        Assert.NotEmpty(outside);
        int sky = 0, skyInside = 0, deepInside = 0;
        for (int y = 0; y < ViewerPage.Height; y++)
        {
            for (int x = 0; x < ViewerPage.Width; x++)
            {
                int i = y * ViewerPage.Width + x;
                float d = Pixels.Distance(outside, x, y);
                if (Pixels.IsSky(rgba, i) || Pixels.IsTerrain(rgba, i))
                {
                    Assert.True(d <= 1.5f, $"sky or terrain at ({x},{y}), {d:F1} px outside the doorway");
                    if (Pixels.IsSky(rgba, i)) sky++;
                }
                if (d < -2)
                {
                    deepInside++;
                    if (Pixels.IsSky(rgba, i) || Pixels.IsTerrain(rgba, i) || Pixels.Is(rgba, i, 255, 0, 0)) skyInside++;
                }
            }
        }
        Assert.True(sky > 1000, $"the sky shows through the doorway ({sky} pixels)");
        Assert.True(deepInside > 5000, "the doorway is a real part of the view");
        Assert.Equal(deepInside, skyInside); // every pixel well inside the doorway is the outside (sky, terrain or a shell)
    }

    [BrowserFact]
    public async Task InTheDungeonNoSkyOrTerrainPixelAppearsAtAnyOfEightHeadings()
    {
        await using var page = await Open("place=dungeon.crossing&yaw=0&pitch=0&sources=1&hud=0");
        for (int yaw = 0; yaw < 360; yaw += 45)
        {
            await page.LookAsync(yaw, 0);
            var (rgba, frame) = await page.CaptureAsync();
            Assert.False(frame.GetProperty("landscapeDrawn").GetBoolean());
            int cell = 0;
            for (int i = 0; i < ViewerPage.Width * ViewerPage.Height; i++)
            {
                Assert.False(Pixels.IsSky(rgba, i) || Pixels.IsTerrain(rgba, i), $"heading {yaw}: a sky or terrain pixel at {i % ViewerPage.Width},{i / ViewerPage.Width}");
                if (Pixels.Is(rgba, i, 128, 128, 128)) cell++;
            }
            Assert.True(cell > ViewerPage.Width * ViewerPage.Height * 0.9, $"heading {yaw}: the cells cover the view ({cell} pixels)"); // sealed: no holes
        }
    }

    [BrowserFact]
    public async Task WhileTheCellsSurfacesAreStillOnTheWayTheCellsCoverTheViewWithNoHole()
    {
        // The surfaces are held for the whole test: the page has the cells' meshes and nothing of their materials.
        var release = new TaskCompletionSource();
        try
        {
            await using var page = await Open("place=dungeon.crossing&yaw=0&pitch=0&sources=1&hud=0", HoldSurfaces(release.Task));
            await page.LookAsync(0, 0);
            // The cells' meshes may still be arriving on a loaded machine: look again until they cover the view. With the
            // surfaces held for good, a page that skips a part without its surface never gets there.
            int cell = await UntilPixels(page, (rgba, k) => Pixels.Is(rgba, k, 128, 128, 128), (int)(ViewerPage.Width * ViewerPage.Height * 0.9));
            Assert.True(cell > ViewerPage.Width * ViewerPage.Height * 0.9, $"the cells cover the view before their surfaces arrive ({cell} pixels)");
        }
        finally { release.TrySetResult(); }
    }

    [BrowserFact]
    public async Task ABodyWhoseModelHasArrivedIsDrawnBeforeItsSurfaces()
    {
        // B's Setup and its parts' GfxObjs reach A's page; their surfaces do not. The body must not vanish between its
        // stand-in (drawn while the model is on its way) and its textured model.
        var release = new TaskCompletionSource();
        var answered = new System.Collections.Concurrent.ConcurrentDictionary<string, bool>(StringComparer.OrdinalIgnoreCase);
        var models = new[] { _server.World.BodySetup.Id }.Concat(_server.World.BodySetup.Parts).Select(id => $"/api/model/0x{id:X8}").ToArray();
        try
        {
            await using var a = await Open("place=street.middle&yaw=0&pitch=0&sources=1&hud=0", async page =>
            {
                await HoldSurfaces(release.Task)(page);
                page.Response += (_, r) => answered[new Uri(r.Url).AbsolutePath] = true;
            });
            await using var b = await Open("place=street.middle&yaw=180&pitch=0");
            await a.WaitAsync("() => window.lintel.frame.onWalkable");
            await b.WaitAsync("() => window.lintel.frame.onWalkable");
            var pa = await a.PositionAsync();
            var pb = await b.PositionAsync();
            float yaw = MathF.Atan2(pb.X - pa.X, pb.Y - pa.Y) * 180 / MathF.PI;
            await a.LookAsync((yaw + 360) % 360, -10);
            int bId = await b.EvalAsync<int>("() => window.lintel.self");
            await a.WaitAsync($"() => window.lintel.frame.steps.some(s => s.bodies.some(x => x.id === {bId}))");
            for (int i = 0; i < 600 && !models.All(answered.ContainsKey); i++) await a.Page.WaitForTimeoutAsync(50);
            Assert.True(models.All(answered.ContainsKey), $"the body's models reached the page ({string.Join(", ", models.Where(m => !answered.ContainsKey(m)))} did not)");
            int body = await UntilPixels(a, Pixels.IsBody, 500); // frames drawn with the models in hand
            Assert.True(body > 500, $"A sees B's body while its surfaces are on the way ({body} pixels)");
        }
        finally { release.TrySetResult(); }
    }

    [BrowserFact]
    public async Task TwoSessionsSeeEachOtherAndCannotWalkThroughEachOther()
    {
        await using var a = await Open("place=street.middle&yaw=0&pitch=0&sources=1&hud=0");
        await using var b = await Open("place=street.middle&yaw=180&pitch=0");
        // Both bodies at rest before A turns to B (a loaded machine may still be settling B when its page opens).
        await a.WaitAsync("() => window.lintel.frame.onWalkable");
        await b.WaitAsync("() => window.lintel.frame.onWalkable");
        var pa = await a.PositionAsync();
        var pb = await b.PositionAsync();
        Assert.True(Vector3.Distance(pa, pb) > 0.9f, "the second body was placed clear of the first");
        float yaw = MathF.Atan2(pb.X - pa.X, pb.Y - pa.Y) * 180 / MathF.PI;
        await a.LookAsync((yaw + 360) % 360, -10);
        int bId = await b.EvalAsync<int>("() => window.lintel.self");
        await a.WaitAsync($"() => window.lintel.frame.steps.some(s => s.bodies.some(x => x.id === {bId}))");
        int body = await UntilPixels(a, Pixels.IsBody, 500); // the stand-in at once, the model when it has arrived
        Assert.True(body > 500, $"A sees B's body ({body} pixels)");
        // B looks back at A and sees it too (its frames carry A's body).
        await b.LookAsync((yaw + 180 + 360) % 360, -10);
        Assert.True(await b.EvalAsync<bool>($"() => window.lintel.frame.steps.some(s => s.bodies.some(x => x.id === {await a.EvalAsync<int>("() => window.lintel.self")}))"));

        // A walks straight at B for two seconds: the bodies' spheres stop it short.
        await a.KeyDownAsync("KeyW");
        await a.Page.WaitForTimeoutAsync(2000);
        await a.KeyUpAsync("KeyW");
        await a.Page.WaitForTimeoutAsync(300);
        pa = await a.PositionAsync();
        pb = await b.PositionAsync();
        // Creatures collide by their spheres (retail), not by the Setup's wider bounding radius.
        float radius = _server.World.BodyShape.Foot.Radius;
        float apart = new Vector2(pa.X - pb.X, pa.Y - pb.Y).Length();
        Assert.True(apart >= 2 * radius - 0.02f, $"A walked into B: their centres are {apart:F3} m apart, less than two sphere radii ({2 * radius} m)");
    }

    [BrowserFact]
    public async Task TheDrawCallsFollowTheVisibleCellsNotTheLoadedWorld()
    {
        // The sample world holds hundreds of EnvCells (the dungeon, the 500-cell corridor, the buildings); the page draws
        // only the frame plan's cells and their objects: a stencil pass and a few surface batches each.
        int loaded = _server.World.EnvCellCount;
        Assert.True(loaded > 500, $"the world has many cells ({loaded})");
        await using var page = await Open("place=dungeon.crossing&yaw=0&pitch=0&hud=0");
        foreach (int yaw in new[] { 0, 90, 180, 270 })
        {
            await page.LookAsync(yaw, 0);
            await page.WaitAsync("() => window.lintel.rendered > 0 && window.lintel.drawCalls > 0"); // a page on a loaded machine draws late
            Assert.Empty(await page.EvalAsync<string[]>("() => window.lintel.errors"));
            int steps = await page.EvalAsync<int>("() => window.lintel.frame.steps.filter(s => s.polygons.length > 0).length");
            int objects = await page.EvalAsync<int>("() => window.lintel.frame.steps.reduce((n, s) => n + s.bodies.length + s.statics.reduce((m, r) => m + r.count, 0), 0)");
            int calls = await page.EvalAsync<int>("() => window.lintel.drawCalls");
            Assert.True(calls > 0, "the page drew the frame");
            Assert.True(calls <= 12 * steps + 30 * objects + 2, $"heading {yaw}: {calls} draw calls for {steps} visible cells and {objects} objects");
            Assert.True(calls < loaded, $"heading {yaw}: {calls} draw calls, as many as the world's {loaded} cells");
        }
    }

    [BrowserFact]
    public async Task WithoutWebGl2ThePageSaysSoInsteadOfShowingABlankCanvas()
    {
        var page = await _browser.Browser.NewPageAsync();
        await page.AddInitScriptAsync("(() => { const get = HTMLCanvasElement.prototype.getContext; HTMLCanvasElement.prototype.getContext = function (kind, ...rest) { return kind === 'webgl2' ? null : get.call(this, kind, ...rest); }; })()");
        await page.GotoAsync(_server.Url.ToString());
        var message = page.Locator("#message");
        await message.WaitForAsync(new() { State = Microsoft.Playwright.WaitForSelectorState.Visible, Timeout = 10_000 });
        Assert.Contains("WebGL2", await message.TextContentAsync());
        await page.CloseAsync();
    }
}
