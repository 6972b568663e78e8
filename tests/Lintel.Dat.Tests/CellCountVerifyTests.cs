using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Issue 15: `dat verify` checks each LandBlockInfo's cell count against the EnvCells present (the format stores only
/// the count, so a loader looks for 0x0100 … 0x0100 + NumCells − 1). Mismatches are warnings: the records read fine,
/// and the loader copes (an absent cell is missing, an extra one unreachable).
/// </summary>
public class CellCountVerifyTests
{
    private static DatVerifyReport VerifyCellDat(params IDatRecord[] records)
    {
        using var dir = new TempDir();
        var path = dir.File("client_cell_1.dat");
        using (var editor = DatEditor.Create(path, DatKind.Cell, 256))
        {
            editor.FixedDate = 1_700_000_000;
            foreach (var r in records) editor.Put(r);
            editor.Commit();
        }
        using var dat = DatFile.Open(path);
        return DatVerifier.Verify(dat);
    }

    private static LandBlockInfo Info(uint block, uint cells) => new() { Id = block << 16 | 0xFFFE, NumCells = cells };

    private static EnvCell Cell(uint block, ushort part) => new() { Id = block << 16 | part, EnvironmentId = 0x0101 };

    [Fact]
    public void MatchingCountsAreClean()
    {
        var report = VerifyCellDat(Info(0xA9B4, 3), Cell(0xA9B4, 0x0100), Cell(0xA9B4, 0x0101), Cell(0xA9B4, 0x0102), Info(0xA9B5, 0));
        Assert.True(report.IsClean, string.Join("\n", report.Problems));
        Assert.Empty(report.Warnings);
    }

    [Fact]
    public void ACountedCellThatIsAbsentIsAWarningNamingIt()
    {
        var report = VerifyCellDat(Info(0xA9B4, 5), Cell(0xA9B4, 0x0100), Cell(0xA9B4, 0x0102), Cell(0xA9B4, 0x0103));
        Assert.True(report.IsClean);
        var p = Assert.Single(report.Warnings);
        Assert.Equal(0xA9B4FFFEu, p.Id);
        Assert.Contains("lists 5 EnvCells but 0xA9B40101 and 1 more are not in the dat", p.Message); // 0x0101 and 0x0104
    }

    [Fact]
    public void CellsBeyondTheCountOrWithoutAnInfoAreWarnings()
    {
        var report = VerifyCellDat(Info(0xA9B4, 1), Cell(0xA9B4, 0x0100), Cell(0xA9B4, 0x0101), Cell(0xA9B4, 0x0102), Cell(0x1010, 0x0100));
        Assert.True(report.IsClean);
        Assert.Equal(2, report.Warnings.Count);
        Assert.Equal(0x10100100u, report.Warnings[0].Id);
        Assert.Contains("no landblock info 0x1010FFFE", report.Warnings[0].Message);
        Assert.Equal(0xA9B40101u, report.Warnings[1].Id);
        Assert.Contains("beyond the 1 its landblock info 0xA9B4FFFE lists (with 1 more)", report.Warnings[1].Message);
    }
}

/// <summary>
/// A verify reads every directory node once and keeps none of them (on a retail-size cell dat they were tens of
/// megabytes held for the file's life); lookups afterwards read the nodes they need and find every entry.
/// </summary>
public class VerifyMemoryTests
{
    [Fact]
    public void AVerifyKeepsNoDirectoryNodeAndLookupsStillFindEveryEntry()
    {
        using var dir = new TempDir();
        var path = dir.File("client_cell_1.dat");
        var ids = new List<uint>();
        using (var editor = DatEditor.Create(path, DatKind.Cell, 256))
        {
            editor.FixedDate = 1_700_000_000;
            for (uint block = 0; block < 8; block++)
            {
                editor.Put(new LandBlockInfo { Id = block << 16 | 0xFFFE, NumCells = 60 });
                ids.Add(block << 16 | 0xFFFE);
                for (ushort part = 0x0100; part < 0x0100 + 60; part++)
                {
                    editor.Put(new EnvCell { Id = block << 16 | part, EnvironmentId = 0x0101 });
                    ids.Add(block << 16 | part);
                }
            }
            editor.Commit();
        }
        using var dat = DatFile.Open(path);
        var report = DatVerifier.Verify(dat);
        Assert.True(report.IsClean, string.Join("\n", report.Problems));
        Assert.Equal(ids.Count, report.Entries);
        Assert.True(report.Entries > 2 * 61, "the directory has several nodes");
        Assert.Equal(0, dat.CachedNodeCount);
        foreach (uint id in ids)
            Assert.True(dat.TryGetEntry(id, out var e) && e.Id == id, $"0x{id:X8} found after the verify");
        Assert.True(dat.CachedNodeCount > 1, "the lookups cache the nodes they read");
    }
}
