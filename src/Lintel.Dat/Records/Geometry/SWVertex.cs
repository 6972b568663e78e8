using System.Buffers.Binary;
using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One software vertex (retail <c>CSWVertex</c>): position, normal and a list of texture coordinates.
/// On disk: <c>u16 numUVs</c>, Vector3 position, Vector3 normal, numUVs × (f32 U, f32 V). The u16 id that
/// precedes each vertex inside a <see cref="VertexArray"/> is kept in <see cref="Id"/>.
/// </summary>
public sealed class SWVertex
{
    /// <summary>Smallest encoding of a keyed vertex: u16 id, u16 UV count, two Vector3s.</summary>
    public const int MinKeyedSize = 2 + 2 + 24;

    /// <summary>The vertex's key in its <see cref="VertexArray"/> (polygons refer to vertices by this id).</summary>
    public ushort Id { get; set; }

    public Vector3 Position { get; set; }

    public Vector3 Normal { get; set; }

    /// <summary>Texture coordinates; X is U, Y is V. Polygons select one per corner by index.</summary>
    public List<Vector2> UVs { get; set; } = [];

    /// <summary>Reads the vertex body (without its key; <see cref="Id"/> is left 0).</summary>
    public static SWVertex Read(ref DatReader r)
    {
        int numUVs = r.ReadCount16(8, "vertex UV count");
        // Position, normal and the UVs in one bounds-checked span (24 + 8·numUVs bytes).
        var body = r.ReadBytes(24 + 8 * numUVs, "vertex position, normal and UVs");
        var uvs = new List<Vector2>(numUVs);
        for (int i = 0, o = 24; i < numUVs; i++, o += 8)
            uvs.Add(new Vector2(BinaryPrimitives.ReadSingleLittleEndian(body.Slice(o)), BinaryPrimitives.ReadSingleLittleEndian(body.Slice(o + 4))));
        var v = new SWVertex
        {
            Position = GeometryIO.Vector3At(body),
            Normal = GeometryIO.Vector3At(body.Slice(12)),
            UVs = uvs,
        };
        return v;
    }

    /// <summary>Writes the vertex body (without its key).</summary>
    public void Write(DatWriter w)
    {
        if (UVs.Count > ushort.MaxValue)
            throw new InvalidOperationException($"vertex {Id} has {UVs.Count} UVs; at most 65535 fit the u16 count");
        w.WriteUInt16((ushort)UVs.Count);
        w.WriteVector3(Position);
        w.WriteVector3(Normal);
        foreach (var uv in UVs)
        {
            w.WriteSingle(uv.X);
            w.WriteSingle(uv.Y);
        }
    }
}
