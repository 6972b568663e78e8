namespace Lintel.Authoring;

/// <summary>What an opening is; decides its defaults and where it may go.</summary>
public enum OpeningKind
{
    /// <summary>A doorway in a wall, from the floor up; passable.</summary>
    Door,

    /// <summary>A window in a wall, above a sill; by default blocked for physics (an invisible pane), open to sight.</summary>
    Window,

    /// <summary>A hole in a floor/ceiling between stacked rooms (or in a roof-less ceiling to the outside).</summary>
    Hatch,

    /// <summary>The whole shared face (e.g. between corridor segments).</summary>
    Full,
}

/// <summary>
/// A rectangular opening in the face two rooms share (or in a room's face to the outside). Walls: <see cref="Width"/>
/// along the wall, <see cref="Height"/> up, its bottom <see cref="Sill"/> above the floor at that face (the higher
/// of the two rooms' floors there; for stairs, the ramp's height at that end), centred on the shared part of the
/// face plus <see cref="Offset"/> along it. Hatches: <see cref="Width"/> along x, <see cref="Height"/> along y,
/// centred plus (<see cref="Offset"/>, <see cref="OffsetV"/>). Every opening becomes a portal polygon in both cells.
/// </summary>
public sealed record Opening
{
    public OpeningKind Kind { get; init; }
    public float Width { get; init; }
    public float Height { get; init; }
    public float Sill { get; init; }
    public float Offset { get; init; }
    public float OffsetV { get; init; }

    /// <summary>Whether a body can pass: false adds an invisible physics polygon across the hole (windows).</summary>
    public bool Passable { get; init; } = true;

    public static Opening Door(float width = 1.2f, float height = 2.2f, float offset = 0) =>
        new() { Kind = OpeningKind.Door, Width = width, Height = height, Offset = offset };

    public static Opening Window(float width = 1.0f, float height = 1.0f, float sill = 1.0f, float offset = 0, bool passable = false) =>
        new() { Kind = OpeningKind.Window, Width = width, Height = height, Sill = sill, Offset = offset, Passable = passable };

    public static Opening Hatch(float width = 1.2f, float depth = 1.2f, float offsetX = 0, float offsetY = 0) =>
        new() { Kind = OpeningKind.Hatch, Width = width, Height = depth, Offset = offsetX, OffsetV = offsetY };

    public static Opening Full() => new() { Kind = OpeningKind.Full };
}
