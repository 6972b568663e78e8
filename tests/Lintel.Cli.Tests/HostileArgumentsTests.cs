using System.CommandLine;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 24, item 4: every command of the tree (walked, so a new one is covered by itself) is run with hostile values
/// for each of its options and arguments in turn — NaN, ±∞, 1e39, −1, 0, huge, empty, the wrong type — with the rest of
/// its arguments set so it fails fast (a world that does not exist, a file that does not exist). Each run must end with
/// exit 1 or 2 and exactly one `lintel:` line on stderr, never an exception; a number that is not finite or not a
/// number at all is always exit 2.
/// </summary>
public class HostileArgumentsTests(ITestOutputHelper output)
{
    private static readonly string Huge = new('9', 100_000);

    /// <summary>What a numeric option can never accept.</summary>
    private static readonly string[] NeverNumbers = ["NaN", "nan", "Infinity", "-Infinity", "∞", "1e39", "-1e39", "1e300", Huge, "", "abc", "0x10"];

    /// <summary>What may or may not be in a numeric option's range: each must still be one line.</summary>
    private static readonly string[] MaybeNumbers = ["-1", "0", "99999999999", "-99999999999", "1.5", "2147483648", "1E2"];

    /// <summary>For options naming files and folders: nothing that could name a real place to write to.</summary>
    private static readonly string[] HostilePaths = ["", "a\0b", "/dev/null/x", "/dev/null/" + new string('p', 5000), "/nonexistent-lintel/\u0001\u0002", "NaN\n"];

    /// <summary>For other text options (ids, vectors, sizes, names).</summary>
    private static readonly string[] HostileText = ["NaN", "Infinity", "1e39", "-1", "0", Huge, "", "a\0b", "NaN,NaN,NaN", "1e39,0,0", "1,2", "1,2,3,4", "0x", "-", "x", "0xFFFFFFFFFF", ":", "1:2:3"];

    private static readonly HashSet<string> PathOptions = ["--out", "--world", "--captures", "--record", "--replay", "--palette-dat", "file", "dir"];

    /// <summary>A value for each required argument or option that lets the command parse and then fail fast.</summary>
    private static string Benign(string command, string name) => (command, name) switch
    {
        (_, "file") => "/nonexistent-lintel/x.dat",
        (_, "dir") => "/nonexistent-lintel",
        (_, "id") => "0x01000001",
        (_, "x" or "y" or "z") => "1",
        ("put", "--from") => "/nonexistent-lintel/p.bin",
        (_, "--from" or "--head" or "--eye" or "--velocity") => "1,2,3",
        (_, "--out") => "/dev/null/out",
        (_, "--cell") => "0xA9B40100",
        (_, "--landblock") => "0xA9B4",
        (_, "--landblocks" or "--body-ticks") => "1",
        _ => throw new InvalidOperationException($"{command}: no benign value for required {name}"),
    };

    private static IEnumerable<(string Path, Command Command)> Leaves(Command c, string path)
    {
        if (c.Action != null) yield return (path, c);
        foreach (var sub in c.Subcommands)
            foreach (var leaf in Leaves(sub, path.Length == 0 ? sub.Name : $"{path} {sub.Name}"))
                yield return leaf;
    }

    private static bool IsHelpOrVersion(Option o) => o.Name is "--help" or "-h" or "--version" || o.Aliases.Contains("--help");

    private static bool IsNumber(Type t)
    {
        t = Nullable.GetUnderlyingType(t) ?? t;
        return t == typeof(float) || t == typeof(double) || t == typeof(int) || t == typeof(long) || t == typeof(ulong) || t == typeof(uint);
    }

