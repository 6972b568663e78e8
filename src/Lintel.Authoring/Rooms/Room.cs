using System.Numerics;

namespace Lintel.Authoring;

/// <summary>A handle to a room added to a <see cref="StructureBuilder"/>.</summary>
public readonly record struct RoomRef(int Index, string Name);

internal enum RoomKind
{
    Box,

    /// <summary>Drawn as steps, collided as one ramp.</summary>
    Stairs,

    /// <summary>Drawn and collided as one ramp.</summary>
    Ramp,
}

/// <summary>One room of a structure (one EnvCell): an axis-aligned box in structure space and its portals.</summary>
internal sealed class Room
{
    public required string Name { get; init; }
    public required int Index { get; init; }
    public required Box3 Box { get; init; }
    public required RoomSurfaces Surfaces { get; init; }
    public RoomKind Kind { get; init; }

    /// <summary>Stairs and ramps: the face at the top of the slope (the bottom is the opposite face).</summary>
    public Face HighEnd { get; init; }

    /// <summary>Stairs and ramps: height climbed from the low end to the high end.</summary>
    public float Rise { get; init; }

    /// <summary>Stairs: number of risers.</summary>
    public int Steps { get; init; }

    public List<RoomPortal> Portals { get; } = [];

    /// <summary>Static objects standing in the room: model id and structure-space frame.</summary>
    public List<(uint ModelId, Vector3 Position, Quaternion Orientation)> Statics { get; } = [];

    public bool IsSloped => Kind != RoomKind.Box;

    /// <summary>The cell frame's origin in structure space: the middle of the floor's bounding rectangle.</summary>
    public Vector3 LocalOrigin => new(Box.Center.X, Box.Center.Y, Box.Min.Z);

    /// <summary>Height of the walkable floor where it meets a wall (stairs: the ramp's height at that end).</summary>
    public float FloorAt(Face face) => IsSloped && face == HighEnd ? Box.Min.Z + Rise : Box.Min.Z;

    /// <summary>The plane coordinate of one of the room's faces.</summary>
    public float PlaneOf(Face face) => Box.Side(face.Axis(), face.IsMax());

    /// <summary>Faces an opening may be cut into: any for a box; the two ends and the ceiling for a slope.</summary>
    public bool AllowsOpening(Face face) => !IsSloped || face == HighEnd || face == HighEnd.Opposite() || face == Face.Up;
}

/// <summary>
/// A portal of a room: the opening's rectangle on one of its faces (in that face's (u, v), structure space),
/// the room on the other side (−1 = the outside) and the index of the reciprocal portal there.
/// </summary>
internal sealed class RoomPortal
{
    public required Face Face { get; init; }
    public required Rect2 Rect { get; init; }
    public required int OtherRoom { get; init; }
    public int OtherPortal { get; set; }
    public required bool Passable { get; init; }

    public bool IsExit => OtherRoom < 0;
}
