using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Scenery;
using Lintel.World.Terrain;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The sample world's landscape scenery, generated at load exactly as retail's is (<see cref="LandScenes"/>): the
/// Region's scene tables, the Scene records and their models, and which terrain vertices carry scenery bits.
/// <list type="bullet">
/// <item>Scene types: 0 none, 1 woodland (Scenes 0x12000001 grove, 0x12000002 lone tree), 2 rocky (0x12000003).
/// Every terrain type lists them in that order, so a vertex's scene slot 0/1/2 means none/woodland/rocks.</item>
/// <item>Models: the tree Setup 0x02000101 (a hexagonal trunk 0x01000D01 that collides, a drawing-only crown
/// 0x01000D02) and the rock 0x01000D03 (a pentagonal prism that collides).</item>
/// <item>Where: a grove on the grass south-west of the town's street (vertices around x 24..72, y 24..48), and
/// woods and rocks on the forest floor and moss of the rolling block north of the town (0xA9B5).</item>
/// </list>
/// </summary>
internal static class SampleScenery
{
    public const uint TreeSetup = 0x02000101;
    public const uint Trunk = 0x01000D01, Crown = 0x01000D02, Rock = 0x01000D03;
    public const uint Grove = 0x12000001, LoneTree = 0x12000002, Rocks = 0x12000003;
    public const uint Bark = 0x08000160, Leaves = 0x08000161, Stone = 0x08000162;

    /// <summary>Scene slots of a terrain word (the same scene type index in every terrain type).</summary>
    public const int NoScenery = 0, Woodland = 1, Rocky = 2;

    /// <summary>The trunk's circumradius (m) before the tree's scale.</summary>
    public const float TrunkRadius = 0.3f;

    /// <summary>The Region's scene table: none, woodland, rocky.</summary>
    public static SceneDesc SceneDesc() => new()
    {
        SceneTypes =
        [
            new SceneType { StbIndex = 0, Scenes = [] },
            new SceneType { StbIndex = 0, Scenes = [Grove, LoneTree] },
            new SceneType { StbIndex = 0, Scenes = [Rocks] },
        ],
    };

    /// <summary>Every terrain type's scene types: slot i is scene type i.</summary>
    public static List<uint> TerrainSceneTypes() => [NoScenery, Woodland, Rocky];

    /// <summary>
    /// The scene slot of the vertex at town-local (u, v) with terrain type <paramref name="type"/>: the grove's
    /// vertices on the town's south-west grass, and the forest floor (woods) and moss (rocks) north of the town.
    /// </summary>
    public static int SlotAt(float u, float v, int type)
    {
        if (GroveVertices.Contains((u, v))) return Woodland;
        if (RockVertices.Contains((u, v))) return Rocky;
        bool north = u >= 0 && u <= 192 && v > 192 && v <= 384;
        if (north && type == 21) return Woodland; // ForestFloor
        if (north && type == 28) return Rocky; // Moss
        return NoScenery;
    }

    private static readonly HashSet<(float U, float V)> GroveVertices = [(24, 24), (48, 24), (24, 48)];
    private static readonly HashSet<(float U, float V)> RockVertices = [(72, 24)];

    private static ObjectDesc Tree(float frequency, float displace, Vector3 baseAt, float minScale, float maxScale) => new()
    {
        ObjectId = TreeSetup,
        BaseLoc = new Frame(baseAt, Quaternion.Identity),
        Frequency = frequency,
        DisplaceX = displace,
        DisplaceY = displace,
        MinScale = minScale,
        MaxScale = maxScale,
        MaxRotation = 360,
        MinSlope = 0.85f,
        MaxSlope = 1,
    };

    private static ObjectDesc Boulder(float frequency, float displace, Vector3 baseAt, float minScale, float maxScale, bool align) => new()
    {
        ObjectId = Rock,
        BaseLoc = new Frame(baseAt, Quaternion.Identity),
        Frequency = frequency,
        DisplaceX = displace,
        DisplaceY = displace,
        MinScale = minScale,
        MaxScale = maxScale,
        MaxRotation = align ? 0 : 360,
        MinSlope = 0.75f,
        MaxSlope = 1,
        Align = align ? 1u : 0,
    };

