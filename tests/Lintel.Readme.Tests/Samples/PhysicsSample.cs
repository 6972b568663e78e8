using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Physics/README.md.</summary>
internal static class PhysicsSample
{
    public static CellId Run(string worldDirectory)
    {
        // README:begin
        using var source = DatWorldSource.Open(worldDirectory);
        var graph = new CellGraph(source);
        var human = source.Records.Get<Setup>(0x02000001);
        var body = new PhysicsBody(graph, BodyShape.FromSetup(human));
        body.CellChanged += (_, e) => Console.WriteLine($"{e.OldCell} → {e.NewCell} at {e.Position.Origin}");

        body.Place(new Position(new CellId(0xA9B4000C), new Vector3(30, 93.7f, 26.7f))); // the street, at the cottage door
        for (int tick = 0; tick < 90; tick++)
            body.Tick(1.0 / 30, new Vector3(0, 2.5f, 0)); // walk north at 2.5 m/s, 30 ticks a second
        Console.WriteLine($"now in {body.CellId}, on the ground: {body.OnWalkable}");
        // README:end
        return body.CellId;
    }
}
