using System.Numerics;
using System.Runtime.CompilerServices;

namespace Lintel.World.Bsp;

/// <summary>
/// A collision polygon with its plane, in the owner's local space (retail <c>CPolygon</c>). The vertices wind
/// counter-clockwise about <see cref="Plane"/>'s normal (the plane is derived from the winding), so
/// <c>N × edge</c> points into the polygon.
/// </summary>
/// <remarks>
/// <para>
/// <b>Sides type.</b> None of the sphere primitives consult <see cref="SidesType"/>: the disk overlap uses the
/// unsigned plane distance, so a sphere touches a polygon from either face, and <see cref="PosHitsSphere"/>'s
/// front-face gate (movement·N &lt; 0) applies to single- and two-sided polygons alike (approaching a two-sided
/// wall from behind is a negative hit, as in retail). Only the ray test <see cref="PolygonHitsRay"/> culls:
/// sides type 0 rejects rays arriving from behind.
/// </para>
/// <para>All methods allocate nothing.</para>
/// </remarks>
public sealed class PhysicsPolygon
{
    /// <summary>Retail's lower bound for the remaining interpolation after <c>adjust_sphere_to_plane</c>.</summary>
    public const float MinWalkInterp = -0.5f;

    /// <summary>
    /// Edge i runs from vertex i − 1 (the last, for i = 0) to vertex i, as every edge loop here walks them. Its
    /// in-plane normal N × edge and the squared lengths are what those loops compute for every edge of every test;
    /// computed once here, the same arithmetic, they give the same answers.
    /// </summary>
    private readonly struct Edge(Vector3 start, Vector3 vector, Vector3 normal)
    {
        public readonly Vector3 Start = start;
        public readonly Vector3 Vector = vector;
        public readonly Vector3 Normal = normal;
        public readonly float LengthSq = vector.LengthSquared();
        public readonly float NormalLengthSq = normal.LengthSquared();
    }

    private readonly Edge[] _edges;

    public PhysicsPolygon(ushort id, Vector3[] vertices, int sidesType)
    {
        Id = id;
        Vertices = vertices;
        SidesType = sidesType;
        Plane = Plane.FromPolygon(vertices);
        _edges = new Edge[vertices.Length];
        for (int i = 0, prev = vertices.Length - 1; i < vertices.Length; prev = i, i++)
        {
            var edge = vertices[i] - vertices[prev];
            _edges[i] = new Edge(vertices[prev], edge, Vector3.Cross(Plane.Normal, edge));
        }
    }

    /// <summary>Estimated managed bytes of the polygon (for the graph's memory budget).</summary>
    internal long EstimatedBytes => 56 + Caching.MemoryEstimate.Array(Vertices.Length, 12) + Caching.MemoryEstimate.Array(_edges.Length, 44);

    public ushort Id { get; }
    public Vector3[] Vertices { get; }
    public int SidesType { get; }
    public Plane Plane { get; }

    /// <summary>Resolves a dat polygon's vertex ids against its owner's vertex array.</summary>
    /// <exception cref="WorldDataException">A vertex id is not in <paramref name="vertices"/>.</exception>
    public static PhysicsPolygon FromDat(Lintel.Dat.Records.Polygon polygon, Lintel.Dat.Records.VertexArray vertices)
    {
        var ids = polygon.VertexIds;
        var positions = new Vector3[ids.Length];
        for (int i = 0; i < positions.Length; i++)
        {
            var v = vertices.Find(ids[i])
                ?? throw new WorldDataException($"polygon {polygon.Id} refers to vertex {ids[i]}, which the vertex array does not have");
            positions[i] = v.Position;
        }
        return new PhysicsPolygon(polygon.Id, positions, polygon.SidesType);
    }

    /// <summary>
    /// Retail <c>CPolygon::polygon_hits_sphere_slow_but_sure</c> (ACE <c>polygon_hits_sphere_precise</c>): does the
    /// disk the sphere (shrunk by ε) cuts from the polygon's plane overlap the polygon? Requires |d| ≤ r − ε; then true
    /// if the projected centre is inside every edge, else true iff some edge segment or vertex lies within the disk
    /// (and false as soon as the centre is beyond an edge line by more than the disk radius).
    /// </summary>
    /// <param name="contact">The centre projected onto the plane (set even when the test fails).</param>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool PolygonHitsSpherePrecise(Sphere sphere, out Vector3 contact)
    {
        var n = Plane.Normal;
        float dist = Plane.Distance(sphere.Center);
        contact = sphere.Center - n * dist;
        float reach = sphere.Radius - Geometry.Epsilon;
        if (reach < MathF.Abs(dist)) return false;

        var edges = _edges;
        if (edges.Length == 0) return true;
        float diskSq = reach * reach - dist * dist;

        // First pass: a contact point inside every edge is a hit.
        bool inside = true;
        for (int i = 0; i < edges.Length; i++)
        {
            if (Vector3.Dot(contact - edges[i].Start, edges[i].Normal) < 0)
            {
                inside = false;
                break;
            }
        }
        if (inside) return true;

        // Second pass: the disk must reach an edge segment or a vertex.
        for (int i = 0; i < edges.Length; i++)
        {
            ref readonly var e = ref edges[i];
            var disp = contact - e.Start;
            float side = Vector3.Dot(disp, e.Normal);
            if (side < 0)
            {
                if (e.NormalLengthSq * diskSq < side * side) return false;
                float along = Vector3.Dot(disp, e.Vector);
                if (along >= 0 && along <= e.LengthSq) return true;
            }
            if (disp.LengthSquared() <= diskSq) return true;
        }
        return false;
    }

