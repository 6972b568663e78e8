using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;

namespace Lintel.World.Bsp;

/// <summary>
/// Runtime cell BSP (CellStruct.CellBSP): containment only. Read as a chain of half-spaces — only positive
/// children are followed; a missing positive child or a leaf means inside. Flattened into arrays so a query
/// allocates nothing.
/// </summary>
/// <remarks>
/// Nodes are stored pre-order, positive child first, so the positive chain the queries walk is contiguous from
/// index 0. Negative children are kept (for tools) but never consulted, as in retail. A tree whose root is a
/// leaf has no half-spaces: every point is inside and every sphere entirely inside.
/// </remarks>
public sealed class CellBsp
{
    /// <summary>Child index meaning "no child serialised".</summary>
    public const int NoChild = -1;

    /// <summary>Child index meaning "a LEAF node" (inside, for the positive side).</summary>
    public const int LeafChild = -2;

    private readonly Node[] _nodes;

    private CellBsp(Node[] nodes) => _nodes = nodes;

    /// <summary>Estimated managed bytes (for the graph's memory budget).</summary>
    internal long EstimatedBytes => 24 + Caching.MemoryEstimate.Array(_nodes.Length, 24);

    /// <summary>One internal node: its splitting plane and child indices (≥ 0 internal node, else <see cref="NoChild"/> / <see cref="LeafChild"/>).</summary>
    public readonly record struct Node(Vector3 Normal, float D, int Positive, int Negative);

    /// <summary>The flattened internal nodes; index 0 is the root unless the tree is a lone leaf (then empty).</summary>
    public ReadOnlySpan<Node> Nodes => _nodes;

    /// <summary>Builds the runtime tree from a parsed cell-kind BSP.</summary>
    public static CellBsp FromDat(BspNode root)
    {
        ArgumentNullException.ThrowIfNull(root);
        var nodes = new List<Node>();
        Flatten(root, nodes, 1);
        return new CellBsp([.. nodes]);
    }

    // Pre-order, positive first. Returns the child index to store in the parent.
    private static int Flatten(BspNode node, List<Node> nodes, int depth)
    {
        if (node.IsLeaf) return LeafChild;
        if (depth > BspNode.MaxDepth)
            throw new WorldDataException($"cell BSP deeper than {BspNode.MaxDepth} levels (or cyclic)");
        int index = nodes.Count;
        nodes.Add(default);
        int pos = node.PositiveChild is { } p ? Flatten(p, nodes, depth + 1) : NoChild;
        int neg = node.NegativeChild is { } q ? Flatten(q, nodes, depth + 1) : NoChild;
        var plane = node.SplittingPlane;
        nodes[index] = new Node(plane.Normal, plane.D, pos, neg);
        return index;
    }

    /// <summary>Retail <c>BSPTREE::point_inside_cell_bsp</c>: Front or Close continue positive; Behind is outside.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public bool PointInCell(Vector3 local)
    {
        var nodes = _nodes;
        int i = nodes.Length == 0 ? NoChild : 0;
        while (i >= 0)
        {
            ref readonly var n = ref nodes[i];
            // retail BSPNODE::point_inside_cell_bsp: Behind (d < −ε) is outside; Close counts as inside.
            if (Vector3.Dot(n.Normal, local) + n.D < -Geometry.Epsilon) return false;
            i = n.Positive;
        }
        return true;
    }

    /// <summary>Retail <c>BSPNODE::sphere_intersects_cell_bsp</c> with margin r + 0.01.</summary>
    /// <remarks>
    /// With m = r + 0.01 at each chain node: d ≤ −m is Outside; d ≥ m continues (EntirelyInside at the chain's end);
    /// otherwise the sphere straddles, and the rest of the chain can only answer Outside or PartiallyInside. The
    /// recursion is unrolled into one pass with a "straddled" flag, which gives the same answers.
    /// </remarks>
    [MethodImpl(SweepCompilation.HotInline)]
    public BoundingType SphereIntersectsCell(Vector3 center, float radius)
    {
        float margin = radius + Geometry.CellSphereMargin;
        var nodes = _nodes;
        bool straddles = false;
        int i = nodes.Length == 0 ? NoChild : 0;
        while (i >= 0)
        {
            ref readonly var n = ref nodes[i];
            float d = Vector3.Dot(n.Normal, center) + n.D;
            if (d <= -margin) return BoundingType.Outside;
            if (d < margin) straddles = true;
            i = n.Positive;
        }
        return straddles ? BoundingType.PartiallyInside : BoundingType.EntirelyInside;
    }

    /// <summary>False as soon as some node has every corner Behind.</summary>
    /// <remarks>Retail <c>BSPNODE::box_intersects_cell_bsp</c> (generalised to any corner set; an empty set intersects nothing).</remarks>
    public bool BoxIntersectsCell(ReadOnlySpan<Vector3> corners)
    {
        if (corners.IsEmpty) return false;
        var nodes = _nodes;
        int i = nodes.Length == 0 ? NoChild : 0;
        while (i >= 0)
        {
            ref readonly var n = ref nodes[i];
            bool allBehind = true;
            foreach (var c in corners)
            {
                if (Vector3.Dot(n.Normal, c) + n.D >= -Geometry.Epsilon)
                {
                    allBehind = false;
                    break;
                }
            }
            if (allBehind) return false;
            i = n.Positive;
        }
        return true;
    }

    /// <summary>Retail <c>BSPNODE::box_intersects_cell_bsp</c> for an axis-aligned box (its eight corners).</summary>
    public bool BoxIntersectsCell(Vector3 min, Vector3 max)
    {
        Span<Vector3> corners =
        [
            min,
            new(max.X, min.Y, min.Z),
            new(min.X, max.Y, min.Z),
            new(max.X, max.Y, min.Z),
            new(min.X, min.Y, max.Z),
            new(max.X, min.Y, max.Z),
            new(min.X, max.Y, max.Z),
            max,
        ];
        return BoxIntersectsCell(corners);
    }
}
