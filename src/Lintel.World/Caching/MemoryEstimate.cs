using System.Runtime.CompilerServices;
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
    public static long List(long count, long elementBytes) => 32 + Runs(count, elementBytes);

    /// <summary>An array a record holds of <paramref name="count"/> elements: none when empty (the runtime's shared empty array).</summary>
    public static long Runs(long count, long elementBytes) => count == 0 ? 0 : Array(count, elementBytes);

    /// <summary>A <see cref="Dictionary{TKey, TValue}"/> of <paramref name="count"/> entries.</summary>
    public static long Dictionary(long count, long keyBytes, long valueBytes) =>
        80 + Array(count, 4) + Array(count, Align(8 + keyBytes + valueBytes));

    public static long Align(long bytes) => (bytes + 7) & ~7L;

    // ---- dat records kept by the runtime model (drawing data for renderers)

    public static long Of(VertexArray vertices)
    {
        // The vertices are values in the list's array (id, position, normal and the UV array's reference).
        long bytes = Object + 16 + List(vertices.Vertices.Count, Unsafe.SizeOf<SWVertex>());
        foreach (var v in vertices.Vertices) bytes += Runs(v.UVs.Length, 8);
        return bytes;
    }

    public static long Of(List<Polygon> polygons)
    {
        // The polygons are values in the list's array (three array references and the header's fields).
        long bytes = List(polygons.Count, Unsafe.SizeOf<Polygon>());
        foreach (var p in polygons)
            bytes += Runs(p.VertexIds.Length, 2) + Runs(p.PosUVIndices.Length, 1) + Runs(p.NegUVIndices.Length, 1);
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
            bytes += 96 + Runs(n.PolygonIds.Length, 2) + Runs(n.Portals.Length, 4);
            if (n.PositiveChild is { } p) stack.Push(p);
            if (n.NegativeChild is { } q) stack.Push(q);
        }
        return bytes;
    }

    public static long Of(CellStruct cs) =>
        Object + 64 + Of(cs.Vertices) + Of(cs.Polygons) + Of(cs.PhysicsPolygons) + Runs(cs.PortalPolygonIds.Length, 2)
        + Of(cs.CellBsp) + Of(cs.PhysicsBsp) + Of(cs.DrawingBsp);

    public static long Of(GfxObj g) =>
        Object + 64 + List(g.Surfaces.Count, 4) + Of(g.Vertices) + Of(g.PhysicsPolygons) + Of(g.Polygons) + Of(g.PhysicsBsp) + Of(g.DrawingBsp);

    public static long Of(Setup s)
    {
        long bytes = Object + 96 + List(s.Parts.Count, 4) + List(s.ParentIndices.Count, 4) + List(s.DefaultScales.Count, 12)
            + List(s.HoldingLocations.Count, Reference) + s.HoldingLocations.Count * 56L + List(s.ConnectionPoints.Count, Reference) + s.ConnectionPoints.Count * 56L
            + List(s.PlacementFrames.Count, Reference) + List(s.CylSpheres.Count, 24) + List(s.Spheres.Count, 16) + List(s.Lights.Count, Reference) + s.Lights.Count * 72L;
        foreach (var p in s.PlacementFrames)
            bytes += Object + 8 + Object + 16 + List(p.AnimationFrame.Frames.Count, 28) + List(p.AnimationFrame.Hooks.Count, Reference) + p.AnimationFrame.Hooks.Count * 48L;
        return bytes;
    }

    public static long Of(EnvironmentRecord e)
    {
        long bytes = Object + 8 + List(e.CellStructs.Count, Reference);
        foreach (var cs in e.CellStructs) bytes += Of(cs);
        return bytes;
    }

    /// <summary>
    /// A record the shared record cache keeps: the drawing records by their fields, any other by its payload's size
    /// (<paramref name="payloadBytes"/>) twice over (a parsed record's objects and lists outweigh its bytes).
    /// </summary>
    public static long OfRecord(object record, int payloadBytes) => record switch
    {
        GfxObj g => Of(g),
        Setup s => Of(s),
        EnvironmentRecord e => Of(e),
        Surface => Object + 48,
        SurfaceTexture t => Object + 16 + List(t.RenderSurfaceIds.Count, 4),
        RenderSurface r => Object + 40 + Array(r.SourceData.Length, 1),
        Palette p => Object + 8 + List(p.Colors.Count, 4),
        _ => Object + 2L * payloadBytes,
    };
}
