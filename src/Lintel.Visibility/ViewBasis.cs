using System.Numerics;

namespace Lintel.Visibility;

/// <summary>A camera's basis computed once per traversal (the properties of <see cref="Camera"/> recompute trigonometry on every call).</summary>
internal readonly struct ViewBasis
{
    public ViewBasis(in Camera camera)
    {
        Eye = camera.Eye;
        Forward = camera.Forward;
        Right = camera.Right;
        Up = Vector3.Cross(Right, Forward);
        float t = camera.TanHalfFov;
        InvX = 1 / (t * camera.Aspect);
        InvY = 1 / t;
    }

    public Vector3 Eye { get; }
    public Vector3 Forward { get; }
    public Vector3 Right { get; }
    public Vector3 Up { get; }
    private float InvX { get; }
    private float InvY { get; }

    public Vector3 ToCamera(Vector3 point)
    {
        var d = point - Eye;
        return new Vector3(Vector3.Dot(d, Right), Vector3.Dot(d, Up), Vector3.Dot(d, Forward));
    }

    public Vector2 ToScreen(Vector3 c) => new(c.X * InvX / c.Z, c.Y * InvY / c.Z);
}
