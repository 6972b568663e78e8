using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using DatLandDefs = Lintel.World.LandDefs;

namespace Lintel.Authoring.Import;

/// <summary>A world made from dumps: the records of both dats, its manifest, and what the import had to decide.</summary>
public sealed class ImportedWorld
{
    internal ImportedWorld(List<IDatRecord> cellRecords, List<IDatRecord> portalRecords, WorldManifest manifest, List<string> notes)
    {
        CellRecords = cellRecords;
        PortalRecords = portalRecords;
        Manifest = manifest;
        Notes = notes;
    }

    public IReadOnlyList<IDatRecord> CellRecords { get; }
    public IReadOnlyList<IDatRecord> PortalRecords { get; }
    public WorldManifest Manifest { get; }

    /// <summary>One line per decision: sealed portals, stab-list ids outside the landblock, cells without a standing place.</summary>
    public IReadOnlyList<string> Notes { get; }

    /// <summary>Writes client_cell_1.dat, client_portal.dat and (last) manifest.json into <paramref name="directory"/>, each beside its old copy and renamed into place.</summary>
    public void Write(string directory, TimeSpan? lockWait = null) => WorldFolder.Write(directory, CellRecords, PortalRecords, Manifest, lockWait);
}

/// <summary>
/// Turns OpenAC cell dumps into a world every Lintel command runs on (<c>lintel import openac</c>):
/// <list type="bullet">
/// <item>each dumped cell becomes an EnvCell of its landblock with its retail id, built by <see cref="CellSoupBuilder"/>
/// (all three trees) and keeping retail's stab list; seen_outside is computed (the dumps do not carry it);</item>
/// <item>a portal naming a cell that is not in the dumps is sealed: its polygon becomes a wall, drawn and collided;</item>
/// <item>the cells with exits form one building per landblock, at their frame, whose portals are the exit portals (stab
/// lists from <see cref="PvsSolver.ThroughExit"/>), with the dumped shell GfxObj (its polygons drawn and collided, the
/// exits' polygons added as its portal polygons), or a shell of just those portal polygons when none was dumped;</item>
/// <item>terrain: the landblocks with cells and their eight neighbours are flat at the lowest exit's floor (the street
/// door); a region height table with that height as entry 128; no exits: a dungeon, heights 0;</item>
/// <item>the manifest names <c>cell.NNNN</c> (low 16 bits in hex) on the floor of each cell a body fits in, and
/// <c>street.door</c> on the ground 2.5 m outside the street door, with a view from there and one from 2.5 m inside.</item>
/// </list>
/// </summary>
public static class OpenAcImport
{
    /// <summary>How far outside the street door the <c>street.door</c> place stands (m).</summary>
    public const float StreetDistance = 2.5f;

    private const int DoorTableIndex = 128;
    private const float TableStep = 0.25f;
    private static readonly RoomSurfaces Surfaces = RoomSurfaces.Default;
    private static readonly ShellSurfaces ShellSurface = ShellSurfaces.Default;

    public static ImportedWorld FromFolder(string directory)
    {
        var (cells, models) = OpenAcDumps.ReadFolder(directory);
        if (cells.Count == 0) throw new WorldDataException($"{directory}: no cell dumps (*.json with a CellId) found");
        return Build(cells, models, Path.GetFileName(Path.TrimEndingDirectorySeparator(Path.GetFullPath(directory))));
    }

