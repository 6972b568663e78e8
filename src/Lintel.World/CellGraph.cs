using System.Diagnostics.CodeAnalysis;
using System.Runtime.CompilerServices;
using Lintel.World.Caching;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.World;

/// <summary>Options of a <see cref="CellGraph"/>.</summary>
public sealed record CellGraphOptions
{
    /// <summary>
    /// When the estimated memory of the loaded landblocks, the geometry they share (cell structures, models, physics
    /// trees, colliders), the portal records a <see cref="DatWorldSource"/> parsed (its <see cref="DatWorldSource.Records"/>,
    /// read by physics and renderers alike) and what consumers derived from them and charged here (a renderer's meshes
    /// and decoded textures) exceeds this, the least recently used are unloaded.
    /// </summary>
    public long MemoryBudgetBytes { get; init; } = 512L << 20;
}

/// <summary>What a <see cref="CellGraph"/> holds against its budget, and what keeping to it has cost.</summary>
/// <param name="ResidentBytes">
/// Estimated bytes of the loaded landblocks, the shared geometry and portal records held or cached, and what was derived
/// from them and charged (<see cref="CellGraph.ChargeDerived"/>, <see cref="PortalRecords.ChargeDerived(Lintel.Dat.Records.IDatRecord, long)"/>).
/// </param>
/// <param name="Residents">Landblocks, shared geometry entries and portal records charged now.</param>
/// <param name="Loads">Landblocks loaded (and charged) since the graph was made.</param>
/// <param name="Evictions">Landblocks and shared geometry entries unloaded to keep to the budget (or explicitly).</param>
/// <param name="TrimSteps">Entries examined while trimming (evictions plus second chances): O(1) amortised per load.</param>
public readonly record struct CellGraphMemory(long ResidentBytes, long BudgetBytes, int Residents, long Loads, long Evictions, long TrimSteps);

/// <summary>
/// The one cell graph shared by physics and rendering (retail <c>CObjCell::GetVisible</c> and the landblock
/// cache behind it). Resolves land cells and EnvCells by id across landblocks, loading landblocks on demand
/// from an <see cref="IWorldSource"/> and unloading the least recently used ones beyond a memory budget, which
/// also covers the geometry a <see cref="DatWorldSource"/> shares between landblocks. Keeping to the budget costs
/// O(1) amortised per load however much is loaded (a running total and an intrusive recency list).
/// Thread-safe: any number of threads may call any member at once; a landblock is loaded once even when
/// several threads ask for it together. Loaded landblocks are immutable. After an unload, a later lookup
/// loads fresh objects with the same ids, so callers compare cells by id.
/// </summary>
public sealed class CellGraph
{
    private sealed class Slot(CellGraph graph, ushort id, Func<ushort, Landblock?> load) : Resident
    {
        public readonly Lazy<Landblock?> Value = new(() => load(id), LazyThreadSafetyMode.ExecutionAndPublication);

        internal override long Bytes => Value.Value?.EstimatedBytes ?? 0;

        internal override IReadOnlyList<Resident> Dependencies => Value.Value?.Held ?? [];

        internal override void OnEvicted() => graph._landblocks.TryRemove(id, this);
    }

    /// <summary>
    /// The landblocks loaded or loading, by id: 256 pages of 256 slots, a page made when first needed. Read without a
    /// lock in two array loads — the sweep asks for a landblock several times a sub-step, and a concurrent dictionary's
    /// look-up (hash, bucket, node) was about a hundredth of its time — and written by compare-and-swap.
    /// </summary>
    private sealed class SlotTable
    {
        private const int PageBits = 8, PageSize = 1 << PageBits;
        private readonly Slot?[]?[] _pages = new Slot?[]?[PageSize];

        [MethodImpl(SweepCompilation.HotInline)]
        public bool TryGetValue(ushort id, [NotNullWhen(true)] out Slot? slot)
        {
            var page = Volatile.Read(ref _pages[id >> PageBits]);
            slot = page is null ? null : Volatile.Read(ref page[id & (PageSize - 1)]);
            return slot != null;
        }

        /// <summary>The slot for <paramref name="id"/>: the one there, else <paramref name="made"/> put there (<paramref name="added"/> true).</summary>
        public Slot GetOrAdd(ushort id, Slot made, out bool added)
        {
            ref var pageRef = ref _pages[id >> PageBits];
            var page = Volatile.Read(ref pageRef);
            if (page is null)
            {
                var fresh = new Slot?[PageSize];
                page = Interlocked.CompareExchange(ref pageRef, fresh, null) ?? fresh;
            }
            var there = Interlocked.CompareExchange(ref page[id & (PageSize - 1)], made, null);
            added = there is null;
            return there ?? made;
        }

