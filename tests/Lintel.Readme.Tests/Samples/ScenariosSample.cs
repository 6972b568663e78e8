using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Scenarios/README.md.</summary>
internal static class ScenariosSample
{
    public static WalkResult Run(string worldDirectory, string scenarioJson)
    {
        // README:begin
        using var source = DatWorldSource.Open(worldDirectory);
        var graph = new CellGraph(source);
        var manifest = WorldManifest.TryLoadFrom(worldDirectory); // named places, for "startPlace" and "toPlace"
        var shape = BodyShape.FromSetup(source.Records.Get<Setup>(0x02000001));

        var scenario = WalkScenario.Parse(scenarioJson, "cottage-in.json");
        var result = new WalkRunner(graph, manifest, shape).Run(scenario, MembershipMode.Swept);
        foreach (var change in result.CellChanges)
            Console.WriteLine($"tick {change.Tick}: {change.From} → {change.To}");
        Console.WriteLine($"{result.Ticks} ticks, {result.SpuriousChanges} spurious changes, deepest {result.MaxPenetration * 1000:0.0} mm");
        // README:end
        return result;
    }
}
