using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The sample Region's sky, shaped as retail's SkyDesc: one day group ("Clear") with four time-of-day keyframes —
/// midnight, dawn, noon, dusk, each with its light, ambient and fog colours (the fog colour is the sky's colour then)
/// — and two sky objects: a sun from dawn to dusk and a moon from dusk to dawn (its window wraps past midnight), each
/// a luminous disc 900 m up carried along its arc. The day follows the Region's GameTime (night before 0.25 and
/// after 0.75).
/// </summary>
internal static class SampleSky
{
    public const uint SunGfx = 0x01000E01, MoonGfx = 0x01000E02;
    public const uint SunSurface = 0x08000180, MoonSurface = 0x08000181;

    /// <summary>The sky colours (fog colours) at the keyframes: none is black, so a sky pixel never reads as a surface drawn without its colour.</summary>
    public static readonly ColorArgb Midnight = new(0xFF141C3C), Dawn = new(0xFFE0A27A), Noon = new(0xFF5884CE), Dusk = new(0xFFC8785A);

    /// <summary>The SkyDesc (set it on the Region with <see cref="RegionParts.HasSkyInfo"/>).</summary>
    public static SkyDesc Sky() => new()
    {
        TickSize = 1,
        LightTickSize = 1,
        DayGroups =
        [
            new DayGroup
            {
                ChanceOfOccur = 1,
                DayName = "Clear",
                SkyObjects =
                [
                    new SkyObject { BeginTime = 0.25f, EndTime = 0.75f, BeginAngle = -80, EndAngle = 80, DefaultGfxObjId = SunGfx },
                    new SkyObject { BeginTime = 0.75f, EndTime = 0.25f, BeginAngle = -70, EndAngle = 70, DefaultGfxObjId = MoonGfx },
                ],
                SkyTimes =
                [
                    Time(0, Midnight, dirBright: 0.25f, dirColor: 0xFF8090C0, ambBright: 0.3f, ambColor: 0xFF303850, heading: 0, pitch: 60, minFog: 40, maxFog: 220),
                    Time(0.25f, Dawn, dirBright: 0.8f, dirColor: 0xFFFFC8A0, ambBright: 0.45f, ambColor: 0xFF806858, heading: 90, pitch: 10, minFog: 80, maxFog: 350),
                    Time(0.5f, Noon, dirBright: 1, dirColor: 0xFFFFFFF0, ambBright: 0.55f, ambColor: 0xFF909098, heading: 180, pitch: 70, minFog: 120, maxFog: 450),
                    Time(0.75f, Dusk, dirBright: 0.7f, dirColor: 0xFFFFB080, ambBright: 0.4f, ambColor: 0xFF705048, heading: 270, pitch: 10, minFog: 80, maxFog: 350),
                ],
            },
        ],
    };

    private static SkyTimeOfDay Time(float begin, ColorArgb fog, float dirBright, uint dirColor, float ambBright, uint ambColor, float heading, float pitch, float minFog, float maxFog) => new()
    {
        Begin = begin,
        DirBright = dirBright,
        DirHeading = heading,
        DirPitch = pitch,
        DirColor = new ColorArgb(dirColor),
        AmbBright = ambBright,
        AmbColor = new ColorArgb(ambColor),
        MinWorldFog = minFog,
        MaxWorldFog = maxFog,
        WorldFogColor = fog,
    };

    /// <summary>The sun's and the moon's GfxObjs (drawing-only discs) and their luminous solid-colour Surfaces.</summary>
    public static IEnumerable<IDatRecord> Records()
    {
        yield return new Surface { Id = SunSurface, Type = SurfaceType.Base1Solid | SurfaceType.Luminous, Color = new ColorArgb(0xFFFFF2B0), Diffuse = 1 };
        yield return new Surface { Id = MoonSurface, Type = SurfaceType.Base1Solid | SurfaceType.Luminous, Color = new ColorArgb(0xFFDCE0EA), Diffuse = 1 };
        yield return Props.Prism(SunGfx, 16, 45, 900, 905, SunSurface, collides: false);
        yield return Props.Prism(MoonGfx, 16, 28, 900, 904, MoonSurface, collides: false);
    }
}
