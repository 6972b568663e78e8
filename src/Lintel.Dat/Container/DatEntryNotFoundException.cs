namespace Lintel.Dat.Container;

/// <summary>An id was asked for that the dat does not hold.</summary>
public sealed class DatEntryNotFoundException : KeyNotFoundException
{
    public DatEntryNotFoundException(string file, uint id)
        : base($"{file}: no entry with id 0x{id:X8}")
    {
        File = file;
        Id = id;
    }

    /// <summary>As above, saying why the entry may be missing (a damaged directory).</summary>
    public DatEntryNotFoundException(string file, uint id, string note)
        : base($"{file}: no entry with id 0x{id:X8} ({note})")
    {
        File = file;
        Id = id;
    }

    public string File { get; }
    public uint Id { get; }
}
