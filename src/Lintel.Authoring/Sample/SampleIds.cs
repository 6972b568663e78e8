namespace Lintel.Authoring.Sample;

/// <summary>The ids the sample world uses: landblocks, Environments, shells, the body Setup.</summary>
internal static class SampleIds
{
    /// <summary>The town: the cottage (0x0100…) and the inn.</summary>
    public const ushort Town = 0xA9B4;

    /// <summary>East of the town: the mansion with its basement.</summary>
    public const ushort Estate = 0xAAB4;

    /// <summary>Open rolling terrain north of the town.</summary>
    public const ushort NorthWest = 0xA9B5;

    /// <summary>Open rolling terrain north of the estate.</summary>
    public const ushort NorthEast = 0xAAB5;

    /// <summary>The sample dungeon (heights all zero, no buildings, a far wing ~1 km east).</summary>
    public const ushort Dungeon = 0x01F0;

    /// <summary>The benchmark corridor dungeon.</summary>
    public const ushort Corridor = 0x10F0;

    /// <summary>The benchmark N×N grid dungeon (only with <see cref="SampleWorldOptions.GridSize"/>).</summary>
    public const ushort Grid = 0x20F0;

    /// <summary>The person-sized body (two spheres of radius 0.48 m).</summary>
    public const uint BodySetup = 0x02000001;

    public const uint CottageEnvironment = 0x0D000101;
    public const uint InnEnvironment = 0x0D000102;
    public const uint MansionEnvironment = 0x0D000103;
    public const uint DungeonEnvironment = 0x0D000104;
    public const uint CorridorEnvironment = 0x0D000105;
    public const uint GridEnvironment = 0x0D000106;

    public const uint CottageShell = 0x01000A01;
    public const uint InnShell = 0x01000A02;
    public const uint MansionShell = 0x01000A03;

    /// <summary>A 0.6 × 0.6 × 2.9 m stone pillar (origin at the middle of its base), standing in the crypt.</summary>
    public const uint Pillar = 0x01000B01;

    /// <summary>A 1.2 × 1.2 × 1 m stone well-head (origin at the middle of its base), standing on the town's street.</summary>
    public const uint WellHead = 0x01000B02;

    /// <summary>A 2 × 0.6 × 1.2 m boundary stone (origin at the middle of its base), reaching over the town's east seam.</summary>
    public const uint BoundaryStone = 0x01000B03;

    /// <summary>Landblocks with outdoor terrain, west to east, south to north.</summary>
    public static IReadOnlyList<ushort> OutdoorBlocks { get; } = [Town, NorthWest, Estate, NorthEast];
}
