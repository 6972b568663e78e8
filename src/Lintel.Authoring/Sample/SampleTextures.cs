namespace Lintel.Authoring.Sample;

/// <summary>
/// Small procedural textures (64 × 64, one repeat per 2 m at the authoring default), as 0xAARRGGBB pixels in
/// rows from the top. Each family has its own colours so a rendered frame says what it shows: plaster, planks,
/// beams and wooden steps indoors; stone and earth in cellars; wallpaper, marble and carpet in the mansion;
/// half-timber, shingles, brick and slate outside; grey blocks, cobbles and a chevroned ramp underground.
/// Deterministic (integer hashing, no random state).
/// </summary>
internal static class SampleTextures
{
    public const int Size = 64;

    public static uint[] Plaster() => Make((x, y) => Mottle(0xC8B494u, x, y, 1, 0.07f));

    public static uint[] OchreWash() => Make((x, y) => Mottle(0xC89A48u, x, y, 30, 0.08f));

    public static uint[] BlueWash() => Make((x, y) => Mottle(0x9CB4C8u, x, y, 31, 0.08f));

    public static uint[] Planks() => Make((x, y) =>
    {
        int board = y / 8, joint = (board * 23) % 32;
        bool seam = y % 8 == 7 || (x + 64 - joint) % 32 == 0;
        float grain = 0.9f + 0.1f * (float)Math.Sin((x + board * 7) * 0.9 + (y % 8) * 0.4) + 0.08f * Noise(board, (x + 64 - joint) / 32, 2);
        return seam ? 0x3A2614u : Shade(0x9A6A3Cu, grain * (0.85f + 0.2f * Noise(board, 0, 3)));
    });

    public static uint[] Beams() => Make((x, y) => x % 32 < 3 ? Shade(0x6B4A2Au, 0.9f + 0.15f * Noise(x, y / 4, 4)) : Mottle(0xF6F0E0u, x, y, 5, 0.04f));

    public static uint[] WoodSteps() => Make((x, y) => y % 16 < 2 ? 0xE0C090u : Shade(y % 16 < 8 ? 0xA0703Eu : 0x80542Cu, 0.92f + 0.08f * Noise(x / 3, y, 6)));

    public static uint[] HalfTimber() => Make((x, y) =>
    {
        bool beam = x < 4 || y < 4 || (y >= 30 && y < 34) || Math.Abs(x - y) < 3;
        return beam ? Shade(0x4A3020u, 0.9f + 0.15f * Noise(x / 2, y / 2, 7)) : Mottle(0xF2EEE2u, x, y, 8, 0.05f);
    });

    public static uint[] Shingles() => Make((x, y) =>
    {
        int row = y / 8, col = (x + (row % 2) * 4) / 8;
        if (y % 8 == 7 || (x + (row % 2) * 4) % 8 == 0) return 0x3A1A12u;
        return Shade(0x8C3A24u, 0.8f + 0.3f * Noise(row, col, 9));
    });

    public static uint[] DarkWood() => Make((x, y) => Shade(0x5A3A22u, 0.85f + 0.12f * (float)Math.Sin(y * 0.7 + x * 0.1) + 0.06f * Noise(x, y / 8, 10)));

    public static uint[] CellarStone() => Blocks(0x8A7E6Cu, 16, 8, 0x4A4238u, 11);

    public static uint[] Earth() => Make((x, y) => x % 32 < 2 || y % 32 < 2 ? 0x3E3226u : Mottle(0x7A6650u, x, y, 12, 0.12f));

    public static uint[] Joists() => Make((x, y) => x % 16 < 6 ? Shade(0x5C4630u, 0.9f + 0.1f * Noise(x, y / 6, 13)) : Mottle(0x3A3028u, x, y, 14, 0.08f));

    public static uint[] StoneSteps() => Make((x, y) => y % 16 < 2 ? 0xC8C0B0u : Shade(y % 16 < 8 ? 0x8A8478u : 0x6E685Eu, 0.92f + 0.1f * Noise(x / 2, y / 2, 15)));

