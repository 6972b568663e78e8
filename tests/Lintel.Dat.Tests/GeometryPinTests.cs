using System.Numerics;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;
using Bytes = Lintel.Dat.Tests.GeometryRecordTests.Bytes;

namespace Lintel.Dat.Tests;

/// <summary>
/// The edges of the geometry records that the round-trip tests leave loose (found by mutation testing): the smallest
/// encodings the readers' count checks rely on, each limit exactly at and one past, the errors' wording, the lookups at
/// the end of their lists, and what a freshly constructed record holds.
/// </summary>
public class GeometryPinTests
{
    private static byte[] Written(Action<DatWriter> write)
    {
        var w = new DatWriter();
        write(w);
        return w.ToArray();
    }

    // ---------------------------------------------------------------- smallest encodings and the counts they check

    [Theory]
    [InlineData(BspTreeKind.Cell, 8)]     // LEAF tag, leaf index
    [InlineData(BspTreeKind.Physics, 32)] // LEAF tag, leaf index, solid, sphere, u32 polygon count
    [InlineData(BspTreeKind.Drawing, 8)]  // LEAF tag, leaf index
    public void MinTreeSize_is_the_size_of_a_lone_leaf(BspTreeKind kind, int size)
    {
        Assert.Equal(size, BspNode.MinTreeSize(kind));
        Assert.Equal(size, Written(w => new BspNode().Write(w, kind)).Length);
    }

    [Fact]
    public void CellStruct_MinSize_is_the_size_of_an_empty_cell_struct()
    {
        // counts 12, empty vertex array 8, cell leaf 8, physics leaf 32, drawing flag 4; no padding from offset 0.
        Assert.Equal(64, CellStruct.MinSize);
        Assert.Equal(64, Written(new CellStruct().Write).Length);
    }

    /// <summary>Environment 0x0D000001 holding <paramref name="count"/> empty cell structs (68 bytes each with the key).</summary>
    private static byte[] EnvironmentOfEmptyCells(int count)
    {
        var env = new EnvironmentRecord { Id = 0x0D000001 };
        for (uint key = 0; key < count; key++) env.CellStructs.Add(new CellStruct { Id = key });
        var bytes = DatRecord.ToBytes(env);
        Assert.Equal(8 + 68 * count, bytes.Length);
        return bytes;
    }

