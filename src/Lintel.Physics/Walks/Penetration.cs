using System.Numerics;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;
using Lintel.World.Terrain;

namespace Lintel.Physics.Walks;

/// <summary>
/// Measures how deep a body's spheres sit inside geometry: for every physics polygon of the cells around it
/// (its cell and its static objects, that cell's stab list, the land cells under it and their buildings) whose contact disk overlaps
/// a sphere, r − |distance to the plane|; for terrain, how far sphere 0's lowest point is below the triangle
/// under it (retail corrects terrain vertically at that point). A test-and-tool measure, not used by the sweep.
/// </summary>
public static class Penetration
{
    public static float Measure(CellGraph graph, PhysicsBody body)
    {
        var pos = body.Position;
        float worst = 0;
        Span<Sphere> spheres = stackalloc Sphere[2];
        int n = Math.Min(2, body.Shape.Spheres.Length);
        for (int i = 0; i < n; i++)
            spheres[i] = new Sphere(pos.Frame.LocalToGlobal(body.Shape.Spheres[i].Center), body.Shape.Spheres[i].Radius);

        void Polygons(PhysicsBsp bsp, AFrame frame, CellId frameCell, Span<Sphere> s, float scale = 1)
        {
            var off = LandDefs.GetBlockOffset(pos.Cell, frameCell);
            for (int k = 0; k < s.Length; k++)
            {
                var local = new Sphere(frame.GlobalToLocal(s[k].Center - off) / scale, s[k].Radius / scale);
                foreach (var poly in bsp.Polygons)
                {
                    float d = MathF.Abs(poly.Plane.Distance(local.Center));
                    if (d >= local.Radius - Geometry.Epsilon) continue;
                    if (!poly.PolygonHitsSpherePrecise(local, out _)) continue;
                    worst = MathF.Max(worst, (local.Radius - d) * scale);
                }
            }
        }

        var cells = new List<ObjCell>();
        var here = graph.GetVisible(pos.Cell);
        if (here != null) cells.Add(here);
        if (here is EnvCell env)
            foreach (var id in env.StabList)
                if (graph.GetEnvCell(id) is { } other) cells.Add(other);
        var outsideId = pos.Cell;
        var origin = pos.Frame.Origin;
        if (LandDefs.AdjustToOutside(ref outsideId, ref origin) && graph.GetLandCell(outsideId) is { } land && !cells.Contains(land)) cells.Add(land);

        foreach (var cell in cells)
        {
            switch (cell)
            {
                case EnvCell e:
                    Polygons(e.Structure.PhysicsBsp, e.Frame, e.Id, spheres[..n]);
                    foreach (var part in e.StaticParts) Polygons(part.Bsp, part.Frame, e.Id, spheres[..n], part.Scale);
                    break;
                case LandCell l:
                    {
                        var low = spheres[0].Center - new Vector3(0, 0, spheres[0].Radius) - LandDefs.GetBlockOffset(pos.Cell, l.Id);
                        TerrainTriangle? tri = l.First.PointInPoly2D(low.X, low.Y) ? l.First : l.Second.PointInPoly2D(low.X, low.Y) ? l.Second : null;
                        // Only when the body stands outdoors: indoors (a cellar) the terrain lies above and is not collided.
                        if (tri is { } t && pos.Cell.IsOutdoor) worst = MathF.Max(worst, -t.Plane.Distance(low) * t.Plane.Normal.Z);
                        if (l.Building is { Model.PhysicsBsp: { } shell } b) Polygons(shell, b.ShellFrame, l.Id, spheres[..n], b.Model.Scale);
                        foreach (var part in l.StaticParts) Polygons(part.Bsp, part.Frame, l.Id, spheres[..n], part.Scale);
                        break;
                    }
            }
        }
        return worst;
    }
}
