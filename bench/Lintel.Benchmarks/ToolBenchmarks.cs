using System.Buffers.Binary;
using BenchmarkDotNet.Attributes;
using Lintel.Authoring.Sample;
using Lintel.Dat.Container;
using Lintel.Render;
using Lintel.Samples;
using Lintel.Visibility;

namespace Lintel.Benchmarks;

/// <summary>
/// What unit tests used to time with a stopwatch (issue 14 moved them here): building the sample world, verifying a
/// corrupted dat, and rendering full-size 960×540 frames from outside and from inside.
/// </summary>
[MemoryDiagnoser]
public class ToolBenchmarks
{
    private SampleWorldHost _host = null!;
    private string _corrupt = null!;
    private FrameRenderer _renderer = null!;
    private FramePlan _street = null!, _inside = null!;

    [GlobalSetup]
    public void Setup()
    {
        _host = new SampleWorldHost();
        // The sample portal dat with one RenderSurface claiming a 0x7FFFFFFF-byte payload: verify must still be quick.
        _corrupt = Path.Combine(_host.Directory, "corrupt.dat");
        var bytes = File.ReadAllBytes(Path.Combine(_host.Directory, "client_portal.dat"));
        using (var dat = DatFile.Open(Path.Combine(_host.Directory, "client_portal.dat")))
            BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan((int)dat.GetEntry(0x06000001).Offset + 4 + 20), 0x7FFFFFFF);
        File.WriteAllBytes(_corrupt, bytes);
        _renderer = new FrameRenderer(_host.Graph, new DatAssetSource(_host.Source.Records));
        var pview = new PView(_host.Graph);
        _street = Plan(pview, "cottage-door-from-street");
        _inside = Plan(pview, "cottage-door-from-inside");
    }

    private FramePlan Plan(PView pview, string view)
    {
        var v = _host.Manifest.FindView(view)!;
        return pview.BuildFrame(new Camera(v.CellId.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, v.Fov, 960f / 540), v.CellId);
    }

    [GlobalCleanup]
    public void Cleanup() => _host.Dispose();

    /// <summary>The whole sample world written as dats (was: "built in under 10 s").</summary>
    [Benchmark]
    public int BuildSampleWorld()
    {
        var dir = Path.Combine(Path.GetTempPath(), $"lintel-bench-world-{Guid.NewGuid():N}");
        try
        {
            return SampleWorld.Build(dir).Places.Count;
        }
        finally
        {
            Directory.Delete(dir, true);
        }
    }

    /// <summary>`dat verify` of the corrupted portal dat (was: "under 10 s" in a CLI test).</summary>
    [Benchmark]
    public int VerifyCorruptedDat()
    {
        using var dat = DatFile.Open(_corrupt);
        return DatVerifier.Verify(dat).Problems.Count;
    }

    /// <summary>A 960×540 frame from the street (was: "under a second" in a render test).</summary>
    [Benchmark]
    public int RenderStreetFrame() => _renderer.Render(_street, 960, 540).Problems.Count;

    /// <summary>A 960×540 frame from inside, the landscape through the door.</summary>
    [Benchmark]
    public int RenderInsideFrame() => _renderer.Render(_inside, 960, 540).Problems.Count;
}
