using BenchmarkDotNet.Attributes;
using Lintel.Dat.Container;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Lintel.Samples;

namespace Lintel.Benchmarks;

/// <summary>
/// The typed record path alone (issue 29): every typed record of the sample world's two dats — EnvCells, landblocks,
/// GfxObjs with their BSPs, Environments, Setups, the Region, surfaces and textures — parsed from in-memory payloads
/// (no container work), and written back into a reused writer. The read is what users run; it must not slow down.
/// </summary>
[MemoryDiagnoser]
public class RecordBenchmarks
{
    private (DatRecordType Type, uint Id, byte[] Payload)[] _payloads = [];
    private IDatRecord[] _records = [];
    private readonly DatWriter _writer = new(1 << 20);

    [GlobalSetup]
    public void Setup()
    {
        using var host = new SampleWorldHost();
        var list = new List<(DatRecordType, uint, byte[])>();
        foreach (var name in new[] { "client_cell_1.dat", "client_portal.dat" })
        {
            using var dat = DatFile.Open(Path.Combine(host.Directory, name));
            foreach (var e in dat.Entries())
            {
                var type = DatRecordTypes.Classify(dat.Kind, e.Id);
                if (DatRecordTypes.IsTyped(type)) list.Add((type, e.Id, dat.ReadBytes(e)));
            }
        }
        _payloads = [.. list];
        _records = [.. _payloads.Select(p => DatRecordTypes.Parse(p.Type, p.Payload, p.Id)!)];
        Console.WriteLine($"// {_payloads.Length} typed records, {_payloads.Sum(p => (long)p.Payload.Length):N0} payload bytes: "
            + string.Join(", ", _payloads.GroupBy(p => p.Type).Select(g => $"{g.Count()} {g.Key}")));
    }

    /// <summary>Parse every typed record of both dats.</summary>
    [Benchmark]
    public int ReadAll()
    {
        int n = 0;
        foreach (var (type, id, payload) in _payloads)
            n += DatRecordTypes.Parse(type, payload, id) != null ? 1 : 0;
        return n;
    }

    /// <summary>Write every typed record of both dats (into one reused writer).</summary>
    [Benchmark]
    public int WriteAll()
    {
        int bytes = 0;
        foreach (var r in _records)
        {
            _writer.Clear();
            r.Write(_writer);
            bytes += _writer.Position;
        }
        return bytes;
    }
}
