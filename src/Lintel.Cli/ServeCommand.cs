using System.CommandLine;
using System.Runtime.InteropServices;
using Lintel.Viewer;

namespace Lintel.Cli;

/// <summary>`lintel serve`: the interactive viewer (Lintel.Viewer) on this machine's loopback, or on the network with a token.</summary>
internal static class ServeCommand
{
    public static Command Create(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var port = new Option<int>("--port") { Description = "TCP port, 0..65535 (0 picks a free one).", DefaultValueFactory = _ => 5170 }.Within(0, 65535);
        var open = new Option<bool>("--open-to-network") { Description = "Listen on every interface, not only 127.0.0.1; every request then needs the token printed at start-up." };
        var place = new Option<string?>("--place") { Description = "Where new sessions start (a place of the manifest)." };
        var cmd = new Command("serve", "Walk through the world in a browser: serves the WebGL2 viewer and a WebSocket per session; the server steps every body and runs PView from its physics cell each frame.") { world, port, open, place };
        cmd.WithExamples("lintel serve", "lintel serve --port 8080 --place cottage.main", "lintel serve --world ./holtburg --open-to-network --port 0");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            int n = p.GetValue(port);
            var dir = p.GetValue(world) ?? SampleWorldCache.GetOrBuild(console);
            using var viewerWorld = ViewerWorld.Open(dir);
            if (p.GetValue(place) is string name && viewerWorld.Manifest?.FindPlace(name) == null)
                throw new CliUsageException($"--place {CliRules.Quote(name)} is not a place of this world");
            var server = new ViewerServer(viewerWorld, new ViewerOptions
            {
                Port = n,
                OpenToNetwork = p.GetValue(open),
                StartPlace = p.GetValue(place),
                Log = line =>
            {
                lock (console.Error) console.Error.WriteLine(line); // Kestrel's threads may refuse two at once
            }
            });
            try
            {
                var url = server.StartAsync().GetAwaiter().GetResult();
                console.Out.WriteLine(url);
                console.Out.Flush();
                console.Error.WriteLine($"lintel serve: {viewerWorld.Directory}, {viewerWorld.Landblocks.Count} landblocks, {viewerWorld.EnvCellCount} cells; {(server.Token != null ? "open to the network, token required" : "loopback only")}; Ctrl+C stops");
                using var stop = new ManualResetEventSlim();
                ConsoleCancelEventHandler onCancel = (_, e) =>
                {
                    e.Cancel = true;
                    stop.Set();
                };
                Console.CancelKeyPress += onCancel;
                using var term = PosixSignalRegistration.Create(PosixSignal.SIGTERM, c =>
                {
                    c.Cancel = true;
                    stop.Set();
                });
                stop.Wait();
                Console.CancelKeyPress -= onCancel;
            }
            finally
            {
                server.DisposeAsync().AsTask().GetAwaiter().GetResult();
            }
            return 0;
        }));
        return cmd;
    }
}
