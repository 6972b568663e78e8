using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Terrain;
using EnvCell = Lintel.World.Cells.EnvCell;

namespace Lintel.Render;

/// <summary>
/// Meshes built once per CellStruct, GfxObj, EnvCell and landblock terrain, keyed weakly by the source object, so a
/// mesh lives exactly as long as what it was built from. Made over a <see cref="CellGraph"/>, it charges each mesh to
/// the graph's memory budget with its source: a GfxObj's or a CellStruct's to the portal record (in the graph's
/// <see cref="CellGraph.Records"/>), an EnvCell's own and a terrain's to their landblock; evicting the record or
/// unloading the landblock releases the mesh. Thread-safe; a cached mesh is found without allocating.
/// </summary>
public sealed class MeshCache
{
    private readonly CellGraph? _graph;
    private readonly ConditionalWeakTable<CellStruct, Mesh> _cells = [];
    private readonly ConditionalWeakTable<EnvCell, Mesh> _envCells = [];
    private readonly ConditionalWeakTable<GfxObj, Mesh> _models = [];
    private readonly ConditionalWeakTable<LandblockTerrain, TerrainMesh> _terrain = [];

    /// <summary>A cache that charges nothing to any budget (synthetic scenes, one-off exports).</summary>
    public MeshCache()
    {
    }

    /// <summary>A cache whose meshes are charged to <paramref name="graph"/>'s memory budget with what they were built from.</summary>
    public MeshCache(CellGraph graph)
    {
        ArgumentNullException.ThrowIfNull(graph);
        _graph = graph;
    }

    /// <summary>A CellStruct's mesh (not charged to a budget: use <see cref="For(CellStructure)"/> for a world's cells).</summary>
    public Mesh For(CellStruct cellStruct) => _cells.GetValue(cellStruct, MeshBuilder.FromCellStruct);

    /// <summary>A cell structure's mesh, charged to its Environment record.</summary>
    public Mesh For(CellStructure structure)
    {
        ArgumentNullException.ThrowIfNull(structure);
        return For(structure, _graph);
    }

    private Mesh For(CellStructure structure, CellGraph? graph)
    {
        return _cells.TryGetValue(structure.Source, out var cached) ? cached : Build(structure, graph);
    }

    // The misses are methods of their own: a lambda's captured locals would otherwise be allocated on every call.
    private Mesh Build(CellStructure structure, CellGraph? graph)
    {
        var built = MeshBuilder.FromCellStruct(structure.Source);
        var kept = _cells.GetValue(structure.Source, _ => built);
        if (ReferenceEquals(kept, built)) graph?.Records?.ChargeDerived(structure.EnvironmentId, built.EstimatedBytes);
        return kept;
    }

    public Mesh For(GfxObj gfxObj) => _models.TryGetValue(gfxObj, out var cached) ? cached : Build(gfxObj);

    private Mesh Build(GfxObj gfxObj)
    {
        var built = MeshBuilder.FromGfxObj(gfxObj);
        var kept = _models.GetValue(gfxObj, _ => built);
        if (ReferenceEquals(kept, built)) _graph?.Records?.ChargeDerived(gfxObj, built.EstimatedBytes);
        return kept;
    }

    /// <summary>
    /// An EnvCell's mesh as it meets its neighbours: its CellStruct's, with the vertices of each loaded neighbour that lie
    /// on the boundary of the portal between them added to the edges there, so the two cells' walls and floors along a
    /// doorway or a hatch meet at the same points and the rasterizer leaves no crack between them (retail cells often
    /// differ there: a hatch's edge is one wall's full edge and part of the other's). A cell with no such vertex shares its
    /// CellStruct's mesh. What the cell's own mesh adds is charged to its landblock in <paramref name="graph"/>.
    /// </summary>
    public Mesh For(EnvCell cell, CellGraph graph)
    {
        ArgumentNullException.ThrowIfNull(cell);
        ArgumentNullException.ThrowIfNull(graph);
        return _envCells.TryGetValue(cell, out var cached) ? cached : Build(cell, graph);
    }

