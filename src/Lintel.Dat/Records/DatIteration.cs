using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The iteration record 0xFFFF0001, present in every dat (no id field): the current iteration N, then
/// (count, start) pairs until N + Σcount ≤ 0. A complete dat has one pair (−N, 1).
/// </summary>
public sealed class DatIteration : IDatRecord<DatIteration>
{
    public const uint RecordId = 0xFFFF0001;

    public uint Id => RecordId;

    public int Current { get; set; } = 1;

    public List<IterationRange> Ranges { get; set; } = [];

    /// <summary>True when the dat holds every iteration up to <see cref="Current"/> (one pair, −N, 1).</summary>
    public bool IsComplete => Ranges.Count == 1 && Ranges[0].Count == -Current && Ranges[0].Start == 1;

    public static DatIteration Complete(int current) => new() { Current = current, Ranges = [new IterationRange(-current, 1)] };

    public static DatIteration Read(ref DatReader r)
    {
        var it = new DatIteration { Current = r.ReadInt32("current iteration") };
        long sum = it.Current;
        while (sum > 0)
        {
            var range = new IterationRange(r.ReadInt32("iteration count"), r.ReadInt32("iteration start"));
            it.Ranges.Add(range);
            sum += range.Count;
            if (range.Count >= 0)
                throw r.Error($"a negative iteration count (the pairs must bring {it.Current} down to 0), found {range.Count}");
        }
        return it;
    }

    public void Write(DatWriter w)
    {
        w.WriteInt32(Current);
        foreach (var r in Ranges)
        {
            w.WriteInt32(r.Count);
            w.WriteInt32(r.Start);
        }
    }
}

/// <summary>One (count, start) pair of the iteration record.</summary>
public readonly record struct IterationRange(int Count, int Start);
