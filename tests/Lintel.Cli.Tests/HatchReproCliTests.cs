using System.Text.Json;
using Lintel.Dat.Tests;
using StbImageSharp;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 22's repro, exactly as a user types it: the real Holtburg cottage imported, then the eye a few centimetres
/// above the floor hatch of 0xA9B40143, looking straight down. The hatch's portal lies within the near distance of the
/// eye; before the fix the whole frame stayed at the clear colour for z 94.02–94.045 and PView returned only the root.
/// </summary>
public class HatchReproCliTests : IClassFixture<HatchReproCliTests.ImportedCottage>
{
    private readonly ImportedCottage _cottage;

    public HatchReproCliTests(ImportedCottage cottage) => _cottage = cottage;

    /// <summary><c>lintel import openac tests/fixtures/openac-holtburg --out W</c>, once for the class.</summary>
    public sealed class ImportedCottage : IDisposable
    {
        private readonly TempDir _dir = new();

        public ImportedCottage()
        {
            World = _dir.File("W");
            var (code, _, err) = WorldCliTests.Run("import", "openac", Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg"), "--out", World);
            if (code != 0) throw new InvalidOperationException("import openac failed: " + err);
        }

        public string World { get; }

        public string File(string name) => _dir.File(name);

        public void Dispose() => _dir.Dispose();
    }

    [Theory]
    [InlineData("94.02")]
    [InlineData("94.03")]
    [InlineData("94.04")]
    [InlineData("94.045")]
    [InlineData("94.05")]
    [InlineData("94.06")]
    public void LookingDownAtTheCottagesHatchFromJustAboveItDrawsTheWholeFrame(string z)
    {
        string[] pose = ["--world", _cottage.World, "--cell", "0xA9B40143", "--eye", $"141.4,6.2,{z}", "--yaw", "0", "--pitch", "-89"];

        var png = _cottage.File($"f{z}.png");
        var (code, text, err) = WorldCliTests.Run(["render", .. pose, "--size", "320x180", "--out", png]);
        Assert.True(code == 0, err);
        Assert.DoesNotContain("note:", text); // the eye is in 0xA9B40143, the root
        var image = ImageResult.FromMemory(File.ReadAllBytes(png), ColorComponents.RedGreenBlueAlpha);
        int clear = 0;
        for (int i = 0; i < image.Data.Length; i += 4)
            if (image.Data[i] == 255 && image.Data[i + 1] == 0 && image.Data[i + 2] == 255) clear++; // RenderOptions.ClearColor (magenta)
        Assert.True(clear == 0, $"z {z}: {clear} of {image.Width * image.Height} pixels left at the clear colour");

        // PView sees through the hatch: more than the root, and the cells under it fill the screen.
        (code, text, err) = WorldCliTests.Run(["pview", .. pose, "--json"]);
        Assert.True(code == 0, err);
        using var json = JsonDocument.Parse(text);
        Assert.True(json.RootElement.GetProperty("eyeInRoot").GetBoolean());
        var cells = json.RootElement.GetProperty("cells").EnumerateArray().ToList();
        Assert.True(cells.Count > 1, $"z {z}: PView drew only {cells.Count} cell(s): {text}");
    }
}
