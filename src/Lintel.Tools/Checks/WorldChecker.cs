using System.Collections.Concurrent;
using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Sources;
using DatEnvCell = Lintel.Dat.Records.EnvCell;
using Plane = Lintel.World.Plane;

namespace Lintel.Tools.Checks;

/// <summary>What kind of problem a <see cref="WorldFinding"/> is.</summary>
public enum FindingKind
{
    /// <summary>A typed record that does not parse.</summary>
    Unreadable,

    /// <summary>A BSP whose root is a leaf (retail never writes one; readers that wrap the root as a node fail).</summary>
    LeafBspRoot,

    /// <summary>A physics BSP node with one child (retail's physics descent dereferences both).</summary>
    PhysicsBspOneChild,

    /// <summary>A record names an id that is not in the dats, or not of the kind it should be.</summary>
    DanglingId,

    /// <summary>A portal names a cell that does not exist.</summary>
    MissingCell,

    /// <summary>Two portals disagree: the neighbour has no portal back, or OtherPortalId / flags do not match.</summary>
    PortalMismatch,

    /// <summary>A stab list names a cell that does not exist.</summary>
    StabMissing,

    /// <summary>An EnvCell's cell structure or surfaces do not exist or do not fit.</summary>
    CellStructure,

    /// <summary>A Setup used as a creature has no parts.</summary>
    CreatureWithoutParts,

    /// <summary>A frame that is not finite or has a zero-length rotation.</summary>
    BadFrame,

    /// <summary>The Region is missing, or its tables index past their ends.</summary>
    Region,

    /// <summary>A LandBlock's <c>HasObjects</c> flag disagrees with whether its LandBlockInfo exists (readers skip its buildings and objects).</summary>
    HasObjects,

    /// <summary>A terrain word names a terrain type, or a scene slot of its type, the Region does not list (readers index those lists).</summary>
    TerrainScene,

    /// <summary>A LandBlockInfo's NumCells disagrees with the EnvCells the dat holds for its landblock (readers size their cell lists by it).</summary>
    CellCount,

    /// <summary>
    /// A note, not a defect (<see cref="WorldFinding.IsNote"/>): an import's stab list names a cell the import does not
    /// hold — retail's lists name every cell of the building, and an import holds some of them.
    /// </summary>
    StabOutsideImport,
}

/// <summary>One problem a reader of retail data would trip on: the record it is in, its kind and what is wrong.</summary>
public sealed record WorldFinding(uint RecordId, FindingKind Kind, string Message)
{
    /// <summary>A note about an import (<see cref="FindingKind.StabOutsideImport"/>): reported, but the world is still clean.</summary>
    public bool IsNote => Kind == FindingKind.StabOutsideImport;

    public override string ToString() => $"0x{RecordId:X8}: {Kind}{(IsNote ? " (note)" : "")}: {Message}";
}

/// <summary>Options of <see cref="WorldChecker"/>.</summary>
public sealed record WorldCheckOptions
{
    /// <summary>The Setups bodies are made from (they need parts); default the human, 0x02000001.</summary>
    public IReadOnlyList<uint> CreatureSetups { get; init; } = [0x02000001];

    /// <summary>Threads to check on (0: one per core).</summary>
    public int Parallelism { get; init; }

    /// <summary>Gets (done, total) in records as the check goes (portal dat, then cell dat).</summary>
    public IProgress<(int Done, int Total)>? Progress { get; init; }

    /// <summary>
    /// The world is an import of some of retail's cells under their retail ids (its manifest says so,
    /// <c>WorldManifest.Import</c>): a stab-list id of a cell it does not hold is a <see cref="FindingKind.StabOutsideImport"/>
    /// note, not a <see cref="FindingKind.StabMissing"/> defect.
    /// </summary>
    public bool Import { get; init; }
}

