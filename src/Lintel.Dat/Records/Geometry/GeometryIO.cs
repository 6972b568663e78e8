using System.Buffers.Binary;
using System.Numerics;
using System.Runtime.InteropServices;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Bulk helpers shared by the geometry records: validated, preallocated id and index lists.</summary>
internal static class GeometryIO
{
    /// <summary>Reads <paramref name="count"/> little-endian u16 values into a list of exactly that capacity.</summary>
    public static List<ushort> ReadUInt16List(ref DatReader r, int count, string what)
    {
        count = r.CheckCount(count, 2, what);
        return DecodeUInt16List(r.ReadBytes(count * 2, what));
    }

    /// <summary>Decodes consecutive little-endian u16 values filling <paramref name="bytes"/>.</summary>
    public static List<ushort> DecodeUInt16List(ReadOnlySpan<byte> bytes)
    {
        int count = bytes.Length / 2;
        var list = new List<ushort>(count);
        for (int i = 0; i < count; i++)
            list.Add(BinaryPrimitives.ReadUInt16LittleEndian(bytes.Slice(i * 2, 2)));
        return list;
    }

    /// <summary>Decodes a little-endian Vector3 from the first 12 bytes of <paramref name="s"/>.</summary>
    public static Vector3 Vector3At(ReadOnlySpan<byte> s) => new(
        BinaryPrimitives.ReadSingleLittleEndian(s),
        BinaryPrimitives.ReadSingleLittleEndian(s.Slice(4)),
        BinaryPrimitives.ReadSingleLittleEndian(s.Slice(8)));

    /// <summary>Reads a plane (normal, D) with a single bounds check.</summary>
    public static DatPlane ReadPlane(ref DatReader r, string what)
    {
        var s = r.ReadBytes(16, what);
        return new DatPlane(Vector3At(s), BinaryPrimitives.ReadSingleLittleEndian(s.Slice(12)));
    }

    /// <summary>Reads a sphere (centre, radius) with a single bounds check.</summary>
    public static DatSphere ReadSphere(ref DatReader r, string what)
    {
        var s = r.ReadBytes(16, what);
        return new DatSphere(Vector3At(s), BinaryPrimitives.ReadSingleLittleEndian(s.Slice(12)));
    }

    public static void WriteUInt16List(DatWriter w, List<ushort> values)
    {
        foreach (var v in CollectionsMarshal.AsSpan(values))
            w.WriteUInt16(v);
    }

    public static void WriteByteList(DatWriter w, List<byte> values) => w.WriteBytes(CollectionsMarshal.AsSpan(values));
}
