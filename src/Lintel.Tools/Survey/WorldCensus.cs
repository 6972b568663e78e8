using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Sources;
using LandDefs = Lintel.World.LandDefs;

namespace Lintel.Tools.Survey;

/// <summary>A distribution of counts: total, how many, mean, max, and a histogram in power-of-two buckets.</summary>
/// <param name="Buckets">Bucket k counts values in [2^(k−1), 2^k) (bucket 0 counts zeros), up to the largest value seen.</param>
public sealed record Distribution(long Count, long Total, long Max, double Mean, IReadOnlyList<long> Buckets)
{
    /// <summary>The label of bucket <paramref name="k"/>: "0", "1", "2–3", "4–7", ….</summary>
    public static string BucketLabel(int k) => k == 0 ? "0" : k == 1 ? "1" : $"{1L << (k - 1)}–{(1L << k) - 1}";
}

/// <summary>Count and payload bytes of one record type in one dat.</summary>
public sealed record RecordTypeCount(string Dat, DatRecordType Type, long Count, long Bytes);

/// <summary>Sizes of one kind of BSP tree across a portal dat's records: nodes (leaves included) and depth (a lone leaf is 1).</summary>
public sealed record BspCensus(string Kind, long Trees, Distribution Nodes, Distribution Depth);

/// <summary>Everything <see cref="WorldCensus.Take"/> counts.</summary>
public sealed record WorldCensusReport
{
    public long Landblocks { get; init; }
    public long LandblocksWithInfo { get; init; }
    public long LandCells { get; init; }
    public long EnvCells { get; init; }
    public long ListedCells { get; init; }
    public long MissingCells { get; init; }
    public long UnreadableRecords { get; init; }
    public long LandblocksWithEnvCells { get; init; }
    public long LandblocksWithBuildings { get; init; }
    public long Buildings { get; init; }
    public long BuildingPortals { get; init; }
    public long OutdoorObjects { get; init; }
    public long CellObjects { get; init; }
    public long Portals { get; init; }
    public long ExitPortals { get; init; }
    public long SeenOutsideCells { get; init; }
    public long FarCells { get; init; }
    public long Dungeons { get; init; }
    public long DungeonCells { get; init; }
    public long LargestDungeon { get; init; }
    public long EnvironmentsUsed { get; init; }
    public required Distribution StabListSizes { get; init; }
    public required Distribution CellsPerLandblock { get; init; }
    public required IReadOnlyList<BspCensus> Bsps { get; init; }
    public required IReadOnlyList<RecordTypeCount> RecordTypes { get; init; }
    public TimeSpan Elapsed { get; init; }

    /// <summary>Share of EnvCells that see outside (retail <c>seen_outside</c>).</summary>
    public double SeenOutsideShare => EnvCells == 0 ? 0 : (double)SeenOutsideCells / EnvCells;
}

/// <summary>
/// A census of a whole world: each landblock visited once (<see cref="LandblockSurvey.Stream"/>, in parallel, in
/// bounded memory), every Environment and GfxObj of the portal dat measured for its BSP trees, and both dats'
/// record types counted. Nothing is built or kept beyond running totals, so a retail-size world fits in little
/// memory and its cost grows linearly with the world.
/// </summary>
public static class WorldCensus
{
    private const int Buckets = 24;

