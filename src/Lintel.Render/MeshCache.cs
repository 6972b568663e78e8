using System.Runtime.CompilerServices;
using Lintel.Dat.Records;
using Lintel.World.Terrain;

namespace Lintel.Render;

/// <summary>
/// Meshes built once per CellStruct, GfxObj and landblock terrain, keyed weakly by the source object so that
/// unloaded landblocks release theirs. Thread-safe.
/// </summary>
public sealed class MeshCache
{
    private readonly ConditionalWeakTable<CellStruct, Mesh> _cells = [];
    private readonly ConditionalWeakTable<GfxObj, Mesh> _models = [];
    private readonly ConditionalWeakTable<LandblockTerrain, TerrainMesh> _terrain = [];

    public Mesh For(CellStruct cellStruct) => _cells.GetValue(cellStruct, MeshBuilder.FromCellStruct);

    public Mesh For(GfxObj gfxObj) => _models.GetValue(gfxObj, MeshBuilder.FromGfxObj);

    public Mesh For(LandblockTerrain terrain, TerrainPalette palette)
    {
        if (_terrain.TryGetValue(terrain, out var cached) && ReferenceEquals(cached.Palette, palette)) return cached.Mesh;
        var built = new TerrainMesh(palette, MeshBuilder.FromTerrain(terrain, palette));
        _terrain.AddOrUpdate(terrain, built);
        return built.Mesh;
    }

    private sealed record TerrainMesh(TerrainPalette Palette, Mesh Mesh);
}
