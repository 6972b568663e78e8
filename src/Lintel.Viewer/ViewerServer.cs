using System.Net;
using System.Net.WebSockets;
using System.Reflection;
using System.Security.Cryptography;
using System.Text;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Logging;

namespace Lintel.Viewer;

/// <summary>How a <see cref="ViewerServer"/> listens.</summary>
public sealed record ViewerOptions
{
    /// <summary>The TCP port; 0 picks a free one.</summary>
    public int Port { get; init; } = 5170;

    /// <summary>
    /// Listen on every interface instead of 127.0.0.1 only; then every request and the WebSocket must carry
    /// <see cref="Token"/> (a random one when none is given).
    /// </summary>
    public bool OpenToNetwork { get; init; }

    /// <summary>The access token demanded when <see cref="OpenToNetwork"/> (ignored otherwise).</summary>
    public string? Token { get; init; }

    /// <summary>Where new sessions start: a place of the manifest (default: the manifest's places in turn).</summary>
    public string? StartPlace { get; init; }
}

/// <summary>
/// The viewer's server: Kestrel serving the WebGL2 page, the world's data (cells, landblocks, models, textures)
/// and one WebSocket per browser session. Every session's body is stepped on the one <see cref="Simulation"/>
/// loop; each tick sends the session the binary frame plan of PView rooted at its body's physics cell
/// (docs/viewer-protocol.md). Malformed or oversized messages get an error message; the session goes on.
/// </summary>
public sealed class ViewerServer : IAsyncDisposable
{
    private const int ReceiveBuffer = ClientMessage.MaxBytes;
    private const long MaxDiscard = 16L << 20;

    private readonly ViewerWorld _world;
    private readonly ViewerOptions _options;
    private readonly Simulation _simulation;
    private readonly WorldApi _api;
    private readonly byte[]? _token;
    private WebApplication? _app;

    public ViewerServer(ViewerWorld world, ViewerOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(world);
        _world = world;
        _options = options ?? new ViewerOptions();
        if (_options.Port is < 0 or > 65535) throw new ArgumentOutOfRangeException(nameof(options), _options.Port, "a TCP port 0..65535");
        _simulation = new Simulation(world);
        _api = new WorldApi(world);
        if (_options.OpenToNetwork)
        {
            Token = _options.Token is { Length: > 0 } t ? t : Convert.ToHexString(RandomNumberGenerator.GetBytes(16)).ToLowerInvariant();
            _token = Encoding.UTF8.GetBytes(Token);
        }
    }

    /// <summary>The token every request must carry (null when bound to loopback only).</summary>
    public string? Token { get; }

    /// <summary>The page's address (with the token when one is needed), once started.</summary>
    public Uri? Url { get; private set; }

    /// <summary>Live sessions.</summary>
    public int Sessions => _simulation.SessionCount;

    internal Simulation Simulation => _simulation;

    /// <summary>Starts listening and the simulation loop; returns the page's address.</summary>
    /// <exception cref="IOException">The port cannot be bound.</exception>
    public async Task<Uri> StartAsync(CancellationToken cancellation = default)
    {
        var builder = WebApplication.CreateSlimBuilder();
        builder.Logging.ClearProviders();
        builder.WebHost.ConfigureKestrel(k =>
        {
            k.Limits.MaxRequestBodySize = 64 * 1024;
            k.Limits.MaxRequestHeadersTotalSize = 32 * 1024;
            if (_options.OpenToNetwork) k.Listen(IPAddress.Any, _options.Port);
            else k.Listen(IPAddress.Loopback, _options.Port);
        });
        var app = builder.Build();
        app.UseWebSockets(new WebSocketOptions { KeepAliveInterval = TimeSpan.FromSeconds(20) });
        app.Use(async (context, next) =>
        {
            if (!Authorized(context))
            {
                context.Response.StatusCode = StatusCodes.Status401Unauthorized;
                await context.Response.WriteAsync("lintel: this server needs its token (?token=… as printed at start-up)\n");
                return;
            }
            await next(context);
        });
        MapRoutes(app);
        try
        {
            await app.StartAsync(cancellation);
        }
        catch (Exception e) when (e is IOException or System.Net.Sockets.SocketException)
        {
            await app.DisposeAsync();
            throw new IOException($"cannot listen on port {_options.Port}: {e.Message}", e);
        }
        _app = app;
        _simulation.Start();
        var address = app.Services.GetRequiredService<Microsoft.AspNetCore.Hosting.Server.IServer>().Features.Get<IServerAddressesFeature>()!.Addresses.First();
        var port = new Uri(address.Replace("0.0.0.0", "127.0.0.1", StringComparison.Ordinal).Replace("[::]", "127.0.0.1", StringComparison.Ordinal)).Port;
        string host = _options.OpenToNetwork ? Dns.GetHostName() : "127.0.0.1";
        Url = new Uri(Token != null ? $"http://{host}:{port}/?token={Token}" : $"http://{host}:{port}/");
        LocalUrl = new Uri($"http://127.0.0.1:{port}/");
        return Url;
    }

