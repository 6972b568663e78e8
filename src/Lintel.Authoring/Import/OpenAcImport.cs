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

/// <summary>Options of <see cref="OpenAcImport"/>.</summary>
public sealed record OpenAcImportOptions
{
    /// <summary>
    /// The Region to write (0x13000000) and every record it names (its Scenes and their models, its terrain textures;
    /// <see cref="DatClosure.Of"/> of another world's portal dat gives them): its scene tables, textures and height table are
    /// used as they are, and the ground stands on the highest table height at or below the street door's floor. Null: the
    /// sample world's Region shape (scene tables, terrain textures) over a height table whose entry 128 is that floor.
    /// </summary>
    public IReadOnlyList<IDatRecord>? Region { get; init; }
}

/// <summary>
/// Turns OpenAC cell dumps into a world every Lintel command runs on (<c>lintel import openac</c>):
/// <list type="bullet">
/// <item>each dumped cell becomes an EnvCell of its landblock with its retail id, built by <see cref="CellSoupBuilder"/>
/// (all three trees) and keeping retail's stab list; seen_outside is computed (the dumps do not carry it);</item>
/// <item>a portal naming a cell that is not in the dumps is sealed: its polygon becomes a wall, drawn and collided;</item>
/// <item>every building is imported: the cells a landblock's portals connect form groups, and each group with exits is a
/// building at the frame its exit cells share, whose portals are its exit portals (stab lists from
/// <see cref="PvsSolver.ThroughExit"/>), with the dumped shell GfxObj that fits its doors (its polygons drawn and
/// collided, the exits' polygons added as its portal polygons), or a shell of just those portal polygons when none fits;</item>
/// <item>retail-shaped records: a Region with scene tables and terrain textures (<see cref="OpenAcImportOptions.Region"/>),
/// terrain words whose scene slots it lists, <c>HasObjects</c> on every landblock with a LandBlockInfo, NumCells the
/// number of EnvCells written (their ids are retail's, so they need not run from 0x0100);</item>
/// <item>terrain: the landblocks with buildings and their eight neighbours are flat at the lowest exit's floor (the street
/// door); no exits: a dungeon, heights 0;</item>
/// <item>the manifest names <c>cell.NNNN</c> (low 16 bits in hex; <c>cell.XXYYNNNN</c> when the import spans several
/// landblocks) on the floor of each cell a body fits in, and for each building <c>street.door</c> (then <c>street.door.2</c>,
/// …) on the ground 2.5 m outside its street door, with views from there and from 2.5 m inside; it records that the world
/// is an import (<see cref="WorldManifest.Import"/>), so <c>world check</c> reads stab-list ids of cells the dumps lack as
/// notes.</item>
/// </list>
/// </summary>
public static class OpenAcImport
{
    /// <summary>How far outside the street door the <c>street.door</c> place stands (m).</summary>
    public const float StreetDistance = 2.5f;

    /// <summary>What <see cref="WorldManifest.Import"/> says of an OpenAC import.</summary>
    public const string ManifestImport = "openac";

    /// <summary>A shell dump fits a building when its doors' vertices lie this close (median, m) to its polygons.</summary>
    public const float ShellFit = 0.5f;

    private const int DoorTableIndex = 128;
    private const float TableStep = 0.25f;
    private static readonly RoomSurfaces Surfaces = RoomSurfaces.Default;
    private static readonly ShellSurfaces ShellSurface = ShellSurfaces.Default;

    public static ImportedWorld FromFolder(string directory, OpenAcImportOptions? options = null) => FromFolders([directory], options);

    /// <summary>The dumps of several folders together (each searched recursively): several buildings and landblocks in one world.</summary>
    public static ImportedWorld FromFolders(IReadOnlyList<string> directories, OpenAcImportOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(directories);
        if (directories.Count == 0) throw new ArgumentException("no folders to import", nameof(directories));
        var cells = new List<CellDump>();
        var models = new List<GfxObjDump>();
        foreach (var directory in directories)
        {
            var (c, m) = OpenAcDumps.ReadFolder(directory);
            if (c.Count == 0 && m.Count == 0) throw new WorldDataException($"{directory}: no dumps (*.json with a CellId or a GfxObjId) found");
            cells.AddRange(c);
            models.AddRange(m);
        }
        if (cells.Count == 0) throw new WorldDataException($"{string.Join(", ", directories)}: no cell dumps (*.json with a CellId) found");
        string name = string.Join("+", directories.Select(d => Path.GetFileName(Path.TrimEndingDirectorySeparator(Path.GetFullPath(d)))));
        return Build(cells, models, name, options);
    }

