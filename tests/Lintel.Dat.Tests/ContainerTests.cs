using System.Buffers.Binary;
using Lintel.Dat.Container;
using Xunit;

namespace Lintel.Dat.Tests;

public class ContainerTests
{
    private static byte[] PayloadFor(uint id, int length)
    {
        var b = new byte[length];
        var rng = new Random((int)id);
        rng.NextBytes(b);
        return b;
    }

    private static int LengthFor(uint id) => (int)(id % 97 * 13 % 3000);

    [Fact]
    public void NewEmptyDatHasTheRetailHeader()
    {
        using var dir = new TempDir();
        var path = dir.File("client_cell_1.dat");
        using (DatEditor.Create(path, DatKind.Cell, 256)) { }
        var bytes = File.ReadAllBytes(path);
        Assert.Equal(0x00005442u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(0x140)));
        Assert.Equal(256u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(0x144)));
        Assert.Equal((uint)bytes.Length, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(0x148)));
        Assert.Equal(2u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(0x14C)));
        Assert.Equal(0u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(0x160)));
        using var dat = DatFile.Open(path);
        Assert.Equal(DatKind.Cell, dat.Kind);
        Assert.Equal(256, dat.BlockSize);
        Assert.Equal(0, dat.Count);
        Assert.False(dat.Contains(0x12340100));
        Assert.Throws<DatEntryNotFoundException>(() => dat.ReadBytes(0x12340100));
    }

    [Fact]
    public void CreateRefusesToReplaceAnExistingFile()
    {
        using var dir = new TempDir();
        var path = dir.File("a.dat");
        File.WriteAllText(path, "precious");
        Assert.Throws<IOException>(() => DatEditor.Create(path, DatKind.Portal, 1024));
        Assert.Equal("precious", File.ReadAllText(path));
    }

    [Theory]
    [InlineData(256)]
    [InlineData(1024)]
    public void LargeMultiLevelTreeSupportsLookupEnumerationReplaceAndDelete(int blockSize)
    {
        using var dir = new TempDir();
        var path = dir.File("big.dat");
        var ids = new List<uint>();
        var rng = new Random(7);
        var set = new HashSet<uint>();
        while (set.Count < 21_000) set.Add((uint)rng.NextInt64(1, uint.MaxValue));
        ids.AddRange(set);
        using (var ed = DatEditor.Create(path, DatKind.Portal, blockSize))
        {
            foreach (var id in ids) ed.Put(id, PayloadFor(id, LengthFor(id)));
            ed.Commit();
        }
        ids.Sort();
        using (var dat = DatFile.Open(path))
        {
            Assert.Equal(ids.Count, dat.Count);
            Assert.Equal(ids, dat.Entries().Select(e => e.Id));
            foreach (var id in ids.Where((_, i) => i % 37 == 0))
                Assert.Equal(PayloadFor(id, LengthFor(id)), dat.ReadBytes(id));
            uint lo = ids[5000], hi = ids[5100];
            Assert.Equal(ids.Where(i => i >= lo && i <= hi), dat.Entries(lo, hi).Select(e => e.Id));
            Assert.Equal(ids.Where(i => i >= lo + 1 && i <= hi - 1), dat.Entries(lo + 1, hi - 1).Select(e => e.Id));
            Assert.False(dat.Contains(0));
        }
        var replaced = ids.Where((_, i) => i % 101 == 0).ToList();
        var deleted = ids.Where((_, i) => i % 101 == 50).ToList();
        using (var ed = DatEditor.Open(path))
        {
            foreach (var id in replaced) ed.Put(id, PayloadFor(id + 1, 5000));
            foreach (var id in deleted) Assert.True(ed.Delete(id));
            Assert.False(ed.Delete(0));
            ed.Commit();
        }
        using (var dat = DatFile.Open(path))
        {
            var expected = ids.Except(deleted).ToList();
            Assert.Equal(expected, dat.Entries().Select(e => e.Id));
            foreach (var id in replaced) Assert.Equal(PayloadFor(id + 1, 5000), dat.ReadBytes(id));
            foreach (var id in deleted) Assert.False(dat.Contains(id));
            Assert.Equal(PayloadFor(ids[1], LengthFor(ids[1])), dat.ReadBytes(ids[1]));
        }
        AssertWriterInvariants(path);
    }

    /// <summary>Walks the written file: zeroed unused slots, leaves with branch 0 = 0, every chain ends with next = 0.</summary>
    internal static void AssertWriterInvariants(string path)
    {
        var bytes = File.ReadAllBytes(path);
        using var dat = DatFile.Open(path);
        int bs = dat.BlockSize;
        Assert.Equal((uint)bytes.Length, dat.Header.FileSize);
        Assert.Equal(0, bytes.Length % bs);
        void CheckChain(uint offset, long size)
        {
            long pos = offset, left = size;
            while (true)
            {
                uint next = BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan((int)pos));
                left -= bs - 4;
                if (left <= 0)
                {
                    Assert.Equal(0u, next);
                    return;
                }
                Assert.NotEqual(0u, next);
                pos = next;
            }
        }
        var stack = new Stack<uint>();
        if (dat.Header.RootOffset != 0) stack.Push(dat.Header.RootOffset);
        while (stack.Count > 0)
        {
            var node = dat.GetNode(stack.Pop());
            CheckChain(node.Offset, DirectoryNode.ByteSize);
            var raw = new byte[DirectoryNode.ByteSize];
            dat.ReadChain(node.Offset, raw.Length, raw, null);
            int used = node.IsLeaf ? 0 : node.Entries.Length + 1;
            for (int i = used; i < DirectoryNode.BranchSlots; i++)
                Assert.Equal(0u, BinaryPrimitives.ReadUInt32LittleEndian(raw.AsSpan(i * 4)));
            Assert.All(raw.AsSpan(DirectoryNode.BranchSlots * 4 + 4 + node.Entries.Length * DatEntry.ByteSize).ToArray(), b => Assert.Equal(0, b));
            foreach (var c in node.Children) stack.Push(c);
            foreach (var e in node.Entries)
            {
                CheckChain(e.Offset, e.Size);
                Assert.Equal(DatEntry.DefaultVersion, e.Version);
            }
        }
    }

    [Fact]
    public void CompressedEntriesAreInflatedOnRead()
    {
        using var dir = new TempDir();
        var path = dir.File("z.dat");
        var payload = Enumerable.Range(0, 10_000).Select(i => (byte)(i % 7)).ToArray();
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            ed.Put(0x06000001, payload, compress: true);
            ed.Commit();
            Assert.Equal(payload, ed.ReadBytes(0x06000001));
        }
        using var dat = DatFile.Open(path);
        var e = dat.GetEntry(0x06000001);
        Assert.True(e.IsCompressed);
        Assert.True(e.Size < 1000);
        Assert.Equal(payload.Length, dat.GetPayloadLength(e));
        Assert.Equal(payload, dat.ReadBytes(0x06000001));
    }

    [Fact]
    public void SmallRecordsAreReadWithoutCopying()
    {
        using var dir = new TempDir();
        var path = dir.File("s.dat");
        using (var ed = DatEditor.Create(path, DatKind.Cell, 256))
        {
            ed.Put(0x7D64FFFF, PayloadFor(1, 252));
            ed.Put(0x7D640100, PayloadFor(2, 900));
            ed.Commit();
        }
        using var dat = DatFile.Open(path);
        Assert.True(dat.TryGetContiguousPayload(dat.GetEntry(0x7D64FFFF), out var span));
        Assert.Equal(PayloadFor(1, 252), span.ToArray());
        Assert.False(dat.TryGetContiguousPayload(dat.GetEntry(0x7D640100), out _));
        Assert.Equal(PayloadFor(2, 900), dat.ReadBytes(0x7D640100));
    }

    [Fact]
    public void ReadsNodesWhoseUnusedSlotsHoldDatReaderWriterFill()
    {
        using var dir = new TempDir();
        var path = dir.File("drw.dat");
        var ids = Enumerable.Range(1, 200).Select(i => (uint)i * 3).ToList();
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            foreach (var id in ids) ed.Put(id, PayloadFor(id, 10));
            ed.Commit();
        }
        // Overwrite every unused branch slot of every node with 0xCDCDCDCD, as DatReaderWriter writes them.
        var bytes = File.ReadAllBytes(path);
        using (var dat = DatFile.Open(path))
        {
            var stack = new Stack<uint>([dat.Header.RootOffset]);
            while (stack.Count > 0)
            {
                var node = dat.GetNode(stack.Pop());
                int used = node.IsLeaf ? 0 : node.Entries.Length + 1;
                for (int i = used; i < DirectoryNode.BranchSlots; i++)
                    BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)node.Offset + 4 + i * 4), DirectoryNode.UnusedSlotFill);
                foreach (var c in node.Children) stack.Push(c);
            }
        }
        File.WriteAllBytes(path, bytes);
        using var drw = DatFile.Open(path);
        Assert.Equal(ids, drw.Entries().Select(e => e.Id));
        foreach (var id in ids) Assert.Equal(PayloadFor(id, 10), drw.ReadBytes(id));
    }

    [Fact]
    public void ConcurrentReadersSeeTheSameData()
    {
        using var dir = new TempDir();
        var path = dir.File("c.dat");
        var ids = Enumerable.Range(1, 3000).Select(i => (uint)i * 11).ToArray();
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            foreach (var id in ids) ed.Put(id, PayloadFor(id, LengthFor(id)));
            ed.Commit();
        }
        using var dat = DatFile.Open(path);
        int failures = 0;
        Parallel.For(0, 8, t =>
        {
            for (int k = t; k < ids.Length; k += 3)
                if (!dat.ReadBytes(ids[k]).AsSpan().SequenceEqual(PayloadFor(ids[k], LengthFor(ids[k])))) Interlocked.Increment(ref failures);
        });
        Assert.Equal(0, failures);
    }

    [Fact]
    public void AFailedCommitLeavesTheOriginalIntact()
    {
        using var dir = new TempDir();
        var path = dir.File("keep.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            for (uint i = 1; i <= 500; i++) ed.Put(i, PayloadFor(i, 700));
            ed.Commit();
        }
        var before = File.ReadAllBytes(path);
        using (var ed = DatEditor.Open(path))
        {
            for (uint i = 1; i <= 500; i++) ed.Put(i, PayloadFor(i + 9, 900));
            ed.AfterChainWritten = written =>
            {
                if (written > 100_000) throw new IOException("simulated crash");
            };
            Assert.Throws<IOException>(() => ed.Commit());
        }
        Assert.Equal(before, File.ReadAllBytes(path));
        Assert.Equal(["keep.dat", "keep.dat.lock"], Directory.GetFiles(dir.Path).Select(Path.GetFileName).Order()); // no temporary file; the lock file stays
        using var dat = DatFile.Open(path);
        Assert.Equal(PayloadFor(3, 700), dat.ReadBytes(3));
    }
}
