using System.Collections.Concurrent;
using System.Numerics;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Bsp;
using Lintel.World.Cells;
using Lintel.World.Scenery;
using Lintel.World.Terrain;
using DatEnvCell = Lintel.Dat.Records.EnvCell;
using DatGfxObj = Lintel.Dat.Records.GfxObj;

namespace Lintel.World.Sources;

/// <summary>
/// Builds landblocks from a folder holding client_cell_1.dat and client_portal.dat (retail or Lintel-written).
/// Geometry shared between cells (Environments' CellStructs, building shells) is built once and cached, and so are
/// the Scenes and model footprints the landscape scenery is generated from.
/// Thread-safe: the dats are memory-mapped read-only and the caches are concurrent.
/// </summary>
public sealed class DatWorldSource : IWorldSource, IScenerySource, IDisposable
{
    public const string CellDatName = "client_cell_1.dat";
    public const string PortalDatName = "client_portal.dat";

    private readonly ConcurrentDictionary<(uint Env, uint Struct), CellStructure> _structures = new();
    private readonly ConcurrentDictionary<uint, BuildingModel> _models = new();
    private readonly ConcurrentDictionary<uint, PhysicsBsp?> _partBsps = new();
    private readonly ConcurrentDictionary<uint, ModelColliders> _colliderTemplates = new();
    private readonly ConcurrentDictionary<uint, Scene?> _scenes = new();
    private readonly ConcurrentDictionary<uint, Sphere[]?> _withinBlock = new();
    private readonly float[] _heightTable;

