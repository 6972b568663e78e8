using System.Numerics;
using System.Runtime.InteropServices;
using Lintel.Dat.Records;
using Lintel.World.Terrain;

namespace Lintel.Render;

/// <summary>
/// Turns dat drawing polygons and terrain into <see cref="Mesh"/>es. Polygons are fan-triangulated, with any vertex of
/// the model that lies on an edge added to it first (no T-junction, so no crack between polygons); sides follow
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

    /// <summary>
    /// A CellStruct's mesh with extra junction points (cell space) added to the edges they lie on: the vertices of the
    /// cells beyond its portals that lie on a portal's boundary, so its walls meet theirs at the same points.
    /// </summary>
    internal static Mesh FromCellStruct(CellStruct cellStruct, IReadOnlyList<Vector3> junctions) =>
        FromPolygons(cellStruct.Polygons, cellStruct.Vertices, [.. cellStruct.PortalPolygonIds], junctions);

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

    private static Mesh FromPolygons(List<Polygon> polygons, VertexArray vertexArray, HashSet<ushort> skip, IReadOnlyList<Vector3>? extraJunctions = null)
    {
        var vertices = new Dictionary<ushort, SWVertex>(vertexArray.Vertices.Count);
        foreach (var v in vertexArray.Vertices) vertices.TryAdd(v.Id, v);
        var junctions = new EdgeJunctions(vertices.Values.Select(v => v.Position).Concat(extraJunctions ?? []));
        var b = new Accumulator(withColors: false);
        var corners = new List<Corner>(8);
        var positions = new List<Vector3>(8);
        var outline = new List<(int Corner, float T, Vector3 At)>(8);
        foreach (var polygon in polygons)
        {
            if (skip.Contains(polygon.Id) || polygon.VertexIds.Length < 3) continue;
            if (!Resolve(polygon, vertices, positions)) continue;
            var normal = World.Plane.FromPolygon(CollectionsMarshal.AsSpan(positions)).Normal;
            junctions.Outline(positions, outline);
            bool drawPositive = polygon.HasPosUVIndices; // ACViewer skips NoPos (0x04) polygons too
            if (drawPositive)
            {
                Corners(polygon, vertices, positions, polygon.PosUVIndices, outline, corners);
                b.AddPolygon(CollectionsMarshal.AsSpan(corners), normal, polygon.PosSurface, polygon.SidesType == Polygon.SidesNone, fromCentre: outline.Count > positions.Count);
            }
            if (polygon.SidesType == Polygon.SidesClockwise)
            {
                Corners(polygon, vertices, positions, polygon.NegUVIndices.Length > 0 ? polygon.NegUVIndices : polygon.PosUVIndices, outline, corners);
                corners.Reverse();
                b.AddPolygon(CollectionsMarshal.AsSpan(corners), -normal, polygon.NegSurface, twoSided: false, fromCentre: outline.Count > positions.Count);
            }
        }
        return b.Build();
    }

    /// <summary>
    /// T-junction repair: a vertex of the model lying on another polygon's edge (a wall's door jamb on the floor's long
    /// edge) is added to that edge, so the two polygons meet at the same vertices and the rasterizer's shared-edge rule
    /// leaves no crack between them. The vertices are sorted by x to find those near an edge quickly.
    /// </summary>
    private sealed class EdgeJunctions
    {
        private const float Tolerance = 1e-4f; // metres off the edge's line, and of its length at each end

        private readonly Vector3[] _byX;

        public EdgeJunctions(IEnumerable<Vector3> points)
        {
            _byX = [.. points.Distinct()];
            Array.Sort(_byX, (p, q) => p.X.CompareTo(q.X));
        }

        /// <summary>
        /// The polygon's outline with every junction: each entry is a corner, how far along its edge to the next corner, and
        /// the point itself — the junction vertex's own position, not the nearest point of the edge, so that the polygons
        /// meeting there (in this model, or a neighbouring cell through a portal whose corner it is) share it exactly.
        /// </summary>
        public void Outline(List<Vector3> corners, List<(int Corner, float T, Vector3 At)> into)
        {
            into.Clear();
            Span<float> found = stackalloc float[16];
            Span<int> which = stackalloc int[16];
            for (int i = 0; i < corners.Count; i++)
            {
                into.Add((i, 0, corners[i]));
                var a = corners[i];
                var e = corners[(i + 1) % corners.Count] - a;
                float len2 = e.LengthSquared();
                if (len2 < 1e-12f) continue;
                int count = 0;
                float x0 = MathF.Min(a.X, a.X + e.X) - Tolerance, x1 = MathF.Max(a.X, a.X + e.X) + Tolerance;
                for (int k = LowerBound(x0); k < _byX.Length && _byX[k].X <= x1 && count < found.Length; k++)
                {
                    var p = _byX[k];
                    float t = Vector3.Dot(p - a, e) / len2;
                    float along = t * MathF.Sqrt(len2);
                    if (along < Tolerance || (1 - t) * MathF.Sqrt(len2) < Tolerance) continue; // an end, not a junction
                    if (Vector3.DistanceSquared(a + e * t, p) > Tolerance * Tolerance) continue;
                    which[count] = k;
                    found[count++] = t;
                }
                if (count == 0) continue;
                found[..count].Sort(which[..count]);
                for (int k = 0; k < count; k++) into.Add((i, found[k], _byX[which[k]]));
            }
        }

        private int LowerBound(float x)
        {
            int lo = 0, hi = _byX.Length;
            while (lo < hi)
            {
                int mid = (lo + hi) >>> 1;
                if (_byX[mid].X < x) lo = mid + 1;
                else hi = mid;
            }
            return lo;
        }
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

    private static void Corners(Polygon polygon, Dictionary<ushort, SWVertex> vertices, List<Vector3> positions, byte[] uvIndices, List<(int Corner, float T, Vector3 At)> outline, List<Corner> corners)
    {
        corners.Clear();
        foreach (var (i, t, at) in outline)
        {
            var here = CornerAt(polygon, vertices, positions, uvIndices, i);
            if (t == 0)
            {
                corners.Add(here);
                continue;
            }
            // A junction on the edge to the next corner: its UV is linear along the edge (the mapping is affine on a plane).
            var next = CornerAt(polygon, vertices, positions, uvIndices, (i + 1) % positions.Count);
            corners.Add(new Corner(at, Vector2.Lerp(here.UV, next.UV, t), Rgba.White));
        }
    }

    private static Corner CornerAt(Polygon polygon, Dictionary<ushort, SWVertex> vertices, List<Vector3> positions, byte[] uvIndices, int i)
    {
        var uvs = vertices[polygon.VertexIds[i]].UVs;
        int k = i < uvIndices.Length ? uvIndices[i] : 0;
        return new Corner(positions[i], k < uvs.Length ? uvs[k] : Vector2.Zero, Rgba.White);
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

        /// <param name="fromCentre">
        /// Fan from the corners' centroid rather than the first corner: a polygon whose edges carry added junctions has
        /// corners in a line, and a corner's fan would put a long diagonal along that line, past the junctions.
        /// </param>
        public void AddPolygon(ReadOnlySpan<Corner> corners, Vector3 normal, int surfaceIndex, bool twoSided, bool fromCentre = false)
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
            if (!fromCentre)
            {
                for (int i = 1; i + 1 < corners.Length; i++)
                    tris.Add((first, first + i, first + i + 1, normal));
                return;
            }
            var centre = Vector3.Zero;
            var uv = Vector2.Zero;
            foreach (var c in corners)
            {
                centre += c.Position;
                uv += c.UV;
            }
            int middle = _positions.Count;
            _positions.Add(centre / corners.Length);
            _uvs.Add(uv / corners.Length);
            _colors.Add(corners[0].Color);
            for (int i = 0; i < corners.Length; i++)
                tris.Add((middle, first + i, first + (i + 1) % corners.Length, normal));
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
