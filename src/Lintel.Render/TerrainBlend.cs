using Lintel.Dat.Records;

namespace Lintel.Render;

/// <summary>An overlay of a land cell's texture: a terrain type drawn through an alpha map turned by a rotation.</summary>
/// <param name="TerrainType">The overlay's terrain type (0–31; 32 is the road).</param>
/// <param name="AlphaMap">The alpha map: an index into <see cref="TerrainBlend.AlphaMaps"/> order (corner maps, then side maps, then road maps).</param>
/// <param name="Rotation">Quarter turns applied to the alpha map's (u, v): 0 (u, v), 1 (1−v, u), 2 (1−u, 1−v), 3 (v, 1−u).</param>
public readonly record struct TerrainOverlay(int TerrainType, int AlphaMap, int Rotation);

/// <summary>
/// How one land cell's texture is merged, as retail's <c>TexMerge</c> builds it: a base terrain texture, up to three
/// terrain overlays and up to two road overlays, applied in that order (each keeps W(a) of what lies under it, with
/// a the alpha map's byte: W = (a + (a &gt; 128)) / 256).
/// </summary>
public sealed record TerrainCellBlend(uint PaletteCode, int BaseType, IReadOnlyList<TerrainOverlay> Overlays, IReadOnlyList<TerrainOverlay> Roads);

/// <summary>
/// Retail terrain texture merging (<c>CLandBlockStruct::GetCellRotation</c>'s palette code, <c>TexMerge::GetTerrain</c>,
/// <c>GetRoadCode</c>, <c>FindTerrainAlpha</c>, <c>FindRoadAlpha</c>, <c>GetTerrainTex</c>), from a Region's
/// <see cref="TexMerge"/>. Corner bits: south-west 1, south-east 2, north-east 4, north-west 8.
/// </summary>
public static class TerrainBlend
{
    /// <summary>The terrain type that stands for the road texture.</summary>
    public const int RoadType = 32;

    /// <summary>
    /// Retail's palette code of a cell from its corners' road bits (0–3) and terrain types (0–31), south-west,
    /// south-east, north-east, north-west: <c>1&lt;&lt;28 | rSW&lt;&lt;26 | rSE&lt;&lt;24 | rNE&lt;&lt;22 | rNW&lt;&lt;20 | tSW&lt;&lt;15 | tSE&lt;&lt;10 | tNE&lt;&lt;5 | tNW</c>.
    /// </summary>
    public static uint PaletteCode(int rSW, int rSE, int rNE, int rNW, int tSW, int tSE, int tNE, int tNW) =>
        (1u << 28) | (uint)(rSW & 3) << 26 | (uint)(rSE & 3) << 24 | (uint)(rNE & 3) << 22 | (uint)(rNW & 3) << 20
        | (uint)(tSW & 31) << 15 | (uint)(tSE & 31) << 10 | (uint)(tNE & 31) << 5 | (uint)(tNW & 31);

    /// <summary>The palette code of land cell (cx, cy) from its four corner vertices' terrain words.</summary>
    public static uint PaletteCode(ushort sw, ushort se, ushort ne, ushort nw) =>
        PaletteCode(TerrainWord.Road(sw), TerrainWord.Road(se), TerrainWord.Road(ne), TerrainWord.Road(nw),
            TerrainWord.Type(sw), TerrainWord.Type(se), TerrainWord.Type(ne), TerrainWord.Type(nw));

    /// <summary>The alpha maps in the order <see cref="TerrainOverlay.AlphaMap"/> indexes them: corner, side, road.</summary>
    public static IReadOnlyList<uint> AlphaMaps(TexMerge merge)
    {
        ArgumentNullException.ThrowIfNull(merge);
        return [.. merge.CornerTerrainMaps.Select(m => m.TextureId), .. merge.SideTerrainMaps.Select(m => m.TextureId), .. merge.RoadMaps.Select(m => m.TextureId)];
    }

    /// <summary>Retail <c>TexMerge::GetTerrainTex</c>: the first texture description of the type, else the first of all (null when there are none).</summary>
    public static TerrainTex? TerrainTexture(TexMerge merge, int terrainType)
    {
        ArgumentNullException.ThrowIfNull(merge);
        foreach (var d in merge.TerrainDescs)
            if (d.TerrainType == terrainType) return d.TerrainTex;
        return merge.TerrainDescs.Count > 0 ? merge.TerrainDescs[0].TerrainTex : null;
    }

