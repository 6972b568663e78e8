using System.Numerics;

namespace Lintel.Authoring;

/// <summary>
/// Turns a room into its mesh, in structure space: each face tiled around its openings (walls face into the room),
/// one portal polygon per opening, an invisible physics pane across impassable openings, and for stairs and ramps
/// a single walkable ramp polygon as the physics floor (stairs draw steps over it instead).
/// </summary>
internal static class RoomMeshBuilder
{
    public static Mesh Build(Room room, PortalWinding winding)
    {
        var mesh = new Mesh();
        foreach (var face in Faces.All)
        {
            if (room.IsSloped && face == Face.Down) continue;
            var holes = room.Portals.Where(p => p.Face == face).Select(p => p.Rect).ToList();
            AddTiledFace(mesh, face, room.PlaneOf(face), face.RectOf(room.Box), holes, -face.Outward(), SurfaceOf(face));
        }
        foreach (var p in room.Portals)
        {
            var inward = -p.Face.Outward();
            float plane = room.PlaneOf(p.Face);
            var facing = winding == PortalWinding.LikeWall ? inward : -inward;
            mesh.Portals.Add(new MeshPolygon(p.Face.Polygon(plane, p.Rect.Corners(), facing), RoomSurfaces.WallIndex, Mesh.TwoSided));
            if (!p.Passable)
                mesh.Physics.Add(new MeshPolygon(p.Face.Polygon(plane, p.Rect.Corners(), inward), RoomSurfaces.WallIndex, Mesh.SingleSided));
        }
        if (room.IsSloped) AddSlope(mesh, room);
        return mesh;
    }

    /// <summary>Adds a face tiled around its holes: drawing pieces carry T-junction vertices, physics pieces are plain rectangles.</summary>
    internal static void AddTiledFace(Mesh mesh, Face face, float plane, Rect2 rect, List<Rect2> holes, Vector3 facing, short surface)
    {
        var pieces = RectTiler.Tile(rect, holes);
        var outlines = RectTiler.Outlines(pieces, holes);
        for (int i = 0; i < pieces.Count; i++)
        {
            mesh.Drawing.Add(new MeshPolygon(face.Polygon(plane, outlines[i], facing), surface, Mesh.SingleSided));
            mesh.Physics.Add(new MeshPolygon(face.Polygon(plane, pieces[i].Corners(), facing), surface, Mesh.SingleSided));
        }
    }

    private static short SurfaceOf(Face face) => face switch
    {
        Face.Down => RoomSurfaces.FloorIndex,
        Face.Up => RoomSurfaces.CeilingIndex,
        _ => RoomSurfaces.WallIndex,
    };

    private static void AddSlope(Mesh mesh, Room room)
    {
        var slope = new Slope(room);
        var ramp = new MeshPolygon(slope.Quad(0, 0, slope.Length, room.Rise, Vector3.UnitZ), RoomSurfaces.StairsIndex, Mesh.SingleSided);
        mesh.Physics.Add(ramp);
        if (room.Kind == RoomKind.Ramp)
        {
            mesh.Drawing.Add(ramp);
            return;
        }
        // Tread j at height j·h spans ±half a run around s = j·run, so the ramp passes through the middle of every riser.
        int n = room.Steps;
        float run = slope.Length / n, h = room.Rise / n;
        for (int j = 0; j <= n; j++)
        {
            float s0 = MathF.Max(0, (j - 0.5f) * run), s1 = MathF.Min(slope.Length, (j + 0.5f) * run);
            mesh.Drawing.Add(new MeshPolygon(slope.Quad(s0, j * h, s1, j * h, Vector3.UnitZ), RoomSurfaces.StairsIndex, Mesh.SingleSided));
        }
        var down = -room.HighEnd.Outward();
        for (int j = 0; j < n; j++)
        {
            float s = (j + 0.5f) * run;
            mesh.Drawing.Add(new MeshPolygon(slope.Riser(s, j * h, (j + 1) * h, down), RoomSurfaces.StairsIndex, Mesh.SingleSided));
        }
    }

    /// <summary>Coordinates along a stair or ramp: s runs from the low end (0) to the high end, z from its floor.</summary>
    private readonly struct Slope(Room room)
    {
        private readonly int _axis = room.HighEnd.Axis();
        private readonly int _across = room.HighEnd.Axis() == 0 ? 1 : 0;
        private readonly float _sign = room.HighEnd.IsMax() ? 1 : -1;
        private readonly float _low = room.Box.Side(room.HighEnd.Axis(), !room.HighEnd.IsMax());
        private readonly Box3 _box = room.Box;

        public float Length => Box3.Get(_box.Size, _axis);

        private Vector3 At(float s, float across, float z)
        {
            var p = Box3.With(Vector3.Zero, _axis, _low + _sign * s);
            p = Box3.With(p, _across, across);
            return Box3.With(p, 2, _box.Min.Z + z);
        }

        /// <summary>A full-width quad from (s0, z0) to (s1, z1), facing <paramref name="facing"/>.</summary>
        public Vector3[] Quad(float s0, float z0, float s1, float z1, Vector3 facing)
        {
            float a0 = _box.Side(_across, false), a1 = _box.Side(_across, true);
            return Mesh.Facing([At(s0, a0, z0), At(s0, a1, z0), At(s1, a1, z1), At(s1, a0, z1)], facing);
        }

        /// <summary>A vertical full-width riser at s from z0 to z1.</summary>
        public Vector3[] Riser(float s, float z0, float z1, Vector3 facing)
        {
            float a0 = _box.Side(_across, false), a1 = _box.Side(_across, true);
            return Mesh.Facing([At(s, a0, z0), At(s, a1, z0), At(s, a1, z1), At(s, a0, z1)], facing);
        }
    }
}
