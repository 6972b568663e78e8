using Lintel.World.Terrain;

namespace Lintel.World.Cells;

/// <summary>
/// One loaded landblock: its terrain, its 64 land cells, its EnvCells (looked up by id, never by position —
/// a dungeon's rooms may lie a kilometre outside the block's square), its buildings, static objects and scenery.
/// Immutable once built, so it can be shared between threads.
/// </summary>
public sealed class Landblock
{
    private readonly LandCell[] _landCells;
    private readonly Dictionary<CellId, EnvCell> _envCells;

    public Landblock(ushort id, LandblockTerrain terrain, LandCell[] landCells, IEnumerable<EnvCell> envCells, IReadOnlyList<Building> buildings, IReadOnlyList<StaticObject> statics,
        IReadOnlyList<StaticObject>? scenery = null)
    {
        if (landCells.Length != LandDefs.CellsPerBlock * LandDefs.CellsPerBlock)
            throw new ArgumentException($"a landblock has 64 land cells, got {landCells.Length}", nameof(landCells));
        Id = id;
        Terrain = terrain;
        _landCells = landCells;
        _envCells = envCells.ToDictionary(c => c.Id);
        Buildings = buildings;
        Statics = statics;
        Scenery = scenery ?? [];
        EstimatedBytes = 16_384 + _envCells.Count * 1_024L + buildings.Count * 512L + Scenery.Count * 64L;
    }

    /// <summary>The landblock part 0xXXYY.</summary>
    public ushort Id { get; }

    public CellId LandBlockId => CellId.FromParts((byte)(Id >> 8), (byte)Id, CellId.LandBlockPart);

    public LandblockTerrain Terrain { get; }

    public IReadOnlyCollection<EnvCell> EnvCells => _envCells.Values;

    public IReadOnlyList<Building> Buildings { get; }

    /// <summary>The static objects its LandBlockInfo places outdoors (frames landblock-local).</summary>
    public IReadOnlyList<StaticObject> Statics { get; }

    /// <summary>The landscape scenery generated from its terrain words (retail <c>get_land_scenes</c>): trees, rocks, bushes.</summary>
    public IReadOnlyList<StaticObject> Scenery { get; }

    /// <summary>Rough memory held by this landblock's own objects (shared geometry excluded), for the graph's budget.</summary>
    public long EstimatedBytes { get; }

    /// <summary>Land cell (cx, cy), each 0..7.</summary>
    public LandCell GetLandCell(int cx, int cy) => _landCells[cx * LandDefs.CellsPerBlock + cy];

    /// <summary>The land cell with this id (cell part 1..64), or null.</summary>
    public LandCell? GetLandCell(CellId id) =>
        id.Landblock == Id && id.IsLandCell ? _landCells[id.CellPart - 1] : null;

    public EnvCell? GetEnvCell(CellId id) => _envCells.TryGetValue(id, out var c) ? c : null;

    /// <summary>Retail <c>GetVisible</c> within this landblock: a land cell or an EnvCell by id.</summary>
    public ObjCell? GetCell(CellId id) => id.IsLandCell ? GetLandCell(id) : id.IsEnvCell ? GetEnvCell(id) : null;
}