/// <summary>
/// A lint of a world's dats for everything a reader of retail data assumes: internal BSP roots, ids that resolve,
/// portals that agree both ways, stab lists and cell structures that exist, creatures with parts, usable frames,
/// Region tables in range. Reads every record once, a landblock's EnvCells at a time, in parallel batches (memory is
/// one batch of landblocks and the portal dat's Environments, whatever the world's size); never throws for bad data
/// (an unreadable record is a finding). Reports are sorted by record id, the same on any number of threads.
/// </summary>
public static class WorldChecker
{
    /// <summary>Checks a world folder's client_cell_1.dat and client_portal.dat (and client_highres.dat, for textures, when present).</summary>
    /// <exception cref="FileNotFoundException">The folder lacks one of the two dats.</exception>
    public static IReadOnlyList<WorldFinding> Check(string directory, WorldCheckOptions? options = null)
    {
        string Find(string name) =>
            System.IO.Directory.EnumerateFiles(directory).FirstOrDefault(f => string.Equals(Path.GetFileName(f), name, StringComparison.OrdinalIgnoreCase))
            ?? throw new FileNotFoundException($"{directory}: no {name}");
        if (!System.IO.Directory.Exists(directory)) throw new DirectoryNotFoundException($"{directory}: no such folder");
        using var cell = DatFile.Open(Find(DatWorldSource.CellDatName));
        using var portal = DatFile.Open(Find(DatWorldSource.PortalDatName));
        var highresPath = System.IO.Directory.EnumerateFiles(directory).FirstOrDefault(f => string.Equals(Path.GetFileName(f), "client_highres.dat", StringComparison.OrdinalIgnoreCase));
        using var highres = highresPath != null ? DatFile.Open(highresPath) : null;
        return Check(cell, portal, highres, options);
    }

    /// <summary>Checks a cell dat against its portal dat (and a highres dat that may hold textures).</summary>
    public static IReadOnlyList<WorldFinding> Check(DatFile cell, DatFile portal, DatFile? highres = null, WorldCheckOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(cell);
        ArgumentNullException.ThrowIfNull(portal);
        options ??= new WorldCheckOptions();
        var environments = new ConcurrentDictionary<uint, EnvironmentRecord?>();
        Region? region = null;
        try
        {
            if (portal.Contains(Region.DefaultId)) region = portal.ReadRecord<Region>(Region.DefaultId);
        }
        catch (DatFormatException)
        {
            // Reported as Unreadable by the portal pass; terrain words cannot be checked against it.
        }
        Run NewRun() => new(cell, portal, highres, options, environments, region);
        var findings = new List<WorldFinding>();
        int total = portal.Count + cell.Count, done = 0;
        void Step(int n)
        {
            done += n;
            options.Progress?.Report((done, total));
        }

        // The portal dat first: every Environment is read (and cached) there, so an unreadable one is reported once,
        // on itself, before the cells that use it look it up.
        var head = NewRun();
        head.CheckPortalHead();
        findings.AddRange(head.Findings);
        InBatches(portal.Entries(), 512, options.Parallelism, (entry, run) => run.CheckPortalEntry(entry.Id), NewRun, findings, Step);
        var tail = NewRun();
        tail.CheckCreatures();
        findings.AddRange(tail.Findings);

        // Then the cell dat, a landblock's records at a time (its EnvCells' portals are checked against each other).
        InBatches(LandblockGroups(cell), 256, options.Parallelism, (group, run) => run.CheckLandblock(group), NewRun, findings, n => Step(n));
        options.Progress?.Report((total, total));
        return [.. findings.OrderBy(f => f.RecordId).ThenBy(f => f.Kind)];
    }

    /// <summary>
    /// <paramref name="work"/> on every item, a batch at a time in parallel, each item with its own <see cref="Run"/>;
    /// the findings are appended in item order, so the report does not depend on the threads.
    /// </summary>
    private static void InBatches<T>(IEnumerable<T> items, int batch, int parallelism, Action<T, Run> work, Func<Run> newRun, List<WorldFinding> into, Action<int> progressed)
    {
        var options = new ParallelOptions { MaxDegreeOfParallelism = parallelism > 0 ? parallelism : System.Environment.ProcessorCount };
        var pending = new List<T>(batch);
        var runs = new Run[batch];
        using var e = items.GetEnumerator();
        bool more = true;
        while (more)
        {
            pending.Clear();
            while (pending.Count < batch && (more = e.MoveNext())) pending.Add(e.Current);
            if (pending.Count == 0) return;
            Parallel.For(0, pending.Count, options, i =>
            {
                runs[i] = newRun();
                work(pending[i], runs[i]);
            });
            int records = 0;
            for (int i = 0; i < pending.Count; i++)
            {
                into.AddRange(runs[i].Findings);
                records += runs[i].Records;
            }
            progressed(records);
        }
    }

