using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Builds a room's CellStruct in cell-local space (origin at the middle of the room's floor rectangle): drawing,
/// physics and portal polygons, the cell BSP (the box's six inward planes), the physics BSP and the drawing BSP
/// (with <c>PORT</c> nodes whose references carry the portal index in <see cref="CellStruct.PortalPolygonIds"/>).
/// </summary>
internal static class CellStructFactory
{
    public static CellStruct Build(Room room, StructureOptions options)
    {
        var mesh = RoomMeshBuilder.Build(room, options.PortalWinding).Translated(-room.LocalOrigin);
        var a = MeshAssembler.Assemble(mesh, options.UvMetresPerRepeat);
        var portals = a.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
        return new CellStruct
        {
            Vertices = a.Vertices,
            Polygons = a.Drawing,
            PortalPolygonIds = [.. a.PortalIds],
            CellBsp = CellBspBuilder.Chain(InwardPlanes(room.Box, room.LocalOrigin)),
            PhysicsPolygons = a.Physics,
            PhysicsBsp = PhysicsBspBuilder.Build(a.PhysicsBspInput, options.PhysicsBsp),
            DrawingBspFlag = 1,
            DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, portals),
        };
    }

    /// <summary>The box's six bounding planes in cell-local space, normals pointing in.</summary>
    public static List<DatPlane> InwardPlanes(Box3 box, Vector3 origin)
    {
        var planes = new List<DatPlane>(6);
        foreach (var face in Faces.All)
        {
            var inward = -face.Outward();
            var point = Box3.With(Vector3.Zero, face.Axis(), box.Side(face.Axis(), face.IsMax())) - Box3.With(Vector3.Zero, face.Axis(), Box3.Get(origin, face.Axis()));
            planes.Add(new DatPlane(inward, -Vector3.Dot(inward, point)));
        }
        return planes;
    }
}
