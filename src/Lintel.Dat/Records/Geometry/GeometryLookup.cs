namespace Lintel.Dat.Records;

/// <summary>
/// Lookup by id in the keyed lists of the geometry records. Lists keep file order; ids are usually their
/// positions, so the element at index <c>id</c> is tried first, then the list is scanned.
/// </summary>
public static class GeometryLookup
{
    /// <summary>The polygon with the given id, or null.</summary>
    public static Polygon? FindById(this List<Polygon> polygons, ushort id)
    {
        if (id < polygons.Count && polygons[id].Id == id) return polygons[id];
        foreach (var p in polygons)
            if (p.Id == id) return p;
        return null;
    }

    /// <summary>The vertex with the given id, or null.</summary>
    public static SWVertex? FindById(this List<SWVertex> vertices, ushort id)
    {
        if (id < vertices.Count && vertices[id].Id == id) return vertices[id];
        foreach (var v in vertices)
            if (v.Id == id) return v;
        return null;
    }

    /// <summary>The cell structure with the given key, or null.</summary>
    public static CellStruct? FindById(this List<CellStruct> cellStructs, uint id)
    {
        if (id < (uint)cellStructs.Count && cellStructs[(int)id].Id == id) return cellStructs[(int)id];
        foreach (var c in cellStructs)
            if (c.Id == id) return c;
        return null;
    }
}
