using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// A polygon of a cell soup in cell-local metres, wound counter-clockwise around its front normal (the retail plane
/// formula). Walls, floors and ceilings face into the cell. <paramref name="Surface"/> indexes the cell's surface list.
/// </summary>
public sealed record SoupPolygon(IReadOnlyList<Vector3> Vertices, short Surface = 0, int SidesType = 0);

/// <summary>
/// A portal of a cell soup: its polygon (a drawing polygon of the cell, any number of vertices) and where it leads.
/// </summary>
/// <param name="OtherCellPart">The neighbour's low 16 bits, or 0xFFFF (<see cref="CellDatIds.OutsideCell"/>) for an exit.</param>
/// <param name="OtherPortalId">The reciprocal portal's index in the neighbour (for an exit: its building portal, or 0xFFFF).</param>
/// <param name="Flags">Raw flags as the dat stores them (bit 0x1 exact match, bit 0x2 set = the client's portal_side false); unknown bits are kept.</param>
public sealed record SoupPortal(IReadOnlyList<Vector3> Vertices, ushort OtherCellPart, ushort OtherPortalId, PortalFlags Flags, short Surface = 0, int SidesType = 0)
{
    public bool ExitsToOutside => OtherCellPart == CellDatIds.OutsideCell;
}

/// <summary>
/// One interior cell described as a polygon soup: physics polygons (what collides), drawing polygons (what is drawn,
/// portals excluded), portals, and the cell's frame in its landblock. <see cref="CellSoupBuilder"/> turns it into a
/// CellStruct (vertices, polygons, all three BSPs) and an EnvCell.
/// </summary>
public sealed class CellSoup
{
    /// <summary>Full cell id 0xXXYYnnnn (nnnn ≥ 0x0100).</summary>
    public required uint CellId { get; init; }

    /// <summary>The cell's frame in its landblock (cell-local → landblock-local).</summary>
    public required Frame Position { get; init; }

    public IReadOnlyList<SoupPolygon> Physics { get; init; } = [];
    public IReadOnlyList<SoupPolygon> Drawing { get; init; } = [];
    public IReadOnlyList<SoupPortal> Portals { get; init; } = [];

    /// <summary>Surface ids (low 16 bits of 0x0800xxxx) the polygons' surface indices refer to.</summary>
    public IReadOnlyList<ushort> Surfaces { get; init; } = [];

    /// <summary>Low 16 bits of the Environment (0x0D00xxxx) that will hold the CellStruct.</summary>
    public ushort EnvironmentId { get; init; }

    /// <summary>The CellStruct's key in that Environment.</summary>
    public ushort CellStructure { get; init; }

    /// <summary>The stab list (low 16 bits, without the cell itself); a PVS solver can fill it later.</summary>
    public IReadOnlyList<ushort> StabList { get; init; } = [];

    public bool SeenOutside { get; init; }

    /// <summary>Static objects (model id and landblock-local frame).</summary>
    public IReadOnlyList<Stab> Statics { get; init; } = [];
}

/// <summary>What <see cref="CellSoupBuilder.Build"/> makes of a soup: the CellStruct (key = the soup's CellStructure) and the EnvCell.</summary>
public sealed record BuiltCell(CellStruct Structure, EnvCell Cell);

/// <summary>
/// Builds cells from polygon soups. Drawing polygons get ids 0…, the portal polygons follow them in portal order
/// (<c>PortalPolygonIds[i]</c> is portal i's polygon, as <c>EnvCell.Portals[i].PolygonId</c>); physics polygons are
/// numbered on their own and kept as given, including physics polygons lying on a portal (a window pane: seen
/// through, not walked through). Trees: the cell BSP is the chain of the hull's inward planes
/// (<see cref="CellBspBuilder"/>), the physics BSP comes from <see cref="PhysicsBspBuilder"/> and the drawing BSP,
/// with <c>PORT</c> nodes carrying each portal's index, from <see cref="DrawingBspBuilder"/>.
/// </summary>
public static class CellSoupBuilder
{
    /// <summary>Most a polygon's vertices may stray from its plane (metres) before the soup is rejected.</summary>
    public const float PlanarityTolerance = 2e-3f;

