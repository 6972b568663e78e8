using System.Numerics;

namespace Lintel.Render;

/// <summary>Directional light for flat shading, given in camera space; null direction = unlit.</summary>
/// <param name="Ambient">Brightness of a face turned away from the light.</param>
public readonly record struct Shading(Vector3? LightInCamera, float Ambient = 0.55f)
{
    public static Shading Unlit => new(null);

    /// <summary>The factor for a face with this camera-space unit normal.</summary>
    public float For(Vector3 normal) =>
        LightInCamera is { } l ? Ambient + (1 - Ambient) * MathF.Max(0, Vector3.Dot(normal, l)) : 1f;
}

/// <summary>
/// Draws a <see cref="Mesh"/> placed by a model→camera transform: resolves each part's material through the
/// owner's surface list, culls back faces of one-sided parts, applies flat shading, and sends the triangles to
/// the rasterizer — opaque parts first, then translucent ones. Reuses one vertex buffer across draws.
/// </summary>
public sealed class MeshRenderer
{
    private readonly SoftwareRasterizer _raster;
    private readonly Material _missing = Material.Fallback();
    private Vector3[] _camera = new Vector3[256];

    public MeshRenderer(SoftwareRasterizer raster)
    {
        ArgumentNullException.ThrowIfNull(raster);
        _raster = raster;
    }

    /// <param name="surfaceIds">The owner's surface ids (EnvCell.SurfaceIds, GfxObj.Surfaces); parts with index −1 need none.</param>
    public void Draw(Mesh mesh, Matrix4x4 modelToCamera, IReadOnlyList<uint>? surfaceIds, IMaterialSource materials, Shading shading)
    {
        ArgumentNullException.ThrowIfNull(mesh);
        ArgumentNullException.ThrowIfNull(materials);
        if (mesh.TriangleCount == 0) return;
        if (_camera.Length < mesh.Positions.Length) _camera = new Vector3[Math.Max(mesh.Positions.Length, _camera.Length * 2)];
        for (int i = 0; i < mesh.Positions.Length; i++) _camera[i] = Vector3.Transform(mesh.Positions[i], modelToCamera);
        DrawParts(mesh, modelToCamera, surfaceIds, materials, shading);
    }

    /// <summary>As <see cref="Draw(Mesh, Matrix4x4, IReadOnlyList{uint}?, IMaterialSource, Shading)"/>, with each vertex placed relative to the eye in double (seams between meshes close).</summary>
    internal void Draw(Mesh mesh, in MeshPlacement placement, IReadOnlyList<uint>? surfaceIds, IMaterialSource materials, Shading shading)
    {
        if (mesh.TriangleCount == 0) return;
        if (_camera.Length < mesh.Positions.Length) _camera = new Vector3[Math.Max(mesh.Positions.Length, _camera.Length * 2)];
        for (int i = 0; i < mesh.Positions.Length; i++) _camera[i] = placement.ToCamera(mesh.Positions[i]);
        foreach (var a in mesh.Anchors) _camera[a.Index] = placement.ToCameraAs(a.OwnerFrame, a.OwnerLandblock, a.Local);
        DrawParts(mesh, placement.Matrix, surfaceIds, materials, shading);
    }

    private void DrawParts(Mesh mesh, Matrix4x4 modelToCamera, IReadOnlyList<uint>? surfaceIds, IMaterialSource materials, Shading shading)
    {

        // Two passes so that translucent parts blend over this mesh's opaque ones.
        for (int pass = 0; pass < 2; pass++)
        {
            foreach (var part in mesh.Parts)
            {
                var material = Resolve(part.SurfaceIndex, surfaceIds, materials);
                if ((material.Blend == MaterialBlend.Translucent) != (pass == 1)) continue;
                DrawPart(mesh, part, material, modelToCamera, material.Luminous ? Shading.Unlit : shading);
            }
        }
    }

    private void DrawPart(Mesh mesh, MeshPart part, Material material, Matrix4x4 modelToCamera, Shading shading)
    {
        var indices = mesh.Indices;
        var colors = mesh.Colors;
        for (int t = part.FirstTriangle, end = part.FirstTriangle + part.TriangleCount; t < end; t++)
        {
            int i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
            var p0 = _camera[i0];
            var normal = Vector3.Normalize(Vector3.TransformNormal(mesh.TriangleNormals[t], modelToCamera));
            // The eye is the camera-space origin: the drawn side faces it when n·(eye − p) > 0.
            float facing = -Vector3.Dot(normal, p0);
            if (facing <= 0)
            {
                if (!part.TwoSided) continue;
                normal = -normal;
            }
            float s = shading.For(normal);
            _raster.DrawTriangle(
                Vertex(mesh, colors, i0, p0, s),
                Vertex(mesh, colors, i1, _camera[i1], s),
                Vertex(mesh, colors, i2, _camera[i2], s),
                material);
        }
    }

    private static RasterVertex Vertex(Mesh mesh, Rgba[]? colors, int i, Vector3 cameraPosition, float shade)
    {
        var c = colors == null ? Vector3.One : new Vector3(colors[i].R, colors[i].G, colors[i].B) * (1f / 255);
        return new RasterVertex(cameraPosition, mesh.UVs[i], c * shade);
    }

    private Material Resolve(int surfaceIndex, IReadOnlyList<uint>? surfaceIds, IMaterialSource materials)
    {
        if (surfaceIndex < 0) return Material.White;
        if (surfaceIds == null || surfaceIndex >= surfaceIds.Count) return _missing;
        return materials.GetMaterial(surfaceIds[surfaceIndex]);
    }
}
