using Lintel.Render;
using StbImageSharp;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>
/// Golden images of the named views, compared with a tolerance. Regenerate them after an intended change with
/// <c>LINTEL_UPDATE_GOLDEN=1 dotnet test tests/Lintel.Conformance.Tests --filter FullyQualifiedName~Golden</c>,
/// which rewrites tests/golden/*.png; look at the images before committing them.
/// </summary>
public class GoldenImageTests : IClassFixture<SampleWorldFixture>
{
    private const int W = 320, H = 180;
    private readonly SampleWorldFixture _w;

    public GoldenImageTests(SampleWorldFixture w) => _w = w;

    public static TheoryData<string> Views => new("cottage-door-from-inside", "cottage-door-from-street", "cellar-up-stairs", "inn-two-doorways", "dungeon-hall", "mansion-basement", "grove-from-street");

    [Theory]
    [MemberData(nameof(Views))]
    public void TheNamedViewMatchesItsGoldenImage(string view)
    {
        var (_, frame) = _w.Render(view, W, H);
        Assert.Empty(frame.Problems);
        if (Environment.GetEnvironmentVariable("LINTEL_UPDATE_GOLDEN") == "1")
        {
            PngFile.Write(Path.Combine(RepoGoldenFolder(), view + ".png"), frame.Color);
            return;
        }
        var path = Path.Combine(AppContext.BaseDirectory, "golden", view + ".png");
        Assert.True(File.Exists(path), $"no golden image for {view}; generate them with LINTEL_UPDATE_GOLDEN=1 (see this class's comment)");
        var golden = ImageResult.FromMemory(File.ReadAllBytes(path), ColorComponents.RedGreenBlueAlpha);
        var expected = new Lintel.Dat.Textures.RgbaImage(golden.Width, golden.Height, golden.Data);
        var result = ImageComparison.Compare(expected, frame.Color, new ImageComparisonOptions { ChannelTolerance = 8, MaxDifferingFraction = 0.01 });
        Assert.True(result.Passed, $"{view}: {result.Report}");
    }

    /// <summary>tests/golden beside this source file (the test binaries may be built anywhere).</summary>
    private static string RepoGoldenFolder([System.Runtime.CompilerServices.CallerFilePath] string thisFile = "") =>
        Path.GetFullPath(Path.Combine(Path.GetDirectoryName(thisFile)!, "..", "golden"));
}
