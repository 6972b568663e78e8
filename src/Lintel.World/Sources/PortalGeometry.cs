using System.Numerics;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Bsp;
using Lintel.World.Caching;
using Lintel.World.Cells;
using DatGfxObj = Lintel.Dat.Records.GfxObj;

namespace Lintel.World.Sources;

/// <summary>What a model collides with: its parts' physics BSPs, or else (a Setup without any) its shapes, in model space.</summary>
internal sealed record ModelColliders(StaticPart[] Parts, StaticShape[] Shapes);

/// <summary>
/// The runtime structures of one Environment's CellStructs, built together from one read of the record (a dungeon's
/// rooms use many structures of one Environment); a structure that cannot be built keeps its reason.
/// </summary>
internal sealed class EnvironmentStructures(uint environmentId, Dictionary<uint, CellStructure> built, Dictionary<uint, string> faults)
{
    /// <summary>CellStruct <paramref name="index"/>, or a <see cref="WorldDataException"/> saying why there is none.</summary>
    public CellStructure Get(uint index) =>
        built.TryGetValue(index, out var s) ? s
        : throw new WorldDataException(faults.TryGetValue(index, out var why) ? why : $"Environment 0x{environmentId:X8} has no cell structure {index}");
}

/// <summary>
/// The geometry of a portal dat that landblocks share, each built once per id and kept as a resident of the graph's
/// budget: cell structures (retail <c>CCellStruct</c>, all of an Environment's at once), building shell models, the
/// physics tree of each GfxObj, and each model's colliders. A record that cannot be built is remembered as a fault
/// (its message names the record, not whoever asked), so it is read and rejected once. The records themselves come
/// from the source's <see cref="PortalRecords"/> (parsed once, shared with renderers); an entry that keeps a record
/// (a structure its CellStruct, a building model its GfxObj) holds the record's entry and does not count its bytes.
/// </summary>
internal sealed class PortalGeometry(PortalRecords records)
{
    private readonly DatFile portal = records.Portal;

    private readonly SharedCache<uint, EnvironmentStructures> _environments = new();
    private readonly SharedCache<uint, BuildingModel> _models = new();
    private readonly SharedCache<uint, PhysicsBsp> _partBsps = new();
    private readonly SharedCache<uint, ModelColliders> _colliders = new();

    /// <summary>Entries cached now (built or faulted), across all kinds.</summary>
    public int Count => _environments.Count + _models.Count + _partBsps.Count + _colliders.Count;

    /// <summary>The runtime structures of Environment <paramref name="envId"/> (a fault when the record is missing or unreadable).</summary>
    public Shared<EnvironmentStructures> Environment(uint envId) => _environments.GetOrBuild(envId, BuildEnvironment);

    /// <summary>A building's shell: a GfxObj, or part 0 of a Setup at its resting placement.</summary>
    public Shared<BuildingModel> BuildingModel(uint modelId) => _models.GetOrBuild(modelId, BuildModel);

    /// <summary>A static object's colliders in model space: its parts' physics BSPs, else its Setup's shapes.</summary>
    public Shared<ModelColliders> Colliders(uint modelId) => _colliders.GetOrBuild(modelId, BuildColliders);

    private Built<EnvironmentStructures> BuildEnvironment(uint envId)
    {
        if (!portal.Contains(envId))
            throw new WorldDataException($"Environment 0x{envId:X8} is not in {portal.Path}");
        var (env, record) = Read<EnvironmentRecord>(envId);
        var built = new Dictionary<uint, CellStructure>(env.CellStructs.Count);
        var faults = new Dictionary<uint, string>();
        long bytes = 96;
        foreach (var cs in env.CellStructs)
        {
            try
            {
                var structure = BuildStructure(envId, cs);
                if (built.TryAdd(cs.Id, structure)) bytes += structure.EstimatedBytes + 32;
            }
            catch (WorldDataException ex)
            {
                faults.TryAdd(cs.Id, ex.Message);
                bytes += SharedCache<uint, EnvironmentStructures>.FaultBytes;
            }
        }
        return new Built<EnvironmentStructures>(new EnvironmentStructures(envId, built, faults), bytes, [record]);
    }