    public static ImportedWorld Build(IReadOnlyList<CellDump> dumps, IReadOnlyList<GfxObjDump> models, string name = "import", OpenAcImportOptions? options = null)
    {
        options ??= new OpenAcImportOptions();
        var notes = new List<string>();
        var cells = Distinct(dumps, notes);
        var landblocks = cells.GroupBy(c => (ushort)(c.CellId >> 16)).OrderBy(g => g.Key).ToList();
        var shells = models.GroupBy(m => m.Id).Select(g => g.First()).OrderBy(m => m.Id).ToList();

        var built = landblocks.Select(g => new LandblockImport(g.Key, [.. g.OrderBy(c => c.CellId)], notes)).ToList();
        var withExits = built.Where(b => b.Exits.Count > 0).ToList();
        float? doorFloor = withExits.Count == 0 ? null : withExits.Min(b => b.DoorFloorZ);

        // The Region: the caller's (and what it names), or the sample world's shape over a table that holds the door's floor.
        Region region;
        var regionRecords = new List<IDatRecord>();
        float groundZ;
        if (options.Region is { } given)
        {
            region = given.OfType<Region>().FirstOrDefault(r => r.Id == Region.DefaultId)
                ?? throw new ArgumentException($"the region records hold no Region 0x{Region.DefaultId:X8}", nameof(options));
            regionRecords.AddRange(given.Where(r => r.Id != region.Id));
            var table = region.LandDefs.LandHeightTable;
            groundZ = doorFloor is float f ? (table.Where(h => h <= f + 1e-4f).DefaultIfEmpty(table[0]).Max()) : 0;
            if (doorFloor is float door && door - groundZ > 1e-3f)
                notes.Add($"the Region's height table has no entry at the street door's floor {door:F3}: the ground stands at {groundZ:F3}, {door - groundZ:F3} m below it");
        }
        else
        {
            float[] table = doorFloor is float z ? [.. Enumerable.Range(0, Lintel.Dat.Records.LandDefs.HeightTableLength).Select(i => z + (i - DoorTableIndex) * TableStep)] : LandHeightTables.RetailLike();
            region = Sample.SampleTerrain.RetailShapedRegion(name, table);
            regionRecords.AddRange(Sample.SampleLandscape.Records());
            regionRecords.AddRange(Sample.SampleScenery.Records());
            groundZ = doorFloor ?? 0;
        }
        var heights = region.LandDefs.LandHeightTable;
        ushort ground = TerrainWord.Make(0, GrassType(region), 0);

        var cellRecords = new List<IDatRecord>();
        var portalRecords = new List<IDatRecord> { region };
        void AddPortal(IDatRecord r)
        {
            if (portalRecords.Any(p => p.Id == r.Id)) return;
            portalRecords.Add(r);
        }
        foreach (var r in regionRecords) AddPortal(r);
        foreach (var r in Sample.SampleWorld.SharedPortalRecords()) AddPortal(r);
        var manifest = new WorldManifest { Name = name, Import = ManifestImport };
        var terrainBlocks = new SortedSet<ushort>();
        foreach (var b in built)
        {
            int bx = b.Landblock >> 8, by = b.Landblock & 0xFF;
            for (int dx = -1; dx <= 1; dx++)
                for (int dy = -1; dy <= 1; dy++)
                    if (bx + dx is >= 0 and <= 0xFE && by + dy is >= 0 and <= 0xFE && (b.Exits.Count > 0 || (dx == 0 && dy == 0)))
                        terrainBlocks.Add((ushort)((bx + dx) << 8 | (by + dy)));
        }
        var holding = built.Select(b => b.Landblock).ToHashSet();
        foreach (var id in terrainBlocks)
        {
            bool dungeon = doorFloor == null || !built.Any(b => b.Exits.Count > 0 && Math.Abs((b.Landblock >> 8) - (id >> 8)) <= 1 && Math.Abs((b.Landblock & 0xFF) - (id & 0xFF)) <= 1);
            bool hasInfo = holding.Contains(id); // every landblock with cells gets a LandBlockInfo
            cellRecords.Add(dungeon ? TerrainAuthoring.FlatLandBlock(id, hasObjects: hasInfo) : TerrainAuthoring.LandBlock(id, heights, (_, _) => groundZ, (_, _) => ground, hasObjects: hasInfo));
        }
        uint fallbackShell = GfxObj.IdPrefix | 0x00F00000u;
        bool several = built.Count > 1;
        int buildingNumber = 0;
        foreach (var b in built)
        {
            var shellsOf = b.Buildings.Select(g => b.Shell(g, shells, ref fallbackShell, notes)).ToList();
            cellRecords.Add(b.Info(shellsOf));
            cellRecords.AddRange(b.EnvCells);
            AddPortal(b.Environment);
            foreach (var shell in shellsOf) AddPortal(shell);
            b.AddPlaces(manifest, groundZ, several, ref buildingNumber, notes);
        }
        if (shells.Count > 0)
            foreach (var unused in shells.Where(m => !portalRecords.Any(r => r.Id == m.Id)))
                notes.Add($"{unused.File}: GfxObj 0x{unused.Id:X8} fits no building's doors; not used");
        return new ImportedWorld(cellRecords, portalRecords, manifest, notes);
    }

