// Walks a body from one named place of a world's manifest.json to another, printing each cell change, then renders
// what the body sees at the end into a PNG: PView rooted at the eye's cell, which a ViewerCamera carries every tick
// from the body's cell up to the eye (not the body's cell: the eye can be past a doorway the feet have not crossed).
// Usage: WalkAndRender <world folder> <from place> <to place> <out.png>
using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Scenarios;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;

if (args.Length != 4)
{
    Console.Error.WriteLine("usage: WalkAndRender <world folder> <from place> <to place> <out.png>");
    return 2;
}
try
{
    using var source = DatWorldSource.Open(args[0]);
    var graph = new CellGraph(source);
    var manifest = WorldManifest.TryLoadFrom(args[0]) ?? throw new WorldDataException($"{args[0]} has no {WorldManifest.FileName}");
    var from = graph.ResolvePlace(manifest, args[1]);
    var to = graph.ResolvePlace(manifest, args[2]);

    var body = new PhysicsBody(graph, BodyShape.FromSetup(source.Portal.ReadRecord<Setup>(manifest.BodySetup)));
    int tick = 0;
    body.CellChanged += (_, e) => Console.WriteLine($"tick {tick,5}: {e.OldCell} → {e.NewCell}");
    body.Place(from.Position);

    var eye = new ViewerCamera(graph);
    var eyeOffset = new Vector3(0, 0, 1.6f);
    eye.UpdateFirstPerson(body, eyeOffset);
    var route = new RouteFollower(RoutePlanner.Route(graph, body.Position, to.Position.Cell, to.Position.Origin), body.Position.Cell);
    var heading = Vector3.UnitY;
    for (; tick < 30 * 120 && route.TryNextVelocity(body, 3, out var walk); tick++)
    {
        if (walk.LengthSquared() > 0) heading = Vector3.Normalize(walk);
        body.Tick(1.0 / 30, walk);
        eye.UpdateFirstPerson(body, eyeOffset); // the eye's cell, carried from the body's every tick
    }
    Console.WriteLine(route.Arrived ? $"arrived in {body.CellId} after {tick} ticks" : $"stopped in {body.CellId} after {tick} ticks");

    float yaw = MathF.Atan2(heading.X, heading.Y) * 180 / MathF.PI;
    var camera = new Camera(eye.Position.Cell.Landblock, eye.Position.Origin, yaw, 0, 70, 4 / 3f);
    var plan = new PView(graph).BuildFrame(camera, eye.CellId);
    var frame = new FrameRenderer(graph, new DatAssetSource(source.Records)).Render(plan, 640, 480);
    PngFile.Write(args[3], frame.Color);
    Console.WriteLine($"eye in {eye.CellId}: {plan.VisibleCells.Count()} cells visible, landscape {(plan.LandscapeDrawn ? "drawn" : "not drawn")}; wrote {args[3]}");
    return 0;
}
catch (Exception e) when (e is Lintel.Dat.DatFormatException or WorldDataException or PlacementException or IOException)
{
    Console.Error.WriteLine($"WalkAndRender: {e.Message}");
    return 1;
}
