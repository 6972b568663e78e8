using System.Buffers.Binary;
using System.Diagnostics;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.Samples;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Seeded mutation fuzzing: valid payloads and whole dats are damaged at random and must only ever produce
/// Lintel's typed exceptions — never another exception, a hang or a crash. By default each test runs a fixed
/// number of seeded iterations (deterministic in CI); set LINTEL_FUZZ_SECONDS to run for that long instead, and
/// LINTEL_FUZZ_SEED (default 20261214) for another sequence. A failure names the seed and the iteration.
/// </summary>
public class FuzzTests
{
    private static readonly TimeSpan? Budget = double.TryParse(Environment.GetEnvironmentVariable("LINTEL_FUZZ_SECONDS"), out var s) ? TimeSpan.FromSeconds(s) : null;
    private static readonly int Seed = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_FUZZ_SEED"), out var v) ? v : 20261214;

    private static readonly uint[] Interesting = [0, 1, 0x7F, 0x80, 0xFF, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF, 0x3FFF, 0x4000, 0xCDCDCDCD];

    /// <summary>One random damage: bit flip, interesting dword, truncation, insertion, or deletion.</summary>
    internal static byte[] Mutate(byte[] input, Random rng)
    {
        var b = new List<byte>(input);
        int ops = 1 + rng.Next(3);
        for (int k = 0; k < ops && b.Count > 0; k++)
        {
            int at = rng.Next(b.Count);
            switch (rng.Next(6))
            {
                case 0:
                    b[at] ^= (byte)(1 << rng.Next(8));
                    break;
                case 1:
                    b[at] = (byte)rng.Next(256);
                    break;
                case 2:
                    {
                        uint val = Interesting[rng.Next(Interesting.Length)];
                        for (int i = 0; i < 4 && at + i < b.Count; i++) b[at + i] = (byte)(val >> (8 * i));
                        break;
                    }
                case 3:
                    b.RemoveRange(at, b.Count - at);
                    break;
                case 4:
                    b.InsertRange(at, Enumerable.Range(0, 1 + rng.Next(8)).Select(_ => (byte)rng.Next(256)));
                    break;
                default:
                    b.RemoveRange(at, Math.Min(b.Count - at, 1 + rng.Next(8)));
                    break;
            }
        }
        return b.ToArray();
    }

    /// <summary>Runs <paramref name="iterations"/> seeded iterations, or for LINTEL_FUZZ_SECONDS when set.</summary>
    private static void RunFor(int iterations, Action<Random, int> iteration)
    {
        var rng = new Random(Seed);
        var clock = Stopwatch.StartNew();
        var worker = Task.Run(() =>
        {
            for (int i = 0; Budget is { } b ? clock.Elapsed < b : i < iterations; i++) iteration(rng, i);
        });
        // A hang is a failure, not a stuck test run.
        Assert.True(worker.Wait((Budget ?? TimeSpan.FromMinutes(2)) + TimeSpan.FromSeconds(60)), $"fuzz iteration hung (seed {Seed})");
    }

    [Fact]
    public void DamagedRecordPayloadsOnlyThrowDatFormatException()
    {
        var records = SampleRecords.PortalSamples(new Random(1)).Select(r => (Kind: DatKind.Portal, r))
            .Concat(SampleRecords.CellSamples(new Random(2)).Select(r => (Kind: DatKind.Cell, r)))
            .Select(x => (Type: DatRecordTypes.Classify(x.Kind, x.r.Id), x.r.Id, Bytes: DatRecord.ToBytes(x.r)))
            .ToArray();
        Assert.All(records, r => Assert.True(DatRecordTypes.IsTyped(r.Type)));
        int parsed = 0, rejected = 0;
        RunFor(20_000, (rng, i) =>
        {
            var (type, id, bytes) = records[i % records.Length];
            var damaged = Mutate(bytes, rng);
            try
            {
                var record = DatRecordTypes.Parse(type, damaged, id)!;
                // Whatever parses must write and parse again.
                DatRecordTypes.Parse(type, DatRecord.ToBytes(record), id);
                parsed++;
            }
            catch (DatFormatException)
            {
                rejected++;
            }
            catch (Exception ex)
            {
                Assert.Fail($"seed {Seed} iteration {i}: {type} 0x{id:X8} threw {ex.GetType().Name}: {ex.Message}\npayload {Convert.ToHexString(damaged)}");
            }
        });
        Assert.True(rejected > 0 && parsed + rejected > 100, $"parsed {parsed}, rejected {rejected}");
    }

