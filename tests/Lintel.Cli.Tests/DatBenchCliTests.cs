using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>Issue 27 item 3: `lintel bench dat` reads every typed record of both dats, and neither reader copies a payload.</summary>
public class DatBenchCliTests(SynthWorld w) : IClassFixture<SynthWorld>
{
    [Fact]
    public void ReadsEveryTypedRecordOfBothDatsAndTheGenericReaderAllocatesNoMoreThanTheTypedOne()
    {
        var (code, output, err) = WorldCliTests.Run("bench", "dat", "--world", w.Directory, "--passes", "2", "--json");
        Assert.True(code == 0, err);
        var dats = JsonDocument.Parse(output).RootElement.GetProperty("dats").EnumerateArray().ToList();
        Assert.Equal(["client_cell_1.dat", "client_portal.dat"], dats.Select(d => d.GetProperty("file").GetString()));
        foreach (var d in dats)
        {
            // The oracle: `dat verify` counts the records it parses as typed, on its own walk of the directory.
            var (vc, vo, ve) = WorldCliTests.Run("dat", "verify", Path.Combine(w.Directory, d.GetProperty("file").GetString()!), "--json");
            Assert.True(vc == 0, ve);
            var verify = JsonDocument.Parse(vo).RootElement;
            Assert.Equal(verify.GetProperty("typedRecords").GetInt32(), d.GetProperty("records").GetInt32());
            Assert.Equal(verify.GetProperty("entries").GetInt32(), d.GetProperty("entries").GetInt32());
            Assert.True(d.GetProperty("payloadBytes").GetInt64() > 0);

            var modes = d.GetProperty("modes").EnumerateArray().ToDictionary(m => m.GetProperty("mode").GetString()!);
            Assert.Equal(["typed", "generic"], modes.Keys);
            var typed = modes["typed"];
            var generic = modes["generic"];
            // Both read the same records (the checksum sums their ids)...
            Assert.Equal(typed.GetProperty("checksum").GetInt64(), generic.GetProperty("checksum").GetInt64());
            foreach (var m in modes.Values)
            {
                Assert.True(m.GetProperty("recordsPerSecond").GetDouble() > 0);
                Assert.True(m.GetProperty("medianSeconds").GetDouble() > 0);
                double perRecord = m.GetProperty("bytesPerRecord").GetDouble();
                Assert.True(perRecord > 0 && double.IsFinite(perRecord), $"{perRecord} bytes per record");
            }
            // ...and the generic reader (`dat verify`, `dat show`) allocates what the typed one does: the records. Before, it
            // copied every payload into a new array first (at least the payload's bytes more per record).
            double payloadPerRecord = d.GetProperty("payloadBytes").GetInt64() / (double)d.GetProperty("records").GetInt32();
            Assert.True(generic.GetProperty("bytesPerRecord").GetDouble() < typed.GetProperty("bytesPerRecord").GetDouble() + payloadPerRecord / 2,
                $"{d.GetProperty("file")}: generic {generic.GetProperty("bytesPerRecord")} B against typed {typed.GetProperty("bytesPerRecord")} B per record ({payloadPerRecord:F0} B of payload each)");
        }
    }

    [Fact]
    public void AWorldWithoutTheDatsIsOneLineAndExitOne()
    {
        var empty = Path.Combine(Path.GetTempPath(), "lintel-bench-dat-empty-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(empty);
        try
        {
            var (code, output, err) = WorldCliTests.Run("bench", "dat", "--world", empty);
            Assert.Equal(1, code);
            Assert.Equal("", output);
            var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
            Assert.StartsWith("lintel:", line);
            Assert.Contains("client_cell_1.dat", line);
        }
        finally
        {
            Directory.Delete(empty, true);
        }
    }
}
