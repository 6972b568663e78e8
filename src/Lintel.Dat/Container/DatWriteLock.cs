using System.Diagnostics;
using System.Globalization;

namespace Lintel.Dat.Container;

/// <summary>
/// One writer at a time for a dat, across processes and within one: an exclusive OS lock on the sidecar file
/// <c>&lt;dat&gt;.lock</c>, held for a writer's whole read-modify-rename. Every writer of a dat (<see cref="DatEditor"/>,
/// and through it every Lintel command that writes one) takes it first. A second writer waits up to a bound and then
/// fails with a <see cref="DatLockedException"/> naming the holder's process id.
/// <para>
/// Readers never take it and are never blocked: a writer builds a complete new file beside the dat and renames it
/// over the old one (<see cref="Replace"/>), so a reader sees the old file or the new one, whole.
/// </para>
/// <para>
/// Why a sidecar opened with <see cref="FileShare.None"/>: on Linux and macOS .NET turns it into <c>flock(LOCK_EX)</c>,
/// which belongs to the open file (so two writers in one process exclude each other too) and which the kernel releases
/// when the holder dies, even by <c>kill -9</c>; on Windows it is a sharing-mode lock with the same effect.
/// <see cref="FileStream.Lock"/> (POSIX record locks on Linux) would not do: those belong to the process, so two
/// writers in one process would both hold it, and .NET does not offer them on macOS. Locking the dat itself would
/// block its readers, and its inode changes with every rename. The lock file is never deleted (a writer that deleted
/// it could leave a waiter holding a lock on a file no newer writer opens); it holds no data and may be removed when no
/// writer runs. The holder writes its process id to <c>&lt;dat&gt;.lock.pid</c> (the locked file cannot be read by
/// others while it is held), removed again on release. .NET skips the lock when
/// <c>DOTNET_SYSTEM_IO_DISABLEFILELOCKING</c> is set: then nothing keeps two writers apart.
/// </para>
/// </summary>
public sealed class DatWriteLock : IDisposable
{
    /// <summary>How long a writer waits for another to finish unless told otherwise.</summary>
    public static readonly TimeSpan DefaultWait = TimeSpan.FromSeconds(5);

    /// <summary>The sidecar suffix: <c>client_cell_1.dat.lock</c>.</summary>
    public const string LockSuffix = ".lock";

    private FileStream? _stream;
    private readonly string _pidPath;

    private DatWriteLock(string target, string lockPath, FileStream stream)
    {
        TargetPath = target;
        LockPath = lockPath;
        _stream = stream;
        _pidPath = lockPath + ".pid";
        try
        {
            File.WriteAllText(_pidPath, Environment.ProcessId.ToString(CultureInfo.InvariantCulture) + "\n");
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            // Naming the holder is a courtesy: a waiter then says "another writer" without its pid.
        }
    }

    /// <summary>The file written: the dat's path with every symbolic link followed (its link stays a link).</summary>
    public string TargetPath { get; }

    /// <summary>The sidecar file whose lock this is.</summary>
    public string LockPath { get; }

    /// <summary>
    /// Takes the write lock of <paramref name="datPath"/>, waiting up to <paramref name="wait"/> (default
    /// <see cref="DefaultWait"/>; zero tries once) for another writer to finish. Refuses a read-only target before
    /// anything is written (<see cref="UnauthorizedAccessException"/>). Throws <see cref="DatLockedException"/> when
    /// another writer still holds it after the wait.
    /// </summary>
    public static DatWriteLock Acquire(string datPath, TimeSpan? wait = null)
    {
        var limit = wait ?? DefaultWait;
        if (limit < TimeSpan.Zero) throw new ArgumentOutOfRangeException(nameof(wait), limit, "a wait of zero or more");
        var target = ResolveTarget(datPath);
        FileReplacement.RefuseReadOnly(target);
        var lockPath = target + LockSuffix;
        Directory.CreateDirectory(Path.GetDirectoryName(lockPath)!);
        var clock = Stopwatch.StartNew();
        int pause = 5;
        while (true)
        {
            try
            {
                var stream = new FileStream(lockPath, FileMode.OpenOrCreate, FileAccess.ReadWrite, FileShare.None, 1, FileOptions.None);
                try
                {
                    // The target may have turned read-only while this writer waited.
                    FileReplacement.RefuseReadOnly(target);
                    return new DatWriteLock(target, lockPath, stream);
                }
                catch
                {
                    stream.Dispose();
                    throw;
                }
            }
            catch (IOException ex) when (IsHeldElsewhere(ex))
            {
                if (clock.Elapsed >= limit) throw new DatLockedException(target, lockPath, ReadHolder(lockPath + ".pid"), clock.Elapsed);
                var left = limit - clock.Elapsed;
                Thread.Sleep(TimeSpan.FromMilliseconds(Math.Max(1, Math.Min(Math.Min(pause, 100), left.TotalMilliseconds))));
                pause = Math.Min(pause * 2, 100);
            }
        }
    }

