using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One polygon of a GfxObj or CellStruct. On disk (no padding): <c>u8 numVertices</c>, <c>u8 stippling</c>,
/// <c>i32 sidesType</c>, <c>i16 posSurface</c>, <c>i16 negSurface</c>, numVertices × u16 vertex id, then
/// numVertices × u8 positive UV indices unless stippling has <see cref="StipplingNoPos"/>, then numVertices × u8
/// negative UV indices only if sidesType is <see cref="SidesClockwise"/> and stippling lacks
/// <see cref="StipplingNoNeg"/>. Inside a polygon list each polygon is preceded by its u16 <see cref="Id"/>.
/// The plane is not stored; compute it from the vertices. A value (a polygon list is one array of them, not an object
/// each): to change a polygon in a list, replace it (<c>polygons[i] = polygons[i] with { PosSurface = 2 }</c>).
/// </summary>
public struct Polygon : IDatTransferable<Polygon>
{
    /// <summary>A polygon with no vertices.</summary>
    public Polygon()
    {
    }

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
    public ushort Id { readonly get; set; }

    /// <summary>Raw stippling flags (unknown bits such as 0x10 kept).</summary>
    public byte Stippling { readonly get; set; }

    /// <summary>Raw sides type / cull mode (see the Sides* constants).</summary>
    public int SidesType { readonly get; set; }

    /// <summary>Index into the owner's surface list for the positive side.</summary>
    public short PosSurface { readonly get; set; }

    /// <summary>Index into the owner's surface list for the negative side.</summary>
    public short NegSurface { readonly get; set; }

    /// <summary>Vertex ids (keys into the owner's <see cref="VertexArray"/>); stored as i16 on disk, same bits.</summary>
    public ushort[] VertexIds
    {
        readonly get => field ?? []; // default(Polygon), an array element never set, has none
        set;
    }

    /// <summary>Per-corner UV index into that vertex's UV list (positive side); empty when not stored.</summary>
    [JsonConverter(typeof(ByteRunJsonConverter))]
    public byte[] PosUVIndices
    {
        readonly get => field ?? [];
        set;
    }

    /// <summary>Per-corner UV index (negative side); empty when not stored.</summary>
    [JsonConverter(typeof(ByteRunJsonConverter))]
    public byte[] NegUVIndices
    {
        readonly get => field ?? [];
        set;
    }

    /// <summary>Whether a positive UV list is stored: stippling bit 0x04 clear.</summary>
    [JsonIgnore]
    public readonly bool HasPosUVIndices => HasPos(Stippling);

    /// <summary>Whether a negative UV list is stored: sides type 2 and stippling bit 0x08 clear.</summary>
    [JsonIgnore]
    public readonly bool HasNegUVIndices => HasNeg(Stippling, SidesType);

    private static bool HasPos(byte stippling) => (stippling & StipplingNoPos) == 0;

    private static bool HasNeg(byte stippling, int sides) => sides == SidesClockwise && (stippling & StipplingNoNeg) == 0;

    /// <summary>Reads one polygon (without its u16 key).</summary>
    public static Polygon Read(ref DatReader r)
    {
        var t = DatTransfer.Reading(r);
        var p = TransferBody(ref t, default);
        r = t.Reader;
        return p;
    }

    /// <summary>Writes one polygon (without its u16 key). Throws when the counts or UV lists do not fit the polygon's stippling.</summary>
    public readonly void Write(DatWriter w)
    {
        var t = DatTransfer.Writing(w);
        TransferBody(ref t, this);
    }

    /// <summary>
    /// The layout: u8 vertex count, u8 stippling, i32 sides type, i16 pos surface, i16 neg surface, the u16 vertex
    /// ids, then one u8 UV index per vertex for the positive side (unless NoPos) and for the negative side (only
    /// when the sides type is clockwise and not NoNeg). No padding.
    /// </summary>
    private static Polygon TransferBody(ref DatTransfer t, Polygon p)
    {
        if (t.IsWriting) p.CheckWritable();
        int n = t.U8((byte)p.VertexIds.Length, "polygon vertex count");
        p.Stippling = t.U8(p.Stippling, "polygon stippling");
        p.SidesType = t.I32(p.SidesType, "polygon sides type");
        p.PosSurface = t.I16(p.PosSurface, "polygon positive surface");
        p.NegSurface = t.I16(p.NegSurface, "polygon negative surface");
        p.VertexIds = t.U16Array(p.VertexIds, n, "polygon vertex ids");
        if (p.HasPosUVIndices) p.PosUVIndices = t.U8Array(p.PosUVIndices, n, "polygon positive UV indices");
        else if (t.IsReading) p.PosUVIndices = [];
        if (p.HasNegUVIndices) p.NegUVIndices = t.U8Array(p.NegUVIndices, n, "polygon negative UV indices");
        else if (t.IsReading) p.NegUVIndices = [];
        return p;
    }

    /// <summary>A polygon as lists store it: u16 key (<see cref="Id"/>), then the polygon.</summary>
    static Polygon IDatTransferable<Polygon>.Transfer(ref DatTransfer t, Polygon value)
    {
        ushort id = t.U16(value.Id, "polygon id");
        var p = TransferBody(ref t, value);
        p.Id = id;
        return p;
    }

    private readonly void CheckWritable()
    {
        int n = VertexIds.Length;
        if (n > byte.MaxValue)
            throw new InvalidOperationException($"polygon {Id} has {n} vertices; at most 255 fit the u8 count");
        CheckUVs(PosUVIndices, HasPosUVIndices, "positive");
        CheckUVs(NegUVIndices, HasNegUVIndices, "negative");
    }

    private readonly void CheckUVs(byte[] uvs, bool present, string side)
    {
        int want = present ? VertexIds.Length : 0;
        if (uvs.Length != want)
            throw new InvalidOperationException(
                $"polygon {Id}: the {side} UV index list has {uvs.Length} entries but stippling 0x{Stippling:X2} / sides type {SidesType} " +
                (present ? $"store one per vertex ({want})" : "store none"));
    }

    /// <summary>Reads <paramref name="count"/> keyed polygons (u16 key, then the polygon), as GfxObj and CellStruct store them.</summary>
    public static List<Polygon> ReadKeyedList(ref DatReader r, int count, string what)
    {
        var t = DatTransfer.Reading(r);
        var list = t.List<Polygon>(null, t.CheckCount(count, MinKeyedSize, what));
        r = t.Reader;
        return list;
    }

    /// <summary>Writes keyed polygons (u16 key, then the polygon); the count is written by the caller.</summary>
    public static void WriteKeyedList(DatWriter w, List<Polygon> polygons)
    {
        var t = DatTransfer.Writing(w);
        t.List(polygons, polygons.Count);
    }
}