    public static ImportedWorld Build(IReadOnlyList<CellDump> dumps, IReadOnlyList<GfxObjDump> models, string name = "import")
    {
        var notes = new List<string>();
        var cells = Distinct(dumps, notes);
        var landblocks = cells.GroupBy(c => (ushort)(c.CellId >> 16)).OrderBy(g => g.Key).ToList();
        var shells = models.GroupBy(m => m.Id).Select(g => g.First()).OrderBy(m => m.Id).ToList();

        var built = landblocks.Select(g => new LandblockImport(g.Key, [.. g.OrderBy(c => c.CellId)], notes)).ToList();
        var withExits = built.Where(b => b.Exits.Count > 0).ToList();
        if (shells.Count > 1) notes.Add($"{shells.Count} GfxObj dumps: 0x{shells[0].Id:X8} is the shell; the others are not used");
        float? groundZ = withExits.Count == 0 ? null : withExits.Min(b => b.DoorFloorZ);
        float[] table = groundZ is float z ? Enumerable.Range(0, Lintel.Dat.Records.LandDefs.HeightTableLength).Select(i => z + (i - DoorTableIndex) * TableStep).ToArray() : LandHeightTables.RetailLike();

        var cellRecords = new List<IDatRecord>();
        var portalRecords = new List<IDatRecord> { TerrainAuthoring.CreateRegion(name, table), Sample.SampleBody.Setup() };
        portalRecords.AddRange(Sample.SampleBody.Parts());
        portalRecords.AddRange(Sample.SampleAssets.MaterialRecords());
        var manifest = new WorldManifest { Name = name };
        var terrainBlocks = new SortedSet<ushort>();
        foreach (var b in built)
        {
            int bx = b.Landblock >> 8, by = b.Landblock & 0xFF;
            for (int dx = -1; dx <= 1; dx++)
                for (int dy = -1; dy <= 1; dy++)
                    if (bx + dx is >= 0 and <= 0xFE && by + dy is >= 0 and <= 0xFE && (b.Exits.Count > 0 || (dx == 0 && dy == 0)))
                        terrainBlocks.Add((ushort)((bx + dx) << 8 | (by + dy)));
        }
        foreach (var id in terrainBlocks)
        {
            bool dungeon = groundZ == null || !built.Any(b => b.Exits.Count > 0 && Math.Abs((b.Landblock >> 8) - (id >> 8)) <= 1 && Math.Abs((b.Landblock & 0xFF) - (id & 0xFF)) <= 1);
            cellRecords.Add(dungeon ? TerrainAuthoring.FlatLandBlock(id) : TerrainAuthoring.LandBlock(id, table, (_, _) => groundZ!.Value, (_, _) => TerrainWord.Make(0, 1, 0)));
        }
        foreach (var b in built)
        {
            var shell = b.Exits.Count > 0 ? b.Shell(shells.FirstOrDefault(), notes) : null;
            cellRecords.Add(b.Info(shell));
            cellRecords.AddRange(b.EnvCells);
            portalRecords.Add(b.Environment);
            if (shell != null && !portalRecords.Any(r => r.Id == shell.Id)) portalRecords.Add(shell);
            b.AddPlaces(manifest, groundZ ?? 0, notes);
        }
        return new ImportedWorld(cellRecords, portalRecords, manifest, notes);
    }

    private static List<CellDump> Distinct(IReadOnlyList<CellDump> dumps, List<string> notes)
    {
        var byId = new Dictionary<uint, CellDump>();
        foreach (var d in dumps)
        {
            if (byId.TryGetValue(d.CellId, out var first))
            {
                if (!SameCell(first, d)) throw new WorldDataException($"{d.File}: cell 0x{d.CellId:X8} is also in {first.File}, with different contents");
                notes.Add($"{d.File}: a copy of cell 0x{d.CellId:X8} (also in {first.File}); skipped");
                continue;
            }
            byId[d.CellId] = d;
        }
        return [.. byId.Values];
    }

    private static bool SameCell(CellDump a, CellDump b) =>
        a.Frame == b.Frame && a.Portals.SequenceEqual(b.Portals) && a.VisibleCells.SequenceEqual(b.VisibleCells)
        && a.Physics.Count == b.Physics.Count && a.Drawing.Count == b.Drawing.Count
        && a.Physics.Zip(b.Physics).All(p => p.First.Vertices.SequenceEqual(p.Second.Vertices))
        && a.Drawing.Zip(b.Drawing).All(p => p.First.Vertices.SequenceEqual(p.Second.Vertices));

    /// <summary>Polygon winding normal (not normalised).</summary>
    internal static Vector3 Normal(IReadOnlyList<Vector3> v)
    {
        var n = Vector3.Zero;
        for (int i = 1; i + 1 < v.Count; i++) n += Vector3.Cross(v[i] - v[0], v[i + 1] - v[0]);
        return n;
    }