    public static uint[] Wallpaper() => Make((x, y) =>
    {
        int band = x % 16;
        if (band == 0 || band == 15) return 0xC8A040u;
        return band < 8 ? Mottle(0x2E5A3Au, x, y, 16, 0.04f) : Mottle(0xE8DEC0u, x, y, 17, 0.03f);
    });

    public static uint[] Marble() => Make((x, y) =>
    {
        bool dark = ((x / 16) + (y / 16)) % 2 == 0;
        float vein = 0.9f + 0.1f * (float)Math.Sin((x + 2 * y) * 0.35 + Noise(x / 4, y / 4, 18) * 3);
        return Shade(dark ? 0x2A2A30u : 0xF0EEE8u, vein);
    });

    public static uint[] Coffers() => Make((x, y) => x % 16 < 2 || y % 16 < 2 ? 0xB8B4A8u : Mottle(0xFAF8F0u, x, y, 19, 0.02f));

    public static uint[] Carpet() => Make((x, y) => y % 16 < 2 ? 0xD8B040u : x < 6 || x >= 58 ? 0xB08830u : Shade(0x8A1A24u, 0.9f + 0.1f * Noise(x / 2, y / 2, 20)));

    public static uint[] Brick() => Blocks(0xA04430u, 16, 6, 0xC8BCA8u, 21);

    public static uint[] Slate() => Make((x, y) =>
    {
        int row = y / 6, col = (x + (row % 2) * 6) / 12;
        if (y % 6 == 5) return 0x1E2228u;
        return Shade(0x4A5462u, 0.8f + 0.3f * Noise(row, col, 22));
    });

    public static uint[] Limestone() => Make((x, y) => y % 32 == 0 ? 0x9A9484u : Mottle(0xD8D2BEu, x, y, 23, 0.05f));

    public static uint[] DungeonBlocks() => Make((x, y) =>
    {
        int row = y / 16, col = (x + (row % 2) * 16) / 32;
        if (y % 16 < 2 || (x + (row % 2) * 16) % 32 < 2) return 0x1C201Cu;
        float n = 0.75f + 0.3f * Noise(row, col, 24);
        uint c = Shade(0x707470u, n);
        return Noise(x / 4, y / 4, 25) > 0.8f ? Mix(c, 0x3A5A30u, 0.45f) : c;
    });

    public static uint[] Cobbles() => Make((x, y) =>
    {
        int cx = x / 8, cy = y / 8, dx = x % 8 - 4, dy = y % 8 - 4;
        return dx * dx + dy * dy > 13 ? 0x262622u : Shade(0x6A665Cu, 0.75f + 0.35f * Noise(cx, cy, 26));
    });

    public static uint[] DarkStone() => Make((x, y) => Mottle(0x34322Eu, x, y, 27, 0.2f));

    public static uint[] Chevrons() => Make((x, y) => ((y + Math.Abs(x - 32)) / 8) % 2 == 0 ? Mottle(0x8C8070u, x, y, 28, 0.08f) : Mottle(0x5E5446u, x, y, 29, 0.08f));

    public static uint[] Bark() => Make((x, y) => Shade(0x5A4028u, 0.75f + 0.2f * (float)Math.Sin(x * 1.3 + 2 * Noise(x / 4, y / 8, 40)) + 0.1f * Noise(x, y / 2, 41)));

    public static uint[] Leaves() => Make((x, y) => Shade(Noise(x / 3, y / 3, 42) < 0.35f ? 0x2E5A22u : 0x3F7A2Cu, 0.8f + 0.3f * Noise(x, y, 43)));

    public static uint[] Rock() => Make((x, y) => Noise(x / 8, y / 8, 44) < 0.1f ? 0x5A5650u : Mottle(0x8E8880u, x, y, 45, 0.15f));

    public static uint[] Skin() => Make((x, y) => Mottle(0xD8A888u, x, y, 46, 0.03f));

    public static uint[] Tunic() => Make((x, y) => (x + y) % 16 == 0 ? 0x5A2018u : Mottle(0x8A3424u, x, y, 47, 0.06f));

    public static uint[] Breeches() => Make((x, y) => Mottle(0x4A4A5Au, x, y, 48, 0.08f));

