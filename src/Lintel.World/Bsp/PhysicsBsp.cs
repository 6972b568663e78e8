using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using Lintel.Dat.Records;

namespace Lintel.World.Bsp;

/// <summary>
/// Runtime physics BSP (GfxObj / CellStruct PhysicsBSP): internal nodes with split planes and bounding
/// spheres, leaves with polygons and a solid flag. Queries reject nodes whose bounding sphere misses.
/// </summary>
/// <remarks>
/// <para>
/// Flattened: one array of node structs (pre-order, positive child first, root at 0) and one shared array of
/// polygon indices that each leaf addresses as a range. Every query recurses over indices and allocates nothing.
/// </para>
/// <para>
/// Shared rules (retail <c>BSPNODE</c> / <c>BSPLEAF</c>): a node or leaf is skipped unless its bounding sphere
/// intersects the query sphere (centre distance² &lt; (r₁ + r₂)²). At an internal node with split distance d and
/// ρ = r − ε the query goes positive only if d ≥ ρ, negative only if d ≤ −ρ, and otherwise to both (positive
/// first unless stated). A leaf with no polygons answers nothing. Retail dereferences both children
/// unconditionally; here a child the tag does not serialise is treated as an empty leaf. <c>PORT</c> nodes (never
/// seen in physics trees; ACE reads only their plane and children) get an unbounded sphere.
/// </para>
/// </remarks>
public sealed class PhysicsBsp
{
    private const int NoChild = -1;

    private readonly Node[] _nodes;
    private readonly int[] _leafPolygons;
    private readonly PhysicsPolygon[] _polygons;

    // The leaves' polygons' planes side by side, slot for slot with _leafPolygons: every sphere query a leaf answers
    // starts with "is the plane within the sphere's reach?" (PhysicsPolygon.PolygonHitsSpherePrecise's first test),
    // which rejects most of a leaf's polygons; asking it here, on the leaf's planes in a row and without a call or an
    // index to follow, is the same test and the same answer.
    private readonly Plane[] _leafPlanes;

    // The same planes a component to an array, padded by a vector's width, for the four-at-a-time screen in front of
    // InReach (MaybeInReach): a leaf's polygons are tested four planes to an instruction, and only those the screen
    // lets through are asked InReach, one by one, in slot order, exactly as before.
    private readonly float[] _slotNx, _slotNy, _slotNz, _slotD;

    private PhysicsBsp(Node[] nodes, int[] leafPolygons, PhysicsPolygon[] polygons)
    {
        _nodes = nodes;
        _leafPolygons = leafPolygons;
        _polygons = polygons;
        _leafPlanes = new Plane[leafPolygons.Length];
        int padded = leafPolygons.Length + Vector128<float>.Count;
        _slotNx = new float[padded];
        _slotNy = new float[padded];
        _slotNz = new float[padded];
        _slotD = new float[padded];
        for (int k = 0; k < leafPolygons.Length; k++)
        {
            var plane = _leafPlanes[k] = polygons[leafPolygons[k]].Plane;
            (_slotNx[k], _slotNy[k], _slotNz[k], _slotD[k]) = (plane.Normal.X, plane.Normal.Y, plane.Normal.Z, plane.D);
        }
        long bytes = 40 + Caching.MemoryEstimate.Array(nodes.Length, 52) + Caching.MemoryEstimate.Array(leafPolygons.Length, 4 + 16 + 16) + Caching.MemoryEstimate.Array(polygons.Length, 8);
        foreach (var p in polygons) bytes += p.EstimatedBytes;
        EstimatedBytes = bytes;
    }

    /// <summary>Estimated managed bytes of the tree and its polygons (for the graph's memory budget).</summary>
    internal long EstimatedBytes { get; }

    private struct Node
    {
        public Vector3 Normal;
        public float D;
        public Vector3 Center;
        public float Radius;
        public int Positive;
        public int Negative;
        public int FirstPolygon;
        public int PolygonCount;
        public bool IsLeaf;
        public bool Solid;
    }

