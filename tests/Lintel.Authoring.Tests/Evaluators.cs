using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Tests;

/// <summary>Small test-local evaluators of the dat records (independent of Lintel.World's runtime BSPs).</summary>
internal static class Evaluators
{
    public const float Epsilon = 0.0002f;

    public static float Distance(Lintel.Dat.DatPlane p, Vector3 v) => Vector3.Dot(p.Normal, v) + p.D;

    /// <summary>Retail point_in_cell over a cell BSP: only positive children; Behind → outside.</summary>
    public static bool PointInCell(BspNode node, Vector3 p)
    {
        while (true)
        {
            if (node.IsLeaf) return true;
            if (Distance(node.SplittingPlane, p) < -Epsilon) return false;
            if (node.PositiveChild is not { } next) return true;
            node = next;
        }
    }

    /// <summary>The planes of a cell BSP chain.</summary>
    public static List<Lintel.Dat.DatPlane> ChainPlanes(BspNode node)
    {
        var list = new List<Lintel.Dat.DatPlane>();
        while (!node.IsLeaf)
        {
            list.Add(node.SplittingPlane);
            if (node.PositiveChild is not { } next) break;
            node = next;
        }
        return list;
    }

    /// <summary>Polygon ids in the physics leaves a sphere reaches by retail's descent (sphere rejection, both sides when straddling).</summary>
    public static void SphereLeaves(BspNode node, Vector3 c, float r, HashSet<ushort> found)
    {
        var s = node.BoundingSphere;
        float reach = r + s.Radius;
        if (Vector3.DistanceSquared(c, s.Center) >= reach * reach) return;
        if (node.IsLeaf)
        {
            found.UnionWith(node.PolygonIds);
            return;
        }
        float d = Distance(node.SplittingPlane, c), rho = r - Epsilon;
        if (d >= rho) { if (node.PositiveChild is { } p) SphereLeaves(p, c, r, found); }
        else if (d <= -rho) { if (node.NegativeChild is { } n) SphereLeaves(n, c, r, found); }
        else
        {
            if (node.PositiveChild is { } p) SphereLeaves(p, c, r, found);
            if (node.NegativeChild is { } n) SphereLeaves(n, c, r, found);
        }
    }

    public static IEnumerable<BspNode> Nodes(BspNode node)
    {
        yield return node;
        if (node.PositiveChild is { } p) foreach (var x in Nodes(p)) yield return x;
        if (node.NegativeChild is { } n) foreach (var x in Nodes(n)) yield return x;
    }

    /// <summary>Polygon ids referenced anywhere below a node (leaves for physics; node lists for drawing).</summary>
    public static HashSet<ushort> SubtreePolygons(BspNode node) => [.. Nodes(node).SelectMany(n => n.PolygonIds)];

    public static Vector3[] Vertices(VertexArray va, Polygon p) => [.. p.VertexIds.Select(id => va.Find(id)!.Value.Position)];

    public static Vector3 Normal(Vector3[] v)
    {
        var n = Vector3.Zero;
        for (int i = 1; i + 1 < v.Length; i++) n += Vector3.Cross(v[i] - v[0], v[i + 1] - v[0]);
        return Vector3.Normalize(n);
    }

    public static Vector3 ToLandblock(EnvCell cell, Vector3 local) => cell.Position.Origin + Vector3.Transform(local, cell.Position.Orientation);

    public static Vector3 ToLocal(EnvCell cell, Vector3 global) => Vector3.Transform(global - cell.Position.Origin, Quaternion.Conjugate(cell.Position.Orientation));

    /// <summary>The i-th portal polygon of a cell, in landblock space.</summary>
    public static Vector3[] PortalPolygon(BuiltStructure s, EnvCell cell, int i)
    {
        var cs = s.CellStructOf(cell);
        return [.. Vertices(cs.Vertices, cs.FindPolygon(cell.Portals[i].PolygonId)!.Value).Select(v => ToLandblock(cell, v))];
    }

    /// <summary>Whether a point on a convex polygon's plane lies inside it, at least <paramref name="margin"/> from every edge.</summary>
    public static bool InsideConvex(Vector3[] poly, Vector3 q, float margin)
    {
        var n = Normal(poly);
        for (int i = 0; i < poly.Length; i++)
        {
            var a = poly[i];
            var b = poly[(i + 1) % poly.Length];
            var edgeIn = Vector3.Normalize(Vector3.Cross(n, b - a));
            if (Vector3.Dot(q - a, edgeIn) < margin) return false;
        }
        return true;
    }

    /// <summary>Segment vs polygon (either face): true if the segment crosses the polygon's interior.</summary>
    public static bool SegmentHits(Vector3[] poly, Vector3 a, Vector3 b)
    {
        var n = Normal(poly);
        float da = Vector3.Dot(n, a - poly[0]), db = Vector3.Dot(n, b - poly[0]);
        if (da * db > 0 || da == db) return false;
        var q = a + (b - a) * (da / (da - db));
        return InsideConvex(poly, q, 0);
    }
}
