using System.Numerics;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// What the IO layer promises the records: the writer keeps every byte however far a write runs past its buffer and
/// grows in amortised steps; a transfer knows its direction, its offset and its writer; runs of values read from
/// their little-endian bytes in file order.
/// </summary>
public class TransferPinTests
{
    /// <summary>The byte a test writes at offset <paramref name="i"/> (every offset in a 251-byte cycle differs).</summary>
    private static byte At(int i) => (byte)(i * 7 + 3);

    /// <summary>
    /// Writes the sizes in order, each a typed write where there is one (u8, u16, u32, u64) and a block otherwise,
    /// and returns the bytes they should leave.
    /// </summary>
    private static byte[] WritePattern(DatWriter w, int[] sizes)
    {
        var expected = new List<byte>();
        foreach (int n in sizes)
        {
            var chunk = new byte[n];
            for (int k = 0; k < n; k++) chunk[k] = At(expected.Count + k);
            switch (n)
            {
                case 1: w.WriteByte(chunk[0]); break;
                case 2: w.WriteUInt16(BitConverter.ToUInt16(chunk)); break;
                case 4: w.WriteUInt32(BitConverter.ToUInt32(chunk)); break;
                case 8: w.WriteUInt64(BitConverter.ToUInt64(chunk)); break;
                default: w.WriteBytes(chunk); break;
            }
            expected.AddRange(chunk);
        }
        return expected.ToArray();
    }

    public static TheoryData<int, int[]> PastTheBuffer => new()
    {
        { 256, [255, 1, 1] }, // the default capacity filled exactly, then one byte past
        { 256, [253, 4] }, // a u32 that straddles the end
        { 16, [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1] }, // one byte at a time, one past
        { 16, [16, 1000] }, // a block far more than double the buffer
        { 16, [100] }, // a first write larger than double the buffer
        { 0, [1, 2, 4, 8, 3] }, // capacities below the minimum
        { 1, [5, 100, 4000, 2] },
        { 1000, [999, 8, 2048] },
    };

    [Theory]
    [MemberData(nameof(PastTheBuffer))]
    public void A_writer_keeps_every_byte_written_past_its_buffer(int capacity, int[] sizes)
    {
        var w = new DatWriter(capacity);
        var expected = WritePattern(w, sizes);
        Assert.Equal(expected.Length, w.Position);
        Assert.Equal(expected, w.WrittenSpan.ToArray());
        Assert.Equal(expected, w.ToArray());

        // Cleared, the writer starts over at offset 0 in the buffer it grew.
        w.Clear();
        Assert.Equal(0, w.Position);
        Assert.Equal(expected, WritePattern(w, sizes));
        Assert.Equal(expected, w.ToArray());
    }

    [Theory]
    [InlineData(16)]
    [InlineData(256)]
    [InlineData(1000)]
    public void A_writer_made_with_the_capacity_a_payload_needs_never_reallocates(int capacity)
    {
        var block = new byte[capacity];
        for (int i = 0; i < capacity; i++) block[i] = At(i);
        // A fresh writer for every measured run: filling one is what is measured, not making it.
        var writers = new DatWriter[100];
        for (int i = 0; i < writers.Length; i++) writers[i] = new DatWriter(capacity);
        int used = 0;
        ThreadAllocations.AssertNone(() =>
        {
            var w = writers[used++];
            w.WriteBytes(block.AsSpan(0, capacity - 1));
            w.WriteByte(block[^1]);
        }, trusted: 3, maxRuns: writers.Length);
        for (int i = 0; i < used; i++) Assert.Equal(block, writers[i].ToArray());
    }

    [Fact]
    public void Growing_a_writer_four_bytes_at_a_time_allocates_less_than_three_times_what_it_holds()
    {
        // Doubling from 256 B to 64 KiB allocates about 128 KiB of buffers; growing only as far as each write needs
        // would allocate (and copy) about half a gigabyte. A JIT compile or a GC pause can only add to a
        // measurement, so any one run within the bound shows the writer is.
        const int Size = 64 * 1024;
        const long Bound = 3L * Size;
        long least = long.MaxValue;
        for (int run = 0; run < 5 && least > Bound; run++)
        {
            var (bytes, _) = ThreadAllocations.MeasureOnce(() =>
            {
                var w = new DatWriter();
                for (int i = 0; i < Size / 4; i++) w.WriteUInt32((uint)i);
                Assert.Equal(Size, w.Position);
            });
            least = Math.Min(least, bytes);
        }
        Assert.True(least <= Bound, $"writing {Size} B allocated at least {least} B (the bound is {Bound} B)");
    }

