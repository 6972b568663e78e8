using System.Numerics;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;
using Lintel.World.Terrain;

namespace Lintel.Scenarios;

/// <summary>
/// Measures how deep a body's spheres sit inside geometry: for every physics polygon of the cells around it
/// (its cell and its static objects, that cell's stab list, the land cells under it and, outdoors, their buildings) whose contact disk overlaps
/// a sphere, r − the distance from the centre to the polygon (to its plane over the face, to its nearest edge past it); for terrain, how far sphere 0's lowest point is below the triangle
/// under it (retail corrects terrain vertically at that point); for the sphere and cylinder shapes of static
/// objects without a physics BSP, how far a sphere reaches into the solid shape. A test-and-tool measure, not used
/// by the sweep.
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
                    // How far the sphere overlaps the polygon itself: past an edge, the distance is to that edge, not the plane.
                    float reach = Soak.CellCrossing.PointPolygonDistance(local.Center, poly.Vertices, poly.Plane);
                    worst = MathF.Max(worst, (local.Radius - reach) * scale);
                }
            }
        }

        void Shapes(IReadOnlyList<StaticShape> shapes, CellId frameCell, Span<Sphere> s)
        {
            var off = LandDefs.GetBlockOffset(pos.Cell, frameCell);
            foreach (var shape in shapes)
                for (int k = 0; k < s.Length; k++)
                    worst = MathF.Max(worst, ShapeDepth(shape, new Sphere(s[k].Center - off, s[k].Radius)));
        }

        var cells = new List<ObjCell>();
        var here = graph.GetVisible(pos.Cell);
        if (here != null) cells.Add(here);
        if (here is EnvCell env)
            foreach (var id in env.StabList)
                if (graph.TryGetEnvCell(id, out var other)) cells.Add(other);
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
                    Shapes(e.StaticShapes, e.Id, spheres[..n]);
                    break;
                case LandCell l:
                    {
                        var low = spheres[0].Center - new Vector3(0, 0, spheres[0].Radius) - LandDefs.GetBlockOffset(pos.Cell, l.Id);
                        TerrainTriangle? tri = l.First.PointInPoly2D(low.X, low.Y) ? l.First : l.Second.PointInPoly2D(low.X, low.Y) ? l.Second : null;
                        // Only when the body stands outdoors: indoors (a cellar) the terrain lies above and is not collided.
                        // Water lets the foot sink by its depth: only what lies deeper than that is penetration.
                        if (tri is { } t && pos.Cell.IsOutdoor) worst = MathF.Max(worst, -t.Plane.Distance(low) * t.Plane.Normal.Z - l.Water.DepthAt(low.X, low.Y));
                        // The shell likewise: an interior mover's cell array never holds land cells (the stab-list prune), so
                        // indoors the shell is not collided — a real shell's underside spans the floor a cellar hatch cuts through.
                        if (l.Building is { Model.PhysicsBsp: { } shell } b && pos.Cell.IsOutdoor) Polygons(shell, b.ShellFrame, l.Id, spheres[..n], b.Model.Scale);
                        foreach (var part in l.StaticParts) Polygons(part.Bsp, part.Frame, l.Id, spheres[..n], part.Scale);
                        Shapes(l.StaticShapes, l.Id, spheres[..n]);
                        break;
                    }
            }
        }
        return worst;
    }

    /// <summary>
    /// How far <paramref name="s"/> (in the shape's landblock frame) reaches into a placed shape: sphere–sphere, or
    /// sphere–solid vertical cylinder (from outside, the radius less the distance to the nearest point of the
    /// cylinder; from inside, the radius plus the distance to the nearest face). Zero or less when apart.
    /// </summary>
    public static float ShapeDepth(StaticShape shape, Sphere s)
    {
        var c = shape.PlacedCenter;
        float r = shape.PlacedRadius;
        if (shape.Kind == StaticShapeKind.Sphere) return s.Radius + r - Vector3.Distance(s.Center, c);
        float h = shape.PlacedHeight;
        var d = s.Center - c;
        float across = MathF.Sqrt(d.X * d.X + d.Y * d.Y);
        if (across <= r && d.Z >= 0 && d.Z <= h) return s.Radius + MathF.Min(r - across, MathF.Min(d.Z, h - d.Z));
        float outR = MathF.Max(0, across - r), outZ = d.Z < 0 ? -d.Z : MathF.Max(0, d.Z - h);
        return s.Radius - MathF.Sqrt(outR * outR + outZ * outZ);
    }
}
