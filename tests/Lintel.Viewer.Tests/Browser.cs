using System.Numerics;
using System.Text.Json;
using Microsoft.Playwright;
using StbImageSharp;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>
/// A browser test: runs in Debian's chromium (/usr/bin/chromium, or $LINTEL_CHROMIUM) driven by Playwright. When the
/// browser is missing the test fails and says how to install it; set LINTEL_SKIP_BROWSER_TESTS=1 to skip these
/// tests on purpose (CI never sets it: .ci/run installs chromium). They test the page and the server it talks to,
/// not the runtime, so the default <c>dotnet test</c> runs them on net10.0 only (on net8.0 they are two minutes of the
/// suite's wall time); <c>LINTEL_BROWSER_TESTS=all</c> runs them on every runtime, as CI does.
/// </summary>
public sealed class BrowserFactAttribute : FactAttribute
{
    /// <summary>The runtime the browser tests run on by default (the newest the suite targets).</summary>
    public const int DefaultRuntimeMajor = 10;

    public BrowserFactAttribute()
    {
        if (Environment.GetEnvironmentVariable("LINTEL_SKIP_BROWSER_TESTS") == "1") Skip = "LINTEL_SKIP_BROWSER_TESTS=1: browser tests skipped on request";
        else if (Environment.Version.Major != DefaultRuntimeMajor && Environment.GetEnvironmentVariable("LINTEL_BROWSER_TESTS") != "all")
            Skip = $"a browser test: runs on net{DefaultRuntimeMajor}.0 by default; LINTEL_BROWSER_TESTS=all runs it on this runtime too (CI does)";
    }
}

/// <summary>One headless chromium for a test class, with the flags that work on this machine (software WebGL through SwiftShader).</summary>
public sealed class BrowserFixture : IAsyncLifetime
{
    public static string ChromiumPath => Environment.GetEnvironmentVariable("LINTEL_CHROMIUM") is { Length: > 0 } p ? p : "/usr/bin/chromium";

    private IPlaywright? _playwright;

    public IBrowser Browser { get; private set; } = null!;

    public async Task InitializeAsync()
    {
        if (Environment.GetEnvironmentVariable("LINTEL_SKIP_BROWSER_TESTS") == "1") return;
        if (!File.Exists(ChromiumPath))
            throw new InvalidOperationException($"the browser tests need chromium at {ChromiumPath}: install it (apt-get install chromium; .ci/run does) or point LINTEL_CHROMIUM at one, or set LINTEL_SKIP_BROWSER_TESTS=1 to skip them");
        _playwright = await Playwright.CreateAsync();
        Browser = await _playwright.Chromium.LaunchAsync(new BrowserTypeLaunchOptions
        {
            ExecutablePath = ChromiumPath,
            Headless = true,
            Args = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic", "--disable-gpu-vsync"],
        });
    }

    public async Task DisposeAsync()
    {
        if (Browser != null) await Browser.DisposeAsync();
        _playwright?.Dispose();
    }
}

/// <summary>A page of the viewer and what a test reads from it.</summary>
internal sealed class ViewerPage(IPage page) : IAsyncDisposable
{
    public const int Width = 640, Height = 360;

    public IPage Page { get; } = page;

    /// <summary>Opens the viewer at <paramref name="query"/>; <paramref name="prepare"/> runs on the page before it loads (routes, listeners).</summary>
    public static async Task<ViewerPage> OpenAsync(IBrowser browser, Uri server, string query, Func<IPage, Task>? prepare = null)
    {
        var page = await browser.NewPageAsync(new BrowserNewPageOptions { ViewportSize = new ViewportSize { Width = Width, Height = Height } });
        if (prepare != null) await prepare(page);
        await page.GotoAsync(new Uri(server, "?" + query).ToString());
        var viewer = new ViewerPage(page);
        await viewer.WaitAsync("() => window.lintel.frames > 3 && window.lintel.self > 0");
        return viewer;
    }

    public Task WaitAsync(string predicate, int timeoutMs = 30_000) =>
        Page.WaitForFunctionAsync(predicate, null, new PageWaitForFunctionOptions { Timeout = timeoutMs, PollingInterval = 50 });

    public async Task<T> EvalAsync<T>(string js) => await Page.EvaluateAsync<T>(js);

    /// <summary>Turns the view and waits until the server's frames show it (the eye is the server's).</summary>
    public async Task LookAsync(float yaw, float pitch)
    {
        await Page.EvaluateAsync($"() => {{ window.lintel.look.yaw = {yaw.ToString(System.Globalization.CultureInfo.InvariantCulture)}; window.lintel.look.pitch = {pitch.ToString(System.Globalization.CultureInfo.InvariantCulture)}; }}");
        await WaitAsync($"() => window.lintel.frame && Math.abs(((window.lintel.frame.camera.yaw - {yaw.ToString(System.Globalization.CultureInfo.InvariantCulture)}) % 360 + 540) % 360 - 180) < 0.05 && Math.abs(window.lintel.frame.camera.pitch - {pitch.ToString(System.Globalization.CultureInfo.InvariantCulture)}) < 0.05");
        await Page.WaitForTimeoutAsync(300); // a few animation frames of the settled view, and its textures
    }

