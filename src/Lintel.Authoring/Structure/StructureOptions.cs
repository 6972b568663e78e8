using System.Numerics;
using Lintel.Dat;

namespace Lintel.Authoring;

/// <summary>
/// Which way portal polygons are wound. <see cref="LikeWall"/> (the default): a portal is the hole of the wall it
/// is cut from and faces the same way, into its own cell (a shell's door faces outwards like the shell), so the
/// neighbour lies behind it and <c>PortalSide</c> is false. <see cref="TowardNeighbour"/>: portals face the
/// neighbour, so <c>PortalSide</c> is true. Either way <c>PortalSide</c> is derived from the geometry: it is true
/// exactly when the cell the portal leads to lies on the positive side of the portal polygon's plane.
/// </summary>
public enum PortalWinding
{
    LikeWall,
    TowardNeighbour,
}

/// <summary>Options for a <see cref="StructureBuilder"/>.</summary>
public sealed record StructureOptions
{
    /// <summary>Surfaces for rooms that do not name their own.</summary>
    public RoomSurfaces Surfaces { get; init; } = RoomSurfaces.Default;

    /// <summary>Texture repeat length: UV = cell-local position / this.</summary>
    public float UvMetresPerRepeat { get; init; } = 2f;

    public PortalWinding PortalWinding { get; init; } = PortalWinding.LikeWall;

    public PhysicsBspOptions PhysicsBsp { get; init; } = new();

    /// <summary>Portal-flow steps per cell before its stab list falls back to every reachable cell (still a superset).</summary>
    public int VisibilityBudget { get; init; } = 200_000;

    /// <summary>Portals a sight line may cross before the flow stops clipping and takes everything reachable beyond (a superset).</summary>
    public int VisibilityMaxDepth { get; init; } = 128;
}

/// <summary>
/// Makes a structure a building: a shell GfxObj around its above-ground rooms and a BuildInfo whose building
/// portals are the structure's exits. The shell's local frame is the structure frame (BuildInfo.Frame = the
/// placement), so put the structure origin inside the footprint: retail attaches a building to the land cell that
/// holds its frame origin.
/// </summary>
/// <param name="ShellId">GfxObj id (0x01……) of the shell.</param>
public sealed record BuildingOptions(uint ShellId)
{
    /// <summary>Structure-space z of the ground. Rooms entirely below it (cellars) are not wrapped by the shell.</summary>
    public float GroundZ { get; init; }

    /// <summary>Outside walls stand this far outside the rooms' walls; openings get reveals and a threshold across the gap. 0 = no gap.</summary>
    public float WallThickness { get; init; } = 0.3f;

    /// <summary>How far the outside walls reach below the ground (hides terrain seams).</summary>
    public float FoundationDepth { get; init; } = 0.5f;

    /// <summary>Height of the gable ridge above the eaves; 0 gives a flat roof.</summary>
    public float RoofRise { get; init; } = 1.5f;

    public ShellSurfaces Surfaces { get; init; } = ShellSurfaces.Default;

    /// <summary>The box the shell wraps (structure space); null = the bounding box of the rooms' parts above the ground.</summary>
    public Box3? ShellBox { get; init; }
}

/// <summary>Placement frames for structures.</summary>
public static class Placement
{
    /// <summary>A frame at a landblock-local origin, turned <paramref name="yawDegrees"/> counter-clockwise about +Z.</summary>
    public static Frame At(Vector3 origin, float yawDegrees = 0) =>
        new(origin, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, yawDegrees * MathF.PI / 180));

    internal static Vector3 LocalToGlobal(this Frame frame, Vector3 local) => frame.Origin + Vector3.Transform(local, frame.Orientation);
}
