namespace Lintel.Render;

/// <summary>A 3×5 pixel font of the hex digits, for cell-id labels.</summary>
internal static class TinyFont
{
    public const int GlyphWidth = 3;
    public const int GlyphHeight = 5;

    // Each glyph: 5 rows of 3 bits, top row first, bit 2 = left column.
    private static readonly ushort[] Glyphs =
    [
        0b111_101_101_101_111, 0b010_110_010_010_111, 0b111_001_111_100_111, 0b111_001_111_001_111,
        0b101_101_111_001_001, 0b111_100_111_001_111, 0b111_100_111_101_111, 0b111_001_010_010_010,
        0b111_101_111_101_111, 0b111_101_111_001_111, 0b010_101_111_101_101, 0b110_101_110_101_110,
        0b011_100_100_100_011, 0b110_101_101_101_110, 0b111_100_110_100_111, 0b111_100_110_100_100,
    ];

    /// <summary>Whether pixel (x, y) of the glyph for hex digit <paramref name="digit"/> is set.</summary>
    public static bool IsSet(int digit, int x, int y) =>
        (Glyphs[digit & 0xF] >> ((GlyphHeight - 1 - y) * GlyphWidth + (GlyphWidth - 1 - x)) & 1) != 0;
}
