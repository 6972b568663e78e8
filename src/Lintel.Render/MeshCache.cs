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
            return junctions.Count == 0 ? For(c.Structure.Source) : MeshBuilder.FromCellStruct(c.Structure.Source, junctions);
        });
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
