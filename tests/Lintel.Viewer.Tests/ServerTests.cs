using System.Buffers.Binary;
using System.Net;
using System.Net.WebSockets;
using System.Numerics;
using System.Text;
using System.Text.Json;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>A decoded frame message (an independent reader of docs/viewer-protocol.md).</summary>
internal sealed record WireFrame(uint Tick, uint Cell, uint EyeCell, Vector3 Position, bool Landscape, bool Charging, float Charge, ushort CameraLandblock, Vector3 Eye, float Yaw, List<WireStep> Steps, int Bytes)
{
    public static WireFrame Decode(ReadOnlySpan<byte> b)
    {
        int o = 0;
        byte U8(ReadOnlySpan<byte> s) => s[o++];
        ushort U16(ReadOnlySpan<byte> s) { var v = BinaryPrimitives.ReadUInt16LittleEndian(s[o..]); o += 2; return v; }
        short I16(ReadOnlySpan<byte> s) { var v = BinaryPrimitives.ReadInt16LittleEndian(s[o..]); o += 2; return v; }
        uint U32(ReadOnlySpan<byte> s) { var v = BinaryPrimitives.ReadUInt32LittleEndian(s[o..]); o += 4; return v; }
        float F32(ReadOnlySpan<byte> s) { var v = BinaryPrimitives.ReadSingleLittleEndian(s[o..]); o += 4; return v; }
        Assert.Equal(1, U8(b));
        Assert.Equal(2, U8(b));
        ushort flags = U16(b);
        uint tick = U32(b), cell = U32(b);
        var pos = new Vector3(F32(b), F32(b), F32(b));
        F32(b);
        U32(b);
        uint eyeCell = U32(b);
        float charge = U8(b) / 255f;
        ushort lb = U16(b);
        var eye = new Vector3(F32(b), F32(b), F32(b));
        float yaw = F32(b);
        F32(b);
        F32(b);
        U16(b);
        U16(b);
        int n = U16(b);
        var steps = new List<WireStep>();
        for (int s = 0; s < n; s++)
        {
            byte kind = U8(b);
            uint stepCell = kind == 2 ? U32(b) : 0;
            var polys = new List<Vector2[]>();
            int pc = U8(b);
            for (int p = 0; p < pc; p++)
            {
                int vc = U8(b);
                var v = new Vector2[vc];
                for (int i = 0; i < vc; i++) v[i] = new Vector2(I16(b) / 32767f, I16(b) / 32767f);
                polys.Add(v);
            }
            int statics = 0;
            var bodies = new List<(ushort Id, Vector3 Position)>();
            if (kind != 1)
            {
                int runs = U8(b);
                for (int r = 0; r < runs; r++)
                {
                    if (kind == 0) U16(b);
                    statics += U16(b);
                }
                int bc = U8(b);
                for (int k = 0; k < bc; k++)
                {
                    ushort id = U16(b);
                    U16(b);
                    var bp = new Vector3(F32(b), F32(b), F32(b));
                    F32(b);
                    bodies.Add((id, bp));
                }
            }
            steps.Add(new WireStep(kind, stepCell, polys, statics, bodies));
        }
        Assert.Equal(b.Length, o);
        return new WireFrame(tick, cell, eyeCell, pos, (flags & 1) != 0, (flags & 8) != 0, charge, lb, eye, yaw, steps, b.Length);
    }
}

internal sealed record WireStep(byte Kind, uint Cell, List<Vector2[]> Polygons, int Statics, List<(ushort Id, Vector3 Position)> Bodies);

/// <summary>A WebSocket client of the viewer for tests: reads frames and text messages in the background.</summary>
internal sealed class TestClient : IAsyncDisposable
{
    private readonly ClientWebSocket _socket = new();
    private readonly CancellationTokenSource _stop = new();
    private Task? _reader;

    public List<string> Texts { get; } = [];
    public List<WireFrame> Frames { get; } = [];
    public int Errors => Texts.Count(t => t.Contains("\"type\":\"error\"", StringComparison.Ordinal));
    public string? Failure { get; private set; }

