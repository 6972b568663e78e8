namespace Lintel.Render;

/// <summary>
/// The sky: a vertical gradient by the elevation of the view ray, from a pale horizon to a deeper zenith. Every
/// colour it makes is "sky blue" by <see cref="IsSkyBlue"/>, and neither the clear colour nor any terrain
/// or default surface colour is, so frames can be checked by colour as well as by source.
/// </summary>
public sealed record SkyGradient(Rgba Horizon, Rgba Zenith, Rgba BelowHorizon)
{
    public static SkyGradient Default { get; } = new(new Rgba(170, 205, 245), new Rgba(60, 120, 215), new Rgba(150, 185, 230));

    /// <summary>The colour of a ray with this sine of elevation (−1 straight down … 1 straight up).</summary>
    public Rgba At(float sinElevation)
    {
        if (sinElevation <= 0) return BelowHorizon;
        float t = MathF.Sqrt(MathF.Min(sinElevation, 1f));
        return new Rgba(Lerp(Horizon.R, Zenith.R, t), Lerp(Horizon.G, Zenith.G, t), Lerp(Horizon.B, Zenith.B, t));
    }

    /// <summary>Blue clearly dominant and bright: B ≥ 180 and B ≥ R + 40 and B ≥ G + 10.</summary>
    public static bool IsSkyBlue(Rgba c) => c.B >= 180 && c.B >= c.R + 40 && c.B >= c.G + 10;

    private static byte Lerp(byte a, byte b, float t) => (byte)(a + (b - a) * t + 0.5f);
}
