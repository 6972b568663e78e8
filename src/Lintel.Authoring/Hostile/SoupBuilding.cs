using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using static Lintel.Authoring.Hostile.FaceGeometry;

namespace Lintel.Authoring.Hostile;

/// <summary>One face of a <see cref="SoupCell"/>: its outline (building space, counter-clockwise around the inward normal) and the openings cut into it.</summary>
internal sealed class SoupFace
{
    public required Vector3[] Outline { get; init; }
    public required short Surface { get; init; }
    public List<SoupOpening> Openings { get; } = [];
    public Plane3 Plane => Plane3.Through(Centroid(Outline), Winding(Outline));
}

/// <summary>An opening cut into faces: a portal polygon (building space) between two cells, or from one cell to the outside.</summary>
internal sealed class SoupOpening
{
    public required string Name { get; init; }
    public required Vector3[] Polygon { get; init; }
    public required SoupCell A { get; init; }
    public SoupCell? B { get; init; }

    /// <summary>False: a window pane, a physics polygon across the hole on every side (seen through, not walked through).</summary>
    public required bool Passable { get; init; }

    public bool IsExit => B == null;
}

/// <summary>A cell described by its faces, plus polygons standing inside it (a ramp and its sides), drawn and collided.</summary>
internal sealed class SoupCell
{
    public required string Name { get; init; }
    public required int Index { get; init; }
    public required RoomSurfaces Surfaces { get; init; }
    public List<SoupFace> Faces { get; } = [];

    /// <summary>Polygons inside the cell (building space, facing where they are seen and collided from).</summary>
    public List<(Vector3[] Polygon, short Surface)> Inside { get; } = [];

    /// <summary>The portals in portal-index order (a face's openings in the order they were cut).</summary>
    public List<SoupOpening> Portals { get; } = [];
}

/// <summary>
/// A building (or dungeon) made of cells given face by face, in its own space: faces are cut around their openings into
/// convex pieces, each cell becomes a <see cref="CellSoup"/> (all three trees from <see cref="CellSoupBuilder"/>), stab
/// lists and seen_outside come from <see cref="PvsSolver"/> over the portal polygons as the landblock will hold them
/// (each cell's float vertices through its float frame), and a shell GfxObj of the given outside planes stands
/// <see cref="WallThickness"/> outside them, with reveals lining each exit. Every cell's frame is the building's, as
/// retail's buildings' cells are.
/// </summary>
internal sealed class SoupBuilding
{
    private readonly List<SoupCell> _cells = [];
    private readonly List<SoupOpening> _openings = [];
    private readonly List<Plane3> _outside = [];

    public SoupBuilding(string name, ushort landblock, ushort firstCellPart, uint environmentId, Frame frame)
    {
        Name = name;
        Landblock = landblock;
        FirstCellPart = firstCellPart;
        EnvironmentId = environmentId;
        Frame = frame;
    }

    public string Name { get; }
    public ushort Landblock { get; }
    public ushort FirstCellPart { get; }
    public uint EnvironmentId { get; }
    public Frame Frame { get; }
    public float WallThickness { get; init; } = 0.3f;

    /// <summary>Building-space z the shell's walls reach down to (below the ground, hiding its seam).</summary>
    public float FoundationZ { get; init; } = -0.5f;

    public uint? ShellId { get; init; }
    public ShellSurfaces ShellSurfaces { get; init; } = ShellSurfaces.Default;

    public IReadOnlyList<SoupCell> Cells => _cells;
    public IReadOnlyList<SoupOpening> Openings => _openings;

    public uint CellId(SoupCell cell) => CellDatIds.CellId((uint)Landblock << 16, (ushort)(FirstCellPart + cell.Index));

    public SoupCell Cell(string name) => _cells.Single(c => c.Name == name);

