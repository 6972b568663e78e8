using System.Collections.Concurrent;
using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Caching;
using Lintel.World.Cells;
using Lintel.World.Scenery;
using Lintel.World.Terrain;
using DatEnvCell = Lintel.Dat.Records.EnvCell;
using DatGfxObj = Lintel.Dat.Records.GfxObj;

namespace Lintel.World.Sources;

/// <summary>
/// Builds landblocks from a folder holding client_cell_1.dat and client_portal.dat (retail or Lintel-written).
/// Geometry shared between landblocks (Environments' CellStructs, building shells, physics trees, model colliders,
/// each landblock's outdoor colliders, which its neighbours reuse) is built once and cached, from records parsed once
/// in <see cref="Records"/>; the cache entries and the records are charged to the budget of the <see cref="CellGraph"/>
/// that loads from this source, which evicts them when idle.
/// The Scenes and model footprints the landscape scenery is generated from are small (one per id the portal dat holds)
/// and kept for the source's life.
/// Thread-safe: the dats are memory-mapped read-only and the caches are concurrent.
/// </summary>
public sealed class DatWorldSource : IWorldSource, IScenerySource, IDisposable
{
    public const string CellDatName = "client_cell_1.dat";
    public const string PortalDatName = "client_portal.dat";

    private readonly PortalGeometry _geometry;
    private readonly SharedCache<ushort, OutdoorColliders> _outdoor = new();
    private readonly ConcurrentDictionary<uint, Scene?> _scenes = new();
    private readonly ConcurrentDictionary<uint, Sphere[]?> _withinBlock = new();
    private readonly float[] _heightTable;
    private long _outdoorBuilds;

    private DatWorldSource(string directory, DatFile cell, DatFile portal)
    {
        Directory = directory;
        Cell = cell;
        Portal = portal;
        if (!portal.Contains(Region.DefaultId))
            throw new WorldDataException($"{portal.Path}: no Region 0x{Region.DefaultId:X8}; the terrain height table lives there");
        Region = portal.ReadRecord<Region>(Region.DefaultId);
        _heightTable = Region.LandDefs.LandHeightTable;
        Records = new PortalRecords(portal);
        _geometry = new PortalGeometry(Records);
        SceneTables = new SceneTables(Region);
    }

    /// <summary>Opens the two dats in <paramref name="directory"/> (file names matched case-insensitively).</summary>
    public static DatWorldSource Open(string directory)
    {
        if (!System.IO.Directory.Exists(directory))
            throw new DirectoryNotFoundException($"{directory}: no such folder");
        string Find(string name) =>
            System.IO.Directory.EnumerateFiles(directory).FirstOrDefault(f => string.Equals(Path.GetFileName(f), name, StringComparison.OrdinalIgnoreCase))
            ?? throw new FileNotFoundException($"{directory}: no {name} (a world folder needs {CellDatName} and {PortalDatName})");
        var cellPath = Find(CellDatName);
        var portalPath = Find(PortalDatName);
        var cell = DatFile.Open(cellPath);
        try
        {
            var portal = DatFile.Open(portalPath);
            try
            {
                if (cell.Kind != DatKind.Cell) throw new WorldDataException($"{cellPath}: a cell dat (dataset type 2), found {cell.Kind}");
                if (portal.Kind != DatKind.Portal) throw new WorldDataException($"{portalPath}: a portal dat (dataset type 1), found {portal.Kind}");
                return new DatWorldSource(directory, cell, portal);
            }
            catch
            {
                portal.Dispose();
                throw;
            }
        }
        catch
        {
            cell.Dispose();
            throw;
        }
    }

    public string Directory { get; }

    /// <summary>Shared geometry entries cached now (built or faulted): structures, models, trees, colliders, outdoor colliders.</summary>
    public int CachedGeometryEntries => _geometry.Count + _outdoor.Count;

    /// <summary>How many times a landblock's outdoor colliders were built (once per landblock while they stay cached, however many neighbours use them).</summary>
    public long OutdoorColliderBuilds => Interlocked.Read(ref _outdoorBuilds);

    public DatFile Cell { get; }
    public DatFile Portal { get; }

    /// <summary>
    /// The portal dat's records, parsed once and shared: the physics geometry reads them here, and so should a renderer
    /// or anything else that draws this world, so that each is parsed once and counted in the budget of the
    /// <see cref="CellGraph"/> made over this source.
    /// </summary>
    public PortalRecords Records { get; }
    public Region Region { get; }

