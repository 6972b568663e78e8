using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Cells;
using DatEnvCell = Lintel.Dat.Records.EnvCell;

namespace Lintel.Authoring;

/// <summary>
/// One EnvCell's stored stab list and seen_outside against the computed ones. <see cref="Missing"/>: cells the
/// computed set has and the stored list lacks (visibility holes: the prune and PView would never reach them);
/// <see cref="Extra"/>: cells the stored list has beyond the computed set (looseness).
/// </summary>
public sealed record CellCheck(CellId Cell, IReadOnlyList<CellId> Stored, IReadOnlyList<CellId> Computed, IReadOnlyList<CellId> Missing,
    IReadOnlyList<CellId> Extra, bool StoredSeenOutside, bool ComputedSeenOutside)
{
    /// <summary>The stored data hides something the geometry shows: a missing cell, or seen_outside false where an exit is in sight.</summary>
    public bool HasHole => Missing.Count > 0 || (ComputedSeenOutside && !StoredSeenOutside);

    /// <summary>The stored data claims more than the geometry allows.</summary>
    public bool IsLoose => Extra.Count > 0 || (StoredSeenOutside && !ComputedSeenOutside);
}

/// <summary>Compares stored stab lists with <see cref="LandblockPvs"/>'s, and writes computed ones into a cell dat.</summary>
public static class StabLists
{
    public static List<CellCheck> Compare(Landblock block, LandblockVisibility computed)
    {
        var result = new List<CellCheck>(computed.Cells.Count);
        foreach (var c in computed.Cells)
        {
            var cell = block.GetEnvCell(c.Cell) ?? throw new ArgumentException($"{c.Cell} is not in landblock 0x{block.Id:X4}");
            var stored = cell.StabList.Where(s => s != cell.Id).Distinct().Order().ToList();
            var have = stored.ToHashSet();
            var want = c.StabList.ToHashSet();
            result.Add(new CellCheck(c.Cell, stored, c.StabList, [.. c.StabList.Where(s => !have.Contains(s))], [.. stored.Where(s => !want.Contains(s))], cell.SeenOutside, c.SeenOutside));
        }
        return result;
    }

    /// <summary>
    /// Replaces every EnvCell's stab list and seen_outside flag, and every building portal's stab list, with the
    /// computed ones in <paramref name="cellDatPath"/>. The dat is rewritten beside itself, flushed and renamed into
    /// place (<see cref="DatEditor.Commit"/>): if the process dies at any point, the original file is intact.
    /// Returns the number of records changed. <paramref name="entryDate"/> (seconds since 1970) stamps the rewritten
    /// entries instead of now, so the same rewrite gives the same bytes.
    /// </summary>
    public static int Write(string cellDatPath, IEnumerable<LandblockVisibility> computed, uint? entryDate = null, TimeSpan? lockWait = null)
    {
        // The dat's write lock is held from the read of each record to the rename (another writer waits, or this one
        // waits up to lockWait for it), so a change made by another writer meanwhile is never lost.
        using var editor = DatEditor.Open(cellDatPath, lockWait ?? DatWriteLock.DefaultWait);
        editor.FixedDate = entryDate;
        int changed = 0;
        foreach (var block in computed)
        {
            foreach (var c in block.Cells)
            {
                var old = DatRecord.Parse<DatEnvCell>(editor.ReadBytes(c.Cell.Value), c.Cell.Value);
                var stabs = c.StabList.Select(s => s.CellPart).ToArray();
                if (old.VisibleCells.SequenceEqual(stabs) && old.SeenOutside == c.SeenOutside) continue;
                old.VisibleCells = stabs;
                old.SeenOutside = c.SeenOutside;
                editor.Put(old);
                changed++;
            }
            if (block.Doors.Count == 0) continue;
            uint infoId = CellDatIds.LandBlockInfoId((byte)(block.Landblock >> 8), (byte)block.Landblock);
            var info = DatRecord.Parse<LandBlockInfo>(editor.ReadBytes(infoId), infoId);
            bool infoChanged = false;
            foreach (var d in block.Doors)
            {
                var portal = info.Buildings[d.Building].Portals[d.Portal];
                var stabs = d.StabList.Select(s => s.CellPart).ToList();
                if (portal.StabList.SequenceEqual(stabs)) continue;
                portal.StabList = stabs;
                infoChanged = true;
            }
            if (!infoChanged) continue;
            editor.Put(info);
            changed++;
        }
        if (editor.HasChanges) editor.Commit();
        return changed;
    }
}
