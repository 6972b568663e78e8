using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.World.Scenery;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>
/// Retail <c>get_land_scenes</c> against numbers worked by hand from the retail formulas (the issue-9 research note,
/// §4: landblock 0xA9B4, vertex (2, 3), a planar ramp h = 40 + 6·vx, the end-of-retail values of Scene 0x12000074's
/// first object). Positions, degrees and scales are single roundings of exact doubles, so they are asserted bit for bit.
/// </summary>
public class SceneryTests
{
    private const uint SceneId = 0x12000074;
    private const uint TreeId = 0x02000247;
    private const int SceneType = 4;
    private static readonly CellId Town = new(0xA9B4FFFF);

    /// <summary>Object 0 of the example: freq 0.352, displacement 7.38 / 7.02, scale 0.7–1.5, rotation 360, slopes 0.95–1.</summary>
    private static ObjectDesc Tree(Action<ObjectDesc>? change = null)
    {
        var d = new ObjectDesc
        {
            ObjectId = TreeId,
            BaseLoc = Frame.Identity,
            Frequency = 0.352f,
            DisplaceX = 7.38f,
            DisplaceY = 7.02f,
            MinScale = 0.7f,
            MaxScale = 1.5f,
            MaxRotation = 360,
            MinSlope = 0.95f,
            MaxSlope = 1,
        };
        change?.Invoke(d);
        return d;
    }

    private sealed class Source(Dictionary<uint, Scene> scenes, Dictionary<uint, Sphere[]> shapes) : IScenerySource
    {
        public int SceneLookups;

        public Scene? GetScene(uint sceneId)
        {
            SceneLookups++;
            return scenes.GetValueOrDefault(sceneId);
        }

        public Sphere[]? GetWithinBlockSpheres(uint modelId) => shapes.GetValueOrDefault(modelId);
    }

    private static Source SourceWith(params ObjectDesc[] objects) =>
        new(new() { [SceneId] = new Scene { Id = SceneId, Objects = [.. objects] } }, new() { [TreeId] = [new Sphere(Vector3.Zero, 0.5f)] });

    /// <summary>
    /// A Region whose terrain type 1, slot 3, is scene type <see cref="SceneType"/>, listing five scenes of which the
    /// third is <see cref="SceneId"/>; every other slot is the empty scene type 0.
    /// </summary>
    private static SceneTables Tables(IReadOnlyList<uint>? scenes = null)
    {
        var region = new Region { PartsMask = RegionParts.HasSceneInfo, Scene = new SceneDesc() };
        for (int i = 0; i <= SceneType; i++) region.Scene.SceneTypes.Add(new SceneType());
        region.Scene.SceneTypes[SceneType].Scenes = [.. scenes ?? [0x12000001, 0x12000002, SceneId, 0x12000004, 0x12000005]];
        for (int t = 0; t < 32; t++) region.Terrain.TerrainTypes.Add(new TerrainTypeInfo { SceneTypes = t == 1 ? [0, 0, 0, SceneType] : [0] });
        return new SceneTables(region);
    }

    private static LandblockTerrain Ramp(CellId block, Func<int, int, ushort> word)
    {
        var heights = new float[81];
        var words = new ushort[81];
        for (int vx = 0; vx < 9; vx++)
            for (int vy = 0; vy < 9; vy++)
            {
                heights[vx * 9 + vy] = 40 + 6 * vx;
                words[vx * 9 + vy] = word(vx, vy);
            }
        return LandblockTerrain.FromHeights(block, heights, words);
    }

    /// <summary>Terrain word 0x1804 (terrain type 1, scene slot 3, no road) at vertex (2, 3); 0 elsewhere.</summary>
    private static LandblockTerrain Example(ushort at23 = 0x1804) => Ramp(Town, (vx, vy) => vx == 2 && vy == 3 ? at23 : (ushort)0);

    private static List<SceneryObject> Generate(LandblockTerrain terrain, SceneTables tables, IScenerySource source, ulong buildings = 0)
    {
        var list = new List<SceneryObject>();
        LandScenes.GetLandScenes(terrain, tables, buildings, source, list);
        return list;
    }

    private static uint Bits(float f) => BitConverter.SingleToUInt32Bits(f);