    private static CellStructure BuildStructure(uint envId, CellStruct cs)
    {
        var portalPolygons = new PortalPolygon[cs.PortalPolygonIds.Length];
        for (int i = 0; i < portalPolygons.Length; i++)
        {
            ushort pid = cs.PortalPolygonIds[i];
            var poly = cs.FindPolygon(pid) ?? throw new WorldDataException($"Environment 0x{envId:X8} structure {cs.Id}: portal polygon {pid} is not a polygon of the structure");
            portalPolygons[i] = new PortalPolygon(pid, Resolve(poly, cs.Vertices, envId));
        }
        try
        {
            return new CellStructure(envId, cs.Id, CellBsp.FromDat(cs.CellBsp), PhysicsBsp.FromDat(cs.PhysicsBsp, cs.PhysicsPolygons, cs.Vertices), portalPolygons, cs);
        }
        catch (WorldDataException ex)
        {
            throw new WorldDataException($"Environment 0x{envId:X8} structure {cs.Id}: {ex.Message}", ex);
        }
    }

    private static Vector3[] Resolve(Polygon polygon, VertexArray vertices, uint ownerId)
    {
        var result = new Vector3[polygon.VertexIds.Length];
        for (int i = 0; i < result.Length; i++)
        {
            var v = vertices.Find(polygon.VertexIds[i]) ?? throw new WorldDataException($"0x{ownerId:X8}: polygon {polygon.Id} names vertex {polygon.VertexIds[i]}, which does not exist");
            result[i] = v.Position;
        }
        return result;
    }

    private Built<BuildingModel> BuildModel(uint modelId)
    {
        uint gfxId = modelId;
        var partFrame = AFrame.Identity;
        float scale = 1;
        if (modelId >> 24 == 0x02)
        {
            if (!portal.Contains(modelId)) throw new WorldDataException($"building Setup 0x{modelId:X8} is not in {portal.Path}");
            var setup = records.Get<Setup>(modelId);
            if (setup.Parts.Count == 0) throw new WorldDataException($"building Setup 0x{modelId:X8} has no parts");
            gfxId = setup.Parts[0];
            (partFrame, scale) = SetupRest.Part(setup, 0, "building"); // the shell, as any static part
        }
        if (gfxId >> 24 != 0x01) throw new WorldDataException($"building model 0x{gfxId:X8} is neither a GfxObj (0x01……) nor a Setup (0x02……)");
        if (!portal.Contains(gfxId)) throw new WorldDataException($"building model 0x{gfxId:X8} is not in {portal.Path}");
        var (gfx, record) = Read<DatGfxObj>(gfxId);
        var bsp = _partBsps.GetOrBuild(gfxId, _ => PartBsp(gfx)); // one tree per GfxObj, shared with static parts
        var model = new BuildingModel(gfxId, bsp.Get($"building model 0x{gfxId:X8}"), gfx, partFrame, scale);
        return new Built<BuildingModel>(model, model.EstimatedBytes, [bsp, record]);
    }

    /// <summary>
    /// Retail <c>CPhysicsObj::FindObjCollisions</c>'s choice for a static object: an object with a physics BSP
    /// collides by its parts (a GfxObj is one part; a Setup's parts stand at its resting placement, retail
    /// <c>SetPlacementFrame(0x65)</c>, else the default placement 0); a Setup with no part that has a physics BSP
    /// collides by its CylSpheres, else its Spheres.
    /// </summary>
    private Built<ModelColliders> BuildColliders(uint modelId)
    {
        if (modelId >> 24 is not (0x01 or 0x02))
            throw new WorldDataException($"model 0x{modelId:X8} is neither a GfxObj (0x01……) nor a Setup (0x02……)");
        if (!portal.Contains(modelId))
            throw new WorldDataException($"model 0x{modelId:X8} is not in {portal.Path}");
        var parts = new List<StaticPart>();
        var shapes = new List<StaticShape>();
        var deps = new List<Resident>();
        if (modelId >> 24 == 0x01)
        {
            if (Part(modelId, deps) is { } bsp) parts.Add(new StaticPart(modelId, bsp, AFrame.Identity, 1));
        }
        else
        {
            var setup = records.Get<Setup>(modelId);
            for (int k = 0; k < setup.Parts.Count; k++)
            {
                if (Part(setup.Parts[k], deps) is not { } partBsp) continue;
                var (local, scale) = SetupRest.Part(setup, k, "model");
                parts.Add(new StaticPart(setup.Parts[k], partBsp, local, scale));
            }
            if (parts.Count == 0) SetupShapes(setup, shapes); // no physics BSP: the Setup's own shapes
        }
        long bytes = 64 + MemoryEstimate.Array(parts.Count, 8) + MemoryEstimate.Array(shapes.Count, 8) + parts.Count * 72L + shapes.Count * 88L;
        return new Built<ModelColliders>(new ModelColliders([.. parts], [.. shapes]), bytes, [.. deps]);
    }

