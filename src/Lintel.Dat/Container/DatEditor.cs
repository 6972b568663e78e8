using System.Buffers.Binary;
using System.IO.Compression;
using Lintel.Dat.Records;

namespace Lintel.Dat.Container;

/// <summary>
/// Read/write access to a dat. Changes (insert, replace, delete) are held until <see cref="Commit"/>, which
/// writes a complete new file beside the old one, flushes it to disk and renames it over the original:
/// an interrupted commit leaves the existing dat exactly as it was. Written files follow the writer
/// recommendations: zeroed unused branch slots, next = 0 only on a chain's last block, entries sorted by
/// unsigned id, FileSize equal to the real length.
/// <para>
/// An editor holds the dat's <see cref="DatWriteLock"/> from <see cref="Open(string)"/> or <see cref="Create(string, DatKind, int, bool)"/>
/// until <see cref="Dispose"/>, so its read, its changes and its commits are never interleaved with another writer's
/// (another process's or another editor's): a second editor of the same dat waits for the first to be disposed, up to
/// its lock wait, then fails with a <see cref="DatLockedException"/>. Readers (<see cref="DatFile"/>) are never blocked.
/// A commit keeps the dat's permission bits, owner and group, writes through a symbolic link to its target, and
/// refuses a read-only dat; another hard link to the dat keeps the old content.
/// </para>
/// </summary>
public sealed class DatEditor : IDisposable
{
    private sealed record Pending(byte[]? Stored, ushort Flags, ushort Version, uint RawDate, int Iteration);

    private readonly SortedDictionary<uint, Pending> _changes = new();
    private DatFile? _base;
    private DatHeader _header;
    private DatWriteLock? _lock;

    private DatEditor(string path, DatWriteLock writeLock, DatFile? baseFile, DatHeader header)
    {
        Path = path;
        _lock = writeLock;
        _base = baseFile;
        _header = header;
    }

    /// <summary>
    /// Creates a new, empty dat (refusing to replace an existing file unless asked). A new file is written at once; an
    /// existing one (with <paramref name="overwrite"/>) stays as it was until the first <see cref="Commit"/> replaces it.
    /// </summary>
    public static DatEditor Create(string path, DatKind kind, int blockSize, bool overwrite = false) =>
        Create(path, kind, blockSize, overwrite, DatWriteLock.DefaultWait);

    /// <summary>As <see cref="Create(string, DatKind, int, bool)"/>, waiting up to <paramref name="lockWait"/> for another writer of the file.</summary>
    public static DatEditor Create(string path, DatKind kind, int blockSize, bool overwrite, TimeSpan lockWait)
    {
        var writeLock = DatWriteLock.Acquire(path, lockWait);
        try
        {
            bool exists = File.Exists(writeLock.TargetPath);
            if (!overwrite && exists)
                throw new IOException($"{path}: already exists (pass overwrite to replace it)");
            var editor = new DatEditor(path, writeLock, null, DatHeader.CreateNew(kind, blockSize));
            if (!exists) editor.Commit();
            return editor;
        }
        catch
        {
            writeLock.Dispose();
            throw;
        }
    }

    /// <summary>Opens an existing dat for editing, waiting up to <see cref="DatWriteLock.DefaultWait"/> for another writer of it.</summary>
    public static DatEditor Open(string path) => Open(path, DatWriteLock.DefaultWait);

    /// <summary>Opens an existing dat for editing, waiting up to <paramref name="lockWait"/> for another writer of it.</summary>
    public static DatEditor Open(string path, TimeSpan lockWait)
    {
        var writeLock = DatWriteLock.Acquire(path, lockWait);
        try
        {
            var file = DatFile.Open(path);
            return new DatEditor(path, writeLock, file, file.Header.Clone());
        }
        catch
        {
            writeLock.Dispose();
            throw;
        }
    }

    public string Path { get; }

    /// <summary>The header that the next commit writes (offsets and sizes are recomputed then).</summary>
    public DatHeader Header => _header;

    /// <summary>The dat as last committed.</summary>
    public DatFile? Committed => _base;