    internal static Vector3 Centroid(IReadOnlyList<Vector3> v)
    {
        var c = Vector3.Zero;
        foreach (var p in v) c += p;
        return c / v.Count;
    }

    /// <summary>One landblock's cells: links resolved, soups and the PVS built.</summary>
    private sealed class LandblockImport
    {
        private readonly List<CellDump> _cells;
        private readonly Dictionary<ushort, int> _byPart = [];
        private readonly List<List<Link>> _links = [];
        private readonly List<List<Vector3[]>> _boundary = [];
        private readonly List<List<Vector3[]>> _physics = [];
        private readonly PvsSolver _solver;
        private readonly PvsResult[] _seen;

        /// <summary>A kept portal: the dump portal it is, where it leads (cell index, −1 outside) and the reciprocal's kept index.</summary>
        private sealed record Link(int DumpIndex, int Neighbour, int NeighbourPortal, Vector3[] Local, Vector3[] Global, bool PortalSide, ushort Flags);

        public LandblockImport(ushort landblock, List<CellDump> cells, List<string> notes)
        {
            Landblock = landblock;
            _cells = cells;
            for (int i = 0; i < cells.Count; i++) _byPart[(ushort)cells[i].CellId] = i;
            ResolveLinks(notes);
            var pvs = new List<PvsCell>();
            for (int c = 0; c < cells.Count; c++)
            {
                var portals = _links[c].Select(l => new PvsPortal(l.PortalSide ? l.Global : [.. Enumerable.Reverse(l.Global)], l.Neighbour, l.NeighbourPortal)).ToList();
                pvs.Add(new PvsCell(portals));
            }
            _solver = new PvsSolver(pvs);
            _seen = _solver.FromEveryCell();
            Exits = [.. Enumerable.Range(0, cells.Count).SelectMany(c => _links[c].Select((l, i) => (Cell: c, Portal: i, Link: l)).Where(x => x.Link.Neighbour < 0).Select(x => (x.Cell, x.Portal)))];
            Environment = new EnvironmentRecord { Id = CellDatIds.EnvironmentId(landblock) };
            EnvCells = [.. Enumerable.Range(0, cells.Count).Select(BuildCell)];
        }

        public ushort Landblock { get; }

        /// <summary>The exit portals (cell index, kept portal index), in cell then portal order: building portal i is Exits[i].</summary>
        public List<(int Cell, int Portal)> Exits { get; }

        public EnvironmentRecord Environment { get; }
        public List<EnvCell> EnvCells { get; }

        /// <summary>The lowest floor of any exit (landblock z): where the ground must be for the street door.</summary>
        public float DoorFloorZ => Exits.Min(e => _links[e.Cell][e.Portal].Global.Min(v => v.Z));

        /// <summary>The exit with the lowest floor (the first such).</summary>
        private (int Cell, int Portal) StreetDoor => Exits.OrderBy(e => _links[e.Cell][e.Portal].Global.Min(v => v.Z)).First();

        private void ResolveLinks(List<string> notes)
        {
            var kept = new List<List<(int Dump, DumpPortal P)>>();
            for (int c = 0; c < _cells.Count; c++)
            {
                var cell = _cells[c];
                var list = new List<(int, DumpPortal)>();
                for (int i = 0; i < cell.Portals.Count; i++)
                {
                    var p = cell.Portals[i];
                    if (p.OtherCellPart == CellDatIds.OutsideCell || _byPart.ContainsKey(p.OtherCellPart)) list.Add((i, p));
                    else notes.Add($"cell 0x{cell.CellId:X8} portal {i} leads to 0x{(cell.CellId & 0xFFFF0000) | p.OtherCellPart:X8}, which is not in the dumps: sealed as a wall");
                }
                kept.Add(list);
            }
            for (int c = 0; c < _cells.Count; c++)
            {
                var cell = _cells[c];
                var links = new List<Link>();
                foreach (var (dump, p) in kept[c])
                {
                    var local = cell.Drawing[p.PolygonIndex].Vertices.ToArray();
                    var global = local.Select(cell.Frame.LocalToGlobal).ToArray();
                    bool side = ((PortalFlags)p.Flags).ClientPortalSide();
                    int neighbour = -1, back = -1;
                    if (p.OtherCellPart != CellDatIds.OutsideCell)
                    {
                        neighbour = _byPart[p.OtherCellPart];
                        var centre = Centroid(global);
                        float best = float.MaxValue;
                        var other = _cells[neighbour];
                        for (int k = 0; k < kept[neighbour].Count; k++)
                        {
                            var q = kept[neighbour][k].P;
                            if (q.OtherCellPart != (ushort)cell.CellId) continue;
                            float dist = Vector3.Distance(centre, Centroid([.. other.Drawing[q.PolygonIndex].Vertices.Select(other.Frame.LocalToGlobal)]));
                            if (dist < best)
                            {
                                best = dist;
                                back = k;
                            }
                        }
                        if (back < 0 || best > 0.05f)
                            throw new WorldDataException($"{cell.File}: portal {dump} leads to 0x{other.CellId:X8}, which has no portal back to it in the same place");
                    }
                    links.Add(new Link(dump, neighbour, back, local, global, side, p.Flags));
                }
                _links.Add(links);
                _boundary.Add([.. cell.Drawing.Select(d => d.Vertices.ToArray())]);
            }
        }

