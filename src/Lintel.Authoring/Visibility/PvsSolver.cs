namespace Lintel.Authoring;

/// <summary>Tuning of <see cref="PvsSolver"/>; both limits only ever widen an answer (it stays a superset).</summary>
/// <param name="Budget">Chain steps one source cell may take before its answer falls back to every cell reachable from it.</param>
/// <param name="MaxDepth">Portals a chain may cross before everything reachable beyond it is taken.</param>
public sealed record PvsOptions(int Budget = 200_000, int MaxDepth = 128);

/// <summary>What one cell (or one building door, seen from outside) can see.</summary>
/// <param name="Visible">Indices of the visible cells, ascending (a source cell is not listed; a door's cell is).</param>
/// <param name="SeesOutside">Some line of sight leaves through an exit (the cell's <c>seen_outside</c>).</param>
/// <param name="Exhausted">The flow ran over <see cref="PvsOptions.Budget"/> and fell back to everything reachable.</param>
public sealed record PvsResult(IReadOnlyList<int> Visible, bool SeesOutside, bool Exhausted);

/// <summary>
/// The stab-list (potentially visible set) solver for any cells joined by portals — convex or concave cells, portals
/// of any vertex count. Conservative: every cell some eye inside a cell can see through some chain of portals is
/// listed. A line of sight from a cell leaves through one of its portals P₁ and then crosses portals P₂ … Pₖ in
/// order, so Pₖ₊₁ must (a) lie in front of the planes of the portals already crossed (a line crosses a plane once),
/// (b) not lead back into a cell of the chain, and (c) lie inside the anti-penumbra of the source
/// portal and the current (clipped) portal: the separating planes through a vertex of one and an edge of the other
/// bound every line through both. The source portal is narrowed the same way backwards. Walls are not occluders
/// (only portals bound sight), which is what keeps the answer a superset — and what makes (b) safe for concave cells
/// too: a line that leaves a cell X and re-enters it later also stabs the shorter sequence that goes from X's first
/// entry straight to its last exit, which is a chain the flow does follow, so skipping re-entries loses no cell. Tight: a cell is listed only if a chain of
/// clipped portals reaches it. A chain is not followed when Quake's "might see" bound (cells reachable through
/// portals in front of the portal's plane) holds nothing unseen; a flow over <see cref="PvsOptions.Budget"/> falls
/// back to everything reachable, a chain deeper than <see cref="PvsOptions.MaxDepth"/> to everything reachable
/// beyond it. Deterministic: the same cells give the same answers, on any thread and in any order.
/// </summary>
public sealed class PvsSolver
{
    /// <summary>Slack in metres: clipping keeps points this far behind a plane.</summary>
    private const double Slack = 1e-6;

    /// <summary>How many of the most recent crossed planes are re-tested (plus the first); the separators do the rest.</summary>
    private const int RecentPlanes = 8;

    /// <summary>
    /// A portal within this many float unit roundoffs (2⁻²⁴) of its coordinates' magnitude of a crossed portal's plane
    /// lies in that plane (see <see cref="Flow.CoplanarTolerance"/>).
    /// </summary>
    private const double CoplanarRoundoffs = 64;

    private readonly PortalGraph _graph;
    private readonly int _budget;
    private readonly int _maxDepth;
    private readonly MightSee _might;

    /// <summary>Prepares the cells (throws <see cref="ArgumentException"/> for a bad portal or neighbour index).</summary>
    public PvsSolver(IReadOnlyList<PvsCell> cells, PvsOptions? options = null)
    {
        options ??= new PvsOptions();
        if (options.Budget < 1 || options.MaxDepth < 1) throw new ArgumentOutOfRangeException(nameof(options), "Budget and MaxDepth must be at least 1");
        _graph = PortalGraph.From(cells);
        _budget = options.Budget;
        _maxDepth = options.MaxDepth;
        _might = new MightSee(_graph, Slack);
    }

    public int CellCount => _graph.Count;

    /// <summary>Every cell's answer, index by index (computed in parallel; the answers do not depend on it).</summary>
    public PvsResult[] FromEveryCell()
    {
        var results = new PvsResult[_graph.Count];
        Parallel.For(0, results.Length, c => results[c] = FromCell(c));
        return results;
    }