    /// <summary>The Unix time stamped on changed entries; null = the time of the change. Set it for reproducible files.</summary>
    public uint? FixedDate { get; set; }

    /// <summary>The iteration stamped on changed entries unless a call names one.</summary>
    public int Iteration { get; set; } = 1;

    public bool HasChanges => _changes.Count > 0;

    /// <summary>Test hook: called after each chain is written during a commit, with the bytes written so far.</summary>
    internal Action<long>? AfterChainWritten { get; set; }

    /// <summary>Inserts or replaces an entry. With <paramref name="compress"/>, stores it zlib-compressed (4-byte length prefix).</summary>
    public void Put(uint id, ReadOnlySpan<byte> payload, bool compress = false, int? iteration = null)
    {
        ThrowIfDisposed();
        byte[] stored;
        ushort flags = 0;
        if (compress)
        {
            using var ms = new MemoryStream();
            Span<byte> len = stackalloc byte[4];
            BinaryPrimitives.WriteUInt32LittleEndian(len, (uint)payload.Length);
            ms.Write(len);
            using (var z = new ZLibStream(ms, CompressionLevel.Optimal, leaveOpen: true)) z.Write(payload);
            stored = ms.ToArray();
            flags = 1;
        }
        else stored = payload.ToArray();
        ushort version = DatEntry.DefaultVersion;
        if (_base != null && _base.TryGetEntry(id, out var old)) version = old.Version;
        uint date = FixedDate ?? (uint)DateTimeOffset.UtcNow.ToUnixTimeSeconds();
        _changes[id] = new Pending(stored, flags, version, date, iteration ?? Iteration);
    }

    /// <summary>Inserts or replaces a typed record under its own id.</summary>
    public void Put(IDatRecord record, bool compress = false, int? iteration = null) =>
        Put(record.Id, DatRecord.ToBytes(record), compress, iteration);

    /// <summary>Deletes an entry; returns false if there was none.</summary>
    public bool Delete(uint id)
    {
        ThrowIfDisposed();
        bool existed = Contains(id);
        if (existed)
        {
            if (_base != null && _base.Contains(id)) _changes[id] = new Pending(null, 0, 0, 0, 0);
            else _changes.Remove(id);
        }
        return existed;
    }

    public bool Contains(uint id) =>
        _lock == null ? throw new ObjectDisposedException(nameof(DatEditor)) : _changes.TryGetValue(id, out var p) ? p.Stored != null : _base != null && _base.Contains(id);

    /// <summary>The current payload of an entry, pending changes included.</summary>
    public byte[] ReadBytes(uint id)
    {
        ThrowIfDisposed();
        if (_changes.TryGetValue(id, out var p))
        {
            if (p.Stored == null) throw new DatEntryNotFoundException(Path, id);
            if ((p.Flags & 1) == 0) return (byte[])p.Stored.Clone();
            using var z = new ZLibStream(new MemoryStream(p.Stored, 4, p.Stored.Length - 4), CompressionMode.Decompress);
            using var outp = new MemoryStream();
            z.CopyTo(outp);
            return outp.ToArray();
        }
        if (_base == null) throw new DatEntryNotFoundException(Path, id);
        return _base.ReadBytes(id);
    }

    /// <summary>Ids present after the pending changes, ascending.</summary>
    public IEnumerable<uint> Ids()
    {
        ThrowIfDisposed();
        return IdsAfterChanges();
    }

    private IEnumerable<uint> IdsAfterChanges()
    {
        using var changes = _changes.GetEnumerator();
        bool more = changes.MoveNext();
        if (_base != null)
        {
            foreach (var e in _base.Entries())
            {
                while (more && changes.Current.Key < e.Id)
                {
                    if (changes.Current.Value.Stored != null) yield return changes.Current.Key;
                    more = changes.MoveNext();
                }
                if (more && changes.Current.Key == e.Id)
                {
                    if (changes.Current.Value.Stored != null) yield return e.Id;
                    more = changes.MoveNext();
                }
                else yield return e.Id;
            }
        }
        for (; more; more = changes.MoveNext())
            if (changes.Current.Value.Stored != null) yield return changes.Current.Key;
    }