    /// <summary>Grassland (type 1) when the Region lists it with scene types, else the first terrain type that lists some.</summary>
    private static int GrassType(Region region)
    {
        var types = region.Terrain.TerrainTypes;
        if (types.Count > 1 && types[1].SceneTypes.Count > 0) return 1;
        for (int t = 0; t < Math.Min(types.Count, 32); t++)
            if (types[t].SceneTypes.Count > 0) return t;
        throw new ArgumentException("the Region's terrain types list no scene types: a terrain word's scene slot 0 would index an empty list");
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
            Buildings = Groups();
            Environment = new EnvironmentRecord { Id = CellDatIds.EnvironmentId(landblock) };
            EnvCells = [.. Enumerable.Range(0, cells.Count).Select(BuildCell)];
        }

        /// <summary>
        /// The buildings: the cells the kept portals connect, joined when their exit cells stand at one frame (a building's
        /// cells are dumped in its frame; a portal sealed for want of a cell must not split one building in two), a group
        /// without exits joining the building of its frame; in the order of their lowest cell. A building's exits are in
        /// cell then portal order (building portal i is Exits[i]).
        /// </summary>
        public List<BuildingGroup> Buildings { get; }

        public sealed record BuildingGroup(int Index, List<int> Cells, List<(int Cell, int Portal)> Exits);

        private List<BuildingGroup> Groups()
        {
            var group = new int[_cells.Count];
            System.Array.Fill(group, -1);
            var groups = new List<List<int>>();
            for (int start = 0; start < _cells.Count; start++)
            {
                if (group[start] >= 0) continue;
                var members = new List<int>();
                var queue = new Queue<int>([start]);
                group[start] = groups.Count;
                while (queue.Count > 0)
                {
                    int c = queue.Dequeue();
                    members.Add(c);
                    foreach (var l in _links[c])
                        if (l.Neighbour >= 0 && group[l.Neighbour] < 0)
                        {
                            group[l.Neighbour] = groups.Count;
                            queue.Enqueue(l.Neighbour);
                        }
                }
                groups.Add(members);
            }
            // Each group's frame: its exit cells' (one, or the group is two buildings fused by a portal), else its first cell's.
            var byFrame = new List<(AFrame Frame, List<int> Cells, bool HasExits)>();
            foreach (var members in groups)
            {
                var exitFrames = Exits.Where(e => members.Contains(e.Cell)).Select(e => _cells[e.Cell].Frame).Distinct().ToList();
                if (exitFrames.Count > 1)
                    throw new WorldDataException($"landblock 0x{Landblock:X4}: the connected cells {string.Join(", ", members.Order().Select(c => $"0x{_cells[c].CellId:X8}"))} have exits at {exitFrames.Count} different frames; a building (and its shell) can only stand at one");
                var frame = exitFrames.Count == 1 ? exitFrames[0] : _cells[members[0]].Frame;
                int at = byFrame.FindIndex(f => f.Frame == frame);
                if (at < 0) byFrame.Add((frame, [.. members], exitFrames.Count == 1));
                else byFrame[at] = (frame, [.. byFrame[at].Cells, .. members], byFrame[at].HasExits || exitFrames.Count == 1);
            }
            var buildings = new List<BuildingGroup>();
            foreach (var (_, members, hasExits) in byFrame.Where(f => f.HasExits).OrderBy(f => f.Cells.Min()))
            {
                members.Sort();
                buildings.Add(new BuildingGroup(buildings.Count, members, [.. Exits.Where(e => members.Contains(e.Cell))]));
            }
            return buildings;
        }

