using System.Buffers.Binary;
using System.Diagnostics;
using Lintel.Dat.Container;
using Lintel.Dat.Tests;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cli.Tests;

/// <summary>
/// Crash safety by fault injection (issue 14): every writer of the `lintel` command is run as a real process and
/// killed with SIGKILL at random points of its run; afterwards each file it writes is, byte for byte, either the old
/// one or the new one, and every dat passes `dat verify`. LINTEL_KILL_POINTS sets the points per writer (default 6;
/// docs/reliability.md records a run of 100) and LINTEL_KILL_SEED their seed.
/// </summary>
public class WriterKillTests(ITestOutputHelper output)
{
    private static readonly int Points = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_KILL_POINTS"), out var p) ? p : 6;
    private static readonly int Seed = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_KILL_SEED"), out var s) ? s : 14;

    /// <summary>A portal dat big enough that rewriting it takes a while: 8,000 entries of 6 KB.</summary>
    private static string BigDat(TempDir dir, string name = "big.dat")
    {
        var path = dir.File(name);
        using var ed = DatEditor.Create(path, DatKind.Portal, 1024);
        var blob = new byte[6000];
        for (uint i = 1; i <= 8000; i++)
        {
            BinaryPrimitives.WriteUInt32LittleEndian(blob, i);
            ed.Put(i, blob);
        }
        ed.Commit();
        return path;
    }

    /// <summary>Every writer stamps this date (SOURCE_DATE_EPOCH), so a completed write is byte for byte the new file.</summary>
    private static ProcessStartInfo Writer(string[] args)
    {
        var psi = LintelProcess.StartInfo(args);
        psi.Environment["SOURCE_DATE_EPOCH"] = "1700000000";
        return psi;
    }

    private static (int Code, string Err) RunToEnd(string[] args)
    {
        using var proc = Process.Start(Writer(args))!;
        var err = proc.StandardError.ReadToEndAsync();
        proc.StandardOutput.ReadToEnd();
        proc.WaitForExit();
        return (proc.ExitCode, err.Result);
    }

    /// <summary>
    /// Restores the old files, starts the writer, kills it after a random delay within its full run's duration (plus a
    /// tenth), then checks every target file is the old or the new one. Returns how often the kill landed while it ran.
    /// With <paramref name="raceTheCommit"/>, every other point instead waits for the writer's temporary file
    /// (`.NAME.*.tmp` beside the first target) to appear and kills it 0–10 ms later: a writer that spends most of its
    /// run computing and little writing is then still caught mid-rewrite and around the rename.
    /// </summary>
    private int KillAtRandomPoints(string writer, string[] args, IReadOnlyDictionary<string, byte[]> old, IReadOnlyDictionary<string, byte[]> @new, TimeSpan full, bool raceTheCommit = false)
    {
        var rng = new Random(Seed);
        int killed = 0, asOld = 0, asNew = 0, midWrite = 0;
        var first = old.Keys.First();
        for (int point = 0; point < Points; point++)
        {
            foreach (var (file, bytes) in old) File.WriteAllBytes(file, bytes);
            var delay = TimeSpan.FromMilliseconds(rng.NextDouble() * full.TotalMilliseconds * 1.1);
            var afterTemp = TimeSpan.FromMilliseconds(rng.NextDouble() * 10);
            using var proc = Process.Start(Writer(args))!;
            bool exited;
            if (raceTheCommit && point % 2 == 1)
            {
                while (!proc.HasExited && !TempBeside(first)) Thread.Yield();
                var clock = Stopwatch.StartNew();
                while (clock.Elapsed < afterTemp && !proc.HasExited) Thread.SpinWait(100);
                exited = proc.HasExited;
            }
            else exited = proc.WaitForExit(delay);
            if (!exited)
            {
                proc.Kill(entireProcessTree: true); // SIGKILL: no finally blocks, no flushes
                killed++;
            }
            proc.WaitForExit();
            foreach (var (file, oldBytes) in old)
            {
                // A temporary file left beside the target (`.NAME.*.tmp`, DatEditor and WalkRecorder) means the kill
                // caught the writer mid-rewrite; clear it so the next point counts afresh.
                var leftovers = Directory.GetFiles(Path.GetDirectoryName(file)!, $".{Path.GetFileName(file)}.*.tmp");
                if (leftovers.Length > 0) midWrite++;
                foreach (var t in leftovers) File.Delete(t);
                var now = File.ReadAllBytes(file);
                bool isOld = now.AsSpan().SequenceEqual(oldBytes), isNew = now.AsSpan().SequenceEqual(@new[file]);
                Assert.True(isOld || isNew, $"{writer}, kill point {point} ({delay.TotalMilliseconds:F0} ms, seed {Seed}): {Path.GetFileName(file)} is neither the old file nor the new one ({now.Length} bytes)");
                if (isOld) asOld++;
                else asNew++;
                if (file.EndsWith(".dat", StringComparison.Ordinal))
                {
                    using var dat = DatFile.Open(file);
                    Assert.True(DatVerifier.Verify(dat).IsClean, $"{writer}, kill point {point}: {Path.GetFileName(file)} fails dat verify");
                }
            }
        }
        output.WriteLine($"{writer}: {Points} kill points (seed {Seed}, full run {full.TotalMilliseconds:F0} ms): {killed} killed while running, {midWrite} of them mid-rewrite (a temporary file left beside a target); files found old {asOld}, new {asNew}");
        return killed;
    }

