using System.Collections.Concurrent;
using System.Diagnostics;
using System.Net;
using System.Net.WebSockets;
using System.Reflection;
using System.Security.Cryptography;
using System.Text;
using Microsoft.AspNetCore.Builder;
using Microsoft.AspNetCore.Hosting;
using Microsoft.AspNetCore.Hosting.Server.Features;
using Microsoft.AspNetCore.Http;
using Microsoft.AspNetCore.Server.Kestrel.Transport.Sockets;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Hosting;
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

    /// <summary>The most sessions at once; one more is refused with a reason (so memory is bounded in total).</summary>
    public int MaxSessions { get; init; } = 100;

    /// <summary>The most bytes the world data answers (JSON, PNG) are cached in; the least recently used go first.</summary>
    public long CacheBytes { get; init; } = 64L << 20;

    /// <summary>Where the server reports what it refused (a foreign origin or host, once each); null: nowhere.</summary>
    public Action<string>? Log { get; init; }
}

/// <summary>
/// The viewer's server: Kestrel serving the WebGL2 page, the world's data (cells, landblocks, models, textures)
/// and one WebSocket per browser session. Every session's body is stepped on the one <see cref="Simulation"/>
/// loop; each tick sends the session the binary frame plan of PView rooted at its eye's cell
/// (docs/viewer-protocol.md). Malformed or oversized messages get an error message; the session goes on.
/// It answers only its own origin (Origin and Host checked: no cross-site WebSocket, no DNS rebinding), and bounds
/// what each session and the whole server may hold (a slow reader is dropped, messages are rate-capped, caches
/// are byte-bounded).
/// </summary>
public sealed class ViewerServer : IAsyncDisposable
{
    private const int ReceiveBuffer = ClientMessage.MaxBytes;
    private const long MaxDiscard = 16L << 20;

    /// <summary>Messages a session may send a second (the page sends at most about 35); more are dropped unread.</summary>
    public const int MaxMessagesPerSecond = 120;

    /// <summary>The kernel's send buffer per connection: small, so a page that stops reading is noticed in seconds.</summary>
    private const int SocketSendBuffer = 64 * 1024;

    private readonly ViewerWorld _world;
    private readonly ViewerOptions _options;
    private readonly Simulation _simulation;
    private readonly WorldApi _api;
    private readonly byte[]? _token;
    private readonly ConcurrentDictionary<ViewerSession, Task> _sockets = new();
    private readonly ConcurrentDictionary<string, byte> _refusalsLogged = new();
    private readonly CancellationTokenSource _stopping = new();
    private HashSet<string> _hosts = new(StringComparer.OrdinalIgnoreCase);
    private string _cookie = "lintel-token";
    private long _refused, _slowDropped, _rateLimited;
    private WebApplication? _app;

