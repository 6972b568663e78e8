using System.Numerics;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Render;

/// <summary>
/// Where a mesh is drawn from: its placement in the camera's landblock frame and the camera, kept in double until the
/// point relative to the eye is known. A world point two meshes share (the edge where a cell's floor meets the next
/// cell's under a doorway) reaches the same double value from either cell's frame, so both round it to the same
/// camera-space float and the rasterizer's shared-edge rule closes the seam between them; a float matrix product would
/// round it differently in each.
/// </summary>
internal readonly struct MeshPlacement
{
    private readonly DoubleRotation _r;
    private readonly double _ox, _oy, _oz; // origin − eye, camera landblock frame
    private readonly Vector3 _scale, _right, _up, _forward;
    private readonly Camera _camera;

    /// <summary>A mesh of <paramref name="landblock"/> placed by <paramref name="frame"/> and scaled per axis in model space first.</summary>
    public MeshPlacement(Camera camera, ushort landblock, AFrame frame, Vector3 scale)
    {
        var from = CellId.FromParts((byte)(camera.Landblock >> 8), (byte)camera.Landblock, CellId.LandBlockPart);
        var to = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, CellId.LandBlockPart);
        var shift = LandDefs.GetBlockOffset(from, to);
        _ox = (double)frame.Origin.X + shift.X - camera.Eye.X;
        _oy = (double)frame.Origin.Y + shift.Y - camera.Eye.Y;
        _oz = (double)frame.Origin.Z + shift.Z - camera.Eye.Z;
        _r = new DoubleRotation(frame.Orientation);
        _scale = scale;
        _right = camera.Right;
        _up = camera.Up;
        _forward = camera.Forward;
        _camera = camera;
        Matrix = Matrix4x4.CreateScale(scale) * FrameRenderer.ModelToCamera(camera, landblock, frame);
    }

    /// <summary>The same transform as a float matrix (for normals).</summary>
    public Matrix4x4 Matrix { get; }

    /// <summary>A point of another mesh placed by <paramref name="frame"/> into camera space, bit for bit as that mesh's own placement puts it.</summary>
    public Vector3 ToCameraAs(AFrame frame, ushort landblock, Vector3 model) => new MeshPlacement(_camera, landblock, frame, Vector3.One).ToCamera(model);

    /// <summary>A model-space point into camera space (x right, y up, z forward).</summary>
    public Vector3 ToCamera(Vector3 model)
    {
        var (x, y, z) = _r.Rotate(model.X * (double)_scale.X, model.Y * (double)_scale.Y, model.Z * (double)_scale.Z);
        var d = new Vector3((float)(x + _ox), (float)(y + _oy), (float)(z + _oz));
        return new Vector3(Vector3.Dot(d, _right), Vector3.Dot(d, _up), Vector3.Dot(d, _forward));
    }
}

/// <summary>A unit quaternion's rotation as a double-precision matrix (v' = R·v), with its inverse (the transpose).</summary>
internal readonly struct DoubleRotation
{
    private readonly double _r00, _r01, _r02, _r10, _r11, _r12, _r20, _r21, _r22;

    public DoubleRotation(Quaternion q)
    {
        double x = q.X, y = q.Y, z = q.Z, w = q.W;
        double n = x * x + y * y + z * z + w * w;
        double s = n > 0 ? 2 / n : 0;
        _r00 = 1 - s * (y * y + z * z);
        _r01 = s * (x * y - z * w);
        _r02 = s * (x * z + y * w);
        _r10 = s * (x * y + z * w);
        _r11 = 1 - s * (x * x + z * z);
        _r12 = s * (y * z - x * w);
        _r20 = s * (x * z - y * w);
        _r21 = s * (y * z + x * w);
        _r22 = 1 - s * (x * x + y * y);
    }

    public (double X, double Y, double Z) Rotate(double x, double y, double z) =>
        (_r00 * x + _r01 * y + _r02 * z, _r10 * x + _r11 * y + _r12 * z, _r20 * x + _r21 * y + _r22 * z);

    public (double X, double Y, double Z) Unrotate(double x, double y, double z) =>
        (_r00 * x + _r10 * y + _r20 * z, _r01 * x + _r11 * y + _r21 * z, _r02 * x + _r12 * y + _r22 * z);
}
