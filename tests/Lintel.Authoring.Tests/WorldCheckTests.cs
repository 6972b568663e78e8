using System.Numerics;
using Lintel.Authoring.Sample;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Tools.Checks;
using Xunit;

namespace Lintel.Authoring.Tests;

/// <summary>The sample world (with a grid dungeon), written once; each test plants defects in a copy of its dats.</summary>
public sealed class CheckedWorld : IDisposable
{
    public CheckedWorld()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-check-" + Guid.NewGuid().ToString("N"));
        SampleWorld.Build(Directory, new SampleWorldOptions { GridSize = 12, CorridorLength = 40 });
    }

    public string Directory { get; }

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

/// <summary>`world check`'s library: clean on what Lintel writes, and each planted defect is reported as exactly that.</summary>
public sealed class WorldCheckTests : IClassFixture<CheckedWorld>, IDisposable
{
    private readonly CheckedWorld _world;
    private readonly List<string> _copies = [];

    public WorldCheckTests(CheckedWorld world) => _world = world;

    public void Dispose()
    {
        foreach (var dir in _copies)
        {
            try
            {
                Directory.Delete(dir, true);
            }
            catch (IOException)
            {
            }
        }
    }

    /// <summary>A copy of the world with <paramref name="edit"/> applied to the named dat, then checked.</summary>
    private IReadOnlyList<WorldFinding> Planted(string dat, Action<DatEditor> edit) => WorldChecker.Check(PlantedCopy(dat, edit));

    /// <summary>A copy of the world with <paramref name="edit"/> applied to the named dat (deleted with the test).</summary>
    private string PlantedCopy(string dat, Action<DatEditor> edit)
    {
        var dir = Path.Combine(Path.GetTempPath(), "lintel-check-copy-" + Guid.NewGuid().ToString("N"));
        _copies.Add(dir);
        Directory.CreateDirectory(dir);
        foreach (var f in Directory.GetFiles(_world.Directory)) File.Copy(f, Path.Combine(dir, Path.GetFileName(f)));
        using (var editor = DatEditor.Open(Path.Combine(dir, dat)))
        {
            edit(editor);
            editor.Commit();
        }
        return dir;
    }

    [Fact]
    public void TheReportIsTheSameOnOneThreadAsOnEveryCoreAndProgressReachesEveryRecord()
    {
        // Defects in several landblocks and in the portal dat: the cottage's cellar gone, a dungeon room's stab list
        // naming a cell that does not exist, the well-head's surface dangling.
        var dir = PlantedCopy(Cell, e =>
        {
            e.Delete(Cellar);
            var crypt = Get<Lintel.Dat.Records.EnvCell>(e, Crypt);
            crypt.VisibleCells = [.. crypt.VisibleCells, 0x0FFF];
            e.Put(crypt);
        });
        using (var editor = DatEditor.Open(Path.Combine(dir, Portal)))
        {
            var g = Get<GfxObj>(editor, WellHead);
            g.Surfaces = [0x0800BEEF];
            editor.Put(g);
            editor.Commit();
        }
        var reports = new List<(int Done, int Total)>();
        var one = WorldChecker.Check(dir, new WorldCheckOptions { Parallelism = 1 });
        var every = WorldChecker.Check(dir, new WorldCheckOptions { Parallelism = 2, Progress = new SyncProgress(reports.Add) });
        Assert.Equal(one, every);
        Assert.Contains(every, f => f.RecordId == Stairs && f.Kind == FindingKind.MissingCell);
        Assert.Contains(every, f => f.RecordId == Crypt && f.Kind == FindingKind.StabMissing);
        Assert.Contains(every, f => f.RecordId == WellHead && f.Kind == FindingKind.DanglingId);
        Assert.NotEmpty(reports);
        Assert.Equal(reports[^1].Total, reports[^1].Done);
        using var cell = DatFile.Open(Path.Combine(dir, Cell));
        using var portal = DatFile.Open(Path.Combine(dir, Portal));
        Assert.Equal(cell.Count + portal.Count, reports[^1].Total);
        Assert.True(reports.Zip(reports.Skip(1)).All(p => p.First.Done <= p.Second.Done), "progress only goes forward");
    }

    /// <summary>An IProgress that reports on the caller's thread (Progress&lt;T&gt; posts to the thread pool).</summary>
    private sealed class SyncProgress(Action<(int, int)> report) : IProgress<(int Done, int Total)>
    {
        public void Report((int Done, int Total) value) => report(value);
    }

    private static T Get<T>(DatEditor e, uint id)
        where T : IDatRecord<T> => DatRecord.Parse<T>(e.ReadBytes(id), id);

