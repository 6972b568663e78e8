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
    public List<ushort> PolygonIds { get; set; } = [];

    /// <summary>Leaf index (leaves).</summary>
    public int LeafIndex { get; set; }

    /// <summary>Raw solidity of a physics leaf (non-zero = the leaf volume is solid).</summary>
    public int Solid { get; set; }

    /// <summary>Portal references (drawing-tree portal nodes).</summary>
    public List<BspPortalRef> Portals { get; set; } = [];

    /// <summary>The tag as its four letters ("BPnN", "LEAF"), for people reading a dump.</summary>
    public string TagName => BspTag.ToAscii(Tag);

    [JsonIgnore]
    public bool IsLeaf => Tag == BspTag.LEAF;

    [JsonIgnore]
    public bool IsPortal => Tag == BspTag.PORT;

    /// <summary>Reads a whole tree of the given kind.</summary>
    public static BspNode Read(ref DatReader r, BspTreeKind kind)
    {
        CheckKind(kind);
        return ReadNode(ref r, kind, 1);
    }

    private static BspNode ReadNode(ref DatReader r, BspTreeKind kind, int depth)
    {
        if (depth > MaxDepth)
            throw r.Error($"a BSP tree at most {MaxDepth} levels deep, but the nesting goes deeper");
        int tagOffset = r.Position;
        uint tag = r.ReadUInt32("BSP node tag");
        var node = new BspNode { Tag = tag };

        if (tag == BspTag.LEAF)
        {
            node.LeafIndex = r.ReadInt32("BSP leaf index");
            if (kind == BspTreeKind.Physics)
            {
                node.Solid = r.ReadInt32("BSP leaf solid");
                node.BoundingSphere = GeometryIO.ReadSphere(ref r, "BSP bounding sphere");
                node.PolygonIds = ReadPolygonIds(ref r);
            }
            return node;
        }

        if (!BspTag.IsKnown(tag))
            throw new DatFormatException(
                $"a BSP node tag (BPnn, BPIn, BpIN, BpnN, BPIN, BPnN, BPOL, BPFL, LEAF, PORT), found 0x{tag:X8} (\"{BspTag.ToAscii(tag)}\")",
                recordId: r.RecordId, payloadOffset: tagOffset);

        node.SplittingPlane = GeometryIO.ReadPlane(ref r, "BSP splitting plane");
        if (BspTag.HasPositiveChild(tag)) node.PositiveChild = ReadNode(ref r, kind, depth + 1);
        if (BspTag.HasNegativeChild(tag)) node.NegativeChild = ReadNode(ref r, kind, depth + 1);

        if (kind == BspTreeKind.Cell) return node;

        if (tag == BspTag.PORT)
        {
            if (kind == BspTreeKind.Drawing)
            {
                node.BoundingSphere = GeometryIO.ReadSphere(ref r, "BSP bounding sphere");
                int numPolys = r.ReadCount32(2, "BSP portal polygon count");
                int numPortals = r.ReadCount32(4, "BSP portal ref count");
                node.PolygonIds = GeometryIO.ReadUInt16List(ref r, numPolys, "BSP portal polygon ids");
                numPortals = r.CheckCount(numPortals, 4, "BSP portal refs");
                var portals = new List<BspPortalRef>(numPortals);
                for (int i = 0; i < numPortals; i++)
                    portals.Add(new BspPortalRef(r.ReadUInt16("portal polygon id"), r.ReadUInt16("portal index")));
                node.Portals = portals;
            }
            return node;
        }

        node.BoundingSphere = GeometryIO.ReadSphere(ref r, "BSP bounding sphere");
        if (kind == BspTreeKind.Drawing)
            node.PolygonIds = ReadPolygonIds(ref r);
        return node;
    }

    private static List<ushort> ReadPolygonIds(ref DatReader r)
    {
        int n = r.ReadCount32(2, "BSP polygon count");
        return GeometryIO.ReadUInt16List(ref r, n, "BSP polygon ids");
    }

    /// <summary>Writes this node and its subtree in the encoding of the given tree kind.</summary>
    public void Write(DatWriter w, BspTreeKind kind)
    {
        CheckKind(kind);
        WriteNode(w, kind, 1);
    }

    private void WriteNode(DatWriter w, BspTreeKind kind, int depth)
    {
        if (depth > MaxDepth)
            throw new InvalidOperationException($"BSP tree deeper than {MaxDepth} levels (or cyclic)");
        w.WriteUInt32(Tag);

        if (Tag == BspTag.LEAF)
        {
            w.WriteInt32(LeafIndex);
            if (kind == BspTreeKind.Physics)
            {
                w.WriteInt32(Solid);
                w.WriteSphere(BoundingSphere);
                w.WriteUInt32((uint)PolygonIds.Count);
                GeometryIO.WriteUInt16List(w, PolygonIds);
            }
            return;
        }

        if (!BspTag.IsKnown(Tag))
            throw new InvalidOperationException($"unknown BSP node tag 0x{Tag:X8} (\"{BspTag.ToAscii(Tag)}\")");
        CheckChild(PositiveChild, BspTag.HasPositiveChild(Tag), "positive");
        CheckChild(NegativeChild, BspTag.HasNegativeChild(Tag), "negative");

        w.WritePlane(SplittingPlane);
        PositiveChild?.WriteNode(w, kind, depth + 1);
        NegativeChild?.WriteNode(w, kind, depth + 1);

        if (kind == BspTreeKind.Cell) return;

        if (Tag == BspTag.PORT)
        {
            if (kind == BspTreeKind.Drawing)
            {
                w.WriteSphere(BoundingSphere);
                w.WriteUInt32((uint)PolygonIds.Count);
                w.WriteUInt32((uint)Portals.Count);
                GeometryIO.WriteUInt16List(w, PolygonIds);
                foreach (var p in Portals)
                {
                    w.WriteUInt16(p.PolygonId);
                    w.WriteUInt16(p.PortalIndex);
                }
            }
            return;
        }

        w.WriteSphere(BoundingSphere);
        if (kind == BspTreeKind.Drawing)
        {
            w.WriteUInt32((uint)PolygonIds.Count);
            GeometryIO.WriteUInt16List(w, PolygonIds);
        }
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
