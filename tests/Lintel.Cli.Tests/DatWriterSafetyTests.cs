using System.Diagnostics;
using Lintel.Dat.Container;
using Lintel.Dat.Tests;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 24, items 1 and 2, with the real `lintel` as separate processes: one writer at a time per dat (nothing lost when
/// ten run at once), a waiter that gives up names the holder, readers are never blocked, and a rewrite respects the file
/// (read-only refused; mode, owner and group kept; a symbolic link written through and kept).
/// </summary>
public class DatWriterSafetyTests(ITestOutputHelper output)
{
    /// <summary>Rounds of ten concurrent writers: 3 by default (CI), 20 with LINTEL_CONCURRENT_WRITER_ROUNDS=20.</summary>
    private static readonly int Rounds = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_CONCURRENT_WRITER_ROUNDS"), out var r) ? r : 3;

    private static (int Code, string Out, string Err) Lintel(params string[] args)
    {
        var psi = LintelProcess.StartInfo(args);
        using var proc = Process.Start(psi)!;
        var err = proc.StandardError.ReadToEndAsync();
        var o = proc.StandardOutput.ReadToEnd();
        proc.WaitForExit();
        return (proc.ExitCode, o, err.Result);
    }

    private static string SmallCellDat(TempDir dir)
    {
        SmallDats.Write(dir.Path);
        return dir.File("client_cell_1.dat");
    }

    [LongFact]
    public void TenConcurrentPutsOfDistinctEntriesAllLandAndTheDatVerifies()
    {
        using var dir = new TempDir();
        SmallDats.Write(dir.Path);
        var dat = dir.File("client_portal.dat"); // ids 0x7F…: a type Lintel keeps raw, so any payload verifies
        var original = File.ReadAllBytes(dat);
        var clock = Stopwatch.StartNew();
        for (int round = 0; round < Rounds; round++)
        {
            File.WriteAllBytes(dat, original);
            var payloads = new string[10];
            for (int i = 0; i < 10; i++)
            {
                payloads[i] = dir.File($"p{i}.bin");
                File.WriteAllBytes(payloads[i], Enumerable.Range(0, 300 + i).Select(b => (byte)(b * 7 + i)).ToArray());
            }
            // Ten writers at once, each its own entry; each waits as long as it takes (the machine may be busy).
            var procs = Enumerable.Range(0, 10).Select(i =>
            {
                var psi = LintelProcess.StartInfo("dat", "put", dat, $"0x{0x7F000100 + i:X8}", "--from", payloads[i], "--wait", "600");
                return Process.Start(psi)!;
            }).ToList();
            foreach (var p in procs)
            {
                var err = p.StandardError.ReadToEnd();
                p.StandardOutput.ReadToEnd();
                p.WaitForExit();
                Assert.True(p.ExitCode == 0, $"round {round}: a writer failed ({p.ExitCode}): {err}");
                p.Dispose();
            }
            using var d = DatFile.Open(dat);
            for (int i = 0; i < 10; i++)
                Assert.Equal(File.ReadAllBytes(payloads[i]), d.ReadBytes((uint)(0x7F000100 + i)));
            Assert.True(d.Contains(0x06000001), "the entries that were there before are kept");
            var report = DatVerifier.Verify(d);
            Assert.True(report.IsClean, string.Join("; ", report.Problems));
            Assert.Equal(15, report.Entries);
        }
        output.WriteLine($"{Rounds} rounds of 10 concurrent `dat put` in {clock.Elapsed.TotalSeconds:F1} s");
    }

    [LongFact]
    public void ASecondWriterWaitsItsBoundThenFailsNamingTheHolderAndReadersAreNotBlocked()
    {
        using var dir = new TempDir();
        var dat = SmallCellDat(dir);
        var before = File.ReadAllBytes(dat);
        File.WriteAllBytes(dir.File("p.bin"), [1, 2, 3]);
        using (var holder = DatEditor.Open(dat))
        {
            var clock = Stopwatch.StartNew();
            var (code, _, err) = Lintel("dat", "put", dat, "0xA9B40100", "--from", dir.File("p.bin"), "--wait", "0.5");
            Assert.Equal(1, code);
            var lines = err.Split('\n', StringSplitOptions.RemoveEmptyEntries);
            Assert.Single(lines);
            Assert.StartsWith("lintel: ", lines[0]);
            Assert.Contains($"pid {Environment.ProcessId}", lines[0]);
            Assert.Contains("--wait", lines[0]);
            Assert.True(clock.Elapsed >= TimeSpan.FromSeconds(0.5), "it waited its bound first");
            // Readers take no lock: another process lists and verifies the dat while the writer holds it.
            var ls = Lintel("dat", "ls", dat);
            Assert.Equal(0, ls.Code);
            Assert.Contains("0xA9B4FFFF", ls.Out);
            Assert.Equal(0, Lintel("dat", "verify", dat).Code);
        }
        Assert.Equal(before, File.ReadAllBytes(dat));
        // Released: the same put now goes through.
        Assert.Equal(0, Lintel("dat", "put", dat, "0xA9B40100", "--from", dir.File("p.bin"), "--wait", "0").Code);
    }

    [Fact]
    public void AReadOnlyDatIsRefusedInOneLineAndLeftAsItWas()
    {
        if (OperatingSystem.IsWindows()) return;
        using var dir = new TempDir();
        var dat = SmallCellDat(dir);
        File.WriteAllBytes(dir.File("p.bin"), [1, 2, 3]);
        File.SetUnixFileMode(dat, UnixFileMode.UserRead | UnixFileMode.GroupRead | UnixFileMode.OtherRead); // 444
        var before = File.ReadAllBytes(dat);
        foreach (var args in new[] { new[] { "dat", "put", dat, "0xA9B40100", "--from", dir.File("p.bin") }, ["dat", "rm", dat, "0xA9B4FFFF"] })
        {
            var (code, _, err) = Lintel(args);
            Assert.Equal(1, code);
            var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
            Assert.StartsWith("lintel: ", line);
            Assert.Contains("read-only", line);
            Assert.Equal(before, File.ReadAllBytes(dat));
            Assert.Equal(UnixFileMode.UserRead | UnixFileMode.GroupRead | UnixFileMode.OtherRead, File.GetUnixFileMode(dat));
        }
        Assert.Empty(Directory.GetFiles(dir.Path, "*.tmp"));
    }

    [Fact]
    public void AReplacedDatKeepsItsModeOwnerAndGroup()
    {
        if (!OperatingSystem.IsLinux()) return;
        using var dir = new TempDir();
        var dat = SmallCellDat(dir);
        File.WriteAllBytes(dir.File("p.bin"), [1, 2, 3]);
        var mode = UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.GroupRead; // 640
        File.SetUnixFileMode(dat, mode);
        bool root = Environment.UserName == "root";
        if (root) Assert.True(Run("chown", "1234:2345", dat), "chown");
        var owner = Stat(dat);
        Assert.Equal(0, Lintel("dat", "put", dat, "0xA9B40100", "--from", dir.File("p.bin")).Code);
        Assert.Equal(mode, File.GetUnixFileMode(dat));
        Assert.Equal(owner, Stat(dat));
        if (root) Assert.Equal("1234:2345", Stat(dat));
        else output.WriteLine("not root: the owner could not be changed to another user, so only this user's ownership was checked");
        using var d = DatFile.Open(dat);
        Assert.Equal([1, 2, 3], d.ReadBytes(0xA9B40100));
    }

    [Fact]
    public void ASymbolicLinkIsWrittenThroughAndStaysALink()
    {
        if (OperatingSystem.IsWindows()) return;
        using var dir = new TempDir();
        var dat = SmallCellDat(dir);
        Directory.CreateDirectory(dir.File("links"));
        var link = dir.File("links/cell.dat");
        File.CreateSymbolicLink(link, dat);
        File.WriteAllBytes(dir.File("p.bin"), [9, 8, 7]);
        Assert.Equal(0, Lintel("dat", "put", link, "0xA9B40100", "--from", dir.File("p.bin")).Code);
        Assert.Equal(dat, new FileInfo(link).LinkTarget);
        using (var d = DatFile.Open(dat)) Assert.Equal([9, 8, 7], d.ReadBytes(0xA9B40100));
        Assert.Empty(Directory.GetFiles(dir.File("links"), "*.tmp"));
        Assert.Equal(["cell.dat"], Directory.GetFileSystemEntries(dir.File("links")).Select(Path.GetFileName));
    }

    /// <summary>What the README documents: a rename gives the path a new file, so another hard link keeps the old one.</summary>
    [Fact]
    public void AnotherHardLinkKeepsTheOldContentAsDocumented()
    {
        if (!OperatingSystem.IsLinux()) return;
        using var dir = new TempDir();
        var dat = SmallCellDat(dir);
        var other = dir.File("other-name.dat");
        Assert.True(Run("ln", dat, other), "ln");
        var before = File.ReadAllBytes(dat);
        File.WriteAllBytes(dir.File("p.bin"), [5]);
        Assert.Equal(0, Lintel("dat", "put", dat, "0xA9B40100", "--from", dir.File("p.bin")).Code);
        Assert.Equal(before, File.ReadAllBytes(other));
        using var d = DatFile.Open(dat);
        Assert.Equal([5], d.ReadBytes(0xA9B40100));
    }

    private static string Stat(string path)
    {
        var psi = new ProcessStartInfo("stat", ["-c", "%u:%g", path]) { RedirectStandardOutput = true };
        using var p = Process.Start(psi)!;
        var text = p.StandardOutput.ReadToEnd().Trim();
        p.WaitForExit();
        return text;
    }

    private static bool Run(string file, params string[] args)
    {
        var psi = new ProcessStartInfo(file, args) { RedirectStandardOutput = true, RedirectStandardError = true };
        using var p = Process.Start(psi)!;
        p.StandardOutput.ReadToEnd();
        p.StandardError.ReadToEnd();
        p.WaitForExit();
        return p.ExitCode == 0;
    }
}
