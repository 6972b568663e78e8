using System.Buffers.Binary;
using System.Numerics;
using System.Text;

namespace Lintel.Dat.IO;

/// <summary>Growable little-endian writer that mirrors <see cref="DatReader"/>. Padding is written as zeros.</summary>
public sealed class DatWriter
{
    private byte[] _buffer;
    private int _length;

    public DatWriter(int initialCapacity = 256) => _buffer = new byte[Math.Max(16, initialCapacity)];

    public int Position => _length;
    public ReadOnlySpan<byte> WrittenSpan => _buffer.AsSpan(0, _length);
    public byte[] ToArray() => _buffer.AsSpan(0, _length).ToArray();
    public void Clear() => _length = 0;

    private Span<byte> Grow(int n)
    {
        if (_length + n > _buffer.Length)
            Array.Resize(ref _buffer, Math.Max(_buffer.Length * 2, _length + n));
        var s = _buffer.AsSpan(_length, n);
        _length += n;
        return s;
    }

    public void WriteByte(byte v) => Grow(1)[0] = v;
    public void WriteSByte(sbyte v) => Grow(1)[0] = (byte)v;
    public void WriteUInt16(ushort v) => BinaryPrimitives.WriteUInt16LittleEndian(Grow(2), v);
    public void WriteInt16(short v) => BinaryPrimitives.WriteInt16LittleEndian(Grow(2), v);
    public void WriteUInt32(uint v) => BinaryPrimitives.WriteUInt32LittleEndian(Grow(4), v);
    public void WriteInt32(int v) => BinaryPrimitives.WriteInt32LittleEndian(Grow(4), v);
    public void WriteUInt64(ulong v) => BinaryPrimitives.WriteUInt64LittleEndian(Grow(8), v);
    public void WriteSingle(float v) => BinaryPrimitives.WriteSingleLittleEndian(Grow(4), v);
    public void WriteDouble(double v) => BinaryPrimitives.WriteDoubleLittleEndian(Grow(8), v);
    public void WriteBytes(ReadOnlySpan<byte> bytes) => bytes.CopyTo(Grow(bytes.Length));

    public void WriteVector3(Vector3 v)
    {
        WriteSingle(v.X);
        WriteSingle(v.Y);
        WriteSingle(v.Z);
    }

    /// <summary>Quaternion written W, X, Y, Z.</summary>
    public void WriteQuaternion(Quaternion q)
    {
        WriteSingle(q.W);
        WriteSingle(q.X);
        WriteSingle(q.Y);
        WriteSingle(q.Z);
    }

    public void WriteFrame(Frame f)
    {
        WriteVector3(f.Origin);
        WriteQuaternion(f.Orientation);
    }

    public void WritePlane(DatPlane p)
    {
        WriteVector3(p.Normal);
        WriteSingle(p.D);
    }

    public void WriteSphere(DatSphere s)
    {
        WriteVector3(s.Center);
        WriteSingle(s.Radius);
    }

    public void WriteCylSphere(CylSphere c)
    {
        WriteVector3(c.Origin);
        WriteSingle(c.Radius);
        WriteSingle(c.Height);
    }

    public void WriteColor(ColorArgb c) => WriteUInt32(c.Value);

    /// <summary>
    /// Writes the shortest CompressedUInt form: one byte; a big-endian u16 tagged 10 in its top bits; or a big-endian
    /// u32 tagged 11, except that its low u16 is stored little-endian.
    /// </summary>
    public void WriteCompressedUInt(uint v)
    {
        if (v < 0x80) WriteByte((byte)v);
        else if (v < 0x4000) BinaryPrimitives.WriteUInt16BigEndian(Grow(2), (ushort)(0x8000 | v));
        else if (v < 0x40000000)
        {
            var s = Grow(4);
            BinaryPrimitives.WriteUInt32BigEndian(s, 0xC000_0000 | v);
            BinaryPrimitives.WriteUInt16LittleEndian(s[2..], (ushort)v);
        }
        else throw new ArgumentOutOfRangeException(nameof(v), v, "CompressedUInt holds at most 30 bits");
    }

    public void Align4()
    {
        int pad = (4 - (_length & 3)) & 3;
        Grow(pad).Clear();
    }

    public void WritePString(string s)
    {
        var bytes = Encoding.Latin1.GetBytes(s);
        if (bytes.Length >= 0xFFFF)
        {
            WriteUInt16(0xFFFF);
            WriteUInt32((uint)bytes.Length);
        }
        else WriteUInt16((ushort)bytes.Length);
        WriteBytes(bytes);
        Align4();
    }
}