    /// <summary>The Region's scenery tables (terrain type → scene types → Scenes).</summary>
    public SceneTables SceneTables { get; }

    /// <summary>Landblock parts (0xXXYY) that have a LandBlock record, ascending.</summary>
    public IEnumerable<ushort> LandblockIds()
    {
        foreach (var e in Cell.Entries())
            if ((e.Id & 0xFFFF) == CellId.LandBlockPart && e.Id != DatIteration.RecordId) yield return (ushort)(e.Id >> 16);
    }

    /// <summary>
    /// Whether a landblock's EnvCells are numbered as retail numbers them, 0x0100 … 0x0100 + NumCells − 1, so an id of that
    /// range the dat lacks is a missing cell. An import keeps its cells' retail ids, a subset numbered past that range (its
    /// NumCells counts the cells it holds); then only the count can be compared.
    /// </summary>
    internal static bool NumberedFrom0100(int records, ushort highestCellPart, uint numCells) =>
        records == 0 || highestCellPart < CellId.FirstEnvCell + numCells;

    /// <summary>
    /// Builds the landblock 0xXXYY (null if the cell dat has no LandBlock for it). Its own LandBlock and
    /// LandBlockInfo records must be readable; anything else that cannot be built — an EnvCell (its record, frame or
    /// structure), a listed EnvCell that is absent, a static object or building whose model or frame is unusable, a
    /// neighbour whose outdoor objects cannot be read — is left out and listed in <see cref="Landblock.Faults"/>.
    /// </summary>
    public Landblock? LoadLandblock(ushort landblock)
    {
        var blockId = new CellId(((uint)landblock << 16) | CellId.LandBlockPart);
        if (!Cell.Contains(blockId)) return null;
        var terrain = LandblockTerrain.FromDat(Cell.ReadRecord<LandBlock>(blockId), _heightTable);
        var infoId = blockId.LandBlockInfoId;
        var info = Cell.Contains(infoId) ? Cell.ReadRecord<LandBlockInfo>(infoId) : null;
        var load = new LandblockLoad(blockId);

        // Every EnvCell the dat holds for this block, by id: real data has gaps in the numbering. Retail fetches an
        // EnvCell by id when something names it; one the info's count covers but no record holds (a world cut out of
        // a bigger one) is a cell nobody can reach, recorded as a fault, not a reason to lose the block.
        var envCells = new List<Cells.EnvCell>((int)Math.Min(info?.NumCells ?? 0, 0xFEFE));
        var colliders = new Dictionary<CellId, (List<StaticPart> Parts, List<StaticShape> Shapes)>();
        int records = 0;
        ushort highest = 0;
        foreach (var entry in Cell.Entries(blockId.WithCellPart(CellId.FirstEnvCell), blockId.WithCellPart(CellId.LastEnvCell)))
        {
            var id = new CellId(entry.Id);
            records++;
            highest = Math.Max(highest, id.CellPart);
            try
            {
                envCells.Add(BuildEnvCell(id, Cell.ParseRecord<DatEnvCell>(entry), colliders, load));
            }
            catch (Exception ex) when (ex is WorldDataException or DatFormatException)
            {
                load.Fault(LandblockFaultKind.UnusableCell, id, $"EnvCell {id} is unusable: {ex.Message}");
            }
        }
        if (info != null)
        {
            uint count = Math.Min(info.NumCells, (uint)(CellId.LastEnvCell - CellId.FirstEnvCell + 1));
            if (count < info.NumCells)
                load.Fault(LandblockFaultKind.MissingCell, infoId, $"landblock info {infoId} claims {info.NumCells} EnvCells; at most {count} ids exist");
            if (NumberedFrom0100(records, highest, count))
            {
                for (uint n = 0; n < count; n++)
                {
                    var id = blockId.WithCellPart((ushort)(CellId.FirstEnvCell + n));
                    if (!Cell.Contains(id))
                        load.Fault(LandblockFaultKind.MissingCell, id, $"landblock info {infoId} lists {info.NumCells} EnvCells but {id} is not in {Cell.Path}");
                }
            }
            else if (records < count)
                load.Fault(LandblockFaultKind.MissingCell, infoId, $"landblock info {infoId} lists {info.NumCells} EnvCells but {Cell.Path} holds {records} of its cells (numbered past 0x0100 + NumCells − 1, so which are missing is unknown)");
        }

        ShadowEnvCellStatics(envCells, colliders);
        foreach (var cell in envCells) cell.SetStaticColliders(colliders[cell.Id].Parts, colliders[cell.Id].Shapes);

        var buildings = new List<Building>();
        var buildingByCell = new Dictionary<int, Building>();
        if (info != null)
        {
            for (int i = 0; i < info.Buildings.Count; i++)
            {
                if (BuildBuilding(blockId, i, info.Buildings[i], load) is not { } b) continue;
                buildings.Add(b);
                buildingByCell.TryAdd(b.LandCell.CellPart, b); // retail CSortCell holds one building
            }
        }

        // The landblock's outdoor colliders, then its neighbours' that reach over the seams (retail shadows a
        // static object into every cell it overlaps, across a landblock's edge too).
        var own = _outdoor.GetOrBuild(landblock, _ => BuildOutdoor(blockId, terrain, info));
        load.Held.Add(own);
        var outdoor = own.Get($"landblock {blockId}")!;
        load.Faults.AddRange(outdoor.Faults);
        var parts = new List<StaticPart>(outdoor.Parts);
        var shapes = new List<StaticShape>(outdoor.Shapes);
        AddNeighbourColliders(blockId, parts, shapes, load);
        var partShadows = ShadowsByLandCell(parts, p => p.BoundingSphere);
        var shapeShadows = ShadowsByLandCell(shapes, s => s.BoundingSphere);

        var landCells = new LandCell[LandDefs.CellsPerBlock * LandDefs.CellsPerBlock];
        for (int cx = 0; cx < LandDefs.CellsPerBlock; cx++)
            for (int cy = 0; cy < LandDefs.CellsPerBlock; cy++)
            {
                var id = CellId.LandCell(blockId.LandblockX, blockId.LandblockY, cx, cy);
                var (first, second) = terrain.CellTriangles(cx, cy);
                int index = cx * LandDefs.CellsPerBlock + cy;
                landCells[index] = new LandCell(id, first, second, buildingByCell.GetValueOrDefault(id.CellPart), partShadows[index], shapeShadows[index], terrain.CellWater(cx, cy));
            }

        return new Landblock(landblock, terrain, landCells, envCells, buildings,
            [.. outdoor.Objects.Where(o => !o.IsScenery)], [.. outdoor.Objects.Where(o => o.IsScenery)], load.Faults)
        {
            Held = [.. load.Held],
            Consulted = [.. load.Consulted],
        };
    }

