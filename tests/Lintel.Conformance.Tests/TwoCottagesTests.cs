using System.Numerics;
using System.Text.Json.Nodes;
using Lintel.Authoring.Import;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Samples;
using Lintel.Scenarios;
using Lintel.Tools.Checks;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Conformance.Tests;

/// <summary>
/// The real cottage imported twice into landblock 0xA9B4 in one run (issue 25 item 1): the fixture folder as dumped, and
/// a second folder holding a copy of its cells renumbered 0x0160–0x016F (ids +0x20, in portals and stab lists too) and
/// turned to stand elsewhere in the landblock, as a second real building of the landblock would be dumped.
/// </summary>
public class TwoCottagesWorld : IDisposable
{
    public const ushort Landblock = 0xA9B4;
    public const uint Shift = 0x20;

    /// <summary>The landblock the second cottage is dumped in.</summary>
    public ushort SecondLandblock { get; }

    /// <summary>The second cottage's frame: turned 90° about z (the first stands at 180°) at (62, 130, 94): its doors in the land cell of its origin, which holds the building (retail CSortCell).</summary>
    public static readonly Vector3 SecondOrigin = new(62, 130, 94);

    public TwoCottagesWorld()
        : this(Landblock)
    {
    }

    protected TwoCottagesWorld(ushort secondLandblock)
    {
        SecondLandblock = secondLandblock;
        var fixture = Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg");
        Root = Path.Combine(Path.GetTempPath(), "lintel-two-cottages-" + Guid.NewGuid().ToString("N"));
        CopyFolder = Path.Combine(Root, "second");
        Directory = Path.Combine(Root, "world");
        WriteSecondCopy(fixture, CopyFolder, secondLandblock);
        Imported = OpenAcImport.FromFolders([fixture, CopyFolder]);
        Imported.Write(Directory);
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
        Manifest = WorldManifest.TryLoadFrom(Directory)!;
        Assets = new DatAssetSource(Source.Records);
    }

    public string Root { get; }
    public string CopyFolder { get; }
    public string Directory { get; }
    public ImportedWorld Imported { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }
    public WorldManifest Manifest { get; }
    public DatAssetSource Assets { get; }

    public Lintel.World.Cells.Landblock Block => Graph.GetLandblock(Landblock)!;

    /// <summary>Cell <paramref name="part"/> of cottage <paramref name="cottage"/> (1: as dumped, 2: the copy).</summary>
    public CellId Cell(int cottage, uint part) => new(((uint)(cottage == 2 ? SecondLandblock : Landblock) << 16) | (part + (cottage == 2 ? Shift : 0)));

    /// <summary>The manifest's place on the floor of <paramref name="cell"/>: cell.NNNN, or cell.XXYYNNNN when the import spans landblocks.</summary>
    public string CellPlace(CellId cell) => SecondLandblock == Landblock ? $"cell.{cell.CellPart:X4}" : $"cell.{cell.Value:X8}";

    /// <summary>Every cell dump of <paramref name="fixture"/> as OpenAC would dump the same cells renumbered and turned (the shell dump is not copied: the fixture's fits both).</summary>
    private static void WriteSecondCopy(string fixture, string into, ushort landblock)
    {
        System.IO.Directory.CreateDirectory(into);
        var world = new Matrix4x4(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, SecondOrigin.X, SecondOrigin.Y, SecondOrigin.Z, 1); // row vectors: x → y
        Matrix4x4.Invert(world, out var inverse);
        static uint Renumber(uint part) => part is 0xFFFF ? part : part + Shift;
        foreach (var file in System.IO.Directory.GetFiles(fixture, "0x*.json", SearchOption.AllDirectories).Where(f => !f.EndsWith(".gfxobj.json", StringComparison.Ordinal)))
        {
            var root = JsonNode.Parse(File.ReadAllText(file))!.AsObject();
            uint id = root["CellId"]!.GetValue<uint>();
            uint renumbered = ((uint)landblock << 16) | Renumber(id & 0xFFFF);
            root["CellId"] = renumbered;
            root["WorldTransform"] = Json(world);
            root["InverseWorldTransform"] = Json(inverse);
            foreach (var portal in root["Portals"]!.AsArray()) portal!["OtherCellId"] = Renumber(portal["OtherCellId"]!.GetValue<uint>());
            var stabs = root["VisibleCellIds"]!.AsArray();
            for (int i = 0; i < stabs.Count; i++)
            {
                uint s = stabs[i]!.GetValue<uint>();
                stabs[i] = ((uint)landblock << 16) | Renumber(s & 0xFFFF);
            }
            File.WriteAllText(Path.Combine(into, $"0x{renumbered:X8}.json"), root.ToJsonString());
        }
    }

