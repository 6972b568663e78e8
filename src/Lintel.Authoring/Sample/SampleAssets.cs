using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The sample world's portal-dat assets: every Surface the structures, props, scenery and the body use, each with its
/// SurfaceTexture (0x05……) → RenderSurface (0x06……, 64 × 64; A8R8G8B8, or P8 with a Palette 0x04……).
/// Surface, texture, render surface and palette of one material share their low 16 bits.
/// </summary>
internal static class SampleAssets
{
    /// <summary>Cottage and inn rooms (the authoring defaults 0x08000100–0x08000103).</summary>
    public static RoomSurfaces Rooms => RoomSurfaces.Default;

    /// <summary>Inn rooms with ochre limewashed walls (room-2 of the line).</summary>
    public static RoomSurfaces Ochre { get; } = RoomSurfaces.Default with { Wall = 0x08000104 };

    /// <summary>Inn rooms with pale blue limewashed walls (room-3 of the line).</summary>
    public static RoomSurfaces Blue { get; } = RoomSurfaces.Default with { Wall = 0x08000105 };

    /// <summary>Shells of the cottage and the inn (the defaults 0x08000110–0x08000112).</summary>
    public static ShellSurfaces Shell => ShellSurfaces.Default;

    /// <summary>Cellars: stone walls, earth floor, joists, stone steps.</summary>
    public static RoomSurfaces Cellar { get; } = new(0x08000120, 0x08000121, 0x08000122, 0x08000123);

    /// <summary>Mansion rooms: wallpaper, marble, coffered ceiling, carpeted stairs.</summary>
    public static RoomSurfaces Mansion { get; } = new(0x08000130, 0x08000131, 0x08000132, 0x08000133);

    /// <summary>The mansion's shell: brick, slate, limestone.</summary>
    public static ShellSurfaces MansionShell { get; } = new(0x08000140, 0x08000141, 0x08000142);

    /// <summary>Dungeons: grey blocks, cobbles, dark stone, chevroned ramps.</summary>
    public static RoomSurfaces Dungeon { get; } = new(0x08000150, 0x08000151, 0x08000152, 0x08000153);

    private sealed record Material(uint SurfaceId, Func<uint[]> Pixels, bool Paletted);

    private static readonly IReadOnlyList<Material> Materials =
    [
        new(0x08000100, SampleTextures.Plaster, false),
        new(0x08000101, SampleTextures.Planks, false),
        new(0x08000102, SampleTextures.Beams, false),
        new(0x08000103, SampleTextures.WoodSteps, false),
        new(0x08000104, SampleTextures.OchreWash, false),
        new(0x08000105, SampleTextures.BlueWash, false),
        new(0x08000110, SampleTextures.HalfTimber, false),
        new(0x08000111, SampleTextures.Shingles, true),
        new(0x08000112, SampleTextures.DarkWood, false),
        new(0x08000120, SampleTextures.CellarStone, true),
        new(0x08000121, SampleTextures.Earth, false),
        new(0x08000122, SampleTextures.Joists, false),
        new(0x08000123, SampleTextures.StoneSteps, false),
        new(0x08000130, SampleTextures.Wallpaper, false),
        new(0x08000131, SampleTextures.Marble, false),
        new(0x08000132, SampleTextures.Coffers, false),
        new(0x08000133, SampleTextures.Carpet, false),
        new(0x08000140, SampleTextures.Brick, true),
        new(0x08000141, SampleTextures.Slate, false),
        new(0x08000142, SampleTextures.Limestone, false),
        new(0x08000150, SampleTextures.DungeonBlocks, true),
        new(0x08000151, SampleTextures.Cobbles, false),
        new(0x08000152, SampleTextures.DarkStone, false),
        new(0x08000153, SampleTextures.Chevrons, false),
        new(SampleScenery.Bark, SampleTextures.Bark, false),
        new(SampleScenery.Leaves, SampleTextures.Leaves, true),
        new(SampleScenery.Stone, SampleTextures.Rock, false),
        new(SampleBody.Skin, SampleTextures.Skin, false),
        new(SampleBody.Tunic, SampleTextures.Tunic, false),
        new(SampleBody.Breeches, SampleTextures.Breeches, false),
    ];

