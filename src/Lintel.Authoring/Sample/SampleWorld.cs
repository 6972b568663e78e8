using Lintel.Dat.Records;
using Lintel.World;

namespace Lintel.Authoring.Sample;

/// <summary>Options of the sample world.</summary>
public sealed record SampleWorldOptions
{
    /// <summary>Also write an N×N grid dungeon (N = 32 gives 1,024 cells); null = none.</summary>
    public int? GridSize { get; init; }

    /// <summary>Cells in the benchmark corridor dungeon.</summary>
    public int CorridorLength { get; init; } = 500;
}

/// <summary>
/// The deterministic sample world Lintel proves itself on: real client_cell_1.dat (256-byte blocks) and
/// client_portal.dat (1024-byte blocks) plus manifest.json.
/// <list type="bullet">
/// <item>0xA9B4, the town: the cottage on the bank north of the street (vestibule, main room, stairs down to a
/// cellar) and the two-storey inn south of it (13 cells, 6 exits).</item>
/// <item>0xAAB4, the estate: the mansion with a basement under the terrain.</item>
/// <item>0xA9B5 and 0xAAB5: open rolling terrain; all four blocks share one height function, so seams match.</item>
/// <item>0x01F0, the dungeon: 42 cells on two levels, a ramp, stacked rooms with a pit, a far wing ~1 km east.</item>
/// <item>0x10F0, the benchmark corridor (<see cref="SampleWorldOptions.CorridorLength"/> cells), and with
/// <see cref="SampleWorldOptions.GridSize"/> the N×N grid in 0x20F0.</item>
/// </list>
/// </summary>
public static class SampleWorld
{
    /// <summary>Bump when the world's content changes, so cached copies are rebuilt.</summary>
    public const int Version = 6;

    /// <summary>The Unix time stamped on every dat entry (for reproducible files): 2020-09-13.</summary>
    public const uint FixedDate = WorldFolder.FixedDate;

    /// <summary>Writes the world into <paramref name="directory"/> (created if needed) and returns its manifest.</summary>
    public static WorldManifest Build(string directory, SampleWorldOptions? options = null) =>
        BuildContent(directory, options ?? new SampleWorldOptions()).Manifest;

    /// <summary>
    /// The sample world's shared portal-dat records, for an authored world of one's own: the retail-shaped human (Setup
    /// 0x02000001 and its 15 part GfxObjs) and every Surface with its SurfaceTexture, RenderSurface and Palette — the
    /// default room surfaces (<see cref="RoomSurfaces.Default"/>) and shell surfaces (<see cref="ShellSurfaces.Default"/>)
    /// among them. With them, a world whose structures use the defaults is complete for `world check`.
    /// </summary>
    public static IEnumerable<IDatRecord> SharedPortalRecords()
    {
        yield return SampleBody.Setup();
        foreach (var part in SampleBody.Parts()) yield return part;
        foreach (var r in SampleAssets.MaterialRecords()) yield return r;
    }

    /// <summary>Writes the world and returns everything it holds (for tests).</summary>
    internal static SampleWorldContent BuildContent(string directory, SampleWorldOptions options)
    {
        var content = Author(options);
        WorldFolder.Write(directory, content.CellRecords(), content.PortalRecords, content.Manifest);
        return content;
    }

    /// <summary>Authors every record of the world (nothing is written).</summary>
    internal static SampleWorldContent Author(SampleWorldOptions options)
    {
        if (options.CorridorLength is < 2 or > CellDatIds.LastEnvCellPart - CellDatIds.FirstEnvCellPart + 1)
            throw new ArgumentOutOfRangeException(nameof(options), $"CorridorLength {options.CorridorLength}: use 2..{CellDatIds.LastEnvCellPart - CellDatIds.FirstEnvCellPart + 1}");
        if (options.GridSize is < 1 or > 255)
            throw new ArgumentOutOfRangeException(nameof(options), $"GridSize {options.GridSize}: use 1..255");

        var terrain = new SampleTerrain();
        var manifest = new SampleManifest();
        var town = SampleTown.Build(terrain, manifest);
        var estate = SampleEstate.Build(terrain, manifest);
        SampleOutdoors.AddPlaces(terrain, manifest);
        SampleOutdoors.AddSceneryPlaces(terrain, manifest, town);
        var dungeon = SampleDungeon.Build(manifest);
        var corridor = BenchmarkDungeons.Corridor(options.CorridorLength, manifest);
        var grid = options.GridSize is int n ? BenchmarkDungeons.Grid(n, manifest) : null;
        SampleOutdoors.AddScenarios(manifest);

        var blocks = new List<SampleLandblock>
        {
            new(SampleIds.Town, terrain.Blocks[SampleIds.Town], town, SampleOutdoors.TownObjects(terrain)),
            new(SampleIds.NorthWest, terrain.Blocks[SampleIds.NorthWest], []),
            new(SampleIds.Estate, terrain.Blocks[SampleIds.Estate], [estate]),
            new(SampleIds.NorthEast, terrain.Blocks[SampleIds.NorthEast], []),
            new(SampleIds.Dungeon, TerrainAuthoring.FlatLandBlock(SampleIds.Dungeon), [dungeon]),
            new(SampleIds.Corridor, TerrainAuthoring.FlatLandBlock(SampleIds.Corridor), [corridor]),
        };
        if (grid != null) blocks.Add(new(SampleIds.Grid, TerrainAuthoring.FlatLandBlock(SampleIds.Grid), [grid]));

        var portal = new List<IDatRecord> { terrain.CreateRegion(), SampleBody.Setup() };
        portal.AddRange(SampleBody.Parts());
        portal.AddRange(SampleAssets.MaterialRecords());
        portal.AddRange(SampleLandscape.Records());
        portal.AddRange(SampleAssets.Props());
        portal.AddRange(SampleScenery.Records());
        portal.AddRange(SampleSky.Records());
        foreach (var s in blocks.SelectMany(b => b.Structures)) portal.AddRange(s.PortalDatRecords);
        return new SampleWorldContent(terrain, blocks, portal, manifest.Manifest);
    }
}

/// <summary>One landblock of the sample world: its LandBlock record and the structures whose cells it holds.</summary>
internal sealed record SampleLandblock(ushort Id, LandBlock Block, IReadOnlyList<BuiltStructure> Structures, IReadOnlyList<Stab>? Objects = null)
{
    /// <summary>The LandBlockInfo (0xXXYYFFFE), for blocks with structures or outdoor objects.</summary>
    public LandBlockInfo? Info
    {
        get
        {
            if (Structures.Count == 0 && Objects is not { Count: > 0 }) return null;
            var info = new LandBlockInfoBuilder(Id);
            foreach (var s in Structures) info.Add(s);
            foreach (var o in Objects ?? []) info.AddObject(o.Id, o.Frame);
            return info.Build();
        }
    }
}

/// <summary>Everything the sample world's dats and manifest hold.</summary>
internal sealed record SampleWorldContent(SampleTerrain Terrain, IReadOnlyList<SampleLandblock> Landblocks, IReadOnlyList<IDatRecord> PortalRecords, WorldManifest Manifest)
{
    public IEnumerable<BuiltStructure> Structures => Landblocks.SelectMany(b => b.Structures);

    /// <summary>Records for client_cell_1.dat: per landblock its LandBlock, LandBlockInfo and EnvCells.</summary>
    public IEnumerable<IDatRecord> CellRecords()
    {
        foreach (var b in Landblocks)
        {
            yield return b.Block;
            if (b.Info is { } info) yield return info;
            foreach (var s in b.Structures)
                foreach (var r in s.CellDatRecords) yield return r;
        }
    }
}
