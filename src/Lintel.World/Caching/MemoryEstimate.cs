using Lintel.Dat.Records;

namespace Lintel.World.Caching;

/// <summary>
/// Estimates of the managed bytes an object graph holds on a 64-bit runtime (object headers, array and list
/// overheads, fields), for the graph's memory budget. They count what the loader builds and keeps; they are
/// checked against the measured heap by the tests and by <c>lintel bench stream</c>.
/// </summary>
internal static class MemoryEstimate
{
    /// <summary>Object header and method-table pointer.</summary>
    public const long Object = 16;

    public const long Reference = 8;

    /// <summary>An array of <paramref name="count"/> elements of <paramref name="elementBytes"/> each.</summary>
    public static long Array(long count, long elementBytes) => Align(24 + count * elementBytes);

    /// <summary>A <see cref="List{T}"/> holding <paramref name="count"/> elements (an empty list shares one empty array).</summary>
    public static long List(long count, long elementBytes) => 32 + (count == 0 ? 0 : Array(count, elementBytes));

    /// <summary>A <see cref="Dictionary{TKey, TValue}"/> of <paramref name="count"/> entries.</summary>
    public static long Dictionary(long count, long keyBytes, long valueBytes) =>
        80 + Array(count, 4) + Array(count, Align(8 + keyBytes + valueBytes));

    public static long Align(long bytes) => (bytes + 7) & ~7L;

    // ---- dat records kept by the runtime model (drawing data for renderers)

    public static long Of(VertexArray vertices)
    {
        long bytes = Object + 16 + List(vertices.Vertices.Count, Reference);
        foreach (var v in vertices.Vertices) bytes += 56 + List(v.UVs.Count, 8);
        return bytes;
    }

    public static long Of(List<Polygon> polygons)
    {
        long bytes = List(polygons.Count, Reference);
        foreach (var p in polygons)
            bytes += 56 + List(p.VertexIds.Count, 2) + List(p.PosUVIndices.Count, 1) + List(p.NegUVIndices.Count, 1);
        return bytes;
    }

    public static long Of(BspNode? root)
    {
        if (root == null) return 0;
        long bytes = 0;
        var stack = new Stack<BspNode>();
        stack.Push(root);
        int guard = 0;
        while (stack.Count > 0 && guard++ < 1 << 20)
        {
            var n = stack.Pop();
            bytes += 96 + List(n.PolygonIds.Count, 2) + List(n.Portals.Count, 4);
            if (n.PositiveChild is { } p) stack.Push(p);
            if (n.NegativeChild is { } q) stack.Push(q);
        }
        return bytes;
    }

    public static long Of(CellStruct cs) =>
        Object + 64 + Of(cs.Vertices) + Of(cs.Polygons) + Of(cs.PhysicsPolygons) + List(cs.PortalPolygonIds.Count, 2)
        + Of(cs.CellBsp) + Of(cs.PhysicsBsp) + Of(cs.DrawingBsp);

    public static long Of(GfxObj g) =>
        Object + 64 + List(g.Surfaces.Count, 4) + Of(g.Vertices) + Of(g.PhysicsPolygons) + Of(g.Polygons) + Of(g.PhysicsBsp) + Of(g.DrawingBsp);
}
