using System.CommandLine;
using System.Diagnostics;
using System.Net;
using System.Net.Sockets;
using Lintel.Cluster;
using Lintel.World.Cells;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Hosting;
using Orleans.Configuration;

namespace Lintel.Cli;

/// <summary>
/// `lintel cluster run` and `lintel cluster silo`: the crowd of `lintel bench crowd` sharded by landblock over an
/// Orleans cluster (Lintel.Cluster), on silo processes of this machine or of several.
/// </summary>
internal static class ClusterCommands
{
    private const string ServiceId = "lintel";

    public static Command Create(CliConsole console)
    {
        var cluster = new Command("cluster", "Run the crowd sharded by landblock over an Orleans cluster: silos on this machine, or on several (see the README).");
        cluster.Subcommands.Add(Run(console));
        cluster.Subcommands.Add(Silo(console));
        return cluster;
    }

    private static Command Run(CliConsole console)
    {
        var silos = new Option<int>("--silos") { Description = "Silo processes to start on loopback (0: use the silos already in the cluster at --redis).", DefaultValueFactory = _ => 2 };
        var bodies = new Option<int>("--bodies") { Description = "How many bodies.", DefaultValueFactory = _ => 10_000 };
        var landblocks = new Option<int>("--landblocks") { Description = "How many landblocks they are spread over (cloned from --landblock).", DefaultValueFactory = _ => 100 };
        var ticks = new Option<int>("--ticks") { Description = "Ticks to step.", DefaultValueFactory = _ => 300 };
        var seed = new Option<int>("--seed") { Description = "Seeds the bodies' starts and headings.", DefaultValueFactory = _ => 1 };
        var side = new Option<int>("--region-side") { Description = "Landblocks along each side of a region.", DefaultValueFactory = _ => 2 };
        var every = new Option<int>("--checkpoint-every") { Description = "Ticks between checkpoints (the most a failure rolls back).", DefaultValueFactory = _ => 30 };
        var source = new Option<string>("--landblock") { Description = "The landblock whose terrain is cloned.", DefaultValueFactory = _ => "0xA9B4" };
        var redis = new Option<string?>("--redis") { Description = "HOST:PORT of a Redis for membership and checkpoints (without it: the first silo holds membership, checkpoints stay in silo memory)." };
        var clusterId = new Option<string>("--cluster-id") { Description = "The Orleans cluster id (with --redis).", DefaultValueFactory = _ => "lintel" };
        var kill = new Option<int>("--kill-silo-at-tick") { Description = "Fault test: kill (SIGKILL) one silo process during this tick (needs --redis).", DefaultValueFactory = _ => -1 };
        var hang = new Option<int>("--hang-silo-at-tick") { Description = "Fault test: stop (SIGSTOP) one silo process during this tick, and let it go on once the run has recovered (needs --redis).", DefaultValueFactory = _ => -1 };
        var delay = new Option<int>("--delay-ms") { Description = "Fault test: one silo receives every call this many milliseconds late (a slow link).", DefaultValueFactory = _ => 0 };
        var timeout = new Option<double>("--part-timeout") { Description = "Seconds the regions together may take over one part of a tick before the run rolls back.", DefaultValueFactory = _ => 10 };
        var json = new Option<bool>("--json") { Description = "Machine-readable result." };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("run", "Start silo processes on loopback and a client, step the crowd as regions of landblocks, and report tick times, hand-offs, bytes moved and the checksum (that of `lintel bench crowd --warmup 0` for the same arguments).")
        {
            silos, bodies, landblocks, ticks, seed, side, every, source, redis, clusterId, kill, hang, delay, timeout, world, json,
        };
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            int n = p.GetValue(silos), b = p.GetValue(bodies), m = p.GetValue(landblocks), t = p.GetValue(ticks);
            if (n < 0 || n > 32) throw new CliUsageException("--silos must be in [0, 32]");
            if (b < 1 || b > 1_000_000) throw new CliUsageException("--bodies must be in [1, 1000000]");
            if (m < 1 || m > 4096) throw new CliUsageException("--landblocks must be in [1, 4096]");
            if (t < 1 || t > 100_000) throw new CliUsageException("--ticks must be in [1, 100000]");
            int r = p.GetValue(side), c = p.GetValue(every), killAt = p.GetValue(kill), hangAt = p.GetValue(hang), delayMs = p.GetValue(delay);
            if (r < 1 || r > 255) throw new CliUsageException("--region-side must be in [1, 255]");
            if (c < 1 || c > 100_000) throw new CliUsageException("--checkpoint-every must be in [1, 100000]");
            if (delayMs < 0 || delayMs > 10_000) throw new CliUsageException("--delay-ms must be in [0, 10000]");
            double partTimeout = p.GetValue(timeout);
            if (!(partTimeout > 0) || partTimeout > 3600) throw new CliUsageException("--part-timeout must be in (0, 3600] seconds");
            string? redisAt = p.GetValue(redis);
            if (redisAt != null) ParseEndpoint(redisAt, "--redis");
            if (n == 0 && redisAt == null) throw new CliUsageException("--silos 0 joins an existing cluster: give its --redis HOST:PORT");
            if ((killAt >= 0 || hangAt >= 0) && (redisAt == null || n < 2))
                throw new CliUsageException("--kill-silo-at-tick and --hang-silo-at-tick need --redis (checkpoints that outlive a silo) and --silos 2 or more");
            if ((killAt >= t) || (hangAt >= t)) throw new CliUsageException("the fault tick must be below --ticks");
            if (delayMs > 0 && n < 1) throw new CliUsageException("--delay-ms needs a silo started here (--silos 1 or more)");

            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var clusterWorld = LoadWorld(opened, p.GetValue(source)!);
            var scenario = new ClusterScenario { Bodies = b, Landblocks = m, Seed = p.GetValue(seed), RegionSide = r, CheckpointEvery = c, Name = $"run-{Guid.NewGuid():N}" };
            string id = redisAt != null ? p.GetValue(clusterId)! : $"lintel-{Environment.ProcessId}";
            using var launched = new SiloProcesses(console, opened.Directory, p.GetValue(source)!, redisAt, id);
            for (int i = 0; i < n; i++) launched.Start(delayMs: i == n - 1 ? delayMs : 0);
            return RunAsync(console, launched, clusterWorld, scenario, redisAt, id, t, killAt, hangAt, TimeSpan.FromSeconds(partTimeout), p.GetValue(json)).GetAwaiter().GetResult();
        }));
        return cmd;
    }

    private static async Task<int> RunAsync(CliConsole console, SiloProcesses silos, ClusterWorld world, ClusterScenario scenario, string? redis, string clusterId,
        int ticks, int killAt, int hangAt, TimeSpan partTimeout, bool json)
    {
        using var client = new HostBuilder().UseOrleansClient(c =>
        {
            if (redis != null) c.UseRedisClustering(o => o.ConfigurationOptions = StackExchange.Redis.ConfigurationOptions.Parse(redis));
            else c.UseStaticClustering(silos.Gateways.Select(port => new IPEndPoint(IPAddress.Loopback, port)).ToArray());
            c.Configure<ClusterOptions>(o =>
            {
                o.ClusterId = clusterId;
                o.ServiceId = ServiceId;
            });
            c.Configure<ClientMessagingOptions>(o => o.ResponseTimeout = partTimeout);
        }).Build();
        await client.StartAsync();
        var grains = client.Services.GetRequiredService<IClusterClient>();
        if (silos.Count > 0)
        {
            // Regions are placed as they are first called: wait until every silo started here is in the cluster.
            var management = grains.GetGrain<IManagementGrain>(0);
            var waited = Stopwatch.StartNew();
            while ((await management.GetHosts(onlyActive: true)).Count < silos.Count)
            {
                if (waited.Elapsed > TimeSpan.FromSeconds(60)) throw new IOException($"the cluster has not seen all {silos.Count} silos in 60 s");
                await Task.Delay(100);
            }
        }
        var run = new ClusterRun(grains, world, scenario, new ClusterRunOptions { PartTimeout = partTimeout });
        var clock = Stopwatch.StartNew();
        await run.StartAsync();
        double startSeconds = clock.Elapsed.TotalSeconds;
        var stepped = new List<ClusterTick>();
        int? stopped = null;
        while (run.Tick < ticks)
        {
            long tick = run.Tick;
            var step = run.StepAsync();
            if (tick == killAt && run.Rollbacks == 0) silos.KillOne(console, run.RegionsBySilo.Keys);
            if (tick == hangAt && run.Rollbacks == 0) stopped = silos.StopOne(console, run.RegionsBySilo.Keys);
            var done = await step;
            stepped.Add(done);
            if (done.RolledBack)
            {
                console.Error.WriteLine($"tick {tick} failed ({done.Failure}); back to the checkpoint of tick {done.Tick}");
                if (stopped is int pid)
                {
                    SiloProcesses.Signal(pid, "CONT"); // the hung silo wakes up declared dead: it must stop, and nothing it sends may count
                    stopped = null;
                }
            }
        }
        ulong checksum = await run.ChecksumAsync();
        await client.StopAsync();
        var good = stepped.Where(x => !x.RolledBack).Select(x => x.Milliseconds).Order().ToArray();
        double P(double q) => good.Length == 0 ? 0 : good[Math.Min(good.Length - 1, (int)Math.Ceiling(good.Length * q) - 1)];
        int handOffs = stepped.Sum(x => x.HandOffs);
        double bytesPerTick = (double)stepped.Sum(x => x.BytesMoved) / Math.Max(1, stepped.Count(x => !x.RolledBack));
        if (json)
            CliJson.Write(console.Out, new
            {
                silos = run.Silos,
                regions = run.Regions.Count,
                bodies = scenario.Bodies,
                landblocks = scenario.Landblocks,
                ticks,
                checksum = $"{checksum:X16}",
                handOffs,
                handOffsPerTick = Math.Round((double)handOffs / Math.Max(1, stepped.Count(x => !x.RolledBack)), 2),
                tickP50Ms = Math.Round(P(0.5), 3),
                tickP99Ms = Math.Round(P(0.99), 3),
                bytesPerTick = Math.Round(bytesPerTick, 1),
                rollbacks = run.Rollbacks,
                ticksReplayed = run.TicksReplayed,
                startSeconds = Math.Round(startSeconds, 2),
            });
        else
            console.Out.WriteLine($"{scenario.Bodies:N0} bodies over {scenario.Landblocks} landblocks in {run.Regions.Count} regions on {run.Silos} silos: tick p50 {P(0.5):F2} ms, p99 {P(0.99):F2} ms, "
                + $"{handOffs:N0} hand-offs, {bytesPerTick:N0} bytes moved per tick, {run.Rollbacks} rollbacks ({run.TicksReplayed} ticks stepped again), checksum {checksum:X16}");
        return 0;
    }

    private static Command Silo(CliConsole console)
    {
        var redis = new Option<string?>("--redis") { Description = "HOST:PORT of the Redis holding the cluster's membership and checkpoints." };
        var primary = new Option<string?>("--primary") { Description = "HOST:PORT of the first silo's silo port, when there is no Redis (one machine only)." };
        var port = new Option<int>("--port") { Description = "Silo-to-silo port.", DefaultValueFactory = _ => 11111 };
        var gateway = new Option<int>("--gateway") { Description = "Client gateway port.", DefaultValueFactory = _ => 30000 };
        var advertise = new Option<string?>("--advertise") { Description = "The address other machines reach this silo at (default: loopback without --redis, else this host's first address)." };
        var clusterId = new Option<string>("--cluster-id") { Description = "The Orleans cluster id.", DefaultValueFactory = _ => "lintel" };
        var source = new Option<string>("--landblock") { Description = "The landblock whose terrain is cloned (as the client's).", DefaultValueFactory = _ => "0xA9B4" };
        var delay = new Option<int>("--delay-ms") { Description = "Fault test: receive every call this many milliseconds late.", DefaultValueFactory = _ => 0 };
        var world = WorldCommands.WorldOption();
        var cmd = new Command("silo", "Host regions of cluster runs: join the cluster at --redis (several machines) or --primary (this machine), until stopped (Ctrl+C or SIGTERM).")
        {
            redis, primary, port, gateway, advertise, clusterId, source, delay, world,
        };
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            string? redisAt = p.GetValue(redis), primaryAt = p.GetValue(primary);
            if (redisAt == null && primaryAt != null && primaryAt != "self") ParseEndpoint(primaryAt, "--primary");
            if (redisAt != null) ParseEndpoint(redisAt, "--redis");
            if ((redisAt == null) == (primaryAt == null)) throw new CliUsageException("give --redis HOST:PORT (a cluster of machines) or --primary HOST:PORT|self (silos of one machine)");
            int siloPort = p.GetValue(port), gatewayPort = p.GetValue(gateway), delayMs = p.GetValue(delay);
            if (siloPort < 1 || siloPort > 65535 || gatewayPort < 1 || gatewayPort > 65535 || siloPort == gatewayPort) throw new CliUsageException("--port and --gateway must be two different ports in [1, 65535]");
            if (delayMs < 0 || delayMs > 10_000) throw new CliUsageException("--delay-ms must be in [0, 10000]");
            var address = p.GetValue(advertise) is string a
                ? IPAddress.TryParse(a, out var parsed) ? parsed : throw new CliUsageException($"--advertise '{a}' is not an IP address")
                : redisAt == null ? IPAddress.Loopback : FirstAddress();
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var clusterWorld = LoadWorld(opened, p.GetValue(source)!);
            using var host = new HostBuilder().UseOrleans(silo =>
            {
                if (redisAt != null) silo.UseRedisClustering(o => o.ConfigurationOptions = StackExchange.Redis.ConfigurationOptions.Parse(redisAt));
                else
                {
                    var primaryEndpoint = primaryAt == "self" ? new IPEndPoint(IPAddress.Loopback, siloPort) : ParseEndpoint(primaryAt!, "--primary");
                    silo.UseDevelopmentClustering(primaryEndpoint);
                }
                silo.ConfigureEndpoints(address, siloPort, gatewayPort, listenOnAnyHostAddress: redisAt != null);
                silo.Configure<ClusterOptions>(o =>
                {
                    o.ClusterId = p.GetValue(clusterId)!;
                    o.ServiceId = ServiceId;
                });
                // A silo lost is declared dead within seconds (the defaults wait for half a minute).
                silo.Configure<ClusterMembershipOptions>(o =>
                {
                    o.ProbeTimeout = TimeSpan.FromSeconds(1);
                    o.NumMissedProbesLimit = 2;
                    o.NumVotesForDeathDeclaration = 1;
                    o.TableRefreshTimeout = TimeSpan.FromSeconds(2);
                });
                silo.AddLintelRegions(clusterWorld);
                if (redisAt != null) silo.AddLintelRedisCheckpoints(redisAt);
                else silo.AddLintelMemoryCheckpoints();
                if (delayMs > 0) silo.AddLintelLinkDelay(TimeSpan.FromMilliseconds(delayMs));
            }).Build();
            host.Start();
            console.Out.WriteLine($"silo ready on {address}:{siloPort} (gateway {gatewayPort})");
            console.Out.Flush();
            host.WaitForShutdown();
            return 0;
        }));
        return cmd;
    }

    private static ClusterWorld LoadWorld(OpenedWorld opened, string landblock)
    {
        uint lbId = CliIds.Parse(landblock, "--landblock");
        if (lbId > 0xFFFF) lbId >>= 16;
        Landblock lb = opened.Graph.GetLandblock((ushort)lbId) ?? throw new CliUsageException($"--landblock 0x{lbId:X4}: the world has no such landblock");
        return new ClusterWorld(lb, WalkCommands.BodyShapeFor(opened));
    }

    private static IPEndPoint ParseEndpoint(string text, string what)
    {
        int colon = text.LastIndexOf(':');
        if (colon <= 0 || !int.TryParse(text[(colon + 1)..], out int port) || port < 1 || port > 65535)
            throw new CliUsageException($"{what} '{text}': use HOST:PORT");
        var host = text[..colon];
        IPAddress? address;
        try
        {
            address = IPAddress.TryParse(host, out var ip) ? ip : Dns.GetHostAddresses(host).FirstOrDefault(a => a.AddressFamily == AddressFamily.InterNetwork);
        }
        catch (SocketException ex)
        {
            throw new CliUsageException($"{what} '{text}': {host} does not resolve ({ex.Message})");
        }
        if (address == null) throw new CliUsageException($"{what} '{text}': no IPv4 address for {host}");
        return new IPEndPoint(address, port);
    }

    private static IPAddress FirstAddress() =>
        Dns.GetHostAddresses(Dns.GetHostName()).FirstOrDefault(a => a.AddressFamily == AddressFamily.InterNetwork && !IPAddress.IsLoopback(a)) ?? IPAddress.Loopback;

    /// <summary>The silo processes `cluster run` starts on loopback: started one by one (each waits to say it is ready), stopped at the end.</summary>
    private sealed class SiloProcesses(CliConsole console, string worldDir, string landblock, string? redis, string clusterId) : IDisposable
    {
        private readonly List<(Process Process, int Gateway, int Port)> _silos = [];
        private int? _primaryPort;

        public IEnumerable<int> Gateways => _silos.Select(s => s.Gateway);

        public int Count => _silos.Count;

        public void Start(int delayMs)
        {
            int siloPort = FreePort(), gatewayPort = FreePort();
            var args = new List<string> { "cluster", "silo", "--port", siloPort.ToString(), "--gateway", gatewayPort.ToString(), "--world", worldDir, "--landblock", landblock, "--cluster-id", clusterId };
            if (redis != null) args.AddRange(["--redis", redis]);
            else args.AddRange(["--primary", _primaryPort is int pp ? $"127.0.0.1:{pp}" : "self"]);
            if (delayMs > 0) args.AddRange(["--delay-ms", delayMs.ToString()]);
            var psi = Self(args);
            psi.RedirectStandardOutput = true;
            psi.RedirectStandardError = true;
            var process = Process.Start(psi) ?? throw new IOException("could not start a silo process");
            _silos.Add((process, gatewayPort, siloPort));
            var errors = new System.Text.StringBuilder();
            process.ErrorDataReceived += (_, e) =>
            {
                if (e.Data != null) lock (errors) errors.AppendLine(e.Data);
            };
            process.BeginErrorReadLine();
            var ready = process.StandardOutput.ReadLineAsync();
            if (!ready.Wait(TimeSpan.FromSeconds(120)) || ready.Result?.StartsWith("silo ready", StringComparison.Ordinal) != true)
            {
                string why;
                lock (errors) why = errors.ToString().Trim();
                throw new IOException($"silo {_silos.Count} did not start: {(why.Length > 0 ? why : ready.IsCompleted ? ready.Result ?? "it exited" : "no answer in 120 s")}");
            }
            _ = process.StandardOutput.ReadToEndAsync(); // keep its pipe drained
            _primaryPort ??= siloPort;
            console.Error.WriteLine($"silo {_silos.Count} (pid {process.Id}) ready: silo port {siloPort}, gateway {gatewayPort}{(delayMs > 0 ? $", every call {delayMs} ms late" : "")}");
        }

        /// <summary>
        /// The launched silo to fault: the last one that runs regions (by its port in the silos' runtime identities,
        /// "S127.0.0.1:PORT:…"), never the first (which holds membership without Redis).
        /// </summary>
        private (Process Process, int Number) Victim(IEnumerable<string> busy)
        {
            for (int i = _silos.Count - 1; i > 0; i--)
                if (busy.Any(id => id.Contains($":{_silos[i].Port}:", StringComparison.Ordinal))) return (_silos[i].Process, i + 1);
            return (_silos[^1].Process, _silos.Count);
        }

        public void KillOne(CliConsole c, IEnumerable<string> busy)
        {
            var (process, number) = Victim(busy);
            c.Error.WriteLine($"killing silo {number} (pid {process.Id})");
            process.Kill();
        }

        public int StopOne(CliConsole c, IEnumerable<string> busy)
        {
            var (process, number) = Victim(busy);
            c.Error.WriteLine($"stopping silo {number} (pid {process.Id}, SIGSTOP): it hangs");
            Signal(process.Id, "STOP");
            return process.Id;
        }

        public static void Signal(int pid, string signal)
        {
            using var kill = Process.Start(new ProcessStartInfo("kill", ["-" + signal, pid.ToString()]) { RedirectStandardError = true }) ?? throw new IOException("could not run kill");
            kill.WaitForExit();
        }

        public void Dispose()
        {
            foreach (var (process, _, _) in _silos)
            {
                try
                {
                    if (!process.HasExited)
                    {
                        Signal(process.Id, "CONT");
                        process.Kill();
                        process.WaitForExit(10_000);
                    }
                }
                catch (InvalidOperationException)
                {
                    // it had exited
                }
                process.Dispose();
            }
        }

        private static ProcessStartInfo Self(List<string> args)
        {
            var exe = Environment.ProcessPath ?? throw new IOException("cannot tell which program this is, to start silos with it");
            if (Path.GetFileNameWithoutExtension(exe) == "dotnet") return new ProcessStartInfo(exe, [typeof(ClusterCommands).Assembly.Location, .. args]);
            return new ProcessStartInfo(exe, args);
        }

        private static int FreePort()
        {
            using var listener = new TcpListener(IPAddress.Loopback, 0);
            listener.Start();
            return ((IPEndPoint)listener.LocalEndpoint).Port;
        }
    }
}