    private static JsonObject Json(Matrix4x4 m)
    {
        var o = new JsonObject();
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) o[$"M{r + 1}{c + 1}"] = m[r, c];
        return o;
    }

    public void Dispose()
    {
        GC.SuppressFinalize(this);
        Source.Dispose();
        try
        {
            System.IO.Directory.Delete(Root, true);
        }
        catch (IOException)
        {
        }
    }
}

/// <summary>Two buildings of one landblock imported together: each is its own building, walks, checks clean and renders through its own door.</summary>
public class TwoCottagesTests(TwoCottagesWorld w, ITestOutputHelper output) : IClassFixture<TwoCottagesWorld>
{
    private static readonly uint[] ExitParts = [0x0145, 0x014C, 0x014E, 0x014F];

    [Fact]
    public void EachCottageIsABuildingWithItsOwnDoorsAndShellAndTheRecordsAreRetailShaped()
    {
        Assert.Equal(32, w.Block.EnvCells.Count);
        Assert.Equal(2, w.Block.Buildings.Count);
        for (int cottage = 1; cottage <= 2; cottage++)
        {
            var building = w.Block.Buildings[cottage - 1];
            Assert.Equal(0x01000A2Bu, building.ModelId);
            Assert.Equal(ExitParts.Select(p => w.Cell(cottage, p)), building.Portals.Select(p => p.OtherCell));
            foreach (var door in building.Portals)
                Assert.True(w.Block.GetEnvCell(door.OtherCell)!.Portals[door.OtherPortalIndex].ExitsToOutside);
        }
        Assert.Equal(new Vector3(130.5f, 11.5f, 94), w.Block.Buildings[0].Frame.Origin);
        Assert.Equal(TwoCottagesWorld.SecondOrigin, w.Block.Buildings[1].Frame.Origin);
        // No portal joins the two: each cell's neighbours are of its own cottage.
        foreach (var cell in w.Block.EnvCells)
            foreach (var p in cell.Portals.Where(p => !p.ExitsToOutside))
                Assert.Equal(cell.Id.CellPart >= 0x0160, p.OtherCell.CellPart >= 0x0160);
        using var dat = DatFile.Open(Path.Combine(w.Directory, "client_cell_1.dat"));
        Assert.Equal(32u, dat.ReadRecord<LandBlockInfo>(0xA9B4FFFE).NumCells);
        Assert.Equal(1u, dat.ReadRecord<LandBlock>(0xA9B4FFFF).HasObjects);
        Assert.Contains(w.Manifest.Places, p => p.Name == "street.door.2");
        Assert.Equal("openac", w.Manifest.Import);
    }

