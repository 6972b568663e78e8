using System.Numerics;
using Lintel.World.Bsp;

namespace Lintel.World.Cells;

/// <summary>
/// Retail <c>CEnvCell</c>: a building room, cellar or dungeon room. Its geometry (shared with every cell that
/// uses the same Environment and CellStruct) is in cell space; <see cref="ObjCell.Frame"/> places it in its
/// landblock — anywhere, not necessarily inside the landblock's 192 m square.
/// </summary>
public sealed class EnvCell : ObjCell
{
    public EnvCell(CellId id, AFrame frame, IReadOnlyList<CellId> stabList, bool seenOutside, CellStructure structure,
        IReadOnlyList<EnvCellPortal> portals, IReadOnlyList<StaticObject> statics, IReadOnlyList<uint> surfaceIds, uint environmentId,
        IReadOnlyList<StaticPart>? staticParts = null, IReadOnlyList<StaticShape>? staticShapes = null)
        : base(id, frame, stabList, seenOutside)
    {
        Structure = structure;
        PortalArray = AsArray(portals);
        Statics = statics;
        // Arrays whatever the caller passed (see AsArray): the sweep reads these on every sub-step.
        StaticPartArray = AsArray(staticParts);
        StaticShapeArray = AsArray(staticShapes);
        SurfaceIds = surfaceIds;
        EnvironmentId = environmentId;
    }

    public CellStructure Structure { get; }

    /// <summary>Retail <c>CCellPortal</c>s: interior neighbours and exits to the outside.</summary>
    public IReadOnlyList<EnvCellPortal> Portals => PortalArray;

    /// <summary><see cref="Portals"/> as its array, for the sweep.</summary>
    internal readonly EnvCellPortal[] PortalArray;

    public IReadOnlyList<StaticObject> Statics { get; }

    /// <summary>The parts of <see cref="Statics"/> that collide: one per GfxObj with a physics BSP.</summary>
    public IReadOnlyList<StaticPart> StaticParts => StaticPartArray;

    /// <summary><see cref="StaticParts"/> as its array, for the sweep.</summary>
    internal StaticPart[] StaticPartArray { get; private set; }

    /// <summary>
    /// The collision shapes of <see cref="Statics"/> whose Setup has no part with a physics BSP (their CylSpheres,
    /// else their Spheres), framed in the cell's landblock.
    /// </summary>
    public IReadOnlyList<StaticShape> StaticShapes => StaticShapeArray;

    /// <summary><see cref="StaticShapes"/> as its array, for the sweep.</summary>
    internal StaticShape[] StaticShapeArray { get; private set; }

    /// <summary>
    /// The loader's last word on the cell's colliders, before its landblock is published: its own statics and those of
    /// the cells that see it reaching in, known only once every EnvCell of the landblock is built.
    /// </summary>
    internal void SetStaticColliders(IReadOnlyList<StaticPart> parts, IReadOnlyList<StaticShape> shapes)
    {
        StaticPartArray = AsArray(parts);
        StaticShapeArray = AsArray(shapes);
    }

    /// <summary>Full Surface ids (0x08……) that the CellStruct's polygon surface indices refer to.</summary>
    public IReadOnlyList<uint> SurfaceIds { get; }

    /// <summary>Full Environment id (0x0D……).</summary>
    public uint EnvironmentId { get; }

    /// <summary>"EnvCell 0xA9B40100 (environment 0x0D000001, 3 portals, 1 to the outside, seen outside)": ids in hex.</summary>
    public override string ToString()
    {
        int exits = 0;
        for (int i = 0; i < Portals.Count; i++)
            if (Portals[i].ExitsToOutside) exits++;
        return $"EnvCell {Id} (environment 0x{EnvironmentId:X8}, {Portals.Count} portal{(Portals.Count == 1 ? "" : "s")}"
            + (exits > 0 ? $", {exits} to the outside" : "") + (SeenOutside ? ", seen outside" : "") + ")";
    }

