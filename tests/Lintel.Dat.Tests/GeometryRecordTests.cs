using System.Buffers.Binary;
using System.Numerics;
using System.Text.Json;
using CsCheck;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Geometry records of the portal dat (spec §3.1–3.6): VertexArray, Polygon, the three BSP encodings, CellStruct,
/// Environment and GfxObj. Byte vectors are written by hand from the spec, one field per line.
/// </summary>
public class GeometryRecordTests
{
    // BSP tags as they appear on disk: the u32 four-character code little-endian, so the ASCII is reversed.
    private const string LEAF = "46 41 45 4C"; // "FAEL" = 0x4C454146
    private const string PORT = "54 52 4F 50"; // "TROP" = 0x504F5254
    private const string BPnn = "6E 6E 50 42"; // "nnPB" = 0x42506E6E
    private const string BPIn = "6E 49 50 42"; // "nIPB" = 0x4250496E
    private const string BpnN = "4E 6E 70 42"; // "NnpB" = 0x42706E4E
    private const string BPIN = "4E 49 50 42"; // "NIPB" = 0x4250494E
    private const string BPOL = "4C 4F 50 42"; // "LOPB" = 0x42504F4C

    private static readonly JsonSerializerOptions Json = new() { IncludeFields = true };

    /// <summary>A little-endian byte builder for hand-written vectors (independent of <see cref="DatWriter"/>); <see cref="GeometryPinTests"/> uses it too.</summary>
    internal sealed class Bytes
    {
        private readonly List<byte> _b = [];

        public int Length => _b.Count;

        public Bytes Hex(string hex)
        {
            _b.AddRange(Convert.FromHexString(hex.Replace(" ", "")));
            return this;
        }

        public Bytes U8(byte v)
        {
            _b.Add(v);
            return this;
        }

        public Bytes U16(ushort v)
        {
            Span<byte> s = stackalloc byte[2];
            BinaryPrimitives.WriteUInt16LittleEndian(s, v);
            _b.AddRange(s);
            return this;
        }

        public Bytes I16(short v) => U16((ushort)v);

        public Bytes U32(uint v)
        {
            Span<byte> s = stackalloc byte[4];
            BinaryPrimitives.WriteUInt32LittleEndian(s, v);
            _b.AddRange(s);
            return this;
        }

        public Bytes I32(int v) => U32((uint)v);

        public Bytes F32(float v) => U32(BitConverter.SingleToUInt32Bits(v));

        public Bytes Vec(float x, float y, float z) => F32(x).F32(y).F32(z);

        /// <summary>Plane: normal then D (16 bytes).</summary>
        public Bytes Plane(float nx, float ny, float nz, float d) => Vec(nx, ny, nz).F32(d);

        /// <summary>Sphere: centre then radius (16 bytes).</summary>
        public Bytes Sphere(float x, float y, float z, float r) => Vec(x, y, z).F32(r);

        /// <summary>Hand-counted pad4: appends <paramref name="n"/> zeros and checks the result is aligned.</summary>
        public Bytes Pad(int n)
        {
            for (int i = 0; i < n; i++) _b.Add(0);
            Assert.True(_b.Count % 4 == 0, $"hand-counted padding of {n} leaves length {_b.Count}");
            return this;
        }

        public byte[] ToArray() => [.. _b];
    }

    private static string HexOf(byte[] b) => Convert.ToHexString(b);

    private static string Written(Action<DatWriter> write)
    {
        var w = new DatWriter();
        write(w);
        return Convert.ToHexString(w.WrittenSpan);
    }

    // ---------------------------------------------------------------- Polygon

    [Fact]
    public void Polygon_no_pos_uvs_with_clockwise_sides_has_only_negative_uvs()
    {
        var bytes = new Bytes()
            .U8(3)           // numVertices = 3
            .U8(0x04)        // stippling = NoPos
            .I32(2)          // sides type = 2 (clockwise)
            .I16(1)          // pos surface = 1
            .I16(2)          // neg surface = 2
            .U16(10).U16(11).U16(12) // vertex ids
                                     // (no pos UV indices: stippling & 0x04)
            .U8(0).U8(1).U8(2) // neg UV indices (sides == 2 and stippling & 0x08 clear)
            .ToArray();
        var r = new DatReader(bytes);
        var p = Polygon.Read(ref r);
        Assert.True(r.AtEnd);
        Assert.Equal(0x04, p.Stippling);
        Assert.Equal(2, p.SidesType);
        Assert.Equal(1, p.PosSurface);
        Assert.Equal(2, p.NegSurface);
        Assert.Equal([10, 11, 12], p.VertexIds);
        Assert.Empty(p.PosUVIndices);
        Assert.Equal([0, 1, 2], p.NegUVIndices);
        Assert.False(p.HasPosUVIndices);
        Assert.True(p.HasNegUVIndices);
        Assert.Equal(HexOf(bytes), Written(p.Write));
    }

