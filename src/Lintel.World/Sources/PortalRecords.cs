using System.Diagnostics.CodeAnalysis;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Caching;

namespace Lintel.World.Sources;

/// <summary>
/// The one owner of a portal dat's parsed records (GfxObjs, Setups, Environments, Surfaces, SurfaceTextures,
/// RenderSurfaces, Palettes, any record type): each is parsed once and the same object handed to everyone who reads
/// the world through it — the physics geometry, the renderer's <c>DatAssetSource</c> and meshes, the viewer. Every
/// record is a resident of the memory budget of the first <see cref="CellGraph"/> made over the
/// <see cref="DatWorldSource"/> that owns this cache (charged by its estimated size, evicted when idle and over budget,
/// then parsed again on the next read); without a graph nothing is evicted. Data a consumer derives from a record and
/// keeps as long as it (a mesh, a decoded texture, held in a <see cref="System.Runtime.CompilerServices.ConditionalWeakTable{TKey, TValue}"/>
/// keyed by the record) is charged to the record with <see cref="ChargeDerived(IDatRecord, long)"/>. A record that cannot be read is
/// remembered with its reason, so it is read and rejected once. Records are shared: callers must not change them.
/// Thread-safe; a lookup of a cached record allocates nothing.
/// </summary>
public sealed class PortalRecords
{
    private readonly SharedCache<uint, object> _entries = new();
    private ResidentSet? _budget;
    private long _parses;

    /// <param name="portal">The portal dat (owned by the caller, which must keep it open while this is used).</param>
    public PortalRecords(DatFile portal)
    {
        ArgumentNullException.ThrowIfNull(portal);
        Portal = portal;
    }

    public DatFile Portal { get; }

    /// <summary>Records (and remembered faults) cached now.</summary>
    public int Count => _entries.Count;

    /// <summary>Records parsed since this cache was made: once per record while it stays cached.</summary>
    public long Parses => Interlocked.Read(ref _parses);

    /// <summary>The record <paramref name="id"/>, parsed on its first read.</summary>
    /// <exception cref="WorldDataException">The dat has no such record, it cannot be parsed, or it is another type.</exception>
    public T Get<T>(uint id)
        where T : class, IDatRecord<T>
    {
        if (TryGet<T>(id, out var record, out var problem)) return record;
        throw new WorldDataException(problem);
    }

    /// <summary>The record <paramref name="id"/>, or false and why not (allocation-free for a record already cached or rejected).</summary>
    public bool TryGet<T>(uint id, [NotNullWhen(true)] out T? record, [NotNullWhen(false)] out string? problem)
        where T : class, IDatRecord<T>
    {
        var entry = Entry<T>(id);
        record = entry.Value as T;
        if (record != null)
        {
            problem = null;
            return true;
        }
        problem = entry.Fault?.Message ?? $"0x{id:X8} is a {entry.Value?.GetType().Name}, not a {typeof(T).Name}";
        return false;
    }

    /// <summary>
    /// Adds <paramref name="bytes"/> a consumer derived from <paramref name="record"/> and keeps exactly as long as the
    /// record object (keyed by it in a <see cref="System.Runtime.CompilerServices.ConditionalWeakTable{TKey, TValue}"/>)
    /// to the record's charge; nothing when <paramref name="record"/> is not the one cached now.
    /// </summary>
    public void ChargeDerived(IDatRecord record, long bytes)
    {
        ArgumentNullException.ThrowIfNull(record);
        if (bytes > 0 && _entries.TryGet(record.Id, out var entry) && ReferenceEquals(entry.Value, record)) Charge(entry, bytes);
    }

    private void Charge(Shared<object> entry, long bytes)
    {
        if (Volatile.Read(ref _budget) is { } budget) budget.AddDerived(entry, bytes);
        else Interlocked.Add(ref entry.Derived, bytes); // charged with the record once a graph takes this cache's budget
    }

    /// <summary>
    /// Adds <paramref name="bytes"/> derived from a part of record <paramref name="id"/> (a CellStruct of an Environment)
    /// and kept as long as that part, to the record's charge; nothing when the record is not cached now.
    /// </summary>
    public void ChargeDerived(uint id, long bytes)
    {
        if (bytes > 0 && _entries.TryGet(id, out var entry) && entry.Value != null) Charge(entry, bytes);
    }

    /// <summary>The record's cache entry (a resident of the budget), parsing it on its first read.</summary>
    internal Shared<object> Entry<T>(uint id)
        where T : class, IDatRecord<T>
    {
        var entry = _entries.GetOrBuild(id, Reader<T>.Parse, this);
        Volatile.Read(ref _budget)?.Use(entry);
        return entry;
    }

    /// <summary>Charges this cache to <paramref name="budget"/> (the first graph's; a later graph's is ignored), with what is cached already.</summary>
    internal void Attach(ResidentSet budget)
    {
        if (Interlocked.CompareExchange(ref _budget, budget, null) != null) return;
        foreach (var entry in _entries.Entries) budget.Use(entry);
    }

    private Built<object> Parse<T>(uint id)
        where T : class, IDatRecord<T>
    {
        if (!Portal.TryGetEntry(id, out var entry)) throw new WorldDataException($"{typeof(T).Name} 0x{id:X8} is not in {Portal.Path}");
        Interlocked.Increment(ref _parses);
        T record;
        try
        {
            record = Portal.ReadRecord<T>(id);
        }
        catch (ArgumentException ex) // the id is another kind of record: remembered like any unreadable record
        {
            throw new WorldDataException(ex.Message, ex);
        }
        return new Built<object>(record, MemoryEstimate.OfRecord(record, Portal.GetPayloadLength(entry)), []);
    }

    private static class Reader<T>
        where T : class, IDatRecord<T>
    {
        public static readonly Func<uint, PortalRecords, Built<object>> Parse = static (id, records) => records.Parse<T>(id);
    }
}