    [Fact]
    public void Environment_cell_struct_count_is_checked_against_the_smallest_cell_struct()
    {
        // Exactly enough bytes for two empty cell structs: read.
        var exact = EnvironmentOfEmptyCells(2);
        var env = DatRecord.Parse<EnvironmentRecord>(exact, 0x0D000001);
        Assert.Equal([0u, 1u], env.CellStructs.Select(c => c.Id));

        // One byte short: the count is refused where it stands, before any cell struct is read.
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<EnvironmentRecord>(exact[..^1], 0x0D000001));
        Assert.Contains("Environment cell struct count", ex.Message);
        Assert.Contains("count 2 needs at least 136 bytes but only 135 remain", ex.Message);
        Assert.Equal(4, ex.PayloadOffset);
        Assert.Equal(0x0D000001u, ex.RecordId);
    }

    // ---------------------------------------------------------------- BSP

    [Fact]
    public void Bsp_refuses_a_tree_kind_that_is_not_one()
    {
        var leaf = new Bytes().U32(BspTag.LEAF).I32(0).ToArray(); // a lone leaf: readable as any kind
        var bad = (BspTreeKind)3;
        var ex = Assert.Throws<ArgumentOutOfRangeException>(() =>
        {
            var r = new DatReader(leaf);
            BspNode.Read(ref r, bad);
        });
        Assert.Equal("kind", ex.ParamName);
        ex = Assert.Throws<ArgumentOutOfRangeException>(() => new BspNode().Write(new DatWriter(), bad));
        Assert.Equal("kind", ex.ParamName);
    }

    [Fact]
    public void Tag_ascii_shows_printable_bytes_and_dots_for_the_rest()
    {
        // 0x1F and 0x7F (DEL) are not printable; 0x20 (space) and 0x7E (~) are.
        Assert.Equal(". ~.", BspTag.ToAscii(0x1F207E7F));
        Assert.Equal("LEAF", BspTag.ToAscii(BspTag.LEAF));
    }

    // ---------------------------------------------------------------- CellStruct

    [Fact]
    public void CellStruct_flag_tree_mismatch_names_the_struct_the_flag_and_the_tree()
    {
        var ex = Assert.Throws<InvalidOperationException>(() => new CellStruct { Id = 7, DrawingBspFlag = 1 }.Write(new DatWriter()));
        Assert.Contains("CellStruct 7", ex.Message);
        Assert.Contains("DrawingBspFlag is 1", ex.Message);
        Assert.Contains("DrawingBsp is null", ex.Message);

        ex = Assert.Throws<InvalidOperationException>(() => new CellStruct { Id = 9, DrawingBsp = new BspNode() }.Write(new DatWriter()));
        Assert.Contains("CellStruct 9", ex.Message);
        Assert.Contains("DrawingBspFlag is 0", ex.Message);
        Assert.Contains("DrawingBsp is set", ex.Message);
    }

    // ---------------------------------------------------------------- Polygon

    [Fact]
    public void New_polygon_is_empty_and_writes_the_bare_header()
    {
        var p = new Polygon();
        Assert.Empty(p.VertexIds);
        Assert.Empty(p.PosUVIndices);
        Assert.Empty(p.NegUVIndices);
        Assert.Equal(new byte[Polygon.MinSize], Written(p.Write)); // no vertices, stippling 0, sides 0, surfaces 0
    }

    [Fact]
    public void Polygon_with_255_vertices_writes_and_256_is_refused()
    {
        var most = new Polygon { Id = 3, Stippling = Polygon.StipplingNoPos, VertexIds = [.. Enumerable.Range(0, 255).Select(i => (ushort)i)] };
        var bytes = Written(most.Write);
        Assert.Equal(0xFF, bytes[0]);
        var r = new DatReader(bytes);
        Assert.Equal(most.VertexIds, Polygon.Read(ref r).VertexIds);
        Assert.True(r.AtEnd);

        most.VertexIds = [.. most.VertexIds, 255];
        var ex = Assert.Throws<InvalidOperationException>(() => most.Write(new DatWriter()));
        Assert.Contains("polygon 3", ex.Message);
        Assert.Contains("256 vertices", ex.Message);
        Assert.Contains("255", ex.Message);
    }

    [Fact]
    public void Polygon_uv_list_errors_say_how_many_the_flags_store()
    {
        // Positive UVs stored (stippling 0): one per vertex is wanted.
        var p = new Polygon { Id = 4, VertexIds = [1, 2], PosUVIndices = [0] };
        var ex = Assert.Throws<InvalidOperationException>(() => p.Write(new DatWriter()));
        Assert.Contains("polygon 4", ex.Message);
        Assert.Contains("positive UV index list has 1 entries", ex.Message);
        Assert.Contains("store one per vertex (2)", ex.Message);

        // Negative UVs not stored (sides 0): none is wanted.
        p = new Polygon { Id = 5, VertexIds = [1, 2], PosUVIndices = [0, 0], NegUVIndices = [0, 0] };
        ex = Assert.Throws<InvalidOperationException>(() => p.Write(new DatWriter()));
        Assert.Contains("polygon 5", ex.Message);
        Assert.Contains("negative UV index list has 2 entries", ex.Message);
        Assert.Contains("store none", ex.Message);
    }

    // ---------------------------------------------------------------- SWVertex

    [Fact]
    public void Vertex_reads_and_writes_alone()
    {
        var bytes = new Bytes()
            .U16(2)                 // numUVs = 2
            .Vec(1, 2, 3)           // position
            .Vec(0, 1, 0)           // normal
            .F32(0.5f).F32(0.25f)   // UV 0
            .F32(1).F32(0)          // UV 1
            .ToArray();
        var r = new DatReader(bytes);
        var v = SWVertex.Read(ref r);
        Assert.True(r.AtEnd);
        Assert.Equal(new Vector3(1, 2, 3), v.Position);
        Assert.Equal(Vector3.UnitY, v.Normal);
        Assert.Equal([new Vector2(0.5f, 0.25f), new Vector2(1, 0)], v.UVs);
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(Written(v.Write)));
    }

    [Fact]
    public void New_vertex_has_an_empty_uv_list()
    {
        var v = new SWVertex();
        Assert.Empty(v.UVs);
        Assert.Equal(new byte[2 + 24], Written(v.Write)); // no UVs, position and normal zero
    }

    [Fact]
    public void Vertex_with_65535_uvs_writes_and_65536_is_refused()
    {
        var v = new SWVertex { Id = 12, UVs = [.. Enumerable.Range(0, ushort.MaxValue).Select(i => new Vector2(i, -i))] };
        var bytes = Written(v.Write);
        Assert.Equal(2 + 24 + 8 * 65535, bytes.Length);
        var r = new DatReader(bytes);
        Assert.Equal(v.UVs, SWVertex.Read(ref r).UVs);

        v.UVs = [.. v.UVs, Vector2.One];
        var ex = Assert.Throws<InvalidOperationException>(() => v.Write(new DatWriter()));
        Assert.Contains("vertex 12", ex.Message);
        Assert.Contains("65536 UVs", ex.Message);
        Assert.Contains("65535", ex.Message);
    }

    // ---------------------------------------------------------------- lookups

    [Fact]
    public void Lookups_find_an_id_equal_to_the_count_by_scanning()
    {
        // The id equals the list's length, so it is no position; the element holding it is found by the scan.
        List<Polygon> polys = [new() { Id = 2 }, new() { Id = 0 }];
        Assert.Equal((ushort)2, polys.FindById(2)?.Id);
        Assert.Null(polys.FindById(3));
        List<SWVertex> verts = [new() { Id = 2 }, new() { Id = 0 }];
        Assert.Equal((ushort)2, verts.FindById(2)?.Id);
        Assert.Null(verts.FindById(3));
        List<CellStruct> cells = [new() { Id = 2 }, new() { Id = 0 }];
        Assert.Same(cells[0], cells.FindById(2));
        Assert.Null(cells.FindById(3));
    }

    [Fact]
    public void Cell_struct_lookup_checks_the_key_at_the_position()
    {
        List<CellStruct> cells = [new() { Id = 5 }, new() { Id = 1 }];
        Assert.Same(cells[1], cells.FindById(1)); // key at its position
        Assert.Null(cells.FindById(0));           // position 0 holds key 5, and no struct has key 0
        Assert.Same(cells[0], cells.FindById(5));
        Assert.Null(cells.FindById(uint.MaxValue));
    }
}
