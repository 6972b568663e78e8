using System.Numerics;

namespace Lintel.World;

/// <summary>Retail's geometric tolerances.</summary>
public static class Geometry
{
    /// <summary>The sidedness and equality tolerance used throughout the retail physics (F_EPSILON).</summary>
    public const float Epsilon = 0.0002f;

    /// <summary>The extra margin <c>sphere_intersects_cell</c> adds to a sphere's radius.</summary>
    public const float CellSphereMargin = 0.01f;
}

/// <summary>Which side of a plane a point is on, with the ε band counted as <see cref="Close"/>.</summary>
public enum Sidedness : byte
{
    Front,
    Behind,
    Close,
}

/// <summary>Result of a sphere-vs-cell containment test.</summary>
public enum BoundingType : byte
{
    Outside,
    PartiallyInside,
    EntirelyInside,
}

/// <summary>A plane N·p + D = 0 with retail sidedness.</summary>
public readonly record struct Plane(Vector3 Normal, float D)
{
    public float Distance(Vector3 p) => Vector3.Dot(Normal, p) + D;

    /// <summary>Front if distance &gt; ε, Behind if &lt; −ε, Close otherwise.</summary>
    public Sidedness Side(Vector3 p)
    {
        float d = Distance(p);
        return d > Geometry.Epsilon ? Sidedness.Front : d < -Geometry.Epsilon ? Sidedness.Behind : Sidedness.Close;
    }

    public static Plane FromDat(Lintel.Dat.DatPlane p) => new(p.Normal, p.D);

    /// <summary>Through a point with a normal.</summary>
    public static Plane FromPointNormal(Vector3 point, Vector3 normal)
    {
        var n = Vector3.Normalize(normal);
        return new Plane(n, -Vector3.Dot(n, point));
    }

    /// <summary>Retail polygon plane: normalised sum of fan cross products; D = −mean(n·vᵢ).</summary>
    public static Plane FromPolygon(ReadOnlySpan<Vector3> vertices)
    {
        var sum = Vector3.Zero;
        for (int i = 1; i + 1 < vertices.Length; i++)
            sum += Vector3.Cross(vertices[i] - vertices[0], vertices[i + 1] - vertices[0]);
        float len = sum.Length();
        if (len < 1e-12f) return new Plane(Vector3.UnitZ, 0);
        var n = sum / len;
        float d = 0;
        foreach (var v in vertices) d += Vector3.Dot(n, v);
        return new Plane(n, -d / vertices.Length);
    }
}

/// <summary>
/// Retail <c>AFrame</c>: an origin and a unit quaternion. local→global rotates then translates;
/// global→local subtracts the origin then applies the inverse rotation.
/// </summary>
/// <remarks>
/// An unrotated frame (most cells, and every body that has not turned) skips the quaternion: the sweep rotates
/// spheres into cell frames many times per sub-step, and <see cref="Vector3.Transform(Vector3, Quaternion)"/> by the
/// identity is <c>v</c> (on .NET 10 bit for bit, as <c>v + 0</c> is, zero signs included), so the shortcut changes no result.
/// </remarks>
public readonly record struct AFrame(Vector3 Origin, Quaternion Orientation)
{
    public static AFrame Identity => new(Vector3.Zero, Quaternion.Identity);

    public static AFrame FromDat(Lintel.Dat.Frame f) => new(f.Origin, f.Orientation);

    public Vector3 LocalToGlobal(Vector3 local) => Origin + Rotate(local, Orientation);

    public Vector3 GlobalToLocal(Vector3 global) => Unrotate(global - Origin, Orientation);

    public Vector3 LocalToGlobalVector(Vector3 v) => Rotate(v, Orientation);

    public Vector3 GlobalToLocalVector(Vector3 v) => Unrotate(v, Orientation);

    private static Vector3 Rotate(Vector3 v, Quaternion q) => q.IsIdentity ? v + Vector3.Zero : Vector3.Transform(v, q);

    private static Vector3 Unrotate(Vector3 v, Quaternion q) => q.IsIdentity ? v + Vector3.Zero : Vector3.Transform(v, Quaternion.Conjugate(q));

    /// <summary>A plane given in this frame's local space, expressed in the parent space.</summary>
    public Plane LocalToGlobal(Plane p)
    {
        var n = LocalToGlobalVector(p.Normal);
        return new Plane(n, p.D - Vector3.Dot(n, Origin));
    }

    /// <summary>Retail <c>AFrame::Combine</c>: this ∘ child.</summary>
    public AFrame Combine(AFrame child) => new(LocalToGlobal(child.Origin), Quaternion.Normalize(Orientation * child.Orientation));
}

/// <summary>A position: an objcell id and a frame in that id's landblock-local coordinates.</summary>
public readonly record struct Position(CellId Cell, AFrame Frame)
{
    public Position(CellId cell, Vector3 origin)
        : this(cell, new AFrame(origin, Quaternion.Identity))
    {
    }

    public Vector3 Origin => Frame.Origin;

    /// <summary>Retail <c>Position::get_offset</c>: the displacement to another position, across landblocks.</summary>
    public Vector3 OffsetTo(Position other) => other.Origin - LandDefs.GetBlockOffset(other.Cell, Cell) - Origin;
}

/// <summary>A sphere in some frame.</summary>
public readonly record struct Sphere(Vector3 Center, float Radius);
