using System.Numerics;
using Lintel.World.Cells;

namespace Lintel.Samples;

/// <summary>
/// A loaded landblock's EnvCells as <see cref="PolygonRays"/>: every drawing polygon of every cell in landblock space,
/// a wall unless it is one of the cell's portal polygons (then the cell behind it, or the outside). What a ray reaches
/// through them is what some eye really sees; the stab lists must hold it.
/// </summary>
internal static class LandblockRays
{
    public static (PolygonRays Rays, List<EnvCell> Order) Of(Landblock block)
    {
        var cells = block.EnvCells.OrderBy(c => c.Id).ToList();
        var index = cells.Select((c, i) => (c.Id, i)).ToDictionary(x => x.Id, x => x.i);
        var faces = new List<IReadOnlyList<PolygonRays.Face>>();
        foreach (var cell in cells)
        {
            var cs = cell.Structure.Source;
            var portalBehind = new Dictionary<ushort, int>();
            foreach (var p in cell.Portals)
                portalBehind[cell.Structure.PortalPolygons[p.PolygonIndex].PolygonId] = p.ExitsToOutside ? PolygonRays.Outside : index.TryGetValue(p.OtherCell, out int other) ? other : PolygonRays.Wall;
            var list = new List<PolygonRays.Face>();
            foreach (var poly in cs.Polygons)
            {
                var v = poly.VertexIds.Select(id => cell.Frame.LocalToGlobal(cs.Vertices.Find(id)!.Value.Position)).ToArray();
                list.Add(new PolygonRays.Face(v, portalBehind.TryGetValue(poly.Id, out var behind) ? behind : PolygonRays.Wall));
            }
            faces.Add(list);
        }
        return (new PolygonRays(faces), cells);
    }

    /// <summary>A cell's portal polygons in landblock space.</summary>
    public static IEnumerable<Vector3[]> PortalPolygons(EnvCell cell) =>
        cell.Portals.Select(p => cell.Structure.PortalPolygons[p.PolygonIndex].Vertices.Select(cell.Frame.LocalToGlobal).ToArray());

    /// <summary>A random point inside a cell (and no other of <paramref name="cells"/>), from its vertices' bounding box, or null after 200 tries.</summary>
    public static Vector3? RandomEye(EnvCell cell, IReadOnlyList<EnvCell> cells, Random rng)
    {
        var verts = cell.Structure.Source.Vertices.Vertices.Select(v => cell.Frame.LocalToGlobal(v.Position)).ToArray();
        var min = verts.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
        var max = verts.Aggregate(new Vector3(float.MinValue), Vector3.Max);
        for (int i = 0; i < 200; i++)
        {
            var eye = min + (max - min) * new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle());
            if (cell.PointInCell(eye) && !cells.Any(o => o != cell && o.PointInCell(eye))) return eye;
        }
        return null;
    }
}