    /// <summary>
    /// A landblock's outdoor objects: the static objects its LandBlockInfo places, then the scenery generated from its
    /// terrain words (retail <c>init_static_objs</c> then <c>get_land_scenes</c>, after <c>init_buildings</c> has
    /// claimed the land cells under buildings). Frames are landblock-local.
    /// </summary>
    private StaticObject[] OutdoorObjects(LandblockTerrain? terrain, LandBlockInfo? info)
    {
        var objects = new List<StaticObject>(info?.Objects.Count ?? 0);
        if (info != null)
            foreach (var o in info.Objects) objects.Add(new StaticObject(o.Id, AFrame.FromDat(o.Frame)));
        if (terrain != null)
        {
            var scenery = new List<SceneryObject>();
            ulong buildingCells = info == null ? 0 : LandScenes.BuildingCells(info.Buildings.Select(b => b.Frame.Origin));
            LandScenes.GetLandScenes(terrain, SceneTables, buildingCells, this, scenery);
            foreach (var sc in scenery) objects.Add(new StaticObject(sc.ModelId, sc.Frame, sc.Scale, IsScenery: true));
        }
        return [.. objects];
    }

    Scene? IScenerySource.GetScene(uint sceneId)
    {
        if (_scenes.TryGetValue(sceneId, out var cached)) return cached;
        var scene = sceneId >> 24 == Scene.IdPrefix >> 24 && Portal.Contains(sceneId) ? Portal.ReadRecord<Scene>(sceneId) : null;
        return _scenes.GetOrAdd(sceneId, scene);
    }

