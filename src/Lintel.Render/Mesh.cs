using System.Numerics;

namespace Lintel.Render;

/// <summary>
/// Triangles of one model in its own space (cell, GfxObj or landblock), ready to draw: corners carry their
/// own UV (AC picks a UV per polygon corner), triangles are grouped into parts by surface and sidedness.
/// Immutable; built once per CellStruct / GfxObj / terrain and shared.
/// </summary>
public sealed class Mesh
{
    public Mesh(Vector3[] positions, Vector2[] uvs, Rgba[]? colors, int[] indices, Vector3[] triangleNormals, MeshPart[] parts)
    {
        if (uvs.Length != positions.Length) throw new ArgumentException("one UV per position", nameof(uvs));
        if (colors != null && colors.Length != positions.Length) throw new ArgumentException("one colour per position", nameof(colors));
        if (indices.Length % 3 != 0 || triangleNormals.Length != indices.Length / 3)
            throw new ArgumentException("three indices and one normal per triangle", nameof(triangleNormals));
        Positions = positions;
        UVs = uvs;
        Colors = colors;
        Indices = indices;
        TriangleNormals = triangleNormals;
        Parts = parts;
    }

    public static Mesh Empty { get; } = new([], [], null, [], [], []);

    public Vector3[] Positions { get; }
    public Vector2[] UVs { get; }

    /// <summary>Per-vertex colours (terrain), or null for white.</summary>
    public Rgba[]? Colors { get; }

    public int[] Indices { get; }

    /// <summary>Per triangle: the unit normal of its source polygon, pointing to the side that is drawn.</summary>
    public Vector3[] TriangleNormals { get; }

    public MeshPart[] Parts { get; }

    public int TriangleCount => TriangleNormals.Length;
}

/// <summary>
/// A run of triangles sharing a surface. <paramref name="SurfaceIndex"/> indexes the owner's surface list
/// (EnvCell.SurfaceIds, GfxObj.Surfaces), −1 for none (white, vertex colours only). Two-sided parts are not
/// back-face culled.
/// </summary>
public readonly record struct MeshPart(int SurfaceIndex, int FirstTriangle, int TriangleCount, bool TwoSided);
