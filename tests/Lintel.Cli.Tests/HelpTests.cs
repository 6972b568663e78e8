using System.CommandLine;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 26, item 6: the help a user reads. The command tree is walked (so a new command is covered by itself): every
/// command that runs has at least one example in its help, each example is a command line of that very command that
/// parses with no error, and every option and argument of every command has a description.
/// </summary>
public class HelpTests(ITestOutputHelper output)
{
    private static IEnumerable<(string Path, Command Command)> All(Command c, string path)
    {
        yield return (path, c);
        foreach (var sub in c.Subcommands)
            foreach (var x in All(sub, path.Length == 0 ? sub.Name : $"{path} {sub.Name}"))
                yield return x;
    }

    private static string PathOf(System.CommandLine.Parsing.CommandResult r) =>
        r.Parent is System.CommandLine.Parsing.CommandResult parent ? $"{PathOf(parent)} {r.Command.Name}".TrimStart() : "";

    private static RootCommand Tree() => LintelCli.Build(new CliConsole(TextWriter.Null, TextWriter.Null));

    [Fact]
    public void EveryCommandHasAnExampleOfItself()
    {
        var missing = All(Tree(), "").Where(c => CliExamples.Of(c.Command).Count == 0).Select(c => c.Path.Length == 0 ? "lintel" : c.Path).ToList();
        Assert.True(missing.Count == 0, "commands without an example: " + string.Join(", ", missing));
        foreach (var (path, command) in All(Tree(), ""))
            foreach (var example in CliExamples.Of(command))
                Assert.True(example.StartsWith($"lintel {path}".TrimEnd(), StringComparison.Ordinal), $"`{example}` is in the help of `{path}` but runs another command");
    }

    [Fact]
    public void EveryExampleParses()
    {
        int n = 0;
        foreach (var (path, command) in All(Tree(), ""))
            foreach (var example in CliExamples.Of(command))
            {
                var error = new StringWriter();
                var parse = LintelCli.Parse(CliExamples.Split(example)[1..], new CliConsole(TextWriter.Null, error));
                Assert.True(parse != null, $"the example `{example}` of `{path}` does not parse: {error}");
                // A command that runs shows itself; a group (or the root) shows one of its commands.
                var ran = PathOf(parse!.CommandResult);
                Assert.True(All(command, path).Any(c => c.Command.Action != null && c.Path == ran), $"the example `{example}` of `{path}` runs `{ran}`");
                n++;
            }
        output.WriteLine($"{n} examples parsed");
        Assert.True(n >= 30, $"only {n} examples");
    }

    [Fact]
    public void EveryOptionAndArgumentIsDescribed()
    {
        var missing = new List<string>();
        foreach (var (path, command) in All(Tree(), ""))
        {
            if (string.IsNullOrWhiteSpace(command.Description)) missing.Add($"`{path}` itself");
            foreach (var o in command.Options)
                if (string.IsNullOrWhiteSpace(o.Description)) missing.Add($"`{path}` option {o.Name}");
            foreach (var a in command.Arguments)
                if (string.IsNullOrWhiteSpace(a.Description)) missing.Add($"`{path}` argument {a.Name}");
        }
        Assert.True(missing.Count == 0, "undescribed: " + string.Join(", ", missing));
    }

    [Fact]
    public void HelpPrintsTheExamples()
    {
        var stdout = new StringWriter();
        Assert.Equal(0, LintelCli.Run(["pview", "--help"], stdout, TextWriter.Null));
        var text = stdout.ToString();
        Assert.Contains("Examples:", text);
        foreach (var example in CliExamples.Of(All(Tree(), "").Single(c => c.Path == "pview").Command))
            Assert.Contains(example, text);
    }

    /// <summary>Pairs a command used to ignore silently; each is one line on stderr naming both, and exit 2.</summary>
    [Theory]
    [InlineData("--view and --cell", "pview", "--view", "cottage-door-from-street", "--cell", "0xA9B40100")]
    [InlineData("--view and --eye", "pview", "--view", "cottage-door-from-street", "--eye", "30,98,28")]
    [InlineData("--view and --yaw", "render", "--view", "cellar-up-stairs", "--yaw", "90", "--out", "x.png")]
    [InlineData("--view and --pitch", "render", "--view", "cellar-up-stairs", "--pitch", "10", "--out", "x.png")]
    [InlineData("--list and --view", "pview", "--list", "--view", "cottage-door-from-street")]
    [InlineData("--list and --cell", "render", "--list", "--cell", "0xA9B40100", "--out", "x.png")]
    [InlineData("--list and --scenario", "walk", "--list", "--scenario", "cottage-door")]
    [InlineData("--list and --replay", "walk", "--list", "--replay", "x.jsonl")]
    [InlineData("--replay and --scenario", "walk", "--replay", "x.jsonl", "--scenario", "cottage-door")]
    [InlineData("--replay and --mode", "walk", "--replay", "x.jsonl", "--mode", "static")]
    [InlineData("--replay and --record", "walk", "--record", "y.jsonl", "--replay", "x.jsonl")]
    [InlineData("--scenario and --from", "walk", "--scenario", "cottage-door", "--from", "0xA9B4000C:30,93.7,26.705", "--to", "30,102,26.705")]
    [InlineData("--scenario and --speed", "walk", "--scenario", "cottage-door", "--speed", "2")]
    [InlineData("--cold and --seconds", "bench", "walk", "--cold", "--seconds", "2")]
    [InlineData("--check and --write", "pvs", "--check", "--write")]
    [InlineData("--redis and --primary", "cluster", "silo", "--redis", "127.0.0.1:6379", "--primary", "self")]
    [InlineData("--landblock and --cell", "export", "gltf", "--landblock", "0xA9B4", "--cell", "0xA9B40100", "--out", "x.glb")]
    [InlineData("--landblock and --building", "export", "gltf", "--building", "0xA9B4:0", "--landblock", "0xA9B4", "--out", "x.glb")]
    [InlineData("--cell and --building", "export", "gltf", "--cell", "0xA9B40100", "--building", "0xA9B4:0", "--out", "x.glb")]
    public void ConflictingOptionsAreOneLine(string named, params string[] args)
    {
        var stdout = new StringWriter();
        var stderr = new StringWriter();
        // The world does not exist: a command that got past parsing would fail differently (exit 1, another message).
        Assert.Equal(LintelCli.Usage, LintelCli.Run([.. args, "--world", "/nonexistent-lintel"], stdout, stderr));
        var lines = stderr.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Single(lines);
        Assert.Contains($"{named} cannot be used together", lines[0]);
        Assert.Equal("", stdout.ToString());
    }

    /// <summary>What may go together still does.</summary>
    [Theory]
    [InlineData("pview", "--view", "cottage-door-from-street", "--fov", "90")]
    [InlineData("pview", "--cell", "0xA9B40100", "--eye", "30,98,28", "--yaw", "180", "--pitch", "-10")]
    [InlineData("walk", "--from", "0xA9B4000C:30,93.7,26.705", "--to", "30,102,26.705", "--speed", "2", "--mode", "static", "--record", "x.jsonl")]
    [InlineData("walk", "--scenario", "cottage-door", "--mode", "static", "--record", "x.jsonl")]
    public void CompatibleOptionsParse(params string[] args)
    {
        var error = new StringWriter();
        Assert.NotNull(LintelCli.Parse(args, new CliConsole(TextWriter.Null, error)));
        Assert.Equal("", error.ToString());
    }
}