    /// <summary>Takes the census. <paramref name="progress"/> gets (done, total) in landblocks then portal records.</summary>
    public static WorldCensusReport Take(DatWorldSource world, IProgress<(int Done, int Total)>? progress = null, int parallelism = 0, CancellationToken cancel = default)
    {
        var clock = System.Diagnostics.Stopwatch.StartNew();
        var blockIds = world.LandblockIds().Count();
        var portalEntries = world.Portal.Entries().Where(e => DatRecordTypes.Classify(DatKind.Portal, e.Id) is DatRecordType.Environment or DatRecordType.GfxObj).ToList();
        int total = blockIds + portalEntries.Count, done = 0;

        long landblocks = 0, withInfo = 0, envCells = 0, listed = 0, missing = 0, unreadable = 0, withCells = 0, withBuildings = 0;
        long buildings = 0, buildingPortals = 0, objects = 0, cellObjects = 0, portals = 0, exits = 0, seen = 0, far = 0;
        long dungeons = 0, dungeonCells = 0, largestDungeon = 0;
        var stabs = new Histogram();
        var perBlock = new Histogram();
        var environments = new HashSet<uint>();
        foreach (var s in LandblockSurvey.Stream(world, parallelism, cancel))
        {
            landblocks++;
            if (s.HasInfo) withInfo++;
            envCells += s.EnvCells;
            listed += s.ListedCells;
            missing += s.MissingCells;
            unreadable += s.UnreadableRecords;
            if (s.EnvCells > 0) withCells++;
            if (s.Buildings > 0) withBuildings++;
            buildings += s.Buildings;
            buildingPortals += s.BuildingPortals;
            objects += s.Objects;
            cellObjects += s.CellObjects;
            portals += s.Portals;
            exits += s.ExitPortals;
            seen += s.SeenOutsideCells;
            far += s.FarCells;
            if (s.IsDungeon)
            {
                dungeons++;
                dungeonCells += s.EnvCells;
                largestDungeon = Math.Max(largestDungeon, s.EnvCells);
            }
            foreach (int n in s.StabListSizes) stabs.Add(n);
            perBlock.Add(s.EnvCells);
            foreach (uint e in s.Environments) environments.Add(e);
            if ((++done & 255) == 0) progress?.Report((done, total));
        }

        long badPortal = 0;
        var bsps = MeasureBsps(world.Portal, portalEntries, parallelism, cancel, () => Interlocked.Increment(ref badPortal), () =>
        {
            int d = Interlocked.Increment(ref done);
            if ((d & 63) == 0) progress?.Report((d, total));
        });
        var types = CountTypes("cell", world.Cell).Concat(CountTypes("portal", world.Portal)).ToList();
        progress?.Report((total, total));
        return new WorldCensusReport
        {
            Landblocks = landblocks,
            LandblocksWithInfo = withInfo,
            LandCells = landblocks * LandDefs.CellsPerBlock * LandDefs.CellsPerBlock,
            EnvCells = envCells,
            ListedCells = listed,
            MissingCells = missing,
            UnreadableRecords = unreadable + badPortal,
            LandblocksWithEnvCells = withCells,
            LandblocksWithBuildings = withBuildings,
            Buildings = buildings,
            BuildingPortals = buildingPortals,
            OutdoorObjects = objects,
            CellObjects = cellObjects,
            Portals = portals,
            ExitPortals = exits,
            SeenOutsideCells = seen,
            FarCells = far,
            Dungeons = dungeons,
            DungeonCells = dungeonCells,
            LargestDungeon = largestDungeon,
            EnvironmentsUsed = environments.Count,
            StabListSizes = stabs.ToDistribution(),
            CellsPerLandblock = perBlock.ToDistribution(),
            Bsps = bsps,
            RecordTypes = types,
            Elapsed = clock.Elapsed,
        };
    }

    /// <summary>Payload count and bytes per record type, from the directory alone (nothing is parsed).</summary>
    private static IEnumerable<RecordTypeCount> CountTypes(string name, DatFile dat)
    {
        var counts = new Dictionary<DatRecordType, (long Count, long Bytes)>();
        foreach (var e in dat.Entries())
        {
            var t = DatRecordTypes.Classify(dat.Kind, e.Id);
            var (c, b) = counts.GetValueOrDefault(t);
            counts[t] = (c + 1, b + e.Size);
        }
        return counts.OrderBy(kv => kv.Key).Select(kv => new RecordTypeCount(name, kv.Key, kv.Value.Count, kv.Value.Bytes));
    }

