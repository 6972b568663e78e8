using Lintel.Authoring.Sample;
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
        await AssertWarmFramesAllocateNothing(host, place, heading, walk: !place.StartsWith("street", StringComparison.Ordinal), turnTicks: 10, sweepPitch: false, minCellSteps: 0);
    }

    /// <summary>
    /// The 32×32 grid, walked as the viewer benchmark's GridFrame walks it: to and fro in the middle room along the
    /// diagonal (turning every 15 ticks), the pitch sweeping ±10°. Its frames hold 8–29 cell steps (fewest facing
    /// back) and still allocate nothing once warm; a frame from the landblock's terrain outside the grid would hold none.
    /// </summary>
    [Fact]
    public async Task AGridFrameAllocatesNothingOnceWarm()
    {
        using var host = new SampleWorldHost(new SampleWorldOptions { GridSize = 32 });
        var middle = host.Manifest.FindPlace("grid.middle")!;
        var s = await AssertWarmFramesAllocateNothing(host, "grid.middle", 45, walk: true, turnTicks: 15, sweepPitch: true, minCellSteps: 5);
        Assert.Equal(middle.CellId, s.Body.CellId); // in the grid's middle room, not on the landblock's terrain
    }

    /// <summary>
    /// Walks a session to and fro inside its place's cell (turning round every <paramref name="turnTicks"/> ticks,
    /// another body beside it) for 400 warm-up frames, then asserts that 300 more allocate nothing, stay in the cell
    /// and each see at least <paramref name="minCellSteps"/> cell steps.
    /// </summary>
    private static async Task<ViewerSession> AssertWarmFramesAllocateNothing(SampleWorldHost host, string place, float heading, bool walk, uint turnTicks, bool sweepPitch, int minCellSteps)
    {
        using var world = ViewerWorld.Open(host.Directory);
        using var sim = new Simulation(world);
        var other = await sim.Join(place); // another body beside it, so frames carry a body
        var s = await sim.Join(place);
        uint tick = 0;
        int fewestCellSteps = int.MaxValue;
        int Frame()
        {
            tick++;
            float yaw = (tick / turnTicks & 1) == 0 ? heading : heading + 180; // to and fro inside the cell
            s.Input = new InputState(walk ? 1 : 0, 0, yaw, sweepPitch ? (tick % 20) - 10 : 0, Walk: true, Jump: false);
            s.Advance(Simulation.TickSeconds);
            other.Advance(Simulation.TickSeconds);
            int length = s.BuildFrame(tick, sim, out _).Length;
            fewestCellSteps = Math.Min(fewestCellSteps, s.LastPlan.CellStepCount);
            return length;
        }
        for (int i = 0; i < 400; i++) Frame();
        var cell = s.Body.CellId;
        fewestCellSteps = int.MaxValue;
        int bytes = 0;
        // 300 frames a round (a whole number of turns and pitch sweeps, so every round walks the same), each measured.
        ThreadAllocations.AssertNoneInEachStep(300, _ => bytes += Frame());
        Assert.Equal(cell, s.Body.CellId); // the walk stayed in its cell (a crossing formats a message)
        Assert.True(bytes > 0);
        Assert.True(fewestCellSteps >= minCellSteps, $"a frame saw only {fewestCellSteps} cell step(s)");
        return s;
    }
}