    /// <summary>The cells another cell can see through chains of portals (itself excluded) and whether it sees an exit.</summary>
    public PvsResult FromCell(int source)
    {
        if ((uint)source >= (uint)_graph.Count) throw new ArgumentOutOfRangeException(nameof(source), $"cell {source}: there are {_graph.Count} cells");
        var flow = new Flow(this, source);
        var portals = _graph.Cells[source];
        for (int i = 0; i < portals.Count; i++)
        {
            var p = portals[i];
            if (p.IsExit) flow.SeesOutside = true;
            else flow.Enter(p.Neighbour, p.NeighbourPortal, p.Polygon, p.Polygon, p.Forward, p.Magnitude, _might.Cells(source, i), _might.Exit(source, i));
        }
        return flow.Finish();
    }

    /// <summary>The cells seen from outside through exit <paramref name="exitIndex"/> of <paramref name="cell"/> (the cell included).</summary>
    public PvsResult ThroughExit(int cell, int exitIndex)
    {
        if ((uint)cell >= (uint)_graph.Count) throw new ArgumentOutOfRangeException(nameof(cell), $"cell {cell}: there are {_graph.Count} cells");
        if ((uint)exitIndex >= (uint)_graph.Cells[cell].Count) throw new ArgumentOutOfRangeException(nameof(exitIndex), $"cell {cell} has no portal {exitIndex}");
        var exit = _graph.Cells[cell][exitIndex];
        if (!exit.IsExit) throw new ArgumentException($"cell {cell} portal {exitIndex} is not an exit", nameof(exitIndex));
        var flow = new Flow(this, -1);
        flow.Enter(cell, exitIndex, exit.Polygon, exit.Polygon, exit.Forward.Flip(), exit.Magnitude, CellBits.All(_graph.Count), true);
        return flow.Finish();
    }

    /// <summary>One flow from a source cell (or from outside): the chain being followed and what it has found.</summary>
    private sealed class Flow
    {
        private readonly PvsSolver _solver;
        private readonly int _source;
        private readonly bool[] _onPath;
        private readonly CellBits _seen;
        private readonly List<DPlane> _planes = [];
        private readonly List<double> _planeTolerances = [];
        private int _steps;

        public Flow(PvsSolver solver, int source)
        {
            _solver = solver;
            _source = source;
            _onPath = new bool[solver._graph.Count];
            _seen = new CellBits(solver._graph.Count);
            if (source >= 0)
            {
                _onPath[source] = true;
                _seen.Add(source);
            }
        }

        public SortedSet<int> Visible { get; } = [];
        public bool SeesOutside { get; set; }
        public bool Exhausted { get; private set; }

        private void See(int cell)
        {
            if (cell == _source) return;
            Visible.Add(cell);
            _seen.Add(cell);
        }

        /// <summary>
        /// Marks <paramref name="cell"/> visible and follows the chain on through its other portals.
        /// <paramref name="might"/> / <paramref name="mightExit"/>: what the chain so far can still reveal.
        /// </summary>
        public void Enter(int cell, int enteredBy, D3[] source, D3[] pass, DPlane crossed, double crossedMagnitude, CellBits might, bool mightExit)
        {
            if (Exhausted) return;
            See(cell);
            if (!might.HasAnyNotIn(_seen) && !(mightExit && !SeesOutside)) return;
            if (++_steps > _solver._budget)
            {
                Exhausted = true;
                return;
            }
            if (_planes.Count >= _solver._maxDepth)
            {
                Reachable([cell], _onPath);
                return;
            }
            _onPath[cell] = true;
            _planes.Add(crossed);
            _planeTolerances.Add(CoplanarTolerance(crossedMagnitude));
            var portals = _solver._graph.Cells[cell];
            var separators = ReferenceEquals(source, pass) ? [] : Winding.Separators(source, pass, Slack);
            for (int i = 0; i < portals.Count && !Exhausted; i++)
            {
                var q = portals[i];
                if (i == enteredBy || (!q.IsExit && _onPath[q.Neighbour])) continue;
                if (q.IsExit ? SeesOutside || !mightExit : !might.Contains(q.Neighbour)) continue;
                CellBits? next = null;
                if (!q.IsExit && _seen.Contains(q.Neighbour))
                {
                    // Already seen: only worth the clipping if the chain could reveal something new beyond.
                    next = might.And(_solver._might.Cells(cell, i));
                    if (!next.HasAnyNotIn(_seen) && !(mightExit && _solver._might.Exit(cell, i) && !SeesOutside)) continue;
                }
                var target = ClipToChain(q, separators);
                if (target.Length == 0) continue;
                if (q.IsExit)
                {
                    SeesOutside = true;
                    continue;
                }
                var narrowed = source;
                foreach (var s in Winding.Separators(target, pass, Slack))
                {
                    var n = Winding.ClipFront(narrowed, s, Slack);
                    if (n.Length == 0) break;
                    narrowed = n;
                }
                var m = _solver._might;
                Enter(q.Neighbour, q.NeighbourPortal, narrowed, target, q.Forward, q.Magnitude, next ?? might.And(m.Cells(cell, i)), mightExit && m.Exit(cell, i));
            }
            _planes.RemoveAt(_planes.Count - 1);
            _planeTolerances.RemoveAt(_planeTolerances.Count - 1);
            _onPath[cell] = false;
        }

