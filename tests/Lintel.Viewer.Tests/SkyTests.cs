using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Microsoft.Playwright;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>
/// The sample world with a sky written into its Region, as a user's own dats carry one: two time-of-day keyframes of
/// distinct colours and a "sun" (a yellow box 400 m up) that crosses the sky from 0.25 to 0.75 of the day.
/// </summary>
public sealed class SkyWorldFixture() : EditedSampleWorldFixture("lintel-sky")
{
    public static readonly ColorArgb Dawn = new(0xFFC83C28), Noon = new(0xFF283CC8);
    public const uint SunGfx = 0x0100F0A1, SunSurface = 0x0800F0A1;

    protected override void EditPortal(string portal)
    {
        Region region;
        using (var file = DatFile.Open(portal)) region = file.ReadRecord<Region>(Region.DefaultId);
        region.Sky = new SkyDesc
        {
            TickSize = 1,
            LightTickSize = 1,
            DayGroups =
            [
                new DayGroup
                {
                    ChanceOfOccur = 1,
                    DayName = "Test day",
                    SkyObjects = [new SkyObject { BeginTime = 0.25f, EndTime = 0.75f, BeginAngle = -60, EndAngle = 60, DefaultGfxObjId = SunGfx }],
                    SkyTimes =
                    [
                        new SkyTimeOfDay { Begin = 0, DirBright = 1, AmbBright = 0.5f, DirColor = new ColorArgb(0xFFFFFFFF), AmbColor = new ColorArgb(0xFF808080), WorldFogColor = Dawn, MinWorldFog = 80, MaxWorldFog = 350 },
                        new SkyTimeOfDay { Begin = 0.5f, DirBright = 1, AmbBright = 0.5f, DirColor = new ColorArgb(0xFFFFFFFF), AmbColor = new ColorArgb(0xFF808080), WorldFogColor = Noon, MinWorldFog = 80, MaxWorldFog = 350 },
                    ],
                },
            ],
        };
        region.PartsMask |= RegionParts.HasSkyInfo;
        using (var editor = DatEditor.Open(portal))
        {
            editor.Put(region);
            editor.Put(new Surface { Id = SunSurface, Type = SurfaceType.Base1Solid | SurfaceType.Luminous, Color = new ColorArgb(0xFFFFE000), Diffuse = 1 });
            editor.Put(Props.Box(SunGfx, new Box3(new Vector3(-70, -70, 400), new Vector3(70, 70, 420)), SunSurface, collides: false));
            editor.Commit();
        }
    }
}

/// <summary>The sky drawn from the Region's sky data: its colour by time of day, its objects in their windows.</summary>
[Collection("browser")]
public class SkyTests : IClassFixture<SkyWorldFixture>, IClassFixture<BrowserFixture>
{
    private readonly SkyWorldFixture _sky;
    private readonly BrowserFixture _browser;

    public SkyTests(SkyWorldFixture sky, BrowserFixture browser)
    {
        _sky = sky;
        _browser = browser;
    }

    [BrowserFact]
    public async Task TheSkyTakesTheRegionsColoursAndObjectsByTimeOfDay()
    {
        await using var page = await ViewerPage.OpenAsync(_browser.Browser, _sky.Server.LocalUrl!, "place=street.middle&yaw=0&pitch=60&hud=0&time=0.1");
        await page.LookAsync(0, 60);
        foreach (var (time, sun) in new[] { (0.1f, false), (0.5f, true), (0.9f, false) })
        {
            string t = time.ToString(System.Globalization.CultureInfo.InvariantCulture);
            await page.EvalAsync<bool>($"() => {{ window.lintel.opts.timeOfDay = {t}; return true; }}");
            // The sky's colour at once; the sun when its model has arrived (a loaded machine may take longer than a few frames).
            var (rgba, _) = await page.CaptureUntilAsync(rgba => !sun || Yellow(rgba) > 500);
            Directory.CreateDirectory(Path.Combine(Path.GetTempPath(), "lintel-viewer-shots"));
            await page.Page.ScreenshotAsync(new PageScreenshotOptions { Path = Path.Combine(Path.GetTempPath(), "lintel-viewer-shots", $"sky-{t}.png") });
            // Between the keyframes at 0 (dawn) and 0.5 (noon), wrapping at midnight: the colour the day is at.
            float f = time < 0.5f ? time / 0.5f : (time - 0.5f) / 0.5f;
            var (from, to) = time < 0.5f ? (SkyWorldFixture.Dawn, SkyWorldFixture.Noon) : (SkyWorldFixture.Noon, SkyWorldFixture.Dawn);
            int Mix(byte a, byte b) => (int)MathF.Round(a + (b - a) * f);
            var expected = (Mix(from.R, to.R), Mix(from.G, to.G), Mix(from.B, to.B));
            int sky = 0, yellow = Yellow(rgba);
            for (int i = 0; i < ViewerPage.Width * ViewerPage.Height; i++)
            {
                int r = rgba[4 * i], g = rgba[4 * i + 1], b = rgba[4 * i + 2];
                if (Math.Abs(r - expected.Item1) <= 2 && Math.Abs(g - expected.Item2) <= 2 && Math.Abs(b - expected.Item3) <= 2) sky++;
            }
            Assert.True(sky > ViewerPage.Width * ViewerPage.Height / 4, $"time {t}: {sky} pixels of the sky's colour {expected}");
            if (sun) Assert.True(yellow > 500, $"time {t}: the sun shows ({yellow} pixels)");
            else Assert.Equal(0, yellow);
        }

        static int Yellow(byte[] rgba)
        {
            int n = 0;
            for (int i = 0; i < ViewerPage.Width * ViewerPage.Height; i++)
                if (rgba[4 * i] > 240 && rgba[4 * i + 1] > 210 && rgba[4 * i + 2] < 20) n++;
            return n;
        }
    }
}

