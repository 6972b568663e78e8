using System.Numerics;

namespace Lintel.Authoring;

/// <summary>A side of an axis-aligned room: the four walls (x/y), the floor (Down) and the ceiling (Up).</summary>
public enum Face
{
    /// <summary>The −X wall.</summary>
    West,

    /// <summary>The +X wall.</summary>
    East,

    /// <summary>The −Y wall.</summary>
    South,

    /// <summary>The +Y wall.</summary>
    North,

    /// <summary>The floor (−Z).</summary>
    Down,

    /// <summary>The ceiling (+Z).</summary>
    Up,
}

/// <summary>
/// Face geometry. In-plane coordinates (u, v): walls use u = the horizontal axis along the wall (y for x-walls,
/// x for y-walls) and v = z; floors and ceilings use u = x, v = y.
/// </summary>
internal static class Faces
{
    public static readonly Face[] All = [Face.West, Face.East, Face.South, Face.North, Face.Down, Face.Up];

    public static int Axis(this Face f) => (int)f / 2;

    /// <summary>True for the face on the box's max side along its axis.</summary>
    public static bool IsMax(this Face f) => ((int)f & 1) == 1;

    public static bool IsWall(this Face f) => f.Axis() < 2;

    public static Face Opposite(this Face f) => (Face)((int)f ^ 1);

    public static Face FromAxis(int axis, bool max) => (Face)(axis * 2 + (max ? 1 : 0));

    /// <summary>Unit normal pointing out of the box.</summary>
    public static Vector3 Outward(this Face f)
    {
        float s = f.IsMax() ? 1 : -1;
        return f.Axis() switch { 0 => new Vector3(s, 0, 0), 1 => new Vector3(0, s, 0), _ => new Vector3(0, 0, s) };
    }

    public static int UAxis(this Face f) => f.Axis() switch { 0 => 1, _ => 0 };

    public static int VAxis(this Face f) => f.Axis() switch { 2 => 1, _ => 2 };

    /// <summary>The 3-D point of in-plane (u, v) on the face's plane at coordinate <paramref name="plane"/>.</summary>
    public static Vector3 Point(this Face f, float plane, float u, float v)
    {
        var p = Box3.With(Vector3.Zero, f.Axis(), plane);
        p = Box3.With(p, f.UAxis(), u);
        return Box3.With(p, f.VAxis(), v);
    }

    /// <summary>The face's rectangle on a box in (u, v).</summary>
    public static Rect2 RectOf(this Face f, Box3 box) =>
        new(box.Side(f.UAxis(), false), box.Side(f.VAxis(), false), box.Side(f.UAxis(), true), box.Side(f.VAxis(), true));

    /// <summary>
    /// The polygon of an in-plane rectangle or outline, wound so its right-hand normal is <paramref name="facing"/>.
    /// The outline is given counter-clockwise in (u, v).
    /// </summary>
    public static Vector3[] Polygon(this Face f, float plane, IReadOnlyList<Vector2> outline, Vector3 facing)
    {
        var pts = new Vector3[outline.Count];
        for (int i = 0; i < pts.Length; i++)
            pts[i] = f.Point(plane, outline[i].X, outline[i].Y);
        var uv = Vector3.Cross(f.Point(0, 1, 0), f.Point(0, 0, 1));
        if (Vector3.Dot(uv, facing) < 0) Array.Reverse(pts);
        return pts;
    }
}