    /// <summary>The Scenes: object lists with retail's fields (a grove also carries a server placeholder, as retail's do).</summary>
    public static IEnumerable<Scene> Scenes()
    {
        yield return new Scene
        {
            Id = Grove,
            Objects =
            [
                Tree(0.95f, 6, Vector3.Zero, 0.85f, 1.15f),
                Tree(0.55f, 5, new Vector3(-5, 4, 0), 0.7f, 1.0f),
                Boulder(0.45f, 8, Vector3.Zero, 0.6f, 1.1f, align: true),
                new ObjectDesc { ObjectId = 0, Frequency = 1, MinScale = 1, MaxScale = 1, MaxSlope = 1, WeenieObj = 1 },
            ],
        };
        yield return new Scene { Id = LoneTree, Objects = [Tree(1, 3, Vector3.Zero, 1, 1.25f)] };
        yield return new Scene
        {
            Id = Rocks,
            Objects =
            [
                Boulder(0.8f, 5, Vector3.Zero, 0.7f, 1.3f, align: false),
                Boulder(0.5f, 4, new Vector3(3, -2, 0), 0.5f, 0.9f, align: true),
            ],
        };
    }

    /// <summary>The models scenery places: the tree Setup and its parts, and the rock.</summary>
    public static IEnumerable<IDatRecord> Models()
    {
        yield return Props.Prism(Trunk, 6, TrunkRadius, 0, 2.4f, Bark);
        yield return Props.Cone(Crown, 8, 1.8f, 1.8f, 6f, Leaves, collides: false);
        yield return Props.Prism(Rock, 5, 0.8f, -0.3f, 0.7f, Stone);
        yield return new Setup
        {
            Id = TreeSetup,
            Flags = SetupFlags.HasDefaultScale,
            Parts = [Trunk, Crown],
            DefaultScales = [Vector3.One, Vector3.One],
            PlacementFrames =
            [
                new PlacementFrame { Placement = 0, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, Frame.Identity] } },
                new PlacementFrame { Placement = World.Cells.SetupRest.RestingPlacement, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, Frame.Identity] } },
            ],
            Height = 6,
            Radius = 1.8f,
            SortingSphere = new DatSphere(new Vector3(0, 0, 3), 3.05f),
            SelectionSphere = new DatSphere(new Vector3(0, 0, 3), 3.05f),
        };
    }

    /// <summary>The portal-dat records of the scenery: models and Scenes.</summary>
    public static IEnumerable<IDatRecord> Records() => Models().Concat(Scenes());

    /// <summary>
    /// The scenery a landblock of the authored world generates, computed from the authored records alone (the very
    /// generator the engine runs at load, so the manifest's places follow the trees wherever the formulas put them).
    /// </summary>
    public static List<SceneryObject> Generate(LandBlock block, LandBlockInfo? info, float[] heightTable, Region region)
    {
        var terrain = LandblockTerrain.FromDat(block, heightTable);
        var list = new List<SceneryObject>();
        ulong buildings = info == null ? 0 : LandScenes.BuildingCells(info.Buildings.Select(b => b.Frame.Origin));
        LandScenes.GetLandScenes(terrain, new SceneTables(region), buildings, new AuthoredSource(), list);
        return list;
    }

    /// <summary>The scenery's Scenes and footprints straight from the authored records.</summary>
    private sealed class AuthoredSource : IScenerySource
    {
        private readonly Dictionary<uint, Scene> _scenes = Scenes().ToDictionary(s => s.Id);
        private readonly Dictionary<uint, Sphere[]> _spheres = Models().ToDictionary(r => r.Id, r => r switch
        {
            Setup s => LandScenes.WithinBlockSpheres(s, hasPhysicsBsp: true), // the trunk collides
            GfxObj g => LandScenes.WithinBlockSpheres(g),
            _ => throw new InvalidOperationException($"scenery model 0x{r.Id:X8} is neither a GfxObj nor a Setup"),
        });

        public Scene? GetScene(uint sceneId) => _scenes.GetValueOrDefault(sceneId);

        public Sphere[]? GetWithinBlockSpheres(uint modelId) => _spheres.GetValueOrDefault(modelId);
    }
}
