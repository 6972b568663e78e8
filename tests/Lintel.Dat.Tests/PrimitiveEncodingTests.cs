using System.Numerics;
using System.Text;
using CsCheck;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Hand-written byte vectors for the primitive encodings the geometry records rely on (spec §1.1, §3.5).</summary>
public class PrimitiveEncodingTests
{
    private static byte[] Hex(string hex) => Convert.FromHexString(hex.Replace(" ", ""));

    private static string Written(Action<DatWriter> write)
    {
        var w = new DatWriter();
        write(w);
        return Convert.ToHexString(w.WrittenSpan);
    }

    [Theory]
    // 1-byte form: b0 < 0x80, value = b0.
    [InlineData("00", 0u)]
    [InlineData("05", 5u)]
    [InlineData("7F", 0x7Fu)]
    // 2-byte form: top bits 10, value = ((b0 & 0x3F) << 8) | b1.
    [InlineData("80 80", 0x80u)]
    [InlineData("81 23", 0x0123u)]
    [InlineData("BF FF", 0x3FFFu)]
    // 4-byte form: top bits 11, value = ((b0 & 0x3F) << 24) | (b1 << 16) | u16le(b2, b3); b2 is the LOW byte.
    [InlineData("C0 00 00 40", 0x4000u)]
    [InlineData("C1 23 67 45", 0x01234567u)]
    [InlineData("C0 01 02 00", 0x00010002u)]
    [InlineData("FF FF FF FF", 0x3FFFFFFFu)]
    public void CompressedUInt_reads_and_writes_each_form(string hex, uint value)
    {
        var bytes = Hex(hex);
        var r = new DatReader(bytes);
        Assert.Equal(value, r.ReadCompressedUInt());
        Assert.True(r.AtEnd);
        Assert.Equal(Convert.ToHexString(bytes), Written(w => w.WriteCompressedUInt(value)));
    }

    [Fact]
    public void CompressedUInt_four_byte_form_stores_its_low_half_little_endian()
    {
        // 0x00AB1234: b0 = 0xC0 | 0x00, b1 = 0xAB, then the u16 0x1234 little-endian: 34 12.
        Assert.Equal("C0AB3412", Written(w => w.WriteCompressedUInt(0x00AB1234)));
        var r = new DatReader(Hex("C0 AB 34 12"));
        Assert.Equal(0x00AB1234u, r.ReadCompressedUInt());
    }

    [Fact]
    public void CompressedUInt_truncated_throws_format_exception()
    {
        foreach (var hex in new[] { "", "80", "C0", "C0 00", "C0 00 00" })
        {
            Assert.Throws<DatFormatException>(() =>
            {
                var r = new DatReader(Hex(hex));
                r.ReadCompressedUInt();
            });
        }
    }

    [Fact]
    public void CompressedUInt_property_round_trip_uses_expected_length()
    {
        Gen.UInt[0, 0x3FFFFFFF].Sample(v =>
        {
            var w = new DatWriter();
            w.WriteCompressedUInt(v);
            int expected = v < 0x80 ? 1 : v < 0x4000 ? 2 : 4;
            Assert.Equal(expected, w.Position);
            var r = new DatReader(w.WrittenSpan);
            Assert.Equal(v, r.ReadCompressedUInt());
            Assert.True(r.AtEnd);
        });
    }

