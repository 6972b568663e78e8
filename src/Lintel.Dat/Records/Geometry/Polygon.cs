using System.Buffers.Binary;
using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One polygon of a GfxObj or CellStruct. On disk (no padding): <c>u8 numVertices</c>, <c>u8 stippling</c>,
/// <c>i32 sidesType</c>, <c>i16 posSurface</c>, <c>i16 negSurface</c>, numVertices × u16 vertex id, then
/// numVertices × u8 positive UV indices unless stippling has <see cref="StipplingNoPos"/>, then numVertices × u8
/// negative UV indices only if sidesType is <see cref="SidesClockwise"/> and stippling lacks
/// <see cref="StipplingNoNeg"/>. Inside a polygon list each polygon is preceded by its u16 <see cref="Id"/>.
/// The plane is not stored; compute it from the vertices.
/// </summary>
public sealed class Polygon
{
    /// <summary>Stippling bit: positive side stippled.</summary>
    public const byte StipplingPositive = 0x01;

    /// <summary>Stippling bit: negative side stippled.</summary>
    public const byte StipplingNegative = 0x02;

    /// <summary>Stippling bit: no positive-side UV index list is stored.</summary>
    public const byte StipplingNoPos = 0x04;

    /// <summary>Stippling bit: no negative-side UV index list is stored.</summary>
    public const byte StipplingNoNeg = 0x08;

    /// <summary>SidesType ("CullMode") 0: labelled "Landblock" by the readers.</summary>
    public const int SidesLandblock = 0;

    /// <summary>SidesType 1: no culling (ACE makes the negative side share the positive material).</summary>
    public const int SidesNone = 1;

    /// <summary>SidesType 2: the only value that carries a separate negative UV list.</summary>
    public const int SidesClockwise = 2;

    /// <summary>SidesType 3.</summary>
    public const int SidesCounterClockwise = 3;

    /// <summary>Smallest polygon body: the 10-byte header with no vertices.</summary>
    public const int MinSize = 10;

    /// <summary>Smallest keyed polygon: u16 id plus <see cref="MinSize"/>.</summary>
    public const int MinKeyedSize = 2 + MinSize;

    /// <summary>The polygon's key in its list (BSP nodes and portals refer to polygons by this id).</summary>
    public ushort Id { get; set; }

    /// <summary>Raw stippling flags (unknown bits such as 0x10 kept).</summary>
    public byte Stippling { get; set; }

    /// <summary>Raw sides type / cull mode (see the Sides* constants).</summary>
    public int SidesType { get; set; }

    /// <summary>Index into the owner's surface list for the positive side.</summary>
    public short PosSurface { get; set; }

    /// <summary>Index into the owner's surface list for the negative side.</summary>
    public short NegSurface { get; set; }

    /// <summary>Vertex ids (keys into the owner's <see cref="VertexArray"/>); stored as i16 on disk, same bits.</summary>
    public List<ushort> VertexIds { get; set; } = [];

    /// <summary>Per-corner UV index into that vertex's UV list (positive side); empty when not stored.</summary>
    public List<byte> PosUVIndices { get; set; } = [];

    /// <summary>Per-corner UV index (negative side); empty when not stored.</summary>
    public List<byte> NegUVIndices { get; set; } = [];

    /// <summary>Whether a positive UV list is stored: stippling bit 0x04 clear.</summary>
    [JsonIgnore]
    public bool HasPosUVIndices => HasPos(Stippling);

    /// <summary>Whether a negative UV list is stored: sides type 2 and stippling bit 0x08 clear.</summary>
    [JsonIgnore]
    public bool HasNegUVIndices => HasNeg(Stippling, SidesType);

    private static bool HasPos(byte stippling) => (stippling & StipplingNoPos) == 0;

    private static bool HasNeg(byte stippling, int sides) => sides == SidesClockwise && (stippling & StipplingNoNeg) == 0;

    /// <summary>Reads a polygon body (without its key; <see cref="Id"/> is left 0).</summary>
    public static Polygon Read(ref DatReader r)
    {
        var head = r.ReadBytes(MinSize, "polygon header");
        int n = r.CheckCount(head[0], 2, "polygon vertex count");
        byte stippling = head[1];
        int sides = BinaryPrimitives.ReadInt32LittleEndian(head.Slice(2));
        bool hasPos = HasPos(stippling), hasNeg = HasNeg(stippling, sides);
        // Vertex ids and the UV index lists in one bounds-checked span.
        int length = 2 * n + (hasPos ? n : 0) + (hasNeg ? n : 0);
        var body = r.ReadBytes(length, "polygon vertex ids and UV indices");
        var p = new Polygon
        {
            Stippling = stippling,
            SidesType = sides,
            PosSurface = BinaryPrimitives.ReadInt16LittleEndian(head.Slice(6)),
            NegSurface = BinaryPrimitives.ReadInt16LittleEndian(head.Slice(8)),
            VertexIds = GeometryIO.DecodeUInt16List(body.Slice(0, 2 * n)),
            PosUVIndices = hasPos ? [.. body.Slice(2 * n, n)] : [],
            NegUVIndices = hasNeg ? [.. body.Slice(hasPos ? 3 * n : 2 * n, n)] : [],
        };
        return p;
    }

    /// <summary>Writes the polygon body (without its key). Throws if the lists disagree with the flags.</summary>
    public void Write(DatWriter w)
    {
        int n = VertexIds.Count;
        if (n > byte.MaxValue)
            throw new InvalidOperationException($"polygon {Id} has {n} vertices; at most 255 fit the u8 count");
        CheckUVs(PosUVIndices, HasPosUVIndices, "positive");
        CheckUVs(NegUVIndices, HasNegUVIndices, "negative");
        w.WriteByte((byte)n);
        w.WriteByte(Stippling);
        w.WriteInt32(SidesType);
        w.WriteInt16(PosSurface);
        w.WriteInt16(NegSurface);
        GeometryIO.WriteUInt16List(w, VertexIds);
        if (HasPosUVIndices) GeometryIO.WriteByteList(w, PosUVIndices);
        if (HasNegUVIndices) GeometryIO.WriteByteList(w, NegUVIndices);
    }

    private void CheckUVs(List<byte> uvs, bool present, string side)
    {
        int want = present ? VertexIds.Count : 0;
        if (uvs.Count != want)
            throw new InvalidOperationException(
                $"polygon {Id}: the {side} UV index list has {uvs.Count} entries but stippling 0x{Stippling:X2} / sides type {SidesType} " +
                (present ? $"store one per vertex ({want})" : "store none"));
    }

    /// <summary>Reads <paramref name="count"/> × (u16 id, polygon) into a list in file order.</summary>
    public static List<Polygon> ReadKeyedList(ref DatReader r, int count, string what)
    {
        count = r.CheckCount(count, MinKeyedSize, what);
        var list = new List<Polygon>(count);
        for (int i = 0; i < count; i++)
        {
            ushort id = r.ReadUInt16("polygon id");
            var p = Read(ref r);
            p.Id = id;
            list.Add(p);
        }
        return list;
    }

    /// <summary>Writes each polygon as (u16 id, polygon); the count is written by the caller.</summary>
    public static void WriteKeyedList(DatWriter w, List<Polygon> polygons)
    {
        foreach (var p in polygons)
        {
            w.WriteUInt16(p.Id);
            p.Write(w);
        }
    }
}