    /// <summary>
    /// A fresh temporary path beside the target (same folder, so the rename is atomic): <c>.NAME.GUID.tmp</c>.
    /// </summary>
    public string NewTemporaryPath()
    {
        ObjectDisposedException.ThrowIf(_stream == null, this);
        return Path.Combine(Path.GetDirectoryName(TargetPath)!, $".{Path.GetFileName(TargetPath)}.{Guid.NewGuid():N}.tmp");
    }

    /// <summary>
    /// Renames <paramref name="completeFile"/> (written beside the target and flushed) over the target, which keeps its
    /// path, its permission bits, its owner and its group (the owner and group on Linux); a symbolic link to it stays a
    /// link. Another hard link to the old file keeps the old content: a rename gives the path a new file.
    /// </summary>
    public void Replace(string completeFile)
    {
        ObjectDisposedException.ThrowIf(_stream == null, this);
        FileReplacement.Replace(completeFile, TargetPath);
    }

    /// <summary>The dat path with symbolic links followed to the final file (which need not exist yet).</summary>
    public static string ResolveTarget(string datPath)
    {
        var full = Path.GetFullPath(datPath);
        try
        {
            if (new FileInfo(full).ResolveLinkTarget(returnFinalTarget: true) is { } final) return Path.GetFullPath(final.FullName);
        }
        catch (IOException)
        {
            // A link loop or an unreadable link: write the path itself, and let the rename report what is wrong.
        }
        return full;
    }

    /// <summary>Another holder's lock: EWOULDBLOCK from flock on Unix, a sharing or lock violation on Windows.</summary>
    private static bool IsHeldElsewhere(IOException ex) =>
        OperatingSystem.IsWindows() ? (ex.HResult & 0xFFFF) is 32 or 33 : ex.HResult is 11 or 35;

    private static int? ReadHolder(string pidPath)
    {
        try
        {
            return int.TryParse(File.ReadAllText(pidPath).Trim(), NumberStyles.None, CultureInfo.InvariantCulture, out int pid) ? pid : null;
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            return null;
        }
    }

    /// <summary>Releases the lock (another writer may then take it).</summary>
    public void Dispose()
    {
        if (_stream == null) return;
        try
        {
            File.Delete(_pidPath); // before the release: the next holder writes its own
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
        }
        _stream.Dispose();
        _stream = null;
    }
}

/// <summary>Another writer holds a dat's write lock (<see cref="DatWriteLock"/>) and did not release it in time.</summary>
public sealed class DatLockedException : IOException
{
    public DatLockedException(string path, string lockPath, int? holderProcessId, TimeSpan waited)
        : base($"{path}: another writer{(holderProcessId is int pid ? $" (pid {pid})" : "")} holds its lock {System.IO.Path.GetFileName(lockPath)}; gave up after {waited.TotalSeconds.ToString("0.#", CultureInfo.InvariantCulture)} s")
    {
        Path = path;
        LockPath = lockPath;
        HolderProcessId = holderProcessId;
        Waited = waited;
    }

    public string Path { get; }
    public string LockPath { get; }

    /// <summary>The holder's process id as it recorded it, when it could be read.</summary>
    public int? HolderProcessId { get; }

    public TimeSpan Waited { get; }
}