    Sphere[]? IScenerySource.GetWithinBlockSpheres(uint modelId)
    {
        if (_withinBlock.TryGetValue(modelId, out var cached)) return cached;
        return _withinBlock.GetOrAdd(modelId, WithinBlockSpheres(modelId));
    }

    /// <summary>What <c>obj_within_block</c> tests for a model; null when it (or a part of it) is not in the portal dat.</summary>
    private Sphere[]? WithinBlockSpheres(uint modelId)
    {
        if (!Portal.Contains(modelId)) return null;
        switch (modelId >> 24)
        {
            case 0x01:
                return LandScenes.WithinBlockSpheres(Records.Get<DatGfxObj>(modelId));
            case 0x02:
                var setup = Records.Get<Setup>(modelId);
                bool hasBsp = false;
                foreach (uint part in setup.Parts)
                {
                    if (part >> 24 != 0x01 || !Portal.Contains(part)) return null;
                    hasBsp |= Records.Get<DatGfxObj>(part).PhysicsBsp != null;
                }
                return LandScenes.WithinBlockSpheres(setup, hasBsp);
            default:
                return null;
        }
    }

    /// <summary>The colliders of a landblock's outdoor objects in its own frame, built once and shared with its neighbours.</summary>
    private Built<OutdoorColliders> BuildOutdoor(CellId blockId, LandblockTerrain? terrain, LandBlockInfo? info)
    {
        Interlocked.Increment(ref _outdoorBuilds);
        var objects = OutdoorObjects(terrain, info);
        var placer = new LandblockLoad(blockId);
        var usable = new List<StaticObject>(objects.Length);
        var parts = new List<StaticPart>();
        var shapes = new List<StaticShape>();
        placer.Place(_geometry, $"landblock info {blockId.LandBlockInfoId}", blockId, objects, usable, parts, shapes);
        var built = new OutdoorColliders([.. usable], [.. parts], [.. shapes], [.. placer.Faults]);
        long bytes = 96 + MemoryEstimate.Array(built.Objects.Length, 32) + MemoryEstimate.Array(built.Parts.Length, 8) + MemoryEstimate.Array(built.Shapes.Length, 8)
            + built.Parts.Length * 72L + built.Shapes.Length * 88L + built.Faults.Length * 256L;
        return new Built<OutdoorColliders>(built, bytes, [.. placer.Held]);
    }

    /// <summary>Reads a neighbour's LandBlock and LandBlockInfo for its outdoor colliders: its static objects and its scenery.</summary>
    private Built<OutdoorColliders> BuildNeighbourOutdoor(ushort landblock)
    {
        var blockId = new CellId(((uint)landblock << 16) | CellId.LandBlockPart);
        var infoId = blockId.LandBlockInfoId;
        var terrain = Cell.Contains(blockId) ? LandblockTerrain.FromDat(Cell.ReadRecord<LandBlock>(blockId), _heightTable) : null;
        return BuildOutdoor(blockId, terrain, Cell.Contains(infoId) ? Cell.ReadRecord<LandBlockInfo>(infoId) : null);
    }