    /// <summary>How the cell with this palette code is textured.</summary>
    public static TerrainCellBlend Select(TexMerge merge, uint paletteCode)
    {
        ArgumentNullException.ThrowIfNull(merge);
        Span<int> t = [(int)(paletteCode >> 15) & 31, (int)(paletteCode >> 10) & 31, (int)(paletteCode >> 5) & 31, (int)paletteCode & 31];
        var (roadMask, road0, road1) = GetRoadCode(paletteCode);
        if (roadMask == 0xF) return new TerrainCellBlend(paletteCode, RoadType, [], []); // all road: the road texture alone
        var (baseType, layers) = GetTerrain(t);
        var overlays = new List<TerrainOverlay>(3);
        foreach (var (type, code) in layers)
        {
            if (FindTerrainAlpha(merge, paletteCode, code) is { } found) overlays.Add(new TerrainOverlay(type, found.Index, found.Rotation));
        }
        var roads = new List<TerrainOverlay>(2);
        foreach (uint code in (ReadOnlySpan<uint>)[road0, road1])
        {
            if (code == 0) break;
            if (FindRoadAlpha(merge, paletteCode, code) is { } found)
                roads.Add(new TerrainOverlay(RoadType, merge.CornerTerrainMaps.Count + merge.SideTerrainMaps.Count + found.Index, found.Rotation));
        }
        return new TerrainCellBlend(paletteCode, baseType, overlays, roads);
    }

    /// <summary>Retail <c>TexMerge::GetTerrain</c>: the base type and the overlays with their corner codes.</summary>
    private static (int Base, List<(int Type, uint Code)> Overlays) GetTerrain(ReadOnlySpan<int> t)
    {
        for (int i = 0; i < 3; i++)
        {
            for (int j = i + 1; j < 4; j++)
            {
                if (t[i] != t[j]) continue;
                // Some corners share a type: it is the base; the others are at most two overlays.
                int baseType = t[i];
                var layers = new List<(int, uint)>(2);
                for (int k = 0; k < 4; k++)
                {
                    if (t[k] == baseType) continue;
                    if (layers.Count == 0)
                    {
                        layers.Add((t[k], 1u << k));
                        continue;
                    }
                    var (firstType, firstCode) = layers[0];
                    if (t[k] == firstType && firstCode == 1u << (k - 1)) layers[0] = (firstType, firstCode + (1u << k));
                    else layers.Add((t[k], 1u << k));
                    break;
                }
                return (baseType, layers);
            }
        }
        return (t[0], [(t[1], 2u), (t[2], 4u), (t[3], 8u)]); // four types: south-west is the base
    }

    /// <summary>Retail <c>TexMerge::GetRoadCode</c>: which corners carry road, and the one or two road codes to draw.</summary>
    private static (uint Mask, uint First, uint Second) GetRoadCode(uint paletteCode)
    {
        uint mask = 0;
        if ((paletteCode & 0x0C000000) != 0) mask |= 1;
        if ((paletteCode & 0x03000000) != 0) mask |= 2;
        if ((paletteCode & 0x00C00000) != 0) mask |= 4;
        if ((paletteCode & 0x00300000) != 0) mask |= 8;
        return mask switch
        {
            0xF => (mask, 0, 0),
            0xE => (mask, 6, 12),
            0xD => (mask, 9, 12),
            0xB => (mask, 9, 3),
            0x7 => (mask, 3, 6),
            _ => (mask, mask, 0),
        };
    }

    /// <summary>Retail's pick among <paramref name="count"/> maps: the palette code hashed in 32-bit arithmetic, scaled by 2⁻³².</summary>
    internal static int PseudoRandomIndex(uint paletteCode, int count)
    {
        uint hash = unchecked(1379576222u * paletteCode - 1372186442u);
        return (int)((ulong)hash * (ulong)count >> 32);
    }

    /// <summary>A map's code turned a quarter: the corner bits shift round (retail <c>c *= 2; if c ≥ 16, c −= 15</c>).</summary>
    internal static uint Rotate(uint code)
    {
        code *= 2;
        return code >= 16 ? code - 15 : code;
    }

    /// <summary>Retail <c>TexMerge::FindTerrainAlpha</c>: corner codes use the corner maps, others the side maps.</summary>
    private static (int Index, int Rotation)? FindTerrainAlpha(TexMerge merge, uint paletteCode, uint code)
    {
        bool corner = code is 1 or 2 or 4 or 8;
        var maps = corner ? merge.CornerTerrainMaps : merge.SideTerrainMaps;
        if (maps.Count == 0) return null;
        int pick = PseudoRandomIndex(paletteCode, maps.Count);
        uint c = maps[pick].TCode;
        for (int rotation = 0; rotation < 4; rotation++)
        {
            if (c == code) return ((corner ? 0 : merge.CornerTerrainMaps.Count) + pick, rotation);
            c = Rotate(c);
        }
        return null;
    }

    /// <summary>Retail <c>TexMerge::FindRoadAlpha</c>: from the hashed pick, the first road map that some rotation fits.</summary>
    private static (int Index, int Rotation)? FindRoadAlpha(TexMerge merge, uint paletteCode, uint code)
    {
        var maps = merge.RoadMaps;
        if (maps.Count == 0) return null;
        int pick = PseudoRandomIndex(paletteCode, maps.Count);
        for (int i = 0; i < maps.Count; i++)
        {
            int index = (pick + i) % maps.Count;
            uint c = maps[index].RCode;
            for (int rotation = 0; rotation < 4; rotation++)
            {
                if (c == code) return (index, rotation);
                c = Rotate(c);
            }
        }
        return null;
    }
}