    /// <summary>The physics tree of model part <paramref name="gfxId"/> (null if it has none), noting its entry in <paramref name="deps"/>.</summary>
    private PhysicsBsp? Part(uint gfxId, List<Resident> deps)
    {
        if (gfxId >> 24 != 0x01) throw new WorldDataException($"model part 0x{gfxId:X8} is not a GfxObj id (0x01……)");
        var entry = _partBsps.GetOrBuild(gfxId, id =>
        {
            if (!portal.Contains(id)) throw new WorldDataException($"model part 0x{id:X8} is not in {portal.Path}");
            return PartBsp(records.Get<DatGfxObj>(id));
        });
        if (!deps.Contains(entry)) deps.Add(entry);
        return entry.Get($"model part 0x{gfxId:X8}");
    }

    /// <summary>A record and its cache entry (for an entry that keeps the record to hold).</summary>
    private (T Record, Resident Entry) Read<T>(uint id)
        where T : class, Lintel.Dat.Records.IDatRecord<T>
    {
        var entry = records.Entry<T>(id);
        return entry.Value is T record ? (record, entry) : throw new WorldDataException(entry.Fault?.Message ?? $"0x{id:X8} is not a {typeof(T).Name}");
    }

    /// <summary>A GfxObj's runtime collision tree, or null when it has none.</summary>
    private static Built<PhysicsBsp> PartBsp(DatGfxObj gfx)
    {
        if (gfx.PhysicsBsp == null) return new Built<PhysicsBsp>(null, 64, []);
        var bsp = PhysicsBsp.FromDat(gfx.PhysicsBsp, gfx.PhysicsPolygons, gfx.Vertices);
        return new Built<PhysicsBsp>(bsp, bsp.EstimatedBytes, []);
    }

    /// <summary>A Setup's CylSpheres if it has any, else its Spheres (retail <c>CPartArray::GetCylSphere</c> / <c>GetSphere</c>), unplaced.</summary>
    private static void SetupShapes(Setup setup, List<StaticShape> shapes)
    {
        if (setup.CylSpheres.Count > 0)
        {
            for (int k = 0; k < setup.CylSpheres.Count; k++)
            {
                var c = setup.CylSpheres[k];
                CheckShape(setup, "cylsphere", k, c.Origin, c.Radius, c.Height);
                shapes.Add(new StaticShape(setup.Id, StaticShapeKind.CylSphere, c.Origin, c.Radius, c.Height, AFrame.Identity, 1));
            }
            return;
        }
        for (int k = 0; k < setup.Spheres.Count; k++)
        {
            var s = setup.Spheres[k];
            CheckShape(setup, "sphere", k, s.Center, s.Radius, 0);
            shapes.Add(new StaticShape(setup.Id, StaticShapeKind.Sphere, s.Center, s.Radius, 0, AFrame.Identity, 1));
        }
    }

    private static void CheckShape(Setup setup, string what, int k, Vector3 center, float radius, float height)
    {
        if (!float.IsFinite(center.X + center.Y + center.Z) || !(radius >= 0) || !float.IsFinite(radius) || !(height >= 0) || !float.IsFinite(height))
            throw new WorldDataException($"Setup 0x{setup.Id:X8} {what} {k} has centre {center}, radius {radius} and height {height}; they must be finite, radius and height not negative");
    }
}
