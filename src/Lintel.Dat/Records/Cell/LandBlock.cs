using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// Terrain of one 192 m landblock, id <c>0xXXYYFFFF</c> (spec §2.1), always 252 bytes: id, HasObjects,
/// 81 terrain words, 81 height indices, one pad byte. Samples are on a 9×9 vertex grid indexed
/// <c>9·x + y</c> (x east, y north, each 0..8).
/// </summary>
public sealed class LandBlock : IDatRecord<LandBlock>, IDatTransferable<LandBlock>
{
    /// <summary>Vertices per side of the grid.</summary>
    public const int VerticesPerSide = 9;

    /// <summary>Number of terrain words and of height indices.</summary>
    public const int VertexCount = VerticesPerSide * VerticesPerSide;

    /// <summary>Serialised size of every LandBlock.</summary>
    public const int PayloadSize = 252;

    public uint Id { get; set; }

    /// <summary>
    /// Raw u32 "has objects" word (ACE: true iff 1; DRW: non-zero). Meant to say whether the 0xXXYYFFFE
    /// <see cref="LandBlockInfo"/> exists. Kept raw for exact round trips; see <see cref="ObjectsPresent"/>.
    /// </summary>
    public uint HasObjects { get; set; }

    /// <summary>81 terrain words (see <see cref="TerrainWord"/>), index <c>9·x + y</c>. Must be exactly 81 long on write.</summary>
    public ushort[] Terrain { get; set; } = new ushort[VertexCount];

    /// <summary>
    /// 81 height indices into the Region's LandHeightTable (not heights), index <c>9·x + y</c>.
    /// Must be exactly 81 long on write.
    /// </summary>
    public byte[] Height { get; set; } = new byte[VertexCount];

    /// <summary>HasObjects read as a boolean (non-zero).</summary>
    [JsonIgnore]
    public bool ObjectsPresent => HasObjects != 0;

    /// <summary>Array index of grid vertex (x, y): <c>9·x + y</c>.</summary>
    public static int VertexIndex(int x, int y)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(x);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(x, VerticesPerSide);
        ArgumentOutOfRangeException.ThrowIfNegative(y);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(y, VerticesPerSide);
        return VerticesPerSide * x + y;
    }

    /// <summary>Inverse of <see cref="VertexIndex"/>.</summary>
    public static (int X, int Y) VertexCoordinates(int index)
    {
        ArgumentOutOfRangeException.ThrowIfNegative(index);
        ArgumentOutOfRangeException.ThrowIfGreaterThanOrEqual(index, VertexCount);
        return (index / VerticesPerSide, index % VerticesPerSide);
    }

    public ushort GetTerrain(int x, int y) => Terrain[VertexIndex(x, y)];
    public void SetTerrain(int x, int y, ushort word) => Terrain[VertexIndex(x, y)] = word;
    public byte GetHeight(int x, int y) => Height[VertexIndex(x, y)];
    public void SetHeight(int x, int y, byte heightIndex) => Height[VertexIndex(x, y)] = heightIndex;

    public static LandBlock Read(ref DatReader reader) => DatTransfer.Read<LandBlock>(ref reader);

    /// <summary>Writes the payload. Throws <see cref="ArgumentException"/> unless both arrays have 81 entries.</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, u32 HasObjects, 81 u16 terrain words, 81 height bytes, pad to 4 (252 bytes).</summary>
    static LandBlock IDatTransferable<LandBlock>.Transfer(ref DatTransfer t, LandBlock? value)
    {
        var block = value ?? new LandBlock();
        if (t.IsWriting)
        {
            if (block.Terrain is null || block.Terrain.Length != VertexCount)
                throw new ArgumentException($"LandBlock.Terrain must have exactly {VertexCount} entries, has {block.Terrain?.Length ?? 0}", "writer");
            if (block.Height is null || block.Height.Length != VertexCount)
                throw new ArgumentException($"LandBlock.Height must have exactly {VertexCount} entries, has {block.Height?.Length ?? 0}", "writer");
        }
        block.Id = t.U32(block.Id, "LandBlock id");
        block.HasObjects = t.U32(block.HasObjects, "LandBlock HasObjects");
        t.FixedU16s(block.Terrain, "LandBlock terrain words");
        t.FixedBytes(block.Height, "LandBlock height indices");
        t.Align4();
        return block;
    }
}