    private Mesh Build(EnvCell cell, CellGraph graph)
    {
        var shared = For(cell.Structure, graph);
        var junctions = NeighbourJunctions(cell, graph);
        var mesh = junctions.Count == 0 ? shared : MeshBuilder.FromCellStruct(cell.Structure.Source, junctions);
        var anchors = SharedPoints(cell, mesh, graph);
        var built = anchors.Length == 0 ? mesh : mesh.WithAnchors(anchors);
        var kept = _envCells.GetValue(cell, _ => built);
        if (ReferenceEquals(kept, built) && !ReferenceEquals(built, shared))
            ChargeLandblock(graph, cell.Id.Landblock, b => ReferenceEquals(b.FindEnvCell(cell.Id), cell), (mesh == shared ? 0 : mesh.EstimatedBytes) + (anchors.Length == 0 ? 0 : built.AnchorBytes));
        return kept;
    }

    /// <summary>Charges <paramref name="bytes"/> to landblock <paramref name="id"/> of <paramref name="graph"/> if it is loaded and <paramref name="owns"/> the source.</summary>
    private static void ChargeLandblock(CellGraph graph, ushort id, Func<Landblock, bool> owns, long bytes)
    {
        if (!graph.IsLoaded(id)) return;
        try
        {
            if (graph.GetLandblock(id) is { } block && owns(block)) graph.ChargeDerived(block, bytes);
        }
        catch (Exception e) when (e is WorldDataException or Lintel.Dat.DatFormatException)
        {
            // unloaded and failing to load again meanwhile: nothing to charge
        }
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
            foreach (var v in c.Structure.Source.Vertices.Vertices)
            {
                var (x, y, z) = InLandblockOf(cell, c, rotation, v.Position);
                copies.Add((c, v.Position, x, y, z));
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
            var (x, y, z) = InLandblockOf(cell, cell, here, p);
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

    /// <summary>
    /// A point of <paramref name="cell"/>'s space placed by its frame (<paramref name="rotation"/> its orientation's) into
    /// <paramref name="frameOf"/>'s landblock frame, in double, so that copies of one point from any cell compare exactly.
    /// </summary>
    private static (double X, double Y, double Z) InLandblockOf(EnvCell frameOf, EnvCell cell, in DoubleRotation rotation, Vector3 local)
    {
        var shift = Lintel.World.LandDefs.GetBlockOffset(frameOf.Id, cell.Id); // a point of cell's landblock in frameOf's is p + shift
        var (x, y, z) = rotation.Rotate(local.X, local.Y, local.Z);
        var o = cell.Frame.Origin;
        return (x + o.X + shift.X, y + o.Y + shift.Y, z + o.Z + shift.Z);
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
            foreach (var v in other.Structure.Source.Vertices.Vertices)
            {
                var (wx, wy, wz) = InLandblockOf(cell, other, there, v.Position);
                var (lx, ly, lz) = here.Unrotate(wx - cell.Frame.Origin.X, wy - cell.Frame.Origin.Y, wz - cell.Frame.Origin.Z);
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

    /// <summary>A landblock terrain's mesh (not charged to a budget: use <see cref="For(Landblock, TerrainPalette)"/> for a graph's landblock).</summary>
    public Mesh For(LandblockTerrain terrain, TerrainPalette palette) => Terrain(terrain, palette, out _);

    /// <summary>A loaded landblock's terrain mesh, charged to the landblock in the cache's graph.</summary>
    public Mesh For(Landblock landblock, TerrainPalette palette)
    {
        ArgumentNullException.ThrowIfNull(landblock);
        var mesh = Terrain(landblock.Terrain, palette, out bool built);
        if (built) _graph?.ChargeDerived(landblock, mesh.EstimatedBytes);
        return mesh;
    }

    private Mesh Terrain(LandblockTerrain terrain, TerrainPalette palette, out bool built)
    {
        built = false;
        bool had = _terrain.TryGetValue(terrain, out var cached);
        if (had && ReferenceEquals(cached!.Palette, palette)) return cached.Mesh;
        var made = new TerrainMesh(palette, MeshBuilder.FromTerrain(terrain, palette));
        _terrain.AddOrUpdate(terrain, made);
        built = !had; // another palette's mesh replaced is the same size: charged once
        return made.Mesh;
    }

    private sealed record TerrainMesh(TerrainPalette Palette, Mesh Mesh);
}