    /// <summary>
    /// A cell bounded by walls (inward planes, in order around it), a floor and a ceiling: its corners are where
    /// neighbouring walls meet the floor and the ceiling, so walls may lean and floors slope, and the footprint may be
    /// concave (its floor and ceiling are cut into convex pieces). Faces: 0 floor, 1 ceiling, 2 + i wall i.
    /// </summary>
    public SoupCell AddPrism(string name, IReadOnlyList<Plane3> walls, Plane3 floor, Plane3 ceiling, RoomSurfaces surfaces, short floorSurface = RoomSurfaces.FloorIndex)
    {
        var cell = NewCell(name, surfaces);
        int n = walls.Count;
        var bottom = new Vector3[n];
        var top = new Vector3[n];
        for (int i = 0; i < n; i++)
        {
            bottom[i] = Meet(walls[(i + n - 1) % n], walls[i], floor);
            top[i] = Meet(walls[(i + n - 1) % n], walls[i], ceiling);
        }
        cell.Faces.Add(new SoupFace { Outline = Facing(bottom, floor.Normal), Surface = floorSurface });
        cell.Faces.Add(new SoupFace { Outline = Facing(top, ceiling.Normal), Surface = RoomSurfaces.CeilingIndex });
        for (int i = 0; i < n; i++)
        {
            // Wall i runs from corner i to corner i + 1.
            int j = (i + 1) % n;
            cell.Faces.Add(new SoupFace { Outline = Facing([bottom[i], bottom[j], top[j], top[i]], walls[i].Normal), Surface = RoomSurfaces.WallIndex });
        }
        return cell;
    }

    /// <summary>
    /// A doorway cell: a convex outline extruded along <paramref name="through"/> (not necessarily square to it, for a
    /// doorway cut at an angle). Faces: 0 the outline (facing along <paramref name="through"/>), 1 the far end, 2 + i
    /// the side under edge i.
    /// </summary>
    public SoupCell AddExtrusion(string name, IReadOnlyList<Vector3> outline, Vector3 through, RoomSurfaces surfaces)
    {
        var cell = NewCell(name, surfaces);
        var near = Facing(outline, through);
        var far = near.Select(v => v + through).ToArray();
        var centre = Centroid(near) + through / 2;
        cell.Faces.Add(new SoupFace { Outline = near, Surface = RoomSurfaces.WallIndex });
        cell.Faces.Add(new SoupFace { Outline = Facing(far, -through), Surface = RoomSurfaces.WallIndex });
        for (int i = 0; i < near.Length; i++)
        {
            int j = (i + 1) % near.Length;
            var quad = new[] { near[i], near[j], far[j], far[i] };
            quad = Facing(quad, centre - Centroid(quad));
            // The side a body stands on is a floor; the others are walls facing into the doorway.
            short surface = Vector3.Normalize(Winding(quad)).Z > 0.7f ? RoomSurfaces.FloorIndex : RoomSurfaces.WallIndex;
            cell.Faces.Add(new SoupFace { Outline = quad, Surface = surface });
        }
        return cell;
    }

    /// <summary>An opening between face <paramref name="faceA"/> of <paramref name="a"/> and face <paramref name="faceB"/> of <paramref name="b"/>.</summary>
    public SoupOpening Connect(string name, SoupCell a, int faceA, SoupCell b, int faceB, IReadOnlyList<Vector3> polygon, bool passable = true)
    {
        var o = new SoupOpening { Name = name, Polygon = [.. polygon], A = a, B = b, Passable = passable };
        Cut(a, faceA, o);
        Cut(b, faceB, o);
        _openings.Add(o);
        return o;
    }

    /// <summary>An opening from face <paramref name="face"/> of <paramref name="cell"/> to the outside: a building portal.</summary>
    public SoupOpening Exit(string name, SoupCell cell, int face, IReadOnlyList<Vector3> polygon, bool passable = true)
    {
        var o = new SoupOpening { Name = name, Polygon = [.. polygon], A = cell, B = null, Passable = passable };
        Cut(cell, face, o);
        _openings.Add(o);
        return o;
    }

    /// <summary>The building's outside: inward planes of the cells' outside faces; the shell stands <see cref="WallThickness"/> outside them.</summary>
    public void Outside(params Plane3[] planes) => _outside.AddRange(planes);

    private SoupCell NewCell(string name, RoomSurfaces surfaces)
    {
        if (_cells.Any(c => c.Name == name)) throw new ArgumentException($"{Name}: a cell named '{name}' already exists");
        var cell = new SoupCell { Name = name, Index = _cells.Count, Surfaces = surfaces };
        _cells.Add(cell);
        return cell;
    }

