using BenchmarkDotNet.Attributes;
using Lintel.Cluster;
using Lintel.Physics;
using Lintel.Samples;
using Lintel.Scenarios;

namespace Lintel.Benchmarks;

/// <summary>
/// Issue 28 item 7: the CPU cost of one hand-off between two regions, the messaging apart — what a region does to a
/// body that leaves it (<see cref="PhysicsBody.Capture"/>, removal from its crowd and shadows, the hand-off message's
/// encoding) and what the receiving region does (decoding, insertion into its crowd with the whole state restored and
/// the shadows registered again). Two crowds of the same cloned world stand in for two regions; each operation hands
/// one body over and back, so the figure is two hand-offs. Orleans' own call (a grain message on loopback or a LAN) is
/// not in it: that is in the cluster's per-tick figures (docs/benchmarks.md).
/// </summary>
[MemoryDiagnoser]
public class HandOffBenchmarks
{
    private SampleWorldHost _host = null!;
    private CrowdRun _from = null!, _to = null!;
    private BodyShape _shape = null!;

    /// <summary>Bodies in each region: the insertion is into an ordered list and its cells' shadow lists.</summary>
    [Params(100, 5000)]
    public int Bodies { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        _host = new SampleWorldHost();
        _shape = BenchWorld.Shape(_host);
        var source = _host.Graph.GetLandblock(0xA9B4)!;
        _from = new CrowdRun(source, _shape, Bodies, 4, workers: 1, seed: 1);
        _to = new CrowdRun(source, _shape, Bodies, 4, workers: 1, seed: 1);
        for (int i = 0; i < 30; i++)
        {
            _from.Step();
            _to.Step();
        }
    }

    [GlobalCleanup]
    public void Cleanup()
    {
        _from.Dispose();
        _to.Dispose();
        _host.Dispose();
    }

    [Benchmark(Description = "hand a body over and back (two hand-offs)")]
    public void OverAndBack()
    {
        int at = Bodies / 2;
        Move(_from.Crowd, at, _to.Crowd, at);
        Move(_to.Crowd, at, _from.Crowd, at);
    }

    private void Move(BodyCrowd from, int index, BodyCrowd to, int insertAt)
    {
        var snapshot = from.Bodies[index].Capture();
        from.RemoveAt(index);
        var payload = BodyCodec.EncodeOwned([new OwnedBody(index, 0, [], snapshot)]);
        var arrived = BodyCodec.DecodeOwned(payload)[0];
        to.Insert(insertAt, _shape, arrived.Snapshot);
    }
}
