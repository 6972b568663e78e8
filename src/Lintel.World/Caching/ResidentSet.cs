namespace Lintel.World.Caching;

/// <summary>
/// Something held in memory against a <see cref="ResidentSet"/>'s budget: a loaded landblock, or geometry shared
/// between landblocks (a cell structure, a model, a physics tree, a model's colliders, a landblock's outdoor
/// colliders). A resident is either <i>held</i> (something charged depends on it: never evicted) or <i>idle</i>
/// (in the set's recency list, evictable). All fields but <see cref="LastUse"/> change only under the set's lock.
/// </summary>
internal abstract class Resident
{
    internal Resident? Older;
    internal Resident? Newer;
    internal bool Listed;
    internal bool Charged;
    internal int Holders;

    /// <summary>The set that charged this resident first; another set leaves it alone.</summary>
    internal ResidentSet? Owner;

    /// <summary>The clock when the resident was last put at the newest end of the list.</summary>
    internal long ListedAt;

    /// <summary>The clock at the last use; written without the lock (a plain store on the lookup path).</summary>
    internal long LastUse;

    /// <summary>Estimated managed bytes this resident holds itself (its dependencies are charged on their own).</summary>
    internal abstract long Bytes { get; }

    /// <summary>
    /// Bytes a consumer keeps for as long as this resident is cached (a renderer's mesh or decoded texture of a record,
    /// its meshes of a landblock), added by <see cref="ResidentSet.AddDerived"/>; changed only under the owner's lock.
    /// </summary>
    internal long Derived;

    /// <summary>What this resident is charged: its own bytes and what was derived from it.</summary>
    internal long ChargedBytes => Bytes + Derived;

    /// <summary>The residents this one refers to; they stay held while this one is charged.</summary>
    internal abstract IReadOnlyList<Resident> Dependencies { get; }

    /// <summary>Called under the set's lock when the resident is evicted: forget it wherever it is indexed.</summary>
    internal abstract void OnEvicted();

    /// <summary>Marks a use (lock-free; the set reads it when the resident reaches the old end of its list).</summary>
    /// <remarks>
    /// The clock moves only when something is admitted, so nearly every use finds it already stored: reading first
    /// keeps the lookup path from writing (and, between threads looking up the same landblock, from bouncing the
    /// cache line) when nothing would change.
    /// </remarks>
    internal void Touch(long clock)
    {
        if (Volatile.Read(ref LastUse) != clock) Volatile.Write(ref LastUse, clock);
    }
}

/// <summary>
/// The memory budget of a <see cref="CellGraph"/>: a running total of the estimated bytes of everything charged,
/// and one intrusive recency list of the idle residents (least recently used at the old end). Over the budget it
/// evicts from the old end; a resident used since it was listed gets a second chance at the new end instead
/// (uses are recorded lock-free, so a lookup never takes the lock). Each admission, eviction and second chance is
/// O(1), so keeping to the budget costs the same however much is loaded. Shared geometry is reference-counted:
/// it stays while a charged landblock or other resident depends on it, then idles in the list as a cache.
/// </summary>
internal sealed class ResidentSet
{
    private readonly object _lock = new();
    private Resident? _oldest;
    private Resident? _newest;
    private int _listed;
    private int _charged;
    private long _total;
    private long _clock;
    private long _admitted;
    private long _evicted;
    private long _trimSteps;

    public ResidentSet(long budgetBytes) => BudgetBytes = budgetBytes;

    public long BudgetBytes { get; }

    /// <summary>The current time of the recency clock (advanced by each admission).</summary>
    public long Clock => Volatile.Read(ref _clock);

    public long TotalBytes => Volatile.Read(ref _total);

    public CellGraphMemory Counters
    {
        get
        {
            lock (_lock) return new CellGraphMemory(_total, BudgetBytes, _charged, _admitted, _evicted, _trimSteps);
        }
    }

    /// <summary>
    /// Charges a newly loaded resident (and holds what it depends on), marks the residents it only consulted as
    /// recently used, then trims to the budget (never evicting <paramref name="resident"/>). Returns false, charging
    /// nothing, when <paramref name="stillWanted"/> says the resident was dropped before it could be admitted.
    /// </summary>
    public bool Admit(Resident resident, IReadOnlyList<Resident> consulted, Func<bool> stillWanted)
    {
        lock (_lock)
        {
            if (!stillWanted()) return false;
            long now = ++_clock;
            _admitted++;
            Mine(resident);
            Charge(resident);
            resident.Touch(now);
            List(resident, now);
            for (int i = 0; i < consulted.Count; i++)
            {
                var c = consulted[i];
                if (!Mine(c)) continue;
                Charge(c);
                c.Touch(now);
                if (c.Holders == 0) List(c, now); // idle: now the most recently used
            }
            Trim(resident);
            return true;
        }
    }

