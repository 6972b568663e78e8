using System.Buffers.Binary;
using Lintel.Dat.Container;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Issue 24, item 7: a damaged directory degrades instead of failing. One node with ids out of order, a loop or a
/// dangling child used to make every lookup through it throw; now a lookup finds every entry still reachable from the
/// root, enumeration gives exactly those in id order, `DatVerifier` names the damaged node and its offset, and a
/// rewrite that would drop unreachable entries is refused. The expected sets come from the healthy file's own tree,
/// read before the damage.
/// </summary>
public class DamagedDirectoryTests
{
    private const int BlockSize = 2048; // a 1,716-byte node fits one block: its bytes are at node + 4 + offset

    private static (string Path, uint[] Ids) MakeDat(TempDir dir, int count = 3000)
    {
        var path = dir.File("tree.dat");
        using var ed = DatEditor.Create(path, DatKind.Portal, BlockSize);
        var ids = Enumerable.Range(1, count).Select(i => (uint)i * 3).ToArray();
        foreach (var id in ids) ed.Put(id, BitConverter.GetBytes(id));
        ed.Commit();
        return (path, ids);
    }

    /// <summary>The ids held in the subtree under a node of the healthy file.</summary>
    private static HashSet<uint> Subtree(DatFile dat, uint offset)
    {
        var ids = new HashSet<uint>();
        var stack = new Stack<uint>([offset]);
        while (stack.Count > 0)
        {
            var node = dat.GetNode(stack.Pop());
            ids.UnionWith(node.Ids);
            foreach (var c in node.Children) stack.Push(c);
        }
        return ids;
    }

    private static void AssertFinds(DatFile dat, IEnumerable<uint> reachable, IEnumerable<uint> lost)
    {
        foreach (var id in reachable)
        {
            Assert.True(dat.TryGetEntry(id, out var e), $"0x{id:X8} is reachable but was not found");
            Assert.Equal(BitConverter.GetBytes(id), dat.ReadBytes(e));
        }
        foreach (var id in lost) Assert.False(dat.Contains(id), $"0x{id:X8} is behind the damage");
        Assert.False(dat.Contains(uint.MaxValue));
        Assert.False(dat.Contains(1)); // never written
    }

    [Fact]
    public void ANodeWithIdsOutOfOrderStillServesEveryLookupAndVerifyNamesIt()
    {
        using var dir = new TempDir();
        var (path, ids) = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        uint node;
        using (var dat = DatFile.Open(path))
        {
            var root = dat.GetNode(dat.Header.RootOffset);
            Assert.False(root.IsLeaf);
            node = root.Children[1];
            Assert.True(dat.GetNode(node).Entries.Length >= 4);
        }
        // Swap the node's entries 1 and 2 (24 bytes each, after 62 branches and the count).
        var a = bytes.AsSpan((int)node + 4 + 252 + 24, 24).ToArray();
        bytes.AsSpan((int)node + 4 + 252 + 48, 24).CopyTo(bytes.AsSpan((int)node + 4 + 252 + 24));
        a.CopyTo(bytes.AsSpan((int)node + 4 + 252 + 48));
        File.WriteAllBytes(path, bytes);

        using var broken = DatFile.Open(path);
        AssertFinds(broken, ids, []);
        Assert.Equal(ids, broken.Entries().Select(e => e.Id));
        Assert.Equal(ids.Length, broken.Count);
        var report = DatVerifier.Verify(broken);
        var problem = Assert.Single(report.Problems, p => p.Message.Contains("ids out of order", StringComparison.Ordinal));
        Assert.Equal(node, (uint)problem.FileOffset!.Value);
        Assert.Contains($"directory node 0x{node:X}", problem.Message);
        Assert.Equal(ids.Length, report.Entries);
    }

    [Fact]
    public void ALoopEndsAndEveryEntryStillReachableIsFound()
    {
        using var dir = new TempDir();
        var (path, ids) = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        uint root;
        HashSet<uint> lost;
        using (var dat = DatFile.Open(path))
        {
            root = dat.Header.RootOffset;
            var node = dat.GetNode(root);
            lost = Subtree(dat, node.Children[^1]);
            // Point the root's last child back at the root.
            BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)root + 4 + node.Entries.Length * 4), root);
        }
        File.WriteAllBytes(path, bytes);

        using var broken = DatFile.Open(path);
        var reachable = ids.Where(i => !lost.Contains(i)).ToArray();
        Assert.NotEmpty(lost);
        AssertFinds(broken, reachable, lost);
        Assert.Equal(reachable, broken.Entries().Select(e => e.Id));
        var report = DatVerifier.Verify(broken);
        var loop = Assert.Single(report.Problems, p => p.Message.Contains("loops", StringComparison.Ordinal));
        Assert.Equal(root, (uint)loop.FileOffset!.Value);
        Assert.Contains($"directory node 0x{root:X} is reached twice, from node 0x{root:X}", loop.Message);
    }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void ADanglingOrUnreadableChildLosesOnlyItsSubtreeAndARewriteIsRefused(bool unreadable)
    {
        using var dir = new TempDir();
        var (path, ids) = MakeDat(dir);
        var bytes = File.ReadAllBytes(path);
        uint root, child;
        HashSet<uint> lost;
        using (var dat = DatFile.Open(path))
        {
            root = dat.Header.RootOffset;
            child = dat.GetNode(root).Children[2];
            lost = Subtree(dat, child);
        }
        if (unreadable) BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan((int)child + 4 + 248), 5000); // an impossible entry count
        else BinaryPrimitives.WriteUInt32LittleEndian(bytes.AsSpan((int)root + 4 + 2 * 4), 0x7FFFFFF0); // child 2 outside the file
        File.WriteAllBytes(path, bytes);

        using (var broken = DatFile.Open(path))
        {
            var reachable = ids.Where(i => !lost.Contains(i)).ToArray();
            AssertFinds(broken, reachable, lost);
            Assert.Equal(reachable, broken.Entries().Select(e => e.Id));
            var missing = Assert.Throws<DatEntryNotFoundException>(() => broken.GetEntry(lost.First()));
            Assert.Contains("directory is damaged", missing.Message);
            var report = DatVerifier.Verify(broken);
            var problem = unreadable
                ? Assert.Single(report.Problems, p => p.Message.Contains("cannot be read", StringComparison.Ordinal))
                : Assert.Single(report.Problems, p => p.Message.Contains("points outside the file", StringComparison.Ordinal));
            Assert.Equal(unreadable ? child : root, (uint)problem.FileOffset!.Value);
            Assert.Contains($"directory node 0x{(unreadable ? child : root):X}", problem.Message);
        }

        // Rewriting would drop the unreachable entries for good: refused, the file untouched.
        using (var editor = DatEditor.Open(path))
        {
            editor.Put(1, [1]);
            Assert.Throws<DatFormatException>(editor.Commit);
        }
        Assert.Equal(bytes, File.ReadAllBytes(path));
        Assert.Empty(Directory.GetFiles(dir.Path, "*.tmp"));
    }

    [Fact]
    public void AHealthyTreeIsStillReadWithoutTheSalvage()
    {
        using var dir = new TempDir();
        var (path, ids) = MakeDat(dir);
        using var dat = DatFile.Open(path);
        AssertFinds(dat, ids, []);
        Assert.Equal(ids, dat.Entries().Select(e => e.Id));
        Assert.Null(dat.DirectoryDamage);
    }
}
