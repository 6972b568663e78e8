namespace Lintel.Dat.Records;

/// <summary>
/// Bit fields of a <see cref="LandBlock"/> terrain word (spec §2.1): bits 0–1 road, 2–6 terrain type,
/// 7–10 unused/unknown (kept), 11–15 scenery index.
/// </summary>
public static class TerrainWord
{
    public const ushort RoadMask = 0x0003;
    public const ushort TypeMask = 0x007C;
    public const ushort UnusedMask = 0x0780;
    public const ushort SceneryMask = 0xF800;

    public const int TypeShift = 2;
    public const int UnusedShift = 7;
    public const int SceneryShift = 11;

    /// <summary>Road bits (0..3); non-zero means a road at this vertex.</summary>
    public static int Road(ushort word) => word & RoadMask;

    /// <summary>Terrain type (0..31), an index into the Region's terrain types.</summary>
    public static int Type(ushort word) => (word & TypeMask) >> TypeShift;

    /// <summary>The unused bits 7–10 as a 0..15 value.</summary>
    public static int Unused(ushort word) => (word & UnusedMask) >> UnusedShift;

    /// <summary>Scenery index (0..31) into the terrain type's scene types.</summary>
    public static int Scenery(ushort word) => (word & SceneryMask) >> SceneryShift;

    /// <summary>True when the road bits are non-zero.</summary>
    public static bool HasRoad(ushort word) => (word & RoadMask) != 0;

    /// <summary>Packs the fields; each is range-checked.</summary>
    public static ushort Make(int road, int type, int scenery, int unused = 0)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(road);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(road, 3);
        ArgumentOutOfRangeException.ThrowIfNegative(type);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(type, 31);
        ArgumentOutOfRangeException.ThrowIfNegative(scenery);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(scenery, 31);
        ArgumentOutOfRangeException.ThrowIfNegative(unused);
        ArgumentOutOfRangeException.ThrowIfGreaterThan(unused, 15);
        return (ushort)(road | (type << TypeShift) | (unused << UnusedShift) | (scenery << SceneryShift));
    }

    /// <summary>Replaces the road bits, keeping the rest.</summary>
    public static ushort WithRoad(ushort word, int road) => Make(road, Type(word), Scenery(word), Unused(word));

    /// <summary>Replaces the terrain type, keeping the rest.</summary>
    public static ushort WithType(ushort word, int type) => Make(Road(word), type, Scenery(word), Unused(word));

    /// <summary>Replaces the scenery index, keeping the rest.</summary>
    public static ushort WithScenery(ushort word, int scenery) => Make(Road(word), Type(word), scenery, Unused(word));
}
