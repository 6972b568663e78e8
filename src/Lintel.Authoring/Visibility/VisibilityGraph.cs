namespace Lintel.Authoring;

/// <summary>Builds the portal graph of a structure's rooms in structure space.</summary>
internal static class VisibilityGraph
{
    public static PortalGraph From(IReadOnlyList<Room> rooms)
    {
        var cells = new List<IReadOnlyList<GraphPortal>>(rooms.Count);
        foreach (var room in rooms)
        {
            var portals = new List<GraphPortal>(room.Portals.Count);
            foreach (var p in room.Portals)
            {
                float plane = room.PlaneOf(p.Face);
                var polygon = p.Rect.Corners().Select(c => D3.From(p.Face.Point(plane, c.X, c.Y))).ToArray();
                var forward = DPlane.FromPointNormal(polygon[0], D3.From(p.Face.Outward()));
                portals.Add(new GraphPortal(polygon, forward, p.OtherRoom, p.IsExit ? -1 : p.OtherPortal));
            }
            cells.Add(portals);
        }
        return new PortalGraph(cells);
    }
}
