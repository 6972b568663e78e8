using Lintel.Authoring.Sample;
using Lintel.Authoring.Synthetic;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Tools.Checks;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;
using Xunit.Abstractions;
using Landblock = Lintel.World.Cells.Landblock;
using LandblockFaultKind = Lintel.World.Cells.LandblockFaultKind;

namespace Lintel.Authoring.Tests;

/// <summary>A 300-landblock synthetic world with few kinds (fast to write), built once for the tests.</summary>
public sealed class SynthWorldFixture : IDisposable
{
    public static readonly SyntheticWorldOptions Options = new() { Landblocks = 300, Seed = 7, BuildingKinds = 16, DungeonKinds = 3 };

    public SynthWorldFixture()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-synth-" + Guid.NewGuid().ToString("N"));
        Summary = SyntheticWorld.Write(Directory, Options);
    }

    public string Directory { get; }
    public SyntheticWorldSummary Summary { get; }

    public void Dispose()
    {
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}

public class SyntheticWorldTests : IClassFixture<SynthWorldFixture>
{
    private readonly SynthWorldFixture _w;
    private readonly ITestOutputHelper _out;

    public SyntheticWorldTests(SynthWorldFixture w, ITestOutputHelper output)
    {
        _w = w;
        _out = output;
    }

    [Fact]
    public void TheSameSeedGivesTheSameBytesAndAnotherSeedDoesNot()
    {
        var options = new SyntheticWorldOptions { Landblocks = 30, Seed = 3, BuildingKinds = 6, DungeonKinds = 1 };
        string a = Temp(), b = Temp(), c = Temp();
        try
        {
            SyntheticWorld.Write(a, options);
            SyntheticWorld.Write(b, options);
            SyntheticWorld.Write(c, options with { Seed = 4 });
            foreach (var name in new[] { DatWorldSource.CellDatName, DatWorldSource.PortalDatName })
                Assert.Equal(File.ReadAllBytes(Path.Combine(a, name)), File.ReadAllBytes(Path.Combine(b, name)));
            Assert.NotEqual(File.ReadAllBytes(Path.Combine(a, DatWorldSource.CellDatName)), File.ReadAllBytes(Path.Combine(c, DatWorldSource.CellDatName)));
        }
        finally
        {
            foreach (var d in new[] { a, b, c }) Directory.Delete(d, true);
        }

        static string Temp() => Path.Combine(Path.GetTempPath(), "lintel-synth-" + Guid.NewGuid().ToString("N"));
    }

    [Fact]
    public void ItHasRetailsShape()
    {
        using var cell = DatFile.Open(Path.Combine(_w.Directory, DatWorldSource.CellDatName));
        int blocks = 0, withBuildings = 0, withCells = 0, dungeons = 0, far = 0;
        var environments = new HashSet<ushort>();
        foreach (var e in cell.Entries().Where(e => (e.Id & 0xFFFF) == 0xFFFE))
        {
            blocks++;
            var info = cell.ReadRecord<LandBlockInfo>(e.Id);
            var block = cell.ReadRecord<LandBlock>(e.Id | 1);
            if (info.Buildings.Count > 0) withBuildings++;
            if (info.NumCells > 0) withCells++;
            if (info.NumCells > 0 && info.Buildings.Count == 0)
            {
                dungeons++;
                Assert.All(block.Height, h => Assert.Equal(0, h)); // retail's dungeon shape: flat all-zero terrain, no buildings
                Assert.InRange(info.NumCells, 30u, 200u);
            }
            for (int i = 0; i < info.NumCells; i++)
            {
                var env = cell.ReadRecord<EnvCell>(info.EnvCellId(i));
                environments.Add(env.EnvironmentId);
                var o = env.Position.Origin;
                if (o.X < 0 || o.X > 192 || o.Y < 0 || o.Y > 192) far++;
            }
        }
        Assert.Equal(300, blocks); // every landblock has its LandBlock and LandBlockInfo
        Assert.InRange(withBuildings / 300.0, 0.25, 0.42);
        Assert.True(dungeons >= 3, $"{dungeons} dungeons");
        Assert.True(withCells < blocks / 2, "most landblocks have no EnvCells");
        Assert.True(far > 0, "some dungeon rooms lie outside their block's square");
        Assert.True(environments.Count >= 15, $"{environments.Count} Environments in use");
        Assert.Equal(_w.Summary.EnvCells, cell.Entries().Count(e => (e.Id & 0xFFFF) is >= 0x0100 and <= 0xFFFD));
    }