    [Fact]
    public void DamagedTexturesOnlyThrowTypedExceptions()
    {
        var palette = SampleRecords.Palette(0x04000001);
        var textures = SampleRecords.PortalSamples(new Random(3)).OfType<RenderSurface>().Select(t => DatRecord.ToBytes(t)).ToArray();
        RunFor(20_000, (rng, i) =>
        {
            var damaged = Mutate(textures[i % textures.Length], rng);
            try
            {
                var rs = DatRecord.Parse<RenderSurface>(damaged, 0x06000001);
                TextureDecoder.Decode(rs, palette, new TextureDecodeOptions { ClipMap = (i & 1) == 0 });
            }
            catch (Exception ex) when (ex is DatFormatException or TextureDecodeException)
            {
            }
            catch (Exception ex)
            {
                Assert.Fail($"seed {Seed} iteration {i}: {ex.GetType().Name}: {ex.Message}\npayload {Convert.ToHexString(damaged)}");
            }
        });
    }

    [Fact]
    public void DamagedDatFilesOnlyThrowTypedExceptionsAndVerifyNeverThrows()
    {
        using var dir = new TempDir();
        var good = dir.File("good.dat");
        using (var ed = DatEditor.Create(good, DatKind.Cell, 256))
        {
            var rng = new Random(4);
            foreach (var r in SampleRecords.CellSamples(rng)) ed.Put(r);
            for (uint c = 0x0102; c < 0x0102 + 150; c++) ed.Put(SampleRecords.EnvCell(0xA9B40000 | c, rng));
            ed.Commit();
        }
        var original = File.ReadAllBytes(good);
        var path = dir.File("fuzz.dat");
        RunFor(4_000, (rng, i) =>
        {
            var damaged = (byte[])original.Clone();
            // Aim most damage at structure: the header, directory nodes and block pointers.
            for (int k = 0, n = 1 + rng.Next(4); k < n; k++)
            {
                int at = rng.Next(4) switch
                {
                    0 => 0x140 + rng.Next(0x50),
                    1 => rng.Next(damaged.Length / 256) * 256 + 512,
                    _ => rng.Next(damaged.Length),
                };
                if (at + 4 > damaged.Length) continue;
                BinaryPrimitives.WriteUInt32LittleEndian(damaged.AsSpan(at), rng.Next(3) == 0 ? Interesting[rng.Next(Interesting.Length)] : (uint)rng.Next(damaged.Length + 512));
            }
            if (rng.Next(8) == 0) damaged = damaged.AsSpan(0, rng.Next(damaged.Length)).ToArray();
            File.WriteAllBytes(path, damaged);
            try
            {
                using var dat = DatFile.Open(path);
                DatVerifier.Verify(dat); // collects problems; must not throw
                foreach (var e in dat.Entries())
                {
                    try
                    {
                        DatRecordTypes.Read(dat, e.Id);
                    }
                    catch (DatEntryNotFoundException)
                    {
                        // A damaged tree can list an id that a lookup then cannot reach.
                    }
                }
            }
            catch (DatFormatException)
            {
            }
            catch (Exception ex)
            {
                File.WriteAllBytes(dir.File($"crash-{i}.dat"), damaged);
                Assert.Fail($"seed {Seed} iteration {i}: {ex.GetType().Name}: {ex.Message}\n{ex.StackTrace}");
            }
        });
    }
}