    private static bool TempBeside(string file) =>
        Directory.EnumerateFiles(Path.GetDirectoryName(file)!, $".{Path.GetFileName(file)}.*.tmp").Any();

    private static Dictionary<string, byte[]> Snapshot(params string[] files) => files.ToDictionary(f => f, File.ReadAllBytes);

    private (Dictionary<string, byte[]> New, TimeSpan Full) FullRun(string[] args, params string[] files)
    {
        var clock = Stopwatch.StartNew();
        var (code, err) = RunToEnd(args);
        Assert.True(code == 0, $"lintel {string.Join(' ', args)} failed: {err}");
        return (Snapshot(files), clock.Elapsed);
    }

    [LongFact]
    public void DatPutKilledAnywhereLeavesTheOldDatOrTheNewOne()
    {
        using var dir = new TempDir();
        var path = BigDat(dir);
        var payload = dir.File("new.bin");
        File.WriteAllBytes(payload, new byte[] { 42, 42, 42 });
        var old = Snapshot(path);
        string[] args = ["dat", "put", path, "0x00001000", "--from", payload];
        var (@new, full) = FullRun(args, path);
        Assert.False(@new[path].AsSpan().SequenceEqual(old[path]));
        Assert.True(KillAtRandomPoints("dat put", args, old, @new, full) > 0, "every kill came after the writer finished: the test proved nothing");
    }

    [LongFact]
    public void DatRmKilledAnywhereLeavesTheOldDatOrTheNewOne()
    {
        using var dir = new TempDir();
        var path = BigDat(dir);
        var old = Snapshot(path);
        string[] args = ["dat", "rm", path, "0x00000007"];
        var (@new, full) = FullRun(args, path);
        Assert.True(KillAtRandomPoints("dat rm", args, old, @new, full) > 0, "every kill came after the writer finished: the test proved nothing");
    }

    [LongFact]
    public void WorldBuildKilledAnywhereLeavesEachFileOldOrNew()
    {
        using var dir = new TempDir();
        var world = Path.Combine(dir.Path, "world");
        Assert.Equal(0, RunToEnd(["world", "build", "--out", world, "--grid", "3", "--corridor", "20"]).Code); // the old world differs
        string[] files = [Path.Combine(world, "client_cell_1.dat"), Path.Combine(world, "client_portal.dat"), Path.Combine(world, "manifest.json")];
        var old = Snapshot(files);
        string[] args = ["world", "build", "--out", world];
        var (@new, full) = FullRun(args, files);
        Assert.False(@new[files[0]].AsSpan().SequenceEqual(old[files[0]]));
        Assert.True(KillAtRandomPoints("world build", args, old, @new, full) > 0, "every kill came after the writer finished: the test proved nothing");
    }

    [LongFact]
    public void WalkRecordKilledAnywhereLeavesTheOldCaptureOrTheNewOne()
    {
        using var dir = new TempDir();
        var world = Path.Combine(dir.Path, "world");
        Assert.Equal(0, RunToEnd(["world", "build", "--out", world, "--corridor", "20"]).Code);
        var capture = dir.File("walk.jsonl");
        Assert.Equal(0, RunToEnd(["walk", "--scenario", "cottage-door", "--world", world, "--record", capture]).Code);
        var old = Snapshot(capture);
        string[] args = ["walk", "--scenario", "dungeon-walk", "--world", world, "--record", capture];
        var (@new, full) = FullRun(args, capture);
        Assert.True(KillAtRandomPoints("walk --record", args, old, @new, full) > 0, "every kill came after the writer finished: the test proved nothing");
    }

