using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;
using DatPolygon = Lintel.Dat.Records.Polygon;

namespace Lintel.Render.Tests;

/// <summary>Models by id, for cell statics.</summary>
internal sealed class TestModels(params GfxObj[] models) : IModelSource
{
    public GfxObj? GetGfxObj(uint id) => models.FirstOrDefault(m => m.Id == id);
}

/// <summary>A world of hand-made landblocks.</summary>
internal sealed class TestWorld : IWorldSource
{
    private readonly Dictionary<ushort, Landblock> _blocks = [];

    public TestWorld Add(Landblock block)
    {
        _blocks[block.Id] = block;
        return this;
    }

    public Landblock? LoadLandblock(ushort landblock) => _blocks.GetValueOrDefault(landblock);

    public CellGraph Graph() => new(this);
}

/// <summary>Synthetic geometry, dat records and cameras for the render tests.</summary>
internal static class Scenes
{
    public const ushort Block = 0x1010;
    public const uint FloorSurface = 0x08000001, WallSurface = 0x08000002, CeilingSurface = 0x08000003;
    public static readonly Rgba Floor = new(200, 40, 40), Wall = new(40, 200, 40), Ceiling = new(220, 220, 40);

    public static CellId RoomId => CellId.FromParts(0x10, 0x10, 0x0100);

    public static SolidMaterialSource RoomMaterials() =>
        new SolidMaterialSource().Add(FloorSurface, Floor).Add(WallSurface, Wall).Add(CeilingSurface, Ceiling);

    public static Camera Camera(Vector3 eye, float yaw = 0, float pitch = 0, float fov = 60, float aspect = 16f / 9, ushort landblock = Block) =>
        new(landblock, eye, yaw, pitch, fov, aspect);

    /// <summary>Flat terrain at height <paramref name="z"/>, terrain type <paramref name="type"/> everywhere.</summary>
    public static Landblock FlatLandblock(ushort id, float z = 0, int type = 1, IReadOnlyList<Building>? buildings = null, IEnumerable<World.Cells.EnvCell>? cells = null)
    {
        var blockId = CellId.FromParts((byte)(id >> 8), (byte)id, CellId.LandBlockPart);
        var heights = Enumerable.Repeat(z, 81).ToArray();
        var words = Enumerable.Repeat(TerrainWord.Make(0, type, 0), 81).ToArray();
        var terrain = LandblockTerrain.FromHeights(blockId, heights, words);
        var landCells = new LandCell[64];
        for (int cx = 0; cx < 8; cx++)
            for (int cy = 0; cy < 8; cy++)
            {
                var (a, b) = terrain.CellTriangles(cx, cy);
                landCells[cx * 8 + cy] = new LandCell(CellId.LandCell(blockId.LandblockX, blockId.LandblockY, cx, cy), a, b, null);
            }
        return new Landblock(id, terrain, landCells, cells ?? [], buildings ?? [], []);
    }

    /// <summary>
    /// A box room [0, w]×[0, d]×[0, h] in cell space, walls facing inwards (surface 0 floor, 1 walls, 2 ceiling),
    /// with a door (x in [doorX0, doorX1], z in [0, doorH]) in the north wall y = d whose portal polygon is id 100.
    /// </summary>
    public static CellStruct BoxRoom(float w = 8, float d = 10, float h = 4, float doorX0 = 3, float doorX1 = 5, float doorH = 3, int sidesType = 0)
    {
        var b = new PolygonSoup();
        var center = new Vector3(w / 2, d / 2, h / 2);
        b.Quad(new(0, 0, 0), new(w, 0, 0), new(w, d, 0), new(0, d, 0), center, 0, sidesType);
        b.Quad(new(0, 0, h), new(w, 0, h), new(w, d, h), new(0, d, h), center, 2, sidesType);
        b.Quad(new(0, 0, 0), new(w, 0, 0), new(w, 0, h), new(0, 0, h), center, 1, sidesType);
        b.Quad(new(0, 0, 0), new(0, d, 0), new(0, d, h), new(0, 0, h), center, 1, sidesType);
        b.Quad(new(w, 0, 0), new(w, d, 0), new(w, d, h), new(w, 0, h), center, 1, sidesType);
        b.Quad(new(0, d, 0), new(doorX0, d, 0), new(doorX0, d, h), new(0, d, h), center, 1, sidesType);
        b.Quad(new(doorX1, d, 0), new(w, d, 0), new(w, d, h), new(doorX1, d, h), center, 1, sidesType);
        b.Quad(new(doorX0, d, doorH), new(doorX1, d, doorH), new(doorX1, d, h), new(doorX0, d, h), center, 1, sidesType);
        var door = b.Quad(new(doorX0, d, 0), new(doorX1, d, 0), new(doorX1, d, doorH), new(doorX0, d, doorH), center, 1, DatPolygon.SidesNone, id: 100);
        return new CellStruct { Id = 0, Vertices = b.Vertices, Polygons = b.Polygons, PortalPolygonIds = [door.Id] };
    }

