using System.Text.Json;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Viewer.Tests;

/// <summary>A bounded load test on loopback: 50 sessions walking for 30 s against one server.</summary>
// One collection: the memory bounds read the process's managed heap, which 50 load-test sessions beside them would grow.
[Collection("process memory")]
public class LoadTests : IClassFixture<ViewerFixture>
{
    private const int Sessions = 50;
    private readonly ViewerFixture _f;
    private readonly ITestOutputHelper _out;

    public LoadTests(ViewerFixture f, ITestOutputHelper output)
    {
        _f = f;
        _out = output;
    }

    [LongFact]
    public async Task FiftySessionsForThirtySecondsRunWithoutErrors()
    {
        double seconds = double.TryParse(Environment.GetEnvironmentVariable("LINTEL_LOAD_SECONDS"), out var s) ? s : 30;
        var places = _f.World.Manifest!.Places.Where(p => !p.Name.StartsWith("corridor", StringComparison.Ordinal)).Select(p => p.Name).ToArray();
        var clients = new List<TestClient>();
        try
        {
            for (int i = 0; i < Sessions; i++) clients.Add(await TestClient.ConnectAsync(_f.Url, $"place={places[i % places.Length]}"));
            await Task.Delay(1000); // every session joined and its landblocks loaded: measure from here
            _f.Server.Simulation.ResetStats();
            await Task.Delay(100);
            var before = JsonDocument.Parse(await new HttpClient().GetStringAsync(new Uri(_f.Url, "api/stats"))).RootElement;
            var rng = new Random(7);
            var end = DateTime.UtcNow.AddSeconds(seconds);
            int sent = 0;
            while (DateTime.UtcNow < end) // each session turns and walks, changing its input ten times a second
            {
                foreach (var c in clients)
                    await c.SendAsync($"{{\"type\":\"input\",\"forward\":{rng.Next(-1, 2)},\"strafe\":{rng.Next(-1, 2)},\"yaw\":{rng.Next(0, 360)},\"pitch\":{rng.Next(-30, 30)},\"walk\":{(rng.Next(2) == 0 ? "true" : "false")},\"jump\":{(rng.Next(20) == 0 ? "true" : "false")}}}");
                sent += clients.Count;
                await Task.Delay(100);
            }
            var stats = JsonDocument.Parse(await new HttpClient().GetStringAsync(new Uri(_f.Url, "api/stats"))).RootElement;
            double tickP99 = stats.GetProperty("tick").GetProperty("p99Microseconds").GetDouble();
            double frameP99 = stats.GetProperty("frame").GetProperty("p99Microseconds").GetDouble();
            long ticks = stats.GetProperty("ticks").GetInt64() - before.GetProperty("ticks").GetInt64();
            int frames = clients.Sum(c => c.FrameCount);
            _out.WriteLine($"load: {Sessions} sessions, {seconds} s, {sent} inputs, {ticks} ticks, {frames} frames received; tick p99 {tickP99} µs, frame (step+PView+encode) p99 {frameP99} µs, max tick {stats.GetProperty("tick").GetProperty("maxMicroseconds").GetDouble()} µs");
            Console.WriteLine($"lintel load test: tick p99 {tickP99} µs, frame p99 {frameP99} µs over {ticks} ticks and {frames} frames");

            Assert.Equal(Sessions, stats.GetProperty("sessions").GetInt32());
            Assert.Equal(0, stats.GetProperty("clientErrors").GetInt64());
            Assert.Equal(0, stats.GetProperty("sessionFaults").GetInt64());
            Assert.All(clients, c => Assert.Null(c.Failure));
            Assert.All(clients, c => Assert.Equal(0, c.Errors));
            // The loop keeps ticking and every session keeps receiving frames. How near 30 Hz it stays depends on what else
            // this 2-core machine runs (the 50 clients are in this process, and the suite runs other test projects beside it),
            // so the rate is reported above rather than held to a number.
            Assert.True(ticks >= seconds * 5, $"the loop ran {ticks} ticks in {seconds} s");
            Assert.All(clients, c => Assert.True(c.FrameCount >= seconds * 3, $"a session received {c.FrameCount} frames"));
        }
        finally
        {
            foreach (var c in clients) await c.DisposeAsync();
        }
    }
}
