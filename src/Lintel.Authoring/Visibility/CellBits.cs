namespace Lintel.Authoring;

/// <summary>A fixed-size set of cell indices as a bit array (for cheap intersections in the visibility flow).</summary>
internal sealed class CellBits
{
    private readonly ulong[] _words;

    public CellBits(int count) => _words = new ulong[(count + 63) / 64];

    private CellBits(ulong[] words) => _words = words;

    public static CellBits All(int count)
    {
        var b = new CellBits(count);
        for (int i = 0; i < count; i++) b.Add(i);
        return b;
    }

    public void Add(int i) => _words[i >> 6] |= 1UL << (i & 63);

    public bool Contains(int i) => (_words[i >> 6] & (1UL << (i & 63))) != 0;

    public CellBits And(CellBits other)
    {
        var w = new ulong[_words.Length];
        for (int i = 0; i < w.Length; i++) w[i] = _words[i] & other._words[i];
        return new CellBits(w);
    }

    /// <summary>True when some member of this set is not in <paramref name="other"/>.</summary>
    public bool HasAnyNotIn(CellBits other)
    {
        for (int i = 0; i < _words.Length; i++)
            if ((_words[i] & ~other._words[i]) != 0) return true;
        return false;
    }
}