    /// <summary>The cell dat's entries grouped by landblock (0xXXYY……), in id order; the iteration record is left out.</summary>
    private static IEnumerable<List<DatEntry>> LandblockGroups(DatFile cell)
    {
        var group = new List<DatEntry>();
        foreach (var entry in cell.Entries())
        {
            if (entry.Id == DatIteration.RecordId) continue;
            if (group.Count > 0 && (entry.Id & 0xFFFF0000) != (group[0].Id & 0xFFFF0000))
            {
                yield return group;
                group = [];
            }
            group.Add(entry);
        }
        if (group.Count > 0) yield return group;
    }

    /// <summary>One piece of the check: its findings, and the portal dat's Environments shared by every piece.</summary>
    private sealed class Run(DatFile cell, DatFile portal, DatFile? highres, WorldCheckOptions options, ConcurrentDictionary<uint, EnvironmentRecord?> environments, Region? region)
    {
        public List<WorldFinding> Findings { get; } = [];

        /// <summary>Records this piece visited (for progress).</summary>
        public int Records { get; private set; }

        private void Add(uint id, FindingKind kind, string message) => Findings.Add(new WorldFinding(id, kind, message));

        private T? Read<T>(DatFile dat, uint id)
            where T : class, IDatRecord<T>
        {
            try
            {
                return dat.ReadRecord<T>(id);
            }
            catch (DatFormatException e)
            {
                Add(id, FindingKind.Unreadable, e.Message);
                return null;
            }
        }

        /// <summary>An id that must name a record of prefix <paramref name="prefix"/> (0x08 Surface, …) in the portal dat.</summary>
        private void Expect(uint owner, uint id, uint prefix, string what)
        {
            if (id >> 24 != prefix) Add(owner, FindingKind.DanglingId, $"{what} 0x{id:X8} is not a 0x{prefix:X2}…… id");
            else if (!portal.Contains(id) && !(prefix is 0x06 or 0x07 && highres?.Contains(id) == true))
                Add(owner, FindingKind.DanglingId, $"{what} 0x{id:X8} is not in the dats");
        }

        /// <summary>A model: a GfxObj (0x01) or Setup (0x02) in the portal dat.</summary>
        private void ExpectModel(uint owner, uint id, string what)
        {
            if (id >> 24 is not (0x01 or 0x02)) Add(owner, FindingKind.DanglingId, $"{what} 0x{id:X8} is neither a GfxObj (0x01……) nor a Setup (0x02……)");
            else if (!portal.Contains(id)) Add(owner, FindingKind.DanglingId, $"{what} 0x{id:X8} is not in the dats");
        }

        private void CheckFrame(uint owner, Frame f, string what)
        {
            var o = f.Origin;
            var q = f.Orientation;
            if (!float.IsFinite(o.X + o.Y + o.Z)) Add(owner, FindingKind.BadFrame, $"{what} has a non-finite origin {o}");
            else if (!float.IsFinite(q.X + q.Y + q.Z + q.W)) Add(owner, FindingKind.BadFrame, $"{what} has a non-finite rotation {q}");
            else if (q.LengthSquared() < 1e-6f) Add(owner, FindingKind.BadFrame, $"{what} has a zero-length rotation {q}");
        }

