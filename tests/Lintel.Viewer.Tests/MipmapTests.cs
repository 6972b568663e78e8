using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Viewer.Tests;

/// <summary>
/// The sample world with every terrain texture of its Region replaced by a one-texel black-and-white checkerboard
/// (256², the size the page loads terrain textures at, so none is resampled): the highest frequency a texture holds.
/// Its average is mid grey; seen far off, many texels fall in one pixel, and only a mipmapped texture averages them.
/// </summary>
public sealed class CheckerTerrainFixture() : EditedSampleWorldFixture("lintel-checker")
{
    public const int Size = 256;

    protected override void EditPortal(string portal)
    {
        var surfaces = new List<uint>();
        using (var file = DatFile.Open(portal))
        {
            // The terrain textures as the Region names them (TerrainDesc → TexMerge → TerrainTex → SurfaceTexture → RenderSurface).
            var merge = file.ReadRecord<Region>(Region.DefaultId).Terrain.LandSurfaces.TexMerge;
            foreach (uint texture in merge.TerrainDescs.Select(d => d.TerrainTex.TextureId).Distinct())
                surfaces.AddRange(file.ReadRecord<SurfaceTexture>(texture).RenderSurfaceIds);
        }
        Assert.NotEmpty(surfaces);
        var rgb = new byte[Size * Size * 3];
        for (int y = 0; y < Size; y++)
        {
            for (int x = 0; x < Size; x++)
            {
                byte v = (x + y) % 2 == 0 ? (byte)255 : (byte)0;
                rgb[3 * (y * Size + x)] = rgb[3 * (y * Size + x) + 1] = rgb[3 * (y * Size + x) + 2] = v;
            }
        }
        using (var editor = DatEditor.Open(portal))
        {
            foreach (uint id in surfaces.Distinct())
                editor.Put(new RenderSurface { Id = id, Width = Size, Height = Size, Format = PixelFormat.CustomLscapeR8G8B8, SourceData = rgb });
            editor.Commit();
        }
    }
}

/// <summary>Terrain textures are mipmapped: distant terrain shows its texture's average, not speckles.</summary>
[Collection("browser")]
public class MipmapTests : IClassFixture<CheckerTerrainFixture>, IClassFixture<BrowserFixture>
{
    private readonly CheckerTerrainFixture _world;
    private readonly BrowserFixture _browser;
    private readonly ITestOutputHelper _output;

    public MipmapTests(CheckerTerrainFixture world, BrowserFixture browser, ITestOutputHelper output)
    {
        _world = world;
        _browser = browser;
        _output = output;
    }

    /// <summary>
    /// Looking east over open rolling ground just below the horizon (2° down, first person): the ground in the 40 rows
    /// under the horizon lies far off at a grazing angle (one texture repeat per 24 m cell, 256 texels across it), many
    /// texels to a pixel, and the terrain there is the
    /// checkerboard's mid grey, smooth from pixel to pixel. Without mipmaps each pixel samples a single texel, black
    /// or white, and the far ground speckles (measured on SwiftShader: neighbouring pixels differ by 43 of 255 on average
    /// with mipmapping turned off, by 0.02 with it).
    /// </summary>
    [BrowserFact]
    public async Task DistantTerrainShowsItsTexturesAverageNotSpeckles()
    {
        await using var page = await ViewerPage.OpenAsync(_browser.Browser, _world.Server.LocalUrl!, "place=seam.west&yaw=90&pitch=-2&hud=0");
        await page.WaitAsync("() => window.lintel.terrainTextured === true");
        await page.LookAsync(90, -2);
        // Which pixels are terrain, from the "sources" view of the same pose (terrain is pure green there).
        await page.EvalAsync<bool>("() => { window.lintel.opts.sources = true; return true; }");
        await page.Page.WaitForTimeoutAsync(300);
        var (sources, _) = await page.CaptureAsync();
        await page.EvalAsync<bool>("() => { window.lintel.opts.sources = false; return true; }");
        await page.Page.WaitForTimeoutAsync(300);
        var (rgba, _) = await page.CaptureAsync();
        Directory.CreateDirectory(Path.Combine(Path.GetTempPath(), "lintel-viewer-shots"));
        await page.Page.ScreenshotAsync(new Microsoft.Playwright.PageScreenshotOptions { Path = Path.Combine(Path.GetTempPath(), "lintel-viewer-shots", "mipmap-far-terrain.png") });

        // The far band: in each column, the 40 rows of terrain under the horizon (the first terrain row from the top).
        const int Band = 40;
        long pixels = 0, sum = 0, contrast = 0, pairs = 0, grey = 0;
        for (int x = 0; x + 1 < ViewerPage.Width; x++)
        {
            int horizon = Enumerable.Range(0, ViewerPage.Height).FirstOrDefault(y => Pixels.IsTerrain(sources, y * ViewerPage.Width + x), -1);
            if (horizon < 0) continue;
            for (int y = horizon + 2; y < Math.Min(ViewerPage.Height, horizon + Band); y++)
            {
                int i = y * ViewerPage.Width + x;
                if (!Pixels.IsTerrain(sources, i)) continue;
                int r = rgba[4 * i], g = rgba[4 * i + 1], b = rgba[4 * i + 2];
                pixels++;
                sum += g;
                if (Math.Abs(r - g) <= 2 && Math.Abs(b - g) <= 2) grey++;
                if (Pixels.IsTerrain(sources, i + 1))
                {
                    contrast += Math.Abs(g - rgba[4 * (i + 1) + 1]);
                    pairs++;
                }
            }
        }
        Assert.True(pixels > 10_000, $"{pixels} pixels of far terrain in view");
        double mean = (double)sum / pixels, speckle = (double)contrast / pairs;
        _output.WriteLine($"far terrain: {pixels} pixels, mean {mean:F1}, mean neighbour difference {speckle:F2}, grey {grey}");
        // Textured (the checkerboard is grey; the untextured fallback is the terrain's vertex colour).
        Assert.True(grey > pixels * 0.99, $"{pixels - grey} of {pixels} far terrain pixels are not grey: the terrain is not drawn with its texture");
        // The checkerboard's average, 127.5, lit by the page's light on gently rolling ground (0.55 + 0.45 n·L, n·L
        // between 0.6 and 1 there): between 105 and 128.
        Assert.InRange(mean, 105, 128);
        Assert.True(speckle < 6, $"distant terrain speckles: neighbouring pixels differ by {speckle:F1} of 255 on average (mipmapped, about 0.02)");
    }
}
