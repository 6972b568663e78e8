using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The retail <c>Environment</c> record (portal dat, ids 0x0D……): the shared shapes of indoor cells. On disk:
/// u32 Id, u32 count, count × (u32 key, <see cref="CellStruct"/>). EnvCells pick a shape by key
/// (EnvCell.EnvironmentId widened with 0x0D000000, EnvCell.CellStructure = the key). Named
/// <c>EnvironmentRecord</c> to avoid clashing with <see cref="System.Environment"/>.
/// </summary>
public sealed class EnvironmentRecord : IDatRecord<EnvironmentRecord>
{
    /// <summary>The first id of the Environment range.</summary>
    public const uint IdPrefix = 0x0D000000;

    public uint Id { get; set; }

    /// <summary>The cell structures in file order, each carrying its key in <see cref="CellStruct.Id"/>.</summary>
    public List<CellStruct> CellStructs { get; set; } = [];

    /// <summary>The cell structure with the given key, or null.</summary>
    public CellStruct? FindCellStruct(uint key) => CellStructs.FindById(key);

    public static EnvironmentRecord Read(ref DatReader reader)
    {
        var env = new EnvironmentRecord { Id = reader.ReadUInt32("Environment id") };
        int count = reader.ReadCount32(4 + CellStruct.MinSize, "Environment cell struct count");
        var list = new List<CellStruct>(count);
        for (int i = 0; i < count; i++)
        {
            uint key = reader.ReadUInt32("cell struct key");
            var c = CellStruct.Read(ref reader);
            c.Id = key;
            list.Add(c);
        }
        env.CellStructs = list;
        return env;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Id);
        writer.WriteUInt32((uint)CellStructs.Count);
        foreach (var c in CellStructs)
        {
            writer.WriteUInt32(c.Id);
            c.Write(writer);
        }
    }
}
