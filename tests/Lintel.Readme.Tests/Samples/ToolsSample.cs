using Lintel.Tools.Checks;
using Lintel.Tools.Survey;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Tools/README.md.</summary>
internal static class ToolsSample
{
    public static int Run(string worldDirectory)
    {
        // README:begin
        var findings = WorldChecker.Check(worldDirectory); // leaf BSP roots, dangling ids, portals that disagree, …
        foreach (var f in findings)
            Console.WriteLine($"0x{f.RecordId:X8} {f.Kind}: {f.Message}");
        Console.WriteLine($"{findings.Count} findings");

        using var source = DatWorldSource.Open(worldDirectory);
        var census = WorldCensus.Take(source);              // every landblock's records, read straight from the dat
        Console.WriteLine($"{census.Landblocks} landblocks, {census.EnvCells} EnvCells");
        // README:end
        return findings.Count;
    }
}
