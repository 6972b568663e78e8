using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Scenery;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>
/// Landscape scenery generated at load (retail <c>get_land_scenes</c>) collides like the dats' own outdoor statics:
/// each part shadowed into every land cell it reaches over, across landblock seams too.
/// </summary>
public class SceneryCollisionTests : IClassFixture<SampleWorldFixture>
{
    private const uint TreeSetup = 0x02000101, Trunk = 0x01000D01;
    private readonly SampleWorldFixture _w;

    public SceneryCollisionTests(SampleWorldFixture w) => _w = w;

    [Fact]
    public void TheTownsSceneryIsTheRetailGeneratorsOutputOverItsOwnDats()
    {
        var block = _w.Graph.GetLandblock(0xA9B4)!;
        Assert.NotEmpty(block.Scenery);
        Assert.All(block.Scenery, o => Assert.True(o.IsScenery));
        var expected = new List<SceneryObject>();
        var source = _w.Source;
        ulong buildings = LandScenes.BuildingCells(block.Buildings.Select(b => b.ShellFrame.Origin));
        LandScenes.GetLandScenes(block.Terrain, source.SceneTables, buildings, source, expected);
        Assert.Equal(expected.Select(o => (o.ModelId, o.Frame, o.Scale)), block.Scenery.Select(o => (o.ModelId, o.Frame, o.Scale)));
        // No scenery in a cell holding a building, none on the street's road.
        Assert.All(block.Scenery, o => Assert.Null(block.GetLandCell((int)(o.Frame.Origin.X / 24), (int)(o.Frame.Origin.Y / 24)).Building));
        Assert.All(block.Scenery, o => Assert.False(LandScenes.OnRoad(block.Terrain.TerrainWords, o.Frame.Origin.X, o.Frame.Origin.Y, 5)));
    }