        private void CheckTree(uint owner, BspNode? root, BspTreeKind kind, string what)
        {
            if (root == null) return;
            if (root.IsLeaf) Add(owner, FindingKind.LeafBspRoot, $"{what}'s {kind} BSP has a leaf at its root");
            if (kind != BspTreeKind.Physics) return;
            int single = 0;
            var stack = new Stack<BspNode>();
            stack.Push(root);
            while (stack.Count > 0)
            {
                var n = stack.Pop();
                if (n.IsLeaf) continue;
                if ((n.PositiveChild == null) != (n.NegativeChild == null)) single++;
                if (n.PositiveChild != null) stack.Push(n.PositiveChild);
                if (n.NegativeChild != null) stack.Push(n.NegativeChild);
            }
            if (single > 0) Add(owner, FindingKind.PhysicsBspOneChild, $"{what}'s physics BSP has {single} internal node(s) with one child");
        }

        // ------------------------------------------------------------ portal dat

        public void CheckPortalHead()
        {
            if (!portal.Contains(Region.DefaultId)) Add(Region.DefaultId, FindingKind.Region, "the portal dat has no Region (the height table and scene tables live there)");
        }

        public void CheckPortalEntry(uint id)
        {
            Records++;
            switch (DatRecordTypes.Classify(DatKind.Portal, id))
            {
                case DatRecordType.GfxObj when Read<GfxObj>(portal, id) is { } g: GfxObj(g); break;
                case DatRecordType.Setup when Read<Setup>(portal, id) is { } s: Setup(s); break;
                case DatRecordType.Environment when Environment(id) is { } e: EnvironmentTrees(e); break;
                case DatRecordType.Surface when Read<Surface>(portal, id) is { } s: Surface(s); break;
                case DatRecordType.SurfaceTexture when Read<SurfaceTexture>(portal, id) is { } t:
                    foreach (var r in t.RenderSurfaceIds) Expect(id, r, r >> 24 == 0x07 ? 0x07u : 0x06u, "render surface");
                    break;
                case DatRecordType.RenderSurface when Read<RenderSurface>(portal, id) is { } r:
                    if (r.DefaultPaletteId is uint palette) Expect(id, palette, 0x04, "default palette");
                    break;
                case DatRecordType.Scene when Read<Scene>(portal, id) is { } sc: Scene(sc); break;
                case DatRecordType.Region when Read<Region>(portal, id) is { } rg: RegionTables(rg); break;
            }
        }

        public void CheckCreatures()
        {
            foreach (uint creature in options.CreatureSetups)
            {
                if (!portal.Contains(creature)) Add(creature, FindingKind.CreatureWithoutParts, "the creature Setup is not in the portal dat");
                else if (Read<Setup>(portal, creature) is { Parts.Count: 0 }) Add(creature, FindingKind.CreatureWithoutParts, "a Setup used as a creature has no parts: readers build its body and cell placement from them");
            }
        }

        private EnvironmentRecord? Environment(uint id)
        {
            if (environments.TryGetValue(id, out var e)) return e;
            return environments.GetOrAdd(id, portal.Contains(id) ? Read<EnvironmentRecord>(portal, id) : null);
        }

        private void GfxObj(GfxObj g)
        {
            foreach (var s in g.Surfaces) Expect(g.Id, s, 0x08, "surface");
            CheckTree(g.Id, g.PhysicsBsp, BspTreeKind.Physics, "the GfxObj");
            CheckTree(g.Id, g.DrawingBsp, BspTreeKind.Drawing, "the GfxObj");
            if ((g.Flags & Lintel.Dat.Records.GfxObj.FlagHasDidDegrade) != 0 && g.DidDegrade != 0) Expect(g.Id, g.DidDegrade, 0x11, "degrade info");
        }

