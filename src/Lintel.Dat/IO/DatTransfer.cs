using System.Buffers.Binary;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace Lintel.Dat.IO;

/// <summary>
/// A record's layout, described once and run both ways. Each record has one <c>Transfer</c> method that names its
/// fields in file order; run over a <see cref="DatReader"/>, every call reads its field and returns it (the value
/// passed in is ignored), run over a <see cref="DatWriter"/>, every call writes the value passed in and returns it
/// unchanged. A record's <c>Read</c> and <c>Write</c> are that method driven each way, so a field cannot be read and
/// not written, or written in another place. The reader's checks (bounds, hostile counts) and error messages are the
/// reader's own: a transfer adds only the one well-predicted branch per field that picks the direction.
/// </summary>
internal ref struct DatTransfer
{
    private DatReader _reader;
    private readonly DatWriter? _writer;

    private DatTransfer(DatReader reader)
    {
        _reader = reader;
        _writer = null;
    }

    private DatTransfer(DatWriter writer)
    {
        _reader = default;
        _writer = writer;
    }

    /// <summary>Reads a <typeparamref name="T"/> with its transfer; the reader is left after what it read.</summary>
    public static T Read<T>(ref DatReader reader)
        where T : IDatTransferable<T>
    {
        var t = new DatTransfer(reader);
        var value = T.Transfer(ref t, default);
        reader = t._reader;
        return value;
    }

    /// <summary>Writes <paramref name="value"/> with its transfer.</summary>
    public static void Write<T>(DatWriter writer, T value)
        where T : IDatTransferable<T>
    {
        ArgumentNullException.ThrowIfNull(writer);
        var t = new DatTransfer(writer);
        T.Transfer(ref t, value);
    }

    /// <summary>Reads with a transfer that is not a <see cref="IDatTransferable{TSelf}"/> (it takes arguments): the reader is left after it.</summary>
    public static DatTransfer Reading(DatReader reader) => new(reader);

    public static DatTransfer Writing(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        return new(writer);
    }

    /// <summary>The reader as this transfer has left it (copy it back into the caller's after <see cref="Reading"/>).</summary>
    public readonly DatReader Reader => _reader;

    public readonly bool IsReading => _writer is null;

    public readonly bool IsWriting => _writer is not null;

    /// <summary>Payload offset: bytes read so far, or the writer's length.</summary>
    public readonly int Position => _writer is null ? _reader.Position : _writer.Position;

    /// <summary>A format error at the current read position (reading only; writing has no file to blame).</summary>
    public readonly DatFormatException Error(string expected) => _reader.Error(expected);

    /// <summary>The record id errors name (reading).</summary>
    public readonly uint RecordId => _reader.RecordId;

    // ---- scalars ----

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public byte U8(byte value, string what)
    {
        if (_writer is null) return _reader.ReadByte(what);
        _writer.WriteByte(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public ushort U16(ushort value, string what)
    {
        if (_writer is null) return _reader.ReadUInt16(what);
        _writer.WriteUInt16(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public short I16(short value, string what)
    {
        if (_writer is null) return _reader.ReadInt16(what);
        _writer.WriteInt16(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public uint U32(uint value, string what)
    {
        if (_writer is null) return _reader.ReadUInt32(what);
        _writer.WriteUInt32(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public int I32(int value, string what)
    {
        if (_writer is null) return _reader.ReadInt32(what);
        _writer.WriteInt32(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public float F32(float value, string what)
    {
        if (_writer is null) return _reader.ReadSingle(what);
        _writer.WriteSingle(value);
        return value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public double F64(double value, string what)
    {
        if (_writer is null) return _reader.ReadDouble(what);
        _writer.WriteDouble(value);
        return value;
    }

    public ColorArgb Color(ColorArgb value, string what) => new(U32(value.Value, what));

    /// <summary>Three f32 (12 bytes, one bounds check when reading).</summary>
    public Vector3 Vector3(Vector3 value, string what)
    {
        if (_writer is null) return Vector3At(_reader.ReadBytes(12, what));
        _writer.WriteVector3(value);
        return value;
    }

    /// <summary>Origin, then the quaternion W, X, Y, Z (28 bytes).</summary>
    public Frame Frame(Frame value, string what)
    {
        if (_writer is null)
        {
            var s = _reader.ReadBytes(28, what);
            return new Frame(Vector3At(s), new Quaternion(F32At(s, 16), F32At(s, 20), F32At(s, 24), F32At(s, 12)));
        }
        _writer.WriteFrame(value);
        return value;
    }

    /// <summary>Normal, then D (16 bytes).</summary>
    public DatPlane Plane(DatPlane value, string what)
    {
        if (_writer is null)
        {
            var s = _reader.ReadBytes(16, what);
            return new DatPlane(Vector3At(s), F32At(s, 12));
        }
        _writer.WritePlane(value);
        return value;
    }

    /// <summary>Centre, then radius (16 bytes).</summary>
    public DatSphere Sphere(DatSphere value, string what)
    {
        if (_writer is null)
        {
            var s = _reader.ReadBytes(16, what);
            return new DatSphere(Vector3At(s), F32At(s, 12));
        }
        _writer.WriteSphere(value);
        return value;
    }

    public string PString(string? value, string what)
    {
        if (_writer is null) return _reader.ReadPString(what);
        _writer.WritePString(value ?? "");
        return value!;
    }

    public void Align4()
    {
        if (_writer is null) _reader.Align4();
        else _writer.Align4();
    }

    // ---- counts ----
    // Reading, a count is checked against the bytes left (each element at least minElementSize bytes) before anything
    // is allocated; writing, the count passed (the list's) is written. Fields whose width the count may overflow are
    // checked by the record before it writes.

    public int Count32(int count, int minElementSize, string what)
    {
        if (_writer is null) return _reader.ReadCount32(minElementSize, what);
        _writer.WriteUInt32((uint)count);
        return count;
    }

    public int CountSigned32(int count, int minElementSize, string what)
    {
        if (_writer is null) return _reader.ReadCountSigned32(minElementSize, what);
        _writer.WriteInt32(count);
        return count;
    }

    public int Count16(int count, int minElementSize, string what)
    {
        if (_writer is null) return _reader.ReadCount16(minElementSize, what);
        _writer.WriteUInt16((ushort)count);
        return count;
    }

    public int CountCompressed(int count, int minElementSize, string what)
    {
        if (_writer is null) return _reader.ReadCountCompressed(minElementSize, what);
        _writer.WriteCompressedUInt((uint)count);
        return count;
    }

    /// <summary>A count stored apart from its elements (a u8 or u16 in a header): checked when reading, before the elements.</summary>
    public readonly int CheckCount(int count, int minElementSize, string what) =>
        _writer is null ? _reader.CheckCount(count, minElementSize, what) : count;

    // ---- lists ----

    /// <summary><paramref name="count"/> records of a transferable type.</summary>
    public List<T> List<T>(List<T>? list, int count)
        where T : IDatTransferable<T>
    {
        if (_writer is null)
        {
            var read = new List<T>(count);
            for (int i = 0; i < count; i++) read.Add(T.Transfer(ref this, default));
            return read;
        }
        if (list != null)
            foreach (var item in CollectionsMarshal.AsSpan(list)) T.Transfer(ref this, item);
        return list!;
    }

    // ---- arrays: one object per run, none when the run is empty (the shared empty array) ----

    /// <summary><paramref name="count"/> records of a transferable type, as an array.</summary>
    public T[] ArrayOf<T>(T[]? array, int count)
        where T : IDatTransferable<T>
    {
        if (_writer is null)
        {
            if (count == 0) return [];
            var read = new T[count];
            for (int i = 0; i < read.Length; i++) read[i] = T.Transfer(ref this, default);
            return read;
        }
        if (array != null)
            foreach (var item in array) T.Transfer(ref this, item);
        return array!;
    }

    /// <summary>
    /// <paramref name="count"/> records of <paramref name="size"/> bytes whose fields lie in memory as in the file (in
    /// file order, little-endian, no padding): on a little-endian host read as one copy of the run; otherwise, and when
    /// writing, record by record through their transfer. The count is checked against the bytes left first either way,
    /// so a short run fails with the same error on every host. A test holds each such record's two readings equal.
    /// </summary>
    public T[] BlittedArrayOf<T>(T[]? array, int count, int size, string what)
        where T : unmanaged, IDatTransferable<T>
    {
        if (_writer is null) count = _reader.CheckCount(count, size, what);
        if (_writer is null && BitConverter.IsLittleEndian && Unsafe.SizeOf<T>() == size)
        {
            if (count == 0) return [];
            var read = GC.AllocateUninitializedArray<T>(count);
            _reader.ReadBytes(size * count, what).CopyTo(MemoryMarshal.AsBytes(read.AsSpan()));
            return read;
        }
        return ArrayOf(array, count);
    }

    /// <summary>u16 values as an array, read in one bounds-checked block.</summary>
    public ushort[] U16Array(ushort[]? array, int count, string what)
    {
        if (_writer is null)
        {
            count = _reader.CheckCount(count, 2, what);
            if (count == 0) return [];
            var read = new ushort[count];
            ReadLittleEndian(_reader.ReadBytes(2 * count, what), read);
            return read;
        }
        if (array != null)
            foreach (var v in array) _writer.WriteUInt16(v);
        return array!;
    }

    /// <summary>Bytes as an array, read in one block.</summary>
    public byte[] U8Array(byte[]? array, int count, string what)
    {
        if (_writer is null)
        {
            var bytes = _reader.ReadBytes(count, what);
            return bytes.IsEmpty ? [] : bytes.ToArray();
        }
        if (array != null) _writer.WriteBytes(array);
        return array!;
    }

    /// <summary>(f32, f32) pairs as an array, read in one bounds-checked block.</summary>
    public Vector2[] Vector2Array(Vector2[]? array, int count, string what)
    {
        if (_writer is null) return ReadArrayRun32<Vector2>(count, what);
        if (array != null)
        {
            foreach (var v in array)
            {
                _writer.WriteSingle(v.X);
                _writer.WriteSingle(v.Y);
            }
        }
        return array!;
    }

    /// <summary>One record of a transferable type (a new one when reading).</summary>
    public T Item<T>(T? value)
        where T : IDatTransferable<T> => T.Transfer(ref this, value);

    /// <summary>u16 values, read in one bounds-checked block.</summary>
    public List<ushort> U16s(List<ushort>? list, int count, string what)
    {
        if (_writer is null)
        {
            count = _reader.CheckCount(count, 2, what);
            var read = new List<ushort>(count);
            CollectionsMarshal.SetCount(read, count);
            ReadLittleEndian(_reader.ReadBytes(2 * count, what), CollectionsMarshal.AsSpan(read));
            return read;
        }
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteUInt16(v);
        return list!;
    }

    /// <summary>u32 values, read in one bounds-checked block.</summary>
    public List<uint> U32s(List<uint>? list, int count, string what)
    {
        if (_writer is null) return ReadRun32<uint>(count, what);
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteUInt32(v);
        return list!;
    }

    public List<ColorArgb> Colors(List<ColorArgb>? list, int count, string what)
    {
        if (_writer is null) return ReadRun32<ColorArgb>(count, what);
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteColor(v);
        return list!;
    }

    public List<Vector3> Vector3s(List<Vector3>? list, int count, string what)
    {
        if (_writer is null) return ReadRun32<Vector3>(count, what);
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteVector3(v);
        return list!;
    }

    public List<Frame> Frames(List<Frame>? list, int count, string what)
    {
        if (_writer is null)
        {
            count = _reader.CheckCount(count, 28, what);
            var read = new List<Frame>(count);
            for (int i = 0; i < count; i++) read.Add(Frame(default, what));
            return read;
        }
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteFrame(v);
        return list!;
    }

    public List<DatSphere> Spheres(List<DatSphere>? list, int count, string what)
    {
        if (_writer is null) return ReadRun32<DatSphere>(count, what);
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteSphere(v);
        return list!;
    }

    public List<CylSphere> CylSpheres(List<CylSphere>? list, int count, string what)
    {
        if (_writer is null) return ReadRun32<CylSphere>(count, what);
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WriteCylSphere(v);
        return list!;
    }

    public List<string> PStrings(List<string>? list, int count, string what)
    {
        if (_writer is null)
        {
            var read = new List<string>(count);
            for (int i = 0; i < count; i++) read.Add(_reader.ReadPString(what));
            return read;
        }
        if (list != null)
            foreach (var v in CollectionsMarshal.AsSpan(list)) _writer.WritePString(v ?? "");
        return list!;
    }

    // ---- fixed arrays and blobs ----

    /// <summary><paramref name="count"/> bytes as a new array when reading; the array's bytes when writing.</summary>
    public byte[] Bytes(byte[]? value, int count, string what)
    {
        if (_writer is null) return _reader.ReadBytes(count, what).ToArray();
        _writer.WriteBytes(value);
        return value!;
    }

    /// <summary>Exactly <paramref name="array"/>'s length in bytes, read into it or written from it.</summary>
    public void FixedBytes(byte[] array, string what)
    {
        if (_writer is null) _reader.ReadBytes(array.Length, what).CopyTo(array);
        else _writer.WriteBytes(array);
    }

    /// <summary>Exactly <paramref name="array"/>'s length in u16, read into it or written from it.</summary>
    public void FixedU16s(ushort[] array, string what)
    {
        if (_writer is null)
        {
            ReadLittleEndian(_reader.ReadBytes(2 * array.Length, what), array);
            return;
        }
        foreach (var v in array) _writer.WriteUInt16(v);
    }

    /// <summary>Exactly <paramref name="array"/>'s length in f32, read into it or written from it.</summary>
    public void FixedF32s(float[] array, string what)
    {
        if (_writer is null)
        {
            ReadLittleEndian(_reader.ReadBytes(4 * array.Length, what), MemoryMarshal.Cast<float, uint>(array.AsSpan()));
            return;
        }
        foreach (var v in array) _writer.WriteSingle(v);
    }

    /// <summary>
    /// <paramref name="count"/> values of a struct made of 4-byte fields only (u32, f32, vectors of f32), in the file's
    /// order: the struct's size is its size on disk, so the run is one bounds check and one copy.
    /// </summary>
    private List<T> ReadRun32<T>(int count, string what)
        where T : unmanaged
    {
        count = _reader.CheckCount(count, Unsafe.SizeOf<T>(), what);
        var read = new List<T>(count);
        CollectionsMarshal.SetCount(read, count);
        FillRun32(CollectionsMarshal.AsSpan(read), what);
        return read;
    }

    /// <summary>The same run as an array (none allocated when it is empty).</summary>
    private T[] ReadArrayRun32<T>(int count, string what)
        where T : unmanaged
    {
        count = _reader.CheckCount(count, Unsafe.SizeOf<T>(), what);
        if (count == 0) return [];
        var read = new T[count];
        FillRun32(read.AsSpan(), what);
        return read;
    }

    private void FillRun32<T>(Span<T> into, string what)
        where T : unmanaged =>
        ReadLittleEndian(_reader.ReadBytes(Unsafe.SizeOf<T>() * into.Length, what), MemoryMarshal.Cast<T, uint>(into));

    // Bulk reads: the file is little-endian, so a run of values is one copy, byte-swapped in place on a big-endian host.
    private static void ReadLittleEndian(ReadOnlySpan<byte> s, Span<ushort> into)
    {
        s.CopyTo(MemoryMarshal.AsBytes(into));
        if (!BitConverter.IsLittleEndian) BinaryPrimitives.ReverseEndianness(into, into);
    }

    private static void ReadLittleEndian(ReadOnlySpan<byte> s, Span<uint> into)
    {
        s.CopyTo(MemoryMarshal.AsBytes(into));
        if (!BitConverter.IsLittleEndian) BinaryPrimitives.ReverseEndianness(into, into);
    }

    private static float F32At(ReadOnlySpan<byte> s, int offset) => BinaryPrimitives.ReadSingleLittleEndian(s.Slice(offset));

    private static Vector3 Vector3At(ReadOnlySpan<byte> s) => new(F32At(s, 0), F32At(s, 4), F32At(s, 8));
}

/// <summary>A record (or part of one) whose layout is its <see cref="Transfer"/> method, run to read it and to write it.</summary>
internal interface IDatTransferable<TSelf>
    where TSelf : IDatTransferable<TSelf>
{
    /// <summary>
    /// Transfers every field in file order. Reading, <paramref name="value"/> is default and a new value is returned;
    /// writing, <paramref name="value"/> is written and returned.
    /// </summary>
    static abstract TSelf Transfer(ref DatTransfer t, TSelf? value);
}

/// <summary>
/// Picks a record's reading constructor: one that leaves the lists a read assigns unset, so a read allocates only the
/// lists it returns, not empty ones it then replaces.
/// </summary>
internal readonly struct Unread;