    [Fact]
    public void TheHashesMatchTheHandWorkedValues()
    {
        const uint gx = 1354, gy = 1443; // 0xA9·8 + 2, 0xB4·8 + 3
        Assert.Equal(2, LandScenes.PickScene(gx, gy, 5)); // H1 = 1874667106, ·2⁻³² = 0.43648
        Assert.Equal(0, LandScenes.PickScene(gx, gy, 2));
        Assert.Equal(1, LandScenes.PickScene(gx, gy, 3));
        Assert.Equal(1, LandScenes.PickScene(gx, gy, 4));
        Assert.Equal(3, LandScenes.PickScene(gx, gy, 7));
        Assert.Equal(0, LandScenes.PickScene(gx, gy, 1));
        Assert.Equal(386722276 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 0, LandScenes.FrequencySalt)); // G(0)
        Assert.Equal(4234808363 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 1, LandScenes.FrequencySalt)); // G(1): the draw moves on with k
        Assert.Equal(3787927154 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 2, LandScenes.FrequencySalt));
        Assert.Equal(550417198 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 0, LandScenes.DisplaceXSalt));
        Assert.Equal(1977657468 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 0, LandScenes.DisplaceYSalt));
        Assert.Equal(2084852788 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 0, LandScenes.HeadingSalt));
        Assert.Equal(2044589002 / 4294967296.0, LandScenes.ObjectNoise(gx, gy, 0, LandScenes.ScaleSalt));
        Assert.Equal(1238461056 / 4294967296.0, LandScenes.QuadrantNoise(gx, gy));
    }

    [Fact]
    public void PlaceDisplacesAndTurnsIntoTheSecondQuadrant()
    {
        var offset = LandScenes.Place(Tree(), 1354, 1443, 0);
        // X0 = 0.94577646 (0x3F721E68), Y0 = 3.2324240 (0x404EE009); Q·2⁻³² = 0.288 → (−Y0, X0).
        Assert.Equal(0xC04EE009u, Bits(offset.X));
        Assert.Equal(0x3F721E68u, Bits(offset.Y));
    }

    [Fact]
    public void TheWorkedExamplePlacesOneTreeExactlyWhereTheFormulasSay()
    {
        var source = SourceWith(Tree());
        var placed = Assert.Single(Generate(Example(), Tables(), source));
        Assert.Equal(TreeId, placed.ModelId);
        Assert.Equal(SceneId, placed.SceneId);
        Assert.Equal(21, placed.Vertex);
        Assert.Equal(0, placed.ObjectIndex);
        Assert.Equal(0x423311FFu, Bits(placed.Frame.Origin.X)); // 44.767574
        Assert.Equal(0x4291E43Du, Bits(placed.Frame.Origin.Y)); // 72.945778: land cell (1, 3), not the vertex's own
        Assert.Equal(40 + 0.25 * 44.767574310302734, placed.Frame.Origin.Z, 1e-4); // on the ramp, base z discarded
        var q = placed.Frame.Orientation; // heading 174.75034° clockwise from north
        Assert.Equal(0.0457959f, q.W, 1e-6f);
        Assert.Equal(0f, q.X, 1e-6f);
        Assert.Equal(0f, q.Y, 1e-6f);
        Assert.Equal(-0.9989508f, q.Z, 1e-6f);
        var forward = Vector3.Transform(Vector3.UnitY, q);
        Assert.Equal(0.0915, forward.X, 1e-3);
        Assert.Equal(-0.9958, forward.Y, 1e-3);
        Assert.Equal(0x3F80C9B3u, Bits(placed.Scale)); // 1.0061554 (ACE's float quotient gives one ulp less)
        Assert.Equal(0x432EC016u, Bits(LandScenes.RotationDegrees(Tree(), 1354, 1443, 0))); // 174.75033569335938
    }

    [Fact]
    public void TheOtherObjectsOfTheSceneDrawTheirOwnFrequencyAndTheWeenieIsNeverPlaced()
    {
        // Object 1 draws 0.986 (passes only above it); object 2 draws 0.882 but is a weenie placeholder.
        var rare = Tree(d => d.Frequency = 0.98f);
        var likely = Tree(d => d.Frequency = 0.99f);
        var weenie = Tree(d => { d.Frequency = 1; d.WeenieObj = 1; });
        Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(), rare, weenie)));
        var two = Generate(Example(), Tables(), SourceWith(Tree(), likely, weenie));
        Assert.Equal([0, 1], two.Select(o => o.ObjectIndex));
        Assert.Empty(Generate(Example(), Tables(), SourceWith(Tree(d => d.Frequency = 0.09f)))); // G(0)·2⁻³² = 0.09004: strict <
        Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(d => d.Frequency = 0.0901f))));
    }

    [Fact]
    public void ARoadCornerWithinTheRoadWidthRejectsTheTree()
    {
        // The candidate lies in cell (1, 3) at (20.77, 0.95) from its SW corner; its SE corner is vertex (2, 3) itself.
        // SE only on the road: 24 − dx + dy = 4.18 < 5, on the road.
        Assert.Empty(Generate(Example(at23: 0x1805), Tables(), SourceWith(Tree())));
        // A road at the cell's SW corner (1, 3) alone: dx + dy = 21.7, clear of it.
        var terrain = Ramp(Town, (vx, vy) => vx == 2 && vy == 3 ? (ushort)0x1804 : vx == 1 && vy == 3 ? (ushort)1 : (ushort)0);
        Assert.Single(Generate(terrain, Tables(), SourceWith(Tree())));
    }

    [Theory]
    [InlineData(true, true, true, true, 12f, 12f, true)]
    [InlineData(true, false, false, false, 2f, 2.9f, true)]
    [InlineData(true, false, false, false, 2f, 3f, false)]
    [InlineData(false, false, false, true, 22f, 21.1f, true)]
    [InlineData(true, true, false, false, 4.9f, 20f, true)]
    [InlineData(true, true, false, false, 5f, 20f, false)]
    [InlineData(false, false, true, true, 19.1f, 3f, true)]
    [InlineData(true, false, true, false, 12f, 4.9f, true)]
    [InlineData(false, true, false, true, 12f, 19.1f, true)]
    [InlineData(true, false, false, true, 12f, 16.9f, true)]
    [InlineData(true, false, false, true, 12f, 17f, false)]
    [InlineData(false, true, true, false, 12f, 7.1f, true)]
    [InlineData(true, true, true, false, 12f, 4f, true)]
    [InlineData(true, true, true, false, 12f, 12f, false)]
    [InlineData(false, false, false, false, 1f, 1f, false)]
    public void OnRoadIsRetailsFourCornerBandTable(bool sw, bool nw, bool se, bool ne, float dx, float dy, bool expected)
    {
        var words = new ushort[81];
        // Cell (3, 5): corners r0 = (3, 5), r1 = (3, 6) north, r2 = (4, 5) east, r3 = (4, 6).
        if (sw) words[3 * 9 + 5] = 1;
        if (nw) words[3 * 9 + 6] = 2;
        if (se) words[4 * 9 + 5] = 3;
        if (ne) words[4 * 9 + 6] = 1;
        Assert.Equal(expected, LandScenes.OnRoad(words, 72 + dx, 120 + dy, 5));
    }

    [Fact]
    public void ABuildingInTheCandidatesLandCellRejectsItButOneNextDoorDoesNot()
    {
        Assert.Empty(Generate(Example(), Tables(), SourceWith(Tree()), buildings: 1ul << (1 * 8 + 3)));
        Assert.Single(Generate(Example(), Tables(), SourceWith(Tree()), buildings: 1ul << (2 * 8 + 3))); // the vertex's NE cell
        Assert.Equal(1ul << (1 * 8 + 3), LandScenes.BuildingCells([new Vector3(44, 75, 30)]));
        Assert.Equal(1ul, LandScenes.BuildingCells([new Vector3(-0.0001f, 0.0001f, 0)])); // |v| < ε snaps to 0
        Assert.Equal(0ul, LandScenes.BuildingCells([new Vector3(-3, 10, 0), new Vector3(10, 192, 0), new Vector3(float.NaN, 1, 1)]));
    }

    [Fact]
    public void TheSlopeRangeIsInclusiveOnTheTrianglesNormal()
    {
        // The ramp's triangle normal z is 0.9701425.
        Assert.Empty(Generate(Example(), Tables(), SourceWith(Tree(d => d.MinSlope = 0.98f))));
        Assert.Empty(Generate(Example(), Tables(), SourceWith(Tree(d => d.MaxSlope = 0.96f))));
        Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(d => { d.MinSlope = 0.9701425f; d.MaxSlope = 0.9701425f; }))));
    }

    [Fact]
    public void AlignTurnsTheObjectToFaceUpTheSlopeAndRotationIsIgnored()
    {
        var placed = Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(d => d.Align = 1))));
        var forward = Vector3.Transform(Vector3.UnitY, placed.Frame.Orientation);
        Assert.Equal(1f, forward.X, 1e-5f); // the ramp rises towards +x: heading 90°
        Assert.Equal(0f, forward.Y, 1e-5f);
        Assert.Equal(MathF.Cos(MathF.PI / 4), placed.Frame.Orientation.W, 1e-6f);
        Assert.Equal(-MathF.Sin(MathF.PI / 4), placed.Frame.Orientation.Z, 1e-6f);
    }

    [Fact]
    public void WithoutRotationTheBaseOrientationIsKeptBitForBit()
    {
        var tilted = new Quaternion(0.1f, 0.2f, 0.3f, 0.9f);
        var placed = Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(d => { d.MaxRotation = 0; d.BaseLoc = new Frame(new Vector3(0, 0, 7), tilted); }))));
        Assert.Equal(tilted, placed.Frame.Orientation);
        Assert.Equal(40 + 0.25 * placed.Frame.Origin.X, placed.Frame.Origin.Z, 1e-4); // base z 7 is not added
    }

    [Fact]
    public void SetHeadingKeepsTheBaseForwardClimbOverAUnitHorizontalStep()
    {
        // Pitched 30° nose-up about X (forward z = 0.5), then heading 90: retail aims along (sin d, cos d, 0.5)
        // normalised, so the climb becomes atan(0.5), not 30°; the roll is dropped.
        var pitched = Quaternion.CreateFromAxisAngle(Vector3.UnitX, MathF.PI / 6);
        var q = LandScenes.SetHeading(pitched, 90);
        var forward = Vector3.Transform(Vector3.UnitY, q);
        var expected = Vector3.Normalize(new Vector3(1, 0, 0.5f));
        Assert.Equal(expected.X, forward.X, 1e-5f);
        Assert.Equal(0f, forward.Y, 1e-5f);
        Assert.Equal(expected.Z, forward.Z, 1e-5f);
        Assert.Equal(0f, Vector3.Transform(Vector3.UnitX, q).Z, 1e-5f); // no roll: the right axis stays level
        Assert.Equal(1f, q.Length(), 1e-5f);
    }

    [Fact]
    public void TheEquallyScaledRangeGivesItsMaximum()
    {
        var placed = Assert.Single(Generate(Example(), Tables(), SourceWith(Tree(d => { d.MinScale = 1.25f; d.MaxScale = 1.25f; }))));
        Assert.Equal(1.25f, placed.Scale);
    }

    [Fact]
    public void AnObjectReachingOverTheBlocksEdgeIsNotPlacedBeforeItIsScaled()
    {
        // The tree stands 44.77 m from the west edge: a footprint of radius 44.7 fits, 44.8 does not.
        var fits = new Source(new() { [SceneId] = new Scene { Id = SceneId, Objects = [Tree()] } }, new() { [TreeId] = [new Sphere(Vector3.Zero, 44.7f)] });
        Assert.Single(Generate(Example(), Tables(), fits));
        var tooBig = new Source(new() { [SceneId] = new Scene { Id = SceneId, Objects = [Tree()] } }, new() { [TreeId] = [new Sphere(Vector3.Zero, 44.8f)] });
        Assert.Empty(Generate(Example(), Tables(), tooBig));
        // The centre is carried by the frame: an off-centre sphere turned with the tree.
        var offCentre = new Source(new() { [SceneId] = new Scene { Id = SceneId, Objects = [Tree()] } }, new() { [TreeId] = [new Sphere(new Vector3(0, 40, 0), 5)] });
        Assert.Single(Generate(Example(), Tables(), offCentre)); // turned 174.75°, +Y points south-ish: y = 72.9 − 39.8 ≥ 5
    }

    [Fact]
    public void AnEdgeVertexCanPlaceBackInsideTheBlock()
    {
        // Vertex (8, 4): gx 1360, gy 1444. Q = 0.487: (−Y0, X0) = (−4.5079, 0.8470).
        var terrain = Ramp(Town, (vx, vy) => vx == 8 && vy == 4 ? (ushort)0x1804 : (ushort)0);
        var one = Tables([SceneId]);
        var placed = Assert.Single(Generate(terrain, one, SourceWith(Tree())));
        Assert.Equal(0x433B7DFCu, Bits(placed.Frame.Origin.X)); // 187.49213
        Assert.Equal(0x42C1B1A6u, Bits(placed.Frame.Origin.Y)); // 96.84697
        var wide = new Source(new() { [SceneId] = new Scene { Id = SceneId, Objects = [Tree()] } }, new() { [TreeId] = [new Sphere(Vector3.Zero, 4.6f)] });
        Assert.Empty(Generate(terrain, one, wide)); // 4.5079 m from the east edge
    }

    [Fact]
    public void ASeamVertexIsKeptByExactlyOneOfTheTwoBlocks()
    {
        // Two blocks side by side, every vertex with scenery, storing the same word on their shared column.
        var west = Ramp(Town, (_, _) => 0x1804);
        var east = Ramp(new CellId(0xAAB4FFFF), (_, _) => 0x1804);
        var wide = Tree(d => { d.Frequency = 1; d.DisplaceX = 24; d.DisplaceY = 24; d.MinSlope = 0; });
        var source = new Source(new() { [0x12000001] = new Scene { Id = 0x12000001, Objects = [wide, wide, wide] } }, new() { [TreeId] = [new Sphere(Vector3.Zero, 0)] });
        var tables = Tables([0x12000001]);
        var w = Generate(west, tables, source);
        var e = Generate(east, tables, source);
        var keys = w.Select(o => (Gx: 0xA9 * 8 + o.Vertex / 9, Gy: 0xB4 * 8 + o.Vertex % 9, o.ObjectIndex))
            .Concat(e.Select(o => (Gx: 0xAA * 8 + o.Vertex / 9, Gy: 0xB4 * 8 + o.Vertex % 9, o.ObjectIndex))).ToList();
        Assert.Equal(keys.Count, keys.Distinct().Count());
        var seam = keys.Where(k => k.Gx == 0xAA * 8).ToList();
        Assert.NotEmpty(seam);
        // The seam column's candidates of one block that land inside are exactly those the other drops.
        Assert.All(w.Where(o => o.Vertex / 9 == 8), o => Assert.True(o.Frame.Origin.X < 192));
        Assert.All(e.Where(o => o.Vertex / 9 == 0), o => Assert.True(o.Frame.Origin.X >= 0));
    }

    [Fact]
    public void MissingScenesAndModelsPlaceNothingAndSlotsBeyondTheListAreSkipped()
    {
        var noScene = new Source([], new() { [TreeId] = [new Sphere(Vector3.Zero, 0.5f)] });
        Assert.Empty(Generate(Example(), Tables(), noScene));
        var noModel = new Source(new() { [SceneId] = new Scene { Id = SceneId, Objects = [Tree()] } }, []);
        Assert.Empty(Generate(Example(), Tables(), noModel));
        // Slot 9 of terrain type 1 (it has 4 slots) and terrain type 1 in a Region with no terrain types.
        Assert.Empty(Generate(Example(at23: (ushort)(0x4804)), Tables(), SourceWith(Tree())));
        Assert.Empty(Generate(Example(), new SceneTables(new Region()), SourceWith(Tree())));
    }

    [Fact]
    public void ATerrainTypeNamingAMissingSceneTypeIsAWorldDataException()
    {
        var region = new Region();
        region.Terrain.TerrainTypes.Add(new TerrainTypeInfo());
        region.Terrain.TerrainTypes.Add(new TerrainTypeInfo { SceneTypes = [0, 0, 0, 12] });
        var ex = Assert.Throws<WorldDataException>(() => Generate(Example(), new SceneTables(region), SourceWith(Tree())));
        Assert.Contains("scene type 12", ex.Message);
    }

    [Fact]
    public void GenerationIsDeterministicAndReusesTheCallersList()
    {
        var terrain = Ramp(Town, (vx, vy) => (ushort)((vx + vy) % 2 == 0 ? 0x1804 : 0));
        var source = SourceWith(Tree(d => d.Frequency = 0.6f), Tree(d => { d.Frequency = 0.6f; d.ObjectId = TreeId; }));
        var first = Generate(terrain, Tables(), source);
        var second = Generate(terrain, Tables(), source);
        Assert.NotEmpty(first);
        Assert.Equal(first, second);
        var into = new List<SceneryObject>(first);
        LandScenes.GetLandScenes(terrain, Tables(), 0, source, into);
        Assert.Equal(first.Concat(first), into); // appended, not cleared
        Assert.All(first, o => Assert.True(o.Frame.Origin.X is >= 0 and < 192 && o.Frame.Origin.Y is >= 0 and < 192));
    }
}