    /// <summary>Cell, physics and drawing trees of every Environment's CellStructs; physics and drawing trees of every GfxObj.</summary>
    private static IReadOnlyList<BspCensus> MeasureBsps(DatFile portal, List<DatEntry> entries, int parallelism, CancellationToken cancel, Action unreadable, Action step)
    {
        string[] kinds = ["cell struct: cell", "cell struct: physics", "cell struct: drawing", "GfxObj: physics", "GfxObj: drawing"];
        var nodes = kinds.Select(_ => new Histogram()).ToArray();
        var depth = kinds.Select(_ => new Histogram()).ToArray();
        var gate = new object();
        var options = new ParallelOptions { MaxDegreeOfParallelism = parallelism > 0 ? parallelism : Environment.ProcessorCount, CancellationToken = cancel };
        Parallel.ForEach(entries, options,
            () => (Nodes: kinds.Select(_ => new Histogram()).ToArray(), Depth: kinds.Select(_ => new Histogram()).ToArray()),
            (e, _, local) =>
            {
                try
                {
                    if (DatRecordTypes.Classify(DatKind.Portal, e.Id) == DatRecordType.Environment)
                    {
                        foreach (var cs in portal.ParseRecord<EnvironmentRecord>(e).CellStructs)
                        {
                            Measure(0, cs.CellBsp);
                            Measure(1, cs.PhysicsBsp);
                            Measure(2, cs.DrawingBsp);
                        }
                    }
                    else
                    {
                        var g = portal.ParseRecord<GfxObj>(e);
                        Measure(3, g.PhysicsBsp);
                        Measure(4, g.DrawingBsp);
                    }
                }
                catch (DatFormatException)
                {
                    unreadable();
                }
                step();
                return local;

                void Measure(int kind, BspNode? root)
                {
                    if (root == null) return;
                    var (n, d) = Size(root);
                    local.Nodes[kind].Add(n);
                    local.Depth[kind].Add(d);
                }
            },
            local =>
            {
                lock (gate)
                {
                    for (int k = 0; k < kinds.Length; k++)
                    {
                        nodes[k].Merge(local.Nodes[k]);
                        depth[k].Merge(local.Depth[k]);
                    }
                }
            });
        return [.. kinds.Select((k, i) => new BspCensus(k, nodes[i].Count, nodes[i].ToDistribution(), depth[i].ToDistribution()))];
    }

    /// <summary>Node count and depth of a tree (iterative: a parsed tree is at most <see cref="BspNode.MaxDepth"/> deep).</summary>
    private static (long Nodes, long Depth) Size(BspNode root)
    {
        long nodes = 0, depth = 0;
        var stack = new Stack<(BspNode Node, int Depth)>();
        stack.Push((root, 1));
        while (stack.Count > 0)
        {
            var (n, d) = stack.Pop();
            nodes++;
            depth = Math.Max(depth, d);
            if (n.PositiveChild is { } p) stack.Push((p, d + 1));
            if (n.NegativeChild is { } q) stack.Push((q, d + 1));
        }
        return (nodes, depth);
    }

    /// <summary>Running count, total, max and power-of-two histogram (fixed size: bounded memory for any world).</summary>
    private sealed class Histogram
    {
        private readonly long[] _buckets = new long[Buckets];

        public long Count { get; private set; }
        public long Total { get; private set; }
        public long Max { get; private set; }

        public void Add(long value)
        {
            Count++;
            Total += value;
            Max = Math.Max(Max, value);
            int k = value <= 0 ? 0 : Math.Min(Buckets - 1, 64 - System.Numerics.BitOperations.LeadingZeroCount((ulong)value));
            _buckets[k]++;
        }

        public void Merge(Histogram other)
        {
            Count += other.Count;
            Total += other.Total;
            Max = Math.Max(Max, other.Max);
            for (int k = 0; k < Buckets; k++) _buckets[k] += other._buckets[k];
        }

        public Distribution ToDistribution()
        {
            int used = Buckets;
            while (used > 1 && _buckets[used - 1] == 0) used--;
            return new Distribution(Count, Total, Max, Count == 0 ? 0 : (double)Total / Count, _buckets[..used]);
        }
    }
}