        /// <summary>
        /// How far in front of a crossed portal's plane a portal may reach and still lie in it. A line crosses a plane
        /// once, so a portal in the plane of one it already crossed cannot be reached (the walls around both block the
        /// lines lying in it). Portal vertices are floats in the cells' shared space — each cell's own local vertices
        /// moved by its own frame — so two polygons of one authored plane (two doors in one wall) disagree by a few
        /// roundoffs of their coordinates' magnitude, tilted further by the plane's normal estimated from short edges:
        /// 15 µm at 60 m in the sample mansion, turned 195°. Without this tolerance those slivers passed as lines of sight.
        /// </summary>
        internal static double CoplanarTolerance(double magnitude) => Slack + CoplanarRoundoffs * Math.ScaleB(1, -24) * magnitude;

        private D3[] ClipToChain(GraphPortal portal, List<DPlane> separators)
        {
            // Most candidates lie wholly behind some plane: the portal's bounding sphere says so without clipping.
            if (InPlaneOrBehind(portal, 0)) return [];
            for (int k = Math.Max(1, _planes.Count - RecentPlanes); k < _planes.Count; k++)
                if (InPlaneOrBehind(portal, k)) return [];
            foreach (var s in separators)
                if (Behind(portal, s)) return [];
            var polygon = portal.Polygon;
            var t = Winding.ClipFront(polygon, _planes[0], Slack);
            for (int k = Math.Max(1, _planes.Count - RecentPlanes); k < _planes.Count && t.Length > 0; k++)
                t = Winding.ClipFront(t, _planes[k], Slack);
            foreach (var s in separators)
            {
                if (t.Length == 0) break;
                t = Winding.ClipFront(t, s, Slack);
            }
            return t;
        }

        // Nothing of the portal lies more than the slack in front of the plane (ClipFront would return nothing).
        private static bool Behind(GraphPortal portal, DPlane plane) => plane.Distance(portal.Center) + portal.Radius <= Slack;

        // The portal lies behind crossed plane k, or in it (within the coplanar tolerance of the larger magnitude).
        private bool InPlaneOrBehind(GraphPortal portal, int k)
        {
            var plane = _planes[k];
            if (Behind(portal, plane)) return true;
            double tolerance = Math.Max(_planeTolerances[k], CoplanarTolerance(portal.Magnitude));
            if (plane.Distance(portal.Center) - portal.Radius > tolerance) return false;
            foreach (var v in portal.Polygon)
                if (plane.Distance(v) > tolerance) return false;
            return true;
        }

        public PvsResult Finish()
        {
            if (Exhausted) Reachable(Visible.Append(_source).Where(c => c >= 0), new bool[_onPath.Length]);
            return new PvsResult([.. Visible], SeesOutside, Exhausted);
        }

        // The conservative fallback: every cell connected to the starts without passing a blocked cell, and any exit among them.
        private void Reachable(IEnumerable<int> starts, bool[] blocked)
        {
            var graph = _solver._graph;
            var reached = new bool[graph.Count];
            var queue = new Queue<int>();
            foreach (int c in starts)
            {
                reached[c] = true;
                queue.Enqueue(c);
            }
            while (queue.Count > 0)
            {
                int c = queue.Dequeue();
                See(c);
                foreach (var p in graph.Cells[c])
                {
                    if (p.IsExit) SeesOutside = true;
                    else if (!reached[p.Neighbour] && !blocked[p.Neighbour])
                    {
                        reached[p.Neighbour] = true;
                        queue.Enqueue(p.Neighbour);
                    }
                }
            }
        }
    }
}
