global using Plane = Lintel.World.Plane;
global using Sphere = Lintel.World.Sphere;
