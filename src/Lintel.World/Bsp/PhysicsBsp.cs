using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.World.Bsp;

/// <summary>
/// Runtime physics BSP (GfxObj / CellStruct PhysicsBSP): internal nodes with split planes and bounding
/// spheres, leaves with polygons and a solid flag. Queries reject nodes whose bounding sphere misses.
/// </summary>
public sealed class PhysicsBsp
{
    /// <summary>Builds the runtime tree; polygon ids resolve against the physics polygons and vertex array.</summary>
    public static PhysicsBsp FromDat(BspNode root, IReadOnlyList<Polygon> polygons, VertexArray vertices) => throw new NotImplementedException();

    /// <summary>The root's bounding sphere (local space).</summary>
    public Sphere BoundingSphere => throw new NotImplementedException();

    /// <summary>All polygons of the tree, indexed as the tree refers to them.</summary>
    public IReadOnlyList<PhysicsPolygon> Polygons => throw new NotImplementedException();

    /// <summary>Retail <c>BSPNODE::sphere_intersects_solid</c>.</summary>
    public bool SphereIntersectsSolid(Sphere sphere, bool centerCheck) => throw new NotImplementedException();

    /// <summary>Retail <c>BSPNODE::sphere_intersects_poly</c>: first polygon the sphere overlaps while moving into its front face.</summary>
    public bool SphereIntersectsPoly(Sphere sphere, Vector3 movement, out PhysicsPolygon? hit, out Vector3 contact) => throw new NotImplementedException();

    /// <summary>Retail <c>BSPNODE::hits_walkable</c>.</summary>
    public bool HitsWalkable(Sphere sphere, Vector3 up, float walkableAllowance) => throw new NotImplementedException();
}
