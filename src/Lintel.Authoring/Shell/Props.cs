using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Free-standing props for static objects in cells (pillars, crates): GfxObjs with drawing and physics BSPs, in
/// the same form as the client's own models.
/// </summary>
public static class Props
{
    /// <summary>
    /// A solid box: six outward faces, drawn and collided, in model space exactly as <paramref name="box"/> gives
    /// them (put the origin where the prop stands, e.g. the middle of its base). One surface for every face.
    /// </summary>
    public static GfxObj Box(uint id, Box3 box, uint surfaceId, StructureOptions? options = null)
    {
        if ((id & 0xFF000000) != GfxObj.IdPrefix) throw new ArgumentException($"prop id 0x{id:X8} is not a GfxObj id (0x01……)");
        var size = box.Size;
        if (!(size.X > 0 && size.Y > 0 && size.Z > 0)) throw new ArgumentException($"prop 0x{id:X8}: the box {box.Min}..{box.Max} has no volume");
        var o = options ?? new StructureOptions();
        var mesh = new Mesh();
        foreach (var face in Faces.All)
        {
            var polygon = face.Polygon(box.Side(face.Axis(), face.IsMax()), face.RectOf(box).Corners(), face.Outward());
            mesh.Drawing.Add(new MeshPolygon(polygon, 0, Mesh.SingleSided));
            mesh.Physics.Add(new MeshPolygon(polygon, 0, Mesh.SingleSided));
        }
        var a = MeshAssembler.Assemble(mesh, o.UvMetresPerRepeat);
        return new GfxObj
        {
            Id = id,
            Flags = GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing,
            Surfaces = [surfaceId],
            Vertices = a.Vertices,
            PhysicsPolygons = a.Physics,
            PhysicsBsp = PhysicsBspBuilder.Build(a.PhysicsBspInput, o.PhysicsBsp),
            SortCenter = box.Center,
            Polygons = a.Drawing,
            DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, []),
        };
    }
}