    [Fact]
    public void ItVerifiesCleanAndEveryLandblockLoadsWithoutFaults()
    {
        using var source = DatWorldSource.Open(_w.Directory);
        Assert.True(DatVerifier.Verify(source.Cell).IsClean);
        Assert.True(DatVerifier.Verify(source.Portal).IsClean);
        var graph = new CellGraph(source);
        int cells = 0, buildings = 0, colliders = 0;
        foreach (var id in source.LandblockIds())
        {
            var lb = graph.GetLandblock(id)!;
            Assert.Empty(lb.Faults);
            cells += lb.EnvCells.Count;
            buildings += lb.Buildings.Count;
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++) colliders += lb.GetLandCell(cx, cy).StaticParts.Count + lb.GetLandCell(cx, cy).StaticShapes.Count;
        }
        Assert.Equal(_w.Summary.EnvCells, cells);
        Assert.Equal(_w.Summary.Buildings, buildings);
        Assert.True(colliders >= _w.Summary.Objects, "outdoor objects collide in the land cells they reach over");
    }

    [Fact]
    public void StreamingThroughASmallBudgetKeepsToItBuildsEachLandblocksOutdoorCollidersOnceAndEvictsIdleGeometry()
    {
        using var source = DatWorldSource.Open(_w.Directory);
        const long Budget = 6L << 20;
        var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = Budget });
        var ids = source.LandblockIds().ToList();
        foreach (var id in ids)
        {
            graph.GetLandblock(id);
            Assert.True(graph.LoadedBytes <= Budget, $"{graph.LoadedBytes:N0} bytes held after loading 0x{id:X4}");
        }
        var m = graph.Memory;
        _out.WriteLine($"{m} ; {graph.LoadedLandblocks.Count} landblocks loaded at the end, {source.OutdoorColliderBuilds} outdoor builds, {source.CachedGeometryEntries} cached entries");
        Assert.Equal(ids.Count, m.Loads);
        Assert.True(m.Evictions > 0);
        Assert.True(m.TrimSteps <= 4 * m.Loads, $"{m.TrimSteps} trim steps for {m.Loads} loads");
        Assert.True(graph.LoadedLandblocks.Count < ids.Count);
        // Row-by-row streaming: each landblock's outdoor colliders are built when first needed (by it or by a neighbour)
        // and reused by the other neighbours, not rebuilt for each of its 8 neighbours' loads.
        Assert.True(source.OutdoorColliderBuilds <= ids.Count * 3 / 2, $"{source.OutdoorColliderBuilds} outdoor builds for {ids.Count} landblocks");

        // With room for everything, each is built exactly once, and nothing is evicted.
        using var source2 = DatWorldSource.Open(_w.Directory);
        var all = new CellGraph(source2, new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });
        foreach (var id in ids) all.GetLandblock(id);
        Assert.Equal(ids.Count, source2.OutdoorColliderBuilds);
        Assert.Equal(0, all.Memory.Evictions);
        Assert.True(source.CachedGeometryEntries < source2.CachedGeometryEntries, "the small budget evicted idle geometry from the source's caches");
    }

    [Fact]
    public void WorldCheckFindsNothingToReport() => Assert.Empty(WorldChecker.Check(_w.Directory));

    [Fact]
    public void LandscapeSceneryIsGeneratedFromTheRegionsSceneTablesAndCollidesWhereRetailAllowsIt()
    {
        using var source = DatWorldSource.Open(_w.Directory);
        Assert.True(source.SceneTables.SceneTypeCount >= 3, "the Region has scene tables");
        var graph = new CellGraph(source, new CellGraphOptions { MemoryBudgetBytes = 16L << 20 });
        int blocks = 0, withScenery = 0, scenery = 0, trees = 0, rocks = 0, colliding = 0;
        foreach (var id in source.LandblockIds())
        {
            var lb = graph.GetLandblock(id)!;
            blocks++;
            scenery += lb.Scenery.Count;
            if (lb.Scenery.Count > 0) withScenery++;
            trees += lb.Scenery.Count(o => o.ModelId == SampleScenery.TreeSetup);
            rocks += lb.Scenery.Count(o => o.ModelId == SampleScenery.Rock);
            Assert.All(lb.Scenery, o => Assert.True(o.IsScenery));
            if (lb.EnvCells.Count > 0 && lb.Buildings.Count == 0) Assert.Empty(lb.Scenery); // a dungeon's flat, all-zero terrain has none
            // Retail init_buildings claims a building's land cell: no scenery stands in it.
            var claimed = lb.Buildings.Select(b => b.LandCell.CellPart).ToHashSet();
            Assert.DoesNotContain(lb.Scenery, o => claimed.Contains(CellId.LandCell(0, 0, (int)(o.Frame.Origin.X / 24), (int)(o.Frame.Origin.Y / 24)).CellPart));
            // Every generated tree trunk and rock collides in the land cell under it.
            foreach (var o in lb.Scenery)
            {
                var cell = lb.GetLandCell((int)(o.Frame.Origin.X / 24), (int)(o.Frame.Origin.Y / 24));
                if (cell.StaticParts.Any(part => part.GfxObjId is SampleScenery.Trunk or SampleScenery.Rock && Vector2Distance(part.Frame.Origin, o.Frame.Origin) < 0.01f)) colliding++;
            }
        }
        _out.WriteLine($"{scenery} scenery objects ({trees} trees, {rocks} rocks) on {withScenery} of {blocks} landblocks");
        Assert.True(trees > 0 && rocks > 0);
        Assert.True(withScenery > blocks / 3, $"scenery on {withScenery} of {blocks} landblocks");
        Assert.InRange(scenery / (double)blocks, 4, 200);
        Assert.Equal(scenery, colliding);
    }

    private static float Vector2Distance(System.Numerics.Vector3 a, System.Numerics.Vector3 b) => System.Numerics.Vector2.Distance(new(a.X, a.Y), new(b.X, b.Y));

    [Fact]
    public void AMissingCellAndAMissingModelLeaveOnlyThemselvesOutAndTheNeighboursLoadAsBefore()
    {
        // A building landblock inside the map (all 8 neighbours present), from the pristine world.
        ushort target;
        Dictionary<ushort, (int Cells, int Statics, int Scenery, int Buildings)> before;
        using (var source = DatWorldSource.Open(_w.Directory))
        {
            var ids = source.LandblockIds().ToHashSet();
            var graph = new CellGraph(source);
            target = ids.Order().First(id => Neighbours(id).All(ids.Contains) && graph.GetLandblock(id)!.Buildings.Count > 0 && graph.GetLandblock(id)!.EnvCells.Count >= 3);
            before = Neighbours(target).Append(target).ToDictionary(id => id, id => Counts(graph.GetLandblock(id)!));
        }
        var dir = Path.Combine(Path.GetTempPath(), "lintel-synth-damaged-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        try
        {
            foreach (var f in Directory.GetFiles(_w.Directory)) File.Copy(f, Path.Combine(dir, Path.GetFileName(f)));
            uint missingCell = (uint)target << 16 | 0x0101, infoId = (uint)target << 16 | 0xFFFE;
            const uint NoSuchModel = 0x01000BFF;
            using (var cell = DatEditor.Open(Path.Combine(dir, DatWorldSource.CellDatName)))
            {
                Assert.True(cell.Delete(missingCell));
                var info = DatRecord.Parse<LandBlockInfo>(cell.ReadBytes(infoId), infoId);
                info.Objects.Add(new Stab(NoSuchModel, new Frame(new System.Numerics.Vector3(5, 5, 30), System.Numerics.Quaternion.Identity)));
                cell.Put(info);
                cell.Commit();
            }
            using var damaged = DatWorldSource.Open(dir);
            var graph = new CellGraph(damaged);
            var block = graph.GetLandblock(target)!;
            Assert.Contains(block.Faults, f => f.Kind == LandblockFaultKind.MissingCell && f.Cell == new CellId(missingCell));
            Assert.Contains(block.Faults, f => f.Kind == LandblockFaultKind.DroppedObject && f.Message.Contains("0x01000BFF"));
            Assert.Equal(2, block.Faults.Count);
            var (cells, statics, sceneryCount, buildings) = before[target];
            Assert.Equal((cells - 1, statics, sceneryCount, buildings), Counts(block));
            Assert.Null(graph.GetEnvCell(new CellId(missingCell)));
            foreach (var n in Neighbours(target))
            {
                var lb = graph.GetLandblock(n)!;
                Assert.Empty(lb.Faults);
                Assert.Equal(before[n], Counts(lb));
            }
        }
        finally
        {
            Directory.Delete(dir, true);
        }

        static (int, int, int, int) Counts(Landblock lb) => (lb.EnvCells.Count, lb.Statics.Count, lb.Scenery.Count, lb.Buildings.Count);
        static IEnumerable<ushort> Neighbours(ushort id)
        {
            int x = id >> 8, y = id & 0xFF;
            for (int dx = -1; dx <= 1; dx++)
                for (int dy = -1; dy <= 1; dy++)
                    if ((dx, dy) != (0, 0) && x + dx is >= 0 and < 255 && y + dy is >= 0 and < 255) yield return (ushort)((x + dx) << 8 | (y + dy));
        }
    }
}
