using System.Numerics;

namespace Lintel.World.Bsp;

/// <summary>A collision polygon with its plane, in the owner's local space (retail <c>CPolygon</c>).</summary>
public sealed class PhysicsPolygon
{
    public PhysicsPolygon(ushort id, Vector3[] vertices, int sidesType)
    {
        Id = id;
        Vertices = vertices;
        SidesType = sidesType;
        Plane = Plane.FromPolygon(vertices);
    }

    public ushort Id { get; }
    public Vector3[] Vertices { get; }
    public int SidesType { get; }
    public Plane Plane { get; }
}
