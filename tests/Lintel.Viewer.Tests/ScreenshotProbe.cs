using Microsoft.Playwright;
using Xunit;

namespace Lintel.Viewer.Tests;

public class ScreenshotProbe : IClassFixture<ViewerFixture>
{
    private readonly ViewerFixture _f;

    public ScreenshotProbe(ViewerFixture f) => _f = f;

    [Fact]
    public async Task Probe()
    {
        using var pw = await Playwright.CreateAsync();
        await using var browser = await pw.Chromium.LaunchAsync(new BrowserTypeLaunchOptions
        {
            ExecutablePath = "/usr/bin/chromium",
            Headless = true,
            Args = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
        });
        var page = await browser.NewPageAsync(new BrowserNewPageOptions { ViewportSize = new ViewportSize { Width = 960, Height = 540 } });
        var logs = new List<string>();
        page.Console += (_, m) => logs.Add(m.Text);
        var places = Environment.GetEnvironmentVariable("PROBE_PLACES")?.Split(',') ?? ["cottage.door-inside"];
        foreach (var place in places)
        {
            var parts = place.Split(':');
            await page.GotoAsync(new Uri(_f.Url, $"?place={parts[0]}&yaw={(parts.Length > 1 ? parts[1] : "180")}&pitch=-5").ToString());
            await page.WaitForFunctionAsync("() => window.lintel.frames > 10");
            await page.WaitForTimeoutAsync(1500);
            await page.ScreenshotAsync(new PageScreenshotOptions { Path = $"/tmp/img/probe-{parts[0]}.png" });
        }
        File.WriteAllLines("/tmp/img/probe-console.txt", logs);
    }
}
