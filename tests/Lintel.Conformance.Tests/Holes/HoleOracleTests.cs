using Xunit;
using Xunit.Abstractions;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>
/// Issue 22 item 3: on every world the project builds, seeded random eye poses in every cell, rendered, and not one pixel
/// left at the clear colour where the oracle's ray meets geometry or the landscape. LINTEL_HOLE_POSES=N runs N poses
/// per cell (default 200) and LINTEL_HOLE_FULL=1 the full-size corridor and grid; a failure prints the seed and writes
/// the failing poses (as `lintel render` command lines) and their frames to the test's output folder.
/// </summary>
public class HoleOracleTests
{
    private const int W = 96, H = 54;

    private readonly ITestOutputHelper _out;

    public HoleOracleTests(ITestOutputHelper output) => _out = output;

    private static int PosesPerCell => int.TryParse(Environment.GetEnvironmentVariable("LINTEL_HOLE_POSES"), out int n) && n > 0 ? n : 200;

    /// <summary>The worlds the oracle runs on: <see cref="OracleWorlds.All"/> (another world is one line there).</summary>
    public static TheoryData<string> Worlds => OracleWorlds.Names;

    [Theory]
    [MemberData(nameof(Worlds))]
    public void NoPoseLeavesAPixelAtTheClearColourWhereARayMeetsSomething(string world)
    {
        int seed = 22_000 + world.Length; // fixed per world, printed
        using var opened = OpenWorld(world, out var keep);
        var save = Path.Combine(AppContext.BaseDirectory, "holes", world);
        if (Directory.Exists(save)) Directory.Delete(save, true);
        var report = opened.Oracle.Run(seed, PosesPerCell, W, H, keep, save);
        _out.WriteLine(report.ToString());
        foreach (var (pose, holes) in report.Failures.Take(10)) _out.WriteLine($"  {holes.Holes} px, {pose.Kind}: {pose.Command(world)}");
        Assert.True(report.ThinCells.Count * 4 <= report.Cells, $"too many cells without room for the eye: {report}");
        Assert.True(report.Poses >= (report.Cells - report.ThinCells.Count) * PosesPerCell, $"too few poses: {report}");
        Assert.True(report.Pixels.Holes == 0, $"{report} — poses saved in {save}");
        Assert.True(report.Pixels.Unjudged == 0, $"the oracle could not judge some pixels: {report}");
        // report.Pixels.StaleStabList is printed, not failed: it counts only cells the computed stab list has and the
        // stored one lacks — the world's data, which `lintel pvs --check` reports (issue 22 item 6), not PView.
    }

    [Theory]
    [MemberData(nameof(Worlds))]
    public void WalkingThroughEveryDoorwayInFirstPersonNoFrameHasAHole(string world)
    {
        using var opened = OpenWorld(world, out var keep);
        var shape = Lintel.Physics.BodyShape.FromSetup(opened.Oracle.Source.Portal.ReadRecord<Lintel.Dat.Records.Setup>(0x02000001));
        var report = FirstPersonWalks.Run(opened.Oracle, shape, 64, 36, keep, compareBodyRoot: world == "holtburg");
        _out.WriteLine(report.ToString());
        foreach (var f in report.Failures) _out.WriteLine("  " + f);
        Assert.True(report.Walks >= 6 && report.Crossings * 2 >= report.Walks, $"the walks prove little: {report}");
        Assert.True(report.FramesWithHoles == 0, report + Environment.NewLine + string.Join(Environment.NewLine, report.Failures));
    }

    /// <summary>Opens a world of <see cref="OracleWorlds"/> by name, with the cells to judge.</summary>
    internal static OpenedWorld OpenWorld(string world, out Func<Lintel.World.Cells.EnvCell, bool>? keep)
    {
        var opened = OracleWorlds.Open(world);
        keep = opened.Keep;
        return opened;
    }
}