        /// <summary>Empties <paramref name="id"/>'s place if it still holds <paramref name="expected"/>.</summary>
        public bool TryRemove(ushort id, Slot expected)
        {
            var page = Volatile.Read(ref _pages[id >> PageBits]);
            return page != null && ReferenceEquals(Interlocked.CompareExchange(ref page[id & (PageSize - 1)], null, expected), expected);
        }

        /// <summary>Every slot held at the moment each place is read.</summary>
        public IEnumerable<Slot> Values
        {
            get
            {
                foreach (var page in _pages)
                {
                    if (page is null) continue;
                    for (int i = 0; i < page.Length; i++)
                        if (Volatile.Read(ref page[i]) is { } slot) yield return slot;
                }
            }
        }
    }

    private readonly IWorldSource _source;
    private readonly SlotTable _landblocks = new();
    private readonly ResidentSet _residents;
    private readonly Func<ushort, Landblock?> _load;

    public CellGraph(IWorldSource source, CellGraphOptions? options = null)
    {
        _source = source;
        Options = options ?? new CellGraphOptions();
        _residents = new ResidentSet(Options.MemoryBudgetBytes);
        _load = _source.LoadLandblock;
        if (source is DatWorldSource dat)
        {
            dat.Records.Attach(_residents); // the first graph over a source owns its records' budget
            Records = dat.Records;
        }
    }

    public CellGraphOptions Options { get; }

    /// <summary>
    /// The portal records of the <see cref="DatWorldSource"/> this graph loads from (null for another source): where a
    /// renderer reads GfxObjs, Setups, Environments and surfaces, so each is parsed once and counted in this budget
    /// (the budget of the first graph made over the source, when there are several).
    /// </summary>
    public PortalRecords? Records { get; }

    /// <summary>
    /// Adds <paramref name="bytes"/> a consumer derived from <paramref name="landblock"/> and keeps as long as it (a
    /// renderer's meshes of its terrain and cells, held in a <see cref="System.Runtime.CompilerServices.ConditionalWeakTable{TKey, TValue}"/>
    /// keyed by its objects) to the landblock's charge, so the budget covers them and unloading the landblock releases
    /// them; nothing when that landblock object is no longer loaded.
    /// </summary>
    public void ChargeDerived(Landblock landblock, long bytes)
    {
        ArgumentNullException.ThrowIfNull(landblock);
        if (bytes > 0 && _landblocks.TryGetValue(landblock.Id, out var slot) && slot.Value.IsValueCreated && ReferenceEquals(slot.Value.Value, landblock))
            _residents.AddDerived(slot, bytes);
    }

    /// <summary>The landblock 0xXXYY, loading it if needed; null if the world has none.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public Landblock? GetLandblock(ushort landblock)
    {
        // Fast path, allocation-free and lock-free: the landblock is already loaded (or known to be missing).
        if (_landblocks.TryGetValue(landblock, out var slot) && slot.Value.IsValueCreated)
        {
            slot.Touch(_residents.Clock);
            return slot.Value.Value;
        }
        return LoadLandblock(landblock);
    }

    private Landblock? LoadLandblock(ushort landblock)
    {
        bool added = false;
        var slot = _landblocks.TryGetValue(landblock, out var held) ? held : _landblocks.GetOrAdd(landblock, new Slot(this, landblock, _load), out added);
        Landblock? value;
        try
        {
            value = slot.Value.Value;
        }
        catch
        {
            _landblocks.TryRemove(landblock, slot); // let a later call retry
            throw;
        }
        if (added && value != null)
            _residents.Admit(slot, value.Consulted, () => _landblocks.TryGetValue(landblock, out var now) && now == slot);
        else slot.Touch(_residents.Clock);
        return value;
    }

    /// <summary>Retail <c>GetVisible</c>: the cell with this id (land cell or EnvCell), loading its landblock; null if none.</summary>
    /// <exception cref="WorldDataException">The cell is in the world but could not be built (see <see cref="Landblock.Faults"/>).</exception>
    [MethodImpl(SweepCompilation.HotInline)]
    public ObjCell? GetVisible(CellId id)
    {
        if (!id.IsLandCell && !id.IsEnvCell) return null;
        return GetLandblock(id.Landblock)?.GetCell(id);
    }

    /// <exception cref="WorldDataException">The cell is in the world but could not be built (see <see cref="Landblock.Faults"/>).</exception>
    public EnvCell? GetEnvCell(CellId id) => id.IsEnvCell ? GetLandblock(id.Landblock)?.GetEnvCell(id) : null;

    /// <summary>
    /// The EnvCell with this id when the world has it and it could be built; never throws for a missing or unusable
    /// cell (for walking a cell's portals and stab list: such a neighbour is an error only where it is used, see
    /// <see cref="PortalError"/>). Allocation-free once the landblock is loaded.
    /// </summary>
    public bool TryGetEnvCell(CellId id, [NotNullWhen(true)] out EnvCell? cell)
    {
        cell = id.IsEnvCell ? GetLandblock(id.Landblock)?.FindEnvCell(id) : null;
        return cell != null;
    }

