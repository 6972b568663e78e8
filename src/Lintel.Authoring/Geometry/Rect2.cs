using System.Numerics;

namespace Lintel.Authoring;

/// <summary>A rectangle in a face's (u, v) coordinates, U0 &lt; U1 and V0 &lt; V1.</summary>
internal readonly record struct Rect2(float U0, float V0, float U1, float V1)
{
    public float Width => U1 - U0;
    public float Height => V1 - V0;
    public Vector2 Center => new((U0 + U1) * 0.5f, (V0 + V1) * 0.5f);

    public bool IsValid(float tolerance) => U1 - U0 > tolerance && V1 - V0 > tolerance;

    /// <summary>The overlap of two rectangles (may be invalid when they do not overlap).</summary>
    public Rect2 Intersect(Rect2 o) => new(MathF.Max(U0, o.U0), MathF.Max(V0, o.V0), MathF.Min(U1, o.U1), MathF.Min(V1, o.V1));

    public bool Contains(Rect2 inner, float tolerance) =>
        inner.U0 >= U0 - tolerance && inner.U1 <= U1 + tolerance && inner.V0 >= V0 - tolerance && inner.V1 <= V1 + tolerance;

    /// <summary>True when the interiors overlap by more than the tolerance.</summary>
    public bool Overlaps(Rect2 o, float tolerance) =>
        U0 < o.U1 - tolerance && o.U0 < U1 - tolerance && V0 < o.V1 - tolerance && o.V0 < V1 - tolerance;

    /// <summary>Corners counter-clockwise from (U0, V0).</summary>
    public Vector2[] Corners() => [new(U0, V0), new(U1, V0), new(U1, V1), new(U0, V1)];

    /// <summary>The same rectangle offset by (du, dv).</summary>
    public Rect2 Offset(float du, float dv) => new(U0 + du, V0 + dv, U1 + du, V1 + dv);
}