        private short Surface(CellDump cell, IReadOnlyList<Vector3> v)
        {
            var n = cell.Frame.LocalToGlobalVector(Vector3.Normalize(Normal(v)));
            return n.Z >= 0.66f ? RoomSurfaces.FloorIndex : n.Z <= -0.66f ? RoomSurfaces.CeilingIndex : RoomSurfaces.WallIndex;
        }

        private EnvCell BuildCell(int c)
        {
            var cell = _cells[c];
            var links = _links[c];
            var portalPolygons = links.Select(l => cell.Portals[l.DumpIndex].PolygonIndex).ToHashSet();
            var drawing = new List<SoupPolygon>();
            var physics = cell.Physics.Select(p => new SoupPolygon(p.Vertices, Surface(cell, p.Vertices))).ToList();
            foreach (var d in cell.Drawing)
            {
                if (portalPolygons.Contains(d.Id)) continue;
                drawing.Add(new SoupPolygon(d.Vertices, Surface(cell, d.Vertices)));
            }
            // A sealed portal's polygon was among the drawing polygons: it stays drawn, faced into the cell, and collides.
            for (int i = 0; i < cell.Portals.Count; i++)
            {
                if (links.Any(l => l.DumpIndex == i)) continue;
                var p = cell.Portals[i];
                var v = cell.Drawing[p.PolygonIndex].Vertices.ToArray();
                if (((PortalFlags)p.Flags).ClientPortalSide()) System.Array.Reverse(v); // the neighbour was in front: turn it to face the cell
                int at = drawing.FindIndex(d => d.Vertices.SequenceEqual(cell.Drawing[p.PolygonIndex].Vertices));
                if (at >= 0) drawing[at] = drawing[at] with { Vertices = v };
                if (!physics.Any(q => SamePolygon(q.Vertices, v))) physics.Add(new SoupPolygon(v, RoomSurfaces.WallIndex));
            }
            _physics.Add([.. physics.Select(p => p.Vertices.Select(cell.Frame.LocalToGlobal).ToArray())]);
            var portals = links.Select((l, i) => new SoupPortal(l.Local, l.Neighbour < 0 ? CellDatIds.OutsideCell : (ushort)_cells[l.Neighbour].CellId,
                l.Neighbour < 0 ? (ushort)Exits.IndexOf((c, i)) : (ushort)l.NeighbourPortal, (PortalFlags)l.Flags, RoomSurfaces.WallIndex)).ToList();
            var stabs = cell.VisibleCells.Where(v => (v >> 16) == Landblock && (ushort)v != (ushort)cell.CellId).Select(v => (ushort)v).ToList();
            var soup = new CellSoup
            {
                CellId = cell.CellId,
                Position = new Frame(cell.Frame.Origin, cell.Frame.Orientation),
                Drawing = drawing,
                Physics = physics,
                Portals = portals,
                Surfaces = [(ushort)Surfaces.Wall, (ushort)Surfaces.Floor, (ushort)Surfaces.Ceiling, (ushort)Surfaces.Stairs],
                EnvironmentId = Landblock,
                CellStructure = (ushort)cell.CellId,
                StabList = stabs,
                SeenOutside = _seen[c].SeesOutside,
            };
            BuiltCell built;
            try
            {
                built = CellSoupBuilder.Build(soup);
            }
            catch (ArgumentException ex)
            {
                throw new WorldDataException($"{cell.File}: {ex.Message}", ex);
            }
            Environment.CellStructs.Add(built.Structure);
            return built.Cell;
        }