    /// <summary>The loopback address of the server (tests and tools on this machine).</summary>
    public Uri? LocalUrl { get; private set; }

    private bool Authorized(HttpContext context)
    {
        if (_token == null) return true;
        string? given = context.Request.Query["token"].FirstOrDefault() ?? context.Request.Headers["X-Lintel-Token"].FirstOrDefault();
        return given != null && CryptographicOperations.FixedTimeEquals(Encoding.UTF8.GetBytes(given), _token);
    }

    private void MapRoutes(WebApplication app)
    {
        app.MapGet("/api/health", () => Json(_api.Health(_simulation.SessionCount)));
        app.MapGet("/api/world", () => Json(_api.WorldInfo()));
        app.MapGet("/api/stats", () => Results.Json(_simulation.Stats()));
        app.MapGet("/api/landblock/{id}", (string id) => Api(() => Json(_api.LandblockJson(id))));
        app.MapGet("/api/cell/{id}", (string id) => Api(() => Json(_api.CellJson(id))));
        app.MapGet("/api/model/{id}", (string id) => Api(() => Json(_api.ModelJson(id))));
        app.MapGet("/api/surface/{id}", (string id) => Api(() => Json(_api.SurfaceJson(id))));
        app.MapGet("/api/texture/{id}", (string id) => Api(() => Results.Bytes(_api.TexturePng(id), "image/png")));
        app.Map("/ws", Socket);
        app.MapGet("/", () => Page("index.html"));
        app.MapGet("/{file}", (string file) => Page(file));
    }

    private static IResult Json(byte[] body) => Results.Bytes(body, "application/json");

    private static IResult Api(Func<IResult> body)
    {
        try
        {
            return body();
        }
        catch (ApiException e)
        {
            return Results.Text($"lintel: {e.Message}\n", "text/plain", statusCode: e.Status);
        }
        catch (Exception e) when (e is Lintel.World.WorldDataException or Lintel.Dat.DatFormatException)
        {
            return Results.Text($"lintel: {e.Message}\n", "text/plain", statusCode: StatusCodes.Status422UnprocessableEntity);
        }
    }

    private static readonly Assembly Self = typeof(ViewerServer).Assembly;

    private static IResult Page(string file)
    {
        var stream = file.Contains('/') || file.Contains('\\') ? null : Self.GetManifestResourceStream("wwwroot/" + file);
        if (stream == null) return Results.NotFound();
        string type = Path.GetExtension(file) switch
        {
            ".html" => "text/html; charset=utf-8",
            ".js" => "text/javascript; charset=utf-8",
            ".css" => "text/css; charset=utf-8",
            _ => "application/octet-stream",
        };
        return Results.Stream(stream, type);
    }

