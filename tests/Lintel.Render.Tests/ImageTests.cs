using Lintel.Dat.Textures;
using StbImageSharp;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>PNG output and golden-image comparison.</summary>
public class ImageTests
{
    private static RgbaImage Pattern(int w, int h, int seed)
    {
        var rng = new Random(seed);
        var image = new RgbaImage(w, h);
        rng.NextBytes(image.Pixels);
        for (int i = 3; i < image.Pixels.Length; i += 4) image.Pixels[i] = 255;
        return image;
    }

    [Fact]
    public void PngRoundTripsExactly()
    {
        using var dir = new TempDir();
        var image = Pattern(37, 23, 1);
        image.SetPixel(0, 0, 1, 2, 3, 128); // alpha survives too
        var path = dir.File("sub/frame.png");
        PngFile.Write(path, image);
        PngFile.Write(path, image); // overwriting is fine
        Assert.Single(Directory.GetFiles(Path.GetDirectoryName(path)!)); // no temp file left behind
        using var stream = File.OpenRead(path);
        var decoded = ImageResult.FromStream(stream, ColorComponents.RedGreenBlueAlpha);
        Assert.Equal(37, decoded.Width);
        Assert.Equal(23, decoded.Height);
        Assert.Equal(image.Pixels, decoded.Data);
        Assert.Equal(image.Pixels, ImageResult.FromMemory(PngFile.Encode(image), ColorComponents.RedGreenBlueAlpha).Data);
    }

    [Fact]
    public void GoldenComparisonToleratesNoiseButCatchesChanges()
    {
        var golden = Pattern(100, 80, 2);
        var noisy = new RgbaImage(100, 80, (byte[])golden.Pixels.Clone());
        var rng = new Random(3);
        for (int i = 0; i < noisy.Pixels.Length; i++)
            if (i % 4 != 3) noisy.Pixels[i] = (byte)Math.Clamp(noisy.Pixels[i] + rng.Next(-2, 3), 0, 255);
        var ok = ImageComparison.Compare(golden, noisy);
        Assert.True(ok.Passed, ok.Report);
        Assert.True(ok.MaxChannelDelta <= 2);

        var changed = new RgbaImage(100, 80, (byte[])golden.Pixels.Clone());
        for (int y = 10; y < 20; y++)
            for (int x = 10; x < 20; x++) changed.SetPixel(x, y, 255, 0, 255, 255);
        var bad = ImageComparison.Compare(golden, changed);
        Assert.False(bad.Passed);
        Assert.True(bad.DifferingPixels is > 90 and <= 100, bad.Report);
        Assert.Equal((10, 10), bad.FirstDifference);
        Assert.Contains("MISMATCH", bad.Report);

        // A few stray pixels pass under a looser fraction.
        Assert.True(ImageComparison.Compare(golden, changed, new ImageComparisonOptions { MaxDifferingFraction = 0.02 }).Passed);
        Assert.False(ImageComparison.Compare(golden, Pattern(100, 81, 2)).Passed);
    }
}
