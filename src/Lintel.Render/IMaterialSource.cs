using System.Collections.Concurrent;
using Lintel.Dat.Records;
using Lintel.World;

namespace Lintel.Render;

/// <summary>Resolves Surface ids (0x08……) to materials. Implementations never throw: an unreadable surface gets a fallback.</summary>
public interface IMaterialSource
{
    Material GetMaterial(uint surfaceId);
}

/// <summary>Resolves GfxObj ids (0x01……) for static objects; null when there is no such model.</summary>
public interface IModelSource
{
    GfxObj? GetGfxObj(uint id);

    /// <summary>
    /// What to draw for a static object's model: a GfxObj as one part at the object's frame; a Setup as its parts
    /// at rest. The default knows GfxObjs only.
    /// </summary>
    IReadOnlyList<ModelPart> GetParts(uint modelId) => GetGfxObj(modelId) is { } g ? [new ModelPart(g, AFrame.Identity, 1)] : [];
}

/// <summary>Materials and models from one place (a portal dat): what a <see cref="FrameRenderer"/> draws a world with.</summary>
public interface IAssetSource : IMaterialSource, IModelSource;

/// <summary>One drawable part of a model: a GfxObj, its frame within the model and its scale.</summary>
public sealed record ModelPart(GfxObj GfxObj, AFrame Frame, float Scale);

/// <summary>
/// Materials without a dat: explicit colours or materials per surface id, and otherwise a deterministic colour
/// made from the id, so synthetic scenes and tests need no textures. Thread-safe.
/// </summary>
public sealed class SolidMaterialSource : IMaterialSource
{
    private readonly ConcurrentDictionary<uint, Material> _materials = new();

    public SolidMaterialSource Add(uint surfaceId, Material material)
    {
        _materials[surfaceId] = material;
        return this;
    }

    public SolidMaterialSource Add(uint surfaceId, Rgba color) => Add(surfaceId, Material.Solid(color));

    public Material GetMaterial(uint surfaceId) => _materials.GetOrAdd(surfaceId, id => Material.Solid(ColorFor(id)));

    /// <summary>A mid-bright colour hashed from the id, never magenta-like or sky-blue-like.</summary>
    public static Rgba ColorFor(uint id)
    {
        uint h = id * 2654435761u;
        h ^= h >> 15;
        // Warm, earthy tones: red ≥ blue keeps them apart from both the clear colour and the sky.
        byte r = (byte)(120 + (h & 0x7F)), g = (byte)(80 + ((h >> 8) & 0x7F)), b = (byte)(40 + ((h >> 16) & 0x3F));
        return new Rgba(r, g, b);
    }
}
