using System.Diagnostics;

namespace Lintel.Cli.Tests;

/// <summary>Starts the built `lintel` as a separate process (for tests that kill it).</summary>
internal static class LintelProcess
{
    /// <summary>
    /// The apphost beside the tests when there is one (it carries the runtime in a self-contained net8.0 build),
    /// else `dotnet lintel.dll`.
    /// </summary>
    public static ProcessStartInfo StartInfo(params string[] args)
    {
        var apphost = Path.Combine(AppContext.BaseDirectory, OperatingSystem.IsWindows() ? "lintel.exe" : "lintel");
        var psi = File.Exists(apphost)
            ? new ProcessStartInfo(apphost, args)
            : new ProcessStartInfo(Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet", [Path.Combine(AppContext.BaseDirectory, "lintel.dll"), .. args]);
        psi.RedirectStandardOutput = true;
        psi.RedirectStandardError = true;
        return psi;
    }
}
