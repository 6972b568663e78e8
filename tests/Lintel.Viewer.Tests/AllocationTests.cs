using Lintel.Samples;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>The server's per-frame path (step + PView + encode) allocates nothing once warm.</summary>
public class AllocationTests
{
    [Theory]
    [InlineData("cottage.main", 90f)]
    [InlineData("street.cottage-door", 0f)]
    [InlineData("dungeon.crossing", 90f)]
    public async Task AFrameAllocatesNothingOnceWarm(string place, float heading)
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        using var sim = new Simulation(world);
        var other = await sim.Join(place); // another body beside it, so frames carry a body
        var s = await sim.Join(place);
        uint tick = 0;
        int Frame()
        {
            tick++;
            float yaw = (tick / 10 & 1) == 0 ? heading : heading + 180; // to and fro inside the cell
            s.Input = new InputState(place.StartsWith("street", StringComparison.Ordinal) ? 0 : 1, 0, yaw, 0, Walk: true, Jump: false);
            s.Advance(Simulation.TickSeconds);
            other.Advance(Simulation.TickSeconds);
            return s.BuildFrame(tick, sim, out _).Length;
        }
        for (int i = 0; i < 400; i++) Frame();
        var cell = s.Body.CellId;
        long before = GC.GetAllocatedBytesForCurrentThread();
        int bytes = 0;
        for (int i = 0; i < 300; i++) bytes += Frame();
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.Equal(cell, s.Body.CellId); // the walk stayed in its cell (a crossing formats a message)
        Assert.True(bytes > 0);
        Assert.Equal(0, allocated);
    }
}