    [Fact]
    public void EveryOptionOfEveryCommandGivesOneLineAndExitOneOrTwoForHostileValues()
    {
        var root = LintelCli.Build(new CliConsole(TextWriter.Null, TextWriter.Null));
        var leaves = Leaves(root, "").Where(l => l.Path.Length > 0).ToList();
        Assert.True(leaves.Count >= 29, $"only {leaves.Count} commands found");
        int runs = 0;
        var failures = new List<string>();
        foreach (var (path, cmd) in leaves)
        {
            var words = path.Split(' ');
            var options = cmd.Options.Where(o => !IsHelpOrVersion(o)).ToList();
            // The base: required arguments and options filled, the world pointed at nothing.
            var required = new List<(string Name, string[] Tokens)>();
            foreach (var a in cmd.Arguments) required.Add((a.Name, [Benign(words[^1], a.Name)]));
            foreach (var o in options.Where(o => o.Required)) required.Add((o.Name, [o.Name, Benign(words[^1], o.Name)]));
            if (options.Any(o => o.Name == "--world")) required.Add(("--world", ["--world", "/nonexistent-lintel/world"]));
            if (options.Any(o => o.Name == "--out" && !o.Required)) required.Add(("--out", ["--out", "/dev/null/out"])); // never the default folder

            IEnumerable<(string Name, Type Type, bool IsArgument)> symbols =
                options.Select(o => (o.Name, o.ValueType, false)).Concat(cmd.Arguments.Select(a => (a.Name, a.ValueType, true)));
            foreach (var (name, type, isArgument) in symbols)
            {
                if (type == typeof(bool)) continue; // flags take no value: a value after one is an unknown argument, tried below
                bool number = IsNumber(type);
                var values = number ? NeverNumbers.Concat(MaybeNumbers) : PathOptions.Contains(name) ? HostilePaths : HostileText;
                foreach (var value in values)
                {
                    var args = new List<string>(words);
                    foreach (var (n, tokens) in required)
                        if (n != name) args.AddRange(tokens);
                    if (isArgument)
                    {
                        // Arguments are positional: rebuild them in order with this one hostile.
                        args = [.. words];
                        foreach (var a in cmd.Arguments) args.Add(a.Name == name ? value : Benign(words[^1], a.Name));
                        foreach (var (n, tokens) in required)
                            if (!cmd.Arguments.Any(a => a.Name == n)) args.AddRange(tokens);
                    }
                    else args.AddRange([name, value]);
                    runs++;
                    var problem = Check(args, mustBeUsage: number && NeverNumbers.Contains(value));
                    if (problem != null) failures.Add(problem);
                }
            }
            // A flag given a value, and a stray argument.
            foreach (var extra in new[] { new[] { "--json", "NaN" }, ["stray-argument"] })
            {
                var args = new List<string>(words);
                foreach (var (_, tokens) in required) args.AddRange(tokens);
                if (extra[0] == "--json" && !options.Any(o => o.Name == "--json")) continue;
                args.AddRange(extra);
                runs++;
                if (Check(args, mustBeUsage: true) is { } problem) failures.Add(problem);
            }
        }
        output.WriteLine($"{runs} runs over {leaves.Count} commands");
        Assert.True(failures.Count == 0, $"{failures.Count} of {runs} runs failed:\n" + string.Join("\n", failures.Take(40)));
    }

    /// <summary>Null when the run ended as it must; else what went wrong.</summary>
    private static string? Check(List<string> args, bool mustBeUsage)
    {
        var shown = string.Join(" ", args.Select(a => a.Length > 40 ? a[..40] + "…" : a).Select(a => a.Replace("\0", "\\0", StringComparison.Ordinal)));
        var o = new StringWriter();
        var e = new StringWriter();
        int code;
        try
        {
            var run = Task.Run(() => LintelCli.Run([.. args], o, e));
            if (!run.Wait(TimeSpan.FromSeconds(60))) return $"{shown}: still running after 60 s";
            code = run.Result;
        }
        catch (AggregateException ex)
        {
            return $"{shown}: threw {ex.InnerException!.GetType().Name}: {ex.InnerException.Message.Split('\n')[0]}";
        }
        var lines = e.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        if (code is not (1 or 2)) return $"{shown}: exit {code}";
        if (mustBeUsage && code != 2) return $"{shown}: exit {code}, expected 2: {lines.FirstOrDefault()}";
        if (lines.Length != 1) return $"{shown}: {lines.Length} lines on stderr: {string.Join(" | ", lines.Take(3))}";
        if (!lines[0].StartsWith("lintel: ", StringComparison.Ordinal)) return $"{shown}: {lines[0]}";
        if (lines[0].Contains("   at ", StringComparison.Ordinal)) return $"{shown}: a stack trace";
        if (lines[0].Length > 1000) return $"{shown}: a line of {lines[0].Length} characters";
        return null;
    }
}
