using System.Numerics;

namespace Lintel.Authoring;

/// <summary>One polygon of a mesh: vertices wound counter-clockwise around its front normal, a surface index and sides type.</summary>
internal sealed record MeshPolygon(Vector3[] Vertices, short Surface, int SidesType);

/// <summary>
/// Geometry before it becomes a CellStruct or GfxObj: drawing polygons, physics polygons and portal polygons
/// (drawing polygons too, listed separately in portal-index order).
/// </summary>
internal sealed class Mesh
{
    /// <summary>Single-sided: drawn and collided from the front only (retail "Landblock" = 0 cull mode).</summary>
    public const int SingleSided = 0;

    /// <summary>Two-sided with one material (SidesType 1): portal polygons, seen and stencilled from either side.</summary>
    public const int TwoSided = 1;

    public List<MeshPolygon> Drawing { get; } = [];
    public List<MeshPolygon> Physics { get; } = [];
    public List<MeshPolygon> Portals { get; } = [];

    public Mesh Translated(Vector3 offset)
    {
        var m = new Mesh();
        m.Drawing.AddRange(Drawing.Select(p => Move(p, offset)));
        m.Physics.AddRange(Physics.Select(p => Move(p, offset)));
        m.Portals.AddRange(Portals.Select(p => Move(p, offset)));
        return m;
    }

    private static MeshPolygon Move(MeshPolygon p, Vector3 offset) => p with { Vertices = [.. p.Vertices.Select(v => v + offset)] };

    /// <summary>Reverses the winding if needed so the polygon's normal points along <paramref name="facing"/>.</summary>
    public static Vector3[] Facing(Vector3[] vertices, Vector3 facing)
    {
        var n = Vector3.Zero;
        for (int i = 1; i + 1 < vertices.Length; i++)
            n += Vector3.Cross(vertices[i] - vertices[0], vertices[i + 1] - vertices[0]);
        if (Vector3.Dot(n, facing) < 0) Array.Reverse(vertices);
        return vertices;
    }
}