    /// <summary>Every Surface id the sample world uses.</summary>
    public static IEnumerable<uint> SurfaceIds => Materials.Select(m => m.SurfaceId);

    /// <summary>The free-standing props: the crypt's pillar, the street's well-head and the boundary stone on the east seam (GfxObjs with drawing and physics BSPs).</summary>
    public static IEnumerable<IDatRecord> Props()
    {
        yield return Lintel.Authoring.Props.Box(SampleIds.Pillar, new Box3(new Vector3(-0.3f, -0.3f, 0), new Vector3(0.3f, 0.3f, 2.9f)), Dungeon.Wall);
        yield return Lintel.Authoring.Props.Box(SampleIds.WellHead, new Box3(new Vector3(-0.6f, -0.6f, 0), new Vector3(0.6f, 0.6f, 1f)), Cellar.Wall);
        yield return Lintel.Authoring.Props.Box(SampleIds.BoundaryStone, new Box3(new Vector3(-1f, -0.3f, -0.5f), new Vector3(1f, 0.3f, 1.2f)), Cellar.Wall);
    }

    /// <summary>The Surfaces, SurfaceTextures, RenderSurfaces and Palettes, in id order per kind.</summary>
    public static IEnumerable<IDatRecord> MaterialRecords()
    {
        foreach (var m in Materials)
        {
            uint low = m.SurfaceId & 0xFFFF;
            uint textureId = 0x05000000 | low, renderId = 0x06000000 | low, paletteId = 0x04000000 | low;
            yield return new Surface
            {
                Id = m.SurfaceId,
                Type = SurfaceType.Base1Image,
                OrigTextureId = textureId,
                OrigPaletteId = 0,
                Translucency = 0,
                Luminosity = 0,
                Diffuse = 1,
            };
            yield return new SurfaceTexture { Id = textureId, TextureType = SurfaceTextureType.Texture2D, RenderSurfaceIds = [renderId] };
            var pixels = m.Pixels();
            if (!m.Paletted)
            {
                var bytes = new byte[pixels.Length * 4];
                for (int i = 0; i < pixels.Length; i++)
                {
                    uint p = pixels[i];
                    bytes[4 * i] = (byte)p;
                    bytes[4 * i + 1] = (byte)(p >> 8);
                    bytes[4 * i + 2] = (byte)(p >> 16);
                    bytes[4 * i + 3] = (byte)(p >> 24);
                }
                yield return new RenderSurface { Id = renderId, Width = SampleTextures.Size, Height = SampleTextures.Size, Format = PixelFormat.A8R8G8B8, SourceData = bytes };
                continue;
            }
            var (indices, colours) = Palettise(pixels);
            yield return new RenderSurface
            {
                Id = renderId,
                Width = SampleTextures.Size,
                Height = SampleTextures.Size,
                Format = PixelFormat.P8,
                SourceData = indices,
                DefaultPaletteId = paletteId,
            };
            yield return new Palette { Id = paletteId, Colors = [.. colours.Select(c => new ColorArgb(c))] };
        }
    }

    /// <summary>Indexes the pixels into at most 256 colours, dropping low bits until they fit (first-seen order).</summary>
    private static (byte[] Indices, List<uint> Colours) Palettise(uint[] pixels)
    {
        foreach (uint mask in new uint[] { 0xFFFFFFFF, 0xFFFEFEFE, 0xFFFCFCFC, 0xFFF8F8F8, 0xFFF0F0F0, 0xFFE0E0E0 })
        {
            var index = new Dictionary<uint, byte>();
            var colours = new List<uint>();
            var result = new byte[pixels.Length];
            bool fits = true;
            for (int i = 0; i < pixels.Length && fits; i++)
            {
                uint c = pixels[i] & mask;
                if (!index.TryGetValue(c, out byte k))
                {
                    if (colours.Count == 256)
                    {
                        fits = false;
                        break;
                    }
                    k = (byte)colours.Count;
                    index[c] = k;
                    colours.Add(c);
                }
                result[i] = k;
            }
            if (fits) return (result, colours);
        }
        throw new InvalidOperationException("a sample texture has too many colours for a palette");
    }
}