    /// <summary>The canvas as RGBA pixels, with the current frame plan the page drew it from.</summary>
    public async Task<(byte[] Rgba, JsonElement Frame)> CaptureAsync()
    {
        // The page draws its latest plan in its next animation frame, not when the plan arrives: wait for two of them,
        // so the canvas shows (at least) the plan read here — on a loaded machine the page may not have drawn it yet.
        // (At most 5 s: a page that stopped drawing gives the capture it has, and the assertions say what is wrong.)
        await Page.EvaluateAsync("() => new Promise(done => { setTimeout(() => done(false), 5000); requestAnimationFrame(() => requestAnimationFrame(() => done(true))); })");
        var before = await EvalAsync<JsonElement>("() => JSON.parse(JSON.stringify(window.lintel.frame, (k, v) => v instanceof Float32Array ? Array.from(v) : v))");
        var png = await Page.Locator("#view").ScreenshotAsync();
        var image = ImageResult.FromMemory(png, ColorComponents.RedGreenBlueAlpha);
        Assert.Equal(Width, image.Width);
        Assert.Equal(Height, image.Height);
        return (image.Data, before);
    }

    /// <summary>
    /// Captures until <paramref name="done"/> holds for the pixels (or 60 captures, 250 ms apart: at least 15 s) and returns the last capture: for
    /// what a page on a loaded machine may draw a few frames late (a model or texture still on its way), never for what
    /// it must not draw at all.
    /// </summary>
    public async Task<(byte[] Rgba, JsonElement Frame)> CaptureUntilAsync(Func<byte[], bool> done)
    {
        var capture = await CaptureAsync();
        for (int attempt = 1; attempt < 60 && !done(capture.Rgba); attempt++)
        {
            await Page.WaitForTimeoutAsync(250);
            capture = await CaptureAsync();
        }
        return capture;
    }

    public Task KeyDownAsync(string key) => Page.Keyboard.DownAsync(key);

    public Task KeyUpAsync(string key) => Page.Keyboard.UpAsync(key);

    public async Task<Vector3> PositionAsync()
    {
        var p = await EvalAsync<float[]>("() => Array.from(window.lintel.frame.position)");
        return new Vector3(p[0], p[1], p[2]);
    }

    public async ValueTask DisposeAsync() => await Page.CloseAsync();
}

/// <summary>Pixels of a "sources" view (every source one flat colour) and screen regions of a frame plan.</summary>
internal static class Pixels
{
    public static bool Is(byte[] rgba, int i, byte r, byte g, byte b) => rgba[4 * i] == r && rgba[4 * i + 1] == g && rgba[4 * i + 2] == b;

    public static bool IsSky(byte[] rgba, int i) => Is(rgba, i, 0, 0, 255);

    public static bool IsTerrain(byte[] rgba, int i) => Is(rgba, i, 0, 255, 0);

    public static bool IsBody(byte[] rgba, int i) => Is(rgba, i, 255, 0, 255);

    /// <summary>The polygons of every step of a kind (0 landscape, 1 depth clear, 2 cell), in pixel coordinates.</summary>
    public static List<Vector2[]> Regions(JsonElement frame, int kind, uint? cell = null)
    {
        var list = new List<Vector2[]>();
        foreach (var step in frame.GetProperty("steps").EnumerateArray())
        {
            if (step.GetProperty("kind").GetInt32() != kind) continue;
            if (cell != null && step.GetProperty("cell").GetUInt32() != cell) continue;
            foreach (var poly in step.GetProperty("polygons").EnumerateArray())
            {
                var v = poly.EnumerateArray().Select(e => e.GetSingle()).ToArray();
                list.Add(Enumerable.Range(0, v.Length / 2).Select(k => new Vector2((v[2 * k] + 1) / 2 * ViewerPage.Width, (1 - v[2 * k + 1]) / 2 * ViewerPage.Height)).ToArray());
            }
        }
        return list;
    }

    /// <summary>Signed distance (pixels) from the pixel centre to the region: negative inside.</summary>
    public static float Distance(List<Vector2[]> region, int x, int y)
    {
        var p = new Vector2(x + 0.5f, y + 0.5f);
        float best = float.MaxValue;
        foreach (var poly in region)
        {
            // Pixel polygons are clockwise on screen (y down); the inside is where every edge's cross product is ≤ 0.
            float inside = float.MinValue;
            for (int i = 0; i < poly.Length; i++)
            {
                var a = poly[i];
                var b = poly[(i + 1) % poly.Length];
                var e = b - a;
                float len = e.Length();
                if (len < 1e-6f) continue;
                float d = (e.X * (p.Y - a.Y) - e.Y * (p.X - a.X)) / len; // > 0 outside for screen-clockwise polygons
                inside = MathF.Max(inside, d);
            }
            best = MathF.Min(best, inside);
        }
        return best;
    }
}
