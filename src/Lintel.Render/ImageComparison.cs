using Lintel.Dat.Textures;

namespace Lintel.Render;

/// <summary>Golden-image tolerances: a pixel differs when any channel differs by more than <see cref="ChannelTolerance"/>.</summary>
public sealed record ImageComparisonOptions
{
    public static ImageComparisonOptions Default { get; } = new();

    public int ChannelTolerance { get; init; } = 2;

    /// <summary>The largest fraction (0..1) of differing pixels that still passes.</summary>
    public double MaxDifferingFraction { get; init; } = 0.001;
}

/// <summary>The outcome of <see cref="ImageComparison.Compare"/>; <see cref="Report"/> says why in one line.</summary>
public sealed record ImageComparisonResult(
    bool Passed,
    int DifferingPixels,
    int TotalPixels,
    int MaxChannelDelta,
    (int X, int Y)? FirstDifference,
    string Report)
{
    public double DifferingFraction => TotalPixels == 0 ? 0 : (double)DifferingPixels / TotalPixels;

    public override string ToString() => Report;
}

/// <summary>Compares a rendered image with a golden one.</summary>
public static class ImageComparison
{
    public static ImageComparisonResult Compare(RgbaImage expected, RgbaImage actual, ImageComparisonOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(expected);
        ArgumentNullException.ThrowIfNull(actual);
        options ??= ImageComparisonOptions.Default;
        int total = expected.Width * expected.Height;
        if (expected.Width != actual.Width || expected.Height != actual.Height)
            return new(false, total, total, 255, null, $"size differs: expected {expected.Width}×{expected.Height}, got {actual.Width}×{actual.Height}");

        byte[] e = expected.Pixels, a = actual.Pixels;
        int differing = 0, maxDelta = 0;
        (int X, int Y)? first = null;
        for (int p = 0; p < total; p++)
        {
            int o = p * 4, delta = 0;
            for (int k = 0; k < 4; k++) delta = Math.Max(delta, Math.Abs(e[o + k] - a[o + k]));
            maxDelta = Math.Max(maxDelta, delta);
            if (delta <= options.ChannelTolerance) continue;
            differing++;
            first ??= (p % expected.Width, p / expected.Width);
        }
        double fraction = (double)differing / total;
        bool passed = fraction <= options.MaxDifferingFraction;
        string where = first is { } f ? $", first at ({f.X}, {f.Y})" : "";
        string report = $"{(passed ? "match" : "MISMATCH")}: {differing} of {total} pixels ({fraction:P3}) differ by more than {options.ChannelTolerance} " +
            $"(allowed {options.MaxDifferingFraction:P3}); largest channel difference {maxDelta}{where}";
        return new(passed, differing, total, maxDelta, first, report);
    }
}
