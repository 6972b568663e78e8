using System.Numerics;

namespace Lintel.Authoring;

/// <summary>
/// A portal of a <see cref="PvsCell"/>, in the space all the solver's cells share (a landblock, a structure).
/// </summary>
/// <param name="Polygon">The portal polygon, any number of vertices, wound counter-clockwise around a normal that points away
/// from the owning cell (towards the neighbour). A non-convex polygon is treated as its convex hull (conservative).</param>
/// <param name="Neighbour">Index of the cell on the other side, or −1 for an exit to the outside.</param>
/// <param name="NeighbourPortal">Index of the reciprocal portal in the neighbour, or −1 when unknown (an exit has none).</param>
public sealed record PvsPortal(IReadOnlyList<Vector3> Polygon, int Neighbour, int NeighbourPortal = -1)
{
    public bool IsExit => Neighbour < 0;
}

/// <summary>A cell for the PVS solver, convex or concave: its portals in portal-index order.</summary>
public sealed record PvsCell(IReadOnlyList<PvsPortal> Portals);

/// <summary>The solver's working form of the cells: portal windings in doubles, convex, with their forward planes.</summary>
internal sealed class PortalGraph
{
    public PortalGraph(IReadOnlyList<IReadOnlyList<GraphPortal>> cells) => Cells = cells;

    /// <summary>Per cell, its portals in portal-index order.</summary>
    public IReadOnlyList<IReadOnlyList<GraphPortal>> Cells { get; }

    public int Count => Cells.Count;

    /// <summary>Validates the cells and converts them (portal polygons to their convex hulls, planes from the windings).</summary>
    public static PortalGraph From(IReadOnlyList<PvsCell> cells)
    {
        ArgumentNullException.ThrowIfNull(cells);
        var result = new List<IReadOnlyList<GraphPortal>>(cells.Count);
        for (int c = 0; c < cells.Count; c++)
        {
            var cell = cells[c] ?? throw new ArgumentException($"cell {c} is null");
            var portals = new List<GraphPortal>(cell.Portals.Count);
            for (int i = 0; i < cell.Portals.Count; i++)
            {
                var p = cell.Portals[i];
                string what = $"cell {c} portal {i}";
                if (p.Neighbour < -1 || p.Neighbour >= cells.Count) throw new ArgumentException($"{what} leads to cell {p.Neighbour}; there are {cells.Count} cells (−1 = outside)");
                if (p.Neighbour == c) throw new ArgumentException($"{what} leads back into its own cell");
                if (!p.IsExit && (p.NeighbourPortal < -1 || p.NeighbourPortal >= cells[p.Neighbour].Portals.Count))
                    throw new ArgumentException($"{what}: the neighbour has no portal {p.NeighbourPortal}");
                var (polygon, forward) = Winding.ConvexPortal(p.Polygon, what);
                portals.Add(new GraphPortal(polygon, forward, p.Neighbour, p.IsExit ? -1 : p.NeighbourPortal));
            }
            result.Add(portals);
        }
        return new PortalGraph(result);
    }
}

/// <summary>
/// One portal of a cell: its (convex) polygon, its plane with the normal pointing away from the owning cell (towards
/// the neighbour), the neighbour (−1 = the outside) and the index of the reciprocal portal there (−1 unknown).
/// </summary>
internal sealed record GraphPortal(D3[] Polygon, DPlane Forward, int Neighbour, int NeighbourPortal)
{
    public bool IsExit => Neighbour < 0;

    /// <summary>A sphere holding the polygon (centre of its vertices, the farthest vertex), for quick rejections.</summary>
    public D3 Center { get; } = Average(Polygon);

    public double Radius { get; } = Polygon.Max(v => (v - Average(Polygon)).Length) + 1e-9;

    /// <summary>The largest absolute coordinate of the polygon: what the float roundoff of its vertices scales with.</summary>
    public double Magnitude { get; } = Polygon.Max(v => Math.Max(Math.Abs(v.X), Math.Max(Math.Abs(v.Y), Math.Abs(v.Z))));

    private static D3 Average(D3[] p)
    {
        var c = new D3(0, 0, 0);
        foreach (var v in p) c += v;
        return c * (1.0 / p.Length);
    }
}
