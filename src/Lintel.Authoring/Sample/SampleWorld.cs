using Lintel.World.Sources;

namespace Lintel.Authoring.Sample;

/// <summary>Options of the sample world.</summary>
public sealed record SampleWorldOptions
{
    /// <summary>Also write an N×N grid dungeon (N = 32 gives 1,024 cells); null = none.</summary>
    public int? GridSize { get; init; }

    /// <summary>Cells in the benchmark corridor dungeon.</summary>
    public int CorridorLength { get; init; } = 500;
}

/// <summary>
/// The deterministic sample world Lintel proves itself on: real client_cell_1.dat (256-byte blocks) and
/// client_portal.dat (1024-byte blocks) plus manifest.json.
/// </summary>
public static class SampleWorld
{
    /// <summary>Bump when the world's content changes, so cached copies are rebuilt.</summary>
    public const int Version = 1;

    /// <summary>Writes the world into <paramref name="directory"/> (created if needed) and returns its manifest.</summary>
    public static WorldManifest Build(string directory, SampleWorldOptions? options = null) =>
        throw new NotImplementedException("the sample world is being authored");
}