    /// <summary>Builds the CellStruct and EnvCell; throws <see cref="ArgumentException"/> naming the cell and polygon for bad input.</summary>
    public static BuiltCell Build(CellSoup soup, float uvMetresPerRepeat = 2f, PhysicsBspOptions? physicsOptions = null)
    {
        ArgumentNullException.ThrowIfNull(soup);
        string cell = $"cell 0x{soup.CellId:X8}";
        if (!CellDatIds.IsEnvCellId(soup.CellId)) throw new ArgumentException($"{cell}: not an EnvCell id (low 16 bits 0x0100–0xFFFD)");
        if (!IsFinite(soup.Position)) throw new ArgumentException($"{cell}: frame {soup.Position.Origin} {soup.Position.Orientation} is not finite, or its rotation has zero length");
        if (soup.Portals.Count > 255) throw new ArgumentException($"{cell}: {soup.Portals.Count} portals; an EnvCell holds at most 255");
        if (soup.Drawing.Count + soup.Portals.Count == 0) throw new ArgumentException($"{cell}: no drawing or portal polygons, so nothing bounds it");
        for (int i = 0; i < soup.Drawing.Count; i++) Check(soup.Drawing[i].Vertices, $"{cell}: drawing polygon {i}");
        for (int i = 0; i < soup.Physics.Count; i++) Check(soup.Physics[i].Vertices, $"{cell}: physics polygon {i}");
        for (int i = 0; i < soup.Portals.Count; i++)
        {
            var p = soup.Portals[i];
            Check(p.Vertices, $"{cell}: portal {i}");
            if (!p.ExitsToOutside && !CellDatIds.IsEnvCellId(p.OtherCellPart)) throw new ArgumentException($"{cell}: portal {i} leads to 0x{p.OtherCellPart:X4}, neither an EnvCell (0x0100–0xFFFD) nor the outside (0xFFFF)");
        }
        int surfaces = soup.Surfaces.Count;
        foreach (var (poly, what) in soup.Drawing.Select((p, i) => (p.Surface, $"drawing polygon {i}")).Concat(soup.Portals.Select((p, i) => (p.Surface, $"portal {i}"))).Concat(soup.Physics.Select((p, i) => (p.Surface, $"physics polygon {i}"))))
            if (poly < 0 || (surfaces > 0 && poly >= surfaces)) throw new ArgumentException($"{cell}: {what} uses surface {poly}, but the cell lists {surfaces}");

        var mesh = new Mesh();
        mesh.Drawing.AddRange(soup.Drawing.Select(p => new MeshPolygon([.. p.Vertices], p.Surface, p.SidesType)));
        mesh.Portals.AddRange(soup.Portals.Select(p => new MeshPolygon([.. p.Vertices], p.Surface, p.SidesType)));
        mesh.Physics.AddRange(soup.Physics.Select(p => new MeshPolygon([.. p.Vertices], p.Surface, p.SidesType)));
        var a = MeshAssembler.Assemble(mesh, uvMetresPerRepeat);
        var portals = a.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
        BspNode cellBsp;
        try
        {
            cellBsp = CellBspBuilder.Build(soup.Drawing.Select(p => p.Vertices).Concat(soup.Portals.Select(p => p.Vertices)));
        }
        catch (ArgumentException ex)
        {
            throw new ArgumentException($"{cell}: {ex.Message}", ex);
        }
        var structure = new CellStruct
        {
            Id = soup.CellStructure,
            Vertices = a.Vertices,
            Polygons = a.Drawing,
            PortalPolygonIds = [.. a.PortalIds],
            CellBsp = cellBsp,
            PhysicsPolygons = a.Physics,
            PhysicsBsp = PhysicsBspBuilder.Build(a.PhysicsBspInput, physicsOptions),
            DrawingBspFlag = 1,
            DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, portals),
        };
        var envCell = new EnvCell
        {
            Id = soup.CellId,
            Flags = soup.SeenOutside ? EnvCellFlags.SeenOutside : EnvCellFlags.None,
            Surfaces = [.. soup.Surfaces],
            EnvironmentId = soup.EnvironmentId,
            CellStructure = soup.CellStructure,
            Position = soup.Position with { Orientation = Quaternion.Normalize(soup.Position.Orientation) },
            Portals = [.. soup.Portals.Select((p, i) => new CellPortal { Flags = p.Flags, PolygonId = a.PortalIds[i], OtherCellId = p.OtherCellPart, OtherPortalId = p.OtherPortalId })],
            VisibleCells = [.. soup.StabList],
            StaticObjects = [.. soup.Statics],
            HasStaticObjs = soup.Statics.Count > 0,
        };
        return new BuiltCell(structure, envCell);
    }

    private static bool IsFinite(Frame f) =>
        float.IsFinite(f.Origin.X) && float.IsFinite(f.Origin.Y) && float.IsFinite(f.Origin.Z)
        && float.IsFinite(f.Orientation.X) && float.IsFinite(f.Orientation.Y) && float.IsFinite(f.Orientation.Z) && float.IsFinite(f.Orientation.W)
        && f.Orientation.LengthSquared() > 1e-6f;

    private static void Check(IReadOnlyList<Vector3> vertices, string what)
    {
        if (vertices.Count < 3) throw new ArgumentException($"{what} has {vertices.Count} vertices; a polygon needs at least 3");
        if (vertices.Count > 255) throw new ArgumentException($"{what} has {vertices.Count} vertices; the dat stores at most 255");
        foreach (var v in vertices)
            if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z)) throw new ArgumentException($"{what}: vertex {v} is not finite");
        var array = vertices.ToArray();
        var n = Vector3.Zero;
        for (int i = 1; i + 1 < array.Length; i++) n += Vector3.Cross(array[i] - array[0], array[i + 1] - array[0]);
        if (n.Length() < 1e-8f) throw new ArgumentException($"{what} has no area (its vertices are collinear or repeated)");
        var plane = Lintel.World.Plane.FromPolygon(array);
        foreach (var v in array)
            if (MathF.Abs(plane.Distance(v)) > PlanarityTolerance) throw new ArgumentException($"{what} is not flat: vertex {v} lies {plane.Distance(v):F4} m off its plane");
    }
}
