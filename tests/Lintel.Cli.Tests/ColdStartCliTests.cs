using System.Diagnostics;
using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 26, item 7: `lintel bench walk --cold`, run as the fresh process it is meant for, reports its milestones in
/// the order they happen, counted from the process's start, and a ratio that is the first 100,000 transitions' own
/// time over the steady state's. No bound on the times: the machine may be loaded (the figures are in docs/benchmarks.md).
/// </summary>
public class ColdStartCliTests(BuiltWorld w) : IClassFixture<BuiltWorld>
{
    [Fact]
    public async Task ColdRunReportsItsMilestonesInOrderFromProcessStart()
    {
        var before = DateTime.UtcNow;
        using var process = Process.Start(LintelProcess.StartInfo("bench", "walk", "--cold", "--json", "--world", w.Directory))!;
        var readOut = process.StandardOutput.ReadToEndAsync();
        var readErr = process.StandardError.ReadToEndAsync();
        using var timeout = new CancellationTokenSource(TimeSpan.FromMinutes(5));
        await process.WaitForExitAsync(timeout.Token);
        var wall = DateTime.UtcNow - before;
        string stdout = await readOut, stderr = await readErr;
        Assert.True(process.ExitCode == 0, stderr);
        var r = JsonDocument.Parse(stdout).RootElement;
        double command = r.GetProperty("commandMs").GetDouble(), walkStart = r.GetProperty("firstTransitionMs").GetDouble();
        double first = r.GetProperty("first1000Ms").GetDouble(), many = r.GetProperty("first100000Ms").GetDouble();
        double walk = r.GetProperty("first100000WalkMs").GetDouble(), steady = r.GetProperty("steady100000Ms").GetDouble();
        Assert.True(command > 0 && command <= walkStart && walkStart <= first && first <= many, stdout);
        // Counted from the process's start: within what this test saw from outside (plus the OS clock's tick).
        Assert.True(many <= wall.TotalMilliseconds + 20, $"100,000 transitions at {many} ms, but the whole process took {wall.TotalMilliseconds:F0} ms");
        Assert.Equal(many - walkStart, walk, 0.2);
        Assert.True(steady > 0);
        Assert.Equal(walk / steady, r.GetProperty("ratio").GetDouble(), 0.01);
        Assert.Contains("TieredPGO=", r.GetProperty("jit").GetString());
        // The tool's runtimeconfig shortens the wait before the runtime counts calls for optimised recompiles (the
        // project file says why): a build without it, or a variable that overrides it, shows here.
        if (Environment.GetEnvironmentVariable("DOTNET_TC_CallCountingDelayMs") == null)
            Assert.Contains("CallCountingDelayMs=10", r.GetProperty("jit").GetString());
    }

    [Fact]
    public void ColdAndSecondsAreOneLine()
    {
        var (code, _, err) = WorldCliTests.Run("bench", "walk", "--cold", "--seconds", "2", "--world", w.Directory);
        Assert.Equal(LintelCli.Usage, code);
        Assert.Contains("--cold and --seconds cannot be used together", err);
    }
}
