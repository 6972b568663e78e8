using System.Runtime.CompilerServices;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// The cells a body is shadowed into, in order, each once: the first <see cref="InlineCount"/> held in the body
/// itself, any more in a list made the first time a body needs it. A crowd re-registers every body's shadows every
/// tick, and two lists per body were two objects and two arrays to fetch from memory each time; held inline, the
/// cells come with the body. A mutable struct: keep it in a field and use it there (never a copy).
/// </summary>
internal struct ShadowCellSet
{
    /// <summary>Cells held inline: a body in the open overlaps at most four land cells; indoors a few more.</summary>
    public const int InlineCount = 8;

    private Inline _inline;
    private List<CellId>? _more;
    private int _count;

    public readonly int Count => _count;

    public readonly CellId this[int index] => index < InlineCount ? _inline[index] : _more![index - InlineCount];

    public void Clear()
    {
        _count = 0;
        _more?.Clear();
    }

    public readonly bool Contains(CellId cell)
    {
        int inline = Math.Min(_count, InlineCount);
        for (int i = 0; i < inline; i++)
            if (_inline[i] == cell) return true;
        return _count > InlineCount && _more!.Contains(cell);
    }

    /// <summary>Appends <paramref name="cell"/> unless it is already in the set.</summary>
    public void AddUnique(CellId cell)
    {
        if (!Contains(cell)) Add(cell);
    }

    public void Add(CellId cell)
    {
        if (_count < InlineCount) _inline[_count] = cell;
        else (_more ??= []).Add(cell);
        _count++;
    }

    /// <summary>Makes this set hold <paramref name="other"/>'s cells, in its order.</summary>
    public void CopyFrom(in ShadowCellSet other)
    {
        Clear();
        for (int i = 0; i < other.Count; i++) Add(other[i]);
    }

    public readonly CellId[] ToArray()
    {
        var cells = new CellId[_count];
        for (int i = 0; i < cells.Length; i++) cells[i] = this[i];
        return cells;
    }

    [InlineArray(InlineCount)]
    private struct Inline
    {
        private CellId _first;
    }
}
