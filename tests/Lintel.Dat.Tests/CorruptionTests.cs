using System.Buffers.Binary;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Damaged files give a typed error that names where, and never hang.</summary>
public class CorruptionTests
{
    private static string MakeDat(TempDir dir, int count = 300, int blockSize = 1024, int payload = 2500)
    {
        var path = dir.File("good.dat");
        using var ed = DatEditor.Create(path, DatKind.Portal, blockSize);
        for (uint i = 1; i <= count; i++) ed.Put(i * 2, new byte[payload].Select((_, k) => (byte)(k + i)).ToArray());
        ed.Commit();
        return path;
    }

    private static DatFormatException OpenAndReadAll(string path)
    {
        return Assert.Throws<DatFormatException>(() =>
        {
            using var dat = DatFile.Open(path);
            foreach (var e in dat.Entries()) dat.ReadBytes(e);
        });
    }

    [Fact]
    public void TruncatedHeaderIsReported()
    {
        using var dir = new TempDir();
        var path = dir.File("short.dat");
        File.WriteAllBytes(path, new byte[100]);
        var ex = Assert.Throws<DatFormatException>(() => DatFile.Open(path));
        Assert.Contains("header", ex.Message);
        Assert.Equal(path, ex.File);
        File.WriteAllBytes(path, []);
        Assert.Throws<DatFormatException>(() => DatFile.Open(path));
    }