    /// <summary>Builds the runtime tree; polygon ids resolve against the physics polygons and vertex array.</summary>
    /// <param name="polygons">The owner's physics polygon list; <see cref="Polygons"/> keeps its order.</param>
    /// <exception cref="WorldDataException">A leaf names a polygon id the list lacks, a polygon names a missing vertex, or the tree is too deep.</exception>
    public static PhysicsBsp FromDat(BspNode root, IReadOnlyList<Polygon> polygons, VertexArray vertices)
    {
        ArgumentNullException.ThrowIfNull(root);
        ArgumentNullException.ThrowIfNull(polygons);
        ArgumentNullException.ThrowIfNull(vertices);

        var resolved = new PhysicsPolygon[polygons.Count];
        var indexById = new Dictionary<ushort, int>(polygons.Count);
        for (int i = 0; i < resolved.Length; i++)
        {
            resolved[i] = PhysicsPolygon.FromDat(polygons[i], vertices);
            indexById.TryAdd(polygons[i].Id, i);
        }

        var nodes = new List<Node>();
        var leafPolygons = new List<int>();
        Flatten(root, nodes, leafPolygons, indexById, 1);
        return new PhysicsBsp([.. nodes], [.. leafPolygons], resolved);
    }

    private static int Flatten(BspNode node, List<Node> nodes, List<int> leafPolygons, Dictionary<ushort, int> indexById, int depth)
    {
        if (depth > BspNode.MaxDepth)
            throw new WorldDataException($"physics BSP deeper than {BspNode.MaxDepth} levels (or cyclic)");
        int index = nodes.Count;
        nodes.Add(default);
        var sphere = node.BoundingSphere;
        var n = new Node
        {
            Center = sphere.Center,
            Radius = node.IsPortal ? float.PositiveInfinity : sphere.Radius,
            Positive = NoChild,
            Negative = NoChild,
        };

        if (node.IsLeaf)
        {
            n.IsLeaf = true;
            n.Solid = node.Solid != 0;
            n.FirstPolygon = leafPolygons.Count;
            n.PolygonCount = node.PolygonIds.Length;
            foreach (ushort id in node.PolygonIds)
            {
                if (!indexById.TryGetValue(id, out int polygonIndex))
                    throw new WorldDataException($"physics BSP leaf {node.LeafIndex} refers to polygon {id}, which the physics polygon list does not have");
                leafPolygons.Add(polygonIndex);
            }
        }
        else
        {
            n.Normal = node.SplittingPlane.Normal;
            n.D = node.SplittingPlane.D;
            if (node.PositiveChild is { } p) n.Positive = Flatten(p, nodes, leafPolygons, indexById, depth + 1);
            if (node.NegativeChild is { } q) n.Negative = Flatten(q, nodes, leafPolygons, indexById, depth + 1);
        }
        nodes[index] = n;
        return index;
    }

    /// <summary>The root's bounding sphere (local space).</summary>
    public Sphere BoundingSphere => new(_nodes[0].Center, _nodes[0].Radius);

    /// <summary>All polygons of the tree, indexed as the tree refers to them.</summary>
    /// <remarks>One entry per dat physics polygon, in the dat list's order (retail polygon ids are their positions).</remarks>
    public IReadOnlyList<PhysicsPolygon> Polygons => _polygons;

    /// <summary>Number of flattened nodes, leaves included.</summary>
    public int NodeCount => _nodes.Length;

    private static bool Intersects(in Node n, Sphere s)
    {
        // retail CSphere::intersects
        float reach = n.Radius + s.Radius;
        return Vector3.DistanceSquared(n.Center, s.Center) < reach * reach;
    }

    private static float SplitDistance(in Node n, Vector3 p) => Vector3.Dot(n.Normal, p) + n.D;

    /// <summary>
    /// The plane of the polygon in leaf slot <paramref name="slot"/> (of <c>_leafPolygons</c>) is within the sphere's
    /// reach (r − ε): false exactly when <see cref="PhysicsPolygon.PolygonHitsSpherePrecise"/> would fail its first
    /// test, so every polygon test of a sphere query may skip the polygon then.
    /// </summary>
    private bool InReach(int slot, Sphere sphere) => !(sphere.Radius - Geometry.Epsilon < MathF.Abs(_leafPlanes[slot].Distance(sphere.Center)));

