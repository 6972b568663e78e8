using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Sources;
using DatEnvCell = Lintel.Dat.Records.EnvCell;
using LandDefs = Lintel.World.LandDefs;

namespace Lintel.Tools.Survey;

/// <summary>
/// What one landblock's records hold, read straight from the cell dat (no geometry is built): its terrain, its
/// LandBlockInfo's count, buildings and objects, and per EnvCell its portals, stab list, seen_outside and frame.
/// A record that cannot be read is counted, not thrown, so a survey of a damaged world finishes.
/// </summary>
public sealed class LandblockSurvey
{
    /// <summary>The landblock 0xXXYY.</summary>
    public ushort Id { get; init; }

    public bool HasInfo { get; init; }

    /// <summary>Every terrain height index is 0 (with EnvCells and no buildings: retail's dungeon shape).</summary>
    public bool AllHeightsZero { get; init; }

    /// <summary>The LandBlockInfo's NumCells.</summary>
    public int ListedCells { get; init; }

    /// <summary>The landblock's EnvCells present and readable.</summary>
    public int EnvCells { get; init; }

    /// <summary>
    /// EnvCells the count lists and the dat lacks: the ids of 0x0100 … 0x0100 + NumCells − 1 it does not hold, or — for
    /// cells numbered past that range, as an import keeps retail's ids — how many fewer it holds than NumCells.
    /// </summary>
    public int MissingCells { get; init; }

    /// <summary>Records of this landblock (LandBlock, LandBlockInfo, EnvCells) that are present but cannot be parsed.</summary>
    public int UnreadableRecords { get; init; }

    public int Buildings { get; init; }
    public int BuildingPortals { get; init; }
    public int Objects { get; init; }
    public int SeenOutsideCells { get; init; }

    /// <summary>EnvCells whose origin lies outside the landblock's 192 m square.</summary>
    public int FarCells { get; init; }

    /// <summary>EnvCell portals (to other cells and to the outside).</summary>
    public int Portals { get; init; }

    /// <summary>EnvCell portals to the outside (OtherCellId 0xFFFF).</summary>
    public int ExitPortals { get; init; }

    /// <summary>Static objects in the EnvCells.</summary>
    public int CellObjects { get; init; }

    /// <summary>Stab-list length of each readable EnvCell, in cell order.</summary>
    public IReadOnlyList<int> StabListSizes { get; init; } = [];

    /// <summary>Environment ids (0x0D……) the EnvCells use, distinct.</summary>
    public IReadOnlyList<uint> Environments { get; init; } = [];

    /// <summary>Payload bytes of the landblock's records.</summary>
    public long RecordBytes { get; init; }

    /// <summary>Retail's dungeon shape: EnvCells, no buildings, all heights zero (the study's definition: not a mode).</summary>
    public bool IsDungeon => EnvCells > 0 && Buildings == 0 && AllHeightsZero;

    /// <summary>Reads landblock <paramref name="landblock"/>'s records (thread-safe: the dat is memory-mapped read-only).</summary>
    public static LandblockSurvey Take(DatWorldSource world, ushort landblock)
    {
        var cell = world.Cell;
        var blockId = new CellId((uint)landblock << 16 | CellId.LandBlockPart);
        int unreadable = 0;
        long bytes = 0;
        bool allZero = false;
        if (cell.TryGetEntry(blockId, out var blockEntry))
        {
            bytes += blockEntry.Size;
            try
            {
                allZero = cell.ReadRecord<LandBlock>(blockId).Height.All(h => h == 0);
            }
            catch (DatFormatException)
            {
                unreadable++;
            }
        }
        LandBlockInfo? info = null;
        if (cell.TryGetEntry(blockId.LandBlockInfoId, out var infoEntry))
        {
            bytes += infoEntry.Size;
            try
            {
                info = cell.ReadRecord<LandBlockInfo>(blockId.LandBlockInfoId);
            }
            catch (DatFormatException)
            {
                unreadable++;
            }
        }
        int listed = info == null ? 0 : (int)Math.Min(info.NumCells, CellId.LastEnvCell - CellId.FirstEnvCell + 1u);
        int present = 0, missing = 0, seen = 0, far = 0, portals = 0, exits = 0, objects = 0, records = 0, inRange = 0;
        ushort highest = 0;
        var stabs = new List<int>(listed);
        var environments = new List<uint>(4);
        foreach (var e in cell.Entries(blockId.WithCellPart(CellId.FirstEnvCell), blockId.WithCellPart(CellId.LastEnvCell)))
        {
            var id = new CellId(e.Id);
            records++;
            highest = Math.Max(highest, id.CellPart);
            if (id.CellPart < CellId.FirstEnvCell + listed) inRange++;
            bytes += e.Size;
            DatEnvCell rec;
            try
            {
                rec = cell.ReadRecord<DatEnvCell>(id);
            }
            catch (DatFormatException)
            {
                unreadable++;
                continue;
            }
            present++;
            if (rec.SeenOutside) seen++;
            var o = rec.Position.Origin;
            if (!(o.X >= 0 && o.X <= LandDefs.BlockLength && o.Y >= 0 && o.Y <= LandDefs.BlockLength)) far++;
            portals += rec.Portals.Length;
            foreach (var p in rec.Portals)
                if (p.ExitsToOutside) exits++;
            objects += rec.StaticObjects.Count;
            stabs.Add(rec.VisibleCells.Length);
            if (!environments.Contains(rec.EnvironmentFullId)) environments.Add(rec.EnvironmentFullId);
        }
        // Numbered from 0x0100 (retail): the ids of the count's range the dat lacks; else (an import's retail ids) the shortfall.
        missing = DatWorldSource.NumberedFrom0100(records, highest, (uint)listed) ? listed - inRange : Math.Max(0, listed - records);
        return new LandblockSurvey
        {
            Id = landblock,
            HasInfo = info != null,
            AllHeightsZero = allZero,
            ListedCells = listed,
            EnvCells = present,
            MissingCells = missing,
            UnreadableRecords = unreadable,
            Buildings = info?.Buildings.Count ?? 0,
            BuildingPortals = info?.Buildings.Sum(b => b.Portals.Count) ?? 0,
            Objects = info?.Objects.Count ?? 0,
            SeenOutsideCells = seen,
            FarCells = far,
            Portals = portals,
            ExitPortals = exits,
            CellObjects = objects,
            StabListSizes = stabs,
            Environments = environments,
            RecordBytes = bytes,
        };
    }

    /// <summary>
    /// Every landblock of <paramref name="world"/> surveyed once, in id order, on up to <paramref name="parallelism"/>
    /// threads: batches of landblocks are read in parallel and handed out in order, so memory stays bounded by one
    /// batch whatever the world's size.
    /// </summary>
    public static IEnumerable<LandblockSurvey> Stream(DatWorldSource world, int parallelism = 0, CancellationToken cancel = default)
    {
        const int Batch = 1024;
        var ids = new List<ushort>(Batch);
        var results = new LandblockSurvey[Batch];
        var options = new ParallelOptions { MaxDegreeOfParallelism = parallelism > 0 ? parallelism : Environment.ProcessorCount, CancellationToken = cancel };
        using var e = world.LandblockIds().GetEnumerator();
        bool more = true;
        while (more)
        {
            ids.Clear();
            while (ids.Count < Batch && (more = e.MoveNext())) ids.Add(e.Current);
            if (ids.Count == 0) yield break;
            Parallel.For(0, ids.Count, options, i => results[i] = Take(world, ids[i]));
            for (int i = 0; i < ids.Count; i++) yield return results[i];
        }
    }
}
