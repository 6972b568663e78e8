using System.Numerics;
using System.Runtime.InteropServices;
using Lintel.Dat.Records;
using Lintel.World.Terrain;

namespace Lintel.Render;

/// <summary>
/// Turns dat drawing polygons and terrain into <see cref="Mesh"/>es. Polygons are fan-triangulated; sides follow
/// SidesType: 1 = two-sided with the positive surface, 2 = the negative side as its own reversed polygon with
/// NegSurface, anything else one-sided. Portal polygons are openings and are never drawn. Bad references (a
/// missing vertex) drop that polygon rather than the mesh.
/// </summary>
public static class MeshBuilder
{
    /// <summary>A CellStruct's drawing polygons in cell space; surface indices refer to the EnvCell's SurfaceIds.</summary>
    public static Mesh FromCellStruct(CellStruct cellStruct)
    {
        ArgumentNullException.ThrowIfNull(cellStruct);
        return FromPolygons(cellStruct.Polygons, cellStruct.Vertices, [.. cellStruct.PortalPolygonIds]);
    }

    /// <summary>A GfxObj's drawing polygons in model space; surface indices refer to GfxObj.Surfaces.</summary>
    public static Mesh FromGfxObj(GfxObj gfxObj)
    {
        ArgumentNullException.ThrowIfNull(gfxObj);
        var portals = new HashSet<ushort>();
        if (gfxObj.DrawingBsp != null) CollectPortalPolygons(gfxObj.DrawingBsp, portals);
        return FromPolygons(gfxObj.Polygons, gfxObj.Vertices, portals);
    }

    /// <summary>Both triangles of every land cell in landblock space, coloured per vertex by terrain type.</summary>
    public static Mesh FromTerrain(LandblockTerrain terrain, TerrainPalette palette)
    {
        ArgumentNullException.ThrowIfNull(terrain);
        ArgumentNullException.ThrowIfNull(palette);
        var b = new Accumulator(withColors: true);
        for (int cx = 0; cx < 8; cx++)
        {
            for (int cy = 0; cy < 8; cy++)
            {
                var (first, second) = terrain.CellTriangles(cx, cy);
                AddTerrainTriangle(b, terrain, palette, first);
                AddTerrainTriangle(b, terrain, palette, second);
            }
        }
        return b.Build();
    }

    private static void AddTerrainTriangle(Accumulator b, LandblockTerrain terrain, TerrainPalette palette, TerrainTriangle t)
    {
        Span<Corner> corners = [Terrain(t.A), Terrain(t.B), Terrain(t.C)];
        b.AddPolygon(corners, t.Plane.Normal, surfaceIndex: -1, twoSided: false);

        Corner Terrain(Vector3 p)
        {
            int vx = (int)MathF.Round(p.X / 24f), vy = (int)MathF.Round(p.Y / 24f);
            return new Corner(p, Vector2.Zero, palette.For(terrain.TerrainWord(vx, vy)));
        }
    }

    private static Mesh FromPolygons(List<Polygon> polygons, VertexArray vertexArray, HashSet<ushort> skip)
    {
        var vertices = new Dictionary<ushort, SWVertex>(vertexArray.Vertices.Count);
        foreach (var v in vertexArray.Vertices) vertices.TryAdd(v.Id, v);
        var b = new Accumulator(withColors: false);
        var corners = new List<Corner>(8);
        var positions = new List<Vector3>(8);
        foreach (var polygon in polygons)
        {
            if (skip.Contains(polygon.Id) || polygon.VertexIds.Count < 3) continue;
            if (!Resolve(polygon, vertices, positions)) continue;
            var normal = World.Plane.FromPolygon(CollectionsMarshal.AsSpan(positions)).Normal;
            bool drawPositive = polygon.HasPosUVIndices; // ACViewer skips NoPos (0x04) polygons too
            if (drawPositive)
            {
                Corners(polygon, vertices, positions, polygon.PosUVIndices, corners);
                b.AddPolygon(CollectionsMarshal.AsSpan(corners), normal, polygon.PosSurface, polygon.SidesType == Polygon.SidesNone);
            }
            if (polygon.SidesType == Polygon.SidesClockwise)
            {
                Corners(polygon, vertices, positions, polygon.NegUVIndices.Count > 0 ? polygon.NegUVIndices : polygon.PosUVIndices, corners);
                corners.Reverse();
                b.AddPolygon(CollectionsMarshal.AsSpan(corners), -normal, polygon.NegSurface, twoSided: false);
            }
        }
        return b.Build();
    }

    private static bool Resolve(Polygon polygon, Dictionary<ushort, SWVertex> vertices, List<Vector3> positions)
    {
        positions.Clear();
        foreach (ushort id in polygon.VertexIds)
        {
            if (!vertices.TryGetValue(id, out var v)) return false;
            positions.Add(v.Position);
        }
        return true;
    }

    private static void Corners(Polygon polygon, Dictionary<ushort, SWVertex> vertices, List<Vector3> positions, List<byte> uvIndices, List<Corner> corners)
    {
        corners.Clear();
        for (int i = 0; i < positions.Count; i++)
        {
            var uvs = vertices[polygon.VertexIds[i]].UVs;
            int k = i < uvIndices.Count ? uvIndices[i] : 0;
            corners.Add(new Corner(positions[i], k < uvs.Count ? uvs[k] : Vector2.Zero, Rgba.White));
        }
    }

    private static void CollectPortalPolygons(BspNode node, HashSet<ushort> into)
    {
        var stack = new Stack<BspNode>();
        stack.Push(node);
        while (stack.Count > 0)
        {
            var n = stack.Pop();
            foreach (var p in n.Portals) into.Add(p.PolygonId);
            if (n.PositiveChild != null) stack.Push(n.PositiveChild);
            if (n.NegativeChild != null) stack.Push(n.NegativeChild);
        }
    }

    private readonly record struct Corner(Vector3 Position, Vector2 UV, Rgba Color);

    /// <summary>Collects fan triangles grouped by (surface, sidedness), then lays the groups out as parts.</summary>
    private sealed class Accumulator(bool withColors)
    {
        private readonly List<Vector3> _positions = [];
        private readonly List<Vector2> _uvs = [];
        private readonly List<Rgba> _colors = [];
        private readonly Dictionary<(int Surface, bool TwoSided), List<(int A, int B, int C, Vector3 Normal)>> _groups = [];

        public void AddPolygon(ReadOnlySpan<Corner> corners, Vector3 normal, int surfaceIndex, bool twoSided)
        {
            int first = _positions.Count;
            foreach (var c in corners)
            {
                _positions.Add(c.Position);
                _uvs.Add(c.UV);
                _colors.Add(c.Color);
            }
            if (!_groups.TryGetValue((surfaceIndex, twoSided), out var tris))
                _groups[(surfaceIndex, twoSided)] = tris = [];
            for (int i = 1; i + 1 < corners.Length; i++)
                tris.Add((first, first + i, first + i + 1, normal));
        }

        public Mesh Build()
        {
            var indices = new List<int>();
            var normals = new List<Vector3>();
            var parts = new List<MeshPart>();
            foreach (var ((surface, twoSided), tris) in _groups)
            {
                parts.Add(new MeshPart(surface, normals.Count, tris.Count, twoSided));
                foreach (var (a, b, c, n) in tris)
                {
                    indices.Add(a);
                    indices.Add(b);
                    indices.Add(c);
                    normals.Add(n);
                }
            }
            return new Mesh([.. _positions], [.. _uvs], withColors ? [.. _colors] : null, [.. indices], [.. normals], [.. parts]);
        }
    }
}