    public ViewerServer(ViewerWorld world, ViewerOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(world);
        _world = world;
        _options = options ?? new ViewerOptions();
        if (_options.Port is < 0 or > 65535) throw new ArgumentOutOfRangeException(nameof(options), _options.Port, "a TCP port 0..65535");
        if (_options.MaxSessions < 1) throw new ArgumentOutOfRangeException(nameof(options), _options.MaxSessions, "MaxSessions must be at least 1");
        if (_options.CacheBytes < 1 << 20) throw new ArgumentOutOfRangeException(nameof(options), _options.CacheBytes, "CacheBytes must be at least 1 MiB");
        _simulation = new Simulation(world);
        _api = new WorldApi(world, _options.CacheBytes);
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

    internal WorldApi WorldData => _api;

    /// <summary>Requests refused for a foreign origin or host (403).</summary>
    internal long Refused => Interlocked.Read(ref _refused);

    /// <summary>Sessions dropped for not reading (their queue bound reached).</summary>
    internal long SlowDropped => Interlocked.Read(ref _slowDropped);

    /// <summary>Client messages dropped unread for coming faster than <see cref="MaxMessagesPerSecond"/>.</summary>
    internal long RateLimited => Interlocked.Read(ref _rateLimited);

    /// <summary>Live sessions with a socket (for tests).</summary>
    internal IReadOnlyCollection<ViewerSession> SocketSessions => (IReadOnlyCollection<ViewerSession>)_sockets.Keys;

    /// <summary>Starts listening and the simulation loop; returns the page's address.</summary>
    /// <exception cref="IOException">The port cannot be bound.</exception>
    public async Task<Uri> StartAsync(CancellationToken cancellation = default)
    {
        var builder = WebApplication.CreateSlimBuilder();
        builder.Logging.ClearProviders();
        builder.Services.Configure<HostOptions>(h => h.ShutdownTimeout = TimeSpan.FromSeconds(1));
        builder.WebHost.UseSockets(o => o.CreateBoundListenSocket = endpoint =>
        {
            var socket = SocketTransportOptions.CreateDefaultBoundListenSocket(endpoint);
            socket.SendBufferSize = SocketSendBuffer; // accepted connections inherit it
            return socket;
        });
        builder.WebHost.ConfigureKestrel(k =>
        {
            k.Limits.MaxRequestBodySize = 64 * 1024;
            k.Limits.MaxRequestHeadersTotalSize = 32 * 1024;
            k.Limits.MaxConcurrentConnections = _options.MaxSessions + 64;
            if (_options.OpenToNetwork) k.Listen(IPAddress.Any, _options.Port);
            else k.Listen(IPAddress.Loopback, _options.Port);
        });
        var app = builder.Build();
        app.Use(async (context, next) =>
        {
            if (Foreign(context) is string why)
            {
                Interlocked.Increment(ref _refused);
                LogOnce(why);
                context.Response.StatusCode = StatusCodes.Status403Forbidden;
                await context.Response.WriteAsync($"lintel: {why}\n");
                return;
            }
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
        _hosts = OwnHosts(port);
        _cookie = $"lintel-token-{port}";
        Url = new Uri(Token != null ? $"http://{host}:{port}/?token={Token}" : $"http://{host}:{port}/");
        LocalUrl = new Uri($"http://127.0.0.1:{port}/");
        return Url;
    }

    /// <summary>The loopback address of the server (tests and tools on this machine).</summary>
    public Uri? LocalUrl { get; private set; }

    /// <summary>
    /// The Host values this server answers to: the loopback names, and open to the network this machine's name and
    /// addresses, each with the port. Anything else is a name someone else pointed here (DNS rebinding).
    /// </summary>
    private HashSet<string> OwnHosts(int port)
    {
        var names = new List<string> { "127.0.0.1", "localhost" };
        if (_options.OpenToNetwork)
        {
            names.Add(Dns.GetHostName());
            try
            {
                names.Add(Dns.GetHostEntry(Dns.GetHostName()).HostName);
            }
            catch (System.Net.Sockets.SocketException)
            {
            }
            foreach (var nic in System.Net.NetworkInformation.NetworkInterface.GetAllNetworkInterfaces())
                foreach (var a in nic.GetIPProperties().UnicastAddresses)
                    if (a.Address.AddressFamily == System.Net.Sockets.AddressFamily.InterNetwork) names.Add(a.Address.ToString());
        }
        var hosts = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
        foreach (var n in names)
        {
            hosts.Add($"{n}:{port}");
            if (port == 80) hosts.Add(n);
        }
        return hosts;
    }

    /// <summary>
    /// Why a request is not from this server's own page (null when it is): a Host that is not one of the server's
    /// addresses, or — for the API and the WebSocket — an Origin other than the server's own, or a browser's
    /// Sec-Fetch-Site saying another site asked. A page on another origin can then neither open a session nor read
    /// the world (a WebSocket is not bound by the same-origin policy: the server must check).
    /// </summary>
    private string? Foreign(HttpContext context)
    {
        var request = context.Request;
        string host = request.Host.Value ?? "";
        if (!_hosts.Contains(host)) return $"refused a request for host '{Clip(host)}' (this server answers to {string.Join(", ", _hosts.Order(StringComparer.Ordinal))})";
        var path = request.Path;
        bool data = path.StartsWithSegments("/api", StringComparison.Ordinal) || path.StartsWithSegments("/ws", StringComparison.Ordinal);
        if (!data) return null; // the page itself may be opened from a link anywhere
        string? origin = request.Headers.Origin.FirstOrDefault();
        if (origin != null && !string.Equals(origin, "http://" + host, StringComparison.OrdinalIgnoreCase))
            return $"refused {(path.StartsWithSegments("/ws", StringComparison.Ordinal) ? "a WebSocket" : "an API request")} from origin '{Clip(origin)}' (only http://{host} may)";
        string? site = request.Headers["Sec-Fetch-Site"].FirstOrDefault();
        if (site != null && site is not ("same-origin" or "none"))
            return $"refused {(path.StartsWithSegments("/ws", StringComparison.Ordinal) ? "a WebSocket" : "an API request")} a browser made for a {Clip(site)} page";
        return null;
    }

    private static string Clip(string text) => text.Length <= 80 ? text : string.Concat(text.AsSpan(0, 80), "…");

    /// <summary>Each refusal once (by its text), so a hostile page cannot flood the log; at most 1,000 kinds are remembered.</summary>
    private void LogOnce(string what)
    {
        if (_options.Log == null || _refusalsLogged.Count >= 1000 || !_refusalsLogged.TryAdd(what, 0)) return;
        _options.Log($"lintel serve: {what}");
    }

    /// <summary>
    /// Open to the network, a request carries the token in the query (the printed URL), the X-Lintel-Token header, or
    /// the cookie the first answer to a right token sets (HttpOnly, SameSite=Strict): so the page's own stylesheet,
    /// scripts, API calls and WebSocket work with the printed link alone, and nothing else gets in.
    /// </summary>
    private bool Authorized(HttpContext context)
    {
        if (_token == null) return true;
        var request = context.Request;
        string? query = request.Query["token"].FirstOrDefault();
        if (Matches(query))
        {
            context.Response.Cookies.Append(_cookie, Token!, new CookieOptions { HttpOnly = true, SameSite = SameSiteMode.Strict, Path = "/", IsEssential = true });
            return true;
        }
        return Matches(request.Headers["X-Lintel-Token"].FirstOrDefault()) || Matches(request.Cookies[_cookie]);
    }

    private bool Matches(string? given) => given != null && CryptographicOperations.FixedTimeEquals(Encoding.UTF8.GetBytes(given), _token);

    private void MapRoutes(WebApplication app)
    {
        app.MapGet("/api/health", () => Json(_api.Health(_simulation.SessionCount)));
        app.MapGet("/api/world", () => Json(_api.WorldInfo()));
        app.MapGet("/api/stats", () => Results.Json(Stats()));
        app.MapGet("/api/landblock/{id}", (string id) => Api(() => Json(_api.LandblockJson(id))));
        app.MapGet("/api/cell/{id}", (string id) => Api(() => Json(_api.CellJson(id))));
        app.MapGet("/api/model/{id}", (string id) => Api(() => Json(_api.ModelJson(id))));
        app.MapGet("/api/surface/{id}", (string id) => Api(() => Json(_api.SurfaceJson(id))));
        app.MapGet("/api/texture/{id}", (string id) => Api(() => Results.Bytes(_api.TexturePng(id), "image/png")));
        app.Map("/ws", Socket);
        app.MapGet("/", () => Page("index.html"));
        app.MapGet("/{file}", (string file) => Page(file));
    }

    private object Stats() => new
    {
        sessions = _simulation.SessionCount,
        ticks = _simulation.Ticks,
        tick = _simulation.TickSummary(),
        frame = _simulation.FrameSummary(),
        clientErrors = _simulation.ClientErrors,
        sessionFaults = _simulation.SessionFaults,
        refused = Refused,
        slowDropped = SlowDropped,
        rateLimited = RateLimited,
        cacheBytes = _api.CachedBytes,
        cacheLimitBytes = _options.CacheBytes,
    };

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
        if (!WebSocketUpgrade.IsRequest(context))
        {
            context.Response.StatusCode = StatusCodes.Status400BadRequest;
            await context.Response.WriteAsync("lintel: /ws takes a WebSocket (version 13)\n");
            return;
        }
        var (socket, frames) = await WebSocketUpgrade.AcceptAsync(context);
        using var disposeSocket = socket;
        await using var disposeStream = frames;
        string? place = context.Request.Query["place"].FirstOrDefault() ?? _options.StartPlace;
        ViewerSession session;
        try
        {
            if (_stopping.IsCancellationRequested) throw new ClientMessageException("the server is shutting down");
            if (_simulation.SessionCount >= _options.MaxSessions) throw new ClientMessageException($"the server is full ({_options.MaxSessions} sessions)");
            session = await _simulation.Join(place);
        }
        catch (Exception e) when (e is ClientMessageException or Lintel.Physics.PlacementException or Lintel.World.WorldDataException)
        {
            // The reason, in an error message and as the close frame's reason: the page shows it.
            using var refuse = new CancellationTokenSource(TimeSpan.FromSeconds(2));
            try
            {
                await SendText(socket, System.Text.Json.JsonSerializer.Serialize(new { type = "error", message = e.Message, fatal = true }), refuse.Token);
                await socket.CloseAsync(WebSocketCloseStatus.PolicyViolation, ViewerSession.CloseText(e.Message), refuse.Token);
            }
            catch (Exception ex) when (ex is WebSocketException or OperationCanceledException)
            {
            }
            return;
        }
        var done = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        _sockets[session] = done.Task;
        if (_stopping.IsCancellationRequested) session.Drop(WebSocketCloseStatus.EndpointUnavailable, "the server is shutting down");
        session.Post(System.Text.Json.JsonSerializer.Serialize(new { type = "hello", session = session.Id, cell = session.Body.CellId.ToString(), protocol = FrameEncoder.FormatVersion }));
        using var cancel = CancellationTokenSource.CreateLinkedTokenSource(context.RequestAborted, session.Abort.Token);
        var sender = SendLoop(socket, session, cancel.Token);
        try
        {
            await ReceiveLoop(socket, frames, session, cancel.Token);
        }
        catch (Exception e) when (e is WebSocketException or OperationCanceledException)
        {
        }
        finally
        {
            _simulation.Leave(session);
            if (session.SlowReader) Interlocked.Increment(ref _slowDropped);
            session.Drop(WebSocketCloseStatus.NormalClosure, "bye"); // ends the sender (a reason already set stays)
            try
            {
                await sender.WaitAsync(TimeSpan.FromSeconds(1));
            }
            catch (Exception e) when (e is WebSocketException or OperationCanceledException or TimeoutException)
            {
            }
            if (socket.State != WebSocketState.Closed) socket.Abort();
            _sockets.TryRemove(session, out _);
            session.Abort.Dispose();
            done.TrySetResult();
        }
    }

    private async Task ReceiveLoop(WebSocket socket, TextFrameStream frames, ViewerSession session, CancellationToken cancellation)
    {
        var buffer = new byte[ReceiveBuffer];
        var rate = new MessageRate(MaxMessagesPerSecond);
        while (socket.State is WebSocketState.Open or WebSocketState.CloseSent && !session.Closed)
        {
            int length = 0;
            long discarded = 0;
            WebSocketReceiveResult result;
            do
            {
                if (length == buffer.Length)
                {
                    // Oversized: read the rest into the void, up to a hard cap, then answer with an error.
                    result = await socket.ReceiveAsync(new ArraySegment<byte>(buffer), cancellation);
                    discarded += result.Count;
                    if (discarded > MaxDiscard)
                    {
                        session.Drop(WebSocketCloseStatus.MessageTooBig, $"a message over {MaxDiscard >> 20} MiB");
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
                    session.Drop(WebSocketCloseStatus.NormalClosure, "bye");
                    return;
                }
            }
            while (!result.EndOfMessage);
            bool text = frames.NextMessageWasText(); // the socket sees every message as binary (TextFrameStream)

            if (!rate.Allow(Stopwatch.GetTimestamp(), out bool tellOnce))
            {
                Interlocked.Increment(ref _rateLimited);
                if (tellOnce) _simulation.Error(session, $"more than {MaxMessagesPerSecond} messages a second: the rest of this second's are dropped");
                continue;
            }
            if (discarded > 0)
                _simulation.Error(session, $"message of {length + discarded} bytes; at most {ClientMessage.MaxBytes}");
            else if (!text)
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

    /// <summary>Sends the session's texts and frames until it is dropped; then its close frame, with the reason.</summary>
    private static async Task SendLoop(WebSocket socket, ViewerSession session, CancellationToken cancellation)
    {
        while (!cancellation.IsCancellationRequested && socket.State is WebSocketState.Open or WebSocketState.CloseReceived)
        {
            await session.Signal.WaitAsync(cancellation);
            if (session.CloseReason is { } reason)
            {
                await socket.CloseOutputAsync(session.CloseStatus, reason, cancellation);
                return;
            }
            while (session.TryTakeText(out var text)) await SendText(socket, text, cancellation);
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

    /// <summary>
    /// Stops within about a second, pages open or not: every session is sent a close frame saying the server is
    /// shutting down (the page shows it), sockets that do not close in half a second are aborted, then Kestrel stops.
    /// </summary>
    public async ValueTask DisposeAsync()
    {
        _stopping.Cancel();
        foreach (var s in _sockets.Keys) s.Drop(WebSocketCloseStatus.EndpointUnavailable, "the server is shutting down");
        try
        {
            await Task.WhenAll(_sockets.Values).WaitAsync(TimeSpan.FromMilliseconds(800));
        }
        catch (TimeoutException)
        {
        }
        _simulation.Dispose();
        if (_app != null)
        {
            using var hurry = new CancellationTokenSource(TimeSpan.FromMilliseconds(300));
            await _app.StopAsync(hurry.Token);
            await _app.DisposeAsync();
        }
        _stopping.Dispose();
    }
}

/// <summary>A per-session message budget: at most <c>perSecond</c> messages in each second (a fixed window).</summary>
internal struct MessageRate(int perSecond)
{
    private long _windowStart;
    private int _count;
    private bool _told;

    /// <summary>Counts a message at <paramref name="now"/> (Stopwatch ticks); false when over the budget (<paramref name="tellOnce"/> the first time in a window).</summary>
    public bool Allow(long now, out bool tellOnce)
    {
        tellOnce = false;
        if (now - _windowStart >= Stopwatch.Frequency)
        {
            _windowStart = now;
            _count = 0;
            _told = false;
        }
        if (++_count <= perSecond) return true;
        tellOnce = !_told;
        _told = true;
        return false;
    }
}
