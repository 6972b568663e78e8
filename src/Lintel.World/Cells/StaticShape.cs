using System.Numerics;

namespace Lintel.World.Cells;

/// <summary>Which of a Setup's collision shapes a <see cref="StaticShape"/> is.</summary>
public enum StaticShapeKind : byte
{
    /// <summary>Retail <c>CSphere</c>: a centre and a radius.</summary>
    Sphere,

    /// <summary>Retail <c>CCylSphere</c>: a vertical cylinder standing on its low point, a radius wide and a height tall.</summary>
    CylSphere,
}

/// <summary>
/// A collision shape of a static object whose Setup has no part with a physics BSP (a retail <c>CPhysicsObj</c>
/// without <c>HAS_PHYSICS_BSP</c>): one of the Setup's CylSpheres or, when it has none, one of its Spheres.
/// <see cref="Center"/>, <see cref="Radius"/> and <see cref="Height"/> are the Setup's values in model space;
/// <see cref="Frame"/> is the object's frame in its cell's landblock and <see cref="Scale"/> the object's scale.
/// Placed, a shape is scaled and its centre (a cylinder's low point) carried by the frame; a cylinder's axis
/// stays vertical whatever the frame's rotation, as retail's.
/// </summary>
/// <param name="SetupId">The Setup (0x02……) the shape belongs to.</param>
/// <param name="Center">A sphere's centre or a cylinder's low point, in model space.</param>
/// <param name="Height">A cylinder's height; 0 for a sphere.</param>
/// <param name="IsScenery">The shape belongs to generated landscape scenery.</param>
public sealed record StaticShape(uint SetupId, StaticShapeKind Kind, Vector3 Center, float Radius, float Height, AFrame Frame, float Scale, bool IsScenery = false)
{
    /// <summary>The centre (a cylinder's low point) in the cell's landblock frame.</summary>
    public Vector3 PlacedCenter => Frame.LocalToGlobal(Center * Scale);

    public float PlacedRadius => Radius * Scale;

    public float PlacedHeight => Kind == StaticShapeKind.CylSphere ? Height * Scale : 0;

    /// <summary>A sphere holding the placed shape (for a cylinder, about its mid-height), in the cell's landblock frame.</summary>
    public Sphere BoundingSphere
    {
        get
        {
            var c = PlacedCenter;
            float r = PlacedRadius;
            if (Kind == StaticShapeKind.Sphere) return new Sphere(c, r);
            float half = PlacedHeight * 0.5f;
            return new Sphere(c + new Vector3(0, 0, half), MathF.Sqrt(r * r + half * half));
        }
    }
}
