using System.Buffers.Binary;
using System.Diagnostics.CodeAnalysis;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Text;

namespace Lintel.Dat.IO;

/// <summary>
/// Bounds-checked little-endian reader over one record's payload. Every read that would run past the
/// end throws <see cref="DatFormatException"/> naming the record and the payload offset; counts are checked
/// against the bytes left before anything is allocated.
/// </summary>
public ref struct DatReader
{
    private readonly ReadOnlySpan<byte> _data;
    private int _pos;

    public DatReader(ReadOnlySpan<byte> data, uint recordId = 0)
    {
        _data = data;
        _pos = 0;
        RecordId = recordId;
    }

    /// <summary>The id of the record being read (for error messages).</summary>
    public uint RecordId { get; }

    public readonly int Position => _pos;
    public readonly int Length => _data.Length;
    public readonly int Remaining => _data.Length - _pos;
    public readonly bool AtEnd => _pos >= _data.Length;

    public readonly DatFormatException Error(string expected) => new(expected, recordId: RecordId, payloadOffset: _pos);

    // Every field read goes through here: inlined into each, its error (a message built from three values) made apart.
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private ReadOnlySpan<byte> Take(int n, string what)
    {
        if ((uint)n > (uint)(_data.Length - _pos)) ThrowShort(n, what); // a negative n is a large unsigned one
        var s = _data.Slice(_pos, n);
        _pos += n;
        return s;
    }

    [DoesNotReturn]
    [MethodImpl(MethodImplOptions.NoInlining)]
    private readonly void ThrowShort(int n, string what) => throw Error($"{what} ({n} bytes) but only {_data.Length - _pos} bytes remain");

    public byte ReadByte(string what = "u8") => Take(1, what)[0];
    public sbyte ReadSByte(string what = "i8") => (sbyte)Take(1, what)[0];
    public ushort ReadUInt16(string what = "u16") => BinaryPrimitives.ReadUInt16LittleEndian(Take(2, what));
    public short ReadInt16(string what = "i16") => BinaryPrimitives.ReadInt16LittleEndian(Take(2, what));
    public uint ReadUInt32(string what = "u32") => BinaryPrimitives.ReadUInt32LittleEndian(Take(4, what));
    public int ReadInt32(string what = "i32") => BinaryPrimitives.ReadInt32LittleEndian(Take(4, what));
    public ulong ReadUInt64(string what = "u64") => BinaryPrimitives.ReadUInt64LittleEndian(Take(8, what));
    public float ReadSingle(string what = "f32") => BinaryPrimitives.ReadSingleLittleEndian(Take(4, what));
    public double ReadDouble(string what = "f64") => BinaryPrimitives.ReadDoubleLittleEndian(Take(8, what));

    public ReadOnlySpan<byte> ReadBytes(int count, string what = "bytes") => Take(count, what);

    public Vector3 ReadVector3() => new(ReadSingle("vector x"), ReadSingle("vector y"), ReadSingle("vector z"));

    /// <summary>Quaternion stored W, X, Y, Z.</summary>
    public Quaternion ReadQuaternion()
    {
        var w = ReadSingle("quaternion w");
        var x = ReadSingle("quaternion x");
        var y = ReadSingle("quaternion y");
        var z = ReadSingle("quaternion z");
        return new Quaternion(x, y, z, w);
    }

    public Frame ReadFrame() => new(ReadVector3(), ReadQuaternion());
    public DatPlane ReadPlane() => new(ReadVector3(), ReadSingle("plane d"));
    public DatSphere ReadSphere() => new(ReadVector3(), ReadSingle("sphere radius"));
    public CylSphere ReadCylSphere() => new(ReadVector3(), ReadSingle("cylsphere radius"), ReadSingle("cylsphere height"));
    public ColorArgb ReadColor() => new(ReadUInt32("colour"));

    /// <summary>The variable-length count: 1 byte (&lt; 0x80), 2 bytes (top bits 10) or 4 bytes (top bits 11, last two a LE u16).</summary>
    public uint ReadCompressedUInt(string what = "compressed uint")
    {
        byte b0 = ReadByte(what);
        if ((b0 & 0x80) == 0) return b0;
        byte b1 = ReadByte(what);
        if ((b0 & 0x40) == 0) return (uint)(((b0 & 0x3F) << 8) | b1);
        ushort low = ReadUInt16(what);
        return (uint)((b0 & 0x3F) << 24) | ((uint)b1 << 16) | low;
    }

    /// <summary>
    /// Validates a count read from the file: it must be non-negative and the elements (each at least
    /// <paramref name="minElementSize"/> bytes) must fit in what is left. Stops hostile counts before allocation.
    /// </summary>
    public readonly int CheckCount(long count, int minElementSize, string what) => CheckCountAt(count, minElementSize, what, _pos);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly int CheckCountAt(long count, int minElementSize, string what, int countOffset)
    {
        // (ulong) makes a negative count a large one; within int range the product cannot overflow.
        if ((ulong)count <= int.MaxValue && count * Math.Max(minElementSize, 0) <= Remaining) return (int)count;
        return ThrowBadCount(count, minElementSize, what, countOffset);
    }

    [DoesNotReturn]
    [MethodImpl(MethodImplOptions.NoInlining)]
    private readonly int ThrowBadCount(long count, int minElementSize, string what, int countOffset)
    {
        if (count < 0)
            throw new DatFormatException($"{what}: a non-negative count, found {count}", recordId: RecordId, payloadOffset: countOffset);
        long need = count * Math.Max(minElementSize, 0);
        throw new DatFormatException($"{what}: count {count} needs at least {need} bytes but only {Remaining} remain", recordId: RecordId, payloadOffset: countOffset);
    }

    // The Read*Count helpers report a bad count at the offset of the count field itself.
    public int ReadCount32(int minElementSize, string what)
    {
        int at = _pos;
        return CheckCountAt(ReadUInt32(what), minElementSize, what, at);
    }

    public int ReadCountSigned32(int minElementSize, string what)
    {
        int at = _pos;
        return CheckCountAt(ReadInt32(what), minElementSize, what, at);
    }

    public int ReadCount16(int minElementSize, string what)
    {
        int at = _pos;
        return CheckCountAt(ReadUInt16(what), minElementSize, what, at);
    }

    public int ReadCountCompressed(int minElementSize, string what)
    {
        int at = _pos;
        return CheckCountAt(ReadCompressedUInt(what), minElementSize, what, at);
    }

    /// <summary>Skips to the next multiple of 4 counted from the start of the payload.</summary>
    public void Align4()
    {
        int pad = (4 - (_pos & 3)) & 3;
        if (pad > Remaining) throw Error($"{pad} alignment bytes but only {Remaining} remain");
        _pos += pad;
    }

    /// <summary>Legacy length-prefixed 8-bit string (u16 length, 0xFFFF escapes to a u32), then pad4.</summary>
    public string ReadPString(string what = "string")
    {
        int len = ReadUInt16(what);
        if (len == 0xFFFF) len = CheckCount(ReadUInt32(what), 1, what);
        var bytes = Take(len, what);
        Align4();
        return Encoding.Latin1.GetString(bytes);
    }

    /// <summary>Throws unless every byte of the payload was consumed.</summary>
    public readonly void ExpectEnd(string what)
    {
        if (_pos != _data.Length)
            throw Error($"end of {what}, but {Remaining} unread bytes remain");
    }
}
