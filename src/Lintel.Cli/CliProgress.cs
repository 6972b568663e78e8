using Spectre.Console;

namespace Lintel.Cli;

/// <summary>A progress bar on stderr while long work runs, when stderr is a terminal; plain runs otherwise.</summary>
internal static class CliProgress
{
    /// <summary>Whether a bar would show: stderr is the process's own terminal, not redirected or captured.</summary>
    public static bool Available(CliConsole console) => !Console.IsErrorRedirected && ReferenceEquals(console.Error, Console.Error);

    /// <summary>Runs <paramref name="work"/>, feeding its (done, total) reports to a bar labelled <paramref name="label"/> when <paramref name="show"/>.</summary>
    public static T Run<T>(CliConsole console, bool show, string label, Func<IProgress<(int Done, int Total)>?, T> work)
    {
        if (!show || !Available(console)) return work(null);
        T result = default!;
        var ansi = AnsiConsole.Create(new AnsiConsoleSettings { Out = new AnsiConsoleOutput(Console.Error) });
        ansi.Progress().Start(ctx =>
        {
            var task = ctx.AddTask(label);
            result = work(new Progress<(int Done, int Total)>(x =>
            {
                task.MaxValue = Math.Max(1, x.Total);
                task.Value = x.Done;
            }));
            task.Value = task.MaxValue;
        });
        return result;
    }
}
