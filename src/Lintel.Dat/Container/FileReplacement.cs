using System.Runtime.InteropServices;

namespace Lintel.Dat.Container;

/// <summary>
/// Puts a complete new file in the place of an old one as the old one was: the same path (through a symbolic link, to
/// its target), permission bits, owner and group. .NET has no call for a file's owner, so on Linux two libc calls do it
/// (<c>statx</c>, whose layout is the same on every architecture, and <c>chown</c>); elsewhere only the mode is kept.
/// </summary>
internal static partial class FileReplacement
{
    /// <summary>
    /// Refuses a target that is read-only: no write permission bit at all (chmod 444, even for root, who could
    /// write it anyway), or read-only for this user; on Windows the read-only attribute.
    /// </summary>
    public static void RefuseReadOnly(string target)
    {
        if (!File.Exists(target)) return;
        if (OperatingSystem.IsWindows())
        {
            if (File.GetAttributes(target).HasFlag(FileAttributes.ReadOnly))
                throw new UnauthorizedAccessException($"{target}: the file is read-only; clear its read-only attribute to let Lintel replace it");
            return;
        }
        var mode = File.GetUnixFileMode(target);
        const UnixFileMode anyWrite = UnixFileMode.UserWrite | UnixFileMode.GroupWrite | UnixFileMode.OtherWrite;
        if ((mode & anyWrite) == 0 || File.GetAttributes(target).HasFlag(FileAttributes.ReadOnly))
            throw new UnauthorizedAccessException($"{target}: the file is read-only (mode {Octal(mode)}); make it writable (chmod u+w) to let Lintel replace it");
    }

    /// <summary>Renames <paramref name="temp"/> over <paramref name="target"/>, first giving it the target's mode, owner and group.</summary>
    public static void Replace(string temp, string target)
    {
        if (File.Exists(target) && !OperatingSystem.IsWindows())
        {
            RefuseReadOnly(target);
            File.SetUnixFileMode(temp, File.GetUnixFileMode(target));
            if (OperatingSystem.IsLinux() && TryGetOwner(target, out uint uid, out uint gid) && TryGetOwner(temp, out uint tu, out uint tg) && (uid != tu || gid != tg))
            {
                if (Chown(temp, uid, gid) != 0)
                {
                    int errno = Marshal.GetLastPInvokeError();
                    throw new UnauthorizedAccessException($"{target}: cannot keep its owner and group ({uid}:{gid}) on the new file (errno {errno}: {Marshal.GetPInvokeErrorMessage(errno)}); the file is unchanged");
                }
            }
        }
        File.Move(temp, target, overwrite: true);
    }

    private static string Octal(UnixFileMode mode) => "0" + Convert.ToString((int)mode, 8);

    /// <summary>A file's owner and group (symbolic links followed), on Linux; false where the call is missing.</summary>
    public static unsafe bool TryGetOwner(string path, out uint uid, out uint gid)
    {
        uid = gid = 0;
        if (!OperatingSystem.IsLinux()) return false;
        byte* buffer = stackalloc byte[256];
        try
        {
            if (Statx(AtFdCwd, path, 0, StatxBasicStats, buffer) != 0) return false;
        }
        catch (Exception ex) when (ex is EntryPointNotFoundException or DllNotFoundException)
        {
            return false; // a libc before 2.28
        }
        uid = *(uint*)(buffer + 20); // struct statx: stx_mask, stx_blksize, stx_attributes (u64), stx_nlink, stx_uid, stx_gid
        gid = *(uint*)(buffer + 24);
        return true;
    }

    private const int AtFdCwd = -100;
    private const uint StatxBasicStats = 0x7FF;

    [LibraryImport("libc", EntryPoint = "statx", SetLastError = true, StringMarshalling = StringMarshalling.Utf8)]
    private static unsafe partial int Statx(int dirFd, string path, int flags, uint mask, byte* buffer);

    [LibraryImport("libc", EntryPoint = "chown", SetLastError = true, StringMarshalling = StringMarshalling.Utf8)]
    private static partial int Chown(string path, uint owner, uint group);
}