    /// <summary>Retail <c>CPolygon::hits_sphere</c>: <see cref="PolygonHitsSpherePrecise"/> without the contact point.</summary>
    public bool HitsSphere(Sphere sphere) => PolygonHitsSpherePrecise(sphere, out _);

    /// <summary>
    /// Retail <c>CPolygon::pos_hits_sphere</c>: the sphere overlaps the polygon <b>and</b> moves into its front face
    /// (movement·N &lt; 0). An overlap while not moving into the front face is a <i>negative hit</i>: the method
    /// returns false but <paramref name="overlaps"/> is true (retail still records the polygon as struck).
    /// </summary>
    /// <param name="contact">As for <see cref="PolygonHitsSpherePrecise"/>.</param>
    /// <param name="overlaps">Whether the disk overlap holds, regardless of the movement.</param>
    public bool PosHitsSphere(Sphere sphere, Vector3 movement, out Vector3 contact, out bool overlaps)
    {
        overlaps = PolygonHitsSpherePrecise(sphere, out contact);
        if (Vector3.Dot(movement, Plane.Normal) >= 0) return false;
        return overlaps;
    }

    /// <summary>
    /// Retail <c>CPolygon::walkable_hits_sphere</c>: N·up &gt; <paramref name="walkableAllowance"/> (the path's
    /// walkable allowance: FloorZ grounded, LandingZ airborne) and <see cref="PolygonHitsSpherePrecise"/>.
    /// </summary>
    public bool WalkableHitsSphere(Sphere sphere, Vector3 up, float walkableAllowance)
    {
        if (Vector3.Dot(up, Plane.Normal) <= walkableAllowance) return false;
        return PolygonHitsSpherePrecise(sphere, out _);
    }

    /// <summary>
    /// Retail <c>CPolygon::check_walkable</c>: |N·up| ≥ ε, then the centre projected along <paramref name="up"/> onto
    /// the plane must lie inside the polygon or within r of an edge segment or vertex.
    /// </summary>
    public bool CheckWalkable(Sphere sphere, Vector3 up) => CheckWalkable(sphere, up, sphere.Radius * sphere.Radius);

    /// <summary>Retail <c>CPolygon::check_small_walkable</c>: <see cref="CheckWalkable(Sphere, Vector3)"/> with r/2 (radius² × 0.25).</summary>
    public bool CheckSmallWalkable(Sphere sphere, Vector3 up) => CheckWalkable(sphere, up, sphere.Radius * sphere.Radius * 0.25f);

    // Shared body of retail check_walkable / check_small_walkable (they differ only in the acceptance radius²).
    // Retail keeps scanning after an edge the point is outside of but not beside (ACE returns false there).
    private bool CheckWalkable(Sphere sphere, Vector3 up, float radiusSq)
    {
        var n = Plane.Normal;
        float angle = Vector3.Dot(n, up);
        if (MathF.Abs(angle) < Geometry.Epsilon) return false;

        var center = sphere.Center - up * (Plane.Distance(sphere.Center) / angle);
        var edges = _edges;
        bool result = true;
        for (int i = 0; i < edges.Length; i++)
        {
            ref readonly var e = ref edges[i];
            var disp = center - e.Start;
            float side = Vector3.Dot(disp, e.Normal);
            if (side < 0)
            {
                if (e.NormalLengthSq * radiusSq < side * side) return false;
                float along = Vector3.Dot(disp, e.Vector);
                if (along >= 0 && along <= e.LengthSq) return true;
                result = false;
            }
            if (disp.LengthSquared() <= radiusSq) return true;
        }
        return result;
    }

    /// <summary>
    /// Retail <c>CPolygon::adjust_sphere_to_plane</c>: back the sphere out along <paramref name="movement"/> until it
    /// just touches the plane, spending the path's walk interpolation. With p = the centre's plane distance and
    /// m = movement·N: |m| ≤ ε fails; m &lt; 0 uses the penetration p − r, m &gt; 0 uses −r − p; t = penetration / m
    /// and f = (1 − t)·<paramref name="walkInterp"/>. Fails if f ≥ walkInterp (nothing to undo) or f &lt; −0.5;
    /// otherwise the centre moves by −movement·t and <paramref name="walkInterp"/> becomes f.
    /// </summary>
    /// <param name="sphere">Moved in place on success.</param>
    /// <param name="walkInterp">SPHEREPATH::walk_interp, read and (on success) written.</param>
    [MethodImpl(SweepCompilation.Hot)]
    public bool AdjustSphereToPlane(ref Sphere sphere, Vector3 movement, ref float walkInterp)
    {
        float dist = Plane.Distance(sphere.Center);
        float m = Vector3.Dot(movement, Plane.Normal);
        float penetration;
        if (m <= Geometry.Epsilon)
        {
            if (m >= -Geometry.Epsilon) return false;
            penetration = dist - sphere.Radius;
        }
        else
        {
            penetration = -sphere.Radius - dist;
        }

        float t = penetration / m;
        float interp = (1.0f - t) * walkInterp;
        if (interp >= walkInterp || interp < MinWalkInterp) return false;

        sphere = new Sphere(sphere.Center - movement * t, sphere.Radius);
        walkInterp = interp;
        return true;
    }

