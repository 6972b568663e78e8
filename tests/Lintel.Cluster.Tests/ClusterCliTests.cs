using System.Diagnostics;
using System.Text.Json;
using Lintel.Cli.Tests;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cluster.Tests;

/// <summary>
/// `lintel cluster run` with real silo processes on loopback: the checksum is `lintel bench crowd`'s for the same
/// arguments, and stays so when a silo process is killed, hangs (SIGSTOP), or sits behind a slow link.
/// </summary>
public class ClusterCliTests(ITestOutputHelper output)
{
    private const string Crowd = "--bodies 400 --landblocks 4 --ticks 40 --seed 3";

    private static readonly Lazy<string> Expected = new(() =>
        Checksum(Lintel($"bench crowd {Crowd} --warmup 0 --jit-settle 0 --workers 1 --json")));

    [LongFact]
    public void ThreeSilosGiveTheSingleProcessChecksum()
    {
        var json = Lintel($"cluster run --silos 3 --region-side 1 {Crowd} --json");
        Assert.Equal(Expected.Value, Checksum(json));
        using var doc = JsonDocument.Parse(json);
        Assert.True(doc.RootElement.GetProperty("silos").GetInt32() >= 2, $"the 4 regions ran on fewer than 2 of the 3 silos: {json}");
        foreach (var key in new[] { "handOffs", "tickP50Ms", "tickP99Ms", "bytesPerTick" }) Assert.True(doc.RootElement.TryGetProperty(key, out _), $"no {key} in {json}");
        Assert.True(doc.RootElement.GetProperty("bytesPerTick").GetDouble() > 0);
    }

    [LongRedisFact]
    public void ASiloProcessKilledOrHungOrSlowChangesNoResult()
    {
        using var redis = Redis.Start();
        // CI runs the hang (the kill is proved in-process by FaultTests); LINTEL_CLUSTER_FULL=1 runs all three.
        var faults = Environment.GetEnvironmentVariable("LINTEL_CLUSTER_FULL") == "1"
            ? new[] { "--kill-silo-at-tick 17", "--hang-silo-at-tick 23", "--delay-ms 15" }
            : ["--hang-silo-at-tick 23"];
        foreach (var fault in faults)
        {
            var json = Lintel($"cluster run --silos 3 --region-side 1 {Crowd} --checkpoint-every 10 --part-timeout 5 --redis {redis.Endpoint} --cluster-id t{Guid.NewGuid():N} {fault} --json");
            output.WriteLine($"{fault}: {json.ReplaceLineEndings(" ")}");
            Assert.Equal(Expected.Value, Checksum(json));
            using var doc = JsonDocument.Parse(json);
            int rollbacks = doc.RootElement.GetProperty("rollbacks").GetInt32();
            if (fault.StartsWith("--delay", StringComparison.Ordinal)) Assert.Equal(0, rollbacks);
            else Assert.True(rollbacks >= 1, $"{fault}: no rollback");
        }
    }

    private static string Checksum(string json)
    {
        using var doc = JsonDocument.Parse(json);
        return doc.RootElement.GetProperty("checksum").GetString()!;
    }

    private static string Lintel(string args)
    {
        var psi = LintelProcess.StartInfo(args.Split(' ', StringSplitOptions.RemoveEmptyEntries));
        using var process = Process.Start(psi)!;
        var stderr = process.StandardError.ReadToEndAsync();
        var stdout = process.StandardOutput.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(5)))
        {
            process.Kill(entireProcessTree: true);
            throw new TimeoutException($"lintel {args} did not finish in 5 minutes: {stderr.Result}");
        }
        Assert.True(process.ExitCode == 0, $"lintel {args} exited {process.ExitCode}: {stderr.Result}");
        return stdout.Result;
    }
}