    /// <summary>
    /// Retail shadows a static object into every cell it overlaps, across a landblock's edge too: the colliders of
    /// the eight neighbours' outdoor objects that reach over this block's square, re-expressed in its frame. Each
    /// neighbour's colliders are built once and cached; a neighbour that contributes is held while this block is.
    /// </summary>
    private void AddNeighbourColliders(CellId blockId, List<StaticPart> parts, List<StaticShape> shapes, LandblockLoad load)
    {
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int nx = blockId.LandblockX + dx, ny = blockId.LandblockY + dy;
                if ((dx == 0 && dy == 0) || nx is < 0 or > 0xFE || ny is < 0 or > 0xFE) continue;
                var neighbour = CellId.FromParts((byte)nx, (byte)ny, CellId.LandBlockPart);
                if (!Cell.Contains(neighbour)) continue;
                var entry = _outdoor.GetOrBuild(neighbour.Landblock, BuildNeighbourOutdoor);
                if (entry.Fault is { } fault)
                {
                    load.Consulted.Add(entry);
                    load.Fault(LandblockFaultKind.NeighbourObjects, neighbour, $"the outdoor objects of neighbour {neighbour} cannot be read, so those reaching over the seam are missing: {fault.Message}");
                    continue;
                }
                var theirs = entry.Value!;
                var shift = LandDefs.GetBlockOffset(blockId, neighbour); // a point of the neighbour in this block's frame is p + shift
                int before = parts.Count + shapes.Count;
                foreach (var p in theirs.Parts)
                    if (ReachesBlock(p.BoundingSphere, shift)) parts.Add(p with { Frame = p.Frame with { Origin = p.Frame.Origin + shift } });
                foreach (var s in theirs.Shapes)
                    if (ReachesBlock(s.BoundingSphere, shift)) shapes.Add(s with { Frame = s.Frame with { Origin = s.Frame.Origin + shift } });
                if (parts.Count + shapes.Count > before) load.Held.Add(entry); // its copies share its models' trees
                else load.Consulted.Add(entry);
            }
    }

    /// <summary>Does a sphere of a neighbour, moved by <paramref name="shift"/> into this block's frame, reach over its 192 m square?</summary>
    private static bool ReachesBlock(Sphere sphere, Vector3 shift)
    {
        var c = sphere.Center + shift;
        float dx = c.X - Math.Clamp(c.X, 0, LandDefs.BlockLength), dy = c.Y - Math.Clamp(c.Y, 0, LandDefs.BlockLength);
        return dx * dx + dy * dy <= sphere.Radius * sphere.Radius;
    }

    /// <summary>
    /// Retail shadows a static object into every cell it overlaps: each EnvCell's static colliders also go to
    /// the cells of its stab list that their bounding spheres reach into (a pillar by a doorway collides from the
    /// next room too). The cells share the loader's lists until the landblock is published.
    /// </summary>
    private static void ShadowEnvCellStatics(List<Cells.EnvCell> cells, Dictionary<CellId, (List<StaticPart> Parts, List<StaticShape> Shapes)> colliders)
    {
        var byId = new Dictionary<CellId, Cells.EnvCell>(cells.Count);
        foreach (var c in cells) byId[c.Id] = c;
        foreach (var owner in cells)
        {
            var (parts, shapes) = colliders[owner.Id];
            int ownParts = parts.Count, ownShapes = shapes.Count; // only the owner's own, not what others shadowed in
            if (ownParts == 0 && ownShapes == 0) continue;
            foreach (var id in owner.StabList)
            {
                if (!byId.TryGetValue(id, out var other)) continue;
                var target = colliders[id];
                for (int i = 0; i < ownParts; i++)
                    if (other.SphereIntersectsCell(parts[i].BoundingSphere) != BoundingType.Outside) target.Parts.Add(parts[i]);
                for (int i = 0; i < ownShapes; i++)
                    if (other.SphereIntersectsCell(shapes[i].BoundingSphere) != BoundingType.Outside) target.Shapes.Add(shapes[i]);
            }
        }
    }

    /// <summary>An EnvCell from its record; throws when the cell cannot be built (its static objects that cannot are dropped instead).</summary>
    private Cells.EnvCell BuildEnvCell(CellId id, DatEnvCell rec, Dictionary<CellId, (List<StaticPart> Parts, List<StaticShape> Shapes)> colliders, LandblockLoad load)
    {
        uint envId = rec.EnvironmentFullId;
        var frame = AFrame.FromDat(rec.Position);
        if (!SetupRest.IsUsable(frame))
            throw new WorldDataException($"its frame {frame.Origin} {frame.Orientation} is non-finite or has a zero rotation");
        var structureEntry = _geometry.Environment(envId);
        var structure = structureEntry.Get($"its Environment 0x{envId:X8}")!.Get(rec.CellStructure);
        var portals = new EnvCellPortal[rec.Portals.Length];
        for (int i = 0; i < portals.Length; i++)
        {
            var p = rec.Portals[i];
            int polygonIndex = -1;
            for (int k = 0; k < structure.PortalPolygons.Count; k++)
                if (structure.PortalPolygons[k].PolygonId == p.PolygonId) polygonIndex = k;
            if (polygonIndex < 0)
                throw new WorldDataException($"portal {i} names polygon {p.PolygonId}, which is not in the portal list of Environment 0x{envId:X8} structure {rec.CellStructure}");
            var other = p.ExitsToOutside ? CellId.None : id.WithCellPart(p.OtherCellId);
            portals[i] = new EnvCellPortal(other, p.OtherPortalId, polygonIndex, p.ExactMatch, p.PortalSide, (ushort)p.Flags);
        }
        var stabs = new CellId[rec.VisibleCells.Length];
        for (int i = 0; i < stabs.Length; i++) stabs[i] = id.WithCellPart(rec.VisibleCells[i]);
        var statics = new StaticObject[rec.StaticObjects.Count];
        for (int i = 0; i < statics.Length; i++) statics[i] = new StaticObject(rec.StaticObjects[i].Id, AFrame.FromDat(rec.StaticObjects[i].Frame));
        var surfaces = new uint[rec.Surfaces.Length];
        for (int i = 0; i < surfaces.Length; i++) surfaces[i] = rec.SurfaceFullId(i);
        var usable = new List<StaticObject>(statics.Length);
        var parts = new List<StaticPart>();
        var shapes = new List<StaticShape>();
        load.Place(_geometry, $"EnvCell {id}", id, statics, usable, parts, shapes);
        load.Held.Add(structureEntry);
        colliders[id] = (parts, shapes);
        // Its colliders are set once the landblock's cells have shadowed their statics into each other (SetStaticColliders).
        return new Cells.EnvCell(id, frame, stabs, rec.SeenOutside, structure, portals, usable.Count == statics.Length ? statics : [.. usable], surfaces, envId);
    }

    /// <summary>
    /// Each land cell's share of the landblock's static colliders (parts or shapes): every one whose bounding
    /// sphere (<paramref name="bound"/>, in the landblock's frame) reaches over the cell's 24 m square.
    /// </summary>
    private static List<T>?[] ShadowsByLandCell<T>(List<T> colliders, Func<T, Sphere> bound)
    {
        var byCell = new List<T>?[LandDefs.CellsPerBlock * LandDefs.CellsPerBlock];
        foreach (var collider in colliders)
        {
            var (c, r) = bound(collider);
            for (int cx = 0; cx < LandDefs.CellsPerBlock; cx++)
                for (int cy = 0; cy < LandDefs.CellsPerBlock; cy++)
                {
                    float x0 = cx * LandDefs.CellLength, y0 = cy * LandDefs.CellLength;
                    float dx = c.X - Math.Clamp(c.X, x0, x0 + LandDefs.CellLength), dy = c.Y - Math.Clamp(c.Y, y0, y0 + LandDefs.CellLength);
                    if (dx * dx + dy * dy > r * r) continue;
                    (byCell[cx * LandDefs.CellsPerBlock + cy] ??= []).Add(collider);
                }
        }
        return byCell;
    }

    /// <summary>A building of the LandBlockInfo, or null (and a fault) when its model or frame is unusable.</summary>
    private Building? BuildBuilding(CellId blockId, int index, BuildInfo info, LandblockLoad load)
    {
        var frame = AFrame.FromDat(info.Frame);
        string what = $"landblock {blockId}: building {index} (0x{info.ModelId:X8})";
        if (!SetupRest.IsUsable(frame))
        {
            load.Fault(LandblockFaultKind.DroppedBuilding, blockId, $"{what} has a non-finite or zero-rotation frame {frame.Origin} {frame.Orientation}");
            return null;
        }
        frame = frame with { Orientation = Quaternion.Normalize(frame.Orientation) };
        var entry = _geometry.BuildingModel(info.ModelId);
        if (entry.Fault is { } fault)
        {
            load.Fault(LandblockFaultKind.DroppedBuilding, blockId, $"{what} is left out: {fault.Message}");
            return null;
        }
        load.Held.Add(entry);
        var portals = new Cells.BuildingPortal[info.Portals.Count];
        for (int i = 0; i < portals.Length; i++)
        {
            var p = info.Portals[i];
            var stabs = new CellId[p.StabList.Count];
            for (int k = 0; k < stabs.Length; k++) stabs[k] = blockId.WithCellPart(p.StabList[k]);
            portals[i] = new Cells.BuildingPortal(blockId.WithCellPart(p.OtherCellId), p.OtherPortalId, stabs, p.ExactMatch, p.PortalSide, (ushort)p.Flags);
        }
        var landCell = LandDefs.GetOutsideCellId(blockId, frame.Origin);
        return new Building(index, info.ModelId, frame, entry.Value!, portals, landCell, info.NumLeaves);
    }

    public void Dispose()
    {
        Cell.Dispose();
        Portal.Dispose();
    }
}