    private const string Cell = "client_cell_1.dat", Portal = "client_portal.dat";
    private const uint WellHead = 0x01000B02, Vestibule = 0xA9B40100, Main = 0xA9B40101, Stairs = 0xA9B40102, Cellar = 0xA9B40103, Crypt = 0x01F00107;

    [Fact]
    public void TheSampleWorldWithItsGridIsClean() => Assert.Empty(WorldChecker.Check(_world.Directory));

    [Fact]
    public void ALeafPhysicsRootIsReportedOnItsGfxObj()
    {
        var findings = Planted(Portal, e =>
        {
            var g = Get<GfxObj>(e, WellHead);
            g.PhysicsBsp = new BspNode { Tag = BspTag.LEAF, BoundingSphere = g.PhysicsBsp!.BoundingSphere, PolygonIds = [.. g.PhysicsPolygons.Select(p => p.Id)] };
            e.Put(g);
        });
        var f = Assert.Single(findings);
        Assert.Equal((WellHead, FindingKind.LeafBspRoot), (f.RecordId, f.Kind));
        Assert.Contains("Physics", f.Message);
    }

    [Fact]
    public void AOneChildPhysicsNodeIsReported()
    {
        var findings = Planted(Portal, e =>
        {
            var g = Get<GfxObj>(e, WellHead);
            var root = g.PhysicsBsp!;
            root.Tag = BspTag.BpnN; // drop the positive (outside) leaf
            root.PositiveChild = null;
            e.Put(g);
        });
        var f = Assert.Single(findings);
        Assert.Equal((WellHead, FindingKind.PhysicsBspOneChild), (f.RecordId, f.Kind));
    }

    [Fact]
    public void ADanglingSurfaceIsReportedOnItsGfxObj()
    {
        var findings = Planted(Portal, e =>
        {
            var g = Get<GfxObj>(e, WellHead);
            g.Surfaces = [0x0800BEEF];
            e.Put(g);
        });
        var f = Assert.Single(findings);
        Assert.Equal((WellHead, FindingKind.DanglingId), (f.RecordId, f.Kind));
        Assert.Contains("0x0800BEEF", f.Message);
    }

