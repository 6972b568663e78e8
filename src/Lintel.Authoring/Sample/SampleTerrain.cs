using System.Numerics;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Terrain;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The outdoor terrain of the sample world: one global height function over the four blocks 0xA9B4, 0xAAB4
/// (south) and 0xA9B5, 0xAAB5 (north), sampled at the land vertices, so neighbouring blocks agree on every seam.
/// <list type="bullet">
/// <item>A flat terrace at the street height <see cref="Street"/> (table index 30, 26.7 m) over town-local
/// u ∈ [24, 360], v ∈ [24, 96] (u, v = metres east and north of 0xA9B4's south-west corner): the street, the
/// inn and the mansion stand on it.</item>
/// <item>North of it a uniform bank falling 2.9 m from v = 96 to v = 120 (12 %): the cottage stands on it, its
/// door on the terrace edge.</item>
/// <item>Everywhere else gently rolling hills (±5.5 m) blended in over 48 m.</item>
/// </list>
/// Queries go through <see cref="LandblockTerrain"/> built from the very LandBlock records written, so heights
/// are the engine's (quantised vertices, the retail split).
/// </summary>
internal sealed class SampleTerrain
{
    public const int StreetIndex = 30;
    private const float BankDrop = 3f;
    private const float TerraceU0 = 24, TerraceU1 = 360, TerraceV0 = 24, TerraceV1 = 120, BankV0 = 96;
    private const float Blend = 48;

    private readonly Dictionary<ushort, LandBlock> _blocks = [];
    private readonly Dictionary<ushort, LandblockTerrain> _terrain = [];

    public SampleTerrain()
    {
        Table = LandHeightTables.RetailLike();
        Street = Table[StreetIndex];
        foreach (var lb in SampleIds.OutdoorBlocks)
        {
            bool hasObjects = lb is SampleIds.Town or SampleIds.Estate;
            var block = TerrainAuthoring.LandBlock(lb, Table, HeightAt, TerrainAt, hasObjects);
            _blocks[lb] = block;
            _terrain[lb] = LandblockTerrain.FromDat(block, Table);
        }
    }

    public float[] Table { get; }

    /// <summary>Height of the street terrace (metres).</summary>
    public float Street { get; }

    public IReadOnlyDictionary<ushort, LandBlock> Blocks => _blocks;

    /// <summary>
    /// The Region, shaped as retail's: the 32 terrain types each listing the scene types (none, woodland, rocky), the
    /// scene table, the terrain texturing (a TerrainTex per type, corner, side and road blend masks), and the sky
    /// (<see cref="SampleSky"/>: keyframes of light and sky colour by time of day, a sun and a moon).
    /// </summary>
    public Region CreateRegion()
    {
        var region = RetailShapedRegion("Lintel sample world", Table);
        region.Sky = SampleSky.Sky();
        region.PartsMask |= RegionParts.HasSkyInfo;
        return region;
    }

    /// <summary>
    /// The sample world's Region shape for any authored world (the synthetic world uses it too): the scene tables
    /// and terrain texturing of <see cref="CreateRegion"/> over <paramref name="heightTable"/>. The portal dat needs
    /// <see cref="SampleScenery.Records"/> and <see cref="SampleLandscape.Records"/> beside it.
    /// </summary>
    public static Region RetailShapedRegion(string name, float[] heightTable)
    {
        var region = TerrainAuthoring.CreateRegion(name, heightTable);
        region.PartsMask |= RegionParts.HasSceneInfo;
        region.Scene = SampleScenery.SceneDesc();
        foreach (var t in region.Terrain.TerrainTypes) t.SceneTypes = SampleScenery.TerrainSceneTypes();
        region.Terrain.LandSurfaces = SampleLandscape.LandSurf();
        return region;
    }

    /// <summary>The engine's terrain height at a landblock-local point of an outdoor block.</summary>
    public float GroundAt(ushort landblock, float x, float y) => _terrain[landblock].HeightAt(x, y);

    /// <summary>The terrain normal under a landblock-local point.</summary>
    public Vector3 NormalAt(ushort landblock, float x, float y) => _terrain[landblock].NormalAt(x, y);

