global using Lintel.Physics;
global using Sphere = Lintel.World.Sphere;
