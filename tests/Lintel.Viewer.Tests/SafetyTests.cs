using System.Net;
using System.Net.Sockets;
using System.Net.WebSockets;
using System.Security.Cryptography;
using System.Text;
using Lintel.Samples;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Viewer.Tests;

/// <summary>What a hostile page or client tries against the server: other origins and hosts, bad text, slow reading, random ids, shutdown.</summary>
// One collection: the memory bounds read the process's managed heap, which 50 load-test sessions beside them would grow.
[Collection("process memory")]
public class SafetyTests : IClassFixture<ViewerFixture>
{
    private static readonly HttpClient Http = new(new HttpClientHandler { UseCookies = false }); // each test says which cookie it sends
    private readonly ViewerFixture _f;
    private readonly ITestOutputHelper _out;

    public SafetyTests(ViewerFixture f, ITestOutputHelper output)
    {
        _f = f;
        _out = output;
    }

    private static async Task<HttpResponseMessage> Get(Uri url, params (string Name, string Value)[] headers)
    {
        using var request = new HttpRequestMessage(HttpMethod.Get, url);
        foreach (var (n, v) in headers)
        {
            if (n == "Host") request.Headers.Host = v;
            else request.Headers.TryAddWithoutValidation(n, v);
        }
        return await Http.SendAsync(request);
    }

