using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// The surfaces (full 0x08…… ids, which must fit the EnvCell's u16 list, i.e. 0x08000000–0x0800FFFF) of a room.
/// Every EnvCell lists them in this fixed order, so polygon surface indices are the same for every cell and
/// identical rooms share one CellStruct: 0 = wall (also portal polygons and invisible panes), 1 = floor,
/// 2 = ceiling, 3 = stairs (treads, risers, ramps).
/// </summary>
public sealed record RoomSurfaces(uint Wall, uint Floor, uint Ceiling, uint Stairs)
{
    public const short WallIndex = 0;
    public const short FloorIndex = 1;
    public const short CeilingIndex = 2;
    public const short StairsIndex = 3;

    /// <summary>Placeholder ids 0x08000100–0x08000103 (the world author supplies the Surface records).</summary>
    public static RoomSurfaces Default { get; } = new(0x08000100, 0x08000101, 0x08000102, 0x08000103);

    internal ushort[] ToEnvCellSurfaces()
    {
        uint[] all = [Wall, Floor, Ceiling, Stairs];
        foreach (var id in all)
            if ((id & 0xFFFF0000) != CellDatIds.SurfacePrefix)
                throw new ArgumentException($"surface 0x{id:X8} does not fit an EnvCell's u16 surface list (0x08000000–0x0800FFFF)");
        return [.. all.Select(id => (ushort)id)];
    }
}

/// <summary>
/// Surfaces of a building shell (full ids): GfxObj surface indices 0 = outside walls and gables (also portal
/// polygons and panes), 1 = roof, 2 = trim (the door/window reveals and thresholds).
/// </summary>
public sealed record ShellSurfaces(uint Wall, uint Roof, uint Trim)
{
    public const short WallIndex = 0;
    public const short RoofIndex = 1;
    public const short TrimIndex = 2;

    /// <summary>Placeholder ids 0x08000110–0x08000112.</summary>
    public static ShellSurfaces Default { get; } = new(0x08000110, 0x08000111, 0x08000112);

    internal List<uint> ToList() => [Wall, Roof, Trim];
}
