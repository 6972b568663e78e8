using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// The records of one built structure. Cell-dat records: <see cref="Cells"/> (and, for the landblock, a
/// <see cref="LandBlockInfoBuilder"/> collecting <see cref="Building"/>). Portal-dat records:
/// <see cref="Environment"/> and <see cref="Shell"/>.
/// </summary>
public sealed class BuiltStructure
{
    internal BuiltStructure(string name, ushort landblock, ushort firstCellPart, List<EnvCell> cells, EnvironmentRecord environment,
        GfxObj? shell, BuildInfo? building, Dictionary<string, uint> cellIds)
    {
        Name = name;
        Landblock = landblock;
        FirstCellPart = firstCellPart;
        Cells = cells;
        Environment = environment;
        Shell = shell;
        Building = building;
        CellIds = cellIds;
    }

    public string Name { get; }

    /// <summary>The landblock 0xXXYY.</summary>
    public ushort Landblock { get; }

    public ushort FirstCellPart { get; }

    /// <summary>The EnvCells in cell-id order (room order).</summary>
    public IReadOnlyList<EnvCell> Cells { get; }

    /// <summary>The Environment holding every CellStruct the cells use.</summary>
    public EnvironmentRecord Environment { get; }

    /// <summary>The shell GfxObj, for a building.</summary>
    public GfxObj? Shell { get; }

    /// <summary>The shell's entry for LandBlockInfo.Buildings, for a building.</summary>
    public BuildInfo? Building { get; }

    /// <summary>Room name → full cell id.</summary>
    public IReadOnlyDictionary<string, uint> CellIds { get; }

    /// <summary>"structure.room" → full cell id, for manifests.</summary>
    public IReadOnlyDictionary<string, uint> QualifiedCellIds => CellIds.ToDictionary(kv => $"{Name}.{kv.Key}", kv => kv.Value);

    /// <summary>Full cell id of a room.</summary>
    public uint CellId(string room) => CellIds.TryGetValue(room, out var id) ? id : throw new KeyNotFoundException($"no room '{room}' in '{Name}'");

    /// <summary>The EnvCell of a room.</summary>
    public EnvCell Cell(string room) => Cells[(int)(CellDatIds.CellPart(CellId(room)) - FirstCellPart)];

    /// <summary>The CellStruct an EnvCell of this structure uses.</summary>
    public CellStruct CellStructOf(EnvCell cell) =>
        Environment.FindCellStruct(cell.CellStructure) ?? throw new KeyNotFoundException($"cell struct {cell.CellStructure}");

    /// <summary>Records for client_cell_1.dat (the EnvCells; the LandBlockInfo and LandBlock are per landblock).</summary>
    public IEnumerable<IDatRecord> CellDatRecords => Cells;

    /// <summary>Records for client_portal.dat.</summary>
    public IEnumerable<IDatRecord> PortalDatRecords => Shell is null ? [Environment] : [Environment, Shell];
}
