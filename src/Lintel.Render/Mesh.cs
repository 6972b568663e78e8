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

    /// <summary>
    /// Vertices an EnvCell shares with a neighbour whose own copy of the point is the one both draw (see
    /// <see cref="MeshCache.For(Lintel.World.Cells.EnvCell, Lintel.World.CellGraph)"/>); empty for every other mesh.
    /// </summary>
    internal MeshAnchor[] Anchors { get; init; } = [];

    /// <summary>The same triangles with <paramref name="anchors"/> (the arrays are shared, not copied).</summary>
    internal Mesh WithAnchors(MeshAnchor[] anchors) => new(Positions, UVs, Colors, Indices, TriangleNormals, Parts) { Anchors = anchors };

    public Vector3[] Positions { get; }
    public Vector2[] UVs { get; }

    /// <summary>Per-vertex colours (terrain), or null for white.</summary>
    public Rgba[]? Colors { get; }

    public int[] Indices { get; }

    /// <summary>Per triangle: the unit normal of its source polygon, pointing to the side that is drawn.</summary>
    public Vector3[] TriangleNormals { get; }

    public MeshPart[] Parts { get; }

    public int TriangleCount => TriangleNormals.Length;

    /// <summary>Estimated managed bytes of the mesh's own arrays (for the graph's memory budget; a mesh made <see cref="WithAnchors"/> shares the rest).</summary>
    internal long EstimatedBytes => 64 + 5 * 24 + Positions.Length * 12L + UVs.Length * 8L + (Colors?.Length ?? 0) * 4L + Indices.Length * 4L
        + TriangleNormals.Length * 12L + Parts.Length * 16L;

    /// <summary>Estimated bytes of what this mesh adds to the one it was made from <see cref="WithAnchors"/>.</summary>
    internal long AnchorBytes => 64 + 24 + Anchors.Length * 48L;
}

/// <summary>
/// A run of triangles sharing a surface. <paramref name="SurfaceIndex"/> indexes the owner's surface list
/// (EnvCell.SurfaceIds, GfxObj.Surfaces), −1 for none (white, vertex colours only). Two-sided parts are not
/// back-face culled.
/// </summary>
public readonly record struct MeshPart(int SurfaceIndex, int FirstTriangle, int TriangleCount, bool TwoSided);

/// <summary>
/// A mesh vertex drawn where another cell puts the same point: <paramref name="Local"/> in the owner's cell space,
/// placed by the owner's frame exactly as the owner's own draw places it, so both cells' edges meet bit for bit.
/// </summary>
internal readonly record struct MeshAnchor(int Index, Vector3 Local, Lintel.World.AFrame OwnerFrame, ushort OwnerLandblock);

