using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// Terrain of one 192 m landblock, id <c>0xXXYYFFFF</c> (spec §2.1), always 252 bytes: id, HasObjects,
/// 81 terrain words, 81 height indices, one pad byte. Samples are on a 9×9 vertex grid indexed
/// <c>9·x + y</c> (x east, y north, each 0..8).
/// </summary>
public sealed class LandBlock : IDatRecord<LandBlock>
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

    public static LandBlock Read(ref DatReader reader)
    {
        var block = new LandBlock
        {
            Id = reader.ReadUInt32("LandBlock id"),
            HasObjects = reader.ReadUInt32("LandBlock HasObjects"),
        };
        var terrain = block.Terrain;
        for (int i = 0; i < VertexCount; i++)
            terrain[i] = reader.ReadUInt16("LandBlock terrain word");
        reader.ReadBytes(VertexCount, "LandBlock height indices").CopyTo(block.Height);
        reader.Align4();
        return block;
    }

    /// <summary>Writes the 252-byte payload. The writer must start at a multiple of 4 (a fresh writer does).</summary>
    public void Write(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        if (Terrain is null || Terrain.Length != VertexCount)
            throw new ArgumentException($"LandBlock.Terrain must have exactly {VertexCount} entries, has {Terrain?.Length ?? 0}", nameof(writer));
        if (Height is null || Height.Length != VertexCount)
            throw new ArgumentException($"LandBlock.Height must have exactly {VertexCount} entries, has {Height?.Length ?? 0}", nameof(writer));
        writer.WriteUInt32(Id);
        writer.WriteUInt32(HasObjects);
        foreach (var word in Terrain)
            writer.WriteUInt16(word);
        writer.WriteBytes(Height);
        writer.Align4();
    }
}
