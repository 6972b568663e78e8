using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.World/README.md.</summary>
internal static class WorldSample
{
    public static void Run(string worldDirectory)
    {
        // README:begin
        using var source = DatWorldSource.Open(worldDirectory); // client_cell_1.dat + client_portal.dat
        var graph = new CellGraph(source);                       // loads landblocks on demand, within a memory budget
        var vestibule = graph.GetEnvCell(new CellId(0xA9B40100))!;
        foreach (var portal in vestibule.Portals)
            Console.WriteLine(portal.ExitsToOutside ? "exit to the outside" : $"portal to {portal.OtherCell}");
        Console.WriteLine($"stab list: {string.Join(", ", vestibule.StabList)}; seen outside: {vestibule.SeenOutside}");
        var foot = new System.Numerics.Vector3(30, 97.75f, 27.2f);
        Console.WriteLine($"(30, 97.75, 27.2) is in the vestibule: {vestibule.PointInCell(foot)}");

        var world = WorldManifest.TryLoadFrom(worldDirectory);   // manifest.json: named places, views and scenarios
        if (world != null)
        {
            var door = graph.ResolvePlace(world, "street.cottage-door"); // a WorldDataException if the world lacks it
            Console.WriteLine($"{door.Name}: {door.Cell} at {door.Position.Origin}");
        }
        // README:end
    }
}
