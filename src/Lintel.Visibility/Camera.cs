using System.Numerics;
using Lintel.World;

namespace Lintel.Visibility;

/// <summary>
/// A camera: the eye in the landblock-local frame of <see cref="Landblock"/>, a heading (yaw, degrees, 0 = +Y
/// north, 90 = +X east, as retail headings), a pitch (degrees, positive looks up) and a vertical field of view.
/// Screen space is normalised device coordinates: x right and y up, each in [−1, 1].
/// </summary>
public readonly record struct Camera(ushort Landblock, Vector3 Eye, float YawDegrees, float PitchDegrees, float FovYDegrees, float Aspect)
{
    public const float NearPlane = 0.05f;
    public const float FarPlane = 2000f;

    /// <summary>"Camera { Landblock = 0xA9B4, Eye = …, … }": the landblock in hex, as every id Lintel prints.</summary>
    private bool PrintMembers(System.Text.StringBuilder builder)
    {
        builder.Append(System.Globalization.CultureInfo.InvariantCulture, $"Landblock = 0x{Landblock:X4}, Eye = {Eye}, YawDegrees = {YawDegrees}, PitchDegrees = {PitchDegrees}, FovYDegrees = {FovYDegrees}, Aspect = {Aspect}");
        return true;
    }

    /// <summary>Unit view direction in the landblock frame.</summary>
    public Vector3 Forward
    {
        get
        {
            float yaw = YawDegrees * MathF.PI / 180, pitch = PitchDegrees * MathF.PI / 180;
            return new Vector3(MathF.Sin(yaw) * MathF.Cos(pitch), MathF.Cos(yaw) * MathF.Cos(pitch), MathF.Sin(pitch));
        }
    }

    public Vector3 Right => Vector3.Normalize(Vector3.Cross(Forward, Vector3.UnitZ) is var r && r.LengthSquared() < 1e-8f ? Vector3.UnitX : Vector3.Cross(Forward, Vector3.UnitZ));

    public Vector3 Up => Vector3.Cross(Right, Forward);

    /// <summary>A point of this camera's landblock into camera space: x right, y up, z forward (depth).</summary>
    public Vector3 ToCamera(Vector3 point)
    {
        var d = point - Eye;
        return new Vector3(Vector3.Dot(d, Right), Vector3.Dot(d, Up), Vector3.Dot(d, Forward));
    }

    /// <summary>tan(fov/2): the half-height of the screen at depth 1.</summary>
    public float TanHalfFov => MathF.Tan(FovYDegrees * MathF.PI / 360);

    /// <summary>A camera-space point with depth &gt; 0 to screen (NDC).</summary>
    public Vector2 ToScreen(Vector3 cameraSpace)
    {
        float t = TanHalfFov;
        return new Vector2(cameraSpace.X / (cameraSpace.Z * t * Aspect), cameraSpace.Y / (cameraSpace.Z * t));
    }

    /// <summary>The same camera, its eye re-expressed in another landblock's frame.</summary>
    public Camera InLandblock(ushort landblock)
    {
        if (landblock == Landblock) return this;
        var from = CellId.FromParts((byte)(Landblock >> 8), (byte)Landblock, 0xFFFF);
        var to = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, 0xFFFF);
        return this with { Landblock = landblock, Eye = Eye - LandDefs.GetBlockOffset(from, to) };
    }
}
