using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The retail <c>Environment</c> record (portal dat, ids 0x0D……): the shared shapes of indoor cells. On disk:
/// u32 Id, u32 count, count × (u32 key, <see cref="CellStruct"/>). EnvCells pick a shape by key
/// (EnvCell.EnvironmentId widened with 0x0D000000, EnvCell.CellStructure = the key). Named
/// <c>EnvironmentRecord</c> to avoid clashing with <see cref="System.Environment"/>.
/// </summary>
public sealed class EnvironmentRecord : IDatRecord<EnvironmentRecord>, IDatTransferable<EnvironmentRecord>
{
    /// <summary>The first id of the Environment range.</summary>
    public const uint IdPrefix = 0x0D000000;

    public uint Id { get; set; }

    /// <summary>The cell structures in file order, each carrying its key in <see cref="CellStruct.Id"/>.</summary>
    public List<CellStruct> CellStructs { get; set; } = [];

    /// <summary>The cell structure with the given key, or null.</summary>
    public CellStruct? FindCellStruct(uint key) => CellStructs.FindById(key);

    public static EnvironmentRecord Read(ref DatReader reader) => DatTransfer.Read<EnvironmentRecord>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, u32 count, then each CellStruct keyed by its u32 key.</summary>
    static EnvironmentRecord IDatTransferable<EnvironmentRecord>.Transfer(ref DatTransfer t, EnvironmentRecord? value)
    {
        var env = value ?? new EnvironmentRecord();
        env.Id = t.U32(env.Id, "Environment id");
        int count = t.Count32(env.CellStructs?.Count ?? 0, 4 + CellStruct.MinSize, "Environment cell struct count");
        env.CellStructs = t.List(env.CellStructs, count);
        return env;
    }
}
