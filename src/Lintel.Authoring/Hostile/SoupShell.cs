using System.Numerics;
using Lintel.Dat.Records;
using static Lintel.Authoring.Hostile.FaceGeometry;

namespace Lintel.Authoring.Hostile;

/// <summary>
/// The shell of a <see cref="SoupBuilding"/>: the convex solid of its outside planes each moved the wall thickness
/// outwards (down to the foundation), its faces facing out and cut around the exits, a reveal lining each exit across
/// the wall (the exit's outline moved along its plane's normal, so a leaning door gets a leaning reveal), a pane across
/// each window, and the exits' outer outlines as the shell's portal polygons (PORT nodes carry the building portal index).
/// </summary>
internal static class SoupShell
{
    public static GfxObj Build(uint id, IReadOnlyList<Plane3> outside, IReadOnlyList<SoupOpening> exits, float thickness, float foundationZ, ShellSurfaces surfaces)
    {
        if (outside.Count < 4) throw new ArgumentException("a shell needs the building's outside planes (at least four)");
        var planes = outside.Select(p => new Plane3(p.Normal, p.D - thickness)).Append(new Plane3(Vector3.UnitZ, foundationZ)).ToList();
        var holes = exits.Select(e => (Exit: e, Plane: outside.Select((p, i) => (p, i)).FirstOrDefault(x => e.Polygon.All(v => MathF.Abs(x.p.Distance(v)) < 2e-3f), (default, -1)).i)).ToList();
        foreach (var h in holes)
            if (h.Plane < 0) throw new ArgumentException($"exit '{h.Exit.Name}' is not in one of the building's outside planes");

        var mesh = new Mesh();
        for (int k = 0; k < outside.Count; k++)
        {
            var face = Face(planes, k);
            if (face.Length < 3) continue;
            var outward = -planes[k].Normal;
            var shift = outward * thickness;
            var mine = holes.Where(h => h.Plane == k).Select(h => h.Exit).ToList();
            var f2 = new Frame2(face[0], outward, face[1] - face[0]);
            var outline = Facing(face, outward).Select(f2.To2).ToList();
            var cut = CutHoles(outline, [.. mine.Select(e => (IReadOnlyList<Vector2>)Facing(e.Polygon.Select(v => v + shift), outward).Select(f2.To2).ToList())]);
            short surface = planes[k].Normal.Z < -0.7f ? ShellSurfaces.RoofIndex : ShellSurfaces.WallIndex;
            foreach (var piece in cut)
            {
                var v = piece.Select(f2.To3).ToArray();
                mesh.Drawing.Add(new MeshPolygon(v, surface, Mesh.SingleSided));
                mesh.Physics.Add(new MeshPolygon(v, surface, Mesh.SingleSided));
            }
            foreach (var e in mine)
            {
                var inner = e.Polygon;
                var centre = Centroid(inner);
                for (int i = 0; i < inner.Length; i++)
                {
                    var a = inner[i];
                    var b = inner[(i + 1) % inner.Length];
                    var mid = (a + b) / 2;
                    var into = centre - mid;
                    into -= outward * Vector3.Dot(into, outward);
                    var reveal = new MeshPolygon(Facing([a, b, b + shift, a + shift], into), ShellSurfaces.TrimIndex, Mesh.SingleSided);
                    mesh.Drawing.Add(reveal);
                    mesh.Physics.Add(reveal);
                }
            }
        }
        // T-junctions: every drawn piece gets the corners of the pieces and holes that meet its edges.
        var corners = mesh.Drawing.SelectMany(d => d.Vertices).ToList();
        for (int i = 0; i < mesh.Drawing.Count; i++) mesh.Drawing[i] = mesh.Drawing[i] with { Vertices = WithPointsOnEdges(mesh.Drawing[i].Vertices, corners) };
        // The portal polygons, in building-portal order, on the outer face; windows get a pane.
        foreach (var (exit, plane) in holes)
        {
            var outward = -outside[plane].Normal;
            var outer = Facing(exit.Polygon.Select(v => v + outward * thickness), outward);
            mesh.Portals.Add(new MeshPolygon(outer, ShellSurfaces.WallIndex, Mesh.TwoSided));
            if (!exit.Passable) mesh.Physics.Add(new MeshPolygon(outer, ShellSurfaces.WallIndex, Mesh.SingleSided));
        }

        var a2 = MeshAssembler.Assemble(mesh, 2f);
        var portals = a2.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
        var all = mesh.Drawing.SelectMany(p => p.Vertices).ToList();
        var min = all.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
        var max = all.Aggregate(new Vector3(float.MinValue), Vector3.Max);
        return new GfxObj
        {
            Id = id,
            Flags = GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing,
            Surfaces = [surfaces.Wall, surfaces.Roof, surfaces.Trim],
            Vertices = a2.Vertices,
            PhysicsPolygons = a2.Physics,
            PhysicsBsp = PhysicsBspBuilder.Build(a2.PhysicsBspInput),
            SortCenter = (min + max) / 2,
            Polygons = a2.Drawing,
            DrawingBsp = DrawingBspBuilder.Build(a2.DrawingBspInput, portals),
        };
    }

    /// <summary>Plane k's face of the convex solid: a large square on it, clipped (in doubles) by every other plane (inside: n·p ≥ D).</summary>
    private static Vector3[] Face(List<Plane3> planes, int k)
    {
        var n = D3.From(planes[k].Normal);
        var origin = n * planes[k].D;
        var axis = Math.Abs(n.Z) < 0.9 ? new D3(0, 0, 1) : new D3(1, 0, 0);
        var u = D3.Cross(axis, n);
        u *= 1 / u.Length;
        var w = D3.Cross(n, u);
        const double big = 500;
        var poly = new List<D3> { origin - u * big - w * big, origin + u * big - w * big, origin + u * big + w * big, origin - u * big + w * big };
        for (int j = 0; j < planes.Count && poly.Count >= 3; j++)
            if (j != k) poly = Clip(poly, D3.From(planes[j].Normal), planes[j].D);
        var result = new List<Vector3>();
        foreach (var p in poly)
        {
            var v = new Vector3((float)p.X, (float)p.Y, (float)p.Z);
            if (result.Count == 0 || (result[^1] - v).Length() > Tolerance) result.Add(v);
        }
        if (result.Count > 1 && (result[0] - result[^1]).Length() <= Tolerance) result.RemoveAt(result.Count - 1);
        return [.. result];
    }

    private static List<D3> Clip(List<D3> poly, D3 normal, double d)
    {
        var result = new List<D3>();
        for (int i = 0; i < poly.Count; i++)
        {
            var a = poly[i];
            var b = poly[(i + 1) % poly.Count];
            double da = D3.Dot(normal, a) - d, db = D3.Dot(normal, b) - d;
            if (da >= 0) result.Add(a);
            if ((da >= 0) != (db >= 0)) result.Add(a + (b - a) * (da / (da - db)));
        }
        return result;
    }
}
