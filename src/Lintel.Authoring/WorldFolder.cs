using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Authoring;

/// <summary>
/// Writes a world folder: client_cell_1.dat (256-byte blocks), client_portal.dat (1024-byte blocks) and manifest.json.
/// The manifest marks a complete world, so it is removed first and written last; each dat is written beside its old
/// copy, flushed and renamed into place (<see cref="DatEditor"/>), so an interrupted write never leaves a half file.
/// </summary>
public static class WorldFolder
{
    /// <summary>The Unix time stamped on every dat entry (for reproducible files): 2020-09-13.</summary>
    public const uint FixedDate = 1_600_000_000;

    /// <summary>Writes the world; each dat under its write lock, waiting up to <paramref name="lockWait"/> (default <see cref="DatWriteLock.DefaultWait"/>) for another writer.</summary>
    public static void Write(string directory, IEnumerable<IDatRecord> cellRecords, IEnumerable<IDatRecord> portalRecords, WorldManifest manifest, TimeSpan? lockWait = null)
    {
        var wait = lockWait ?? DatWriteLock.DefaultWait;
        Directory.CreateDirectory(directory);
        var manifestPath = Path.Combine(directory, WorldManifest.FileName);
        if (File.Exists(manifestPath)) File.Delete(manifestPath);
        WriteDat(Path.Combine(directory, DatWorldSource.CellDatName), DatKind.Cell, 256, cellRecords, wait);
        WriteDat(Path.Combine(directory, DatWorldSource.PortalDatName), DatKind.Portal, 1024, portalRecords, wait);
        manifest.Save(manifestPath);
    }

    private static void WriteDat(string path, DatKind kind, int blockSize, IEnumerable<IDatRecord> records, TimeSpan lockWait)
    {
        using var editor = DatEditor.Create(path, kind, blockSize, overwrite: true, lockWait);
        editor.FixedDate = FixedDate;
        var ids = new HashSet<uint>();
        editor.Put(DatIteration.Complete(1));
        foreach (var record in records)
        {
            if (!ids.Add(record.Id)) throw new InvalidOperationException($"{Path.GetFileName(path)}: record 0x{record.Id:X8} is authored twice");
            editor.Put(record);
        }
        editor.Commit();
    }
}
