namespace Lintel.World.Terrain;

/// <summary>Retail <c>LandDefs::WaterType</c> of a land cell or landblock.</summary>
public enum WaterType : byte
{
    NotWater = 0,
    PartiallyWater = 1,
    EntirelyWater = 2,
}

/// <summary>
/// The water of one land cell, from the terrain types of its four corners (retail
/// <c>CLandBlockStruct::calc_water_type</c> / <c>calc_water_depth</c>): types 16–20 (the five water textures) are
/// water. A body standing in water sinks: 0.9 m in a flooded cell; in a partly flooded one 0.45 m in the
/// quadrant of a water corner, else 0.1 m.
/// </summary>
public readonly record struct LandCellWater(WaterType Type, byte WaterCorners, bool BlockFlooded)
{
    /// <summary>Dry land.</summary>
    public static LandCellWater None => default;

    /// <summary>True for terrain types 16–20 (WaterRunning … WaterDeepSea).</summary>
    public static bool IsWaterTerrain(ushort terrainWord) => (terrainWord >> 2 & 0x1F) is >= 16 and <= 20;

    /// <summary>
    /// Corner bits: 1 = (vx, vy), 2 = (vx, vy + 1), 4 = (vx + 1, vy), 8 = (vx + 1, vy + 1) of the cell's SW vertex.
    /// </summary>
    public static LandCellWater FromCorners(byte corners, bool blockFlooded) =>
        new(corners == 0 ? WaterType.NotWater : corners == 0xF ? WaterType.EntirelyWater : WaterType.PartiallyWater, corners, blockFlooded);

    /// <summary>Retail <c>get_water_depth</c> at a landblock-local point of this cell.</summary>
    public float DepthAt(float x, float y)
    {
        switch (Type)
        {
            case WaterType.NotWater: return 0;
            case WaterType.EntirelyWater: return 0.9f;
        }
        int corner = (x % LandDefs.CellLength >= 12 ? 4 : 0) | (y % LandDefs.CellLength >= 12 ? 2 : 0); // the nearest corner's quadrant
        int bit = corner switch { 0 => 1, 2 => 2, 4 => 4, _ => 8 };
        return (WaterCorners & bit) != 0 ? 0.45f : 0.1f;
    }
}