    [Fact]
    public void A_transfer_gives_the_payload_offset_in_either_direction()
    {
        var w = new DatWriter();
        w.WriteUInt32(0xDEADBEEF); // the writer already holds a field when the transfer starts
        var t = DatTransfer.Writing(w);
        Assert.True(t.IsWriting);
        Assert.Equal(4, t.Position);
        t.U16(7, "u16");
        t.Vector3(Vector3.One, "vector");
        Assert.Equal(18, t.Position);

        var r = new DatReader(w.WrittenSpan);
        r.ReadUInt32();
        var read = DatTransfer.Reading(r);
        Assert.True(read.IsReading);
        Assert.Equal(4, read.Position);
        Assert.Equal(7, read.U16(0, "u16"));
        Assert.Equal(6, read.Position);
    }

    [Fact]
    public void Writing_a_record_to_no_writer_is_refused()
    {
        // Records written with DatTransfer.Write, and with DatTransfer.Writing (a layout that takes arguments).
        Assert.Equal("writer", Assert.Throws<ArgumentNullException>(() => new Palette().Write(null!)).ParamName);
        Assert.Equal("writer", Assert.Throws<ArgumentNullException>(() => new SWVertex().Write(null!)).ParamName);
    }

    [Fact]
    public void A_header_count_is_checked_against_the_bytes_left_before_its_elements_are_read()
    {
        // LandBlockInfo: id, NumCells, u32 object count, u16 building count, u16 pack mask (16 bytes), then one building
        // of the smallest size.
        var info = new LandBlockInfo { Id = 0x1234FFFE, Buildings = [new BuildInfo { ModelId = 0x01000001 }] };
        var bytes = DatRecord.ToBytes(info);
        Assert.Equal(16 + BuildInfo.MinSize, bytes.Length);
        Assert.Equal(0x01000001u, Assert.Single(DatRecord.Parse<LandBlockInfo>(bytes, info.Id).Buildings).ModelId);

        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes[..^1], info.Id));
        Assert.Contains($"LandBlockInfo buildings: count 1 needs at least {BuildInfo.MinSize} bytes", ex.Expected);
        Assert.Contains("only 39 remain", ex.Expected);
        Assert.Equal(16, ex.PayloadOffset);
        Assert.Equal(info.Id, ex.RecordId);
    }

    [Fact]
    public void Runs_read_each_value_from_its_own_little_endian_bytes_in_file_order()
    {
        uint[] u32s = [0x01020304, 0xFFFFFFFE, 7];
        ColorArgb[] colors = [new(0xF1E2D3C4), new(0x00FF0080)];
        Vector2[] uvs = [new(1, -2), new(0.25f, 1e-7f)];
        Vector3[] points = [new(1.5f, -2.25f, 3e10f), new(-0f, 65504f, -1e-30f)];
        DatSphere[] spheres = [new(new Vector3(4, 5, 6), 7.5f), new(new Vector3(-8, 9, -10), 0.125f)];
        CylSphere[] cylinders = [new(new Vector3(11, 12, 13), 14, 15), new(new Vector3(-16, 17, 18), 19.5f, 0.5f)];
        float[] heights = [0, 0.5f, -1234.5f];
        ushort[] u16s = [0x0102, 0xFFFE, 3];

        // The oracle: each value written on its own (BinaryPrimitives, one value at a time).
        var w = new DatWriter();
        foreach (var v in u32s) w.WriteUInt32(v);
        foreach (var c in colors) w.WriteUInt32(c.Value);
        foreach (var v in uvs)
        {
            w.WriteSingle(v.X);
            w.WriteSingle(v.Y);
        }
        foreach (var v in points) w.WriteVector3(v);
        foreach (var s in spheres) w.WriteSphere(s);
        foreach (var c in cylinders) w.WriteCylSphere(c);
        foreach (var h in heights) w.WriteSingle(h);
        foreach (var v in u16s) w.WriteUInt16(v);
        foreach (var v in u16s) w.WriteUInt16(v);
        var bytes = w.ToArray();
        // Anchors by hand: the first u32 and the first UV pair (1.0f, -2.0f).
        Assert.Equal("04030201", Convert.ToHexString(bytes, 0, 4));
        Assert.Equal("0000803F000000C0", Convert.ToHexString(bytes, 20, 8));

        var t = DatTransfer.Reading(new DatReader(bytes));
        Assert.Equal(u32s, t.U32s(null, u32s.Length, "u32s"));
        Assert.Equal(colors, t.Colors(null, colors.Length, "colours"));
        Assert.Equal(uvs, t.Vector2Array(null, uvs.Length, "UVs"));
        Assert.Equal(points, t.Vector3s(null, points.Length, "points"));
        Assert.Equal(spheres, t.Spheres(null, spheres.Length, "spheres"));
        Assert.Equal(cylinders, t.CylSpheres(null, cylinders.Length, "cylinders"));
        var readHeights = new float[heights.Length];
        t.FixedF32s(readHeights, "heights");
        Assert.Equal(heights, readHeights);
        Assert.Equal(u16s, t.U16s(null, u16s.Length, "u16s"));
        var readU16s = new ushort[u16s.Length];
        t.FixedU16s(readU16s, "fixed u16s");
        Assert.Equal(u16s, readU16s);
        Assert.True(t.Reader.AtEnd);

        // And the transfer writes them back to the same bytes.
        var back = new DatWriter();
        var tw = DatTransfer.Writing(back);
        tw.U32s([.. u32s], u32s.Length, "u32s");
        tw.Colors([.. colors], colors.Length, "colours");
        tw.Vector2Array(uvs, uvs.Length, "UVs");
        tw.Vector3s([.. points], points.Length, "points");
        tw.Spheres([.. spheres], spheres.Length, "spheres");
        tw.CylSpheres([.. cylinders], cylinders.Length, "cylinders");
        tw.FixedF32s(heights, "heights");
        tw.U16s([.. u16s], u16s.Length, "u16s");
        tw.FixedU16s(u16s, "fixed u16s");
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(back.WrittenSpan));
    }

    [Fact]
    public void A_run_longer_than_the_bytes_left_is_refused_before_anything_is_read()
    {
        // Two cylinders need 40 bytes; 39 are there.
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var t = DatTransfer.Reading(new DatReader(new byte[39], recordId: 5));
            t.CylSpheres(null, 2, "Setup cylspheres");
        });
        Assert.Contains("Setup cylspheres: count 2 needs at least 40 bytes but only 39 remain", ex.Expected);
        Assert.Equal(0, ex.PayloadOffset);
    }

    /// <summary>
    /// The records read as one copy of their run (their fields lie in memory as in the file) read exactly as their own
    /// transfer reads them one by one, from random bytes (seeded, printed on failure): a field moved or retyped fails.
    /// </summary>
    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    public void ARunReadAsOneCopyIsItsRecordsReadOneByOne(int seed)
    {
        var rng = new Random(seed);
        var bytes = new byte[8 * 40];
        rng.NextBytes(bytes);
        int count = rng.Next(1, 40);
        Assert.Equal(OneByOne<CellPortal>(bytes, count), Blitted<CellPortal>(bytes, count, CellPortal.Size));
        Assert.Equal(OneByOne<BspPortalRef>(bytes, count), Blitted<BspPortalRef>(bytes, count, 4));
        Assert.Empty(Blitted<CellPortal>(bytes, 0, CellPortal.Size));
        // A run longer than the bytes is refused, as record by record.
        Assert.Throws<DatFormatException>(() => Blitted<CellPortal>(bytes.AsSpan(0, 8 * count - 1).ToArray(), count, CellPortal.Size));
    }

    private static T[] Blitted<T>(byte[] bytes, int count, int size)
        where T : unmanaged, IDatTransferable<T>
    {
        // Else the reader falls back to record by record, and the comparison would hold the fallback against itself.
        Assert.Equal(size, System.Runtime.CompilerServices.Unsafe.SizeOf<T>());
        Assert.True(BitConverter.IsLittleEndian, "a big-endian host reads these runs record by record");
        var t = DatTransfer.Reading(new DatReader(bytes));
        var run = t.BlittedArrayOf<T>(null, count, size, "test run");
        Assert.Equal(size * count, t.Reader.Position);
        return run;
    }

    private static T[] OneByOne<T>(byte[] bytes, int count)
        where T : IDatTransferable<T>
    {
        var t = DatTransfer.Reading(new DatReader(bytes));
        var run = new T[count];
        for (int i = 0; i < count; i++) run[i] = T.Transfer(ref t, default);
        return run;
    }
}
