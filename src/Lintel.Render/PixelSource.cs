namespace Lintel.Render;

/// <summary>What last wrote a pixel of a rendered frame (the conformance tests read this, not the colours).</summary>
public enum PixelSource : byte
{
    /// <summary>Nothing: the pixel still holds the clear colour.</summary>
    Clear,

    /// <summary>The sky behind the landscape.</summary>
    Sky,

    /// <summary>Terrain of the landscape.</summary>
    Terrain,

    /// <summary>A building shell or an outdoor static object, drawn by the landscape.</summary>
    BuildingExterior,

    /// <summary>An EnvCell's geometry or one of its static objects; the cell id is in <see cref="RenderedFrame.CellIds"/>.</summary>
    Cell,

    /// <summary>A moving body drawn in a step (the step's cell id, if any, is in <see cref="RenderedFrame.CellIds"/>).</summary>
    Body,
}
