using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Authoring;

/// <summary>The computed visibility of one EnvCell: its stab list (full ids, ascending, itself excluded) and seen_outside.</summary>
public sealed record CellVisibility(CellId Cell, IReadOnlyList<CellId> StabList, bool SeenOutside, bool Exhausted);

/// <summary>The computed visibility through one building portal: the cells seen from outside through it (the cell behind it included).</summary>
public sealed record DoorVisibility(int Building, int Portal, IReadOnlyList<CellId> StabList);

/// <summary>What <see cref="LandblockPvs.Solve"/> found for a landblock's EnvCells and building doors, and what it had to assume.</summary>
public sealed record LandblockVisibility(ushort Landblock, IReadOnlyList<CellVisibility> Cells, IReadOnlyList<DoorVisibility> Doors, IReadOnlyList<string> Warnings);

/// <summary>
/// Runs <see cref="PvsSolver"/> over a loaded landblock's EnvCells: every cell's portal polygons in landblock space,
/// oriented by the client's <c>portal_side</c> (true: the neighbour lies on the polygon's front). A portal naming a cell the landblock does not hold cannot be seen
/// through (nothing is known beyond it); each such portal is reported in <see cref="LandblockVisibility.Warnings"/>.
/// </summary>
public static class LandblockPvs
{
    public static LandblockVisibility Solve(Landblock block, PvsOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(block);
        var cells = block.EnvCells.OrderBy(c => c.Id.Value).ToList();
        var index = new Dictionary<CellId, int>(cells.Count);
        for (int i = 0; i < cells.Count; i++) index[cells[i].Id] = i;
        var warnings = new List<string>();
        var pvsCells = new List<PvsCell>(cells.Count);
        foreach (var cell in cells)
        {
            var portals = new List<PvsPortal>(cell.Portals.Count);
            for (int i = 0; i < cell.Portals.Count; i++)
            {
                var p = cell.Portals[i];
                var local = cell.Structure.PortalPolygons[p.PolygonIndex].Vertices;
                var polygon = local.Select(cell.Frame.LocalToGlobal).ToArray();
                if (!p.PortalSide) Array.Reverse(polygon); // the solver wants the normal pointing at the neighbour
                int neighbour = -1, back = -1;
                if (!p.ExitsToOutside)
                {
                    if (!index.TryGetValue(p.OtherCell, out neighbour))
                    {
                        warnings.Add($"{cell.Id} portal {i} leads to {p.OtherCell}, which the landblock does not hold: treated as closed");
                        continue;
                    }
                    back = p.OtherPortalIndex < cells[neighbour].Portals.Count && cells[neighbour].Portals[p.OtherPortalIndex].OtherCell == cell.Id ? p.OtherPortalIndex : -1;
                }
                portals.Add(new PvsPortal(polygon, neighbour, back));
            }
            pvsCells.Add(new PvsCell(portals));
        }
        // Indices into the solver's portal lists skip the closed portals: remap the reciprocal indices.
        pvsCells = Remap(cells, pvsCells, index);

        var solver = new PvsSolver(pvsCells, options);
        var results = solver.FromEveryCell();
        var computed = new List<CellVisibility>(cells.Count);
        for (int i = 0; i < cells.Count; i++)
            computed.Add(new CellVisibility(cells[i].Id, [.. results[i].Visible.Select(k => cells[k].Id)], results[i].SeesOutside, results[i].Exhausted));

        var doors = new List<DoorVisibility>();
        foreach (var b in block.Buildings)
        {
            for (int d = 0; d < b.Portals.Count; d++)
            {
                var door = b.Portals[d];
                if (!index.TryGetValue(door.OtherCell, out int c))
                {
                    warnings.Add($"building {b.Index} portal {d} leads into {door.OtherCell}, which the landblock does not hold");
                    continue;
                }
                int exit = SolverPortalIndex(cells[c], door.OtherPortalIndex, index);
                if (exit < 0 || !cells[c].Portals[door.OtherPortalIndex].ExitsToOutside)
                {
                    warnings.Add($"building {b.Index} portal {d} names portal {door.OtherPortalIndex} of {door.OtherCell}, which is not an exit");
                    continue;
                }
                doors.Add(new DoorVisibility(b.Index, d, [.. solver.ThroughExit(c, exit).Visible.Select(k => cells[k].Id)]));
            }
        }
        return new LandblockVisibility(block.Id, computed, doors, warnings);
    }

    // The solver's portal index of cell portal `portal` (closed portals are left out), or −1 if it was left out.
    private static int SolverPortalIndex(EnvCell cell, int portal, Dictionary<CellId, int> index)
    {
        if (portal >= cell.Portals.Count) return -1;
        int k = 0;
        for (int i = 0; i < portal; i++)
            if (Kept(cell.Portals[i], index)) k++;
        return Kept(cell.Portals[portal], index) ? k : -1;
    }

    private static bool Kept(EnvCellPortal p, Dictionary<CellId, int> index) => p.ExitsToOutside || index.ContainsKey(p.OtherCell);

    private static List<PvsCell> Remap(List<EnvCell> cells, List<PvsCell> pvs, Dictionary<CellId, int> index)
    {
        var result = new List<PvsCell>(pvs.Count);
        for (int c = 0; c < pvs.Count; c++)
        {
            var portals = pvs[c].Portals.Select(p => p.IsExit || p.NeighbourPortal < 0 ? p : p with { NeighbourPortal = SolverPortalIndex(cells[p.Neighbour], p.NeighbourPortal, index) }).ToList();
            result.Add(pvs[c] with { Portals = portals });
        }
        return result;
    }
}
