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
        var parse = Parse(args, new CliConsole(output, error));
        if (parse == null) return Usage;
        return parse.Invoke(new InvocationConfiguration { Output = output, Error = error, EnableDefaultExceptionHandler = false });
    }

    /// <summary>
    /// Parses and validates a command line without running it: every option's range and every text option's form are
    /// checked here. Null (and one line on the console's error writer) when it is wrong.
    /// </summary>
    internal static ParseResult? Parse(string[] args, CliConsole console)
    {
        var parse = Build(console).Parse(args);
        if (parse.Errors.Count == 0) return parse;
        // One line, whatever went wrong: the first error (the rest usually follow from it), and where help is.
        var more = parse.Errors.Count > 1 ? $" (and {parse.Errors.Count - 1} more)" : "";
        console.Error.WriteLine($"lintel: {OneLine(parse.Errors[0].Message)}{more}; see lintel --help");
        return null;
    }

    /// <summary>The whole command tree, writing to <paramref name="console"/> (the tests walk it to try every option).</summary>
    internal static RootCommand Build(CliConsole console)
    {
        var root = new RootCommand("Lintel: the Asheron's Call cell system — dat files, cells, physics and portal visibility.");
        root.WithExamples("lintel demo", "lintel walk --scenario cottage-door", "lintel pview --view cottage-door-from-street");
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
        bench.WithExamples("lintel bench walk", "lintel bench crowd --bodies 1000");
        bench.Subcommands.Add(WalkCommands.BenchWalk(console));
        bench.Subcommands.Add(WalkCommands.BenchCrowd(console));
        bench.Subcommands.Add(ViewCommands.BenchPView(console));
        bench.Subcommands.Add(StreamBench.Create(console));
        bench.Subcommands.Add(DatBench.Create(console));
        root.Subcommands.Add(bench);
        root.Subcommands.Add(ClusterCommands.Create(console));
        return root;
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
            console.Error.WriteLine($"lintel: {OneLine(ex.Message)}");
            return Usage;
        }
        catch (DatLockedException ex)
        {
            console.Error.WriteLine($"lintel: {OneLine(ex.Message)} (--wait SECONDS waits longer)");
            return Failure;
        }
        catch (Exception ex) when (ex is DatFormatException or DatEntryNotFoundException or TextureDecodeException
            or WorldDataException or PlacementException or IOException or UnauthorizedAccessException or InvalidDataException)
        {
            console.Error.WriteLine($"lintel: {OneLine(ex.Message)}");
            return Failure;
        }
    }

    /// <summary>A message as one line of at most a few hundred characters (a parser error may repeat a huge argument).</summary>
    internal static string OneLine(string message)
    {
        var line = message.ReplaceLineEndings(" ");
        return line.Length <= 600 ? line : line[..600] + "…";
    }
}

/// <summary>Where a command writes: stdout for results, stderr for messages and progress.</summary>
internal sealed record CliConsole(TextWriter Out, TextWriter Error);

/// <summary>A command-line argument that parsed but makes no sense (bad id, bad range, missing value).</summary>
internal sealed class CliUsageException(string message) : Exception(message);
