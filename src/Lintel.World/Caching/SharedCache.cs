using System.Collections.Concurrent;
using Lintel.Dat;

namespace Lintel.World.Caching;

/// <summary>
/// One entry of a <see cref="SharedCache{TKey, T}"/>: a built value, or the reason it could not be built (kept, so
/// a broken model is read and rejected once, not once per object that names it).
/// </summary>
internal sealed class Shared<T> : Resident
    where T : class
{
    private readonly Action<Shared<T>> _onEvicted;
    private readonly IReadOnlyList<Resident> _dependencies;
    private readonly long _bytes;

    public Shared(T? value, Exception? fault, long bytes, IReadOnlyList<Resident> dependencies, Action<Shared<T>> onEvicted)
    {
        Value = value;
        Fault = fault;
        _bytes = bytes;
        _dependencies = dependencies;
        _onEvicted = onEvicted;
    }

    /// <summary>The value; null when <see cref="Fault"/> is set (or when "nothing" is the built answer).</summary>
    public T? Value { get; }

    /// <summary>Why the value could not be built, or null.</summary>
    public Exception? Fault { get; }

    internal override long Bytes => _bytes;

    internal override IReadOnlyList<Resident> Dependencies => _dependencies;

    internal override void OnEvicted() => _onEvicted(this);

    /// <summary>The value, or the fault rethrown as a <see cref="WorldDataException"/> naming <paramref name="user"/>.</summary>
    public T? Get(string user) => Fault switch
    {
        null => Value,
        WorldDataException w => throw new WorldDataException($"{user}: {w.Message}", w),
        _ => throw new WorldDataException($"{user}: {Fault.Message}", Fault),
    };
}

/// <summary>What a <see cref="SharedCache{TKey, T}"/> builder returns: the value, its estimated bytes and what it refers to.</summary>
internal readonly record struct Built<T>(T? Value, long Bytes, IReadOnlyList<Resident> Dependencies);

/// <summary>
/// Geometry built once and shared by every landblock that uses it (retail keeps one <c>CCellStruct</c>, one
/// <c>CGfxObj</c> per id). Entries are residents of the graph's budget: a loaded landblock holds the ones it uses;
/// unused ones idle as cache until the budget evicts them, which removes them here. Thread-safe; two threads
/// building the same key at once keep the first.
/// </summary>
internal sealed class SharedCache<TKey, T>
    where TKey : notnull
    where T : class
{
    /// <summary>Estimated bytes of a cached fault (the exception and its message).</summary>
    public const long FaultBytes = 512;

    private readonly ConcurrentDictionary<TKey, Shared<T>> _entries = new();

    public int Count => _entries.Count;

    /// <summary>
    /// The entry for <paramref name="key"/>, building it if absent. A build that throws a
    /// <see cref="WorldDataException"/> or <see cref="DatFormatException"/> is cached as that fault.
    /// </summary>
    public Shared<T> GetOrBuild(TKey key, Func<TKey, Built<T>> build) => GetOrBuild(key, static (k, b) => b(k), build);

    /// <summary>As <see cref="GetOrBuild(TKey, Func{TKey, Built{T}})"/>, with the builder's state passed in (a static builder allocates nothing on a hit).</summary>
    public Shared<T> GetOrBuild<TArg>(TKey key, Func<TKey, TArg, Built<T>> build, TArg arg) =>
        _entries.TryGetValue(key, out var cached) ? cached : Build(key, build, arg);

    // A method of its own: the eviction callback's captured key would otherwise be allocated on every lookup.
    private Shared<T> Build<TArg>(TKey key, Func<TKey, TArg, Built<T>> build, TArg arg)
    {
        Shared<T> made;
        try
        {
            var b = build(key, arg);
            made = new Shared<T>(b.Value, null, b.Bytes, b.Dependencies, e => Forget(key, e));
        }
        catch (Exception ex) when (ex is WorldDataException or DatFormatException)
        {
            made = new Shared<T>(null, ex, FaultBytes, [], e => Forget(key, e));
        }
        return _entries.GetOrAdd(key, made);
    }

    /// <summary>The entry cached for <paramref name="key"/>, if any (never builds).</summary>
    public bool TryGet(TKey key, [System.Diagnostics.CodeAnalysis.NotNullWhen(true)] out Shared<T>? entry) => _entries.TryGetValue(key, out entry);

    /// <summary>The entries cached now.</summary>
    public ICollection<Shared<T>> Entries => _entries.Values;

    private void Forget(TKey key, Shared<T> entry) => _entries.TryRemove(new KeyValuePair<TKey, Shared<T>>(key, entry));
}