    [Fact]
    public void APortalWhoseNeighbourDoesNotPointBackIsReportedFromBothSides()
    {
        var findings = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Main);
            Assert.Single(c.Portals, p => p.OtherCellId == 0x0102);
            int toStairs = Array.FindIndex(c.Portals, p => p.OtherCellId == 0x0102);
            c.Portals[toStairs] = c.Portals[toStairs] with { OtherPortalId = 7 }; // the stairs have two portals
            e.Put(c);
        });
        Assert.Equal([(Main, FindingKind.PortalMismatch), (Stairs, FindingKind.PortalMismatch)], findings.Select(f => (f.RecordId, f.Kind)));
    }

    [Fact]
    public void PortalSideFlagsThatDisagreeAreReported()
    {
        var findings = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Main);
            Assert.Single(c.Portals, p => p.OtherCellId == 0x0102);
            int toStairs = Array.FindIndex(c.Portals, p => p.OtherCellId == 0x0102);
            c.Portals[toStairs] = c.Portals[toStairs] with { Flags = c.Portals[toStairs].Flags ^ (PortalFlags)0x2 }; // flips portal_side on one side only
            e.Put(c);
        });
        Assert.Equal([(Main, FindingKind.PortalMismatch), (Stairs, FindingKind.PortalMismatch)], findings.Select(f => (f.RecordId, f.Kind)));
        Assert.All(findings, f => Assert.Contains("portal_side", f.Message));
    }

    [Fact]
    public void AStabListNamingAMissingCellIsReported()
    {
        var findings = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Vestibule);
            c.VisibleCells = [.. c.VisibleCells, 0x0177];
            e.Put(c);
        });
        var f = Assert.Single(findings);
        Assert.Equal((Vestibule, FindingKind.StabMissing), (f.RecordId, f.Kind));
        Assert.Contains("0xA9B40177", f.Message);
    }

    [Fact]
    public void AMissingCellStructureAndAMissingSurfaceAreReportedOnTheEnvCell()
    {
        var noStruct = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Cellar);
            c.CellStructure = 99;
            e.Put(c);
        });
        var f = Assert.Single(noStruct);
        Assert.Equal((Cellar, FindingKind.CellStructure), (f.RecordId, f.Kind));
        Assert.Contains("no cell structure 99", f.Message);
        var noSurface = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Cellar);
            c.Surfaces[0] = 0xBEEF;
            e.Put(c);
        });
        f = Assert.Single(noSurface);
        Assert.Equal((Cellar, FindingKind.CellStructure), (f.RecordId, f.Kind));
        Assert.Contains("0x0800BEEF", f.Message);
    }

    [Fact]
    public void APortalToAMissingCellIsReportedNamingBothIds()
    {
        var findings = Planted(Cell, e => e.Delete(Cellar));
        var missing = Assert.Single(findings, f => f.Kind == FindingKind.MissingCell);
        Assert.Equal(Stairs, missing.RecordId);
        Assert.Contains("0xA9B40103", missing.Message);
        // The landblock's count no longer matches the cells held (issue 25), and the cottage's other rooms still list the
        // cellar in their stab lists: both are reported too, and nothing else.
        var count = Assert.Single(findings, f => f.Kind == FindingKind.CellCount);
        Assert.Equal(0xA9B4FFFEu, count.RecordId);
        Assert.All(findings.Where(f => f != count), f => Assert.True(f.Kind is FindingKind.MissingCell or FindingKind.StabMissing && f.Message.Contains("0xA9B40103"), f.ToString()));
    }

    [Fact]
    public void TheHumanWithoutPartsIsReported()
    {
        var findings = Planted(Portal, e =>
        {
            var s = Get<Setup>(e, 0x02000001);
            s.Parts = [];
            s.Flags = SetupFlags.None;
            s.DefaultScales = [];
            s.PlacementFrames = [];
            e.Put(s);
        });
        var f = Assert.Single(findings);
        Assert.Equal((0x02000001u, FindingKind.CreatureWithoutParts), (f.RecordId, f.Kind));
    }

    [Fact]
    public void NonFiniteAndZeroLengthFramesAreReported()
    {
        var nan = Planted(Cell, e =>
        {
            var info = Get<LandBlockInfo>(e, 0xA9B4FFFE);
            info.Objects[0].Frame = info.Objects[0].Frame with { Origin = new Vector3(float.NaN, 1, 2) };
            e.Put(info);
        });
        var f = Assert.Single(nan);
        Assert.Equal((0xA9B4FFFEu, FindingKind.BadFrame), (f.RecordId, f.Kind));
        var zero = Planted(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Crypt);
            c.StaticObjects[0].Frame = c.StaticObjects[0].Frame with { Orientation = default };
            e.Put(c);
        });
        f = Assert.Single(zero);
        Assert.Equal((Crypt, FindingKind.BadFrame), (f.RecordId, f.Kind));
        Assert.Contains("zero-length", f.Message);
    }

    [Fact]
    public void RegionTablesIndexingPastTheirEndsAndMissingScenesAreReported()
    {
        var findings = Planted(Portal, e =>
        {
            var r = Get<Region>(e, Region.DefaultId);
            r.Terrain.TerrainTypes[3].SceneTypes.Add(77);
            r.Scene!.SceneTypes[2].Scenes.Add(0x12000099);
            e.Put(r);
        });
        Assert.Equal(2, findings.Count);
        Assert.All(findings, f => Assert.Equal(Region.DefaultId, f.RecordId));
        Assert.Contains(findings, f => f.Kind == FindingKind.Region && f.Message.Contains("scene type 77"));
        Assert.Contains(findings, f => f.Kind == FindingKind.DanglingId && f.Message.Contains("0x12000099"));
    }

    [Fact]
    public void ASkyObjectNamingAMissingModelIsReported()
    {
        var findings = Planted(Portal, e =>
        {
            var r = Get<Region>(e, Region.DefaultId);
            var day = r.Sky!.DayGroups[0];
            day.SkyObjects[1].DefaultGfxObjId = 0x0100BEEF;
            day.SkyTimes[2].SkyObjectReplaces.Add(new SkyObjectReplace { ObjectIndex = 0, GfxObjId = 0x0100CAFE });
            e.Put(r);
        });
        Assert.Equal(2, findings.Count);
        Assert.All(findings, f => Assert.Equal((Region.DefaultId, FindingKind.DanglingId), (f.RecordId, f.Kind)));
        Assert.Contains(findings, f => f.Message.Contains("sky object 1 0x0100BEEF"));
        Assert.Contains(findings, f => f.Message.Contains("sky object 0 at 0.5 of the day 0x0100CAFE"));
    }

    [Fact]
    public void ASceneNamingAMissingModelIsReported()
    {
        var findings = Planted(Portal, e =>
        {
            var s = Get<Scene>(e, 0x12000003);
            s.Objects[0].ObjectId = 0x0100BEEF;
            e.Put(s);
        });
        var f = Assert.Single(findings);
        Assert.Equal((0x12000003u, FindingKind.DanglingId), (f.RecordId, f.Kind));
    }

    [Fact]
    public void AnUnreadableRecordIsAFindingNotAnException()
    {
        var findings = Planted(Portal, e =>
        {
            var bytes = e.ReadBytes(WellHead);
            e.Put(WellHead, bytes.AsSpan(0, bytes.Length / 2));
        });
        var f = Assert.Single(findings);
        Assert.Equal((WellHead, FindingKind.Unreadable), (f.RecordId, f.Kind));
    }

    // ---- issue 25 item 3: what other readers trip on ----

    private const uint Block = 0xA9B4FFFF, Info = 0xA9B4FFFE;

    [Fact]
    public void HasObjectsDisagreeingWithTheLandBlockInfoIsReportedBothWays()
    {
        var cleared = Planted(Cell, e =>
        {
            var lb = Get<LandBlock>(e, Block);
            lb.HasObjects = 0;
            e.Put(lb);
        });
        var f = Assert.Single(cleared);
        Assert.Equal((Block, FindingKind.HasObjects), (f.RecordId, f.Kind));
        Assert.Contains("never load its buildings", f.Message);
        // A landblock without a LandBlockInfo (the sample's neighbours are terrain only) that claims objects.
        uint bare = 0;
        var set = Planted(Cell, e =>
        {
            bare = e.Ids().First(id => (id & 0xFFFF) == 0xFFFF && id != 0xFFFFFFFF && !e.Contains((id & 0xFFFF0000) | 0xFFFE));
            var lb = Get<LandBlock>(e, bare);
            lb.HasObjects = 1;
            e.Put(lb);
        });
        f = Assert.Single(set);
        Assert.Equal((bare, FindingKind.HasObjects), (f.RecordId, f.Kind));
        Assert.Contains("no LandBlockInfo", f.Message);
    }

    [Fact]
    public void ASceneSlotPastItsTerrainTypesListIsReportedWithTheVertex()
    {
        var findings = Planted(Cell, e =>
        {
            var lb = Get<LandBlock>(e, Block);
            lb.Terrain[10] = TerrainWord.Make(0, 1, 7); // grass lists 3 scene types (none, woodland, rocky)
            lb.Terrain[11] = TerrainWord.Make(0, 1, 31);
            e.Put(lb);
        });
        var f = Assert.Single(findings);
        Assert.Equal((Block, FindingKind.TerrainScene), (f.RecordId, f.Kind));
        Assert.Contains("2 terrain word(s) carry a scene slot past their terrain type's list", f.Message);
        Assert.Contains("vertex (1, 1)", f.Message);
        Assert.Contains("slot 7 of terrain type 1, which lists 3", f.Message);
    }

    [Fact]
    public void SceneryBitsOverAnEmptySceneListAreReportedOnEveryLandblockThatHasThem()
    {
        // The Region an older import wrote: terrain types with no scene types at all, while terrain words carry slot 0.
        var findings = Planted(Portal, e =>
        {
            var r = Get<Region>(e, Region.DefaultId);
            foreach (var t in r.Terrain.TerrainTypes) t.SceneTypes.Clear();
            e.Put(r);
        });
        Assert.NotEmpty(findings);
        Assert.All(findings, f => Assert.Equal(FindingKind.TerrainScene, f.Kind));
        Assert.All(findings, f => Assert.Contains("scene list is empty", f.Message));
        Assert.Contains(findings, f => f.RecordId == Block);
    }

    [Fact]
    public void NumCellsDisagreeingWithTheEnvCellsHeldIsReported()
    {
        uint count = 0;
        var findings = Planted(Cell, e =>
        {
            var info = Get<LandBlockInfo>(e, Info);
            count = info.NumCells;
            info.NumCells += 3;
            e.Put(info);
        });
        var f = Assert.Single(findings);
        Assert.Equal((Info, FindingKind.CellCount), (f.RecordId, f.Kind));
        Assert.Contains($"NumCells is {count + 3} but the dat holds {count} EnvCells", f.Message);
    }

    [Fact]
    public void InAnImportAStabIdOfACellItDoesNotHoldIsANoteNotADefect()
    {
        var dir = PlantedCopy(Cell, e =>
        {
            var c = Get<Lintel.Dat.Records.EnvCell>(e, Vestibule);
            c.VisibleCells = [.. c.VisibleCells, 0x0177];
            e.Put(c);
        });
        var f = Assert.Single(WorldChecker.Check(dir, new WorldCheckOptions { Import = true }));
        Assert.Equal((Vestibule, FindingKind.StabOutsideImport), (f.RecordId, f.Kind));
        Assert.True(f.IsNote);
        Assert.Contains("0xA9B40177, which the import does not hold", f.Message);
        Assert.Contains("(note)", f.ToString());
        // The same world not marked as an import: a defect.
        Assert.False(Assert.Single(WorldChecker.Check(dir)).IsNote);
    }
}