        private BuildingGroup? BuildingOf(int cell) => Buildings.FirstOrDefault(b => b.Cells.Contains(cell));

        public ushort Landblock { get; }

        /// <summary>The exit portals (cell index, kept portal index), in cell then portal order: building portal i is Exits[i].</summary>
        public List<(int Cell, int Portal)> Exits { get; }

        public EnvironmentRecord Environment { get; }
        public List<EnvCell> EnvCells { get; }

        /// <summary>The lowest floor of any exit (landblock z): where the ground must be for the street door.</summary>
        public float DoorFloorZ => Exits.Min(e => _links[e.Cell][e.Portal].Global.Min(v => v.Z));

        /// <summary>A building's exit with the lowest floor (the first such): its street door.</summary>
        private (int Cell, int Portal) StreetDoor(BuildingGroup b) => b.Exits.OrderBy(e => _links[e.Cell][e.Portal].Global.Min(v => v.Z)).First();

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
            var building = BuildingOf(c);
            var portals = links.Select((l, i) => new SoupPortal(l.Local, l.Neighbour < 0 ? CellDatIds.OutsideCell : (ushort)_cells[l.Neighbour].CellId,
                l.Neighbour < 0 ? (ushort)building!.Exits.IndexOf((c, i)) : (ushort)l.NeighbourPortal, (PortalFlags)l.Flags, RoomSurfaces.WallIndex)).ToList();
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

        /// <summary>A building's frame: the frame its exit cells share (the dumps' cells are in their building's frame).</summary>
        private AFrame BuildingFrame(BuildingGroup b)
        {
            var frames = b.Exits.Select(e => _cells[e.Cell].Frame).Distinct().ToList();
            if (frames.Count > 1)
                throw new WorldDataException($"landblock 0x{Landblock:X4}: the cells with exits of the building of 0x{_cells[b.Cells[0]].CellId:X8} ({string.Join(", ", b.Exits.Select(e => $"0x{_cells[e.Cell].CellId:X8}").Distinct())}) have {frames.Count} different frames; a building (and its shell) can only stand at one");
            return frames[0];
        }

