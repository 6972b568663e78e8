using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Converts a mesh into dat polygons over one shared vertex array. Vertices are shared where position, normal
/// and UV agree (pieces of one wall share their corners). Each vertex carries one UV, a planar projection of its
/// local position onto the two axes the polygon faces least (so textures line up across a wall's pieces); every
/// polygon stores positive UV indices (all 0) and no stippling. Drawing polygons get ids 0…, the portal polygons
/// follow them (so portal i is drawing polygon <c>PortalIds[i]</c>); physics polygons get ids 0… of their own.
/// </summary>
internal sealed class MeshAssembler
{
    private readonly float _uvScale;
    private readonly Dictionary<(Vector3, Vector3, Vector2), ushort> _index = [];

    public MeshAssembler(float metresPerRepeat) => _uvScale = 1 / metresPerRepeat;

    public VertexArray Vertices { get; } = new();
    public List<Polygon> Drawing { get; } = [];
    public List<Polygon> Physics { get; } = [];
    public List<ushort> PortalIds { get; } = [];

    /// <summary>The polygons as BSP input (vertex positions by id).</summary>
    public List<BspPolygon> DrawingBspInput { get; } = [];
    public List<BspPolygon> PortalBspInput { get; } = [];
    public List<BspPolygon> PhysicsBspInput { get; } = [];

    public static MeshAssembler Assemble(Mesh mesh, float metresPerRepeat)
    {
        var a = new MeshAssembler(metresPerRepeat);
        foreach (var p in mesh.Drawing) a.DrawingBspInput.Add(a.Add(a.Drawing, p));
        foreach (var p in mesh.Portals)
        {
            var bsp = a.Add(a.Drawing, p);
            a.PortalIds.Add(bsp.Id);
            a.PortalBspInput.Add(bsp);
        }
        foreach (var p in mesh.Physics) a.PhysicsBspInput.Add(a.Add(a.Physics, p));
        return a;
    }

    private BspPolygon Add(List<Polygon> list, MeshPolygon p)
    {
        if (list.Count >= ushort.MaxValue) throw new InvalidOperationException("more polygons than a u16 id can number");
        var normal = Vector3.Normalize(Lintel.World.Plane.FromPolygon(p.Vertices).Normal);
        var ids = p.Vertices.Select(v => VertexId(v, normal)).ToArray();
        var poly = new Polygon
        {
            Id = (ushort)list.Count,
            Stippling = 0,
            SidesType = p.SidesType,
            PosSurface = p.Surface,
            NegSurface = p.Surface,
            VertexIds = ids,
            PosUVIndices = [.. ids.Select(_ => (byte)0)],
        };
        list.Add(poly);
        return new BspPolygon(poly.Id, p.Vertices);
    }

    private ushort VertexId(Vector3 position, Vector3 normal)
    {
        var uv = Project(position, normal) * _uvScale;
        var key = (position, normal, uv);
        if (_index.TryGetValue(key, out var id)) return id;
        if (Vertices.Vertices.Count >= ushort.MaxValue) throw new InvalidOperationException("more vertices than a u16 id can number");
        id = (ushort)Vertices.Vertices.Count;
        Vertices.Vertices.Add(new SWVertex { Id = id, Position = position, Normal = normal, UVs = [uv] });
        _index[key] = id;
        return id;
    }

    private static Vector2 Project(Vector3 p, Vector3 n)
    {
        var a = Vector3.Abs(n);
        if (a.Z >= a.X && a.Z >= a.Y) return new Vector2(p.X, p.Y);
        return a.X >= a.Y ? new Vector2(p.Y, -p.Z) : new Vector2(p.X, -p.Z);
    }
}