    /// <summary>
    /// A screen for <see cref="InReach"/> on slots <paramref name="slot"/> … +3 (bit i for slot + i, none past
    /// <paramref name="end"/>): a bit is clear only where InReach is false. The four distances are summed in another
    /// order than <see cref="Plane.Distance"/> sums them, so a plane is screened out only when it is beyond the reach by
    /// more than 10⁻⁵ of the sum of the magnitudes added (twenty times the worst rounding of either sum); a NaN is let
    /// through. Only the polygons let through are then tested, each as before: the answers are the same.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private uint MaybeInReach(int slot, int end, Vector3 center, float reach)
    {
        var nx = Vector128.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_slotNx), (nuint)slot);
        var ny = Vector128.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_slotNy), (nuint)slot);
        var nz = Vector128.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_slotNz), (nuint)slot);
        var d = Vector128.LoadUnsafe(ref MemoryMarshal.GetArrayDataReference(_slotD), (nuint)slot);
        var px = nx * Vector128.Create(center.X);
        var py = ny * Vector128.Create(center.Y);
        var pz = nz * Vector128.Create(center.Z);
        var distance = px + py + pz + d;
        var magnitude = Vector128.Abs(px) + Vector128.Abs(py) + Vector128.Abs(pz) + Vector128.Abs(d);
        var beyond = Vector128.GreaterThan(Vector128.Abs(distance), Vector128.Create(reach) + magnitude * Vector128.Create(1e-5f));
        uint lanes = end - slot >= 4 ? 0xFu : (1u << (end - slot)) - 1;
        return ~beyond.ExtractMostSignificantBits() & lanes;
    }

    // ---------------------------------------------------------------- sphere_intersects_solid

    /// <summary>Retail <c>BSPNODE::sphere_intersects_solid</c>.</summary>
    /// <remarks>
    /// A leaf: no polygons → false; <paramref name="centerCheck"/> and Solid → true (before its sphere test);
    /// otherwise any polygon <see cref="PhysicsPolygon.HitsSphere"/>. When the sphere straddles a split, only the
    /// child on the centre's side (d &lt; 0 → negative) keeps <paramref name="centerCheck"/>; positive is still visited first.
    /// </remarks>
    [MethodImpl(SweepCompilation.Hot)]
    public bool SphereIntersectsSolid(Sphere sphere, bool centerCheck) => SphereIntersectsSolid(0, sphere, centerCheck);

    // The recursive queries below descend a single child in a loop rather than a call (the tree is walked in the same
    // order; a straddled split still recurses into its first child): most nodes send the sphere one way only.
    [MethodImpl(SweepCompilation.Hot)]
    private bool SphereIntersectsSolid(int index, Sphere sphere, bool centerCheck)
    {
        float reach = sphere.Radius - Geometry.Epsilon;
        while (index >= 0)
        {
            ref readonly var n = ref _nodes[index];
            if (n.IsLeaf)
            {
                // retail BSPLEAF::sphere_intersects_solid
                if (n.PolygonCount == 0) return false;
                if (centerCheck && n.Solid) return true;
                if (!Intersects(n, sphere)) return false;
                for (int k = n.FirstPolygon, end = k + n.PolygonCount; k < end; k += 4)
                {
                    for (uint bits = MaybeInReach(k, end, sphere.Center, reach); bits != 0; bits &= bits - 1)
                    {
                        int slot = k + BitOperations.TrailingZeroCount(bits);
                        if (InReach(slot, sphere) && _polygons[_leafPolygons[slot]].HitsSphere(sphere)) return true;
                    }
                }
                return false;
            }

            if (!Intersects(n, sphere)) return false;
            float d = SplitDistance(n, sphere.Center);
            if (d >= reach) index = n.Positive;
            else if (d <= -reach) index = n.Negative;
            else if (d < 0)
            {
                if (SphereIntersectsSolid(n.Positive, sphere, false)) return true;
                index = n.Negative;
            }
            else
            {
                if (SphereIntersectsSolid(n.Positive, sphere, centerCheck)) return true;
                index = n.Negative;
                centerCheck = false;
            }
        }
        return false;
    }

    // ---------------------------------------------------------------- sphere_intersects_solid_poly

    /// <summary>
    /// Retail <c>BSPNODE::sphere_intersects_solid_poly</c> (placement): finds the first polygon the sphere
    /// <see cref="PhysicsPolygon.HitsSphere">hits</see> and records whether the centre is in a solid leaf.
    /// </summary>
    /// <param name="radius">The radius used for the ρ = radius − ε descent (placement doubles it each round); the
    /// bounding-sphere and polygon tests use <paramref name="sphere"/>'s own radius.</param>
    /// <param name="centerCheck">Enables the solid-leaf test; when the sphere straddles a split it passes only to the
    /// centre's side (d &lt; 0 → negative), which is queried first.</param>
    /// <param name="centerSolid">Set when a Solid leaf is reached with the centre check on.</param>
    /// <param name="hitPoly">The first polygon hit, or null.</param>
    /// <returns>
    /// Exactly retail's value: a leaf returns true when one of its polygons is hit, else <paramref name="centerSolid"/>;
    /// a straddled node whose first child produced a polygon returns <paramref name="centerSolid"/> (so the result can be
    /// false while <paramref name="hitPoly"/> is set), otherwise its second child's answer.
    /// </returns>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool SphereIntersectsSolidPoly(Sphere sphere, float radius, bool centerCheck, out bool centerSolid, out PhysicsPolygon? hitPoly)
    {
        centerSolid = false;
        hitPoly = null;
        return SphereIntersectsSolidPoly(0, sphere, radius, ref centerSolid, ref hitPoly, centerCheck);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    private bool SphereIntersectsSolidPoly(int index, Sphere sphere, float radius, ref bool centerSolid, ref PhysicsPolygon? hitPoly, bool centerCheck)
    {
        if (index < 0) return false;
        ref readonly var n = ref _nodes[index];
        if (n.IsLeaf)
        {
            // retail BSPLEAF::sphere_intersects_solid_poly
            if (n.PolygonCount == 0) return false;
            if (centerCheck && n.Solid) centerSolid = true;
            if (Intersects(n, sphere))
            {
                for (int k = n.FirstPolygon, end = k + n.PolygonCount; k < end; k++)
                {
                    if (InReach(k, sphere) && _polygons[_leafPolygons[k]].HitsSphere(sphere))
                    {
                        hitPoly = _polygons[_leafPolygons[k]];
                        return true;
                    }
                }
            }
            return centerSolid;
        }

        if (!Intersects(n, sphere)) return false;
        float d = SplitDistance(n, sphere.Center);
        float reach = radius - Geometry.Epsilon;
        if (d >= reach) return SphereIntersectsSolidPoly(n.Positive, sphere, radius, ref centerSolid, ref hitPoly, centerCheck);
        if (d <= -reach) return SphereIntersectsSolidPoly(n.Negative, sphere, radius, ref centerSolid, ref hitPoly, centerCheck);
        if (d < 0)
        {
            SphereIntersectsSolidPoly(n.Negative, sphere, radius, ref centerSolid, ref hitPoly, centerCheck);
            if (hitPoly == null) return SphereIntersectsSolidPoly(n.Positive, sphere, radius, ref centerSolid, ref hitPoly, false);
        }
        else
        {
            SphereIntersectsSolidPoly(n.Positive, sphere, radius, ref centerSolid, ref hitPoly, centerCheck);
            if (hitPoly == null) return SphereIntersectsSolidPoly(n.Negative, sphere, radius, ref centerSolid, ref hitPoly, false);
        }
        return centerSolid;
    }

    // ---------------------------------------------------------------- sphere_intersects_poly

    /// <summary>Retail <c>BSPNODE::sphere_intersects_poly</c>: first polygon the sphere overlaps while moving into its front face.</summary>
    /// <param name="hit">The polygon struck (null when the method returns false).</param>
    /// <param name="contact">The struck polygon's contact point (the centre projected onto its plane).</param>
    [MethodImpl(SweepCompilation.Hot)]
    public bool SphereIntersectsPoly(Sphere sphere, Vector3 movement, out PhysicsPolygon? hit, out Vector3 contact) =>
        SphereIntersectsPoly(sphere, movement, out hit, out contact, out _);

    /// <summary>
    /// Retail <c>BSPNODE::sphere_intersects_poly</c> with the negative-hit bookkeeping split out. Every polygon the
    /// sphere overlaps is recorded as struck (<see cref="PhysicsPolygon.PosHitsSphere"/>); the query stops at the first
    /// one it also moves into. If there is none, the last overlapped polygon in traversal order is the <i>negative
    /// hit</i> — retail's still-set struck-polygon pointer that <c>find_collisions</c> turns into NegPolyHit.
    /// </summary>
    /// <param name="hit">The polygon struck while moving into its front face, or null.</param>
    /// <param name="contact">The contact point of <paramref name="hit"/>, else of <paramref name="negativeHit"/>, else zero.
    /// (Retail leaves the projection of the last polygon whose plane was in reach, which the sweep does not use.)</param>
    /// <param name="negativeHit">When the method returns false: the last polygon overlapped while not moving into it, or null.</param>
    [MethodImpl(SweepCompilation.Hot)]
    public bool SphereIntersectsPoly(Sphere sphere, Vector3 movement, out PhysicsPolygon? hit, out Vector3 contact, out PhysicsPolygon? negativeHit)
    {
        PhysicsPolygon? struck = null;
        contact = Vector3.Zero;
        if (SphereIntersectsPoly(0, sphere, movement, ref struck, ref contact))
        {
            hit = struck;
            negativeHit = null;
            return true;
        }
        hit = null;
        negativeHit = struck;
        return false;
    }

    [MethodImpl(SweepCompilation.Hot)]
    private bool SphereIntersectsPoly(int index, Sphere sphere, Vector3 movement, ref PhysicsPolygon? struck, ref Vector3 contact)
    {
        float reach = sphere.Radius - Geometry.Epsilon;
        while (index >= 0)
        {
            ref readonly var n = ref _nodes[index];
            if (n.IsLeaf)
            {
                // retail BSPLEAF::sphere_intersects_poly
                if (n.PolygonCount == 0 || !Intersects(n, sphere)) return false;
                for (int k = n.FirstPolygon, end = k + n.PolygonCount; k < end; k += 4)
                {
                    for (uint bits = MaybeInReach(k, end, sphere.Center, reach); bits != 0; bits &= bits - 1)
                    {
                        int slot = k + BitOperations.TrailingZeroCount(bits);
                        if (!InReach(slot, sphere)) continue; // no overlap: neither struck nor hit
                        var polygon = _polygons[_leafPolygons[slot]];
                        bool hits = polygon.PosHitsSphere(sphere, movement, out var c, out bool overlaps);
                        if (overlaps)
                        {
                            struck = polygon;
                            contact = c;
                        }
                        if (hits) return true;
                    }
                }
                return false;
            }

            if (!Intersects(n, sphere)) return false;
            float d = SplitDistance(n, sphere.Center);
            if (d >= reach) index = n.Positive;
            else if (d <= -reach) index = n.Negative;
            else
            {
                if (SphereIntersectsPoly(n.Positive, sphere, movement, ref struck, ref contact)) return true;
                index = n.Negative;
            }
        }
        return false;
    }

    // ---------------------------------------------------------------- hits_walkable

    /// <summary>Retail <c>BSPNODE::hits_walkable</c>.</summary>
    /// <remarks>True at the first polygon that is <see cref="PhysicsPolygon.WalkableHitsSphere"/> and
    /// <see cref="PhysicsPolygon.CheckSmallWalkable"/> (centre projected along <paramref name="up"/> within r/2 of it).</remarks>
    public bool HitsWalkable(Sphere sphere, Vector3 up, float walkableAllowance) => HitsWalkable(0, sphere, up, walkableAllowance);

    private bool HitsWalkable(int index, Sphere sphere, Vector3 up, float walkableAllowance)
    {
        float reach = sphere.Radius - Geometry.Epsilon;
        while (index >= 0)
        {
            ref readonly var n = ref _nodes[index];
            if (n.IsLeaf)
            {
                // retail BSPLEAF::hits_walkable
                if (n.PolygonCount == 0 || !Intersects(n, sphere)) return false;
                for (int k = n.FirstPolygon, end = k + n.PolygonCount; k < end; k++)
                {
                    if (!InReach(k, sphere)) continue;
                    var polygon = _polygons[_leafPolygons[k]];
                    if (polygon.WalkableHitsSphere(sphere, up, walkableAllowance) && polygon.CheckSmallWalkable(sphere, up)) return true;
                }
                return false;
            }

            if (!Intersects(n, sphere)) return false;
            float d = SplitDistance(n, sphere.Center);
            if (d >= reach) index = n.Positive;
            else if (d <= -reach) index = n.Negative;
            else
            {
                if (HitsWalkable(n.Positive, sphere, up, walkableAllowance)) return true;
                index = n.Negative;
            }
        }
        return false;
    }

    // ---------------------------------------------------------------- find_walkable

    /// <summary>
    /// Retail <c>BSPNODE::find_walkable</c>: for every polygon reached that is
    /// <see cref="PhysicsPolygon.WalkableHitsSphere">walkable-hit</see> and accepts
    /// <see cref="PhysicsPolygon.AdjustSphereToPlane">adjust_sphere_to_plane</see>, move the sphere back along
    /// <paramref name="movement"/> onto it. All leaves reached are visited (no early exit); later tests see the
    /// moved sphere and the reduced <paramref name="walkInterp"/>.
    /// </summary>
    /// <param name="sphere">Moved in place.</param>
    /// <param name="walkInterp">SPHEREPATH::walk_interp, updated by each adjustment.</param>
    /// <param name="polygon">The last polygon the sphere was adjusted onto, or null.</param>
    /// <returns>Whether the sphere was moved (retail's <c>changed</c>).</returns>
    [MethodImpl(SweepCompilation.Hot)]
    public bool FindWalkable(ref Sphere sphere, Vector3 movement, Vector3 up, float walkableAllowance, ref float walkInterp, out PhysicsPolygon? polygon)
    {
        polygon = null;
        bool changed = false;
        FindWalkable(0, ref sphere, movement, up, walkableAllowance, ref walkInterp, ref polygon, ref changed);
        return changed;
    }

    [MethodImpl(SweepCompilation.Hot)]
    private void FindWalkable(int index, ref Sphere sphere, Vector3 movement, Vector3 up, float walkableAllowance, ref float walkInterp, ref PhysicsPolygon? polygon, ref bool changed)
    {
        while (index >= 0)
        {
            ref readonly var n = ref _nodes[index];
            if (n.IsLeaf)
            {
                // retail BSPLEAF::find_walkable
                if (n.PolygonCount == 0 || !Intersects(n, sphere)) return;
                for (int k = n.FirstPolygon, end = k + n.PolygonCount; k < end; k += 4)
                {
                    uint bits = MaybeInReach(k, end, sphere.Center, sphere.Radius - Geometry.Epsilon);
                    while (bits != 0)
                    {
                        int lane = BitOperations.TrailingZeroCount(bits);
                        bits &= bits - 1;
                        int slot = k + lane;
                        if (!InReach(slot, sphere)) continue; // the sphere as the leaf's earlier polygons left it
                        var candidate = _polygons[_leafPolygons[slot]];
                        if (candidate.WalkableHitsSphere(sphere, up, walkableAllowance) && candidate.AdjustSphereToPlane(ref sphere, movement, ref walkInterp))
                        {
                            changed = true;
                            polygon = candidate;
                            // The sphere moved: the slots after this one are screened again, for where it is now.
                            bits = MaybeInReach(k, end, sphere.Center, sphere.Radius - Geometry.Epsilon) & ~((2u << lane) - 1);
                        }
                    }
                }
                return;
            }

            if (!Intersects(n, sphere)) return;
            // The sphere moves as polygons adjust it: the reach is of the sphere as it is at this node.
            float d = SplitDistance(n, sphere.Center);
            float reach = sphere.Radius - Geometry.Epsilon;
            if (d >= reach) index = n.Positive;
            else if (d <= -reach) index = n.Negative;
            else
            {
                FindWalkable(n.Positive, ref sphere, movement, up, walkableAllowance, ref walkInterp, ref polygon, ref changed);
                index = n.Negative;
            }
        }
    }

    // ---------------------------------------------------------------- point_intersects_solid

    /// <summary>
    /// Retail <c>BSPNODE::point_intersects_solid</c>: descend by the sign of the split distance (d &lt; 0 → negative,
    /// no ε, no bounding spheres); the leaf reached answers "has polygons".
    /// </summary>
    public bool PointIntersectsSolid(Vector3 point)
    {
        int i = 0;
        while (i >= 0)
        {
            ref readonly var n = ref _nodes[i];
            if (n.IsLeaf) return n.PolygonCount != 0; // retail BSPLEAF::point_intersects_solid
            i = SplitDistance(n, point) < 0 ? n.Negative : n.Positive;
        }
        return false;
    }
}
