using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The vertex pool shared by a GfxObj's or CellStruct's polygons: <c>i32 VertexType</c>, <c>u32 count</c>, then
/// count × (u16 id, <see cref="SWVertex"/>). Vertices keep their ids and file order.
/// </summary>
public sealed class VertexArray : IDatTransferable<VertexArray>
{
    /// <summary>The only vertex type seen in retail data (CSWVertexType).</summary>
    public const int SWVertexType = 1;

    /// <summary>Smallest encoding: vertex type and count.</summary>
    public const int MinSize = 8;

    /// <summary>Raw vertex type (retail: always 1). Kept as stored; other values are not rejected.</summary>
    public int VertexType { get; set; } = SWVertexType;

    /// <summary>The vertices in file order, each carrying its id.</summary>
    public List<SWVertex> Vertices { get; set; } = [];

    /// <summary>The vertex with the given id, or null.</summary>
    public SWVertex? Find(ushort id) => Vertices.FindById(id);

    public static VertexArray Read(ref DatReader r) => DatTransfer.Read<VertexArray>(ref r);

    public void Write(DatWriter w) => DatTransfer.Write(w, this);

    /// <summary>The layout: i32 vertex type, u32 vertex count, then each vertex keyed by its u16 id.</summary>
    static VertexArray IDatTransferable<VertexArray>.Transfer(ref DatTransfer t, VertexArray? value)
    {
        var a = value ?? new VertexArray();
        a.VertexType = t.I32(a.VertexType, "vertex type");
        int count = t.Count32(a.Vertices?.Count ?? 0, SWVertex.MinKeyedSize, "vertex count");
        a.Vertices = t.List(a.Vertices, count);
        return a;
    }
}
