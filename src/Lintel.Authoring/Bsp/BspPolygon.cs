using System.Numerics;
using WPlane = Lintel.World.Plane;

namespace Lintel.Authoring;

/// <summary>A polygon handed to a BSP builder: its id in the owner's polygon list and its vertices (owner-local).</summary>
public sealed class BspPolygon
{
    public BspPolygon(ushort id, IReadOnlyList<Vector3> vertices)
    {
        if (vertices.Count < 3) throw new ArgumentException($"polygon {id} has {vertices.Count} vertices; a BSP needs at least 3");
        Id = id;
        Vertices = [.. vertices];
        Plane = WPlane.FromPolygon(Vertices);
    }

    public ushort Id { get; }

    public Vector3[] Vertices { get; }

    /// <summary>The retail polygon plane (normalised sum of fan cross products).</summary>
    public WPlane Plane { get; }
}

/// <summary>Which side of a splitting plane a polygon lies on, with a tolerance band around the plane.</summary>
internal enum PlaneSide
{
    Front,
    Back,
    Straddle,
    Coplanar,
}

internal static class BspMath
{
    /// <summary>Distance band counted as "on the plane" when sorting polygons (metres).</summary>
    public const float Tolerance = 1e-4f;

    public static PlaneSide Classify(BspPolygon p, WPlane plane)
    {
        bool front = false, back = false;
        foreach (var v in p.Vertices)
        {
            float d = plane.Distance(v);
            if (d > Tolerance) front = true;
            else if (d < -Tolerance) back = true;
        }
        return front && back ? PlaneSide.Straddle : front ? PlaneSide.Front : back ? PlaneSide.Back : PlaneSide.Coplanar;
    }

    public static bool SamePlane(WPlane a, WPlane b) =>
        Vector3.Dot(a.Normal, b.Normal) > 1 - 1e-5f && MathF.Abs(a.D - b.D) < Tolerance;

    /// <summary>A sphere containing every vertex (centre of the bounding box, a small margin for float rounding).</summary>
    public static Lintel.Dat.DatSphere BoundingSphere(IEnumerable<BspPolygon> polygons)
    {
        var min = new Vector3(float.MaxValue);
        var max = new Vector3(float.MinValue);
        bool any = false;
        foreach (var p in polygons)
            foreach (var v in p.Vertices)
            {
                min = Vector3.Min(min, v);
                max = Vector3.Max(max, v);
                any = true;
            }
        if (!any) return default;
        var c = (min + max) * 0.5f;
        float r = 0;
        foreach (var p in polygons)
            foreach (var v in p.Vertices)
                r = MathF.Max(r, Vector3.Distance(c, v));
        return new Lintel.Dat.DatSphere(c, r * (1 + 1e-5f) + 1e-4f);
    }

    public static Lintel.Dat.DatPlane ToDat(WPlane p) => new(p.Normal, p.D);

    /// <summary>Distinct planes of the polygons, in first-seen order.</summary>
    public static List<WPlane> DistinctPlanes(IEnumerable<BspPolygon> polygons)
    {
        var planes = new List<WPlane>();
        foreach (var p in polygons)
            if (!planes.Any(q => SamePlane(q, p.Plane))) planes.Add(p.Plane);
        return planes;
    }
}
