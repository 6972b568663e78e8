using Lintel.World.Bsp;

namespace Lintel.World.Cells;

/// <summary>
/// Retail <c>CBuildingObj</c>: a building shell (a GfxObj with physics and drawing BSPs) placed in a landblock,
/// and its <c>CBldPortal</c>s leading from the street into its interior EnvCells.
/// </summary>
public sealed class Building
{
    public Building(int index, uint modelId, AFrame frame, BuildingModel model, IReadOnlyList<BuildingPortal> portals, CellId landCell, uint numLeaves)
    {
        Index = index;
        ModelId = modelId;
        Frame = frame;
        Model = model;
        Portals = portals;
        LandCell = landCell;
        NumLeaves = numLeaves;
    }

    /// <summary>Position in the LandBlockInfo's building list.</summary>
    public int Index { get; }

    public uint ModelId { get; }

    /// <summary>The building's frame in its landblock (the BuildInfo's).</summary>
    public AFrame Frame { get; }

    /// <summary>Where the shell GfxObj stands: <see cref="Frame"/> combined with the model's part placement.</summary>
    public AFrame ShellFrame => Frame.Combine(Model.PartFrame);

    public BuildingModel Model { get; }

    public IReadOnlyList<BuildingPortal> Portals { get; }

    /// <summary>The land cell that carries the building (the one containing its origin).</summary>
    public CellId LandCell { get; }

    /// <summary>Kept from the dat; its meaning is unknown.</summary>
    public uint NumLeaves { get; }
}

/// <summary>Retail <c>CBldPortal</c>: a door of a building into one of its interior cells.</summary>
/// <param name="OtherCell">The interior EnvCell behind the door.</param>
/// <param name="OtherPortalIndex">That cell's exit portal, or 0xFFFF.</param>
/// <param name="StabList">The building cells visible through this door, widened to full ids.</param>
/// <param name="PortalSide">The client's <c>portal_side</c> (raw flag bit 0x2 clear).</param>
public sealed record BuildingPortal(CellId OtherCell, ushort OtherPortalIndex, IReadOnlyList<CellId> StabList, bool ExactMatch, bool PortalSide, ushort RawFlags);

/// <summary>The runtime model of a building shell, shared by every building using the same GfxObj.</summary>
public sealed class BuildingModel
{
    public BuildingModel(uint gfxObjId, PhysicsBsp? physicsBsp, Lintel.Dat.Records.GfxObj source, AFrame? partFrame = null, float scale = 1)
    {
        GfxObjId = gfxObjId;
        PhysicsBsp = physicsBsp;
        Source = source;
        PartFrame = partFrame ?? AFrame.Identity;
        Scale = scale;
        EstimatedBytes = 80; // the physics tree is shared with static parts and counted there, the GfxObj in the source's PortalRecords
    }

    /// <summary>Estimated managed bytes of the model and its dat record, without the shared physics tree.</summary>
    internal long EstimatedBytes { get; }

    /// <summary>The shell part's placement within the model: identity for a GfxObj, part 0's resting frame for a Setup.</summary>
    public AFrame PartFrame { get; }

    /// <summary>The shell part's scale (a Setup's default scale of part 0; else 1).</summary>
    public float Scale { get; }

    public uint GfxObjId { get; }

    /// <summary>The shell's collision tree (null if the GfxObj has none).</summary>
    public PhysicsBsp? PhysicsBsp { get; }

    /// <summary>The dat record (drawing polygons and BSP with PORT nodes) for renderers.</summary>
    public Lintel.Dat.Records.GfxObj Source { get; }
}
