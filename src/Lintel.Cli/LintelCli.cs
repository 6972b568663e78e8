using System.CommandLine;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Textures;
using Lintel.Physics;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>The `lintel` command: builds the command tree and turns every known failure into one line and an exit code.</summary>
public static class LintelCli
{
    /// <summary>Exit code for a bad file, bad id or failed check.</summary>
    public const int Failure = 1;

    /// <summary>Exit code for wrong arguments.</summary>
    public const int Usage = 2;

    public static int Run(string[] args, TextWriter output, TextWriter error)
    {
        var root = new RootCommand("Lintel: the Asheron's Call cell system — dat files, cells, physics and portal visibility.");
        var console = new CliConsole(output, error);
        root.Subcommands.Add(DemoCommand.Create(console));
        root.Subcommands.Add(DatCommands.Create(console));
        foreach (var c in WorldCommands.Create(console)) root.Subcommands.Add(c);
        root.Subcommands.Add(WalkCommands.Walk(console));
        root.Subcommands.Add(SoakCommand.Create(console));
        root.Subcommands.Add(SweepCommands.Camera(console));
        root.Subcommands.Add(SweepCommands.Shoot(console));
        root.Subcommands.Add(ViewCommands.PView(console));
        root.Subcommands.Add(ViewCommands.Render(console));
        root.Subcommands.Add(PvsCommands.Pvs(console));
        root.Subcommands.Add(PvsCommands.Import(console));
        root.Subcommands.Add(ServeCommand.Create(console));
        root.Subcommands.Add(ExportCommands.Create(console));
        var bench = new Command("bench", "Measure Lintel's hot paths on this machine and world.");
        bench.Subcommands.Add(WalkCommands.BenchWalk(console));
        bench.Subcommands.Add(WalkCommands.BenchCrowd(console));
        bench.Subcommands.Add(ViewCommands.BenchPView(console));
        bench.Subcommands.Add(StreamBench.Create(console));
        root.Subcommands.Add(bench);
        root.Subcommands.Add(ClusterCommands.Create(console));
        var parse = root.Parse(args);
        if (parse.Errors.Count > 0)
        {
            foreach (var e in parse.Errors) error.WriteLine($"lintel: {e.Message}");
            error.WriteLine("Run 'lintel --help' for usage.");
            return Usage;
        }
        return parse.Invoke(new InvocationConfiguration { Output = output, Error = error, EnableDefaultExceptionHandler = false });
    }

    /// <summary>Runs a command body, mapping the errors a user can cause to a one-line message.</summary>
    internal static int Guard(CliConsole console, Func<int> body)
    {
        try
        {
            return body();
        }
        catch (CliUsageException ex)
        {
            console.Error.WriteLine($"lintel: {ex.Message}");
            return Usage;
        }
        catch (Exception ex) when (ex is DatFormatException or DatEntryNotFoundException or TextureDecodeException
            or WorldDataException or PlacementException or IOException or UnauthorizedAccessException or InvalidDataException)
        {
            console.Error.WriteLine($"lintel: {ex.Message}");
            return Failure;
        }
    }
}

/// <summary>Where a command writes: stdout for results, stderr for messages and progress.</summary>
internal sealed record CliConsole(TextWriter Out, TextWriter Error);

/// <summary>A command-line argument that parsed but makes no sense (bad id, bad range, missing value).</summary>
internal sealed class CliUsageException(string message) : Exception(message);
