using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The iteration record 0xFFFF0001, present in every dat (no id field): the current iteration N, then
/// (count, start) pairs until N + Σcount ≤ 0. A complete dat has one pair (−N, 1).
/// </summary>
public sealed class DatIteration : IDatRecord<DatIteration>, IDatTransferable<DatIteration>
{
    public const uint RecordId = 0xFFFF0001;

    public uint Id => RecordId;

    public int Current { get; set; } = 1;

    public List<IterationRange> Ranges { get; set; } = [];

    /// <summary>True when the dat holds every iteration up to <see cref="Current"/> (one pair, −N, 1).</summary>
    public bool IsComplete => Ranges.Count == 1 && Ranges[0].Count == -Current && Ranges[0].Start == 1;

    public static DatIteration Complete(int current) => new() { Current = current, Ranges = [new IterationRange(-current, 1)] };

    public static DatIteration Read(ref DatReader r) => DatTransfer.Read<DatIteration>(ref r);

    public void Write(DatWriter w) => DatTransfer.Write(w, this);

    /// <summary>The layout: i32 current iteration, then (i32 count, i32 start) pairs until the counts bring it to 0 or below.</summary>
    static DatIteration IDatTransferable<DatIteration>.Transfer(ref DatTransfer t, DatIteration? value)
    {
        var it = value ?? new DatIteration();
        it.Current = t.I32(it.Current, "current iteration");
        if (t.IsWriting)
        {
            // Written as held: the pairs are the record's, whatever they sum to.
            foreach (var range in it.Ranges) t.Item(range);
            return it;
        }
        long sum = it.Current;
        while (sum > 0)
        {
            var range = t.Item<IterationRange>(default);
            it.Ranges.Add(range);
            sum += range.Count;
            if (range.Count >= 0)
                throw t.Error($"a negative iteration count (the pairs must bring {it.Current} down to 0), found {range.Count}");
        }
        return it;
    }
}

/// <summary>One (count, start) pair of the iteration record.</summary>
public readonly record struct IterationRange(int Count, int Start) : IDatTransferable<IterationRange>
{
    static IterationRange IDatTransferable<IterationRange>.Transfer(ref DatTransfer t, IterationRange value) =>
        new(t.I32(value.Count, "iteration count"), t.I32(value.Start, "iteration start"));
}