        private void Setup(Setup s)
        {
            foreach (var p in s.Parts) Expect(s.Id, p, 0x01, "part");
            for (int i = 0; i < s.ParentIndices.Count; i++)
                if (s.ParentIndices[i] != 0xFFFFFFFF && s.ParentIndices[i] >= s.Parts.Count) Add(s.Id, FindingKind.DanglingId, $"part {i}'s parent index {s.ParentIndices[i]} is not a part");
            foreach (var pf in s.PlacementFrames)
                for (int i = 0; i < pf.AnimationFrame.Frames.Count; i++) CheckFrame(s.Id, pf.AnimationFrame.Frames[i], $"placement 0x{pf.Placement:X} part {i}");
            foreach (var l in s.HoldingLocations) CheckFrame(s.Id, l.Frame, $"holding location {l.Key}");
            foreach (var (value, prefix, what) in new[] { (s.DefaultAnimation, 0x03u, "default animation"), (s.DefaultScript, 0x33u, "default script"), (s.DefaultMotionTable, 0x09u, "default motion table"), (s.DefaultSoundTable, 0x20u, "default sound table"), (s.DefaultScriptTable, 0x34u, "default script table") })
                if (value != 0) Expect(s.Id, value, prefix, what);
        }

        private void EnvironmentTrees(EnvironmentRecord e)
        {
            foreach (var cs in e.CellStructs)
            {
                string what = $"cell structure {cs.Id}";
                CheckTree(e.Id, cs.CellBsp, BspTreeKind.Cell, what);
                CheckTree(e.Id, cs.PhysicsBsp, BspTreeKind.Physics, what);
                CheckTree(e.Id, cs.DrawingBsp, BspTreeKind.Drawing, what);
                foreach (var pid in cs.PortalPolygonIds)
                    if (cs.FindPolygon(pid) == null) Add(e.Id, FindingKind.DanglingId, $"{what}: portal polygon {pid} is not one of its polygons");
            }
        }

        private void Surface(Surface s)
        {
            if (s.HasTexture) Expect(s.Id, s.OrigTextureId, 0x05, "texture");
            if (s.OrigPaletteId != 0) Expect(s.Id, s.OrigPaletteId, 0x04, "palette");
        }

        private void Scene(Scene s)
        {
            for (int k = 0; k < s.Objects.Count; k++)
            {
                var o = s.Objects[k];
                CheckFrame(s.Id, o.BaseLoc, $"object {k}'s base frame");
                if (o.WeenieObj == 0 && o.ObjectId != 0) ExpectModel(s.Id, o.ObjectId, $"object {k}");
            }
        }

        private void RegionTables(Region r)
        {
            int sceneTypes = r.Scene?.SceneTypes.Count ?? 0;
            for (int t = 0; t < r.Terrain.TerrainTypes.Count; t++)
            {
                var types = r.Terrain.TerrainTypes[t].SceneTypes;
                for (int slot = 0; slot < types.Count; slot++)
                    if (types[slot] >= sceneTypes) Add(r.Id, FindingKind.Region, $"terrain type {t} scene slot {slot} names scene type {types[slot]}, but the scene table has {sceneTypes}");
            }
            if (r.Scene != null)
                for (int i = 0; i < r.Scene.SceneTypes.Count; i++)
                    foreach (var scene in r.Scene.SceneTypes[i].Scenes) Expect(r.Id, scene, 0x12, $"scene type {i}'s scene");
            var merge = r.Terrain.LandSurfaces.TexMerge;
            foreach (var m in merge.CornerTerrainMaps.Concat(merge.SideTerrainMaps)) Expect(r.Id, m.TextureId, 0x05, $"terrain alpha map {m.TCode}'s texture");
            foreach (var m in merge.RoadMaps) Expect(r.Id, m.TextureId, 0x05, $"road map {m.RCode}'s texture");
            foreach (var d in merge.TerrainDescs)
            {
                Expect(r.Id, d.TerrainTex.TextureId, 0x05, $"terrain type {d.TerrainType}'s texture");
                if (d.TerrainTex.DetailTextureId != 0) Expect(r.Id, d.TerrainTex.DetailTextureId, 0x05, $"terrain type {d.TerrainType}'s detail texture");
            }
            var days = r.Sky?.DayGroups ?? [];
            for (int g = 0; g < days.Count; g++)
            {
                for (int k = 0; k < days[g].SkyObjects.Count; k++)
                    if (days[g].SkyObjects[k].DefaultGfxObjId is uint gfx and not 0) Expect(r.Id, gfx, 0x01, $"day group {g}'s sky object {k}");
                foreach (var time in days[g].SkyTimes)
                    foreach (var x in time.SkyObjectReplaces)
                        if (x.GfxObjId != 0) Expect(r.Id, x.GfxObjId, 0x01, $"day group {g}'s sky object {x.ObjectIndex} at {time.Begin:0.###} of the day");
            }
        }