    [LongFact]
    public void PvsWriteKilledAnywhereLeavesTheOldCellDatOrTheNewOne()
    {
        using var dir = new TempDir();
        var world = Path.Combine(dir.Path, "world");
        Assert.Equal(0, RunToEnd(["world", "build", "--out", world, "--corridor", "20"]).Code);
        var cellDat = Path.Combine(world, "client_cell_1.dat");
        // Empty every EnvCell's stored stab list, so that --write rewrites each of them (hundreds of records), whatever
        // the world's stored lists were.
        using (var editor = DatEditor.Open(cellDat))
        {
            foreach (var id in editor.Ids().Where(id => (id & 0xFFFF) is >= 0x0100 and < 0xFFFE).ToList())
            {
                var cell = Lintel.Dat.Records.DatRecord.Parse<Lintel.Dat.Records.EnvCell>(editor.ReadBytes(id), id);
                cell.VisibleCells = [];
                editor.Put(cell);
            }
            editor.Commit();
        }
        var old = Snapshot(cellDat);
        string[] args = ["pvs", "--world", world, "--write"];
        var (@new, full) = FullRun(args, cellDat);
        Assert.False(@new[cellDat].AsSpan().SequenceEqual(old[cellDat]));
        Assert.True(KillAtRandomPoints("pvs --write", args, old, @new, full, raceTheCommit: true) > 0, "every kill came after the writer finished: the test proved nothing");
    }

    /// <summary>A dat on a 1 MiB tmpfs (root only: elsewhere the test says so and checks nothing).</summary>
    [Fact]
    public void AFullDiskGivesAClearErrorAndLeavesTheDatUntouched()
    {
        using var dir = new TempDir();
        var mount = Path.Combine(dir.Path, "small");
        Directory.CreateDirectory(mount);
        if (!Mount(mount, "size=1m"))
        {
            output.WriteLine("not root or no tmpfs here: the full-disk case is covered by DatEditorFaultTests' failing stream");
            return;
        }
        try
        {
            var path = Path.Combine(mount, "small.dat");
            using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
            {
                ed.Put(1, new byte[300_000]);
                ed.Commit();
            }
            var before = File.ReadAllBytes(path);
            var payload = dir.File("big.bin");
            File.WriteAllBytes(payload, new byte[600_000]); // the rewrite needs ~900 KB beside a 300 KB original: no room
            var (code, err) = RunToEnd(["dat", "put", path, "0x00000002", "--from", payload]);
            Assert.Equal(1, code);
            Assert.StartsWith("lintel: ", err);
            Assert.Contains("space", err, StringComparison.OrdinalIgnoreCase);
            Assert.DoesNotContain("   at ", err);
            Assert.Equal(before, File.ReadAllBytes(path));
            Assert.Equal([Path.GetFileName(path)], Directory.GetFiles(mount).Select(f => Path.GetFileName(f)).Where(f => !f.EndsWith(".lock", StringComparison.Ordinal))); // no temporary file left behind (the lock file stays)
        }
        finally
        {
            Umount(mount);
        }
    }

    [Fact]
    public void AReadOnlyTargetGivesAClearErrorAndLeavesItUntouched()
    {
        using var dir = new TempDir();
        var mount = Path.Combine(dir.Path, "ro");
        Directory.CreateDirectory(mount);
        if (!Mount(mount, "size=4m"))
        {
            output.WriteLine("not root or no tmpfs here: nothing to check");
            return;
        }
        try
        {
            var path = Path.Combine(mount, "small.dat");
            using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
            {
                ed.Put(1, new byte[1000]);
                ed.Commit();
            }
            var capture = Path.Combine(mount, "walk.jsonl");
            File.WriteAllText(capture, "old\n");
            var before = File.ReadAllBytes(path);
            Assert.True(Run("mount", "-o", "remount,ro", mount), "remount read-only");
            var payload = dir.File("p.bin");
            File.WriteAllBytes(payload, [1, 2, 3]);
            foreach (var args in new[] { new[] { "dat", "put", path, "0x00000002", "--from", payload }, ["dat", "rm", path, "0x00000001"] })
            {
                var (code, err) = RunToEnd(args);
                Assert.Equal(1, code);
                Assert.StartsWith("lintel: ", err);
                Assert.Contains("read-only", err, StringComparison.OrdinalIgnoreCase);
                Assert.DoesNotContain("   at ", err);
                Assert.Equal(before, File.ReadAllBytes(path));
            }
            var walk = RunToEnd(["walk", "--scenario", "cottage-door", "--record", capture]);
            Assert.Equal(1, walk.Code);
            // The first use of a fresh cache prints "building the sample world…" before the error.
            Assert.StartsWith("lintel: ", walk.Err.Split('\n', StringSplitOptions.RemoveEmptyEntries)[^1]);
            Assert.Equal("old\n", File.ReadAllText(capture));
        }
        finally
        {
            Umount(mount);
        }
    }

    private static bool Mount(string dir, string options) =>
        OperatingSystem.IsLinux() && Environment.UserName == "root" && Run("mount", "-t", "tmpfs", "-o", options, "tmpfs", dir);

    private static void Umount(string dir) => Run("umount", "-l", dir);

    private static bool Run(string file, params string[] args)
    {
        try
        {
            using var p = Process.Start(new ProcessStartInfo(file, args) { RedirectStandardError = true, RedirectStandardOutput = true })!;
            p.WaitForExit();
            return p.ExitCode == 0;
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return false;
        }
    }
}
