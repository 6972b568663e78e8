using System.Collections.Concurrent;
using System.Runtime.CompilerServices;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.Render;

/// <summary>
/// Materials and models of a world's portal records: Surface → SurfaceTexture → its first RenderSurface → Palette,
/// decoded once per Surface record; a Setup's parts at rest once per Setup record. The records come from the world's
/// one <see cref="PortalRecords"/> (the same objects physics reads, parsed once), and what is derived from them hangs
/// off the record it came from and is charged to it, so the graph's memory budget covers it and evicting the record
/// releases it. Whatever goes wrong (missing record, bad bytes, unsupported format) yields the fallback checker and a
/// line in <see cref="Problems"/>, never an exception in a frame. Thread-safe; a lookup of what is cached allocates
/// nothing. The portal dat belongs to the caller and must outlive this source: a read after it is disposed throws
/// <see cref="ObjectDisposedException"/> (not cached as a fallback).
/// </summary>
public sealed class DatAssetSource : IAssetSource
{
    private readonly PortalRecords _records;
    private readonly ConditionalWeakTable<Surface, Material> _materials = [];
    private readonly ConditionalWeakTable<object, ModelPart[]> _parts = []; // keyed by the Setup or GfxObj record

    // The fallbacks of ids the dat cannot give at all (no record, unreadable): one small entry per bad id a world names.
    private readonly ConcurrentDictionary<uint, Material> _unreadable = new();
    private readonly ConcurrentDictionary<uint, string> _problems = new();

    /// <param name="records">The world's records: <see cref="DatWorldSource.Records"/> (or <see cref="CellGraph.Records"/>).</param>
    public DatAssetSource(PortalRecords records)
    {
        ArgumentNullException.ThrowIfNull(records);
        _records = records;
    }

    public PortalRecords Records => _records;

    /// <summary>One message per id that could not be resolved.</summary>
    public IReadOnlyCollection<string> Problems => _problems.Values.ToList();

    public Material GetMaterial(uint surfaceId)
    {
        if (!_records.TryGet<Surface>(surfaceId, out var surface, out var problem))
            return _unreadable.TryGetValue(surfaceId, out var known) ? known : _unreadable.GetOrAdd(surfaceId, Fail(surfaceId, problem));
        return _materials.TryGetValue(surface, out var material) ? material : Build(surface);
    }

    // A method of its own: the lambda's captured local would otherwise be allocated on every call.
    private Material Build(Surface surface)
    {
        var built = Load(surface);
        var kept = _materials.GetValue(surface, _ => built);
        if (ReferenceEquals(kept, built)) _records.ChargeDerived(surface, built.EstimatedBytes);
        return kept;
    }

    public GfxObj? GetGfxObj(uint id)
    {
        if (id >> 24 != GfxObj.IdPrefix >> 24) return null; // Setups are drawn by their parts (GetParts)
        if (_records.TryGet<GfxObj>(id, out var gfx, out var problem)) return gfx;
        Note(id, "model", problem);
        return null;
    }

    public IReadOnlyList<ModelPart> GetParts(uint modelId)
    {
        object? record = (modelId >> 24) switch
        {
            0x01 => GetGfxObj(modelId),
            0x02 => _records.TryGet<Setup>(modelId, out var setup, out var problem) ? setup : Note(modelId, "model", problem),
            _ => null,
        };
        if (record == null) return [];
        bool had = _parts.TryGetValue(record, out var parts);
        return had && Current(parts!) ? parts! : Build(record, had ? parts : null);
    }

    private ModelPart[] Build(object record, ModelPart[]? stale)
    {
        var built = record is Setup s ? LoadParts(s) : [new ModelPart((GfxObj)record, AFrame.Identity, 1)];
        _parts.AddOrUpdate(record, built);
        // A rebuild replaces parts already charged to the record: only what it adds is charged.
        _records.ChargeDerived((IDatRecord)record, MemoryEstimateOf(built) - (stale == null ? 0 : MemoryEstimateOf(stale)));
        return built;
    }

    /// <summary>
    /// Whether each part is still the GfxObj the records hold (one the budget evicted and parsed again is a new object:
    /// the parts are rebuilt, rather than keep an uncounted copy alive). Each lookup also marks the part recently used.
    /// </summary>
    private bool Current(ModelPart[] parts)
    {
        for (int i = 0; i < parts.Length; i++)
        {
            var g = parts[i].GfxObj;
            if (!_records.TryGet<GfxObj>(g.Id, out var now, out _) || !ReferenceEquals(now, g)) return false;
        }
        return true;
    }

    private static long MemoryEstimateOf(ModelPart[] parts) => 24 + parts.Length * (8 + 64L);

    private ModelPart[] LoadParts(Setup setup)
    {
        try
        {
            var parts = new List<ModelPart>(setup.Parts.Count);
            for (int k = 0; k < setup.Parts.Count; k++)
            {
                if (GetGfxObj(setup.Parts[k]) is not { } gfx) continue;
                var (frame, scale) = SetupRest.Part(setup, k, $"model 0x{setup.Id:X8}:");
                parts.Add(new ModelPart(gfx, frame, scale));
            }
            return [.. parts];
        }
        catch (Exception e) when (e is not (OutOfMemoryException or ObjectDisposedException))
        {
            Note(setup.Id, "model", e.Message);
            return [];
        }
    }

    private Material Load(Surface surface)
    {
        try
        {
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
            var texture = _records.Get<SurfaceTexture>(surface.OrigTextureId);
            if (texture.RenderSurfaceIds.Count == 0)
                return Fail(surface.Id, $"surface texture 0x{surface.OrigTextureId:X8} lists no render surfaces");
            var render = _records.Get<RenderSurface>(texture.RenderSurfaceIds[0]);
            uint paletteId = surface.OrigPaletteId != 0 ? surface.OrigPaletteId : render.DefaultPaletteId ?? 0;
            var palette = paletteId != 0 && TextureDecoder.RequiresPalette(render.Format) ? _records.Get<Palette>(paletteId) : null;
            var image = TextureDecoder.Decode(render, palette, TextureDecodeOptions.For(surface));
            return Material.Textured(image, blend, opacity, luminous);
        }
        catch (Exception e) when (e is not (OutOfMemoryException or ObjectDisposedException)) // a frame must never crash on bad data
        {
            return Fail(surface.Id, e.Message);
        }
    }

    private Material Fail(uint surfaceId, string why)
    {
        Note(surfaceId, "surface", why);
        return Material.Fallback();
    }

    /// <summary>Records a problem once per id (a frame that meets it again allocates nothing); returns null.</summary>
    private object? Note(uint id, string what, string why)
    {
        if (!_problems.ContainsKey(id)) _problems.TryAdd(id, $"{what} 0x{id:X8}: {why}");
        return null;
    }
}