        // ------------------------------------------------------------ cell dat

        /// <summary>One landblock's records (LandBlock, LandBlockInfo, EnvCells), then its EnvCells' portals and stab lists against each other.</summary>
        public void CheckLandblock(List<DatEntry> records)
        {
            var cells = new Dictionary<uint, DatEnvCell>();
            LandBlock? block = null;
            LandBlockInfo? info = null;
            bool hasInfo = false;
            int envCells = 0;
            foreach (var entry in records)
            {
                uint id = entry.Id;
                Records++;
                switch (DatRecordTypes.Classify(DatKind.Cell, id))
                {
                    case DatRecordType.EnvCell:
                        envCells++;
                        if (Read<DatEnvCell>(cell, id) is { } c)
                        {
                            cells[id] = c;
                            EnvCell(c);
                        }
                        break;
                    case DatRecordType.LandBlockInfo:
                        hasInfo = true;
                        if ((info = Read<LandBlockInfo>(cell, id)) != null) LandBlockInfo(info);
                        break;
                    case DatRecordType.LandBlock:
                        block = Read<LandBlock>(cell, id);
                        break;
                }
            }
            if (block != null)
            {
                if ((block.HasObjects != 0) != hasInfo)
                    Add(block.Id, FindingKind.HasObjects, hasInfo
                        ? "HasObjects is 0 but the landblock has a LandBlockInfo: readers that trust the flag never load its buildings and objects"
                        : $"HasObjects is {block.HasObjects} but the landblock has no LandBlockInfo");
                TerrainScenes(block);
            }
            if (info != null && info.NumCells != envCells)
                Add(info.Id, FindingKind.CellCount, $"NumCells is {info.NumCells} but the dat holds {envCells} EnvCells of the landblock: readers size and walk its cell list by the count");
            else if (!hasInfo && envCells > 0)
                Add(records[0].Id & 0xFFFF0000 | 0xFFFF, FindingKind.CellCount, $"the dat holds {envCells} EnvCells of the landblock but no LandBlockInfo counts them");
            Portals(cells);
        }

        /// <summary>
        /// Every terrain word's terrain type must be one the Region lists, and its scene slot one of that type's scene
        /// types: readers (retail <c>get_land_scenes</c>) index both lists, slot 0 included. One finding per problem and
        /// landblock, counting the vertices and naming the first.
        /// </summary>
        private void TerrainScenes(LandBlock block)
        {
            if (region == null) return;
            var types = region.Terrain.TerrainTypes;
            int badType = 0, empty = 0, pastList = 0, firstBadType = -1, firstEmpty = -1, firstPast = -1;
            int side = LandBlock.VerticesPerSide;
            for (int i = 0; i < block.Terrain.Length; i++)
            {
                ushort word = block.Terrain[i];
                int type = TerrainWord.Type(word), slot = TerrainWord.Scenery(word);
                if (type >= types.Count)
                {
                    if (badType++ == 0) firstBadType = i;
                }
                else if (types[type].SceneTypes.Count == 0)
                {
                    if (empty++ == 0) firstEmpty = i;
                }
                else if (slot >= types[type].SceneTypes.Count)
                {
                    if (pastList++ == 0) firstPast = i;
                }
            }
            string At(int i) => $"vertex ({i / side}, {i % side}), word 0x{block.Terrain[i]:X4}";
            if (badType > 0)
                Add(block.Id, FindingKind.TerrainScene, $"{badType} terrain word(s) name a terrain type the Region's {types.Count} do not include (first {At(firstBadType)})");
            if (empty > 0)
                Add(block.Id, FindingKind.TerrainScene, $"{empty} terrain word(s) of a terrain type whose scene list is empty (first {At(firstEmpty)}, terrain type {TerrainWord.Type(block.Terrain[firstEmpty])}): its scene slot indexes an empty list");
            if (pastList > 0)
                Add(block.Id, FindingKind.TerrainScene, $"{pastList} terrain word(s) carry a scene slot past their terrain type's list (first {At(firstPast)}, slot {TerrainWord.Scenery(block.Terrain[firstPast])} of terrain type {TerrainWord.Type(block.Terrain[firstPast])}, which lists {types[TerrainWord.Type(block.Terrain[firstPast])].SceneTypes.Count})");
        }

