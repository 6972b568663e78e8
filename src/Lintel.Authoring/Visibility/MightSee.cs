namespace Lintel.Authoring;

/// <summary>
/// A coarse bound per portal (Quake vis's "might see"): the cells, and whether an exit, reachable from a portal's
/// far side through portals lying at least partly in front of that portal's plane. Every line through the portal
/// only meets portals in front of its plane, so what a chain can still reveal lies in the intersection of the
/// bounds of the portals it crossed; when that holds nothing unseen, the chain is not followed further.
/// </summary>
internal sealed class MightSee
{
    private readonly CellBits[][] _cells;
    private readonly bool[][] _exit;

    public MightSee(PortalGraph graph, double slack)
    {
        _cells = new CellBits[graph.Count][];
        _exit = new bool[graph.Count][];
        // Each cell's floods are independent; small structures are not worth the threads.
        var parallel = new ParallelOptions { MaxDegreeOfParallelism = graph.Count >= 64 ? -1 : 1 };
        Parallel.For(0, graph.Count, parallel, c =>
        {
            var portals = graph.Cells[c];
            _cells[c] = new CellBits[portals.Count];
            _exit[c] = new bool[portals.Count];
            for (int i = 0; i < portals.Count; i++)
                if (!portals[i].IsExit) (_cells[c][i], _exit[c][i]) = Flood(graph, portals[i], slack);
        });
    }

    /// <summary>What may be seen through portal <paramref name="portal"/> of <paramref name="cell"/> (not an exit).</summary>
    public CellBits Cells(int cell, int portal) => _cells[cell][portal];

    public bool Exit(int cell, int portal) => _exit[cell][portal];

    private static (CellBits Cells, bool Exit) Flood(PortalGraph graph, GraphPortal through, double slack)
    {
        var seen = new CellBits(graph.Count);
        bool exit = false;
        var stack = new Stack<int>();
        seen.Add(through.Neighbour);
        stack.Push(through.Neighbour);
        while (stack.Count > 0)
        {
            foreach (var q in graph.Cells[stack.Pop()])
            {
                if (!InFront(q.Polygon, through.Forward, slack)) continue;
                if (q.IsExit) exit = true;
                else if (!seen.Contains(q.Neighbour))
                {
                    seen.Add(q.Neighbour);
                    stack.Push(q.Neighbour);
                }
            }
        }
        return (seen, exit);
    }

    private static bool InFront(D3[] polygon, DPlane plane, double slack)
    {
        foreach (var p in polygon)
            if (plane.Distance(p) > slack) return true;
        return false;
    }
}
