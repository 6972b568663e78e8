using Lintel.Authoring.Sample;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>
/// Where commands find the sample world when no --world is given: a versioned folder in the user's cache
/// ($LINTEL_CACHE, else $XDG_CACHE_HOME/lintel, else ~/.cache/lintel), built on first use. Building goes to
/// a temporary folder that is renamed into place, so an interrupted build never leaves a half world.
/// </summary>
internal static class SampleWorldCache
{
    public static string Root =>
        Environment.GetEnvironmentVariable("LINTEL_CACHE") is { Length: > 0 } c ? c
        : Environment.GetEnvironmentVariable("XDG_CACHE_HOME") is { Length: > 0 } x ? Path.Combine(x, "lintel")
        : Path.Combine(Environment.GetFolderPath(Environment.SpecialFolder.UserProfile), ".cache", "lintel");

    public static string DefaultDirectory => Path.Combine(Root, $"sample-world-v{SampleWorld.Version}");

    /// <summary>The sample world's folder, building it first if it is not there yet.</summary>
    public static string GetOrBuild(CliConsole console)
    {
        var dir = DefaultDirectory;
        if (File.Exists(Path.Combine(dir, WorldManifest.FileName))) return dir;
        console.Error.WriteLine($"building the sample world into {dir} (first use)…");
        BuildInto(dir, null, null, Lintel.Dat.Container.DatWriteLock.DefaultWait);
        return dir;
    }

    /// <summary>
    /// Builds into <paramref name="dir"/> via a temporary sibling folder and a rename. Over an existing world, the dats'
    /// write locks are held while their files are replaced (waiting up to <paramref name="lockWait"/> for another
    /// writer), and each replaced file keeps its mode, owner and group.
    /// </summary>
    public static WorldManifest BuildInto(string dir, int? grid, int? corridor, TimeSpan lockWait)
    {
        var full = Path.GetFullPath(dir);
        var parent = Path.GetDirectoryName(full)!;
        Directory.CreateDirectory(parent);
        var temp = Path.Combine(parent, $".{Path.GetFileName(full)}.{Guid.NewGuid():N}.tmp");
        try
        {
            var manifest = SampleWorld.Build(temp, new SampleWorldOptions { GridSize = grid, CorridorLength = corridor ?? 500 });
            if (Directory.Exists(full))
            {
                // Replace the files one by one (each a rename), keeping anything else the user put there; each dat under
                // its write lock, so no other writer's change to it is lost. The temporary world's lock files stay behind.
                var files = Directory.GetFiles(temp).Where(f => !f.EndsWith(Lintel.Dat.Container.DatWriteLock.LockSuffix, StringComparison.Ordinal)
                    && !f.EndsWith(Lintel.Dat.Container.DatWriteLock.LockSuffix + ".pid", StringComparison.Ordinal)).ToList();
                var dats = files.Where(f => f.EndsWith(".dat", StringComparison.OrdinalIgnoreCase)).ToList();
                var locks = new List<Lintel.Dat.Container.DatWriteLock>();
                try
                {
                    foreach (var f in dats) locks.Add(Lintel.Dat.Container.DatWriteLock.Acquire(Path.Combine(full, Path.GetFileName(f)), lockWait));
                    for (int i = 0; i < dats.Count; i++) locks[i].Replace(dats[i]);
                    foreach (var f in files.Except(dats)) File.Move(f, Path.Combine(full, Path.GetFileName(f)), overwrite: true);
                }
                finally
                {
                    foreach (var l in locks) l.Dispose();
                }
                Directory.Delete(temp, recursive: true);
            }
            else
            {
                foreach (var f in Directory.GetFiles(temp, "*" + Lintel.Dat.Container.DatWriteLock.LockSuffix + "*")) File.Delete(f); // nobody holds them
                try
                {
                    Directory.Move(temp, full);
                }
                catch (IOException) when (File.Exists(Path.Combine(full, WorldManifest.FileName)))
                {
                    Directory.Delete(temp, recursive: true); // another process built it first
                }
            }
            return manifest;
        }
        catch
        {
            if (Directory.Exists(temp)) Directory.Delete(temp, recursive: true);
            throw;
        }
    }
}