    /// <summary>Writes the dat with all pending changes to a temporary file, then atomically replaces the original.</summary>
    public void Commit()
    {
        var writeLock = _lock ?? throw new ObjectDisposedException(nameof(DatEditor));
        var temp = writeLock.NewTemporaryPath();
        try
        {
            using (var stream = new FileStream(temp, FileMode.CreateNew, FileAccess.ReadWrite, FileShare.None, 1 << 16))
            {
                var layout = new DatLayoutWriter(stream, _header.BlockSize, AfterChainWritten);
                var entries = WritePayloads(layout);
                uint root = layout.WriteDirectory(entries);
                var header = _header.Clone();
                header.RootOffset = root;
                header.FreeHead = header.FreeTail = header.FreeCount = 0;
                header.FileSize = checked((uint)stream.Length);
                Span<byte> hb = stackalloc byte[DatHeader.ByteSize];
                header.Write(hb);
                stream.Position = 0;
                stream.Write(hb);
                stream.Flush(flushToDisk: true);
                _header = header;
            }
            _base?.Dispose();
            _base = null;
            writeLock.Replace(temp);
        }
        catch
        {
            TryDelete(temp);
            throw;
        }
        finally
        {
            _base ??= File.Exists(Path) ? DatFile.Open(Path) : null;
        }
        _changes.Clear();
    }

    private List<DatEntry> WritePayloads(DatLayoutWriter layout)
    {
        var result = new List<DatEntry>();
        byte[] buffer = [];
        void WriteChange(uint id, Pending p)
        {
            uint offset = layout.WriteChain(p.Stored);
            result.Add(new DatEntry(p.Flags, p.Version, id, offset, (uint)p.Stored!.Length, p.RawDate, p.Iteration));
        }
        using var changes = _changes.GetEnumerator();
        bool more = changes.MoveNext();
        if (_base != null)
        {
            foreach (var e in _base.Entries())
            {
                while (more && changes.Current.Key < e.Id)
                {
                    if (changes.Current.Value.Stored != null) WriteChange(changes.Current.Key, changes.Current.Value);
                    more = changes.MoveNext();
                }
                if (more && changes.Current.Key == e.Id)
                {
                    if (changes.Current.Value.Stored != null) WriteChange(e.Id, changes.Current.Value);
                    more = changes.MoveNext();
                    continue;
                }
                if (buffer.Length < e.Size) buffer = new byte[Math.Max(e.Size, (uint)buffer.Length * 2)];
                _base.ReadChain(e.Offset, checked((int)e.Size), buffer, e.Id);
                uint offset = layout.WriteChain(buffer.AsSpan(0, (int)e.Size));
                result.Add(e with { Offset = offset });
            }
        }
        for (; more; more = changes.MoveNext())
            if (changes.Current.Value.Stored != null) WriteChange(changes.Current.Key, changes.Current.Value);
        // A directory whose damage hides entries (an unreadable node, a child outside the file) is not rewritten: the new
        // file would drop them for good. Damage that only disorders it (ids out of order, a loop) loses nothing.
        if (_base is { DirectoryLostEntries: true } damaged)
            throw new DatFormatException($"a directory whose every entry can be read, but {damaged.DirectoryDamage![0].Message}: a rewrite would lose the entries under it, so the dat is left as it is (`lintel dat verify` lists the damage)", Path);
        return result;
    }

    private void ThrowIfDisposed() => ObjectDisposedException.ThrowIf(_lock == null, this);

    private static void TryDelete(string path)
    {
        try
        {
            File.Delete(path);
        }
        catch (IOException)
        {
        }
        catch (UnauthorizedAccessException)
        {
        }
    }

    /// <summary>Closes the committed dat and releases the write lock; uncommitted changes are dropped.</summary>
    public void Dispose()
    {
        _base?.Dispose();
        _base = null;
        _lock?.Dispose();
        _lock = null;
    }
}