    [Theory]
    // stippling, sides, expect pos list, expect neg list
    [InlineData(0x00, 2, true, true)]
    [InlineData(0x08, 2, true, false)]
    [InlineData(0x0C, 2, false, false)]
    [InlineData(0x00, 1, true, false)]
    [InlineData(0x00, 3, true, false)]
    [InlineData(0x14, 2, false, true)]  // "NoUVS" includes 0x04 only; 0x10 kept raw
    [InlineData(0x10, 0, true, false)]
    public void Polygon_uv_lists_follow_stippling_and_sides(byte stippling, int sides, bool pos, bool neg)
    {
        var b = new Bytes()
            .U8(2)                // numVertices = 2
            .U8(stippling)        // stippling
            .I32(sides)           // sides type
            .I16(-1)              // pos surface = -1
            .I16(7)               // neg surface = 7
            .U16(0x0102).U16(0xFFFF); // vertex ids (0xFFFF = i16 -1 on disk, same bits)
        if (pos) b.U8(5).U8(6);   // pos UV indices
        if (neg) b.U8(7).U8(8);   // neg UV indices
        var bytes = b.ToArray();
        var r = new DatReader(bytes);
        var p = Polygon.Read(ref r);
        Assert.True(r.AtEnd);
        Assert.Equal(pos ? 2 : 0, p.PosUVIndices.Length);
        Assert.Equal(neg ? 2 : 0, p.NegUVIndices.Length);
        Assert.Equal(HexOf(bytes), Written(p.Write));
    }

    [Fact]
    public void Polygon_write_rejects_lists_that_disagree_with_flags()
    {
        var p = new Polygon { Stippling = 0x04, SidesType = 2, VertexIds = [1, 2], PosUVIndices = [0, 0], NegUVIndices = [0, 0] };
        Assert.Throws<InvalidOperationException>(() => p.Write(new DatWriter()));
        p.PosUVIndices = [];
        p.NegUVIndices = [0];
        Assert.Throws<InvalidOperationException>(() => p.Write(new DatWriter()));
        p.NegUVIndices = [0, 0];
        p.Write(new DatWriter());
        var tooMany = new Polygon { Stippling = 0x0C, VertexIds = [.. Enumerable.Range(0, 256).Select(i => (ushort)i)] };
        Assert.Throws<InvalidOperationException>(() => tooMany.Write(new DatWriter()));
    }

    private static readonly Gen<Polygon> GenPolygon =
        from n in Gens.Weighted<int>((6, Gen.Int[0, 8]), (1, Gen.Int[0, 255]))
        from stippling in Gens.Weighted<byte>((3, Gens.Values<byte>(0x00, 0x04, 0x08, 0x0C, 0x14, 0x01, 0x02, 0x03)), (1, Gen.Byte))
        from sides in Gens.Weighted<int>((6, Gen.Int[0, 3]), (1, Gen.Int))
        from id in Gen.UShort
        from posSurface in Gen.Short
        from negSurface in Gen.Short
        from ids in Gen.UShort.Array[n]
        from posUv in Gen.Byte.Array[n]
        from negUv in Gen.Byte.Array[n]
        select new Polygon
        {
            Id = id,
            Stippling = stippling,
            SidesType = sides,
            PosSurface = posSurface,
            NegSurface = negSurface,
            VertexIds = ids,
            PosUVIndices = (stippling & 0x04) == 0 ? posUv : [],
            NegUVIndices = sides == 2 && (stippling & 0x08) == 0 ? negUv : [],
        };

    [Fact]
    public void Polygon_property_round_trip()
    {
        GenPolygon.List[0, 6].Sample(polys =>
        {
            var w = new DatWriter();
            Polygon.WriteKeyedList(w, polys);
            var bytes = w.ToArray();
            var r = new DatReader(bytes);
            var back = Polygon.ReadKeyedList(ref r, polys.Count, "polygons");
            Assert.True(r.AtEnd);
            Assert.Equal(JsonSerializer.Serialize(polys, Json), JsonSerializer.Serialize(back, Json));
            var w2 = new DatWriter();
            Polygon.WriteKeyedList(w2, back);
            Assert.Equal(HexOf(bytes), HexOf(w2.ToArray()));
        }, iter: 500);
    }

    [Fact]
    public void Polygon_property_any_parse_of_random_bytes_writes_back_what_it_consumed()
    {
        Gen.Byte.Array[0, 64].Sample(bytes =>
        {
            Polygon p;
            int consumed;
            try
            {
                var r = new DatReader(bytes);
                p = Polygon.Read(ref r);
                consumed = r.Position;
            }
            catch (DatFormatException)
            {
                return;
            }
            Assert.Equal(Convert.ToHexString(bytes, 0, consumed), Written(p.Write));
        }, iter: 2000);
    }

    // ---------------------------------------------------------------- VertexArray

    [Fact]
    public void VertexArray_keeps_ids_type_and_uvs()
    {
        var bytes = new Bytes()
            .I32(1)                      // vertex type = 1 (CSWVertexType)
            .U32(2)                      // numVertices = 2
            .U16(5)                      // vertex id 5
            .U16(2)                      //   numUVs = 2
            .Vec(1, 2, 3)                //   position
            .Vec(0, 0, 1)                //   normal
            .F32(0.25f).F32(0.75f)       //   UV 0
            .F32(1).F32(0)               //   UV 1
            .U16(3)                      // vertex id 3
            .U16(0)                      //   numUVs = 0
            .Vec(-1, -2, -3)             //   position
            .Vec(1, 0, 0)                //   normal
            .ToArray();
        var r = new DatReader(bytes);
        var va = VertexArray.Read(ref r);
        Assert.True(r.AtEnd);
        Assert.Equal(1, va.VertexType);
        Assert.Equal([5, 3], va.Vertices.Select(v => v.Id));
        Assert.Equal(new Vector2(0.25f, 0.75f), va.Vertices[0].UVs[0]);
        Assert.Equal(new Vector3(-1, -2, -3), va.Find(3)!.Value.Position);
        Assert.Null(va.Find(4));
        Assert.Equal(HexOf(bytes), Written(va.Write));
    }

