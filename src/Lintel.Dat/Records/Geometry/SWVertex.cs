using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One software vertex (retail <c>CSWVertex</c>): position, normal and a list of texture coordinates.
/// On disk: <c>u16 numUVs</c>, Vector3 position, Vector3 normal, numUVs × (f32 U, f32 V). The u16 id that
/// precedes each vertex inside a <see cref="VertexArray"/> is kept in <see cref="Id"/>.
/// </summary>
public sealed class SWVertex : IDatTransferable<SWVertex>
{
    /// <summary>A vertex with no UVs.</summary>
    public SWVertex()
    {
        UVs = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private SWVertex(Unread _)
    {
    }
#pragma warning restore CS8618

    /// <summary>Smallest encoding of a keyed vertex: u16 id, u16 UV count, two Vector3s.</summary>
    public const int MinKeyedSize = 2 + 2 + 24;

    /// <summary>The vertex's key in its <see cref="VertexArray"/> (polygons refer to vertices by this id).</summary>
    public ushort Id { get; set; }

    public Vector3 Position { get; set; }

    public Vector3 Normal { get; set; }

    /// <summary>Texture coordinates; X is U, Y is V. Polygons select one per corner by index.</summary>
    public Vector2[] UVs { get; set; }

    /// <summary>Reads one vertex (without its u16 key).</summary>
    public static SWVertex Read(ref DatReader r)
    {
        var t = DatTransfer.Reading(r);
        var v = TransferBody(ref t, null);
        r = t.Reader;
        return v;
    }

    /// <summary>Writes one vertex (without its u16 key). Throws when it has more UVs than the u16 count holds.</summary>
    public void Write(DatWriter w)
    {
        var t = DatTransfer.Writing(w);
        TransferBody(ref t, this);
    }

    /// <summary>The layout: u16 UV count, Vector3 position, Vector3 normal, then (u, v) f32 pairs.</summary>
    private static SWVertex TransferBody(ref DatTransfer t, SWVertex? value)
    {
        var v = value ?? new SWVertex(default(Unread));
        if (t.IsWriting && v.UVs?.Length > ushort.MaxValue)
            throw new InvalidOperationException($"vertex {v.Id} has {v.UVs.Length} UVs; at most 65535 fit the u16 count");
        int numUVs = t.Count16(v.UVs?.Length ?? 0, 8, "vertex UV count");
        v.Position = t.Vector3(v.Position, "vertex position");
        v.Normal = t.Vector3(v.Normal, "vertex normal");
        v.UVs = t.Vector2Array(v.UVs, numUVs, "vertex UVs");
        return v;
    }

    /// <summary>A vertex as a <see cref="VertexArray"/> stores it: u16 key (<see cref="Id"/>), then the vertex.</summary>
    static SWVertex IDatTransferable<SWVertex>.Transfer(ref DatTransfer t, SWVertex? value)
    {
        ushort id = t.U16(value?.Id ?? 0, "vertex id");
        var v = TransferBody(ref t, value);
        v.Id = id;
        return v;
    }
}
