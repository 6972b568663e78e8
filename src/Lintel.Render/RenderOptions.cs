using System.Numerics;

namespace Lintel.Render;

/// <summary>Settings of <see cref="FrameRenderer.Render"/>.</summary>
public sealed record RenderOptions
{
    public static RenderOptions Default { get; } = new();

    /// <summary>What every pixel starts as: loud, so that holes show.</summary>
    public Rgba ClearColor { get; init; } = Rgba.Magenta;

    public TextureFilter Filter { get; init; } = TextureFilter.Nearest;

    /// <summary>Flat directional shading (off: surfaces show their exact texel/colour values).</summary>
    public bool Shading { get; init; } = true;

    /// <summary>World direction towards the light (landblock frame, z up).</summary>
    public Vector3 LightDirection { get; init; } = Vector3.Normalize(new Vector3(0.35f, 0.55f, 0.76f));

    public SkyGradient Sky { get; init; } = SkyGradient.Default;

    public TerrainPalette Terrain { get; init; } = TerrainPalette.Default;

    /// <summary>Landblocks drawn around the camera's by a landscape step: 1 = the 3×3 block.</summary>
    public int LandscapeRadius { get; init; } = 1;

    /// <summary>Draw the statics of each visible EnvCell and the outdoor statics and scenery of each landblock the landscape draws.</summary>
    public bool CellStatics { get; init; } = true;

    /// <summary>Outline each cell step's region, the outside view and a cell-id label (colour only; sources untouched).</summary>
    public bool Overlay { get; init; }
}