        private void EnvCell(DatEnvCell c)
        {
            CheckFrame(c.Id, c.Position, "the cell's position");
            var env = Environment(c.EnvironmentFullId);
            var cs = env?.FindCellStruct(c.CellStructure);
            if (env == null) Add(c.Id, FindingKind.CellStructure, $"Environment 0x{c.EnvironmentFullId:X8} is not in the dats");
            else if (cs == null) Add(c.Id, FindingKind.CellStructure, $"Environment 0x{c.EnvironmentFullId:X8} has no cell structure {c.CellStructure}");
            for (int i = 0; i < c.Surfaces.Length; i++)
                if (!portal.Contains(c.SurfaceFullId(i))) Add(c.Id, FindingKind.CellStructure, $"surface {i} (0x{c.SurfaceFullId(i):X8}) is not in the dats");
            if (cs != null)
            {
                foreach (var p in cs.Polygons)
                    if (p.PosSurface >= c.Surfaces.Length || (p.SidesType == Polygon.SidesClockwise && p.NegSurface >= c.Surfaces.Length))
                    {
                        Add(c.Id, FindingKind.CellStructure, $"polygon {p.Id} of cell structure {cs.Id} uses surface {Math.Max(p.PosSurface, p.NegSurface)}, but the cell lists {c.Surfaces.Length}");
                        break;
                    }
                for (int i = 0; i < c.Portals.Length; i++)
                    if (!cs.PortalPolygonIds.Contains(c.Portals[i].PolygonId)) Add(c.Id, FindingKind.CellStructure, $"portal {i} names polygon {c.Portals[i].PolygonId}, which is not in cell structure {cs.Id}'s portal list");
            }
            for (int i = 0; i < c.StaticObjects.Count; i++)
            {
                ExpectModel(c.Id, c.StaticObjects[i].Id, $"static object {i}");
                CheckFrame(c.Id, c.StaticObjects[i].Frame, $"static object {i}");
            }
        }

        private void LandBlockInfo(LandBlockInfo info)
        {
            for (int i = 0; i < info.Objects.Count; i++)
            {
                ExpectModel(info.Id, info.Objects[i].Id, $"object {i}");
                CheckFrame(info.Id, info.Objects[i].Frame, $"object {i}");
            }
            for (int b = 0; b < info.Buildings.Count; b++)
            {
                var building = info.Buildings[b];
                ExpectModel(info.Id, building.ModelId, $"building {b}");
                CheckFrame(info.Id, building.Frame, $"building {b}");
                for (int i = 0; i < building.Portals.Count; i++)
                {
                    var p = building.Portals[i];
                    uint inside = p.OtherCellFullId(info.Id);
                    if (!cell.Contains(inside)) Add(info.Id, FindingKind.MissingCell, $"building {b} door {i} leads to 0x{inside:X8}, which does not exist");
                    else if (Read<DatEnvCell>(cell, inside) is { } c && (p.OtherPortalId >= c.Portals.Length || !c.Portals[p.OtherPortalId].ExitsToOutside))
                        Add(info.Id, FindingKind.PortalMismatch, $"building {b} door {i} names portal {p.OtherPortalId} of 0x{inside:X8}, which is not an exit");
                    for (int k = 0; k < p.StabList.Count; k++)
                        if (!cell.Contains(p.StabFullId(info.Id, k))) StabAbsent(info.Id, $"building {b} door {i}'s stab list names 0x{p.StabFullId(info.Id, k):X8}");
                }
            }
        }

        private void StabAbsent(uint owner, string what)
        {
            if (options.Import) Add(owner, FindingKind.StabOutsideImport, $"{what}, which the import does not hold (kept from retail's list)");
            else Add(owner, FindingKind.StabMissing, $"{what}, which does not exist");
        }

