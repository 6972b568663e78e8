using System.Collections.Concurrent;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Render;

/// <summary>
/// Materials and models read from a portal dat: Surface → SurfaceTexture → its first RenderSurface → Palette,
/// decoded once and cached. Whatever goes wrong (missing record, bad bytes, unsupported format) yields the
/// fallback checker and a line in <see cref="Problems"/>, never an exception in a frame. Thread-safe. The portal dat
/// belongs to the caller and must outlive this source: a lookup after it is disposed throws
/// <see cref="ObjectDisposedException"/> (not cached as a fallback).
/// </summary>
public sealed class DatAssetSource : IAssetSource
{
    private readonly DatFile _portal;
    private readonly ConcurrentDictionary<uint, Material> _materials = new();
    private readonly ConcurrentDictionary<uint, GfxObj?> _models = new();
    private readonly ConcurrentDictionary<uint, ModelPart[]> _parts = new();
    private readonly ConcurrentDictionary<uint, string> _problems = new();

    public DatAssetSource(DatFile portal)
    {
        ArgumentNullException.ThrowIfNull(portal);
        _portal = portal;
    }

    /// <summary>One message per id that could not be resolved.</summary>
    public IReadOnlyCollection<string> Problems => _problems.Values.ToList();

    public Material GetMaterial(uint surfaceId) => _materials.GetOrAdd(surfaceId, Load);

    public GfxObj? GetGfxObj(uint id) => _models.GetOrAdd(id, LoadModel);

    public IReadOnlyList<ModelPart> GetParts(uint modelId) => _parts.GetOrAdd(modelId, LoadParts);

    private ModelPart[] LoadParts(uint modelId)
    {
        if (modelId >> 24 != 0x02) return GetGfxObj(modelId) is { } g ? [new ModelPart(g, AFrame.Identity, 1)] : [];
        try
        {
            var setup = _portal.ReadRecord<Setup>(modelId);
            var parts = new List<ModelPart>(setup.Parts.Count);
            for (int k = 0; k < setup.Parts.Count; k++)
            {
                if (GetGfxObj(setup.Parts[k]) is not { } gfx) continue;
                var (frame, scale) = SetupRest.Part(setup, k, $"model 0x{modelId:X8}:");
                parts.Add(new ModelPart(gfx, frame, scale));
            }
            return [.. parts];
        }
        catch (Exception e) when (e is not (OutOfMemoryException or ObjectDisposedException))
        {
            _problems[modelId] = $"model 0x{modelId:X8}: {e.Message}";
            return [];
        }
    }

    private Material Load(uint surfaceId)
    {
        try
        {
            var surface = _portal.ReadRecord<Surface>(surfaceId);
            var type = surface.Type;
            bool luminous = (type & SurfaceType.Luminous) != 0 || surface.Luminosity > 0;
            var blend = (type & (SurfaceType.Translucent | SurfaceType.Alpha)) != 0 ? MaterialBlend.Translucent
                : surface.IsClipMap ? MaterialBlend.AlphaTest : MaterialBlend.Opaque;
            float opacity = (type & SurfaceType.Translucent) != 0 ? 1f - surface.Translucency : 1f;
            if (!surface.HasTexture)
            {
                var c = surface.Color;
                return Material.Solid(new Rgba(c.R, c.G, c.B), blend, opacity, luminous);
            }
            var texture = _portal.ReadRecord<SurfaceTexture>(surface.OrigTextureId);
            if (texture.RenderSurfaceIds.Count == 0)
                return Fail(surfaceId, $"surface texture 0x{surface.OrigTextureId:X8} lists no render surfaces");
            var render = _portal.ReadRecord<RenderSurface>(texture.RenderSurfaceIds[0]);
            uint paletteId = surface.OrigPaletteId != 0 ? surface.OrigPaletteId : render.DefaultPaletteId ?? 0;
            var palette = paletteId != 0 && TextureDecoder.RequiresPalette(render.Format) ? _portal.ReadRecord<Palette>(paletteId) : null;
            var image = TextureDecoder.Decode(render, palette, TextureDecodeOptions.For(surface));
            return Material.Textured(image, blend, opacity, luminous);
        }
        catch (Exception e) when (e is not (OutOfMemoryException or ObjectDisposedException)) // a frame must never crash on bad data
        {
            return Fail(surfaceId, e.Message);
        }
    }

    private Material Fail(uint surfaceId, string why)
    {
        _problems[surfaceId] = $"surface 0x{surfaceId:X8}: {why}";
        return Material.Fallback();
    }

    private GfxObj? LoadModel(uint id)
    {
        if (id >> 24 != GfxObj.IdPrefix >> 24) return null; // Setups are drawn by their parts (GetParts)
        try
        {
            return _portal.ReadRecord<GfxObj>(id);
        }
        catch (Exception e) when (e is not (OutOfMemoryException or ObjectDisposedException))
        {
            _problems[id] = $"model 0x{id:X8}: {e.Message}";
            return null;
        }
    }
}