    [Fact]
    public async Task ARequestForAnotherHostOrFromAnotherOriginIsRefusedAndLoggedOnce()
    {
        var log = new List<string>();
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0, Log = line => { lock (log) log.Add(line); } });
        await server.StartAsync();
        var url = server.LocalUrl!;
        string own = $"127.0.0.1:{url.Port}";
        // DNS rebinding: another name pointed at this address. Every path, the page too, is refused.
        for (int i = 0; i < 3; i++) Assert.Equal(HttpStatusCode.Forbidden, (await Get(new Uri(url, "api/world"), ("Host", $"evil.example:{url.Port}"))).StatusCode);
        Assert.Equal(HttpStatusCode.Forbidden, (await Get(url, ("Host", $"evil.example:{url.Port}"))).StatusCode);
        // Another origin's page: the API refuses it, the page's own origin is served.
        Assert.Equal(HttpStatusCode.Forbidden, (await Get(new Uri(url, "api/world"), ("Origin", "http://evil.example"))).StatusCode);
        Assert.Equal(HttpStatusCode.Forbidden, (await Get(new Uri(url, "api/world"), ("Origin", $"http://127.0.0.1:{url.Port + 1}"))).StatusCode);
        Assert.Equal(HttpStatusCode.Forbidden, (await Get(new Uri(url, "api/world"), ("Sec-Fetch-Site", "cross-site"))).StatusCode);
        Assert.Equal(HttpStatusCode.OK, (await Get(new Uri(url, "api/world"), ("Origin", $"http://{own}"), ("Sec-Fetch-Site", "same-origin"))).StatusCode);
        Assert.Equal(HttpStatusCode.OK, (await Get(new Uri(url, "api/world"), ("Host", $"localhost:{url.Port}"))).StatusCode);
        // The WebSocket: a foreign origin never gets a session.
        using var ws = new ClientWebSocket();
        ws.Options.SetRequestHeader("Origin", "http://evil.example");
        await Assert.ThrowsAsync<WebSocketException>(() => ws.ConnectAsync(new UriBuilder(url) { Scheme = "ws", Path = "/ws" }.Uri, CancellationToken.None));
        Assert.Equal(0, server.Sessions);
        using var mine = new ClientWebSocket();
        mine.Options.SetRequestHeader("Origin", $"http://{own}");
        await mine.ConnectAsync(new UriBuilder(url) { Scheme = "ws", Path = "/ws" }.Uri, CancellationToken.None);
        Assert.Equal(8, server.Refused);
        lock (log)
        {
            Assert.Single(log, l => l.Contains("evil.example:", StringComparison.Ordinal) && l.Contains("host", StringComparison.Ordinal)); // four refusals, one line
            Assert.Single(log, l => l.Contains("a WebSocket from origin 'http://evil.example'", StringComparison.Ordinal));
        }
    }

    [Fact]
    public async Task OpenToTheNetworkTheTokenBecomesAnHttpOnlyStrictCookie()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0, OpenToNetwork = true });
        await server.StartAsync();
        var url = server.LocalUrl!;
        var first = await Get(new Uri(url, "?token=" + server.Token));
        Assert.Equal(HttpStatusCode.OK, first.StatusCode);
        string cookie = Assert.Single(first.Headers.GetValues("Set-Cookie"));
        Assert.StartsWith($"lintel-token-{url.Port}={server.Token}", cookie, StringComparison.Ordinal);
        Assert.Contains("httponly", cookie, StringComparison.OrdinalIgnoreCase);
        Assert.Contains("samesite=strict", cookie, StringComparison.OrdinalIgnoreCase);
        // The page's stylesheet and scripts, fetched with the cookie alone (as the browser does), are served …
        string pair = cookie.Split(';')[0];
        foreach (var asset in new[] { "viewer.css", "main.js", "api/world" })
            Assert.Equal(HttpStatusCode.OK, (await Get(new Uri(url, asset), ("Cookie", pair))).StatusCode);
        // … and without it, or with a wrong one, nothing is.
        foreach (var asset in new[] { "viewer.css", "main.js", "api/world", "" })
        {
            Assert.Equal(HttpStatusCode.Unauthorized, (await Get(new Uri(url, asset))).StatusCode);
            Assert.Equal(HttpStatusCode.Unauthorized, (await Get(new Uri(url, asset), ("Cookie", $"lintel-token-{url.Port}=wrong"))).StatusCode);
        }
    }

    [Fact]
    public async Task EveryKindOfBadTextGetsAnErrorReplyAndTheSessionGoesOn()
    {
        await using var c = await TestClient.ConnectAsync(_f.Url, "place=cottage.main");
        await c.WaitAsync(() => c.FrameCount > 2);
        string[] bad =
        [
            "{\"\\ud800\":1}", // a lone surrogate in a property name: TryGetProperty threw InvalidOperationException, the session died (1006)
            "{\"type\":\"input\",\"\\udfff\\ud800\":true}",
            "{\"type\":\"input\",\"yaw\":" + new string('9', 400) + "}",
            "{\"type\":\"input\",\"yaw\":1e39}",
            "{\"a\":[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]}",
            "{\"type\":\"teleport\",\"position\":[[[[[[0]]]]]]}",
        ];
        foreach (var m in bad) await c.SendAsync(m);
        // Invalid UTF-8 in a text frame: .NET's WebSocket failed the connection (1007); the server now judges the text itself.
        byte[][] notUtf8 = [[0x7B, 0xC3, 0x28, 0x7D], [0xFF, 0xFE], Encoding.UTF8.GetBytes("{\"type\":\"input\"}").Concat(new byte[] { 0xED, 0xA0, 0x80 }).ToArray()];
        foreach (var bytes in notUtf8) await c.Socket.SendAsync(bytes, WebSocketMessageType.Text, true, CancellationToken.None);
        int expected = bad.Length + notUtf8.Length;
        await c.WaitAsync(() => c.TextCount("error") >= expected);
        Assert.Equal(expected, c.TextCount("error"));
        lock (c) Assert.Equal(notUtf8.Length, c.Texts.Count(t => t.Contains("not UTF-8", StringComparison.Ordinal)));
        int before = c.FrameCount;
        await c.SendAsync("{\"type\":\"teleport\",\"place\":\"cottage.cellar\"}");
        await c.WaitAsync(() => c.FrameCount > before + 3 && c.LastFrame.Cell == 0xA9B40103u);
        Assert.Equal(WebSocketState.Open, c.Socket.State);
        Assert.Null(c.Failure);
    }

    /// <summary>
    /// A client that floods bad messages and never reads a byte: its error replies and frames pile up only to the
    /// session's bounds (<see cref="ViewerSession.MaxQueuedTexts"/> texts, <see cref="ViewerSession.MaxFramesBehind"/>
    /// frames), and then it is dropped. Proven by counts, not wall clock: the test ends as soon as the server drops it
    /// (LINTEL_SLOW_READER_SECONDS bounds the wait, 60 s by default).
    /// </summary>
    [LongFact]
    public async Task AClientThatNeverReadsIsDroppedWithItsQueuesBounded()
    {
        double limit = double.TryParse(Environment.GetEnvironmentVariable("LINTEL_SLOW_READER_SECONDS"), out var s) ? s : 60;
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0 });
        await server.StartAsync();
        long memoryBefore = SettledMemory();
        using var raw = await RawWebSocket.ConnectAsync(server.LocalUrl!, "/ws?place=cottage.main", receiveBuffer: 4096);
        var session = await WaitFor(() => server.SocketSessions.FirstOrDefault(), TimeSpan.FromSeconds(10));
        var bad = Encoding.UTF8.GetBytes("{\"type\":\"" + new string('x', 3000) + "\"}");
        var clock = System.Diagnostics.Stopwatch.StartNew();
        long sent = 0;
        while (server.Sessions > 0 && clock.Elapsed.TotalSeconds < limit)
        {
            try
            {
                await raw.SendTextAsync(bad).WaitAsync(TimeSpan.FromSeconds(1));
                sent++;
            }
            catch (Exception e) when (e is IOException or TimeoutException or SocketException or ObjectDisposedException)
            {
                await Task.Delay(50); // the server stopped reading: it has dropped us, or is about to
            }
            if (sent % 50 == 0) await Task.Delay(10);
        }
        _out.WriteLine($"slow reader: {sent} messages sent in {clock.Elapsed.TotalSeconds:F1} s; peak {session.PeakQueuedTexts} texts queued; {session.DroppedFrames} frames not sent; close: {session.CloseReason}; rate-limited {server.RateLimited}");
        Assert.Equal(0, server.Sessions);
        Assert.True(session.SlowReader, $"dropped as a slow reader ({session.CloseReason})");
        Assert.Equal(1, server.SlowDropped);
        Assert.True(session.PeakQueuedTexts <= ViewerSession.MaxQueuedTexts);
        Assert.True(server.RateLimited > 0 || sent <= ViewerServer.MaxMessagesPerSecond * (clock.Elapsed.TotalSeconds + 1), "messages past the rate cap were dropped unread");
        long memoryAfter = SettledMemory();
        _out.WriteLine($"managed memory {memoryBefore >> 20} MB before, {memoryAfter >> 20} MB after");
        Assert.True(memoryAfter - memoryBefore < 16L << 20, $"memory grew by {(memoryAfter - memoryBefore) >> 20} MB");
    }

    /// <summary>
    /// 80,000 random texture and surface ids (LINTEL_RANDOM_IDS; 20,000 by default): each one the dat lacks is a
    /// 404 and is not cached, so the cache and the heap stay where they were; and the cache never holds more than
    /// its byte bound however many real ids are asked for.
    /// </summary>
    [LongFact]
    public async Task RandomIdsAre404sAndTheCacheStaysWithinItsBytes()
    {
        int count = int.TryParse(Environment.GetEnvironmentVariable("LINTEL_RANDOM_IDS"), out var n) ? n : 20_000;
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0, CacheBytes = 1 << 20 });
        await server.StartAsync();
        var url = server.LocalUrl!;
        var real = world.Source.Portal.Entries().Select(e => e.Id).Where(id => id >> 24 is 0x08 or 0x05).ToArray();
        Assert.NotEmpty(real);
        foreach (var id in real) await Http.GetByteArrayAsync(new Uri(url, $"api/texture/0x{id:X8}")).ContinueWith(_ => { });
        Assert.True(server.WorldData.CachedBytes <= 1 << 20, $"cache {server.WorldData.CachedBytes} bytes");
        long entries = server.WorldData.CachedEntries, bytes = server.WorldData.CachedBytes;
        long memoryBefore = SettledMemory();
        var rng = new Random(23);
        int notFound = 0;
        await Parallel.ForEachAsync(Enumerable.Range(0, count), new ParallelOptions { MaxDegreeOfParallelism = 4 }, async (i, _) =>
        {
            uint id = (uint)rng.Next() & 0x00FFFFFF | (i % 2 == 0 ? 0x08000000u : 0x05000000u);
            if (Array.IndexOf(real, id) >= 0) return;
            using var r = await Http.GetAsync(new Uri(url, $"api/{(i % 4 < 2 ? "texture" : "surface")}/0x{(i % 4 == 3 ? id & 0x00FFFFFF | 0x08000000u : id):X8}"));
            if (r.StatusCode == HttpStatusCode.NotFound) Interlocked.Increment(ref notFound);
        });
        long memoryAfter = SettledMemory();
        _out.WriteLine($"{count} random ids: {notFound} 404s; cache {entries} entries / {bytes} bytes before, {server.WorldData.CachedEntries} / {server.WorldData.CachedBytes} after; managed memory {memoryBefore >> 20} → {memoryAfter >> 20} MB");
        Assert.True(notFound > count * 0.7, $"{notFound} of {count} random ids were 404s"); // the odd 0x05 surface id is a 400
        Assert.Equal(entries, server.WorldData.CachedEntries);
        Assert.True(memoryAfter - memoryBefore < 16L << 20, $"memory grew by {(memoryAfter - memoryBefore) >> 20} MB");
    }

    /// <summary>
    /// Shutdown sends every session a close frame with its reason first; a socket whose client does not answer it is
    /// aborted after half a second (one client here never reads a byte), the server waits for the sockets at most 0.8 s
    /// and for Kestrel at most 0.3 s: about a second, whatever the clients do. The bound asserted is five times those
    /// deadlines, so that a busy machine (CI once took 1.7 s with every core loaded) does not fail it; a shutdown that
    /// hangs fails at 10 s rather than hanging the run.
    /// </summary>
    [Fact]
    public async Task ShutdownClosesEverySocketWithAReasonWithinItsDeadlines()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        var server = new ViewerServer(world, new ViewerOptions { Port = 0 });
        await server.StartAsync();
        var clients = new List<TestClient>();
        for (int i = 0; i < 3; i++) clients.Add(await TestClient.ConnectAsync(server.LocalUrl!, "place=cottage.main"));
        foreach (var c in clients) await c.WaitAsync(() => c.FrameCount > 0);
        using var silent = await RawWebSocket.ConnectAsync(server.LocalUrl!, "/ws?place=cottage.main", receiveBuffer: 4096);
        await WaitFor(() => server.Sessions == clients.Count + 1 ? (object)true : null, TimeSpan.FromSeconds(10));
        var clock = System.Diagnostics.Stopwatch.StartNew();
        await server.DisposeAsync().AsTask().WaitAsync(TimeSpan.FromSeconds(10));
        clock.Stop();
        _out.WriteLine($"shutdown with {clients.Count + 1} sessions (one never reading) took {clock.ElapsedMilliseconds} ms");
        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(5.5), $"shutdown took {clock.ElapsedMilliseconds} ms");
        foreach (var c in clients)
        {
            await c.WaitAsync(() => c.Socket.State != WebSocketState.Open, 2000);
            Assert.Equal(WebSocketCloseStatus.EndpointUnavailable, c.Socket.CloseStatus);
            Assert.Equal("the server is shutting down", c.Socket.CloseStatusDescription);
            await c.DisposeAsync();
        }
    }

    [Fact]
    public async Task ARefusedPlaceClosesWithTheReason()
    {
        await using var c = await TestClient.ConnectAsync(_f.Url, "place=nowhere");
        await c.WaitAsync(() => c.Socket.State != WebSocketState.Open);
        Assert.Contains("no place \"nowhere\"", c.Socket.CloseStatusDescription, StringComparison.Ordinal);
        Assert.Equal(1, c.TextCount("error"));
    }

    private static long SettledMemory()
    {
        for (int i = 0; i < 3; i++)
        {
            GC.Collect(2, GCCollectionMode.Forced, blocking: true, compacting: true);
            GC.WaitForPendingFinalizers();
        }
        return GC.GetTotalMemory(true);
    }

    private static async Task<T> WaitFor<T>(Func<T?> get, TimeSpan timeout) where T : class
    {
        var end = DateTime.UtcNow + timeout;
        while (DateTime.UtcNow < end)
        {
            if (get() is { } v) return v;
            await Task.Delay(20);
        }
        throw new TimeoutException("not there in time");
    }
}

