using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Terrain;
using EnvCell = Lintel.World.Cells.EnvCell;

namespace Lintel.Render;

/// <summary>
/// Meshes built once per CellStruct, GfxObj and landblock terrain, keyed weakly by the source object so that
/// unloaded landblocks release theirs. Thread-safe.
/// </summary>
public sealed class MeshCache
{
    private readonly ConditionalWeakTable<CellStruct, Mesh> _cells = [];
    private readonly ConditionalWeakTable<EnvCell, Mesh> _envCells = [];
    private readonly ConditionalWeakTable<GfxObj, Mesh> _models = [];
    private readonly ConditionalWeakTable<LandblockTerrain, TerrainMesh> _terrain = [];

    public Mesh For(CellStruct cellStruct) => _cells.GetValue(cellStruct, MeshBuilder.FromCellStruct);

    public Mesh For(GfxObj gfxObj) => _models.GetValue(gfxObj, MeshBuilder.FromGfxObj);

    /// <summary>
    /// An EnvCell's mesh as it meets its neighbours: its CellStruct's, with the vertices of each loaded neighbour that lie
    /// on the boundary of the portal between them added to the edges there, so the two cells' walls and floors along a
    /// doorway or a hatch meet at the same points and the rasterizer leaves no crack between them (retail cells often
    /// differ there: a hatch's edge is one wall's full edge and part of the other's). A cell with no such vertex shares its
    /// CellStruct's mesh.
    /// </summary>
    public Mesh For(EnvCell cell, CellGraph graph)
    {
        ArgumentNullException.ThrowIfNull(cell);
        ArgumentNullException.ThrowIfNull(graph);
        return _envCells.GetValue(cell, c =>
        {
            var junctions = NeighbourJunctions(c, graph);
            var mesh = junctions.Count == 0 ? For(c.Structure.Source) : MeshBuilder.FromCellStruct(c.Structure.Source, junctions);
            var anchors = SharedPoints(c, mesh, graph);
            return anchors.Length == 0 ? mesh : mesh.WithAnchors(anchors);
        });
    }

    /// <summary>
    /// The mesh's vertices that are one point with another copy — a neighbour's across a portal, or another of the
    /// cell's own vertices — each drawn from that point's one owner: the copy of the lowest cell id, and within it the
    /// first in the cell's vertex list. Two copies of a shared corner are rarely the same real number: each is a float in
    /// its own cell's space (built from its own planes, or placed by its own frame), so they land a few ulps apart and a
    /// pixel centre can fall in the sliver between two edges that should be one (the hole oracle found one on the hostile
    /// tower's ramp). Drawn from one copy, the edges are identical and the fill rule closes the seam. A point three cells
    /// share across two portals takes the lowest copy each cell sees.
    /// </summary>
    private static MeshAnchor[] SharedPoints(EnvCell cell, Mesh mesh, CellGraph graph)
    {
        const double Tolerance = 1e-4;
        var copies = new List<(EnvCell Cell, Vector3 Local, double X, double Y, double Z)>();
        void Add(EnvCell c)
        {
            var rotation = new DoubleRotation(c.Frame.Orientation);
            var shift = Lintel.World.LandDefs.GetBlockOffset(cell.Id, c.Id); // a point of c's landblock in this one's frame is p + shift
            foreach (var v in c.Structure.Source.Vertices.Vertices)
            {
                var (x, y, z) = rotation.Rotate(v.Position.X, v.Position.Y, v.Position.Z);
                copies.Add((c, v.Position, x + c.Frame.Origin.X + shift.X, y + c.Frame.Origin.Y + shift.Y, z + c.Frame.Origin.Z + shift.Z));
            }
        }
        var cells = new List<EnvCell> { cell };
        foreach (var portal in cell.Portals)
            if (!portal.ExitsToOutside && graph.TryGetEnvCell(portal.OtherCell, out var other) && !cells.Exists(c => c.Id == other.Id)) cells.Add(other);
        if (cells.Count == 1 && !HasNearDuplicates(cell)) return [];
        foreach (var c in cells.OrderBy(c => c.Id.Value)) Add(c); // the first copy within tolerance is the owner

        var here = new DoubleRotation(cell.Frame.Orientation);
        var anchors = new List<MeshAnchor>();
        for (int i = 0; i < mesh.Positions.Length; i++)
        {
            var p = mesh.Positions[i];
            var (x, y, z) = here.Rotate(p.X, p.Y, p.Z);
            x += cell.Frame.Origin.X;
            y += cell.Frame.Origin.Y;
            z += cell.Frame.Origin.Z;
            foreach (var o in copies)
            {
                double dx = o.X - x, dy = o.Y - y, dz = o.Z - z;
                if (dx * dx + dy * dy + dz * dz > Tolerance * Tolerance) continue;
                if (o.Cell != cell || o.Local != p) anchors.Add(new MeshAnchor(i, o.Local, o.Cell.Frame, o.Cell.Id.Landblock));
                break;
            }
        }
        return [.. anchors];
    }

