using Lintel.Dat.Container;
using Lintel.Fuzz;
using Lintel.Samples;
using SharpFuzz;

// lintel-fuzz TARGET                 run under afl-fuzz (SharpFuzz's out-of-process fork server: a hang or a hard crash of one
//                                    input is reported as such instead of taking the fuzzer's server down)
// lintel-fuzz TARGET --replay PATH…  run files or folders through the target; exit 1 on any untyped exception
// lintel-fuzz --seeds DIR            write a seed corpus for every target into DIR/<target>/
if (args.Length >= 2 && args[0] == "--seeds") return WriteSeeds(args[1]);
if (args.Length == 0 || !FuzzTargets.All.TryGetValue(args[0], out var target))
{
    Console.Error.WriteLine($"lintel-fuzz: give a target ({string.Join(", ", FuzzTargets.All.Keys)}), then --replay PATH… or nothing (under afl-fuzz); or --seeds DIR");
    return 2;
}
if (args.Length >= 2 && args[1] == "--replay") return Replay(args[0], args.Skip(2));

Fuzzer.OutOfProcess.Run(stream =>
{
    using var buffer = new MemoryStream();
    stream.CopyTo(buffer);
    try
    {
        target(buffer.ToArray());
    }
    catch (Exception ex) when (FuzzTargets.IsTyped(ex))
    {
        // Rejected with a typed exception: what bad input is meant to get.
    }
});
return 0;

static int Replay(string name, IEnumerable<string> paths)
{
    int files = 0, accepted = 0, failures = 0;
    foreach (var file in paths.SelectMany(p => Directory.Exists(p) ? Directory.EnumerateFiles(p, "*", SearchOption.AllDirectories) : [p]).Order())
    {
        files++;
        try
        {
            if (FuzzTargets.Accepts(name, File.ReadAllBytes(file))) accepted++;
        }
        catch (Exception ex)
        {
            failures++;
            Console.Error.WriteLine($"{file}: {ex.GetType().Name}: {ex.Message}\n{ex.StackTrace}");
        }
    }
    Console.WriteLine($"{name}: {files} inputs, {accepted} accepted, {files - accepted - failures} rejected with a typed exception, {failures} failures");
    return failures == 0 ? 0 : 1;
}

static int WriteSeeds(string dir)
{
    var records = SampleRecords.PortalSamples(new Random(1)).Select(r => (DatKind.Portal, r))
        .Concat(SampleRecords.CellSamples(new Random(2)).Select(r => (DatKind.Cell, r)));
    var scenarios = Directory.Exists("scenarios")
        ? Directory.GetFiles("scenarios", "*.json").Order().Select(f => (Path.GetFileName(f), File.ReadAllText(f)))
        : [];
    foreach (var (t, name, bytes) in FuzzTargets.Seeds(records, SmallDat(DatKind.Cell), SmallDat(DatKind.Portal), scenarios))
    {
        Directory.CreateDirectory(Path.Combine(dir, t));
        File.WriteAllBytes(Path.Combine(dir, t, name), bytes);
    }
    Console.WriteLine($"seeds written to {dir}");
    return 0;
}

// A dat of a few small records, with the smallest block size, so that the fuzzer's inputs stay small.
static byte[] SmallDat(DatKind kind)
{
    var path = Path.Combine(Path.GetTempPath(), $"lintel-seed-{Guid.NewGuid():N}.dat");
    try
    {
        using (var ed = DatEditor.Create(path, kind, 64))
        {
            if (kind == DatKind.Cell)
            {
                ed.Put(SampleRecords.LandBlockInfo(0xA9B4FFFE));
                ed.Put(SampleRecords.LandBlock(0xA9B4FFFF, new Random(5)));
            }
            else
            {
                var palette = SampleRecords.Palette(0x04000001);
                palette.Colors.RemoveRange(2, palette.Colors.Count - 2);
                ed.Put(palette);
                ed.Put(0x0A000001, [9, 9, 9]);
            }
            ed.Commit();
        }
        return File.ReadAllBytes(path);
    }
    finally
    {
        File.Delete(path);
    }
}