    [Theory]
    [InlineData(0x40000000u)]
    [InlineData(uint.MaxValue)]
    public void CompressedUInt_refuses_a_value_past_30_bits_and_writes_nothing(uint value)
    {
        var w = new DatWriter();
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() => w.WriteCompressedUInt(value));
        Assert.Equal("v", ex.ParamName);
        Assert.Equal(value, ex.ActualValue);
        Assert.Equal(0, w.Position);
    }

    [Fact]
    public void Colour_is_stored_b_g_r_a_and_gives_each_channel()
    {
        var bytes = Hex("C4 D3 E2 F1"); // B, G, R, A
        var r = new DatReader(bytes);
        var c = r.ReadColor();
        Assert.Equal(0xF1E2D3C4u, c.Value);
        Assert.Equal((0xF1, 0xE2, 0xD3, 0xC4), (c.A, c.R, c.G, c.B));
        Assert.Equal("C4D3E2F1", Written(w => w.WriteColor(c)));
    }

    [Fact]
    public void A_read_past_the_end_names_what_it_wanted_and_the_bytes_left()
    {
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(new byte[6], recordId: 0x0A0B0C0D);
            r.ReadUInt32();
            r.ReadUInt32("colour");
        });
        Assert.Contains("colour (4 bytes) but only 2 bytes remain", ex.Expected);
        Assert.Equal(4, ex.PayloadOffset);
        Assert.Equal(0x0A0B0C0Du, ex.RecordId);
    }

    [Fact]
    public void A_count_of_elements_that_take_no_bytes_may_reach_int_MaxValue_and_no_further()
    {
        var r = new DatReader(Hex("FF FF FF 7F"));
        Assert.Equal(int.MaxValue, r.ReadCount32(0, "markers"));
        Assert.True(r.AtEnd);

        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var past = new DatReader(Hex("00 00 00 80"), recordId: 7);
            past.ReadCount32(0, "markers");
        });
        Assert.Contains("markers: count 2147483648", ex.Expected);
        Assert.Equal(0, ex.PayloadOffset); // the count field itself
    }

    /// <summary>
    /// The reader's checks take unsigned compares on the fast path (a negative length or count is a large unsigned
    /// one), their errors made apart: a negative count, a negative length and a count the bytes left cannot hold still
    /// fail, naming what and where.
    /// </summary>
    [Fact]
    public void A_negative_count_or_length_is_a_format_error_not_a_read()
    {
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(Hex("01 02 03 04 FF FF FF FF"), recordId: 9);
            r.ReadUInt32();
            r.ReadCountSigned32(1, "portals");
        });
        Assert.Contains("portals: a non-negative count, found -1", ex.Expected);
        Assert.Equal(4, ex.PayloadOffset);

        var bytes = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(new byte[8], recordId: 9);
            r.ReadBytes(-1, "tail");
        });
        Assert.Contains("tail (-1 bytes) but only 8 bytes remain", bytes.Expected);
        Assert.Equal(0, bytes.PayloadOffset);

        var tooMany = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(Hex("03 00 00 00 AA BB"), recordId: 9);
            r.ReadCount32(2, "ids");
        });
        Assert.Contains("ids: count 3 needs at least 6 bytes but only 2 remain", tooMany.Expected);
        Assert.Equal(0, tooMany.PayloadOffset); // the count field itself
    }

    [Theory]
    [InlineData(0, "0000")]
    [InlineData(0xFFFE, "FEFF")] // the longest length the u16 holds
    [InlineData(0xFFFF, "FFFFFFFF0000")] // 0xFFFF is the escape, so this length goes in the u32 after it
    [InlineData(0x10000, "FFFF00000100")]
    public void PString_escapes_a_length_of_0xFFFF_or_more_to_a_u32(int length, string header)
    {
        var text = string.Create(length, 0, static (chars, _) =>
        {
            for (int i = 0; i < chars.Length; i++) chars[i] = (char)(0x20 + i % 0xE0); // Latin-1, high half too
        });
        var w = new DatWriter();
        w.WritePString(text);
        var bytes = w.ToArray();

        int start = header.Length / 2, end = start + length;
        Assert.Equal(header, Convert.ToHexString(bytes, 0, start));
        Assert.Equal(Encoding.Latin1.GetBytes(text), bytes[start..end]);
        Assert.Equal((end + 3) & ~3, bytes.Length);
        Assert.All(bytes[end..], b => Assert.Equal(0, b));

        var r = new DatReader(bytes);
        Assert.Equal(text, r.ReadPString());
        Assert.True(r.AtEnd);
    }

    [Fact]
    public void Quaternion_is_stored_w_x_y_z()
    {
        var bytes = Hex(
            "00 00 80 3F" + // W = 1.0
            "00 00 00 40" + // X = 2.0
            "00 00 40 40" + // Y = 3.0
            "00 00 80 40"); // Z = 4.0
        var r = new DatReader(bytes);
        var q = r.ReadQuaternion();
        Assert.Equal(new Quaternion(2, 3, 4, 1), q);
        Assert.True(r.AtEnd);
        Assert.Equal(Convert.ToHexString(bytes), Written(w => w.WriteQuaternion(q)));
    }

    [Fact]
    public void Frame_is_origin_then_quaternion_w_first()
    {
        var bytes = Hex(
            "00 00 20 41" + // origin X = 10.0
            "00 00 A0 C1" + // origin Y = -20.0
            "00 00 00 3F" + // origin Z = 0.5
            "F3 04 35 3F" + // W = 0.70710677
            "00 00 00 00" + // X = 0
            "00 00 00 00" + // Y = 0
            "F3 04 35 BF"); // Z = -0.70710677
        var r = new DatReader(bytes);
        var f = r.ReadFrame();
        Assert.Equal(new Vector3(10, -20, 0.5f), f.Origin);
        Assert.Equal(0.70710677f, f.Orientation.W);
        Assert.Equal(-0.70710677f, f.Orientation.Z);
        Assert.Equal(Convert.ToHexString(bytes), Written(w => w.WriteFrame(f)));
    }

    [Fact]
    public void Plane_and_sphere_are_vector_then_scalar()
    {
        var bytes = Hex(
            "00 00 00 00" + "00 00 00 00" + "00 00 80 3F" + // normal (0, 0, 1)
            "00 00 80 BF");                                // D = -1
        var r = new DatReader(bytes);
        var p = r.ReadPlane();
        Assert.Equal(new DatPlane(Vector3.UnitZ, -1), p);
        Assert.Equal(Convert.ToHexString(bytes), Written(w => w.WritePlane(p)));

        var sphere = Hex("00 00 80 3F" + "00 00 00 40" + "00 00 40 40" + "00 00 80 40"); // centre (1, 2, 3), radius 4
        var rs = new DatReader(sphere);
        Assert.Equal(new DatSphere(new Vector3(1, 2, 3), 4), rs.ReadSphere());
    }

    [Theory]
    [InlineData("46 41 45 4C", BspTag.LEAF, "LEAF")] // "FAEL" on disk
    [InlineData("54 52 4F 50", BspTag.PORT, "PORT")] // "TROP"
    [InlineData("6E 6E 50 42", BspTag.BPnn, "BPnn")]
    [InlineData("6E 49 50 42", BspTag.BPIn, "BPIn")]
    [InlineData("4E 49 70 42", BspTag.BpIN, "BpIN")]
    [InlineData("4E 6E 70 42", BspTag.BpnN, "BpnN")]
    [InlineData("4E 49 50 42", BspTag.BPIN, "BPIN")]
    [InlineData("4E 6E 50 42", BspTag.BPnN, "BPnN")]
    [InlineData("4C 4F 50 42", BspTag.BPOL, "BPOL")]
    [InlineData("4C 46 50 42", BspTag.BPFL, "BPFL")]
    public void Bsp_tags_are_reversed_ascii_on_disk(string hex, uint tag, string ascii)
    {
        var r = new DatReader(Hex(hex));
        Assert.Equal(tag, r.ReadUInt32());
        Assert.Equal(ascii, BspTag.ToAscii(tag));
        Assert.Equal(Convert.ToHexString(Hex(hex)), Written(w => w.WriteUInt32(tag)));
    }

    [Fact]
    public void Bsp_tag_letters_give_child_presence()
    {
        Assert.True(BspTag.HasPositiveChild(BspTag.BPnn) && !BspTag.HasNegativeChild(BspTag.BPnn));
        Assert.True(BspTag.HasPositiveChild(BspTag.BPIn) && !BspTag.HasNegativeChild(BspTag.BPIn));
        Assert.True(!BspTag.HasPositiveChild(BspTag.BpIN) && BspTag.HasNegativeChild(BspTag.BpIN));
        Assert.True(!BspTag.HasPositiveChild(BspTag.BpnN) && BspTag.HasNegativeChild(BspTag.BpnN));
        Assert.True(BspTag.HasPositiveChild(BspTag.BPIN) && BspTag.HasNegativeChild(BspTag.BPIN));
        Assert.True(BspTag.HasPositiveChild(BspTag.BPnN) && BspTag.HasNegativeChild(BspTag.BPnN));
        Assert.True(BspTag.HasPositiveChild(BspTag.PORT) && BspTag.HasNegativeChild(BspTag.PORT));
        Assert.False(BspTag.HasPositiveChild(BspTag.LEAF) || BspTag.HasNegativeChild(BspTag.LEAF));
        Assert.False(BspTag.HasPositiveChild(BspTag.BPOL) || BspTag.HasNegativeChild(BspTag.BPOL));
        Assert.False(BspTag.IsKnown(0x58585858));
        Assert.Equal("....", BspTag.ToAscii(0x00010203));
    }
}
