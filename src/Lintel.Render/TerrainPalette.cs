using Lintel.Dat.Records;

namespace Lintel.Render;

/// <summary>A flat colour per terrain type (terrain word bits 2–6) and one for roads: cheap, deterministic terrain.</summary>
public sealed class TerrainPalette
{
    private readonly Rgba[] _types;

    public TerrainPalette(IReadOnlyList<Rgba> types, Rgba road)
    {
        if (types.Count != 32) throw new ArgumentException($"a palette has 32 terrain types, got {types.Count}", nameof(types));
        _types = [.. types];
        Road = road;
    }

    /// <summary>Colours after the retail type names (barren rock, grassland, ice, lush grass, …, water, reserved).</summary>
    public static TerrainPalette Default { get; } = new(
    [
        new(112, 104, 96), new(96, 140, 60), new(200, 220, 230), new(70, 130, 45),
        new(90, 110, 70), new(100, 80, 55), new(40, 36, 44), new(140, 115, 80),
        new(130, 110, 75), new(110, 135, 65), new(200, 180, 110), new(160, 155, 140),
        new(150, 135, 105), new(125, 105, 85), new(120, 115, 95), new(235, 235, 240),
        new(40, 95, 120), new(45, 90, 110), new(40, 100, 125), new(45, 105, 125),
        new(25, 60, 100), new(100, 120, 80), new(105, 125, 80), new(85, 120, 70),
        new(150, 95, 70), new(70, 50, 45), new(90, 60, 50), new(175, 200, 205),
        new(80, 115, 60), new(60, 90, 50), new(120, 100, 70), new(95, 85, 75),
    ], new Rgba(150, 130, 100));

    public Rgba Road { get; }

    /// <summary>The colour of a vertex with this terrain word.</summary>
    public Rgba For(ushort terrainWord) => TerrainWord.HasRoad(terrainWord) ? Road : _types[TerrainWord.Type(terrainWord)];

    /// <summary>The Region's own terrain colours (TerrainDesc), the defaults where it has none.</summary>
    public static TerrainPalette FromRegion(Region region)
    {
        ArgumentNullException.ThrowIfNull(region);
        var types = new Rgba[32];
        for (int i = 0; i < types.Length; i++)
        {
            var infos = region.Terrain.TerrainTypes;
            types[i] = i < infos.Count ? new Rgba(infos[i].TerrainColor.R, infos[i].TerrainColor.G, infos[i].TerrainColor.B) : Default._types[i];
        }
        return new TerrainPalette(types, Default.Road);
    }
}