    public static async Task<TestClient> ConnectAsync(Uri server, string query = "")
    {
        var c = new TestClient();
        var ws = new UriBuilder(server) { Scheme = "ws", Path = "/ws", Query = query }.Uri;
        await c._socket.ConnectAsync(ws, CancellationToken.None);
        c._reader = c.ReadAsync();
        return c;
    }

    public ClientWebSocket Socket => _socket;

    private async Task ReadAsync()
    {
        var buffer = new byte[1 << 16];
        try
        {
            while (_socket.State == WebSocketState.Open && !_stop.IsCancellationRequested)
            {
                int length = 0;
                ValueWebSocketReceiveResult r;
                do
                {
                    r = await _socket.ReceiveAsync(buffer.AsMemory(length), _stop.Token);
                    length += r.Count;
                }
                while (!r.EndOfMessage);
                if (r.MessageType == WebSocketMessageType.Close) return;
                lock (this)
                {
                    if (r.MessageType == WebSocketMessageType.Text) Texts.Add(Encoding.UTF8.GetString(buffer, 0, length));
                    else Frames.Add(WireFrame.Decode(buffer.AsSpan(0, length)));
                }
            }
        }
        catch (OperationCanceledException)
        {
        }
        catch (Exception e) when (e is WebSocketException or Xunit.Sdk.XunitException)
        {
            Failure = e.Message;
        }
    }

    public Task SendAsync(string text) => _socket.SendAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text, true, CancellationToken.None);

    public int FrameCount
    {
        get
        {
            lock (this) return Frames.Count;
        }
    }

    public WireFrame LastFrame
    {
        get
        {
            lock (this) return Frames[^1];
        }
    }

    public int TextCount(string type)
    {
        lock (this) return Texts.Count(t => t.Contains($"\"type\":\"{type}\"", StringComparison.Ordinal));
    }

    public async Task WaitAsync(Func<bool> condition, int timeoutMs = 10_000)
    {
        var deadline = DateTime.UtcNow.AddMilliseconds(timeoutMs);
        while (!condition())
        {
            if (DateTime.UtcNow > deadline) throw new TimeoutException($"condition not met in {timeoutMs} ms; failure: {Failure}");
            await Task.Delay(20);
        }
    }

    public async ValueTask DisposeAsync()
    {
        _stop.Cancel();
        try
        {
            if (_socket.State == WebSocketState.Open) await _socket.CloseAsync(WebSocketCloseStatus.NormalClosure, "done", CancellationToken.None);
        }
        catch (WebSocketException)
        {
        }
        if (_reader != null) await _reader;
        _socket.Dispose();
    }
}

public class ServerTests : IClassFixture<ViewerFixture>
{
    private static readonly HttpClient Http = new();
    private readonly ViewerFixture _f;

    public ServerTests(ViewerFixture f) => _f = f;

