using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One software vertex (retail <c>CSWVertex</c>): position, normal and a list of texture coordinates.
/// On disk: <c>u16 numUVs</c>, Vector3 position, Vector3 normal, numUVs × (f32 U, f32 V). The u16 id that
/// precedes each vertex inside a <see cref="VertexArray"/> is kept in <see cref="Id"/>. A value (a vertex array is
/// one array of them, not an object each): to change a vertex in an array's list, replace it
/// (<c>vertices.Vertices[i] = vertices.Vertices[i] with { Position = p }</c>).
/// </summary>
public struct SWVertex : IDatTransferable<SWVertex>
{
    /// <summary>A vertex with no UVs.</summary>
    public SWVertex()
    {
    }

    /// <summary>Smallest encoding of a keyed vertex: u16 id, u16 UV count, two Vector3s.</summary>
    public const int MinKeyedSize = 2 + 2 + 24;

    /// <summary>The vertex's key in its <see cref="VertexArray"/> (polygons refer to vertices by this id).</summary>
    public ushort Id { readonly get; set; }

    public Vector3 Position { readonly get; set; }

    public Vector3 Normal { readonly get; set; }

    /// <summary>Texture coordinates; X is U, Y is V. Polygons select one per corner by index.</summary>
    public Vector2[] UVs
    {
        readonly get => field ?? []; // default(SWVertex), an array element never set, has none
        set;
    }

    /// <summary>Reads one vertex (without its u16 key).</summary>
    public static SWVertex Read(ref DatReader r)
    {
        var t = DatTransfer.Reading(r);
        var v = TransferBody(ref t, default);
        r = t.Reader;
        return v;
    }

    /// <summary>Writes one vertex (without its u16 key). Throws when it has more UVs than the u16 count holds.</summary>
    public readonly void Write(DatWriter w)
    {
        var t = DatTransfer.Writing(w);
        TransferBody(ref t, this);
    }

    /// <summary>The layout: u16 UV count, Vector3 position, Vector3 normal, then (u, v) f32 pairs.</summary>
    private static SWVertex TransferBody(ref DatTransfer t, SWVertex v)
    {
        if (t.IsWriting && v.UVs.Length > ushort.MaxValue)
            throw new InvalidOperationException($"vertex {v.Id} has {v.UVs.Length} UVs; at most 65535 fit the u16 count");
        int numUVs = t.Count16(v.UVs.Length, 8, "vertex UV count");
        v.Position = t.Vector3(v.Position, "vertex position");
        v.Normal = t.Vector3(v.Normal, "vertex normal");
        v.UVs = t.Vector2Array(v.UVs, numUVs, "vertex UVs");
        return v;
    }

    /// <summary>A vertex as a <see cref="VertexArray"/> stores it: u16 key (<see cref="Id"/>), then the vertex.</summary>
    static SWVertex IDatTransferable<SWVertex>.Transfer(ref DatTransfer t, SWVertex value)
    {
        ushort id = t.U16(value.Id, "vertex id");
        var v = TransferBody(ref t, value);
        v.Id = id;
        return v;
    }
}