    /// <summary>True when some portal opens to the outside.</summary>
    public bool HasExitPortal
    {
        get
        {
            for (int i = 0; i < Portals.Count; i++)
                if (Portals[i].ExitsToOutside) return true;
            return false;
        }
    }

    private EnvCell?[]? _portalCells;

    /// <summary>
    /// Retail <c>CCellPortal::other_cell_ptr</c>: the neighbour through portal <paramref name="portal"/>, as its
    /// landblock resolved it when it was built; null for an exit, for a neighbour that landblock lacks or could not
    /// build (ask the <see cref="CellGraph"/>, which says why), and for a cell no landblock holds. Saves the sweep a
    /// lookup per portal.
    /// </summary>
    public EnvCell? PortalCell(int portal) => _portalCells is { } cells && (uint)portal < (uint)cells.Length ? cells[portal] : null;

    /// <summary>Resolves every portal's neighbour among the landblock's own EnvCells (called once, as the landblock is built).</summary>
    internal void LinkPortals(ushort landblock, IReadOnlyDictionary<CellId, EnvCell> cells)
    {
        var links = new EnvCell?[Portals.Count];
        for (int i = 0; i < links.Length; i++)
        {
            var other = Portals[i].OtherCell;
            if (other != CellId.None && other.Landblock == landblock && cells.TryGetValue(other, out var cell)) links[i] = cell;
        }
        _portalCells = links;
    }

    public override bool PointInCell(Vector3 landblockPoint) => Structure.CellBsp.PointInCell(Frame.GlobalToLocal(landblockPoint));

    public override BoundingType SphereIntersectsCell(Sphere landblockSphere) =>
        Structure.CellBsp.SphereIntersectsCell(Frame.GlobalToLocal(landblockSphere.Center), landblockSphere.Radius);
}

/// <summary>
/// Retail <c>CCellPortal</c>: a portal polygon of the cell's structure leading to another EnvCell of the same
/// landblock, or to the outside (<see cref="ExitsToOutside"/>).
/// </summary>
/// <param name="OtherCell">The neighbour, or <see cref="CellId.None"/> for an exit.</param>
/// <param name="OtherPortalIndex">Index of the reciprocal portal in the neighbour's list.</param>
/// <param name="PolygonIndex">Index into <see cref="CellStructure.PortalPolygons"/>.</param>
/// <param name="PortalSide">The client's <c>portal_side</c> (raw flag bit 0x2 clear).</param>
public sealed record EnvCellPortal(CellId OtherCell, ushort OtherPortalIndex, int PolygonIndex, bool ExactMatch, bool PortalSide, ushort RawFlags)
{
    public bool ExitsToOutside => OtherCell == CellId.None;
}

/// <summary>
/// A static object placed in a cell or landblock: a GfxObj (0x01……) or Setup (0x02……), its frame and its uniform
/// scale (1 for the dats' own static objects; generated scenery draws one).
/// </summary>
/// <param name="IsScenery">Generated landscape scenery (retail <c>get_land_scenes</c>), not a dat-placed object.</param>
public readonly record struct StaticObject(uint ModelId, AFrame Frame, float Scale = 1, bool IsScenery = false);

/// <summary>
/// A colliding part of a static object (retail <c>CPhysicsPart</c> of a static <c>CPhysicsObj</c>): a GfxObj's
/// physics BSP, the part's frame in its cell's landblock (the object's frame combined with the part's resting
/// placement) and its scale (the part's default scale times the object's).
/// </summary>
/// <param name="IsScenery">The part belongs to generated landscape scenery.</param>
public sealed record StaticPart(uint GfxObjId, PhysicsBsp Bsp, AFrame Frame, float Scale, bool IsScenery = false)
{
    /// <summary>A sphere holding the placed part (its tree's bounding sphere, scaled and carried by the frame).</summary>
    public Sphere BoundingSphere => new(Frame.LocalToGlobal(Bsp.BoundingSphere.Center * Scale), Bsp.BoundingSphere.Radius * Scale);
}
