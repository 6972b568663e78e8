using System.Collections.Concurrent;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.World;

/// <summary>Options of a <see cref="CellGraph"/>.</summary>
public sealed record CellGraphOptions
{
    /// <summary>When the landblocks' estimated memory exceeds this, the least recently used ones are unloaded.</summary>
    public long MemoryBudgetBytes { get; init; } = 512L << 20;
}

/// <summary>
/// The one cell graph shared by physics and rendering (retail <c>CObjCell::GetVisible</c> and the landblock
/// cache behind it). Resolves land cells and EnvCells by id across landblocks, loading landblocks on demand
/// from an <see cref="IWorldSource"/> and unloading the least recently used ones beyond a memory budget.
/// Thread-safe: any number of threads may call any member at once; a landblock is loaded once even when
/// several threads ask for it together. Loaded landblocks are immutable. After an unload, a later lookup
/// loads fresh objects with the same ids, so callers compare cells by id.
/// </summary>
public sealed class CellGraph
{
    private sealed class Slot
    {
        public required Lazy<Landblock?> Value { get; init; }
        public long LastUse;
    }

    private readonly IWorldSource _source;
    private readonly ConcurrentDictionary<ushort, Slot> _landblocks = new();
    private readonly object _trimLock = new();
    private long _clock;

    public CellGraph(IWorldSource source, CellGraphOptions? options = null)
    {
        _source = source;
        Options = options ?? new CellGraphOptions();
    }

    public CellGraphOptions Options { get; }

    /// <summary>The landblock 0xXXYY, loading it if needed; null if the world has none.</summary>
    public Landblock? GetLandblock(ushort landblock)
    {
        // Fast path, allocation-free: the landblock is already loaded (or known to be missing).
        if (_landblocks.TryGetValue(landblock, out var slot) && slot.Value.IsValueCreated)
        {
            // Recency at the granularity of loads: a plain read of the clock, no contended increment on the hot path.
            Volatile.Write(ref slot.LastUse, Volatile.Read(ref _clock));
            return slot.Value.Value;
        }
        return LoadLandblock(landblock);
    }

    private Landblock? LoadLandblock(ushort landblock)
    {
        bool added = false;
        var slot = _landblocks.GetOrAdd(landblock, lb =>
        {
            added = true;
            return new Slot { Value = new Lazy<Landblock?>(() => _source.LoadLandblock(lb), LazyThreadSafetyMode.ExecutionAndPublication) };
        });
        Volatile.Write(ref slot.LastUse, Interlocked.Increment(ref _clock));
        Landblock? value;
        try
        {
            value = slot.Value.Value;
        }
        catch
        {
            _landblocks.TryRemove(new KeyValuePair<ushort, Slot>(landblock, slot)); // let a later call retry
            throw;
        }
        if (added && value != null) TrimToBudget(keep: landblock);
        return value;
    }

    /// <summary>Retail <c>GetVisible</c>: the cell with this id (land cell or EnvCell), loading its landblock; null if none.</summary>
    public ObjCell? GetVisible(CellId id)
    {
        if (!id.IsLandCell && !id.IsEnvCell) return null;
        return GetLandblock(id.Landblock)?.GetCell(id);
    }

    public EnvCell? GetEnvCell(CellId id) => id.IsEnvCell ? GetLandblock(id.Landblock)?.GetEnvCell(id) : null;

    public LandCell? GetLandCell(CellId id) => id.IsLandCell ? GetLandblock(id.Landblock)?.GetLandCell(id) : null;

    public bool IsLoaded(ushort landblock) =>
        _landblocks.TryGetValue(landblock, out var s) && s.Value.IsValueCreated && s.Value.Value != null;

    /// <summary>The landblocks loaded now.</summary>
    public IReadOnlyList<Landblock> LoadedLandblocks =>
        _landblocks.Values.Where(s => s.Value.IsValueCreated).Select(s => s.Value.Value).OfType<Landblock>().ToList();

    /// <summary>Estimated memory of the loaded landblocks.</summary>
    public long LoadedBytes => LoadedLandblocks.Sum(l => l.EstimatedBytes);

    public bool Unload(ushort landblock) => _landblocks.TryRemove(landblock, out _);

    /// <summary>Unloads least-recently-used landblocks until the budget holds (never <paramref name="keep"/>).</summary>
    public void TrimToBudget(ushort? keep = null)
    {
        lock (_trimLock)
        {
            var loaded = _landblocks.Where(kv => kv.Value.Value.IsValueCreated && kv.Value.Value.Value != null).ToList();
            long total = loaded.Sum(kv => kv.Value.Value.Value!.EstimatedBytes);
            if (total <= Options.MemoryBudgetBytes) return;
            foreach (var kv in loaded.OrderBy(kv => Volatile.Read(ref kv.Value.LastUse)))
            {
                if (total <= Options.MemoryBudgetBytes) break;
                if (kv.Key == keep) continue;
                if (_landblocks.TryRemove(kv)) total -= kv.Value.Value.Value!.EstimatedBytes;
            }
        }
    }
}