    /// <summary>The EnvCell of <see cref="BoxRoom"/> placed at <paramref name="origin"/> (landblock frame), its door an exit.</summary>
    public static World.Cells.EnvCell Room(CellStruct room, Vector3 origin, CellId? id = null, IReadOnlyList<StaticObject>? statics = null)
    {
        var door = room.FindPolygon(100)!.Value;
        var doorVertices = door.VertexIds.Select(v => room.Vertices.Find(v)!.Value.Position).ToArray();
        var structure = new CellStructure(0x0D000001, 0, CellBsp.FromDat(new BspNode()), PhysicsBsp.FromDat(new BspNode(), [], new VertexArray()),
            [new PortalPolygon(100, doorVertices)], room);
        return new World.Cells.EnvCell(id ?? RoomId, new AFrame(origin, Quaternion.Identity), [], seenOutside: true, structure,
            [new EnvCellPortal(CellId.None, 0xFFFF, 0, false, true, 0)], statics ?? [], [FloorSurface, WallSurface, CeilingSurface], 0x0D000001);
    }

    /// <summary>A GfxObj box (outward faces, one surface) of the given size, centred on x/y, base at z = 0.</summary>
    public static GfxObj Box(uint id, Vector3 size, uint surface)
    {
        var b = new PolygonSoup();
        float x = size.X / 2, y = size.Y / 2, z = size.Z;
        var inside = new Vector3(0, 0, z / 2);
        Vector3[] c = [new(-x, -y, 0), new(x, -y, 0), new(x, y, 0), new(-x, y, 0), new(-x, -y, z), new(x, -y, z), new(x, y, z), new(-x, y, z)];
        int[][] faces = [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]];
        foreach (var f in faces) b.Quad(c[f[0]], c[f[1]], c[f[2]], c[f[3]], inside, 0, 0, outward: true);
        return new GfxObj { Id = id, Flags = GfxObj.FlagHasDrawing, Surfaces = [surface], Vertices = b.Vertices, Polygons = b.Polygons, DrawingBsp = new BspNode() };
    }

    /// <summary>Accumulates quads with their own vertices (UV = planar coordinates / 2 m).</summary>
    private sealed class PolygonSoup
    {
        public VertexArray Vertices { get; } = new();
        public List<DatPolygon> Polygons { get; } = [];

        public DatPolygon Quad(Vector3 a, Vector3 b, Vector3 c, Vector3 d, Vector3 reference, short surface, int sidesType, ushort? id = null, bool outward = false)
        {
            Vector3[] corners = [a, b, c, d];
            var n = Vector3.Cross(b - a, c - a);
            // Face the reference point (inward rooms) or away from it (outward boxes).
            if ((Vector3.Dot(n, reference - a) > 0) == outward) Array.Reverse(corners);
            var normal = Vector3.Normalize(Vector3.Cross(corners[1] - corners[0], corners[2] - corners[0]));
            var polygon = new DatPolygon
            {
                Id = id ?? (ushort)Polygons.Count,
                SidesType = sidesType,
                PosSurface = surface,
                NegSurface = surface,
            };
            var ids = new ushort[corners.Length];
            for (int i = 0; i < corners.Length; i++)
            {
                var v = new SWVertex { Id = (ushort)Vertices.Vertices.Count, Position = corners[i], Normal = normal, UVs = [Planar(corners[i], normal)] };
                Vertices.Vertices.Add(v);
                ids[i] = v.Id;
            }
            polygon.VertexIds = ids;
            polygon.PosUVIndices = new byte[corners.Length];
            if (sidesType == DatPolygon.SidesClockwise) polygon.NegUVIndices = new byte[corners.Length];
            Polygons.Add(polygon);
            return polygon;
        }

        private static Vector2 Planar(Vector3 p, Vector3 n) =>
            MathF.Abs(n.Z) > 0.5f ? new Vector2(p.X, p.Y) / 2 : MathF.Abs(n.X) > 0.5f ? new Vector2(p.Y, p.Z) / 2 : new Vector2(p.X, p.Z) / 2;
    }
}

/// <summary>Ray casting for reference images.</summary>
internal static class Rays
{
    /// <summary>The unnormalised ray through pixel (x, y)'s centre, in the camera's landblock frame.</summary>
    public static Vector3 Through(Camera camera, int x, int y, int width, int height)
    {
        float t = camera.TanHalfFov;
        float nx = ((x + 0.5f) * 2 / width - 1) * t * camera.Aspect, ny = (1 - (y + 0.5f) * 2 / height) * t;
        return camera.Forward + nx * camera.Right + ny * camera.Up;
    }

    /// <summary>Ray parameter where eye + s·dir meets the triangle, or null.</summary>
    public static float? Hit(Vector3 eye, Vector3 dir, Vector3 a, Vector3 b, Vector3 c)
    {
        var e1 = b - a;
        var e2 = c - a;
        var p = Vector3.Cross(dir, e2);
        float det = Vector3.Dot(e1, p);
        if (MathF.Abs(det) < 1e-12f) return null;
        var s = eye - a;
        float u = Vector3.Dot(s, p) / det;
        var q = Vector3.Cross(s, e1);
        float v = Vector3.Dot(dir, q) / det;
        float t = Vector3.Dot(e2, q) / det;
        return u >= 0 && v >= 0 && u + v <= 1 && t > 0 ? t : null;
    }
}
