// Program.cs of a console app (net8.0 or net10.0) with the packages Lintel.Physics and Lintel.Visibility.
// Run it on a world folder: dotnet run -- <world>   (the sample world: lintel world build --out <world>)
using System.Numerics;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;

string folder = args.Length == 1 ? args[0] : throw new ArgumentException("usage: <world folder>");
using var source = DatWorldSource.Open(folder);          // client_cell_1.dat + client_portal.dat: dispose it last
var graph = new CellGraph(source);                        // the one cell graph physics and rendering share
var world = WorldManifest.TryLoadFrom(folder)             // manifest.json: the world's named places and views
    ?? throw new WorldDataException($"{folder} has no {WorldManifest.FileName}");

// The world's walking body (retail's human, Setup 0x02000001), placed at a named place: the street at the cottage door.
var human = BodyShape.FromSetup(source.Records.Get<Setup>(world.BodySetup));
var body = new PhysicsBody(graph, human);
int tick = 0;
body.CellChanged += (_, e) => Console.WriteLine($"tick {tick}: {e.OldCell} → {e.NewCell} ({e.Reason})"); // placement: from 0x00000000
body.Place(graph.ResolvePlace(world, "street.cottage-door").Position);

// First person: the eye's cell is carried from the body's every tick, by a sweep up to the eye (never re-derived).
var eye = new ViewerCamera(graph);
var eyeOffset = new Vector3(0, 0, 1.6f);
eye.UpdateFirstPerson(body, eyeOffset);

// Walk north through the door, 2.5 m/s at 30 ticks a second: street → vestibule → main room.
for (tick = 1; tick <= 90; tick++)
{
    body.Tick(1.0 / 30, new Vector3(0, 2.5f, 0));
    eye.UpdateFirstPerson(body, eyeOffset);                // after each body.Tick
}
Console.WriteLine($"in {body.CellId} at {body.Position.Origin}, on the ground: {body.OnWalkable}");

// PView rooted at the eye's cell (the eye can be past a doorway the feet have not crossed).
var camera = new Camera(eye.Position.Cell.Landblock, eye.Position.Origin, YawDegrees: 180, PitchDegrees: -5, FovYDegrees: 70, Aspect: 16 / 9f);
var plan = new PView(graph).BuildFrame(camera, eye.CellId);  // looking back south, out of the door
Console.WriteLine($"from {plan.Root}: cells {string.Join(", ", plan.VisibleCells)}; landscape {(plan.LandscapeDrawn ? "drawn through the door" : "not drawn")}");
