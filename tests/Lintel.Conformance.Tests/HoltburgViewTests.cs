using System.Numerics;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using StbImageSharp;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>The real Holtburg cottage: standing on its portals, PView from inside and from the street, golden renders.</summary>
public class HoltburgViewTests : IClassFixture<HoltburgWorld>
{
    private const int W = 320, H = 180;
    private readonly HoltburgWorld _w;

    public HoltburgViewTests(HoltburgWorld w) => _w = w;

    /// <summary>Every portal a body can stand across (upright, reaching down to a floor): cell, portal index, the point on its floor line.</summary>
    public static IEnumerable<(EnvCell Cell, int Portal, Vector3 Foot)> StandablePortals(HoltburgWorld w)
    {
        foreach (var cell in w.Cells)
            for (int i = 0; i < cell.Portals.Count; i++)
            {
                var poly = cell.Structure.PortalPolygons[cell.Portals[i].PolygonIndex];
                if (MathF.Abs(cell.Frame.LocalToGlobalVector(poly.Plane.Normal).Z) > 0.5f) continue; // a hatch: nothing to stand on
                var v = poly.Vertices.Select(cell.Frame.LocalToGlobal).ToArray();
                var centre = v.Aggregate(Vector3.Zero, (a, p) => a + p) / v.Length;
                float bottom = v.Min(p => p.Z);
                if (v.Max(p => p.Z) - bottom < 1.9f) continue; // a window or a low opening: the body does not fit through
                yield return (cell, i, new Vector3(centre.X, centre.Y, bottom));
            }
    }

    [Fact]
    public void StandingStillOnEachPortalForThreeHundredTicksChangesNothing()
    {
        var shape = BodyShape.FromSetup(_w.Source.Portal.ReadRecord<Lintel.Dat.Records.Setup>(0x02000001));
        int portals = 0;
        foreach (var (cell, index, foot) in StandablePortals(_w))
        {
            var body = new PhysicsBody(_w.Graph, shape);
            // At rest on the threshold: the human's foot sphere dips (radius − centre height, 5 mm) below its origin.
            body.Place(new Position(cell.Id, foot + new Vector3(0, 0, shape.Foot.Radius - shape.Foot.Center.Z)));
            for (int t = 0; t < 10; t++) body.Tick(1 / 30.0, Vector3.Zero); // settle onto the floor
            var settled = body.Position;
            var changes = new List<CellChangedEventArgs>();
            body.CellChanged += (_, e) => changes.Add(e);
            for (int t = 0; t < 300; t++) body.Tick(1 / 30.0, Vector3.Zero);
            Assert.True(changes.Count == 0, $"{cell.Id} portal {index}: {changes.Count} cell changes standing still ({string.Join(", ", changes.Select(c => $"{c.OldCell}→{c.NewCell}"))})");
            Assert.Equal(settled.Cell, body.Position.Cell);
            Assert.True(Vector3.Distance(settled.Origin, body.Position.Origin) < 1e-4f, $"{cell.Id} portal {index}: drifted from {settled.Origin} to {body.Position.Origin}");
            portals++;
        }
        Assert.True(portals >= 8, $"only {portals} portals to stand on");
    }

    [Fact]
    public void FromInsideTheLandscapeShowsThroughTheStreetDoorAndTheDoorCellIsDrawn()
    {
        var (camera, root) = _w.View("door-from-inside");
        var plan = new PView(_w.Graph).BuildFrame(camera, root);
        Assert.True(plan.Root.IsEnvCell);
        Assert.True(plan.LandscapeDrawn);
        var drawn = plan.Steps.Where(s => s.Kind == PlanStepKind.Cell).Select(s => s.Cell).ToList();
        Assert.Contains(new CellId(0xA9B40145), drawn);
        var stab = _w.Block.GetEnvCell(root)!.StabList.Append(root).ToHashSet();
        Assert.All(drawn, c => Assert.Contains(c, stab)); // PView stays within the stab list
    }

    [Fact]
    public void FromTheStreetTheInteriorIsDrawnThroughTheDoor()
    {
        var (camera, root) = _w.View("door-from-street");
        var plan = new PView(_w.Graph).BuildFrame(camera, root);
        Assert.True(plan.Root.IsLandCell);
        var drawn = plan.Steps.Where(s => s.Kind == PlanStepKind.Cell).Select(s => s.Cell).ToList();
        Assert.Contains(new CellId(0xA9B40145), drawn);
        Assert.Contains(new CellId(0xA9B40143), drawn);
    }

    public static TheoryData<string> Views => new("door-from-street", "door-from-inside");

    [Theory]
    [MemberData(nameof(Views))]
    public void TheRealCottageViewMatchesItsGoldenImage(string view)
    {
        var (_, frame) = _w.Render(view, W, H);
        Assert.Empty(frame.Problems);
        string name = "holtburg-" + view;
        if (Environment.GetEnvironmentVariable("LINTEL_UPDATE_GOLDEN") == "1")
        {
            PngFile.Write(Path.Combine(RepoGoldenFolder(), name + ".png"), frame.Color);
            return;
        }
        var path = Path.Combine(AppContext.BaseDirectory, "golden", name + ".png");
        Assert.True(File.Exists(path), $"no golden image for {name}; generate it with LINTEL_UPDATE_GOLDEN=1 (see GoldenImageTests)");
        var golden = ImageResult.FromMemory(File.ReadAllBytes(path), ColorComponents.RedGreenBlueAlpha);
        var expected = new Lintel.Dat.Textures.RgbaImage(golden.Width, golden.Height, golden.Data);
        var result = ImageComparison.Compare(expected, frame.Color, new ImageComparisonOptions { ChannelTolerance = 8, MaxDifferingFraction = 0.01 });
        Assert.True(result.Passed, $"{name}: {result.Report}");
    }

    private static string RepoGoldenFolder([System.Runtime.CompilerServices.CallerFilePath] string thisFile = "") =>
        Path.GetFullPath(Path.Combine(Path.GetDirectoryName(thisFile)!, "..", "golden"));
}