    [Fact]
    public void EveryTreesTrunkCollidesFromEachLandCellItReachesOverAndOnlyThose()
    {
        var block = _w.Graph.GetLandblock(0xA9B4)!;
        foreach (var tree in block.Scenery.Where(o => o.ModelId == TreeSetup))
        {
            bool Mine(StaticPart p) => p.GfxObjId == Trunk && Vector3.Distance(p.Frame.Origin, tree.Frame.Origin) < 1e-4f;
            var reach = Enumerable.Range(0, 64).SelectMany(i => block.GetLandCell(i / 8, i % 8).StaticParts).First(Mine).BoundingSphere;
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++)
                {
                    var trunk = block.GetLandCell(cx, cy).StaticParts.Where(Mine).ToList();
                    // The bounding circle against the cell's 24 m square.
                    float dx = reach.Center.X - Math.Clamp(reach.Center.X, cx * 24, cx * 24 + 24), dy = reach.Center.Y - Math.Clamp(reach.Center.Y, cy * 24, cy * 24 + 24);
                    Assert.Equal(dx * dx + dy * dy <= reach.Radius * reach.Radius ? 1 : 0, trunk.Count);
                    foreach (var part in trunk)
                    {
                        Assert.True(part.IsScenery);
                        Assert.Equal(tree.Scale, part.Scale, 1e-6f); // the part's default scale 1 × the tree's
                    }
                }
        }
    }

    [Fact]
    public void TheGroveTreeWalkIsStoppedByTheTrunkThenSlidesRoundItWithoutSinkingIn()
    {
        var scenario = WalkScenario.Load(SampleWorldFixture.ScenarioPath("grove-tree"));
        var capture = new StringWriter();
        WalkResult result;
        using (var recorder = new WalkRecorder(capture))
            result = new WalkRunner(_w.Graph, _w.Manifest, _w.Shape).Run(scenario, MembershipMode.Swept, recorder: recorder);
        var start = _w.Manifest.FindPlace("grove.tree-north")!.Point;
        var block = _w.Graph.GetLandblock(0xA9B4)!;
        var tree = block.Scenery.Where(o => o.ModelId == TreeSetup).MinBy(o => Vector2.Distance(new(o.Frame.Origin.X, o.Frame.Origin.Y), new(start.X, start.Y)));
        var axis = new Vector2(tree.Frame.Origin.X, tree.Frame.Origin.Y);
        var ticks = capture.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries).Skip(1)
            .Select(l => System.Text.Json.JsonSerializer.Deserialize<WalkRecord>(l, new System.Text.Json.JsonSerializerOptions(System.Text.Json.JsonSerializerDefaults.Web))!).ToList();
        float Across(WalkRecord t) => Vector2.Distance(new Vector2(t.OutPosition![0], t.OutPosition[1]), axis);
        float corner = 0.3f * tree.Scale, radius = _w.Shape.Foot.Radius;
        // It touched the trunk: as close as the sphere's radius plus the trunk's face, and never closer than its face.
        Assert.InRange(ticks.Min(Across), radius + corner * MathF.Cos(MathF.PI / 6) - 0.001f, radius + corner + 0.02f);
        Assert.Contains(ticks, t => t.CollisionNormal != null);
        // Blocked: in the first leg it moved on by less than it asked for ...
        var firstLeg = ticks.Take(40).ToList();
        Assert.True(start.Y - firstLeg[^1].OutPosition![1] < 40 * 2.5f / 30 - 0.5f);
        // ... and it went round: it ends south of the tree, grounded, not inside anything.
        Assert.True(result.FinalPosition.Y < tree.Frame.Origin.Y - 1, $"ended at {result.FinalPosition}");
        Assert.True(result.EndsGrounded);
        Assert.True(result.MaxPenetration < 1e-5f, $"penetration {result.MaxPenetration * 1000:F4} mm"); // 0.00 mm: float noise only
        Assert.Equal(0, result.SpuriousChanges);
    }

    [Fact]
    public void SceneryReachingOverASeamCollidesFromTheNeighbourBlock()
    {
        using var world = new SeamWorld();
        var graph = new CellGraph(world.Source);
        var west = graph.GetLandblock(SeamWorld.West)!;
        var overhang = west.Scenery.Where(o => o.Frame.Origin.X > 192 - SeamWorld.TrunkRadius).ToList();
        Assert.NotEmpty(overhang);
        // The east block generates its own share from the shared column, never the west block's objects again.
        var eastScenery = graph.GetLandblock(SeamWorld.East)!.Scenery;
        Assert.All(eastScenery, e => Assert.DoesNotContain(overhang, o => Vector3.Distance(o.Frame.Origin - new Vector3(192, 0, 0), e.Frame.Origin) < 1e-3f));
        foreach (var o in overhang)
        {
            int cy = (int)(o.Frame.Origin.Y / 24);
            var eastCell = graph.GetLandCell(CellId.LandCell(SeamWorld.East >> 8, SeamWorld.East & 0xFF, 0, cy))!;
            var part = Assert.Single(eastCell.StaticParts, p => MathF.Abs(p.Frame.Origin.Y - o.Frame.Origin.Y) < 1e-3f);
            Assert.Equal(o.Frame.Origin.X - 192, part.Frame.Origin.X, 1e-3f); // re-expressed in the east block's frame
            Assert.True(part.IsScenery);
        }
        // Walk west into the first overhang from the east block: stopped at the trunk, still in the east block.
        var target = overhang[0].Frame.Origin;
        var body = new PhysicsBody(graph, TerrainWorld.Person);
        var startCell = CellId.LandCell(SeamWorld.East >> 8, SeamWorld.East & 0xFF, 0, (int)(target.Y / 24));
        body.Place(new Position(startCell, new Vector3(6, target.Y, 0)));
        for (int i = 0; i < 90; i++) body.Tick(1 / 30.0, new Vector3(-2.5f, 0, 0));
        Assert.Equal(SeamWorld.East, body.Position.Cell.Landblock);
        // It met the trunk (its corner points east) and slid along a face: in contact, never inside the hexagon.
        var axis = new Vector2(target.X - 192, target.Y);
        float across = Vector2.Distance(new Vector2(body.Position.Origin.X, body.Position.Origin.Y), axis);
        Assert.InRange(across, SeamWorld.TrunkRadius * MathF.Cos(MathF.PI / 6) + 0.48f - 0.001f, SeamWorld.TrunkRadius + 0.48f + 0.05f);
        Assert.True(body.Position.Origin.X > axis.X, $"went through the trunk to {body.Position.Origin}");
    }

    /// <summary>
    /// Two flat landblocks side by side. Every vertex of the west one carries scenery: a Setup with a fat trunk
    /// (radius 1.5 m) but a tiny sorting sphere, so retail's within-block test lets it stand near the seam and its
    /// trunk reach over it.
    /// </summary>
    private sealed class SeamWorld : IDisposable
    {
        public const ushort West = 0x3030, East = 0x3130;
        public const float TrunkRadius = 1.5f;
        private const uint FatTree = 0x02000D20, FatTrunk = 0x01000D10, SceneId = 0x12000010;

        public SeamWorld()
        {
            Directory = Path.Combine(Path.GetTempPath(), "lintel-seam-" + Guid.NewGuid().ToString("N"));
            System.IO.Directory.CreateDirectory(Directory);
            var region = TerrainAuthoring.CreateRegion();
            region.PartsMask |= RegionParts.HasSceneInfo;
            region.Scene = new SceneDesc { SceneTypes = [new SceneType(), new SceneType { Scenes = [SceneId] }] };
            foreach (var t in region.Terrain.TerrainTypes) t.SceneTypes = [0, 1];
            var tree = TerrainWord.Make(0, 1, 1);
            using (var cell = DatEditor.Create(Path.Combine(Directory, "client_cell_1.dat"), DatKind.Cell, 256, overwrite: true))
            {
                cell.Put(TerrainAuthoring.LandBlock(West, region.LandDefs.LandHeightTable, (_, _) => 0, (_, _) => tree));
                // The east block stores the same word on the shared column (x = its vertex 0), as real data does.
                cell.Put(TerrainAuthoring.LandBlock(East, region.LandDefs.LandHeightTable, (_, _) => 0, (x, _) => x == (East >> 8) * 192f ? tree : (ushort)0));
                cell.Put(DatIteration.Complete(1));
                cell.Commit();
            }
            using (var portal = DatEditor.Create(Path.Combine(Directory, "client_portal.dat"), DatKind.Portal, 1024, overwrite: true))
            {
                portal.Put(region);
                portal.Put(Props.Prism(FatTrunk, 6, TrunkRadius, 0, 2, 0x08000100));
                portal.Put(new Setup { Id = FatTree, Parts = [FatTrunk], SortingSphere = new DatSphere(new Vector3(0, 0, 1), 0.1f) });
                var near = new ObjectDesc { ObjectId = FatTree, BaseLoc = new Frame(new Vector3(23.2f, 5, 0), Quaternion.Identity), Frequency = 1, MinScale = 1, MaxScale = 1, MaxSlope = 1 };
                var far = new ObjectDesc { ObjectId = FatTree, BaseLoc = new Frame(new Vector3(5, 23.2f, 0), Quaternion.Identity), Frequency = 1, MinScale = 1, MaxScale = 1, MaxSlope = 1 };
                portal.Put(new Scene { Id = SceneId, Objects = [near, far] });
                portal.Put(DatIteration.Complete(1));
                portal.Commit();
            }
            Source = DatWorldSource.Open(Directory);
        }

        public string Directory { get; }
        public DatWorldSource Source { get; }

        public void Dispose()
        {
            Source.Dispose();
            try
            {
                System.IO.Directory.Delete(Directory, true);
            }
            catch (IOException)
            {
            }
        }
    }
}
