using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A Palette (portal dat 0x04……): u32 id, i32 count, count × ColorARGB (bytes B, G, R, A). Usually 256 or
/// 2048 colours. Used by P8 / INDEX16 RenderSurfaces.
/// </summary>
public sealed class Palette : IDatRecord<Palette>, IDatTransferable<Palette>
{
    /// <summary>The id stored at the start of the payload.</summary>
    public uint Id { get; set; }

    /// <summary>The colours; the stored count is <c>Colors.Count</c>.</summary>
    public List<ColorArgb> Colors { get; set; } = [];

    public static Palette Read(ref DatReader reader) => DatTransfer.Read<Palette>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, i32-counted ColorARGB.</summary>
    static Palette IDatTransferable<Palette>.Transfer(ref DatTransfer t, Palette? value)
    {
        var p = value ?? new Palette();
        p.Id = t.U32(p.Id, "palette id");
        int count = t.CountSigned32(p.Colors?.Count ?? 0, 4, "palette colour count");
        p.Colors = t.Colors(p.Colors, count, "palette colours");
        return p;
    }
}