    /// <summary>
    /// The foot (origin) height of the human resting on the terrain at (x, y): the ground plus where its foot sphere
    /// rests on the slope (r / n.z above the ground at its centre) less the sphere centre's height (0.005 m on level
    /// ground: the retail human's foot sphere dips 5 mm below its origin).
    /// </summary>
    public float FootAt(ushort landblock, float x, float y) => GroundAt(landblock, x, y) + SampleBody.RestLift(NormalAt(landblock, x, y).Z);

    /// <summary>The land cell id under a landblock-local point (0..192).</summary>
    public static CellId LandCellAt(ushort landblock, float x, float y)
    {
        var (cx, cy) = LandblockTerrain.CellAt(x, y);
        return CellId.LandCell((byte)(landblock >> 8), (byte)landblock, cx, cy);
    }

    public IEnumerable<LandblockTerrain> Terrains => _terrain.Values;

    /// <summary>The design height at world metres (sampled only at land vertices).</summary>
    private float HeightAt(float wx, float wy)
    {
        float u = wx - (SampleIds.Town >> 8) * World.LandDefs.BlockLength, v = wy - (SampleIds.Town & 0xFF) * World.LandDefs.BlockLength;
        float bank = Math.Clamp((v - BankV0) / (TerraceV1 - BankV0), 0, 1);
        float baseline = Street - BankDrop * bank;
        float du = MathF.Max(0, MathF.Max(TerraceU0 - u, u - TerraceU1)), dv = MathF.Max(0, MathF.Max(TerraceV0 - v, v - TerraceV1));
        float t = Math.Clamp(MathF.Sqrt(du * du + dv * dv) / Blend, 0, 1);
        float w = t * t * (3 - 2 * t);
        return baseline + w * Rolling(u, v);
    }

    private static float Rolling(float u, float v) =>
        3.5f * MathF.Sin(2 * MathF.PI * u / 260 + 0.6f) * MathF.Cos(2 * MathF.PI * v / 210 - 0.4f)
        + 2.0f * MathF.Sin(2 * MathF.PI * (u + v) / 150);

    /// <summary>The pond in 0xAAB5, town-local: its water vertices (terrain type 17, WaterStandingFresh) span u 288..336, v 240..288.</summary>
    public const float PondU0 = 288, PondU1 = 336, PondV0 = 240, PondV1 = 288;

    /// <summary>
    /// Terrain types: packed dirt with road bits on the street, grass on the terrace, patchy grass on the bank, a pond in
    /// the north-east block, lush grass, forest floor and moss on the hills; scenery bits where
    /// <see cref="SampleScenery.SlotAt"/> puts trees and rocks.
    /// </summary>
    private static ushort TerrainAt(float wx, float wy)
    {
        float u = wx - (SampleIds.Town >> 8) * World.LandDefs.BlockLength, v = wy - (SampleIds.Town & 0xFF) * World.LandDefs.BlockLength;
        var (road, type) = TypeAt(u, v);
        return TerrainWord.Make(road, type, road != 0 ? SampleScenery.NoScenery : SampleScenery.SlotAt(u, v, type));
    }

    private static (int Road, int Type) TypeAt(float u, float v)
    {
        if (u >= PondU0 && u <= PondU1 && v >= PondV0 && v <= PondV1) return (0, 17); // WaterStandingFresh
        bool terrace = u >= TerraceU0 && u <= TerraceU1 && v >= TerraceV0 && v <= BankV0;
        if (terrace && v >= 72) return (1, 7); // PackedDirt, road: the street
        if (terrace) return (0, 1); // Grassland
        if (u >= TerraceU0 && u <= TerraceU1 && v > BankV0 && v <= TerraceV1) return (0, 9); // PatchyGrassland: the bank
        int h = (int)((Hash((int)(u / 24), (int)(v / 24)) >> 8) % 3);
        return (0, h switch { 0 => 3, 1 => 21, _ => 28 }); // LushGrass, ForestFloor, Moss
    }

    internal static uint Hash(int a, int b)
    {
        unchecked
        {
            uint h = (uint)a * 0x9E3779B1u ^ (uint)b * 0x85EBCA77u;
            h ^= h >> 15;
            h *= 0x2C1B3C6Du;
            h ^= h >> 12;
            h *= 0x297A2D39u;
            return h ^ (h >> 15);
        }
    }
}