        /// <summary>
        /// A building's shell: the dumped GfxObj whose polygons its doors touch (the median distance of its exit portals'
        /// vertices, in the building's frame, to the model's polygons within <see cref="ShellFit"/>; the nearest such), with
        /// the doors' polygons added as its portal polygons; without one, a shell of just those portal polygons.
        /// </summary>
        public GfxObj Shell(BuildingGroup b, IReadOnlyList<GfxObjDump> models, ref uint fallbackId, List<string> notes)
        {
            var frame = BuildingFrame(b);
            var doors = b.Exits.SelectMany(e => _links[e.Cell][e.Portal].Global.Select(frame.GlobalToLocal)).ToList();
            GfxObjDump? model = null;
            float best = ShellFit;
            foreach (var m in models)
            {
                var polys = m.Polygons.Select(p => p.Vertices.ToArray()).ToList();
                if (polys.Count == 0) continue;
                var d = doors.Select(v => polys.Min(p => StandingSpots.Distance(v, p))).Order().ToList();
                float median = d[d.Count / 2];
                if (median <= best)
                {
                    best = median;
                    model = m;
                }
            }
            string which = $"landblock 0x{Landblock:X4}'s building of 0x{_cells[b.Cells[0]].CellId:X8}";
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
            else notes.Add(models.Count == 0 ? $"{which}: no shell GfxObj dump; its shell holds only its door polygons" : $"{which}: no shell GfxObj dump fits its doors; its shell holds only its door polygons");
            foreach (var (c, i) in b.Exits)
                mesh.Portals.Add(new MeshPolygon([.. _links[c][i].Global.Select(frame.GlobalToLocal)], ShellSurfaces.WallIndex, Mesh.SingleSided));
            var a = MeshAssembler.Assemble(mesh, 2f);
            var portals = a.PortalBspInput.Select((p, i) => new BspPortal(p, (ushort)i)).ToList();
            var all = mesh.Drawing.Concat(mesh.Portals).SelectMany(p => p.Vertices).ToList();
            var min = all.Aggregate(new Vector3(float.MaxValue), Vector3.Min);
            var max = all.Aggregate(new Vector3(float.MinValue), Vector3.Max);
            uint id = model?.Id ?? fallbackId++;
            return new GfxObj
            {
                Id = id,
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

        /// <summary>The LandBlockInfo: NumCells the EnvCells written, one BuildInfo per building with its shell.</summary>
        public LandBlockInfo Info(IReadOnlyList<GfxObj> shells)
        {
            var info = new LandBlockInfo
            {
                Id = CellDatIds.LandBlockInfoId((byte)(Landblock >> 8), (byte)Landblock),
                NumCells = (uint)_cells.Count,
            };
            foreach (var b in Buildings)
            {
                var frame = BuildingFrame(b);
                var shell = shells[b.Index];
                info.Buildings.Add(new BuildInfo
                {
                    ModelId = shell.Id,
                    Frame = new Frame(frame.Origin, frame.Orientation),
                    NumLeaves = (uint)DrawingBspBuilder.CountLeaves(shell.DrawingBsp!),
                    Portals = [.. b.Exits.Select(e => new BuildingPortal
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

        public void AddPlaces(WorldManifest manifest, float groundZ, bool longCellNames, ref int buildingNumber, List<string> notes)
        {
            var hulls = _boundary.Select(b => CellBspBuilder.HullPlanes(b)).ToList();
            var solids = _physics.SelectMany(p => p).ToList();
            bool Claims(int c, Vector3 p) =>
                hulls[c].All(q => Vector3.Dot(q.Normal, _cells[c].Frame.GlobalToLocal(p)) + q.D >= -Lintel.World.Geometry.Epsilon);
            for (int c = 0; c < _cells.Count; c++)
            {
                var spot = StandingSpots.Find(_physics[c], solids, p => Claims(c, p) && Enumerable.Range(0, _cells.Count).All(o => o == c || !Claims(o, p)));
                string placeName = longCellNames ? $"cell.{_cells[c].CellId:X8}" : $"cell.{(ushort)_cells[c].CellId:X4}";
                if (spot is Vector3 foot)
                    manifest.Places.Add(new ManifestPlace { Name = placeName, Position = new Position(new CellId(_cells[c].CellId), new Vector3(Round(foot.X), Round(foot.Y), Round(foot.Z))), Description = "on the floor of the cell (found by the import)" });
                else
                    notes.Add($"cell 0x{_cells[c].CellId:X8}: no floor a body fits on; no {placeName} place");
            }
            foreach (var b in Buildings)
            {
                buildingNumber++;
                string suffix = buildingNumber == 1 ? "" : $".{buildingNumber}";
                var (dc, dp) = StreetDoor(b);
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
                string of = $"the street door (the exit portal of 0x{_cells[dc].CellId:X8}) of building {b.Index} of landblock 0x{Landblock:X4}";
                manifest.Places.Add(new ManifestPlace { Name = "street.door" + suffix, Position = new Position(streetCell, new Vector3(Round(street.X), Round(street.Y), Round(street.Z))), Description = $"on the ground {StreetDistance} m outside {of}" });
                float yawIn = Yaw(-outward), yawOut = Yaw(outward);
                manifest.Views.Add(new ManifestView { Name = "door-from-street" + suffix, Eye = new Position(streetCell, new Vector3(Round(street.X), Round(street.Y), Round(street.Z + 1.6f))), Yaw = yawIn, Pitch = -3, Description = $"{of}, from street.door{suffix}" });
                var inside = bottom - outward * StreetDistance + new Vector3(0, 0, 1.6f);
                int holder = b.Cells.FirstOrDefault(c => Claims(c, inside), -1);
                if (holder >= 0)
                    manifest.Views.Add(new ManifestView { Name = "door-from-inside" + suffix, Eye = new Position(new CellId(_cells[holder].CellId), new Vector3(Round(inside.X), Round(inside.Y), Round(inside.Z))), Yaw = yawOut, Pitch = -3, Description = $"{of}, from {StreetDistance} m inside" });
            }
        }

        private static float Round(float v) => MathF.Round(v, 3);

        // 0 = +Y (north), 90 = +X (east).
        private static float Yaw(Vector3 d) => MathF.Round((MathF.Atan2(d.X, d.Y) * 180 / MathF.PI + 360) % 360, 2);
    }
}