    [Fact]
    public void BothCottagesAreCleanForWorldCheckAndPvsCheckAndRetailsOutsideIdsAreNotes()
    {
        var problems = WorldAudit.Problems(w.Directory);
        foreach (var p in problems.Take(20)) output.WriteLine(p);
        Assert.Empty(problems);
        var findings = WorldChecker.Check(w.Directory, new WorldCheckOptions { Import = true });
        Assert.NotEmpty(findings);
        Assert.All(findings, f => Assert.Equal(FindingKind.StabOutsideImport, f.Kind));
        // Retail's lists name 0x013F and 0x0150, which neither folder holds (0x015F and 0x0170 in the copy).
        Assert.All(findings, f => Assert.Matches("0xA9B4(013F|0150|015F|0170)", f.Message));
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    public void ABodyWalksInThroughEachStreetDoorAndBackOut(int cottage)
    {
        string suffix = cottage == 1 ? "" : ".2";
        var room = w.Cell(cottage, 0x0143);
        var scenario = new WalkScenario
        {
            Name = $"cottage-{cottage}-door",
            StartPlace = "street.door" + suffix,
            Legs = [new WalkLeg { ToPlace = w.CellPlace(room), Ticks = 600 }, new WalkLeg { ToPlace = "street.door" + suffix, Ticks = 600 }],
        };
        var shape = BodyShape.FromSetup(w.Source.Portal.ReadRecord<Setup>(0x02000001));
        var result = new WalkRunner(w.Graph, w.Manifest, shape).Run(scenario, MembershipMode.Swept);
        output.WriteLine(string.Join(", ", result.CellChanges.Select(c => $"{c.Tick}: {c.From}→{c.To}")));
        Assert.Equal(4, result.CellChanges.Count);
        Assert.Contains(w.Cell(cottage, 0x0145), result.VisitedCells);
        Assert.Contains(room, result.VisitedCells);
        Assert.All(result.VisitedCells.Where(c => c.IsEnvCell), c => Assert.Equal(cottage == 2, c.CellPart >= 0x0160));
        Assert.Equal(cottage == 2 ? w.SecondLandblock : TwoCottagesWorld.Landblock, result.FinalCell.Landblock);
        Assert.True(result.FinalCell.IsLandCell, $"ends in {result.FinalCell}");
        Assert.Equal(0, result.SpuriousChanges);
        Assert.True(result.MaxPenetration <= 0.001f, $"penetration {result.MaxPenetration * 1000:F2} mm");
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    public void FromEachStreetTheCottagesInteriorIsDrawnThroughItsOwnDoor(int cottage)
    {
        var v = w.Manifest.FindView("door-from-street" + (cottage == 1 ? "" : ".2"))!;
        var camera = new Camera(v.CellId.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, v.Fov, 16f / 9);
        var plan = new PView(w.Graph).BuildFrame(camera, v.CellId);
        Assert.True(plan.Root.IsLandCell);
        var drawn = plan.VisibleCells.Where(c => c.IsEnvCell).ToList();
        Assert.Contains(w.Cell(cottage, 0x0145), drawn);
        Assert.Contains(w.Cell(cottage, 0x0143), drawn);
        output.WriteLine($"drawn: {string.Join(" ", drawn)}");
        var frame = new FrameRenderer(w.Graph, w.Assets).Render(plan, 192, 108);
        int own = 0, other = 0, clear = frame.Count(PixelSource.Clear);
        for (int y = 0; y < frame.Height; y++)
            for (int x = 0; x < frame.Width; x++)
            {
                var c = new CellId(frame.CellAt(x, y));
                if (!c.IsEnvCell || c.Landblock != TwoCottagesWorld.Landblock) continue;
                if (c.CellPart >= 0x0160 == (cottage == 2)) own++;
                else other++;
            }
        output.WriteLine($"cottage {cottage}: {own} pixels of its interior, {other} of the other's, {clear} clear");
        Assert.True(own >= 200, $"only {own} pixels of the interior through the door");
        // The other cottage stands 140 m off; from the second's street it shows a few pixels through its own back door.
        Assert.True(other <= 10, $"{other} pixels of the other cottage's interior");
        Assert.Equal(0, clear);
    }
}

/// <summary>The same pair with the second cottage dumped in the next landblock north, 0xA9B5: several landblocks in one run.</summary>
public sealed class CottagesInTwoLandblocksWorld : TwoCottagesWorld
{
    public CottagesInTwoLandblocksWorld()
        : base(0xA9B5)
    {
    }
}

/// <summary>Issue 25 item 1 across landblocks: each landblock gets its building, and both walk and check clean.</summary>
public class CottagesInTwoLandblocksTests(CottagesInTwoLandblocksWorld w, ITestOutputHelper output) : IClassFixture<CottagesInTwoLandblocksWorld>
{
    [Fact]
    public void EachLandblockHoldsItsCottageAndTheWorldIsClean()
    {
        foreach (var (block, first) in new[] { (TwoCottagesWorld.Landblock, 0x0140u), (w.SecondLandblock, 0x0160u) })
        {
            var b = w.Graph.GetLandblock(block)!;
            Assert.Equal(16, b.EnvCells.Count);
            Assert.Equal(Enumerable.Range((int)first, 16).Select(p => (ushort)p), b.EnvCells.Select(c => c.Id.CellPart).Order());
            Assert.Single(b.Buildings);
        }
        Assert.NotNull(w.Manifest.FindPlace("cell.A9B50163"));
        var problems = WorldAudit.Problems(w.Directory);
        foreach (var p in problems.Take(20)) output.WriteLine(p);
        Assert.Empty(problems);
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    public void ABodyWalksInThroughEachStreetDoorAndBackOut(int cottage) => new TwoCottagesTests(w, output).ABodyWalksInThroughEachStreetDoorAndBackOut(cottage);
}