        private static bool SamePolygon(IReadOnlyList<Vector3> a, IReadOnlyList<Vector3> b) =>
            a.Count == b.Count && a.All(p => b.Any(q => Vector3.DistanceSquared(p, q) < 1e-8f));

        /// <summary>The building frame: the frame the exit cells share (the dumps' cells are in their building's frame).</summary>
        private AFrame BuildingFrame()
        {
            var frames = Exits.Select(e => _cells[e.Cell].Frame).Distinct().ToList();
            if (frames.Count > 1)
                throw new WorldDataException($"landblock 0x{Landblock:X4}: the cells with exits have {frames.Count} different frames; the building (and its shell) can only stand at one");
            return frames[0];
        }

        public GfxObj Shell(GfxObjDump? model, List<string> notes)
        {
            var frame = BuildingFrame();
            var mesh = new Mesh();
            if (model != null)
            {
                foreach (var p in model.Polygons)
                {
                    var n = frame.LocalToGlobalVector(Vector3.Normalize(Normal(p.Vertices)));
                    mesh.Drawing.Add(new MeshPolygon([.. p.Vertices], n.Z > 0.3f ? ShellSurfaces.RoofIndex : ShellSurfaces.WallIndex, Mesh.SingleSided));
                    mesh.Physics.Add(new MeshPolygon([.. p.Vertices], ShellSurfaces.WallIndex, Mesh.SingleSided));
                }
            }
            else
            {
                notes.Add($"landblock 0x{Landblock:X4}: no shell GfxObj dump; the building's shell holds only its door polygons");
            }
            foreach (var (c, i) in Exits)
                mesh.Portals.Add(new MeshPolygon([.. _links[c][i].Global.Select(frame.GlobalToLocal)], ShellSurfaces.WallIndex, Mesh.SingleSided));
            var a = MeshAssembler.Assemble(mesh, 2f);
            var portals = a.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
            var all = mesh.Drawing.Concat(mesh.Portals).SelectMany(p => p.Vertices).ToList();
            var min = all.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
            var max = all.Aggregate(new Vector3(float.MinValue), Vector3.Max);
            return new GfxObj
            {
                Id = model?.Id ?? (GfxObj.IdPrefix | 0x00FF0000u | Landblock),
                Flags = (a.Physics.Count > 0 ? GfxObj.FlagHasPhysics : 0) | GfxObj.FlagHasDrawing,
                Surfaces = [ShellSurface.Wall, ShellSurface.Roof, ShellSurface.Trim],
                Vertices = a.Vertices,
                PhysicsPolygons = a.Physics,
                PhysicsBsp = a.Physics.Count > 0 ? PhysicsBspBuilder.Build(a.PhysicsBspInput) : null,
                SortCenter = (min + max) / 2,
                Polygons = a.Drawing,
                DrawingBsp = DrawingBspBuilder.Build(a.DrawingBspInput, portals),
            };
        }

        public LandBlockInfo Info(GfxObj? shell)
        {
            int top = _cells.Max(c => (int)(ushort)c.CellId);
            var info = new LandBlockInfo
            {
                Id = CellDatIds.LandBlockInfoId((byte)(Landblock >> 8), (byte)Landblock),
                NumCells = (uint)(top - CellDatIds.FirstEnvCellPart + 1),
            };
            if (shell != null)
            {
                var frame = BuildingFrame();
                info.Buildings.Add(new BuildInfo
                {
                    ModelId = shell.Id,
                    Frame = new Frame(frame.Origin, frame.Orientation),
                    NumLeaves = (uint)DrawingBspBuilder.CountLeaves(shell.DrawingBsp!),
                    Portals = [.. Exits.Select(e => new BuildingPortal
                    {
                        Flags = (PortalFlags)_links[e.Cell][e.Portal].Flags,
                        OtherCellId = (ushort)_cells[e.Cell].CellId,
                        OtherPortalId = (ushort)e.Portal,
                        StabList = [.. _solver.ThroughExit(e.Cell, e.Portal).Visible.Select(k => (ushort)_cells[k].CellId)],
                    })],
                });
            }
            return info;
        }

