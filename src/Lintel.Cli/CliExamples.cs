using System.CommandLine;
using System.Text;

namespace Lintel.Cli;

/// <summary>
/// Examples in a command's help: kept in the description itself, under an "Examples:" line, so `--help` shows them with
/// no custom help layout and the tests read back exactly what a user sees (each must parse as that command).
/// </summary>
internal static class CliExamples
{
    private const string Heading = "Examples:";

    /// <summary>Adds example command lines (each starting `lintel`) to the command's help.</summary>
    public static T WithExamples<T>(this T command, params string[] examples) where T : Command
    {
        command.Description = $"{command.Description}\n\n{Heading}\n{string.Join("\n", examples.Select(e => "  " + e))}";
        return command;
    }

    /// <summary>The examples in a command's help, in order.</summary>
    public static IReadOnlyList<string> Of(Command command)
    {
        var text = command.Description ?? "";
        var at = text.IndexOf("\n" + Heading + "\n", StringComparison.Ordinal);
        if (at < 0) return [];
        return text[(at + Heading.Length + 2)..].Split('\n').Select(l => l.Trim()).Where(l => l.Length > 0).ToList();
    }

    /// <summary>An example split into arguments as a POSIX shell would: spaces separate, single or double quotes group.</summary>
    public static string[] Split(string line)
    {
        var args = new List<string>();
        var current = new StringBuilder();
        bool inArg = false;
        char quote = '\0';
        foreach (var c in line)
        {
            if (quote != '\0')
            {
                if (c == quote) quote = '\0';
                else current.Append(c);
            }
            else if (c is '\'' or '"')
            {
                quote = c;
                inArg = true;
            }
            else if (c == ' ')
            {
                if (inArg) args.Add(current.ToString());
                current.Clear();
                inArg = false;
            }
            else
            {
                current.Append(c);
                inArg = true;
            }
        }
        if (inArg) args.Add(current.ToString());
        return [.. args];
    }
}