    /// <summary>
    /// Drops one resident now (an explicit unload): evicts it if it is charged here and idle, else runs
    /// <paramref name="forget"/> (under the same lock, so an admission racing with the drop sees it dropped).
    /// </summary>
    public void Drop(Resident resident, Action forget)
    {
        lock (_lock)
        {
            if (resident.Charged && resident.Owner == this && resident.Holders == 0) EvictLocked(resident);
            else forget();
        }
    }

    /// <summary>
    /// Charges a resident something outside any landblock reads (a record a renderer asked for) if it is not charged
    /// yet, idle, at the new end of the list; marks it used if it is. Allocation-free; the lock only for a first charge.
    /// </summary>
    public void Use(Resident resident)
    {
        if (Volatile.Read(ref resident.Charged))
        {
            resident.Touch(Clock);
            return;
        }
        lock (_lock)
        {
            if (!Mine(resident) || resident.Charged) return;
            long now = ++_clock;
            Charge(resident);
            resident.Touch(now);
            if (resident.Holders == 0) List(resident, now);
            Trim(resident);
        }
    }

    /// <summary>
    /// Adds <paramref name="bytes"/> a consumer derived from <paramref name="resident"/> and keeps as long as it, to its
    /// charge (in the set that owns it), then trims to the budget.
    /// </summary>
    public void AddDerived(Resident resident, long bytes)
    {
        var owner = Volatile.Read(ref resident.Owner) ?? this;
        lock (owner._lock)
        {
            if (resident.Owner is { } o && o != owner) return; // taken by another set meanwhile: a rare race, left uncounted
            resident.Derived += bytes;
            if (resident.Charged) owner._total += bytes;
            owner.Trim(resident);
        }
    }

    /// <summary>Evicts least recently used idle residents until the total is within the budget.</summary>
    public void Trim()
    {
        lock (_lock) Trim(null);
    }

    private bool Mine(Resident r) => (Interlocked.CompareExchange(ref r.Owner, this, null) ?? this) == this;

    private void Trim(Resident? keep)
    {
        int secondChances = 0;
        while (_total > BudgetBytes && _oldest is { } r)
        {
            if (r == keep)
            {
                if (_listed == 1) return;
                Relist(r);
                continue;
            }
            _trimSteps++;
            // Used since it was listed: second chance at the new end (at most one per listed resident per trim).
            if (Volatile.Read(ref r.LastUse) > r.ListedAt && secondChances++ < _listed)
            {
                Relist(r);
                continue;
            }
            EvictLocked(r);
        }
    }

    private void Relist(Resident r)
    {
        Unlist(r);
        List(r, _clock);
    }

    private void Charge(Resident r)
    {
        if (r.Charged) return;
        Volatile.Write(ref r.Charged, true);
        _charged++;
        _total += r.ChargedBytes;
        var deps = r.Dependencies;
        for (int i = 0; i < deps.Count; i++)
            if (Mine(deps[i])) Hold(deps[i]);
    }

    private void Hold(Resident r)
    {
        if (r.Holders++ > 0) return;
        if (r.Listed) Unlist(r);
        Charge(r);
    }

    private void Release(Resident r)
    {
        if (--r.Holders == 0) List(r, _clock);
    }

    private void EvictLocked(Resident r)
    {
        if (r.Listed) Unlist(r);
        Volatile.Write(ref r.Charged, false);
        _charged--;
        _total -= r.ChargedBytes;
        _evicted++;
        r.OnEvicted();
        var deps = r.Dependencies;
        for (int i = 0; i < deps.Count; i++)
            if (deps[i].Owner == this && deps[i].Holders > 0) Release(deps[i]);
    }

    private void List(Resident r, long now)
    {
        if (r.Listed) Unlist(r);
        r.ListedAt = now;
        r.Older = _newest;
        r.Newer = null;
        if (_newest != null) _newest.Newer = r;
        else _oldest = r;
        _newest = r;
        r.Listed = true;
        _listed++;
    }

    private void Unlist(Resident r)
    {
        if (r.Older != null) r.Older.Newer = r.Newer;
        else _oldest = r.Newer;
        if (r.Newer != null) r.Newer.Older = r.Older;
        else _newest = r.Older;
        r.Older = r.Newer = null;
        r.Listed = false;
        _listed--;
    }
}
