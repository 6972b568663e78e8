using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A Palette (portal dat 0x04……): u32 id, i32 count, count × ColorARGB (bytes B, G, R, A). Usually 256 or
/// 2048 colours. Used by P8 / INDEX16 RenderSurfaces.
/// </summary>
public sealed class Palette : IDatRecord<Palette>
{
    /// <summary>The id stored at the start of the payload.</summary>
    public uint Id { get; set; }

    /// <summary>The colours; the stored count is <c>Colors.Count</c>.</summary>
    public List<ColorArgb> Colors { get; set; } = [];

    public static Palette Read(ref DatReader reader)
    {
        var p = new Palette { Id = reader.ReadUInt32("palette id") };
        int count = reader.ReadCountSigned32(4, "palette colour count");
        var colors = new List<ColorArgb>(count);
        for (int i = 0; i < count; i++)
            colors.Add(reader.ReadColor());
        p.Colors = colors;
        return p;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Id);
        writer.WriteInt32(Colors.Count);
        foreach (var c in Colors)
            writer.WriteColor(c);
    }
}
