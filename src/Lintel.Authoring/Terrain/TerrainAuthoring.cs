using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>Builds the Region (0x13000000) and LandBlock records of an authored world.</summary>
public static class TerrainAuthoring
{
    /// <summary>Names of terrain types 0..31 (the retail TerrainTextureType order).</summary>
    public static IReadOnlyList<string> TerrainTypeNames { get; } =
    [
        "BarrenRock", "Grassland", "Ice", "LushGrass", "MarshSparseSwamp", "MudRichDirt", "ObsidianPlain", "PackedDirt",
        "PatchyDirt", "PatchyGrassland", "SandYellow", "SandGrey", "SandRockStrewn", "SedimentaryRock", "SemiBarrenRock", "Snow",
        "WaterRunning", "WaterStandingFresh", "WaterShallowSea", "WaterShallowStillSea", "WaterDeepSea", "ForestFloor", "FauxWaterRunning", "SeaSlime",
        "Argila", "Volcano1", "Volcano2", "BlueIce", "Moss", "DarkMoss", "Olthoi", "DesolateLands",
    ];

    /// <summary>
    /// A Region with the retail landscape constants (255 × 255 blocks of 8 × 8 cells of 24 m) and the given height
    /// table (default <see cref="LandHeightTables.RetailLike"/>), a one-day calendar, the 32 terrain types and no sky or
    /// sound. Its scene table is one empty scene type, which every terrain type lists as slot 0: terrain words with
    /// scene slot 0 (the default) grow nothing, and readers that index a terrain type's scene list (retail
    /// <c>get_land_scenes</c>) find it.
    /// </summary>
    public static Region CreateRegion(string name = "Lintel", float[]? heightTable = null)
    {
        var table = heightTable ?? LandHeightTables.RetailLike();
        if (table.Length != LandDefs.HeightTableLength) throw new ArgumentException($"the height table needs {LandDefs.HeightTableLength} entries");
        for (int i = 1; i < table.Length; i++)
            if (!(table[i] > table[i - 1])) throw new ArgumentException($"the height table must increase strictly (entry {i})");
        var region = new Region
        {
            RegionNumber = 1,
            Version = 1,
            Name = name,
            LandDefs = new LandDefs
            {
                NumBlockLength = 255,
                NumBlockWidth = 255,
                SquareLength = 24,
                LBlockLength = 8,
                VertexPerCell = 1,
                MaxObjHeight = 200,
                SkyHeight = 1000,
                RoadWidth = 5,
                LandHeightTable = [.. table],
            },
            GameTime = new GameTime
            {
                DayLength = 7620,
                DaysPerYear = 360,
                YearSpec = "P.Y.",
                TimesOfDay = [new TimeOfDay { Start = 0, IsNight = 1, Name = "Night" }, new TimeOfDay { Start = 0.25f, IsNight = 0, Name = "Day" }, new TimeOfDay { Start = 0.75f, IsNight = 1, Name = "Night" }],
                DaysOfWeek = ["Day"],
                Seasons = [new Season { StartDate = 0, Name = "Summer" }],
            },
        };
        region.Terrain.TerrainTypes = [.. TerrainTypeNames.Select((n, i) => new TerrainTypeInfo { TerrainName = n, TerrainColor = new ColorArgb(0xFF000000u | (uint)(i * 0x070503)), SceneTypes = [0] })];
        region.PartsMask |= RegionParts.HasSceneInfo;
        region.Scene = new SceneDesc { SceneTypes = [new SceneType { StbIndex = 0, Scenes = [] }] };
        return region;
    }

    /// <summary>
    /// A LandBlock whose vertex heights follow <paramref name="heightAt"/> (world metres; vertex (vx, vy) of block
    /// 0xXXYY sits at world x = 192·XX + 24·vx, y = 192·YY + 24·vy, so neighbouring blocks agree on their shared
    /// edge), each stored as the nearest index of <paramref name="heightTable"/>. Terrain words come from
    /// <paramref name="terrainAt"/> at the same points (default 0: BarrenRock, no road, no scenery; see
    /// <see cref="TerrainWord.Make"/>).
    /// </summary>
    public static LandBlock LandBlock(ushort landblock, IReadOnlyList<float> heightTable, Func<float, float, float> heightAt,
        Func<float, float, ushort>? terrainAt = null, bool hasObjects = false)
    {
        var block = new LandBlock { Id = CellDatIds.LandBlockId((byte)(landblock >> 8), (byte)landblock), HasObjects = hasObjects ? 1u : 0u };
        float x0 = (landblock >> 8) * 192f, y0 = (landblock & 0xFF) * 192f;
        for (int vx = 0; vx < Lintel.Dat.Records.LandBlock.VerticesPerSide; vx++)
            for (int vy = 0; vy < Lintel.Dat.Records.LandBlock.VerticesPerSide; vy++)
            {
                float x = x0 + 24 * vx, y = y0 + 24 * vy;
                block.SetHeight(vx, vy, LandHeightTables.NearestIndex(heightTable, heightAt(x, y)));
                block.SetTerrain(vx, vy, terrainAt?.Invoke(x, y) ?? 0);
            }
        return block;
    }

    /// <summary>A flat landblock: every height index and terrain word 0 (what a dungeon landblock looks like).</summary>
    public static LandBlock FlatLandBlock(ushort landblock, bool hasObjects = true) =>
        new() { Id = CellDatIds.LandBlockId((byte)(landblock >> 8), (byte)landblock), HasObjects = hasObjects ? 1u : 0u };
}