    [Fact]
    public void VertexArray_keeps_unexpected_vertex_type_raw()
    {
        var bytes = new Bytes().I32(7).U32(0).ToArray(); // vertex type 7 (not 1), no vertices
        var r = new DatReader(bytes);
        var va = VertexArray.Read(ref r);
        Assert.Equal(7, va.VertexType);
        Assert.Equal(HexOf(bytes), Written(va.Write));
    }

    [Fact]
    public void VertexArray_hostile_count_is_rejected_before_allocation()
    {
        var bytes = new Bytes().I32(1).U32(0x7FFFFFFF).ToArray(); // count far beyond the payload
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(bytes);
            VertexArray.Read(ref r);
        });
        Assert.Contains("vertex count", ex.Message);
    }

    // ---------------------------------------------------------------- BSP

    [Fact]
    public void Leaf_tag_in_cell_tree_is_leaf_index_only()
    {
        var bytes = new Bytes()
            .Hex(LEAF)  // tag LEAF, bytes 46 41 45 4C
            .I32(7)     // leaf index
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Cell);
        Assert.True(r.AtEnd);
        Assert.Equal(BspTag.LEAF, n.Tag);
        Assert.True(n.IsLeaf);
        Assert.Equal(7, n.LeafIndex);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Cell)));
    }

    [Fact]
    public void Leaf_tag_in_physics_tree_has_solid_sphere_and_polygons()
    {
        var bytes = new Bytes()
            .Hex(LEAF)              // tag LEAF, bytes 46 41 45 4C
            .I32(7)                 // leaf index
            .I32(1)                 // solid
            .Sphere(1, 2, 3, 4)     // bounding sphere
            .U32(2)                 // numPolys
            .U16(3).U16(5)          // polygon ids
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Physics);
        Assert.True(r.AtEnd);
        Assert.Equal(BspTag.LEAF, n.Tag);
        Assert.Equal(7, n.LeafIndex);
        Assert.Equal(1, n.Solid);
        Assert.Equal(new DatSphere(new Vector3(1, 2, 3), 4), n.BoundingSphere);
        Assert.Equal([3, 5], n.PolygonIds);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Physics)));
    }

    [Fact]
    public void Leaf_tag_in_drawing_tree_is_leaf_index_only()
    {
        var bytes = new Bytes()
            .Hex(LEAF)  // tag LEAF, bytes 46 41 45 4C
            .I32(-3)    // leaf index
            .Hex("AA BB") // trailing bytes that belong to whatever follows the tree
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Drawing);
        Assert.Equal(8, r.Position);
        Assert.Equal(-3, n.LeafIndex);
        Assert.Equal(HexOf(bytes[..8]), Written(w => n.Write(w, BspTreeKind.Drawing)));
    }

    [Fact]
    public void Port_in_cell_tree_is_plane_and_two_children()
    {
        var bytes = new Bytes()
            .Hex(PORT)              // tag PORT
            .Plane(0, 1, 0, -2)     // splitting plane
            .Hex(LEAF).I32(0)       // positive child: LEAF 0
            .Hex(LEAF).I32(1)       // negative child: LEAF 1
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Cell);
        Assert.True(r.AtEnd);
        Assert.True(n.IsPortal);
        Assert.Equal(new DatPlane(Vector3.UnitY, -2), n.SplittingPlane);
        Assert.Equal(0, n.PositiveChild!.LeafIndex);
        Assert.Equal(1, n.NegativeChild!.LeafIndex);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Cell)));
    }

    [Fact]
    public void Port_in_physics_tree_is_plane_and_two_children_without_sphere()
    {
        var bytes = new Bytes()
            .Hex(PORT)                      // tag PORT
            .Plane(1, 0, 0, 0)              // splitting plane
            .Hex(LEAF).I32(0).I32(1)        // positive: LEAF 0, solid 1,
            .Sphere(0, 0, 0, 1).U32(0)      //   sphere, no polygons
            .Hex(LEAF).I32(1).I32(0)        // negative: LEAF 1, solid 0,
            .Sphere(0, 0, 0, 2).U32(1).U16(9) // sphere, 1 polygon: 9
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Physics);
        Assert.True(r.AtEnd);
        Assert.Equal([9], n.NegativeChild!.PolygonIds);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Physics)));
    }

    [Fact]
    public void Port_in_drawing_tree_has_sphere_polygons_and_portal_refs()
    {
        var bytes = new Bytes()
            .Hex(PORT)              // tag PORT
            .Plane(0, 0, 1, 5)      // splitting plane
            .Hex(LEAF).I32(0)       // positive child: LEAF 0
            .Hex(LEAF).I32(1)       // negative child: LEAF 1
            .Sphere(1, 1, 1, 10)    // bounding sphere
            .U32(1)                 // numPolys
            .U32(2)                 // numPortals
            .U16(4)                 // polygon id 4
            .U16(4).U16(0)          // portal ref: polygon 4, portal index 0
            .U16(6).U16(1)          // portal ref: polygon 6, portal index 1
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Drawing);
        Assert.True(r.AtEnd);
        Assert.Equal([4], n.PolygonIds);
        Assert.Equal([new BspPortalRef(4, 0), new BspPortalRef(6, 1)], n.Portals);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Drawing)));
    }

    [Fact]
    public void Internal_node_bodies_differ_by_tree_kind()
    {
        // BPIn: positive child only.
        var cell = new Bytes()
            .Hex(BPIn).Plane(0, 0, 1, 0)  // tag, plane
            .Hex(LEAF).I32(2)             // positive child
            .ToArray();
        var physics = new Bytes()
            .Hex(BPIn).Plane(0, 0, 1, 0)  // tag, plane
            .Hex(LEAF).I32(2).I32(0).Sphere(0, 0, 0, 0).U32(0) // positive child (physics leaf)
            .Sphere(0, 0, 0, 3)           // bounding sphere
            .ToArray();
        var drawing = new Bytes()
            .Hex(BPIn).Plane(0, 0, 1, 0)  // tag, plane
            .Hex(LEAF).I32(2)             // positive child
            .Sphere(0, 0, 0, 3)           // bounding sphere
            .U32(2).U16(1).U16(2)         // in-plane polygons
            .ToArray();
        foreach (var (bytes, kind) in new[] { (cell, BspTreeKind.Cell), (physics, BspTreeKind.Physics), (drawing, BspTreeKind.Drawing) })
        {
            var r = new DatReader(bytes);
            var n = BspNode.Read(ref r, kind);
            Assert.True(r.AtEnd, kind.ToString());
            Assert.NotNull(n.PositiveChild);
            Assert.Null(n.NegativeChild);
            Assert.Equal(HexOf(bytes), Written(w => n.Write(w, kind)));
        }
    }

    [Fact]
    public void Bpol_is_an_internal_node_without_children()
    {
        var bytes = new Bytes()
            .Hex(BPOL)              // tag BPOL
            .Plane(1, 0, 0, 1)      // plane
            .Sphere(0, 0, 0, 1)     // bounding sphere (physics)
            .ToArray();
        var r = new DatReader(bytes);
        var n = BspNode.Read(ref r, BspTreeKind.Physics);
        Assert.True(r.AtEnd);
        Assert.Null(n.PositiveChild);
        Assert.Null(n.NegativeChild);
        Assert.Equal(HexOf(bytes), Written(w => n.Write(w, BspTreeKind.Physics)));
    }

    [Theory]
    [InlineData(BspTreeKind.Cell)]
    [InlineData(BspTreeKind.Physics)]
    [InlineData(BspTreeKind.Drawing)]
    public void Unknown_bsp_tag_throws_naming_the_tag(BspTreeKind kind)
    {
        var bytes = new Bytes()
            .Hex(BPnn).Plane(0, 0, 1, 0) // tag BPnn, plane (20 bytes)
            .Hex("58 59 5A 41")          // positive child tag 0x415A5958 = "AZYX": unknown
            .Plane(0, 0, 0, 0)
            .ToArray();
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var r = new DatReader(bytes, 0x01001234);
            BspNode.Read(ref r, kind);
        });
        Assert.Contains("0x415A5958", ex.Message);
        Assert.Contains("AZYX", ex.Message);
        Assert.Contains("BSP node tag", ex.Message);
        Assert.Equal(20, ex.PayloadOffset);
        Assert.Equal(0x01001234u, ex.RecordId);
    }

    /// <summary>A cell tree of <paramref name="internalNodes"/> nodes tagged <paramref name="tag"/> (one child each), then a leaf.</summary>
    private static byte[] CellChain(int internalNodes, string tag = BPnn)
    {
        var b = new Bytes();
        for (int i = 0; i < internalNodes; i++)
            b.Hex(tag).Plane(0, 0, 1, i); // tag, plane; the one child follows
        return b.Hex(LEAF).I32(0).ToArray(); // the deepest node
    }

    [Theory]
    [InlineData(BPnn, true)]  // a chain of positive children
    [InlineData(BpnN, false)] // a chain of negative children
    public void Bsp_depth_is_limited(string tag, bool positive)
    {
        var ok = CellChain(BspNode.MaxDepth - 1, tag); // 256 levels including the leaf
        var r = new DatReader(ok);
        var root = BspNode.Read(ref r, BspTreeKind.Cell);
        Assert.True(r.AtEnd);
        Assert.Equal(HexOf(ok), Written(w => root.Write(w, BspTreeKind.Cell)));

        var tooDeep = CellChain(BspNode.MaxDepth, tag); // 257 levels
        var ex = Assert.Throws<DatFormatException>(() =>
        {
            var r2 = new DatReader(tooDeep, 0x0D000042);
            BspNode.Read(ref r2, BspTreeKind.Cell);
        });
        Assert.Contains("256", ex.Message);
        Assert.Equal(0x0D000042u, ex.RecordId);
        Assert.Equal(20 * BspNode.MaxDepth, ex.PayloadOffset); // the 257th node's tag

        // The same limit on write: one more level above the 256 that wrote is refused, naming the limit.
        var deeper = new BspNode { Tag = root.Tag, PositiveChild = positive ? root : null, NegativeChild = positive ? null : root };
        var wex = Assert.Throws<InvalidOperationException>(() => deeper.Write(new DatWriter(), BspTreeKind.Cell));
        Assert.Contains("256", wex.Message);

        var hostile = CellChain(200_000, tag); // would overflow the stack without the guard
        Assert.Throws<DatFormatException>(() =>
        {
            var r3 = new DatReader(hostile);
            BspNode.Read(ref r3, BspTreeKind.Cell);
        });
    }

    [Fact]
    public void Bsp_write_refuses_a_cyclic_tree()
    {
        var node = new BspNode { Tag = BspTag.BPnn };
        node.PositiveChild = node;
        var ex = Assert.Throws<InvalidOperationException>(() => node.Write(new DatWriter(), BspTreeKind.Physics));
        Assert.Contains("cyclic", ex.Message);
    }

    [Fact]
    public void Bsp_write_rejects_children_that_disagree_with_the_tag()
    {
        var leaf = new BspNode { Tag = BspTag.LEAF };
        Assert.Throws<InvalidOperationException>(() => new BspNode { Tag = BspTag.BPnn }.Write(new DatWriter(), BspTreeKind.Cell));
        Assert.Throws<InvalidOperationException>(() =>
            new BspNode { Tag = BspTag.BPnn, PositiveChild = leaf, NegativeChild = leaf }.Write(new DatWriter(), BspTreeKind.Cell));
        Assert.Throws<InvalidOperationException>(() => new BspNode { Tag = 0x58585858 }.Write(new DatWriter(), BspTreeKind.Cell));
        new BspNode { Tag = BspTag.PORT, PositiveChild = leaf, NegativeChild = leaf }.Write(new DatWriter(), BspTreeKind.Drawing);
    }

    private static readonly Gen<float> GenF = Gen.Single[-100, 100];

    private static readonly Gen<DatPlane> GenPlane =
        from x in GenF from y in GenF from z in GenF from d in GenF select new DatPlane(new Vector3(x, y, z), d);

    private static readonly Gen<DatSphere> GenSphere =
        from x in GenF from y in GenF from z in GenF from rad in GenF select new DatSphere(new Vector3(x, y, z), rad);

    private static readonly Gen<BspPortalRef> GenPortalRef =
        from a in Gen.UShort from b in Gen.UShort select new BspPortalRef(a, b);

    private static readonly uint[] InternalTags =
        [BspTag.BPnn, BspTag.BPIn, BspTag.BpIN, BspTag.BpnN, BspTag.BPIN, BspTag.BPnN, BspTag.BPOL, BspTag.BPFL, BspTag.PORT];

    /// <summary>Random trees holding only the fields the tree kind stores (so a parsed copy compares equal).</summary>
    private static Gen<BspNode> GenNode(BspTreeKind kind, int depth)
    {
        bool physics = kind == BspTreeKind.Physics, drawing = kind == BspTreeKind.Drawing;
        var leaf =
            from leafIndex in Gen.Int
            from solid in Gen.Int
            from sphere in GenSphere
            from polys in Gen.UShort.Array[0, 4]
            select new BspNode
            {
                Tag = BspTag.LEAF,
                LeafIndex = leafIndex,
                Solid = physics ? solid : 0,
                BoundingSphere = physics ? sphere : default,
                PolygonIds = physics ? polys : [],
            };
        if (depth >= 5) return leaf;
        var inner =
            from tag in Gens.Values(InternalTags)
            from plane in GenPlane
            from pos in BspTag.HasPositiveChild(tag) ? GenNode(kind, depth + 1).Select(n => (BspNode?)n) : Gen.Const<BspNode?>(() => null)
            from neg in BspTag.HasNegativeChild(tag) ? GenNode(kind, depth + 1).Select(n => (BspNode?)n) : Gen.Const<BspNode?>(() => null)
            from sphere in GenSphere
            from polys in Gen.UShort.Array[0, 4]
            from portals in GenPortalRef.Array[0, 3]
            let port = tag == BspTag.PORT
            select new BspNode
            {
                Tag = tag,
                SplittingPlane = plane,
                PositiveChild = pos,
                NegativeChild = neg,
                BoundingSphere = (physics && !port) || drawing ? sphere : default,
                PolygonIds = drawing ? polys : [],
                Portals = drawing && port ? portals : [],
            };
        return Gens.Weighted<BspNode>((2, leaf), (3, inner));
    }

    [Theory]
    [InlineData(BspTreeKind.Cell)]
    [InlineData(BspTreeKind.Physics)]
    [InlineData(BspTreeKind.Drawing)]
    public void Bsp_property_round_trip(BspTreeKind kind)
    {
        GenNode(kind, 1).Sample(tree =>
        {
            var w = new DatWriter();
            tree.Write(w, kind);
            var bytes = w.ToArray();
            var r = new DatReader(bytes);
            var back = BspNode.Read(ref r, kind);
            Assert.True(r.AtEnd);
            Assert.Equal(JsonSerializer.Serialize(tree, Json), JsonSerializer.Serialize(back, Json));
            Assert.Equal(HexOf(bytes), Written(w2 => back.Write(w2, kind)));
        }, iter: 300);
    }

    // ---------------------------------------------------------------- CellStruct / Environment

    /// <summary>
    /// Environment 0x0D000123 with two CellStructs: key 7 (drawing, cell and physics trees with PORT nodes,
    /// padding after the portal list and at the end) and key 9 (no drawing tree, padding at the end).
    /// </summary>
    private static byte[] EnvironmentVector()
    {
        var b = new Bytes()
            .U32(0x0D000123)        // Id
            .U32(2)                 // numCells
            .U32(7)                 // key 7
                                    // --- CellStruct 7 ---
            .U32(2)                 // numPolygons
            .U32(1)                 // numPhysicsPolygons
            .U32(1)                 // numPortals
            .I32(1)                 // VertexArray: vertex type 1
            .U32(3)                 // numVertices
            .U16(0).U16(1)          // vertex 0, 1 UV
            .Vec(0, 0, 0).Vec(0, 0, 1).F32(0).F32(0)
            .U16(1).U16(0)          // vertex 1, no UVs
            .Vec(1, 0, 0).Vec(0, 0, 1)
            .U16(2).U16(2)          // vertex 2, 2 UVs
            .Vec(0, 1, 0).Vec(0, 0, 1).F32(0).F32(1).F32(1).F32(1)
            .U16(0)                 // polygon key 0
            .U8(3).U8(0x00).I32(2)  //   3 vertices, stippling 0, sides 2 (clockwise)
            .I16(0).I16(1)          //   pos / neg surface
            .U16(0).U16(1).U16(2)   //   vertex ids
            .U8(0).U8(0).U8(1)      //   pos UV indices
            .U8(0).U8(0).U8(0)      //   neg UV indices
            .U16(1)                 // polygon key 1 (the portal)
            .U8(4).U8(0x04).I32(1)  //   4 vertices, stippling NoPos, sides 1
            .I16(0).I16(0)          //   pos / neg surface
            .U16(0).U16(1).U16(2).U16(1) // vertex ids
            .U16(1)                 // portal polygon ids: [1]
            .Pad(2)                 // pad4 (payload offset 186 -> 188)
                                    // cell BSP:
            .Hex(PORT).Plane(0, 1, 0, 0) // PORT, plane
            .Hex(LEAF).I32(0)       //   positive: LEAF 0
            .Hex(BpnN).Plane(1, 0, 0, -1) // negative: BpnN (negative child only)
            .Hex(LEAF).I32(1)       //     negative: LEAF 1
            .U16(0)                 // physics polygon key 0
            .U8(3).U8(0x14).I32(0)  //   3 vertices, stippling NoUVS, sides 0
            .I16(0).I16(0)          //   pos / neg surface
            .U16(0).U16(1).U16(2)   //   vertex ids (no UV lists)
                                    // physics BSP:
            .Hex(PORT).Plane(0, 0, 1, 0) // PORT, plane (no sphere follows in a physics PORT)
            .Hex(BPIn).Plane(0, 1, 0, 2) //   positive: BPIn, plane
            .Hex(LEAF).I32(0).I32(1).Sphere(0, 0, 0, 1).U32(1).U16(0) // positive: LEAF 0 solid, sphere, polys [0]
            .Sphere(0, 0, 0, 5)     //     BPIn bounding sphere
            .Hex(LEAF).I32(1).I32(0).Sphere(0, 0, 0, 0).U32(0) // negative: LEAF 1, not solid, no polys
            .U32(1)                 // hasDrawingBSP = 1
                                    // drawing BSP:
            .Hex(PORT).Plane(0, 0, 1, 0) // PORT, plane
            .Hex(LEAF).I32(0)       //   positive: LEAF 0
            .Hex(BPIN).Plane(1, 0, 0, 0) // negative: BPIN (both children)
            .Hex(LEAF).I32(1)       //     positive: LEAF 1
            .Hex(LEAF).I32(2)       //     negative: LEAF 2
            .Sphere(0, 0, 0, 3)     //     BPIN sphere
            .U32(1).U16(0)          //     BPIN polygons [0]
            .Sphere(0, 0, 0, 4)     //   PORT sphere
            .U32(2)                 //   numPolys
            .U32(1)                 //   numPortals
            .U16(0).U16(1)          //   polygon ids
            .U16(1).U16(0)          //   portal ref: polygon 1, portal index 0
            .Pad(2)                 // pad4 (end of CellStruct 7)
            .U32(9)                 // key 9
                                    // --- CellStruct 9 ---
            .U32(0)                 // numPolygons
            .U32(1)                 // numPhysicsPolygons
            .U32(0)                 // numPortals
            .I32(1).U32(0)          // VertexArray: type 1, no vertices
                                    // (no polygons, no portals; pad4 adds nothing)
            .Hex(LEAF).I32(0)       // cell BSP: LEAF 0
            .U16(3)                 // physics polygon key 3
            .U8(1).U8(0x04).I32(0)  //   1 vertex, stippling NoPos, sides 0
            .I16(0).I16(0)          //   pos / neg surface
            .U16(0)                 //   vertex id
            .Hex(LEAF).I32(0).I32(1).Sphere(0, 0, 0, 1).U32(0) // physics BSP: LEAF 0, solid, sphere, no polys
            .U32(0)                 // hasDrawingBSP = 0
            .Pad(2);                // pad4 (end of CellStruct 9)
        return b.ToArray();
    }

    [Fact]
    public void Environment_round_trips_byte_exact()
    {
        var bytes = EnvironmentVector();
        var env = RoundTrip.AssertByteExact<EnvironmentRecord>(bytes, 0x0D000123);
        Assert.Equal(0x0D000123u, env.Id);
        Assert.Equal([7u, 9u], env.CellStructs.Select(c => c.Id));
        var c7 = env.FindCellStruct(7)!;
        Assert.Equal(3, c7.Vertices.Vertices.Count);
        Assert.Equal([1], c7.PortalPolygonIds);
        Assert.Equal(4, c7.FindPolygon(1)!.Value.VertexIds.Length);
        Assert.Equal(BspTag.PORT, c7.CellBsp.Tag);
        Assert.Equal(BspTag.BpnN, c7.CellBsp.NegativeChild!.Tag);
        Assert.Equal(BspTag.PORT, c7.PhysicsBsp.Tag);
        Assert.Equal(1, c7.PhysicsBsp.PositiveChild!.PositiveChild!.Solid);
        Assert.Equal(1u, c7.DrawingBspFlag);
        Assert.Equal([new BspPortalRef(1, 0)], c7.DrawingBsp!.Portals);
        var c9 = env.FindCellStruct(9)!;
        Assert.Null(c9.DrawingBsp);
        Assert.Equal(3, c9.FindPhysicsPolygon(3)!.Value.Id);
        Assert.Null(env.FindCellStruct(8));
    }

    [Fact]
    public void CellStruct_round_trips_inside_a_reader()
    {
        // The first CellStruct of the Environment vector starts at payload offset 12, which is 4-aligned, so
        // its padding is the same as when it is read on its own.
        var bytes = EnvironmentVector();
        var r = new DatReader(bytes.AsSpan(12));
        var c = CellStruct.Read(ref r);
        int end = r.Position;
        var w = new DatWriter();
        c.Write(w);
        Assert.Equal(HexOf(bytes[12..(12 + end)]), HexOf(w.ToArray()));
    }

    [Fact]
    public void CellStruct_keeps_a_nonstandard_drawing_flag_raw()
    {
        var bytes = EnvironmentVector();
        // hasDrawingBSP of CellStruct 7: find it by parsing, then patch it to 2 (still "true").
        var env = DatRecord.Parse<EnvironmentRecord>(bytes, 0x0D000123);
        env.CellStructs[0].DrawingBspFlag = 2;
        var patched = DatRecord.ToBytes(env);
        var back = RoundTrip.AssertByteExact<EnvironmentRecord>(patched, 0x0D000123);
        Assert.Equal(2u, back.CellStructs[0].DrawingBspFlag);
        Assert.NotNull(back.CellStructs[0].DrawingBsp);
    }

    [Fact]
    public void CellStruct_write_rejects_flag_tree_mismatch()
    {
        var c = new CellStruct { DrawingBspFlag = 1 };
        Assert.Throws<InvalidOperationException>(() => c.Write(new DatWriter()));
        c = new CellStruct { DrawingBspFlag = 0, DrawingBsp = new BspNode() };
        Assert.Throws<InvalidOperationException>(() => c.Write(new DatWriter()));
    }

    [Fact]
    public void Environment_hostile_count_throws_format_exception()
    {
        var bytes = new Bytes().U32(0x0D000001).U32(0xFFFFFFFF).ToArray(); // Id, numCells = 2^32 - 1
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<EnvironmentRecord>(bytes, 0x0D000001));
        Assert.Contains("cell struct count", ex.Message);
    }

    // ---------------------------------------------------------------- GfxObj

    /// <summary>GfxObj 0x01000ABC with physics, drawing and DIDDegrade; PORT nodes in both trees.</summary>
    private static byte[] GfxObjVector() => new Bytes()
        .U32(0x01000ABC)            // Id
        .U32(0x0B)                  // Flags: HasPhysics | HasDrawing | HasDIDDegrade
        .Hex("02")                  // CompressedUInt numSurfaces = 2 (1-byte form)
        .U32(0x08000001)            // surface 0
        .U32(0x08000002)            // surface 1
        .I32(1)                     // VertexArray: type 1
        .U32(2)                     // numVertices
        .U16(0).U16(1)              // vertex 0, 1 UV
        .Vec(0, 0, 0).Vec(0, 0, 1).F32(0.5f).F32(0.5f)
        .U16(1).U16(0)              // vertex 1, no UVs
        .Vec(1, 1, 0).Vec(0, 0, 1)
        .Hex("01")                  // CompressedUInt numPhysicsPolygons = 1
        .U16(0)                     // polygon key 0
        .U8(3).U8(0x14).I32(0)      //   3 vertices, stippling NoUVS, sides 0
        .I16(0).I16(0)              //   pos / neg surface
        .U16(0).U16(1).U16(0)       //   vertex ids
                                    // physics BSP:
        .Hex(PORT).Plane(0, 0, 1, -1) // PORT, plane; children; no sphere
        .Hex(LEAF).I32(0).I32(1).Sphere(0, 0, 0, 2).U32(1).U16(0) // positive: LEAF 0, solid, sphere, [0]
        .Hex(LEAF).I32(1).I32(0).Sphere(0, 0, 0, 0).U32(0)        // negative: LEAF 1, empty
        .Vec(0.5f, 0.25f, 2)        // SortCenter
        .Hex("01")                  // CompressedUInt numPolygons = 1
        .U16(5)                     // polygon key 5
        .U8(3).U8(0x00).I32(3)      //   3 vertices, stippling 0, sides 3 (pos UVs only)
        .I16(1).I16(0)              //   pos / neg surface
        .U16(0).U16(1).U16(0)       //   vertex ids
        .U8(0).U8(0).U8(0)          //   pos UV indices
                                    // drawing BSP:
        .Hex(BPnn).Plane(1, 0, 0, 0) // BPnn, plane
        .Hex(PORT).Plane(0, 1, 0, 0) //   positive: PORT, plane
        .Hex(LEAF).I32(0)           //     positive: LEAF 0
        .Hex(LEAF).I32(1)           //     negative: LEAF 1
        .Sphere(0, 0, 0, 1)         //     PORT sphere
        .U32(1)                     //     numPolys
        .U32(1)                     //     numPortals
        .U16(5)                     //     polygon ids
        .U16(5).U16(0)              //     portal ref: polygon 5, portal index 0
        .Sphere(0, 0, 0, 6)         //   BPnn sphere
        .U32(1).U16(5)              //   BPnn polygons [5]
        .U32(0x11000042)            // DIDDegrade
        .ToArray();

    [Fact]
    public void GfxObj_round_trips_byte_exact()
    {
        var g = RoundTrip.AssertByteExact<GfxObj>(GfxObjVector(), 0x01000ABC);
        Assert.Equal(0x01000ABCu, g.Id);
        Assert.Equal(0x0Bu, g.Flags);
        Assert.Equal([0x08000001u, 0x08000002u], g.Surfaces);
        Assert.Equal(2, g.Vertices.Vertices.Count);
        Assert.Single(g.PhysicsPolygons);
        Assert.Equal(BspTag.PORT, g.PhysicsBsp!.Tag);
        Assert.Equal(new Vector3(0.5f, 0.25f, 2), g.SortCenter);
        Assert.Equal(5, g.FindPolygon(5)!.Value.Id);
        Assert.Equal([new BspPortalRef(5, 0)], g.DrawingBsp!.PositiveChild!.Portals);
        Assert.Equal(0x11000042u, g.DidDegrade);
    }

    [Fact]
    public void GfxObj_without_optional_parts_and_with_unknown_flag_bits()
    {
        var bytes = new Bytes()
            .U32(0x01000001)        // Id
            .U32(0x104)             // Flags: 0x4 "unknown" and 0x100 (undefined) – no data attached
            .Hex("00")              // CompressedUInt numSurfaces = 0
            .I32(1).U32(0)          // VertexArray: type 1, no vertices
            .Vec(0, 0, 0)           // SortCenter
            .ToArray();
        var g = RoundTrip.AssertByteExact<GfxObj>(bytes, 0x01000001);
        Assert.Null(g.PhysicsBsp);
        Assert.Null(g.DrawingBsp);
        Assert.Empty(g.Polygons);
    }

    [Fact]
    public void GfxObj_surface_count_uses_the_two_byte_compressed_form()
    {
        var b = new Bytes()
            .U32(0x01000002)        // Id
            .U32(0)                 // Flags
            .Hex("80 C8");          // CompressedUInt numSurfaces = 200 (2-byte form: 0x80 | 0, 0xC8)
        for (uint i = 0; i < 200; i++)
            b.U32(0x08000000 + i);  // surface ids
        var bytes = b
            .I32(1).U32(0)          // VertexArray: type 1, no vertices
            .Vec(1, 2, 3)           // SortCenter
            .ToArray();
        var g = RoundTrip.AssertByteExact<GfxObj>(bytes, 0x01000002);
        Assert.Equal(200, g.Surfaces.Count);
        Assert.Equal(0x080000C7u, g.Surfaces[199]);
    }

    [Fact]
    public void GfxObj_hostile_counts_throw_format_exception()
    {
        var surfaces = new Bytes().U32(0x01000001).U32(0).Hex("FF FF FF FF").ToArray(); // numSurfaces = 0x3FFFFFFF
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<GfxObj>(surfaces, 0x01000001));
        var polys = new Bytes().U32(0x01000001).U32(1).Hex("00").I32(1).U32(0).Hex("BF FF").ToArray(); // 0x3FFF polygons
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<GfxObj>(polys, 0x01000001));
    }

    [Fact]
    public void GfxObj_write_rejects_flags_that_disagree_with_data()
    {
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(new GfxObj { Flags = GfxObj.FlagHasPhysics }));
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(new GfxObj { DrawingBsp = new BspNode() }));
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(new GfxObj { DidDegrade = 1 }));
    }

    // ---------------------------------------------------------------- cross-cutting

    [Fact]
    public void Every_strict_prefix_throws_format_exception()
    {
        AssertPrefixesThrow<EnvironmentRecord>(EnvironmentVector(), 0x0D000123);
        AssertPrefixesThrow<GfxObj>(GfxObjVector(), 0x01000ABC);
    }

    private static void AssertPrefixesThrow<T>(byte[] bytes, uint id)
        where T : IDatRecord<T>
    {
        for (int len = 0; len < bytes.Length; len++)
        {
            var prefix = bytes[..len];
            var ex = Record.Exception(() => DatRecord.Parse<T>(prefix, id));
            Assert.True(ex is DatFormatException, $"{typeof(T).Name} prefix of {len} bytes: {ex?.GetType().Name ?? "no exception"}");
        }
    }

    [Fact]
    public void Records_survive_json_and_write_the_same_bytes()
    {
        var env = DatRecord.Parse<EnvironmentRecord>(EnvironmentVector(), 0x0D000123);
        var envBack = JsonSerializer.Deserialize<EnvironmentRecord>(JsonSerializer.Serialize(env, Json), Json)!;
        Assert.Equal(HexOf(EnvironmentVector()), HexOf(DatRecord.ToBytes(envBack)));

        var g = DatRecord.Parse<GfxObj>(GfxObjVector(), 0x01000ABC);
        var gBack = JsonSerializer.Deserialize<GfxObj>(JsonSerializer.Serialize(g, Json), Json)!;
        Assert.Equal(HexOf(GfxObjVector()), HexOf(DatRecord.ToBytes(gBack)));
    }

    [Fact]
    public void Lookup_by_id_works_when_ids_are_not_positions()
    {
        List<Polygon> polys = [new() { Id = 4 }, new() { Id = 0 }, new() { Id = 1 }];
        Assert.Equal((ushort)0, polys.FindById(0)?.Id);
        Assert.Equal((ushort)1, polys.FindById(1)?.Id);
        Assert.Equal((ushort)4, polys.FindById(4)?.Id);
        Assert.Null(polys.FindById(2));
        List<SWVertex> verts = [new() { Id = 0 }, new() { Id = 9 }];
        Assert.Equal((ushort)9, verts.FindById(9)?.Id);
        Assert.Null(verts.FindById(1));
    }
}