    /// <summary>Whether two of the cell's own vertices are one point a few ulps apart.</summary>
    private static bool HasNearDuplicates(EnvCell cell)
    {
        var v = cell.Structure.Source.Vertices.Vertices;
        for (int i = 0; i < v.Count; i++)
            for (int j = i + 1; j < v.Count; j++)
                if (v[i].Position != v[j].Position && Vector3.DistanceSquared(v[i].Position, v[j].Position) <= 1e-8f) return true;
        return false;
    }

    /// <summary>The neighbours' vertices on this cell's portal boundaries, in this cell's space (placed in double, so a shared point is the same float).</summary>
    private static List<Vector3> NeighbourJunctions(EnvCell cell, CellGraph graph)
    {
        const float Tolerance = 1e-4f;
        var found = new List<Vector3>();
        var here = new DoubleRotation(cell.Frame.Orientation);
        foreach (var portal in cell.Portals)
        {
            if (portal.ExitsToOutside || !graph.TryGetEnvCell(portal.OtherCell, out var other)) continue;
            var outline = cell.Structure.PortalPolygons[portal.PolygonIndex].Vertices;
            var there = new DoubleRotation(other.Frame.Orientation);
            var shift = Lintel.World.LandDefs.GetBlockOffset(cell.Id, other.Id); // a point of the other's landblock in this one's frame is p + shift
            foreach (var v in other.Structure.Source.Vertices.Vertices)
            {
                var (wx, wy, wz) = there.Rotate(v.Position.X, v.Position.Y, v.Position.Z);
                var (lx, ly, lz) = here.Unrotate(
                    wx + other.Frame.Origin.X + shift.X - cell.Frame.Origin.X,
                    wy + other.Frame.Origin.Y + shift.Y - cell.Frame.Origin.Y,
                    wz + other.Frame.Origin.Z + shift.Z - cell.Frame.Origin.Z);
                var local = new Vector3((float)lx, (float)ly, (float)lz);
                for (int i = 0; i < outline.Length; i++)
                {
                    var a = outline[i];
                    var e = outline[(i + 1) % outline.Length] - a;
                    float len2 = e.LengthSquared();
                    if (len2 < 1e-12f) continue;
                    float t = Math.Clamp(Vector3.Dot(local - a, e) / len2, 0, 1);
                    if (Vector3.DistanceSquared(a + e * t, local) > Tolerance * Tolerance) continue;
                    found.Add(local);
                    break;
                }
            }
        }
        return found;
    }

    public Mesh For(LandblockTerrain terrain, TerrainPalette palette)
    {
        if (_terrain.TryGetValue(terrain, out var cached) && ReferenceEquals(cached.Palette, palette)) return cached.Mesh;
        var built = new TerrainMesh(palette, MeshBuilder.FromTerrain(terrain, palette));
        _terrain.AddOrUpdate(terrain, built);
        return built.Mesh;
    }

    private sealed record TerrainMesh(TerrainPalette Palette, Mesh Mesh);
}
