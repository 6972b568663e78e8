namespace Lintel.Authoring;

/// <summary>Builds the PVS cells of a structure's rooms in structure space.</summary>
internal static class VisibilityGraph
{
    public static List<PvsCell> From(IReadOnlyList<Room> rooms)
    {
        var cells = new List<PvsCell>(rooms.Count);
        foreach (var room in rooms)
        {
            var portals = new List<PvsPortal>(room.Portals.Count);
            foreach (var p in room.Portals)
            {
                float plane = room.PlaneOf(p.Face);
                var polygon = Mesh.Facing([.. p.Rect.Corners().Select(c => p.Face.Point(plane, c.X, c.Y))], p.Face.Outward());
                portals.Add(new PvsPortal(polygon, p.IsExit ? -1 : p.OtherRoom, p.IsExit ? -1 : p.OtherPortal));
            }
            cells.Add(new PvsCell(portals));
        }
        return cells;
    }
}