    /// <summary>
    /// Retail <c>CPolygon::find_crossed_edge</c>: project the centre along <paramref name="up"/> onto the plane
    /// (fails if |N·up| &lt; ε) and report the first edge (in vertex order, starting with last→first) the point is
    /// outside of. <paramref name="normal"/> is retail's normalised N × edge, the in-plane edge normal that points
    /// back <i>into</i> the polygon.
    /// </summary>
    public bool FindCrossedEdge(Sphere sphere, Vector3 up, out Vector3 normal)
    {
        var n = Plane.Normal;
        float angle = Vector3.Dot(n, up);
        if (MathF.Abs(angle) < Geometry.Epsilon)
        {
            normal = default;
            return false;
        }

        var center = sphere.Center - up * (Plane.Distance(sphere.Center) / angle);
        var v = Vertices;
        int prev = v.Length - 1;
        for (int i = 0; i < v.Length; prev = i, i++)
        {
            var cross = Vector3.Cross(n, v[i] - v[prev]);
            if (Vector3.Dot(center - v[prev], cross) < 0)
            {
                normal = cross * (1.0f / cross.Length());
                return true;
            }
        }
        normal = default;
        return false;
    }

    /// <summary>
    /// Retail <c>CPolygon::point_in_poly2D</c>: XY-only containment, boundary inclusive. <see cref="Sidedness.Front"/>
    /// expects the vertices counter-clockwise seen from +Z; any other side expects them clockwise.
    /// </summary>
    public bool PointInPoly2D(Vector3 point, Sidedness side)
    {
        var v = Vertices;
        int next = 0;
        for (int i = v.Length - 1; i >= 0; next = i, i--)
        {
            // z of (v[next] − v[i]) × (point − v[i]): positive when the point is left of the edge i → next.
            float cross = (v[next].X - v[i].X) * (point.Y - v[i].Y) - (v[next].Y - v[i].Y) * (point.X - v[i].X);
            if (side == Sidedness.Front ? cross < 0 : cross > 0) return false;
        }
        return true;
    }

    /// <summary>Retail <c>CPolygon::point_in_polygon</c>: a point on the plane is inside (or on) every edge.</summary>
    public bool PointInPolygon(Vector3 point)
    {
        var n = Plane.Normal;
        var v = Vertices;
        int prev = v.Length - 1;
        for (int i = 0; i < v.Length; prev = i, i++)
        {
            if (Vector3.Dot(Vector3.Cross(n, v[i] - v[prev]), point - v[prev]) < 0) return false;
        }
        return true;
    }

    /// <summary>
    /// Retail <c>CPolygon::polygon_hits_ray</c>: sides type 0 culls rays arriving from behind (direction·N &gt; 0);
    /// then <c>Plane::compute_time_of_intersection</c> (|direction·N| ≥ ε and t ≥ 0, in units of
    /// <paramref name="direction"/>) and <see cref="PointInPolygon"/> at the intersection.
    /// </summary>
    public bool PolygonHitsRay(Vector3 origin, Vector3 direction, out float time)
    {
        time = 0;
        var n = Plane.Normal;
        float along = Vector3.Dot(direction, n);
        if (SidesType == 0 && along > 0) return false;
        if (MathF.Abs(along) < Geometry.Epsilon) return false;
        time = Plane.Distance(origin) * (-1.0f / along);
        if (time < 0) return false;
        return PointInPolygon(origin + direction * time);
    }

    /// <summary>
    /// Retail <c>CPolygon::adjust_to_placement_poly</c>: push both spheres along N so the struck sphere's centre ends
    /// at plane distance ±<paramref name="radius"/>. With <paramref name="solidCheck"/> the sign is flipped once for
    /// <paramref name="centerSolid"/> and once more if the centre is on or behind the plane (so both together give
    /// +radius, as in the retail client); without it the target is +radius.
    /// </summary>
    /// <param name="other">The partner sphere, moved by the same offset (pass a scratch copy when there is none).</param>
    public void AdjustToPlacementPoly(ref Sphere struck, ref Sphere other, float radius, bool centerSolid, bool solidCheck)
    {
        float dist = Plane.Distance(struck.Center);
        float target = radius;
        if (solidCheck)
        {
            if (centerSolid) target = -target;
            if (dist <= 0) target = -target;
        }
        var offset = Plane.Normal * (target - dist);
        struck = new Sphere(struck.Center + offset, struck.Radius);
        other = new Sphere(other.Center + offset, other.Radius);
    }
}
