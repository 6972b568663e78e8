using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Free-standing props for static objects, scenery and body parts (pillars, rocks, tree trunks and crowns, limbs):
/// convex GfxObjs with a drawing BSP and, when they collide, physics polygons and a physics BSP, in the same form as
/// the client's own models. Model space is exactly as given (put the origin where the prop stands or hinges).
/// </summary>
public static class Props
{
    /// <summary>
    /// A solid box: six outward faces, drawn and (when <paramref name="collides"/>) collided, in model space exactly as
    /// <paramref name="box"/> gives them. One surface for every face.
    /// </summary>
    public static GfxObj Box(uint id, Box3 box, uint surfaceId, StructureOptions? options = null, bool collides = true)
    {
        CheckId(id);
        var size = box.Size;
        if (!(size.X > 0 && size.Y > 0 && size.Z > 0)) throw new ArgumentException($"prop 0x{id:X8}: the box {box.Min}..{box.Max} has no volume");
        var faces = Faces.All.Select(face => face.Polygon(box.Side(face.Axis(), face.IsMax()), face.RectOf(box).Corners(), face.Outward())).ToList();
        return Convex(id, faces, surfaceId, box.Center, options, collides);
    }

    /// <summary>
    /// A solid upright prism: a regular <paramref name="sides"/>-gon of circumradius <paramref name="radius"/> about the
    /// z axis from <paramref name="bottom"/> to <paramref name="top"/> (a tree trunk, a standing stone), with its sides,
    /// top and bottom as outward faces. The first corner lies on +x.
    /// </summary>
    public static GfxObj Prism(uint id, int sides, float radius, float bottom, float top, uint surfaceId, StructureOptions? options = null, bool collides = true)
    {
        CheckId(id);
        if (sides < 3 || !(radius > 0) || !(top > bottom)) throw new ArgumentException($"prop 0x{id:X8}: a prism needs 3 or more sides, a positive radius and top above bottom");
        var ring = Ring(sides, radius);
        var faces = new List<Vector3[]>();
        for (int i = 0; i < sides; i++)
        {
            var a = ring[i];
            var b = ring[(i + 1) % sides];
            faces.Add([new(a, bottom), new(b, bottom), new(b, top), new(a, top)]);
        }
        faces.Add([.. ring.Select(p => new Vector3(p, top))]);
        faces.Add([.. Enumerable.Reverse(ring).Select(p => new Vector3(p, bottom))]);
        return Convex(id, faces, surfaceId, new Vector3(0, 0, (top + bottom) / 2), options, collides);
    }

    /// <summary>
    /// A solid cone (a pointed tree crown, a cairn): a regular <paramref name="sides"/>-gon base of circumradius
    /// <paramref name="radius"/> at <paramref name="bottom"/> and an apex on the z axis at <paramref name="top"/>.
    /// </summary>
    public static GfxObj Cone(uint id, int sides, float radius, float bottom, float top, uint surfaceId, StructureOptions? options = null, bool collides = true)
    {
        CheckId(id);
        if (sides < 3 || !(radius > 0) || !(top > bottom)) throw new ArgumentException($"prop 0x{id:X8}: a cone needs 3 or more sides, a positive radius and its apex above its base");
        var ring = Ring(sides, radius);
        var apex = new Vector3(0, 0, top);
        var faces = new List<Vector3[]>();
        for (int i = 0; i < sides; i++)
            faces.Add([new(ring[i], bottom), new(ring[(i + 1) % sides], bottom), apex]);
        faces.Add([.. Enumerable.Reverse(ring).Select(p => new Vector3(p, bottom))]);
        return Convex(id, faces, surfaceId, new Vector3(0, 0, (top + bottom) / 2), options, collides);
    }

    private static void CheckId(uint id)
    {
        if ((id & 0xFF000000) != GfxObj.IdPrefix) throw new ArgumentException($"prop id 0x{id:X8} is not a GfxObj id (0x01……)");
    }

    /// <summary>The corners of a regular polygon, counter-clockwise seen from above, the first on +x.</summary>
    private static Vector2[] Ring(int sides, float radius) =>
        [.. Enumerable.Range(0, sides).Select(i => new Vector2(radius * MathF.Cos(2 * MathF.PI * i / sides), radius * MathF.Sin(2 * MathF.PI * i / sides)))];

    /// <summary>A GfxObj of outward faces (counter-clockwise seen from outside) with one surface.</summary>
    private static GfxObj Convex(uint id, List<Vector3[]> faces, uint surfaceId, Vector3 sortCenter, StructureOptions? options, bool collides)
    {
        var o = options ?? new StructureOptions();
        var mesh = new Mesh();
        foreach (var face in faces)
        {
            mesh.Drawing.Add(new MeshPolygon(face, 0, Mesh.SingleSided));
            if (collides) mesh.Physics.Add(new MeshPolygon(face, 0, Mesh.SingleSided));
        }
        var a = MeshAssembler.Assemble(mesh, o.UvMetresPerRepeat);
        return new GfxObj
        {
            Id = id,
            Flags = (collides ? GfxObj.FlagHasPhysics : 0) | GfxObj.FlagHasDrawing,
            Surfaces = [surfaceId],
            Vertices = a.Vertices,
            PhysicsPolygons = a.Physics,
            PhysicsBsp = collides ? PhysicsBspBuilder.Build(a.PhysicsBspInput, o.PhysicsBsp) : null,
            SortCenter = sortCenter,
            Polygons = a.Drawing,
            DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, []),
        };
    }
}