    /// <summary>One browser session: join, then receive messages until the socket closes while a sender loop drains frames.</summary>
    private async Task Socket(HttpContext context)
    {
        if (!context.WebSockets.IsWebSocketRequest)
        {
            context.Response.StatusCode = StatusCodes.Status400BadRequest;
            await context.Response.WriteAsync("lintel: /ws takes a WebSocket\n");
            return;
        }
        using var socket = await context.WebSockets.AcceptWebSocketAsync();
        string? place = context.Request.Query["place"].FirstOrDefault() ?? _options.StartPlace;
        ViewerSession session;
        try
        {
            session = await _simulation.Join(place);
        }
        catch (Exception e) when (e is ClientMessageException or Lintel.Physics.PlacementException or Lintel.World.WorldDataException)
        {
            await SendText(socket, System.Text.Json.JsonSerializer.Serialize(new { type = "error", message = e.Message, fatal = true }), context.RequestAborted);
            await socket.CloseAsync(WebSocketCloseStatus.PolicyViolation, "cannot join", CancellationToken.None);
            return;
        }
        session.Post(System.Text.Json.JsonSerializer.Serialize(new { type = "hello", session = session.Id, cell = session.Body.CellId.ToString(), protocol = FrameEncoder.FormatVersion }));
        using var done = CancellationTokenSource.CreateLinkedTokenSource(context.RequestAborted);
        var sender = SendLoop(socket, session, done.Token);
        try
        {
            await ReceiveLoop(socket, session, done.Token);
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException)
        {
        }
        finally
        {
            _simulation.Leave(session);
            done.Cancel();
            try
            {
                await sender;
            }
            catch (Exception e) when (e is WebSocketException or OperationCanceledException)
            {
            }
        }
    }

    private async Task ReceiveLoop(WebSocket socket, ViewerSession session, CancellationToken cancellation)
    {
        var buffer = new byte[ReceiveBuffer];
        while (socket.State == WebSocketState.Open && !session.Closed)
        {
            int length = 0;
            long discarded = 0;
            WebSocketReceiveResult result;
            do
            {
                if (length == buffer.Length)
                {
                    // Oversized: read the rest into the void, up to a hard cap, then answer with an error.
                    result = await socket.ReceiveAsync(buffer.AsMemory(0, buffer.Length).ToArraySegment(), cancellation);
                    discarded += result.Count;
                    if (discarded > MaxDiscard)
                    {
                        await socket.CloseAsync(WebSocketCloseStatus.MessageTooBig, "message too big", CancellationToken.None);
                        return;
                    }
                }
                else
                {
                    result = await socket.ReceiveAsync(new ArraySegment<byte>(buffer, length, buffer.Length - length), cancellation);
                    length += result.Count;
                }
                if (result.MessageType == WebSocketMessageType.Close)
                {
                    await socket.CloseAsync(WebSocketCloseStatus.NormalClosure, "bye", CancellationToken.None);
                    return;
                }
            }
            while (!result.EndOfMessage);

            if (discarded > 0)
                _simulation.Error(session, $"message of {length + discarded} bytes; at most {ClientMessage.MaxBytes}");
            else if (result.MessageType != WebSocketMessageType.Text)
                _simulation.Error(session, "binary messages are not accepted; send JSON text");
            else
            {
                try
                {
                    _simulation.Post(session, ClientMessage.Parse(buffer.AsSpan(0, length)));
                }
                catch (ClientMessageException e)
                {
                    _simulation.Error(session, e.Message);
                }
            }
        }
    }

    private static async Task SendLoop(WebSocket socket, ViewerSession session, CancellationToken cancellation)
    {
        while (!cancellation.IsCancellationRequested && socket.State == WebSocketState.Open)
        {
            await session.Signal.WaitAsync(cancellation);
            while (session.Outbox.TryDequeue(out var text)) await SendText(socket, text, cancellation);
            var frame = session.PendingFrame;
            if (!frame.IsEmpty)
            {
                await socket.SendAsync(frame, WebSocketMessageType.Binary, true, cancellation);
                session.FrameSent();
            }
        }
    }

    private static Task SendText(WebSocket socket, string text, CancellationToken cancellation) =>
        socket.SendAsync(Encoding.UTF8.GetBytes(text), WebSocketMessageType.Text, true, cancellation);

    public async ValueTask DisposeAsync()
    {
        _simulation.Dispose();
        if (_app != null)
        {
            await _app.StopAsync();
            await _app.DisposeAsync();
        }
    }
}

internal static class MemoryExtensions2
{
    public static ArraySegment<byte> ToArraySegment(this Memory<byte> m) =>
        System.Runtime.InteropServices.MemoryMarshal.TryGetArray<byte>(m, out var seg) ? seg : throw new InvalidOperationException();
}
