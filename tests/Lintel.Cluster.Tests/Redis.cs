using System.Diagnostics;
using System.Net;
using System.Net.Sockets;
using Xunit;

namespace Lintel.Cluster.Tests;

/// <summary>
/// A Redis for the tests that need one: the server at LINTEL_REDIS (HOST:PORT; .ci/run starts one), else a
/// redis-server of this test's own on a free loopback port, stopped when disposed.
/// </summary>
internal sealed class Redis : IDisposable
{
    private readonly Process? _server;
    private readonly string? _dir;

    private Redis(string endpoint, Process? server, string? dir)
    {
        Endpoint = endpoint;
        _server = server;
        _dir = dir;
    }

    /// <summary>HOST:PORT.</summary>
    public string Endpoint { get; }

    public static string? FromEnvironment => Environment.GetEnvironmentVariable("LINTEL_REDIS") is { Length: > 0 } e ? e : null;

    public static bool ServerInstalled => FindServer() != null;

    public static Redis Start()
    {
        if (FromEnvironment is { } endpoint) return new Redis(endpoint, null, null);
        var exe = FindServer() ?? throw new InvalidOperationException("no redis-server on PATH and no LINTEL_REDIS set");
        var dir = Directory.CreateTempSubdirectory("lintel-redis-").FullName;
        for (int attempt = 0; ; attempt++)
        {
            int port = FreePort();
            var server = Process.Start(new ProcessStartInfo(exe, ["--port", port.ToString(), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no", "--dir", dir])
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
            })!;
            server.OutputDataReceived += (_, _) => { };
            server.ErrorDataReceived += (_, _) => { };
            server.BeginOutputReadLine();
            server.BeginErrorReadLine();
            var until = Stopwatch.StartNew();
            while (until.Elapsed < TimeSpan.FromSeconds(20) && !server.HasExited)
            {
                if (Answers(port)) return new Redis($"127.0.0.1:{port}", server, dir);
                Thread.Sleep(50);
            }
            if (!server.HasExited) server.Kill();
            server.Dispose();
            if (attempt == 3) throw new InvalidOperationException($"redis-server did not start on a free port (tried {attempt + 1} times)");
        }
    }

    private static bool Answers(int port)
    {
        try
        {
            using var client = new TcpClient();
            client.Connect(IPAddress.Loopback, port);
            using var stream = client.GetStream();
            stream.Write("PING\r\n"u8);
            var buffer = new byte[16];
            int n = stream.Read(buffer);
            return n > 0 && buffer[0] == (byte)'+';
        }
        catch (SocketException)
        {
            return false;
        }
        catch (IOException)
        {
            return false;
        }
    }

    private static int FreePort()
    {
        using var listener = new TcpListener(IPAddress.Loopback, 0);
        listener.Start();
        return ((IPEndPoint)listener.LocalEndpoint).Port;
    }

    private static string? FindServer() =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(':', StringSplitOptions.RemoveEmptyEntries)
            .Select(d => Path.Combine(d, "redis-server")).FirstOrDefault(File.Exists);

    public void Dispose()
    {
        if (_server != null)
        {
            if (!_server.HasExited) _server.Kill();
            _server.WaitForExit(5000);
            _server.Dispose();
        }
        if (_dir != null) Directory.Delete(_dir, recursive: true);
    }
}

/// <summary>
/// A long test (<see cref="LongTests"/>: skipped unless LINTEL_LONG_TESTS=1, trait Duration=Long) that needs Redis:
/// skipped, saying why, also when there is neither LINTEL_REDIS nor a redis-server to start.
/// </summary>
[Xunit.Sdk.TraitDiscoverer("Xunit.Sdk.TraitDiscoverer", "xunit.core")]
[AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
internal sealed class LongRedisFactAttribute : FactAttribute, Xunit.Sdk.ITraitAttribute
{
    public LongRedisFactAttribute(string name = LongTests.TraitName, string value = LongTests.TraitValue)
    {
        _ = (name, value);
        Skip = LongTests.SkipReason;
        if (Skip == null && Redis.FromEnvironment == null && !Redis.ServerInstalled)
            Skip = "needs Redis: set LINTEL_REDIS=HOST:PORT or install redis-server (apt-get install redis-server); .ci/run does both";
    }
}