        /// <summary>One landblock's EnvCells: portals resolve and agree both ways; stab lists name cells that exist.</summary>
        private void Portals(Dictionary<uint, DatEnvCell> cells)
        {
            foreach (var c in cells.Values)
            {
                foreach (var s in c.VisibleCells)
                {
                    uint other = CellDatIds.CellId(c.Id, s);
                    if (!cells.ContainsKey(other)) StabAbsent(c.Id, $"the stab list names 0x{other:X8}");
                }
                for (int i = 0; i < c.Portals.Length; i++)
                {
                    var p = c.Portals[i];
                    if (p.ExitsToOutside) continue;
                    uint otherId = CellDatIds.CellId(c.Id, p.OtherCellId);
                    if (!cells.TryGetValue(otherId, out var other))
                    {
                        Add(c.Id, FindingKind.MissingCell, $"portal {i} leads to 0x{otherId:X8}, which does not exist");
                        continue;
                    }
                    if (p.OtherPortalId >= other.Portals.Length)
                    {
                        Add(c.Id, FindingKind.PortalMismatch, $"portal {i} names portal {p.OtherPortalId} of 0x{otherId:X8}, which has {other.Portals.Length}");
                        continue;
                    }
                    var back = other.Portals[p.OtherPortalId];
                    if (CellDatIds.CellId(otherId, back.OtherCellId) != c.Id || back.OtherPortalId != i)
                        Add(c.Id, FindingKind.PortalMismatch, $"portal {i} leads to 0x{otherId:X8} portal {p.OtherPortalId}, which leads back to {(back.ExitsToOutside ? "the outside" : $"0x{CellDatIds.CellId(otherId, back.OtherCellId):X8}")} portal {back.OtherPortalId}");
                    else if (back.ExactMatch != p.ExactMatch)
                        Add(c.Id, FindingKind.PortalMismatch, $"portal {i} and its partner in 0x{otherId:X8} disagree on ExactMatch");
                    else if (SidesDisagree(c, p, other, back) is { } why)
                        Add(c.Id, FindingKind.PortalMismatch, $"portal {i} and its partner in 0x{otherId:X8} disagree on portal_side: {why}");
                }
            }
        }

        /// <summary>
        /// portal_side says on which side of its own polygon the neighbour lies. For the two polygons of one opening
        /// the flags must agree when the polygons face opposite ways and differ when they face the same way.
        /// </summary>
        private string? SidesDisagree(DatEnvCell a, CellPortal pa, DatEnvCell b, CellPortal pb)
        {
            if (Normal(a, pa.PolygonId) is not { } na || Normal(b, pb.PolygonId) is not { } nb) return null;
            float dot = Vector3.Dot(na, nb);
            if (MathF.Abs(dot) < 0.9f) return null; // not one opening's two faces: nothing to compare
            bool opposite = dot < 0;
            if ((pa.PortalSide == pb.PortalSide) == opposite) return null;
            return $"{pa.PortalSide} and {pb.PortalSide} for polygons that face {(opposite ? "opposite ways" : "the same way")}";
        }

        /// <summary>A cell's portal polygon normal in its landblock's frame, or null when its structure is missing.</summary>
        private Vector3? Normal(DatEnvCell c, ushort polygonId)
        {
            var cs = Environment(c.EnvironmentFullId)?.FindCellStruct(c.CellStructure);
            if (cs?.FindPolygon(polygonId) is not { } poly || poly.VertexIds.Length < 3) return null;
            var v = new Vector3[poly.VertexIds.Length];
            for (int i = 0; i < v.Length; i++)
            {
                if (cs.Vertices.Find(poly.VertexIds[i]) is not { } vertex) return null;
                v[i] = vertex.Position;
            }
            var q = c.Position.Orientation;
            if (!(q.LengthSquared() > 1e-6f)) return null;
            return Vector3.Transform(Plane.FromPolygon(v).Normal, Quaternion.Normalize(q));
        }
    }
}