    // ---- landscape (terrain types' TerrainTex, and the TexMerge blend masks)

    public static uint[] TerrainRock() => Make((x, y) => Mottle(0x77706Au, x, y, 60, 0.18f));

    public static uint[] TerrainGrass() => Make((x, y) => Shade(0x5E8C3Cu, 0.82f + 0.3f * Noise(x / 2, y, 61)));

    public static uint[] TerrainDirt() => Make((x, y) => Mottle(0x8C7350u, x, y, 62, 0.14f));

    public static uint[] TerrainSand() => Make((x, y) => Mottle(0xC8B46Eu, x, y, 63, 0.08f));

    public static uint[] TerrainSnow() => Make((x, y) => Mottle(0xEAEEF2u, x, y, 64, 0.03f));

    public static uint[] TerrainWater() => Make((x, y) => Shade(0x2D5F78u, 0.9f + 0.15f * (float)Math.Sin((x + 2 * y) * 0.4)));

    public static uint[] TerrainForest() => Make((x, y) => Noise(x / 3, y / 3, 66) < 0.2f ? 0x4A3A24u : Mottle(0x4E6E34u, x, y, 67, 0.16f));

    public static uint[] TerrainRoad() => Make((x, y) => Noise(x / 2, y / 2, 68) < 0.08f ? 0x6E645Au : Mottle(0x9C8868u, x, y, 69, 0.08f));

    /// <summary>A blend mask, one alpha byte per pixel, from a coverage in [0, 1] over (u, v) ∈ [0, 1)²: 0 keeps the base terrain, 1 shows the other.</summary>
    public static byte[] Alpha(Func<float, float, float> coverage)
    {
        var a = new byte[Size * Size];
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
                a[y * Size + x] = (byte)Math.Clamp((int)MathF.Round(255 * coverage((x + 0.5f) / Size, (y + 0.5f) / Size)), 0, 255);
        return a;
    }

    /// <summary>Rows of blocks <paramref name="w"/> × <paramref name="h"/> px, every other row offset by half a block, in mortar.</summary>
    private static uint[] Blocks(uint rgb, int w, int h, uint mortar, int seed) => Make((x, y) =>
    {
        int row = y / h, shift = (row % 2) * (w / 2), col = (x + shift) / w;
        if (y % h == h - 1 || (x + shift) % w == 0) return mortar;
        return Shade(rgb, 0.8f + 0.3f * Noise(row, col, seed) + 0.05f * Noise(x, y, seed + 100));
    });

    private static uint[] Make(Func<int, int, uint> rgb)
    {
        var pixels = new uint[Size * Size];
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
                pixels[y * Size + x] = 0xFF000000u | (rgb(x, y) & 0xFFFFFFu);
        return pixels;
    }

    /// <summary>A colour with low-frequency blotches (4-px value noise) of relative strength <paramref name="amount"/>.</summary>
    private static uint Mottle(uint rgb, int x, int y, int seed, float amount) =>
        Shade(rgb, 1 - amount + 2 * amount * (0.6f * Noise(x / 4, y / 4, seed) + 0.4f * Noise(x, y, seed + 50)));

    /// <summary>A hash value in [0, 1).</summary>
    private static float Noise(int x, int y, int seed) => (SampleTerrain.Hash(x * 7919 + seed, y * 104729 - seed) >> 8) / (float)(1 << 24);

    private static uint Shade(uint rgb, float f)
    {
        static uint C(uint v, float f) => (uint)Math.Clamp((int)MathF.Round(v * f), 0, 255);
        return (C((rgb >> 16) & 0xFF, f) << 16) | (C((rgb >> 8) & 0xFF, f) << 8) | C(rgb & 0xFF, f);
    }

    private static uint Mix(uint a, uint b, float t)
    {
        static uint C(uint a, uint b, float t) => (uint)Math.Clamp((int)MathF.Round(a + (b - (float)a) * t), 0, 255);
        return (C((a >> 16) & 0xFF, (b >> 16) & 0xFF, t) << 16) | (C((a >> 8) & 0xFF, (b >> 8) & 0xFF, t) << 8) | C(a & 0xFF, b & 0xFF, t);
    }
}