    [Fact]
    public async Task HealthNamesTheWorldAndCountsItsLandblocksAndCells()
    {
        var json = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, "api/health"))).RootElement;
        Assert.Equal(Path.GetFullPath(_f.Directory), json.GetProperty("world").GetString());
        int landblocks = _f.World.Source.LandblockIds().Count();
        Assert.Equal(landblocks, json.GetProperty("landblocks").GetInt32());
        int cells = _f.World.Source.LandblockIds().Sum(lb => _f.World.Graph.GetLandblock(lb)!.EnvCells.Count);
        Assert.Equal(cells, json.GetProperty("cells").GetInt32());
        Assert.True(cells > 500);
    }

    [Fact]
    public async Task TheServerListensOnLoopbackOnly()
    {
        Assert.Null(_f.Server.Token);
        Assert.Equal("127.0.0.1", _f.Server.Url!.Host);
        // Not on another address of this machine: a connection to a non-loopback interface is refused.
        var other = (await Dns.GetHostAddressesAsync(Dns.GetHostName())).FirstOrDefault(a => a.AddressFamily == System.Net.Sockets.AddressFamily.InterNetwork && !IPAddress.IsLoopback(a));
        if (other == null) return; // a machine with loopback only has nothing else to refuse on
        using var tcp = new System.Net.Sockets.TcpClient();
        await Assert.ThrowsAnyAsync<System.Net.Sockets.SocketException>(() => tcp.ConnectAsync(other, _f.Url.Port));
    }

    [Fact]
    public async Task EachFrameIsThePlanOfPViewRootedAtTheBodysCellInAFewHundredBytes()
    {
        await using var c = await TestClient.ConnectAsync(_f.Url, "place=cottage.door-inside");
        await c.SendAsync("{\"type\":\"input\",\"yaw\":180,\"pitch\":0}");
        try { await c.WaitAsync(() => c.FrameCount > 5 && Math.Abs(c.LastFrame.Yaw - 180) < 0.01f); } catch (TimeoutException) { throw new Exception($"frames {c.FrameCount} yaw {(c.FrameCount > 0 ? c.LastFrame.Yaw : -1)} texts {string.Join(";", c.Texts)}"); }
        var f = c.LastFrame;
        Assert.Equal(0xA9B40100u, f.Cell);
        Assert.True(f.Landscape);
        Assert.True(f.Bytes < 600, $"a cottage frame is a few hundred bytes ({f.Bytes})");
        // The same plan, rebuilt here from the same camera and root, matches step for step (regions to 1/32767 of the screen).
        var camera = new Camera(f.CameraLandblock, f.Eye, f.Yaw, 0, 70, 16f / 9);
        Assert.Equal(f.Cell, f.EyeCell); // standing in the vestibule, the eye is in the body's cell
        var plan = new PView(_f.World.Graph).BuildFrame(camera, new CellId(f.EyeCell));
        Assert.Equal(plan.Steps.Count, f.Steps.Count);
        for (int i = 0; i < plan.Steps.Count; i++)
        {
            Assert.Equal((int)plan.Steps[i].Kind, f.Steps[i].Kind switch { 0 => (int)PlanStepKind.Landscape, 1 => (int)PlanStepKind.ClearDepth, _ => (int)PlanStepKind.Cell });
            Assert.Equal(plan.Steps[i].Cell.Value, f.Steps[i].Cell);
            var expected = plan.Steps[i].Region.Polygons;
            Assert.Equal(expected.Count, f.Steps[i].Polygons.Count);
            for (int p = 0; p < expected.Count; p++)
                for (int v = 0; v < expected[p].Vertices.Count; v++)
                    Assert.True(Vector2.Distance(expected[p].Vertices[v], f.Steps[i].Polygons[p][v]) < 1e-4f);
        }
    }

    [Fact]
    public async Task MalformedAndOversizedMessagesGetAnErrorAndTheSessionsGoOn()
    {
        await using var bad = await TestClient.ConnectAsync(_f.Url, "place=cottage.main");
        await using var good = await TestClient.ConnectAsync(_f.Url, "place=inn.hall");
        await bad.WaitAsync(() => bad.FrameCount > 2);
        string[] malformed =
        [
            "not json at all", "[1,2,3]", "{\"type\":\"dance\"}", "{\"type\":\"input\",\"yaw\":\"north\"}", "{\"type\":\"input\",\"pitch\":400}",
            "{\"type\":\"input\",\"forward\":1e999}", "{\"type\":\"input\",\"jumpHeld\":-0.5}", "{\"type\":\"input\",\"jumpHeld\":\"long\"}", "{\"type\":\"teleport\",\"place\":\"nowhere\"}", "{\"type\":\"teleport\",\"cell\":\"0xZZ\",\"position\":[0,0,0]}",
            "{\"type\":\"teleport\",\"cell\":\"0xA9B40101\",\"position\":[1,2]}", "{\"type\":\"viewport\",\"aspect\":-1}", "{\"a\":" + new string('[', 100) + "}",
            "{\"type\":\"teleport\",\"place\":\"\\ud800\"}", "{\"type\":\"\\udc00input\"}", // lone surrogates: once an unhandled exception that ended the session
        ];
        foreach (var m in malformed) await bad.SendAsync(m);
        await bad.Socket.SendAsync(new byte[] { 1, 2, 3 }, WebSocketMessageType.Binary, true, CancellationToken.None);
        await bad.SendAsync(new string('x', 200_000)); // oversized
        int expected = malformed.Length + 2;
        await bad.WaitAsync(() => bad.TextCount("error") >= expected);
        Assert.Equal(expected, bad.TextCount("error"));
        int before = bad.FrameCount;
        await bad.SendAsync("{\"type\":\"teleport\",\"place\":\"cottage.cellar\"}");
        await bad.WaitAsync(() => bad.FrameCount > before + 5 && bad.LastFrame.Cell == 0xA9B40103u); // the session goes on and still obeys
        int goodBefore = good.FrameCount;
        await good.WaitAsync(() => good.FrameCount > goodBefore + 5); // and the other session never noticed
        Assert.Equal(0, good.Errors);
        Assert.Null(bad.Failure);
        Assert.Null(good.Failure);
    }

    [Fact]
    public async Task OpenToTheNetworkEveryRequestNeedsTheToken()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        await using var server = new ViewerServer(world, new ViewerOptions { Port = 0, OpenToNetwork = true });
        await server.StartAsync();
        Assert.NotNull(server.Token);
        Assert.True(server.Token!.Length >= 32);
        Assert.Contains("token=" + server.Token, server.Url!.Query);
        var local = server.LocalUrl!;
        Assert.Equal(HttpStatusCode.Unauthorized, (await Http.GetAsync(new Uri(local, "api/health"))).StatusCode);
        Assert.Equal(HttpStatusCode.Unauthorized, (await Http.GetAsync(new Uri(local, "api/health?token=wrong"))).StatusCode);
        Assert.Equal(HttpStatusCode.Unauthorized, (await Http.GetAsync(local)).StatusCode);
        Assert.Equal(HttpStatusCode.OK, (await Http.GetAsync(new Uri(local, "api/health?token=" + server.Token))).StatusCode);
        await Assert.ThrowsAsync<WebSocketException>(async () => await TestClient.ConnectAsync(local));
        await using var ok = await TestClient.ConnectAsync(local, "token=" + server.Token);
        await ok.WaitAsync(() => ok.FrameCount > 0);
    }

    [Fact]
    public async Task TheDataApiAnswersBadIdsWithClearErrors()
    {
        var missing = await Http.GetAsync(new Uri(_f.Url, "api/cell/0xA9B40999"));
        Assert.Equal(HttpStatusCode.NotFound, missing.StatusCode);
        Assert.Contains("0xA9B40999", await missing.Content.ReadAsStringAsync());
        Assert.Equal(HttpStatusCode.BadRequest, (await Http.GetAsync(new Uri(_f.Url, "api/cell/banana"))).StatusCode);
        Assert.Equal(HttpStatusCode.BadRequest, (await Http.GetAsync(new Uri(_f.Url, "api/texture/0x01000001"))).StatusCode);
        Assert.Equal(HttpStatusCode.NotFound, (await Http.GetAsync(new Uri(_f.Url, "api/landblock/0x1234"))).StatusCode);
        var cell = JsonDocument.Parse(await Http.GetStringAsync(new Uri(_f.Url, "api/cell/0xA9B40100"))).RootElement;
        Assert.Equal(2, cell.GetProperty("stabList").GetArrayLength());
        Assert.True(cell.GetProperty("mesh").GetProperty("indices").GetArrayLength() > 0);
        var surface = cell.GetProperty("surfaces")[0].GetString();
        var png = await Http.GetByteArrayAsync(new Uri(_f.Url, $"api/texture/{surface}"));
        Assert.Equal(0x89, png[0]); // a PNG
    }
}