        public void AddPlaces(WorldManifest manifest, float groundZ, List<string> notes)
        {
            var hulls = _boundary.Select(b => CellBspBuilder.HullPlanes(b)).ToList();
            var solids = _physics.SelectMany(p => p).ToList();
            bool Claims(int c, Vector3 p) =>
                hulls[c].All(q => Vector3.Dot(q.Normal, _cells[c].Frame.GlobalToLocal(p)) + q.D >= -Lintel.World.Geometry.Epsilon);
            for (int c = 0; c < _cells.Count; c++)
            {
                var spot = StandingSpots.Find(_physics[c], solids, p => Claims(c, p) && Enumerable.Range(0, _cells.Count).All(o => o == c || !Claims(o, p)));
                string placeName = $"cell.{(ushort)_cells[c].CellId:X4}";
                if (spot is Vector3 foot)
                    manifest.Places.Add(new ManifestPlace { Name = placeName, Position = new Position(new CellId(_cells[c].CellId), new Vector3(Round(foot.X), Round(foot.Y), Round(foot.Z))), Description = "on the floor of the cell (found by the import)" });
                else
                    notes.Add($"cell 0x{_cells[c].CellId:X8}: no floor a body fits on; no {placeName} place");
            }
            if (Exits.Count == 0) return;
            var (dc, dp) = StreetDoor;
            var door = _links[dc][dp];
            var normal = Vector3.Normalize(Normal(door.Global));
            // portal_side true: what the exit leads to (the outside) lies in front of the polygon.
            var outward = door.PortalSide ? normal : -normal;
            outward.Z = 0;
            outward = Vector3.Normalize(outward);
            var centre = Centroid(door.Global);
            var bottom = new Vector3(centre.X, centre.Y, door.Global.Min(v => v.Z));
            var street = bottom + outward * StreetDistance;
            street.Z = groundZ;
            var blockId = new CellId(((uint)Landblock << 16) | CellId.LandBlockPart);
            var streetCell = DatLandDefs.GetOutsideCellId(blockId, street);
            if (streetCell.Landblock != Landblock) street -= DatLandDefs.GetBlockOffset(blockId, streetCell);
            manifest.Places.Add(new ManifestPlace { Name = "street.door", Position = new Position(streetCell, new Vector3(Round(street.X), Round(street.Y), Round(street.Z))), Description = $"on the ground {StreetDistance} m outside the exit portal of 0x{_cells[dc].CellId:X8}" });
            float yawIn = Yaw(-outward), yawOut = Yaw(outward);
            manifest.Views.Add(new ManifestView { Name = "door-from-street", Eye = new Position(streetCell, new Vector3(Round(street.X), Round(street.Y), Round(street.Z + 1.6f))), Yaw = yawIn, Pitch = -3, Description = "the street door, from street.door" });
            var inside = bottom - outward * StreetDistance + new Vector3(0, 0, 1.6f);
            int holder = Enumerable.Range(0, _cells.Count).FirstOrDefault(c => Claims(c, inside), -1);
            if (holder >= 0)
                manifest.Views.Add(new ManifestView { Name = "door-from-inside", Eye = new Position(new CellId(_cells[holder].CellId), new Vector3(Round(inside.X), Round(inside.Y), Round(inside.Z))), Yaw = yawOut, Pitch = -3, Description = $"the street door from {StreetDistance} m inside" });
        }

        private static float Round(float v) => MathF.Round(v, 3);

        // 0 = +Y (north), 90 = +X (east).
        private static float Yaw(Vector3 d) => MathF.Round((MathF.Atan2(d.X, d.Y) * 180 / MathF.PI + 360) % 360, 2);
    }
}