/// <summary>
/// A fresh sample world, as plain <c>lintel serve</c> serves it, draws the sky its Region holds (not the page's fixed
/// gradient): the API carries the Region's keyframes, and at each keyframe's time the page's sky is that keyframe's
/// colour, the sun overhead at noon and the moon at midnight. The expected values are read from the dat itself.
/// </summary>
[Collection("browser")]
public class SampleWorldSkyTests : IClassFixture<ViewerFixture>, IClassFixture<BrowserFixture>
{
    private readonly ViewerFixture _server;
    private readonly BrowserFixture _browser;

    public SampleWorldSkyTests(ViewerFixture server, BrowserFixture browser)
    {
        _server = server;
        _browser = browser;
    }

    [BrowserFact]
    public async Task AFreshSampleWorldServesAndDrawsItsRegionsSky()
    {
        DayGroup day;
        var surfaceColours = new Dictionary<uint, ColorArgb>();
        using (var portal = DatFile.Open(Path.Combine(_server.Directory, "client_portal.dat")))
        {
            var region = portal.ReadRecord<Region>(Region.DefaultId);
            Assert.NotNull(region.Sky);
            day = region.Sky.DayGroups[0];
            foreach (var o in day.SkyObjects)
                surfaceColours[o.DefaultGfxObjId] = portal.ReadRecord<Surface>(portal.ReadRecord<GfxObj>(o.DefaultGfxObjId).Surfaces[0]).Color;
        }
        Assert.True(day.SkyTimes.Count >= 4);

        using var http = new HttpClient();
        using var world = System.Text.Json.JsonDocument.Parse(await http.GetStringAsync(new Uri(_server.Url, "/api/world")));
        var times = world.RootElement.GetProperty("sky").GetProperty("times").EnumerateArray().ToArray();
        Assert.Equal(day.SkyTimes.Select(t => t.Begin), times.Select(t => t.GetProperty("begin").GetSingle()));
        Assert.Equal(day.SkyTimes.Select(t => new[] { (int)t.WorldFogColor.R, t.WorldFogColor.G, t.WorldFogColor.B }), times.Select(t => t.GetProperty("fog").EnumerateArray().Select(c => c.GetInt32()).ToArray()));

        await using var page = await ViewerPage.OpenAsync(_browser.Browser, _server.Url, "place=street.middle&yaw=0&pitch=80&hud=0&time=0");
        await page.LookAsync(0, 80);
        foreach (var key in day.SkyTimes)
        {
            string t = key.Begin.ToString(System.Globalization.CultureInfo.InvariantCulture);
            await page.EvalAsync<bool>($"() => {{ window.lintel.opts.timeOfDay = {t}; return true; }}");
            // The keyframe's colour at once; each sky object that is up when its model has arrived (a loaded machine may
            // take longer than a few frames).
            bool Up(SkyObject o) => o.BeginTime < o.EndTime ? key.Begin > o.BeginTime && key.Begin < o.EndTime : key.Begin > o.BeginTime || key.Begin < o.EndTime;
            var (rgba, _) = await page.CaptureUntilAsync(rgba => day.SkyObjects.All(o => !Up(o) || Count(rgba, surfaceColours[o.DefaultGfxObjId]) > 100));
            Directory.CreateDirectory(Path.Combine(Path.GetTempPath(), "lintel-viewer-shots"));
            await page.Page.ScreenshotAsync(new PageScreenshotOptions { Path = Path.Combine(Path.GetTempPath(), "lintel-viewer-shots", $"sample-sky-{t}.png") });
            var c = key.WorldFogColor;
            int sky = Count(rgba, c);
            Assert.True(sky > ViewerPage.Width * ViewerPage.Height / 2, $"time {t}: {sky} pixels of the Region's sky colour ({c.R}, {c.G}, {c.B})");
            // Each sky object shows exactly inside its window (at a keyframe inside it, it is up).
            for (int k = 0; k < day.SkyObjects.Count; k++)
            {
                var o = day.SkyObjects[k];
                bool up = Up(o);
                int shown = Count(rgba, surfaceColours[o.DefaultGfxObjId]);
                if (up) Assert.True(shown > 100, $"time {t}: sky object {k} is up but shows in {shown} pixels");
                else if (key.Begin != o.BeginTime && key.Begin != o.EndTime) Assert.Equal(0, shown);
            }
        }
    }

    private static int Count(byte[] rgba, ColorArgb c)
    {
        int n = 0;
        for (int i = 0; i < ViewerPage.Width * ViewerPage.Height; i++)
            if (Math.Abs(rgba[4 * i] - c.R) <= 2 && Math.Abs(rgba[4 * i + 1] - c.G) <= 2 && Math.Abs(rgba[4 * i + 2] - c.B) <= 2) n++;
        return n;
    }
}