    private void Cut(SoupCell cell, int face, SoupOpening o)
    {
        var f = cell.Faces[face];
        var plane = f.Plane;
        foreach (var v in o.Polygon)
            if (MathF.Abs(plane.Distance(v)) > 2e-3f) throw new ArgumentException($"{Name}: opening '{o.Name}' vertex {v} is {plane.Distance(v):F4} m off face {face} of '{cell.Name}'");
        f.Openings.Add(o);
        cell.Portals.Add(o);
    }

    /// <summary>The records: EnvCells (stab lists solved), their Environment, and for a building the shell and its BuildInfo.</summary>
    public BuiltSoupBuilding Build()
    {
        var environment = new EnvironmentRecord { Id = EnvironmentId };
        var exits = _cells.SelectMany(c => c.Portals.Where(p => p.IsExit).Select(p => (Cell: c, Portal: p))).ToList();
        var built = new List<BuiltCell>();
        var weld = new VertexWeld(WeldSharedVertices ? WeldTolerance : 0);
        foreach (var cell in _cells)
        {
            var soup = Soup(cell, exits, weld);
            BuiltCell b;
            try
            {
                b = CellSoupBuilder.Build(soup);
            }
            catch (ArgumentException e)
            {
                throw new ArgumentException($"{Name}: cell '{cell.Name}': {e.Message}", e);
            }
            CheckPortalsBound(cell, soup);
            environment.CellStructs.Add(b.Structure);
            built.Add(b);
        }

        // The stab lists, from the portal polygons as a loaded landblock holds them.
        var frame = AFrame.FromDat(Frame);
        var pvs = new List<PvsCell>();
        for (int c = 0; c < _cells.Count; c++)
        {
            var cs = built[c].Structure;
            var portals = new List<PvsPortal>();
            for (int i = 0; i < _cells[c].Portals.Count; i++)
            {
                var poly = cs.FindPolygon(built[c].Cell.Portals[i].PolygonId)!.Value;
                var global = poly.VertexIds.Select(id => frame.LocalToGlobal(cs.Vertices.Find(id)!.Value.Position)).Reverse().ToArray(); // towards the neighbour
                var o = _cells[c].Portals[i];
                var other = o.A == _cells[c] ? o.B : o.A;
                portals.Add(other == null ? new PvsPortal(global, -1) : new PvsPortal(global, other.Index, other.Portals.IndexOf(o)));
            }
            pvs.Add(new PvsCell(portals));
        }
        var solver = new PvsSolver(pvs);
        var seen = solver.FromEveryCell();
        for (int c = 0; c < _cells.Count; c++)
        {
            var env = built[c].Cell;
            env.VisibleCells = [.. seen[c].Visible.Select(k => (ushort)(FirstCellPart + k))];
            env.Flags = seen[c].SeesOutside ? env.Flags | EnvCellFlags.SeenOutside : env.Flags & ~EnvCellFlags.SeenOutside;
        }

        GfxObj? shell = null;
        BuildInfo? info = null;
        if (ShellId is uint shellId)
        {
            shell = SoupShell.Build(shellId, _outside, exits.Select(e => e.Portal).ToList(), WallThickness, FoundationZ, ShellSurfaces);
            info = new BuildInfo
            {
                ModelId = shell.Id,
                Frame = Frame,
                NumLeaves = (uint)DrawingBspBuilder.CountLeaves(shell.DrawingBsp!),
                Portals = [.. exits.Select(e => new BuildingPortal
                {
                    Flags = Flags,
                    OtherCellId = (ushort)(FirstCellPart + e.Cell.Index),
                    OtherPortalId = (ushort)e.Cell.Portals.IndexOf(e.Portal),
                    StabList = [.. solver.ThroughExit(e.Cell.Index, e.Cell.Portals.IndexOf(e.Portal)).Visible.Select(k => (ushort)(FirstCellPart + k))],
                })],
            };
        }
        return new BuiltSoupBuilding(this, [.. built.Select(b => b.Cell)], environment, shell, info);
    }

    // Portals face their own cell, as the wall they are cut from (the neighbour lies behind: portal_side false).
    private static PortalFlags Flags => PortalFlags.ExactMatch | PortalFlags.PortalSideBit;

    /// <summary>How close two cells' vertices must be to be one point (far below any real gap; far above float rounding).</summary>
    private const float WeldTolerance = 1e-4f;

    /// <summary>Whether the cells' shared corners are made one point (<see cref="VertexWeld"/>); off only for the renderer's seam tests.</summary>
    internal bool WeldSharedVertices { get; set; } = true;