    /// <summary>
    /// The error for using (walking or looking through) portal <paramref name="portal"/> of <paramref name="from"/>,
    /// whose neighbour <paramref name="to"/> the world lacks or could not build: it names both cells and why.
    /// </summary>
    public WorldDataException PortalError(CellId from, int portal, CellId to)
    {
        string why;
        try
        {
            var block = GetLandblock(to.Landblock);
            why = block == null ? $"landblock 0x{to.Landblock:X4} is not in the world"
                : block.FaultOf(to)?.Message ?? $"landblock 0x{to.Landblock:X4} has no EnvCell {to}";
        }
        catch (Exception ex) when (ex is WorldDataException or Lintel.Dat.DatFormatException)
        {
            why = ex.Message;
        }
        return new WorldDataException($"EnvCell {from}: portal {portal} leads to {to}, which cannot be used: {why}");
    }

    /// <summary>
    /// The place <paramref name="name"/> of <paramref name="manifest"/> (case-insensitive) found in this world: its cell
    /// and its position, for <c>body.Place(graph.ResolvePlace(manifest, "street.cottage-door").Position)</c>.
    /// </summary>
    /// <exception cref="WorldDataException">
    /// The manifest has no such place; the world has no such cell; or the place names a land cell whose 24 m square
    /// does not hold its point (the message names the place, the cell and the point).
    /// </exception>
    public ResolvedPlace ResolvePlace(WorldManifest manifest, string name)
    {
        ArgumentNullException.ThrowIfNull(manifest);
        ArgumentNullException.ThrowIfNull(name);
        return ResolvePlace(manifest.GetPlace(name));
    }

    /// <summary>A manifest's place found in this world: its cell and its position.</summary>
    /// <exception cref="WorldDataException">The world has no such cell, or a land cell's square does not hold the point.</exception>
    public ResolvedPlace ResolvePlace(ManifestPlace place)
    {
        ArgumentNullException.ThrowIfNull(place);
        var id = place.CellId;
        string what = $"place {WorldDataException.Quote(place.Name)}";
        if (!id.IsLandCell && !id.IsEnvCell) throw new WorldDataException($"{what}: {id} is neither a land cell nor an EnvCell");
        var cell = GetVisible(id) ?? throw new WorldDataException($"{what}: the world has no cell {id}" + (GetLandblock(id.Landblock) == null ? $" (no landblock 0x{id.Landblock:X4})" : ""));
        if (id.IsLandCell)
        {
            // A land cell is the 24 m square of its id (retail Position::get_outside_cell_id); a small tolerance lets a
            // place sit on the square's edge.
            const float Edge = 0.01f;
            var p = place.Point;
            float x0 = id.LandCellX * LandDefs.CellLength, y0 = id.LandCellY * LandDefs.CellLength;
            if (p.X < x0 - Edge || p.X > x0 + LandDefs.CellLength + Edge || p.Y < y0 - Edge || p.Y > y0 + LandDefs.CellLength + Edge)
                throw new WorldDataException($"{what}: the point ({p.X}, {p.Y}) is not in land cell {id}'s square ({x0}..{x0 + LandDefs.CellLength}, {y0}..{y0 + LandDefs.CellLength}); it is in {LandDefs.GetOutsideCellId(id, p)}");
        }
        return new ResolvedPlace(place.Name, cell, place.Position);
    }

    public LandCell? GetLandCell(CellId id) => id.IsLandCell ? GetLandblock(id.Landblock)?.GetLandCell(id) : null;

    public bool IsLoaded(ushort landblock) =>
        _landblocks.TryGetValue(landblock, out var s) && s.Value.IsValueCreated && s.Value.Value != null;

    /// <summary>The landblocks loaded now.</summary>
    public IReadOnlyList<Landblock> LoadedLandblocks =>
        _landblocks.Values.Where(s => s.Value.IsValueCreated).Select(s => s.Value.Value).OfType<Landblock>().ToList();

    /// <summary>Estimated memory held against the budget: the loaded landblocks and the geometry they share or that is cached.</summary>
    public long LoadedBytes => _residents.TotalBytes;

    /// <summary>The budget's counters (what is held, loads, evictions and the cost of trimming).</summary>
    public CellGraphMemory Memory => _residents.Counters;

    /// <summary>Unloads a landblock now; false if it was not loaded.</summary>
    public bool Unload(ushort landblock)
    {
        if (!_landblocks.TryGetValue(landblock, out var slot)) return false;
        _residents.Drop(slot, () => _landblocks.TryRemove(landblock, slot));
        return true;
    }

    /// <summary>Unloads least-recently-used landblocks and cached geometry until the budget holds.</summary>
    public void TrimToBudget() => _residents.Trim();
}
