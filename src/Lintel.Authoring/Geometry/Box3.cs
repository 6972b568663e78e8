using System.Numerics;

namespace Lintel.Authoring;

/// <summary>An axis-aligned box in structure space (metres), Min ≤ Max on every axis.</summary>
public readonly record struct Box3
{
    public Box3(Vector3 min, Vector3 max)
    {
        if (!(min.X < max.X && min.Y < max.Y && min.Z < max.Z))
            throw new ArgumentException($"a box needs Min < Max on every axis, got {min} .. {max}");
        Min = min;
        Max = max;
    }

    public Vector3 Min { get; }
    public Vector3 Max { get; }

    public Vector3 Size => Max - Min;
    public Vector3 Center => (Min + Max) * 0.5f;

    /// <summary>From a minimum corner and a size.</summary>
    public static Box3 FromSize(Vector3 min, Vector3 size) => new(min, min + size);

    /// <summary>Coordinate of the box along an axis (0 = x, 1 = y, 2 = z) at its min or max side.</summary>
    public float Side(int axis, bool max) => Get(max ? Max : Min, axis);

    /// <summary>True when the interiors overlap by more than <paramref name="tolerance"/> on every axis.</summary>
    public bool InteriorsOverlap(Box3 other, float tolerance) =>
        Min.X < other.Max.X - tolerance && other.Min.X < Max.X - tolerance &&
        Min.Y < other.Max.Y - tolerance && other.Min.Y < Max.Y - tolerance &&
        Min.Z < other.Max.Z - tolerance && other.Min.Z < Max.Z - tolerance;

    public Box3 Union(Box3 other) => new(Vector3.Min(Min, other.Min), Vector3.Max(Max, other.Max));

    internal static float Get(Vector3 v, int axis) => axis switch { 0 => v.X, 1 => v.Y, _ => v.Z };

    internal static Vector3 With(Vector3 v, int axis, float value) => axis switch
    {
        0 => new Vector3(value, v.Y, v.Z),
        1 => new Vector3(v.X, value, v.Z),
        _ => new Vector3(v.X, v.Y, value),
    };

    public override string ToString() => $"[{Min} .. {Max}]";
}
