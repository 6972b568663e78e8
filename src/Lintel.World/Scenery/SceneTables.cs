using Lintel.Dat.Records;

namespace Lintel.World.Scenery;

/// <summary>
/// The Region's scenery tables resolved for lookup: terrain type → its scene types (indices into the Region's
/// SceneDesc) → each scene type's Scene ids. Built once per world; lookups allocate nothing.
/// </summary>
public sealed class SceneTables
{
    private readonly uint[][] _terrainSceneTypes;
    private readonly uint[][] _sceneTypeScenes;

    public SceneTables(Region region)
    {
        ArgumentNullException.ThrowIfNull(region);
        _terrainSceneTypes = [.. region.Terrain.TerrainTypes.Select(t => t.SceneTypes.ToArray())];
        _sceneTypeScenes = region.Scene is { } scene ? [.. scene.SceneTypes.Select(t => t.Scenes.ToArray())] : [];
        float w = region.LandDefs.RoadWidth;
        RoadWidth = float.IsFinite(w) && w > 0 ? w : DefaultRoadWidth;
    }

    /// <summary>Retail's road width (LandDefs::road_width), for a Region whose own is missing or not positive.</summary>
    public const float DefaultRoadWidth = 5;

    /// <summary>How far from a road edge scenery keeps (metres): the Region's LandDefs road width.</summary>
    public float RoadWidth { get; }

    /// <summary>Terrain types the Region describes.</summary>
    public int TerrainTypeCount => _terrainSceneTypes.Length;

    /// <summary>Scene types of the Region's SceneDesc (0 when it has none).</summary>
    public int SceneTypeCount => _sceneTypeScenes.Length;

    /// <summary>
    /// The Scene ids a vertex of terrain type <paramref name="terrainType"/> with scene slot <paramref name="slot"/>
    /// chooses from. Empty when the terrain type is not in the Region or the slot is beyond its scene-type list
    /// (retail's <c>CTerrainDesc</c> bound check: no scenery).
    /// </summary>
    /// <exception cref="WorldDataException">The terrain type names a scene type the Region's SceneDesc does not have.</exception>
    public ReadOnlySpan<uint> Scenes(int terrainType, int slot)
    {
        if ((uint)terrainType >= (uint)_terrainSceneTypes.Length) return [];
        var types = _terrainSceneTypes[terrainType];
        if ((uint)slot >= (uint)types.Length) return [];
        uint sceneType = types[slot];
        if (sceneType >= (uint)_sceneTypeScenes.Length)
            throw new WorldDataException($"Region: terrain type {terrainType} scene slot {slot} names scene type {sceneType}, but the Region's scene table has {_sceneTypeScenes.Length}");
        return _sceneTypeScenes[sceneType];
    }
}
