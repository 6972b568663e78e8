using Lintel.Authoring;
using Lintel.Tools.Checks;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Samples;

/// <summary>
/// What `lintel world check` and `lintel pvs --check` say of a world folder, for the worlds tests build: world-check
/// findings, visibility holes (stored stab lists or seen_outside missing what the solver computes), and what a load had
/// to leave out. Empty when the world is clean. An import (its manifest says so) is checked as `world check` checks it:
/// stab-list ids of cells it does not hold are notes, not problems.
/// </summary>
internal static class WorldAudit
{
    public static List<string> Problems(string directory)
    {
        bool import = WorldManifest.TryLoadFrom(directory)?.Import != null;
        var problems = WorldChecker.Check(directory, new WorldCheckOptions { Import = import }).Where(f => !f.IsNote).Select(f => $"world check: {f}").ToList();
        using var source = DatWorldSource.Open(directory);
        var graph = new CellGraph(source);
        foreach (var id in source.LandblockIds())
        {
            if (graph.GetLandblock(id) is not { } block) continue;
            problems.AddRange(block.Faults.Select(f => $"0x{id:X4} load: {f.Kind}: {f.Message}"));
            if (block.EnvCells.Count == 0) continue;
            var seen = LandblockPvs.Solve(block);
            problems.AddRange(seen.Warnings.Select(w => $"pvs 0x{id:X4}: {w}"));
            foreach (var c in StabLists.Compare(block, seen).Where(c => c.HasHole))
                problems.Add($"pvs hole: {c.Cell} misses [{string.Join(" ", c.Missing)}]{(c.ComputedSeenOutside && !c.StoredSeenOutside ? ", seen_outside false where an exit is in sight" : "")}");
        }
        return problems;
    }

    /// <summary>Throws naming every problem when the world is not clean.</summary>
    public static void AssertClean(string directory)
    {
        var problems = Problems(directory);
        if (problems.Count > 0) throw new InvalidOperationException($"{directory} is not clean ({problems.Count}):\n  " + string.Join("\n  ", problems.Take(40)));
    }
}