    private DatWorldSource(string directory, DatFile cell, DatFile portal)
    {
        Directory = directory;
        Cell = cell;
        Portal = portal;
        if (!portal.Contains(Region.DefaultId))
            throw new WorldDataException($"{portal.Path}: no Region 0x{Region.DefaultId:X8}; the terrain height table lives there");
        Region = portal.ReadRecord<Region>(Region.DefaultId);
        _heightTable = Region.LandDefs.LandHeightTable;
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
    public DatFile Cell { get; }
    public DatFile Portal { get; }
    public Region Region { get; }

    /// <summary>The Region's scenery tables (terrain type → scene types → Scenes).</summary>
    public SceneTables SceneTables { get; }

    /// <summary>Landblock parts (0xXXYY) that have a LandBlock record, ascending.</summary>
    public IEnumerable<ushort> LandblockIds()
    {
        foreach (var e in Cell.Entries())
            if ((e.Id & 0xFFFF) == CellId.LandBlockPart && e.Id != DatIteration.RecordId) yield return (ushort)(e.Id >> 16);
    }

    public Landblock? LoadLandblock(ushort landblock)
    {
        var blockId = new CellId(((uint)landblock << 16) | CellId.LandBlockPart);
        if (!Cell.Contains(blockId)) return null;
        var terrain = LandblockTerrain.FromDat(Cell.ReadRecord<LandBlock>(blockId), _heightTable);
        var infoId = blockId.LandBlockInfoId;
        var info = Cell.Contains(infoId) ? Cell.ReadRecord<LandBlockInfo>(infoId) : null;

        // Every EnvCell the dat holds for this block, by id: real data has gaps in the numbering.
        var envCells = new List<Cells.EnvCell>((int)Math.Min(info?.NumCells ?? 0, 0xFEFE));
        var colliders = new Dictionary<CellId, (List<StaticPart> Parts, List<StaticShape> Shapes)>();
        foreach (var entry in Cell.Entries(blockId.WithCellPart(CellId.FirstEnvCell), blockId.WithCellPart(CellId.LastEnvCell)))
        {
            var id = new CellId(entry.Id);
            envCells.Add(BuildEnvCell(id, Cell.ParseRecord<DatEnvCell>(entry), colliders));
        }

        ShadowEnvCellStatics(envCells, colliders);

        var buildings = new List<Building>();
        var buildingByCell = new Dictionary<int, Building>();
        if (info != null)
        {
            for (int i = 0; i < info.Buildings.Count; i++)
            {
                var b = BuildBuilding(blockId, i, info.Buildings[i]);
                buildings.Add(b);
                buildingByCell.TryAdd(b.LandCell.CellPart, b); // retail CSortCell holds one building
            }
        }

        var outdoor = OutdoorObjects(blockId, terrain, info);
        var (parts, shapes) = Colliders($"landblock {blockId}", outdoor);
        AddNeighbourColliders(blockId, parts, shapes);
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

        return new Landblock(landblock, terrain, landCells, envCells, buildings, [.. outdoor.Where(o => !o.IsScenery)], [.. outdoor.Where(o => o.IsScenery)]);
    }

    /// <summary>
    /// A landblock's outdoor objects: the static objects its LandBlockInfo places, then the scenery generated from its
    /// terrain words (retail <c>init_static_objs</c> then <c>get_land_scenes</c>, after <c>init_buildings</c> has
    /// claimed the land cells under buildings). Frames are landblock-local.
    /// </summary>
    private StaticObject[] OutdoorObjects(CellId blockId, LandblockTerrain terrain, LandBlockInfo? info)
    {
        ArgumentNullException.ThrowIfNull(terrain);
        var objects = new List<StaticObject>(info?.Objects.Count ?? 0);
        if (info != null)
            foreach (var o in info.Objects) objects.Add(new StaticObject(o.Id, AFrame.FromDat(o.Frame)));
        var scenery = new List<SceneryObject>();
        ulong buildingCells = info == null ? 0 : LandScenes.BuildingCells(info.Buildings.Select(b => b.Frame.Origin));
        LandScenes.GetLandScenes(terrain, SceneTables, buildingCells, this, scenery);
        foreach (var s in scenery) objects.Add(new StaticObject(s.ModelId, s.Frame, s.Scale, IsScenery: true));
        return [.. objects];
    }

    /// <summary>The outdoor objects of a landblock read from the dat (none when it has no LandBlock or LandBlockInfo).</summary>
    private StaticObject[] OutdoorObjects(CellId blockId)
    {
        var infoId = blockId.LandBlockInfoId;
        var info = Cell.Contains(infoId) ? Cell.ReadRecord<LandBlockInfo>(infoId) : null;
        if (!Cell.Contains(blockId))
            return info == null ? [] : [.. info.Objects.Select(o => new StaticObject(o.Id, AFrame.FromDat(o.Frame)))];
        return OutdoorObjects(blockId, LandblockTerrain.FromDat(Cell.ReadRecord<LandBlock>(blockId), _heightTable), info);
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
                return LandScenes.WithinBlockSpheres(Portal.ReadRecord<DatGfxObj>(modelId));
            case 0x02:
                var setup = Portal.ReadRecord<Setup>(modelId);
                bool hasBsp = false;
                foreach (uint part in setup.Parts)
                {
                    if (part >> 24 != 0x01 || !Portal.Contains(part)) return null;
                    hasBsp |= PartBsp(part, $"Setup 0x{modelId:X8}") != null;
                }
                return LandScenes.WithinBlockSpheres(setup, hasBsp);
            default:
                return null;
        }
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

    private Cells.EnvCell BuildEnvCell(CellId id, DatEnvCell rec, Dictionary<CellId, (List<StaticPart> Parts, List<StaticShape> Shapes)> colliders)
    {
        uint envId = rec.EnvironmentFullId;
        var structure = GetStructure(envId, rec.CellStructure, id);
        var portals = new EnvCellPortal[rec.Portals.Count];
        for (int i = 0; i < portals.Length; i++)
        {
            var p = rec.Portals[i];
            int polygonIndex = -1;
            for (int k = 0; k < structure.PortalPolygons.Count; k++)
                if (structure.PortalPolygons[k].PolygonId == p.PolygonId) polygonIndex = k;
            if (polygonIndex < 0)
                throw new WorldDataException($"EnvCell {id}: portal {i} names polygon {p.PolygonId}, which is not in the portal list of Environment 0x{envId:X8} structure {rec.CellStructure}");
            var other = p.ExitsToOutside ? CellId.None : id.WithCellPart(p.OtherCellId);
            portals[i] = new EnvCellPortal(other, p.OtherPortalId, polygonIndex, p.ExactMatch, p.PortalSide, (ushort)p.Flags);
        }
        var stabs = new CellId[rec.VisibleCells.Count];
        for (int i = 0; i < stabs.Length; i++) stabs[i] = id.WithCellPart(rec.VisibleCells[i]);
        var statics = new StaticObject[rec.StaticObjects.Count];
        for (int i = 0; i < statics.Length; i++) statics[i] = new StaticObject(rec.StaticObjects[i].Id, AFrame.FromDat(rec.StaticObjects[i].Frame));
        var surfaces = new uint[rec.Surfaces.Count];
        for (int i = 0; i < surfaces.Length; i++) surfaces[i] = rec.SurfaceFullId(i);
        var (parts, shapes) = Colliders($"EnvCell {id}", statics);
        colliders[id] = (parts, shapes);
        return new Cells.EnvCell(id, AFrame.FromDat(rec.Position), stabs, rec.SeenOutside, structure, portals, statics, surfaces, envId, parts, shapes);
    }

    /// <summary>
    /// Retail shadows a static object into every cell it overlaps, across a landblock's edge too: the colliders of
    /// the eight neighbours' outdoor objects, re-expressed in this block's frame (those that reach no cell of this
    /// block are dropped by <see cref="ShadowsByLandCell"/>).
    /// </summary>
    private void AddNeighbourColliders(CellId blockId, List<StaticPart> parts, List<StaticShape> shapes)
    {
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int nx = blockId.LandblockX + dx, ny = blockId.LandblockY + dy;
                if ((dx == 0 && dy == 0) || nx is < 0 or > 0xFE || ny is < 0 or > 0xFE) continue;
                var neighbour = CellId.FromParts((byte)nx, (byte)ny, CellId.LandBlockPart);
                var objects = OutdoorObjects(neighbour);
                if (objects.Length == 0) continue;
                var shift = LandDefs.GetBlockOffset(blockId, neighbour); // a point of the neighbour in this block's frame is p + shift
                for (int i = 0; i < objects.Length; i++) objects[i] = objects[i] with { Frame = objects[i].Frame with { Origin = objects[i].Frame.Origin + shift } };
                var (np, ns) = Colliders($"landblock {neighbour}", objects);
                parts.AddRange(np);
                shapes.AddRange(ns);
            }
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

    /// <summary>
    /// The colliders of static objects, placed (retail <c>CPhysicsObj::FindObjCollisions</c>'s choice). An object
    /// with a physics BSP collides by its parts: a GfxObj is one part at the object's frame; a Setup's parts stand
    /// at its resting placement (retail <c>SetPlacementFrame(0x65)</c>, else the default placement 0). A Setup with
    /// no part that has a physics BSP collides by its CylSpheres, else its Spheres, at the object's frame and scale
    /// (a dat's static objects carry no scale, so 1; generated scenery draws its own, which scales parts and their offsets).
    /// </summary>
    private (List<StaticPart> Parts, List<StaticShape> Shapes) Colliders(string owner, StaticObject[] statics)
    {
        var parts = new List<StaticPart>();
        var shapes = new List<StaticShape>();
        for (int i = 0; i < statics.Length; i++)
        {
            var o = statics[i];
            string who = o.IsScenery ? $"{owner} scenery" : owner;
            var f = o.Frame;
            if (!SetupRest.IsUsable(f))
                throw new WorldDataException($"{who}: static object {i} (0x{o.ModelId:X8}) has a non-finite or zero-length frame {f.Origin} {f.Orientation}");
            if (!(o.Scale > 0) || !float.IsFinite(o.Scale))
                throw new WorldDataException($"{who}: static object {i} (0x{o.ModelId:X8}) has scale {o.Scale}; it must be positive and finite");
            f = f with { Orientation = Quaternion.Normalize(f.Orientation) };
            var model = ColliderTemplates(o.ModelId, who, i);
            foreach (var t in model.Parts)
                parts.Add(new StaticPart(t.GfxObjId, t.Bsp, f.Combine(t.Frame with { Origin = t.Frame.Origin * o.Scale }), t.Scale * o.Scale, o.IsScenery));
            foreach (var t in model.Shapes)
                shapes.Add(t with { Frame = f, Scale = o.Scale, IsScenery = o.IsScenery });
        }
        return (parts, shapes);
    }

    /// <summary>A model's colliding parts, or else its collision shapes, in model space; read once per model id.</summary>
    private ModelColliders ColliderTemplates(uint modelId, string owner, int index)
    {
        if (_colliderTemplates.TryGetValue(modelId, out var cached)) return cached;
        if (!Portal.Contains(modelId))
            throw new WorldDataException($"{owner}: static object {index} names model 0x{modelId:X8}, which is not in {Portal.Path}");
        var parts = new List<StaticPart>();
        var shapes = new List<StaticShape>();
        switch (modelId >> 24)
        {
            case 0x01:
                if (PartBsp(modelId, owner) is { } bsp) parts.Add(new StaticPart(modelId, bsp, AFrame.Identity, 1));
                break;
            case 0x02:
                var setup = Portal.ReadRecord<Setup>(modelId);
                for (int k = 0; k < setup.Parts.Count; k++)
                {
                    if (PartBsp(setup.Parts[k], owner) is not { } partBsp) continue;
                    var (local, scale) = SetupRest.Part(setup, k, owner);
                    parts.Add(new StaticPart(setup.Parts[k], partBsp, local, scale));
                }
                if (parts.Count == 0) SetupShapes(setup, owner, shapes); // no physics BSP: the Setup's own shapes
                break;
            default:
                throw new WorldDataException($"{owner}: static object {index} names 0x{modelId:X8}, which is neither a GfxObj (0x01……) nor a Setup (0x02……)");
        }
        return _colliderTemplates.GetOrAdd(modelId, new ModelColliders([.. parts], [.. shapes]));
    }

    /// <summary>A Setup's CylSpheres if it has any, else its Spheres (retail <c>CPartArray::GetCylSphere</c> / <c>GetSphere</c>), unplaced.</summary>
    private static void SetupShapes(Setup setup, string owner, List<StaticShape> shapes)
    {
        if (setup.CylSpheres.Count > 0)
        {
            for (int k = 0; k < setup.CylSpheres.Count; k++)
            {
                var c = setup.CylSpheres[k];
                CheckShape(setup, owner, "cylsphere", k, c.Origin, c.Radius, c.Height);
                shapes.Add(new StaticShape(setup.Id, StaticShapeKind.CylSphere, c.Origin, c.Radius, c.Height, AFrame.Identity, 1));
            }
            return;
        }
        for (int k = 0; k < setup.Spheres.Count; k++)
        {
            var s = setup.Spheres[k];
            CheckShape(setup, owner, "sphere", k, s.Center, s.Radius, 0);
            shapes.Add(new StaticShape(setup.Id, StaticShapeKind.Sphere, s.Center, s.Radius, 0, AFrame.Identity, 1));
        }
    }

    private static void CheckShape(Setup setup, string owner, string what, int k, Vector3 center, float radius, float height)
    {
        if (!float.IsFinite(center.X + center.Y + center.Z) || !(radius >= 0) || !float.IsFinite(radius) || !(height >= 0) || !float.IsFinite(height))
            throw new WorldDataException($"{owner} Setup 0x{setup.Id:X8} {what} {k} has centre {center}, radius {radius} and height {height}; they must be finite, radius and height not negative");
    }

    /// <summary>What a model collides with: its parts' physics BSPs, or else (a Setup without any) its shapes.</summary>
    private sealed record ModelColliders(StaticPart[] Parts, StaticShape[] Shapes);

    private PhysicsBsp? PartBsp(uint gfxId, string owner)
    {
        if (_partBsps.TryGetValue(gfxId, out var cached)) return cached;
        if (gfxId >> 24 != 0x01) throw new WorldDataException($"{owner}: model part 0x{gfxId:X8} is not a GfxObj id (0x01……)");
        if (!Portal.Contains(gfxId)) throw new WorldDataException($"{owner}: model part 0x{gfxId:X8} is not in {Portal.Path}");
        var gfx = Portal.ReadRecord<DatGfxObj>(gfxId);
        return _partBsps.GetOrAdd(gfxId, BspOf(gfx));
    }

    /// <summary>A GfxObj's runtime collision tree, or null when it has none.</summary>
    private static PhysicsBsp? BspOf(DatGfxObj gfx) => gfx.PhysicsBsp != null ? PhysicsBsp.FromDat(gfx.PhysicsBsp, gfx.PhysicsPolygons, gfx.Vertices) : null;

    private CellStructure GetStructure(uint envId, uint structIndex, CellId forCell)
    {
        if (_structures.TryGetValue((envId, structIndex), out var cached)) return cached;
        if (!Portal.Contains(envId))
            throw new WorldDataException($"EnvCell {forCell}: Environment 0x{envId:X8} is not in {Portal.Path}");
        var env = Portal.ReadRecord<EnvironmentRecord>(envId);
        var cs = env.FindCellStruct(structIndex)
            ?? throw new WorldDataException($"EnvCell {forCell}: Environment 0x{envId:X8} has no cell structure {structIndex}");
        var portalPolygons = new PortalPolygon[cs.PortalPolygonIds.Count];
        for (int i = 0; i < portalPolygons.Length; i++)
        {
            ushort pid = cs.PortalPolygonIds[i];
            var poly = cs.FindPolygon(pid) ?? throw new WorldDataException($"Environment 0x{envId:X8} structure {structIndex}: portal polygon {pid} is not a polygon of the structure");
            portalPolygons[i] = new PortalPolygon(pid, Resolve(poly, cs.Vertices, envId));
        }
        var built = new CellStructure(envId, structIndex, CellBsp.FromDat(cs.CellBsp), PhysicsBsp.FromDat(cs.PhysicsBsp, cs.PhysicsPolygons, cs.Vertices), portalPolygons, cs);
        return _structures.GetOrAdd((envId, structIndex), built);
    }

    private static Vector3[] Resolve(Polygon polygon, VertexArray vertices, uint ownerId)
    {
        var result = new Vector3[polygon.VertexIds.Count];
        for (int i = 0; i < result.Length; i++)
        {
            var v = vertices.Find(polygon.VertexIds[i]) ?? throw new WorldDataException($"0x{ownerId:X8}: polygon {polygon.Id} names vertex {polygon.VertexIds[i]}, which does not exist");
            result[i] = v.Position;
        }
        return result;
    }

    private Building BuildBuilding(CellId blockId, int index, BuildInfo info)
    {
        var model = GetModel(info.ModelId, blockId);
        var frame = AFrame.FromDat(info.Frame);
        var portals = new Cells.BuildingPortal[info.Portals.Count];
        for (int i = 0; i < portals.Length; i++)
        {
            var p = info.Portals[i];
            var stabs = new CellId[p.StabList.Count];
            for (int k = 0; k < stabs.Length; k++) stabs[k] = blockId.WithCellPart(p.StabList[k]);
            portals[i] = new Cells.BuildingPortal(blockId.WithCellPart(p.OtherCellId), p.OtherPortalId, stabs, p.ExactMatch, p.PortalSide, (ushort)p.Flags);
        }
        var landCell = LandDefs.GetOutsideCellId(blockId, frame.Origin);
        return new Building(index, info.ModelId, frame, model, portals, landCell, info.NumLeaves);
    }

    private BuildingModel GetModel(uint modelId, CellId blockId)
    {
        if (_models.TryGetValue(modelId, out var cached)) return cached;
        uint gfxId = modelId;
        var partFrame = AFrame.Identity;
        float scale = 1;
        if (modelId >> 24 == 0x02)
        {
            if (!Portal.Contains(modelId)) throw new WorldDataException($"landblock {blockId}: building Setup 0x{modelId:X8} is not in {Portal.Path}");
            var setup = Portal.ReadRecord<Setup>(modelId);
            if (setup.Parts.Count == 0) throw new WorldDataException($"building Setup 0x{modelId:X8} has no parts");
            gfxId = setup.Parts[0];
            (partFrame, scale) = SetupRest.Part(setup, 0, $"landblock {blockId}: building"); // the shell, as any static part
        }
        if (!Portal.Contains(gfxId)) throw new WorldDataException($"landblock {blockId}: building model 0x{gfxId:X8} is not in {Portal.Path}");
        var gfx = Portal.ReadRecord<DatGfxObj>(gfxId);
        var bsp = _partBsps.GetOrAdd(gfxId, _ => BspOf(gfx)); // one tree per GfxObj, shared with static parts
        return _models.GetOrAdd(modelId, new BuildingModel(gfxId, bsp, gfx, partFrame, scale));
    }

    public void Dispose()
    {
        Cell.Dispose();
        Portal.Dispose();
    }
}
