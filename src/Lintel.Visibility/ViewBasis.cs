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

    /// <summary>
    /// A point given relative to the eye into homogeneous clip space (x·InvX, y·InvY, depth): the view pyramid is |x| ≤ w, |y| ≤ w, and the
    /// screen point is (x, y) / w.
    /// </summary>
    public Vector3 FromEyeToClip(Vector3 d) => new(Vector3.Dot(d, Right) * InvX, Vector3.Dot(d, Up) * InvY, Vector3.Dot(d, Forward));

    /// <summary>The dot of a direction with the view ray through NDC (x, y), as a + b·x + c·y.</summary>
    public (float A, float B, float C) RayDot(Vector3 direction) =>
        (Vector3.Dot(direction, Forward), Vector3.Dot(direction, Right) / InvX, Vector3.Dot(direction, Up) / InvY);
}
