using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The vertex pool shared by a GfxObj's or CellStruct's polygons: <c>i32 VertexType</c>, <c>u32 count</c>, then
/// count × (u16 id, <see cref="SWVertex"/>). Vertices keep their ids and file order.
/// </summary>
public sealed class VertexArray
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

    public static VertexArray Read(ref DatReader r)
    {
        int type = r.ReadInt32("vertex type");
        int count = r.ReadCount32(SWVertex.MinKeyedSize, "vertex count");
        var vertices = new List<SWVertex>(count);
        for (int i = 0; i < count; i++)
        {
            ushort id = r.ReadUInt16("vertex id");
            var v = SWVertex.Read(ref r);
            v.Id = id;
            vertices.Add(v);
        }
        return new VertexArray { VertexType = type, Vertices = vertices };
    }

    public void Write(DatWriter w)
    {
        w.WriteInt32(VertexType);
        w.WriteUInt32((uint)Vertices.Count);
        foreach (var v in Vertices)
        {
            w.WriteUInt16(v.Id);
            v.Write(w);
        }
    }
}
