namespace Lintel.Authoring;

/// <summary>
/// The cells of one structure and their portals, in one shared (structure) space, for the visibility flow.
/// </summary>
internal sealed class PortalGraph
{
    public PortalGraph(IReadOnlyList<IReadOnlyList<GraphPortal>> cells) => Cells = cells;

    /// <summary>Per cell, its portals in portal-index order.</summary>
    public IReadOnlyList<IReadOnlyList<GraphPortal>> Cells { get; }

    public int Count => Cells.Count;
}

/// <summary>
/// One portal of a cell: its polygon, its plane with the normal pointing away from the owning cell (towards the
/// neighbour), the neighbour (−1 = the outside) and the index of the reciprocal portal there.
/// </summary>
internal sealed record GraphPortal(D3[] Polygon, DPlane Forward, int Neighbour, int NeighbourPortal)
{
    public bool IsExit => Neighbour < 0;
}