/// <summary>
/// A WebSocket client over a plain TCP socket whose receive buffer the test chooses (ClientWebSocket has no such
/// option): the handshake by hand, then masked text frames out; it never reads past the handshake.
/// </summary>
internal sealed class RawWebSocket : IDisposable
{
    private readonly TcpClient _tcp;
    private readonly NetworkStream _stream;

    private RawWebSocket(TcpClient tcp)
    {
        _tcp = tcp;
        _stream = tcp.GetStream();
    }

    public static async Task<RawWebSocket> ConnectAsync(Uri server, string pathAndQuery, int receiveBuffer)
    {
        var tcp = new TcpClient { ReceiveBufferSize = receiveBuffer };
        await tcp.ConnectAsync(server.Host, server.Port);
        var c = new RawWebSocket(tcp);
        string key = Convert.ToBase64String(RandomNumberGenerator.GetBytes(16));
        var request = $"GET {pathAndQuery} HTTP/1.1\r\nHost: {server.Host}:{server.Port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n";
        await c._stream.WriteAsync(Encoding.ASCII.GetBytes(request));
        // Read the 101 response's headers, byte by byte, and nothing more.
        var head = new StringBuilder();
        var one = new byte[1];
        while (!head.ToString().EndsWith("\r\n\r\n", StringComparison.Ordinal))
        {
            if (await c._stream.ReadAsync(one) == 0) throw new IOException("closed during the handshake");
            head.Append((char)one[0]);
        }
        if (!head.ToString().StartsWith("HTTP/1.1 101", StringComparison.Ordinal)) throw new IOException("handshake refused: " + head);
        return c;
    }

    public async Task SendTextAsync(byte[] payload)
    {
        var frame = new List<byte> { 0x81 };
        if (payload.Length < 126) frame.Add((byte)(0x80 | payload.Length));
        else
        {
            frame.Add(0x80 | 126);
            frame.Add((byte)(payload.Length >> 8));
            frame.Add((byte)payload.Length);
        }
        var mask = RandomNumberGenerator.GetBytes(4);
        frame.AddRange(mask);
        for (int i = 0; i < payload.Length; i++) frame.Add((byte)(payload[i] ^ mask[i & 3]));
        await _stream.WriteAsync(frame.ToArray());
    }

    public void Dispose()
    {
        _stream.Dispose();
        _tcp.Dispose();
    }
}
