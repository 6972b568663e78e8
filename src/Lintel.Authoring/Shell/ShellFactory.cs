using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Builds a building's shell GfxObj in structure space: four outside walls standing <see cref="BuildingOptions.WallThickness"/>
/// outside the shell box (reaching <see cref="BuildingOptions.FoundationDepth"/> below the ground), tiled around
/// the exits, reveals and a threshold lining each opening across the wall gap, and a gable (or flat) roof. Shell
/// polygons face outwards. Each exit gets a portal polygon on the outside wall; impassable ones (windows) also an
/// invisible physics pane. The drawing BSP carries the portal polygons in <c>PORT</c> nodes whose references hold
/// the building portal index.
/// </summary>
internal static class ShellFactory
{
    public static GfxObj Build(IReadOnlyList<Room> rooms, IReadOnlyList<(Room Room, RoomPortal Portal)> exits, BuildingOptions b, StructureOptions o)
    {
        var inner = b.ShellBox ?? AboveGround(rooms, b.GroundZ);
        Validate(rooms, exits, inner, b);
        float t = b.WallThickness;
        var outer = new Box3(new Vector3(inner.Min.X - t, inner.Min.Y - t, b.GroundZ - b.FoundationDepth), new Vector3(inner.Max.X + t, inner.Max.Y + t, inner.Max.Z + t));

        var mesh = new Mesh();
        foreach (var face in new[] { Face.West, Face.East, Face.South, Face.North })
        {
            var outward = face.Outward();
            float plane = outer.Side(face.Axis(), face.IsMax());
            var holes = exits.Where(e => e.Portal.Face == face).Select(e => e.Portal.Rect).ToList();
            RoomMeshBuilder.AddTiledFace(mesh, face, plane, face.RectOf(outer), holes, outward, ShellSurfaces.WallIndex);
            foreach (var hole in holes)
                if (t > 0) AddReveals(mesh, face, inner.Side(face.Axis(), face.IsMax()), plane, hole);
        }
        foreach (var (_, portal) in exits)
        {
            var face = portal.Face;
            float plane = outer.Side(face.Axis(), face.IsMax());
            var facing = o.PortalWinding == PortalWinding.LikeWall ? face.Outward() : -face.Outward();
            mesh.Portals.Add(new MeshPolygon(face.Polygon(plane, portal.Rect.Corners(), facing), ShellSurfaces.WallIndex, Mesh.TwoSided));
            if (!portal.Passable)
                mesh.Physics.Add(new MeshPolygon(face.Polygon(plane, portal.Rect.Corners(), face.Outward()), ShellSurfaces.WallIndex, Mesh.SingleSided));
        }
        AddRoof(mesh, outer, b.RoofRise);

        var a = MeshAssembler.Assemble(mesh, o.UvMetresPerRepeat);
        var portals = a.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
        return new GfxObj
        {
            Id = b.ShellId,
            Flags = GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing,
            Surfaces = b.Surfaces.ToList(),
            Vertices = a.Vertices,
            PhysicsPolygons = a.Physics,
            PhysicsBsp = PhysicsBspBuilder.Build(a.PhysicsBspInput, o.PhysicsBsp),
            SortCenter = new Vector3(outer.Center.X, outer.Center.Y, (outer.Min.Z + outer.Max.Z + b.RoofRise) / 2),
            Polygons = a.Drawing,
            DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, portals),
        };
    }

    private static Box3 AboveGround(IReadOnlyList<Room> rooms, float ground)
    {
        Box3? box = null;
        foreach (var r in rooms.Where(r => r.Box.Max.Z > ground + OpeningPlacer.Tolerance))
        {
            var part = new Box3(r.Box.Min with { Z = MathF.Max(r.Box.Min.Z, ground) }, r.Box.Max);
            box = box is { } b ? b.Union(part) : part;
        }
        return box ?? throw new ArgumentException("a building needs at least one room above the ground");
    }

    private static void Validate(IReadOnlyList<Room> rooms, IReadOnlyList<(Room Room, RoomPortal Portal)> exits, Box3 inner, BuildingOptions b)
    {
        const float tol = OpeningPlacer.Tolerance;
        if (b.WallThickness < 0 || b.FoundationDepth < 0 || b.RoofRise < 0)
            throw new ArgumentException("wall thickness, foundation depth and roof rise must not be negative");
        foreach (var r in rooms.Where(r => r.Box.Max.Z > b.GroundZ + tol))
        {
            var lo = r.Box.Min with { Z = MathF.Max(r.Box.Min.Z, b.GroundZ) };
            bool inside = lo.X >= inner.Min.X - tol && lo.Y >= inner.Min.Y - tol && lo.Z >= inner.Min.Z - tol &&
                r.Box.Max.X <= inner.Max.X + tol && r.Box.Max.Y <= inner.Max.Y + tol && r.Box.Max.Z <= inner.Max.Z + tol;
            if (!inside) throw new ArgumentException($"room '{r.Name}' {r.Box} reaches outside the shell box {inner}");
        }
        foreach (var (room, p) in exits)
        {
            if (!p.Face.IsWall())
                throw new ArgumentException($"building exit of '{room.Name}' is in its {p.Face}; building exits must be in outside walls");
            if (MathF.Abs(room.PlaneOf(p.Face) - inner.Side(p.Face.Axis(), p.Face.IsMax())) > tol)
                throw new ArgumentException($"building exit of '{room.Name}' on {p.Face} is not on the shell's {p.Face} wall");
            if (p.Rect.V0 < b.GroundZ - tol)
                throw new ArgumentException($"building exit of '{room.Name}' reaches below the ground");
        }
    }

    // The four faces lining an opening between the room wall (inner plane) and the outside wall, facing into the hole.
    private static void AddReveals(Mesh mesh, Face face, float innerPlane, float outerPlane, Rect2 r)
    {
        Vector3 P(float plane, float u, float v) => face.Point(plane, u, v);
        var eu = face.Point(0, 1, 0);
        var ev = face.Point(0, 0, 1);
        Vector3[][] quads =
        [
            Mesh.Facing([P(innerPlane, r.U0, r.V0), P(outerPlane, r.U0, r.V0), P(outerPlane, r.U0, r.V1), P(innerPlane, r.U0, r.V1)], eu),
            Mesh.Facing([P(innerPlane, r.U1, r.V0), P(outerPlane, r.U1, r.V0), P(outerPlane, r.U1, r.V1), P(innerPlane, r.U1, r.V1)], -eu),
            Mesh.Facing([P(innerPlane, r.U0, r.V0), P(outerPlane, r.U0, r.V0), P(outerPlane, r.U1, r.V0), P(innerPlane, r.U1, r.V0)], ev),
            Mesh.Facing([P(innerPlane, r.U0, r.V1), P(outerPlane, r.U0, r.V1), P(outerPlane, r.U1, r.V1), P(innerPlane, r.U1, r.V1)], -ev),
        ];
        foreach (var q in quads)
        {
            var poly = new MeshPolygon(q, ShellSurfaces.TrimIndex, Mesh.SingleSided);
            mesh.Drawing.Add(poly);
            mesh.Physics.Add(poly);
        }
    }

    private static void AddRoof(Mesh mesh, Box3 outer, float rise)
    {
        float top = outer.Max.Z;
        if (rise <= 0)
        {
            var flat = Mesh.Facing([new(outer.Min.X, outer.Min.Y, top), new(outer.Max.X, outer.Min.Y, top), new(outer.Max.X, outer.Max.Y, top), new(outer.Min.X, outer.Max.Y, top)], Vector3.UnitZ);
            Both(mesh, new MeshPolygon(flat, ShellSurfaces.RoofIndex, Mesh.SingleSided));
            return;
        }
        // The ridge runs along the longer side; gables close the short ends.
        int l = outer.Size.X >= outer.Size.Y ? 0 : 1, k = 1 - l;
        float l0 = outer.Side(l, false), l1 = outer.Side(l, true), k0 = outer.Side(k, false), k1 = outer.Side(k, true), km = (k0 + k1) / 2, ridge = top + rise;
        Vector3 P(float lv, float kv, float z) => Box3.With(Box3.With(new Vector3(0, 0, z), l, lv), k, kv);
        var ek = Box3.With(Vector3.Zero, k, 1);
        var el = Box3.With(Vector3.Zero, l, 1);
        Both(mesh, new MeshPolygon(Mesh.Facing([P(l0, k0, top), P(l1, k0, top), P(l1, km, ridge), P(l0, km, ridge)], Vector3.UnitZ - ek), ShellSurfaces.RoofIndex, Mesh.SingleSided));
        Both(mesh, new MeshPolygon(Mesh.Facing([P(l0, k1, top), P(l1, k1, top), P(l1, km, ridge), P(l0, km, ridge)], Vector3.UnitZ + ek), ShellSurfaces.RoofIndex, Mesh.SingleSided));
        Both(mesh, new MeshPolygon(Mesh.Facing([P(l0, k0, top), P(l0, k1, top), P(l0, km, ridge)], -el), ShellSurfaces.WallIndex, Mesh.SingleSided));
        Both(mesh, new MeshPolygon(Mesh.Facing([P(l1, k0, top), P(l1, k1, top), P(l1, km, ridge)], el), ShellSurfaces.WallIndex, Mesh.SingleSided));
    }

    private static void Both(Mesh mesh, MeshPolygon p)
    {
        mesh.Drawing.Add(p);
        mesh.Physics.Add(p);
    }
}
