using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>`lintel bench crowd`: its JSON, one worker against two, and its argument errors.</summary>
public class CrowdCliTests(BuiltWorld w) : IClassFixture<BuiltWorld>
{
    private JsonElement Crowd(int workers, params string[] more)
    {
        var (code, output, err) = WorldCliTests.Run(["bench", "crowd", "--bodies", "300", "--landblocks", "4", "--ticks", "20", "--workers", workers.ToString(), "--world", w.Directory, "--json", .. more]);
        Assert.True(code == 0, err + output);
        return JsonDocument.Parse(output).RootElement.Clone();
    }

    [LongFact]
    public void ACrowdReportsItsTicksAndTwoWorkersGiveWhatOneGives()
    {
        var one = Crowd(1);
        var two = Crowd(2);
        Assert.Equal(300, two.GetProperty("bodies").GetInt32());
        Assert.Equal(4, two.GetProperty("landblocks").GetInt32());
        Assert.Equal(2, two.GetProperty("workers").GetInt32());
        Assert.Equal(20, two.GetProperty("ticks").GetInt32());
        Assert.True(two.GetProperty("tickMedianMs").GetDouble() > 0);
        Assert.True(two.GetProperty("tickP99Ms").GetDouble() >= two.GetProperty("tickMedianMs").GetDouble());
        // The crowd's own threads (BodyCrowd.AllocatedBytesOnWorkers), not the process, where other tests allocate
        // meanwhile: a tick allocates nothing; the slack is for what a GC pause (those tests' garbage) or a method
        // compiled on a crowd thread can add to a thread's count in 20 ticks.
        Assert.InRange(two.GetProperty("bytesPerTick").GetDouble(), 0, 2_048);
        Assert.True(two.GetProperty("cellChanges").GetInt32() > 0);
        Assert.Equal(one.GetProperty("checksum").GetString(), two.GetProperty("checksum").GetString());
        Assert.Equal("AA04D8A75054F26B", one.GetProperty("checksum").GetString()); // what main gave (61bc54b) before the parallel re-registration
        Assert.Equal(one.GetProperty("cellChanges").GetInt32(), two.GetProperty("cellChanges").GetInt32());
    }

    [LongFact]
    public void TheJitWarmUpStepsAScratchCrowdAndLeavesTheMeasuredRunAsItWas()
    {
        var settled = Crowd(2, "--jit-settle", "5");
        var direct = Crowd(2, "--jit-settle", "0");
        // At least the quiet ticks asked for, at most the settle's bound of 5,000: the quiet spell must also last 0.5 s,
        // which 300 bodies' ticks (a tenth of a millisecond each, optimised) may not reach before the bound.
        Assert.InRange(settled.GetProperty("jitWarmupTicks").GetInt32(), 5, 5_000);
        Assert.Equal(0, direct.GetProperty("jitWarmupTicks").GetInt32());
        Assert.Equal(30, direct.GetProperty("warmupTicks").GetInt32());
        Assert.Equal("AA04D8A75054F26B", settled.GetProperty("checksum").GetString());
        Assert.Equal("AA04D8A75054F26B", direct.GetProperty("checksum").GetString());

        // The warm-up ticks are the run's own: they move the bodies, so they change the checksum.
        var longer = Crowd(1, "--jit-settle", "0", "--warmup", "31");
        Assert.Equal(31, longer.GetProperty("warmupTicks").GetInt32());
        Assert.NotEqual("AA04D8A75054F26B", longer.GetProperty("checksum").GetString());
    }

    [Theory]
    [InlineData("--warmup", "-1")]
    [InlineData("--jit-settle", "1001")]
    [InlineData("--bodies", "0")]
    [InlineData("--landblocks", "5000")]
    [InlineData("--workers", "-1")]
    [InlineData("--ticks", "0")]
    [InlineData("--landblock", "0x0101")]
    public void BadArgumentsExitWithTwoAndOneLine(params string[] args)
    {
        var (code, _, err) = WorldCliTests.Run(["bench", "crowd", .. args, "--world", w.Directory]);
        Assert.Equal(2, code);
        Assert.StartsWith("lintel: ", err);
        Assert.Single(err.Trim().Split('\n'));
    }
}