    private CellSoup Soup(SoupCell cell, List<(SoupCell Cell, SoupOpening Portal)> exits, VertexWeld weld)
    {
        var drawing = new List<SoupPolygon>();
        var physics = new List<SoupPolygon>();
        foreach (var face in cell.Faces)
        {
            var f2 = new Frame2(face.Outline[0], Winding(face.Outline), face.Outline[1] - face.Outline[0]);
            var outline = face.Outline.Select(f2.To2).ToList();
            List<Vector2[]> pieces;
            if (face.Openings.Count == 0) pieces = ConvexPieces(outline);
            else
            {
                if (!IsConvex(outline)) throw new ArgumentException($"{Name}: '{cell.Name}' has openings in a face that is not convex");
                var holes = face.Openings.Select(o => (IReadOnlyList<Vector2>)Facing(o.Polygon, f2.Normal).Select(f2.To2).ToList()).ToList();
                pieces = CutHoles(outline, holes);
            }
            foreach (var p in pieces)
            {
                var v = weld.All(p.Select(f2.To3));
                drawing.Add(new SoupPolygon(v, face.Surface));
                physics.Add(new SoupPolygon(v, face.Surface));
            }
        }
        foreach (var (inside, surface) in cell.Inside)
        {
            var poly = weld.All(inside);
            drawing.Add(new SoupPolygon(poly, surface));
            physics.Add(new SoupPolygon(poly, surface));
        }
        var portals = new List<SoupPortal>();
        foreach (var o in cell.Portals)
        {
            var face = cell.Faces.First(f => f.Openings.Contains(o));
            var v = weld.All(Facing(o.Polygon, face.Plane.Normal));
            if (!o.Passable) physics.Add(new SoupPolygon(v, RoomSurfaces.WallIndex));
            var other = o.A == cell ? o.B : o.A;
            portals.Add(other == null
                ? new SoupPortal(v, CellDatIds.OutsideCell, ShellId == null ? ushort.MaxValue : (ushort)exits.FindIndex(e => e.Portal == o), Flags)
                : new SoupPortal(v, (ushort)(FirstCellPart + other.Index), (ushort)other.Portals.IndexOf(o), Flags));
        }
        // Every drawn polygon gets the corners of its neighbours that meet its edges (walls round a door, the floor under it).
        var corners = drawing.SelectMany(d => d.Vertices).Concat(portals.SelectMany(p => p.Vertices)).ToList();
        drawing = [.. drawing.Select(d => d with { Vertices = WithPointsOnEdges(d.Vertices, corners) })];
        var s = cell.Surfaces;
        return new CellSoup
        {
            CellId = CellId(cell),
            Position = Frame,
            Drawing = drawing,
            Physics = physics,
            Portals = portals,
            Surfaces = [(ushort)s.Wall, (ushort)s.Floor, (ushort)s.Ceiling, (ushort)s.Stairs],
            EnvironmentId = (ushort)EnvironmentId,
            CellStructure = (ushort)cell.Index,
        };
    }

    /// <summary>
    /// Each portal must lie in a bounding plane of its cell's tree (the hull of its polygons): that is where a body's
    /// centre leaves the cell, so only then does the cell change exactly where the portal is crossed.
    /// </summary>
    private void CheckPortalsBound(SoupCell cell, CellSoup soup)
    {
        var hull = CellBspBuilder.HullPlanes(soup.Drawing.Select(d => d.Vertices).Concat(soup.Portals.Select(p => p.Vertices)));
        for (int i = 0; i < soup.Portals.Count; i++)
        {
            var v = soup.Portals[i].Vertices;
            if (!hull.Any(h => v.All(p => MathF.Abs(Vector3.Dot(h.Normal, p) + h.D) < 2e-3f)))
                throw new ArgumentException($"{Name}: portal '{cell.Portals[i].Name}' of '{cell.Name}' is not on the cell's hull: the cell would claim space beyond it");
        }
    }
}

/// <summary>What <see cref="SoupBuilding.Build"/> makes.</summary>
internal sealed record BuiltSoupBuilding(SoupBuilding Design, IReadOnlyList<EnvCell> Cells, EnvironmentRecord Environment, GfxObj? Shell, BuildInfo? Building)
{
    public IEnumerable<IDatRecord> PortalRecords => Shell is null ? [Environment] : [Environment, Shell];
}
