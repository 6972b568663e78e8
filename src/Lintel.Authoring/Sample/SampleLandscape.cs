using Lintel.Dat.Records;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The sample Region's terrain texturing, shaped as retail's (TerrainDesc → LandSurf → TexMerge): a TerrainTex for
/// each of the 32 terrain types and the road type 0x20, corner and side blend masks, and road masks. Every texture
/// is a SurfaceTexture (0x0500_02xx terrain, 0x0500_03xx masks) over one 64 × 64 RenderSurface (0x0600_02xx
/// CUSTOM_LSCAPE_R8G8B8, 0x0600_03xx CUSTOM_LSCAPE_ALPHA), as the client's landscape textures are stored.
/// </summary>
internal static class SampleLandscape
{
    /// <summary>Retail's road pseudo terrain type in the TexMerge list.</summary>
    public const uint RoadType = 0x20;

    private sealed record Texture(uint Low, Func<uint[]> Pixels);

    // One texture per family; terrain types share their family's.
    private static readonly Texture Rock = new(0x0200, SampleTextures.TerrainRock);
    private static readonly Texture Grass = new(0x0201, SampleTextures.TerrainGrass);
    private static readonly Texture Dirt = new(0x0202, SampleTextures.TerrainDirt);
    private static readonly Texture Sand = new(0x0203, SampleTextures.TerrainSand);
    private static readonly Texture Snow = new(0x0204, SampleTextures.TerrainSnow);
    private static readonly Texture Water = new(0x0205, SampleTextures.TerrainWater);
    private static readonly Texture Forest = new(0x0206, SampleTextures.TerrainForest);
    private static readonly Texture Road = new(0x0207, SampleTextures.TerrainRoad);
    private static readonly Texture[] Terrains = [Rock, Grass, Dirt, Sand, Snow, Water, Forest, Road];

    /// <summary>The family of each terrain type 0..31, in the retail TerrainTextureType order.</summary>
    private static readonly Texture[] TypeFamily =
    [
        Rock, Grass, Snow, Grass, Grass, Dirt, Rock, Dirt,          // BarrenRock … PackedDirt
        Dirt, Grass, Sand, Sand, Rock, Rock, Rock, Snow,            // PatchyDirt … Snow
        Water, Water, Water, Water, Water, Forest, Water, Water,    // WaterRunning … SeaSlime
        Dirt, Rock, Rock, Snow, Forest, Forest, Rock, Rock,         // Argila … DesolateLands
    ];

    /// <summary>A blend mask: its TexMerge code (which cell corners it covers, bit 1 = one corner, rotated by doubling mod 15) and shape.</summary>
    private sealed record Mask(uint Low, uint Code, Func<float, float, float> Coverage);

    private static float Smooth(float edge0, float edge1, float x)
    {
        float t = Math.Clamp((x - edge0) / (edge1 - edge0), 0, 1);
        return t * t * (3 - 2 * t);
    }

    // Corner masks cover code 8's corner (u, v small); side masks code 9's edge (two corners); road masks a band.
    private static readonly Mask[] Corners =
    [
        new(0x0300, 8, (u, v) => 1 - Smooth(0.35f, 0.6f, MathF.Sqrt(u * u + v * v))),
        new(0x0301, 8, (u, v) => 1 - Smooth(0.3f, 0.7f, u + v)),
    ];

    private static readonly Mask[] Sides =
    [
        new(0x0310, 9, (u, v) => 1 - Smooth(0.35f, 0.6f, u)),
        new(0x0311, 9, (u, v) => 1 - Smooth(0.3f, 0.65f, u + 0.05f * MathF.Sin(v * 12))),
    ];

    private static readonly Mask[] Roads =
    [
        new(0x0320, 8, (u, v) => 1 - Smooth(0.18f, 0.24f, MathF.Sqrt(u * u + v * v))),
        new(0x0321, 9, (u, v) => 1 - Smooth(0.18f, 0.24f, u)),
        new(0x0322, 10, (u, v) => 1 - Smooth(0.12f, 0.18f, MathF.Abs(u - v))),
        new(0x0323, 11, (u, v) => 1 - Smooth(0.18f, 0.24f, MathF.Min(u, 1 - v))),
    ];

    private static uint TextureId(uint low) => 0x05000000 | low;

    private static uint RenderSurfaceId(uint low) => 0x06000000 | low;

    /// <summary>The land surface (texture merging) for the Region's TerrainDesc.</summary>
    public static LandSurf LandSurf() => new()
    {
        Type = 0,
        TexMerge = new TexMerge
        {
            BaseTexSize = SampleTextures.Size,
            CornerTerrainMaps = [.. Corners.Select(m => new TerrainAlphaMap { TCode = m.Code, TextureId = TextureId(m.Low) })],
            SideTerrainMaps = [.. Sides.Select(m => new TerrainAlphaMap { TCode = m.Code, TextureId = TextureId(m.Low) })],
            RoadMaps = [.. Roads.Select(m => new RoadAlphaMap { RCode = m.Code, TextureId = TextureId(m.Low) })],
            TerrainDescs =
            [
                .. TypeFamily.Select((t, i) => Desc((uint)i, t)),
                Desc(RoadType, Road),
            ],
        },
    };

    private static TerrainTextureDesc Desc(uint type, Texture t) => new()
    {
        TerrainType = type,
        TerrainTex = new TerrainTex
        {
            TextureId = TextureId(t.Low),
            TexTiling = 1,
            MaxVertBright = 255,
            MinVertBright = 200,
            MaxVertSaturate = 255,
            MinVertSaturate = 220,
            MaxVertHue = 0,
            MinVertHue = 0,
            DetailTexTiling = 0,
            DetailTextureId = 0, // no detail texture
        },
    };

    /// <summary>The SurfaceTextures and RenderSurfaces of every terrain texture and mask.</summary>
    public static IEnumerable<IDatRecord> Records()
    {
        foreach (var t in Terrains)
        {
            yield return new SurfaceTexture { Id = TextureId(t.Low), TextureType = SurfaceTextureType.Texture2D, RenderSurfaceIds = [RenderSurfaceId(t.Low)] };
            var pixels = t.Pixels();
            var rgb = new byte[pixels.Length * 3];
            for (int i = 0; i < pixels.Length; i++)
            {
                rgb[3 * i] = (byte)(pixels[i] >> 16);
                rgb[3 * i + 1] = (byte)(pixels[i] >> 8);
                rgb[3 * i + 2] = (byte)pixels[i];
            }
            yield return new RenderSurface { Id = RenderSurfaceId(t.Low), Width = SampleTextures.Size, Height = SampleTextures.Size, Format = PixelFormat.CustomLscapeR8G8B8, SourceData = rgb };
        }
        foreach (var m in Corners.Concat(Sides).Concat(Roads))
        {
            yield return new SurfaceTexture { Id = TextureId(m.Low), TextureType = SurfaceTextureType.Texture2D, RenderSurfaceIds = [RenderSurfaceId(m.Low)] };
            yield return new RenderSurface { Id = RenderSurfaceId(m.Low), Width = SampleTextures.Size, Height = SampleTextures.Size, Format = PixelFormat.CustomLscapeAlpha, SourceData = SampleTextures.Alpha(m.Coverage) };
        }
    }
}