    [Fact]
    public void WrongMagicIsReported()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        bytes[0x140] = (byte)'X';
        File.WriteAllBytes(path, bytes);
        var ex = Assert.Throws<DatFormatException>(() => DatFile.Open(path));
        Assert.Equal(0x140, ex.FileOffset);
        Assert.Contains("magic", ex.Message);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(3)]
    [InlineData(1022)]
    [InlineData(-1024)]
    [InlineData(1 << 20)]
    public void ImpossibleBlockSizesAreReported(int blockSize)
    {
        using var dir = new TempDir();
        var path = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan(0x144), blockSize);
        File.WriteAllBytes(path, bytes);
        var ex = Assert.Throws<DatFormatException>(() => DatFile.Open(path));
        Assert.Equal(0x144, ex.FileOffset);
    }

    [Fact]
    public void UnknownDatasetTypeIsReported()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan(0x14C), 9);
        File.WriteAllBytes(path, bytes);
        Assert.Equal(0x14C, Assert.Throws<DatFormatException>(() => DatFile.Open(path)).FileOffset);
    }

    [Fact]
    public void TruncatedFileIsReportedWithTheEntry()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        using (var dat = DatFile.Open(path))
        {
            var e = dat.GetEntry(200);
            File.WriteAllBytes(dir.File("cut.dat"), bytes.AsSpan(0, (int)e.Offset + 1500).ToArray());
        }
        // Lintel writes the directory after the payloads, so a cut file loses its root first.
        var cut = dir.File("cut.dat");
        var ex = Assert.Throws<DatFormatException>(() => DatFile.Open(cut));
        Assert.Equal(0x160, ex.FileOffset);
        Assert.Contains("root", ex.Message);
    }

    [Fact]
    public void ALoopingBlockChainIsReported()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir, payload: 5000);
        var bytes = File.ReadAllBytes(path);
        uint offset;
        using (var dat = DatFile.Open(path)) offset = dat.GetEntry(10).Offset;
        uint second = BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan((int)offset));
        BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)second), offset); // block 2 → block 1
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        var ex = Assert.Throws<DatFormatException>(() => broken.ReadBytes(10));
        Assert.Contains("loops", ex.Message);
        Assert.Equal(10u, ex.RecordId);
    }

    [Fact]
    public void AChainThatLeavesTheFileIsReported()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir, payload: 5000);
        var bytes = File.ReadAllBytes(path);
        uint offset;
        using (var dat = DatFile.Open(path)) offset = dat.GetEntry(10).Offset;
        BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)offset), 0x7FFFFF00);
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        var ex = Assert.Throws<DatFormatException>(() => broken.ReadBytes(10));
        Assert.Equal(0x7FFFFF00, ex.FileOffset);
    }

    [Fact]
    public void AnImpossibleEntryCountIsReported()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir, count: 10, payload: 10);
        var bytes = File.ReadAllBytes(path);
        uint root;
        using (var dat = DatFile.Open(path)) root = dat.Header.RootOffset;
        BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan((int)root + 4 + 62 * 4), 5000);
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        var ex = Assert.Throws<DatFormatException>(() => broken.Contains(4));
        Assert.Equal(root, ex.FileOffset);
    }

    [Fact]
    public void AnEntrySizeLargerThanTheFileIsRefusedBeforeAllocating()
    {
        using var dir = new TempDir();
        var path = MakeDat(dir, count: 10, payload: 10);
        var bytes = File.ReadAllBytes(path);
        uint root;
        using (var dat = DatFile.Open(path)) root = dat.Header.RootOffset;
        // entry 0's size field: node + 4 (next ptr) + 252 (branches+count) + 12.
        BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)root + 4 + 252 + 12), 0xFFFFFFF0);
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        var ex = Assert.Throws<DatFormatException>(() => broken.ReadBytes(2));
        Assert.Equal(2u, ex.RecordId);
    }

    [Fact]
    public void CorruptCompressedDataIsReported()
    {
        using var dir = new TempDir();
        var path = dir.File("z.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            ed.Put(5, new byte[5000], compress: true);
            ed.Commit();
        }
        var bytes = File.ReadAllBytes(path);
        uint offset;
        using (var dat = DatFile.Open(path)) offset = dat.GetEntry(5).Offset;
        for (int i = 10; i < 20; i++) bytes[offset + i] ^= 0x5A;
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        Assert.Equal(5u, Assert.Throws<DatFormatException>(() => broken.ReadBytes(5)).RecordId);
    }

    /// <summary>
    /// A compressed entry whose stored size is exactly 4 holds its uncompressed length and no zlib stream. Found by the
    /// dat fuzzer: inflating nothing threw ArgumentNullException (an empty span pins to a null pointer) through
    /// ReadBytes and out of DatVerifier.Verify, and `lintel dat verify` aborted.
    /// </summary>
    [Fact]
    public void ACompressedEntryWithNoStreamIsAFormatErrorNotACrash()
    {
        const uint GfxObj = 0x01000001;
        using var dir = new TempDir();
        var path = dir.File("empty-zlib.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            ed.Put(GfxObj, new byte[40], compress: true); // a typed record: verify parses it
            ed.Commit();
        }
        var bytes = File.ReadAllBytes(path);
        uint root;
        using (var dat = DatFile.Open(path))
        {
            root = dat.Header.RootOffset;
            Assert.True(dat.GetEntry(GfxObj).IsCompressed);
        }
        // entry 0's size field: node + 4 (next ptr) + 252 (branches+count) + 12.
        BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)root + 4 + 252 + 12), 4);
        File.WriteAllBytes(path, bytes);
        using var broken = DatFile.Open(path);
        Assert.Equal(4u, broken.GetEntry(GfxObj).Size);
        var ex = Assert.Throws<DatFormatException>(() => broken.ReadBytes(GfxObj));
        Assert.Equal(GfxObj, ex.RecordId);
        var report = DatVerifier.Verify(broken);
        Assert.Contains(report.Problems, p => p.Id == GfxObj);
    }

    [Fact]
    public void IterationRecordRoundTrips()
    {
        var bytes = new byte[] { 0xD6, 0x03, 0, 0, 0x2A, 0xFC, 0xFF, 0xFF, 1, 0, 0, 0 }; // 982, -982, 1
        var it = RoundTrip.AssertByteExact<DatIteration>(bytes, DatIteration.RecordId);
        Assert.Equal(982, it.Current);
        Assert.True(it.IsComplete);
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<DatIteration>(bytes.AsSpan(0, 8), DatIteration.RecordId));
        var nonDecreasing = new byte[] { 5, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0 };
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<DatIteration>(nonDecreasing, DatIteration.RecordId));
    }
}
