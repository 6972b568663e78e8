using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One node of a BSP tree, serialised pre-order: tag, body, children (positive first), then trailing fields.
/// Which fields are stored depends on the tag and on the <see cref="BspTreeKind"/>:
/// <list type="table">
/// <item><term>internal</term><description>cell: plane, children. physics: plane, children, sphere.
/// drawing: plane, children, sphere, u32 n, n × u16 polygon ids.</description></item>
/// <item><term><c>LEAF</c></term><description>cell and drawing: i32 leaf index. physics: i32 leaf index, i32 solid,
/// sphere, u32 n, n × u16 polygon ids.</description></item>
/// <item><term><c>PORT</c></term><description>cell and physics (as ACE): plane, positive, negative. drawing: plane,
/// positive, negative, sphere, u32 nPolys, u32 nPortals, nPolys × u16 polygon ids, nPortals × <see cref="BspPortalRef"/>.</description></item>
/// </list>
/// Fields a node's tag and tree kind do not store are ignored on write and left at their defaults on read.
/// </summary>
public sealed class BspNode
{
    /// <summary>A leaf with no polygons or portals.</summary>
    public BspNode()
    {
        PolygonIds = [];
        Portals = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private BspNode(Unread _)
    {
    }
#pragma warning restore CS8618

    /// <summary>Deepest nesting accepted (the root is level 1); deeper input is rejected rather than overflowing the stack.</summary>
    public const int MaxDepth = 256;

    /// <summary>Smallest encoding of a whole tree of each kind (a lone <c>LEAF</c>).</summary>
    public static int MinTreeSize(BspTreeKind kind) => kind == BspTreeKind.Physics ? 4 + 4 + 4 + 16 + 4 : 4 + 4;

    /// <summary>Raw tag (see <see cref="BspTag"/>).</summary>
    public uint Tag { get; set; } = BspTag.LEAF;

    /// <summary>Splitting plane (internal and portal nodes).</summary>
    public DatPlane SplittingPlane { get; set; }

    /// <summary>Positive child; present iff the tag says so.</summary>
    public BspNode? PositiveChild { get; set; }

    /// <summary>Negative child; present iff the tag says so.</summary>
    public BspNode? NegativeChild { get; set; }

    /// <summary>Bounding sphere (physics and drawing internal nodes, physics leaves, drawing portals).</summary>
    public DatSphere BoundingSphere { get; set; }

    /// <summary>Polygon ids (drawing internal and portal nodes, physics leaves), keys into the same tree kind's polygons.</summary>
    public ushort[] PolygonIds { get; set; }

    /// <summary>Leaf index (leaves).</summary>
    public int LeafIndex { get; set; }

    /// <summary>Raw solidity of a physics leaf (non-zero = the leaf volume is solid).</summary>
    public int Solid { get; set; }

    /// <summary>Portal references (drawing-tree portal nodes).</summary>
    public BspPortalRef[] Portals { get; set; }

    /// <summary>The tag as its four letters ("BPnN", "LEAF"), for people reading a dump.</summary>
    public string TagName => BspTag.ToAscii(Tag);

    [JsonIgnore]
    public bool IsLeaf => Tag == BspTag.LEAF;

    [JsonIgnore]
    public bool IsPortal => Tag == BspTag.PORT;

    /// <summary>Reads a whole tree of the given kind.</summary>
    public static BspNode Read(ref DatReader r, BspTreeKind kind)
    {
        var t = DatTransfer.Reading(r);
        var node = Transfer(ref t, null, kind);
        r = t.Reader;
        return node;
    }

    /// <summary>Writes this node and its subtree in the encoding of the given tree kind.</summary>
    public void Write(DatWriter w, BspTreeKind kind)
    {
        var t = DatTransfer.Writing(w);
        Transfer(ref t, this, kind);
    }

    /// <summary>A whole tree of the given kind: read (a new tree) or written (<paramref name="tree"/>).</summary>
    internal static BspNode Transfer(ref DatTransfer t, BspNode? tree, BspTreeKind kind)
    {
        CheckKind(kind);
        return TransferNode(ref t, tree, kind, 1);
    }

    /// <summary>
    /// One node and its subtree. The layout: u32 tag; a leaf: i32 leaf index, and in a physics tree i32 solid, sphere,
    /// u32-counted u16 polygon ids. An inner node: plane, the children its tag has (positive first); then nothing
    /// in a cell tree; in a drawing tree a PORT node: sphere, u32 polygon count, u32 portal count, the polygon ids,
    /// the (u16 polygon, u16 portal) refs; any other: sphere, and in a drawing tree u32-counted u16 polygon ids.
    /// </summary>
    private static BspNode TransferNode(ref DatTransfer t, BspNode? value, BspTreeKind kind, int depth)
    {
        var node = TransferNodeFields(ref t, value, kind, depth);
        if (t.IsReading)
        {
            // The lists this node's tag and tree kind do not store (the reading constructor leaves them unset): the shared empty array.
            node.PolygonIds ??= [];
            node.Portals ??= [];
        }
        return node;
    }

    private static BspNode TransferNodeFields(ref DatTransfer t, BspNode? value, BspTreeKind kind, int depth)
    {
        if (depth > MaxDepth)
        {
            throw t.IsReading
                ? t.Error($"a BSP tree at most {MaxDepth} levels deep, but the nesting goes deeper")
                : new InvalidOperationException($"BSP tree deeper than {MaxDepth} levels (or cyclic)");
        }
        int tagOffset = t.Position;
        var node = value ?? new BspNode(default(Unread));
        uint tag = node.Tag = t.U32(node.Tag, "BSP node tag");

        if (tag == BspTag.LEAF)
        {
            node.LeafIndex = t.I32(node.LeafIndex, "BSP leaf index");
            if (kind == BspTreeKind.Physics)
            {
                node.Solid = t.I32(node.Solid, "BSP leaf solid");
                node.BoundingSphere = t.Sphere(node.BoundingSphere, "BSP bounding sphere");
                node.PolygonIds = TransferPolygonIds(ref t, node.PolygonIds);
            }
            return node;
        }

        if (!BspTag.IsKnown(tag))
        {
            if (t.IsWriting) throw new InvalidOperationException($"unknown BSP node tag 0x{tag:X8} (\"{BspTag.ToAscii(tag)}\")");
            throw new DatFormatException(
                $"a BSP node tag (BPnn, BPIn, BpIN, BpnN, BPIN, BPnN, BPOL, BPFL, LEAF, PORT), found 0x{tag:X8} (\"{BspTag.ToAscii(tag)}\")",
                recordId: t.RecordId, payloadOffset: tagOffset);
        }
        if (t.IsWriting)
        {
            node.CheckChild(node.PositiveChild, BspTag.HasPositiveChild(tag), "positive");
            node.CheckChild(node.NegativeChild, BspTag.HasNegativeChild(tag), "negative");
        }

        node.SplittingPlane = t.Plane(node.SplittingPlane, "BSP splitting plane");
        if (BspTag.HasPositiveChild(tag)) node.PositiveChild = TransferNode(ref t, node.PositiveChild, kind, depth + 1);
        if (BspTag.HasNegativeChild(tag)) node.NegativeChild = TransferNode(ref t, node.NegativeChild, kind, depth + 1);

        if (kind == BspTreeKind.Cell) return node;

        if (tag == BspTag.PORT)
        {
            if (kind == BspTreeKind.Drawing)
            {
                node.BoundingSphere = t.Sphere(node.BoundingSphere, "BSP bounding sphere");
                int numPolys = t.Count32(node.PolygonIds?.Length ?? 0, 2, "BSP portal polygon count");
                int numPortals = t.Count32(node.Portals?.Length ?? 0, 4, "BSP portal ref count");
                node.PolygonIds = t.U16Array(node.PolygonIds, numPolys, "BSP portal polygon ids");
                node.Portals = t.BlittedArrayOf(node.Portals, numPortals, 4, "BSP portal refs");
            }
            return node;
        }

        node.BoundingSphere = t.Sphere(node.BoundingSphere, "BSP bounding sphere");
        if (kind == BspTreeKind.Drawing)
            node.PolygonIds = TransferPolygonIds(ref t, node.PolygonIds);
        return node;
    }

    private static ushort[] TransferPolygonIds(ref DatTransfer t, ushort[]? ids)
    {
        int n = t.Count32(ids?.Length ?? 0, 2, "BSP polygon count");
        return t.U16Array(ids, n, "BSP polygon ids");
    }

    private void CheckChild(BspNode? child, bool expected, string side)
    {
        if (expected && child == null)
            throw new InvalidOperationException($"BSP node \"{BspTag.ToAscii(Tag)}\" needs a {side} child but has none");
        if (!expected && child != null)
            throw new InvalidOperationException($"BSP node \"{BspTag.ToAscii(Tag)}\" stores no {side} child but one is set");
    }

    private static void CheckKind(BspTreeKind kind)
    {
        if (kind is not (BspTreeKind.Cell or BspTreeKind.Physics or BspTreeKind.Drawing))
            throw new ArgumentOutOfRangeException(nameof(kind), kind, "not a BSP tree kind");
    }
}
