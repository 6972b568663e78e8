using Lintel.Authoring.Import;
using Lintel.World;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Viewer.Tests;

/// <summary>The real Holtburg cottage (tests/fixtures/openac-holtburg) imported into a temporary world, as a user would serve it.</summary>
public sealed class HoltburgViewerFixture : IDisposable
{
    public HoltburgViewerFixture()
    {
        OpenAcImport.FromFolder(Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg")).Write(Directory);
        World = ViewerWorld.Open(Directory);
    }

    public string Directory { get; } = Path.Combine(Path.GetTempPath(), "lintel-viewer-holtburg-" + Guid.NewGuid().ToString("N"));

    public ViewerWorld World { get; }

    public void Dispose()
    {
        World.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}

/// <summary>The viewer on real retail geometry.</summary>
public class HoltburgTests : IClassFixture<HoltburgViewerFixture>
{
    private readonly HoltburgViewerFixture _f;
    private readonly ITestOutputHelper _out;

    public HoltburgTests(HoltburgViewerFixture f, ITestOutputHelper output)
    {
        _f = f;
        _out = output;
    }

    /// <summary>
    /// Walking in first person through every doorway between the real cottage's cells (from 1.2 m before it to 1.2 m
    /// past, at 1.25 m/s, looking the way of the walk), every frame's PView root holds the eye: when some EnvCell holds
    /// the eye point (by the cells' own point-in-cell test, independent of the viewer's sweep) the root is such a cell,
    /// and when none does the root is outdoors. Through the leaning doorways the eye and the feet cross on different
    /// ticks; rooted at the body's cell, as before issue 23, those frames are rooted in the cell the eye has left or not
    /// yet reached. The walks must have such ticks, or the test proves nothing.
    /// </summary>
    [Fact]
    public async Task ThroughEveryDoorwayPViewIsRootedAtTheCellThatHoldsTheEye()
    {
        using var sim = new Simulation(_f.World);
        var s = await sim.Join(null);
        var block = _f.World.Graph.GetLandblock(_f.World.Landblocks.First(lb => _f.World.Graph.GetLandblock(lb)!.EnvCells.Count > 0))!;
        int walks = 0, ticks = 0, apart = 0;
        foreach (var cell in block.EnvCells)
        {
            for (int i = 0; i < cell.Portals.Count; i++)
            {
                if (cell.Portals[i].ExitsToOutside) continue;
                var poly = cell.Structure.PortalPolygons[cell.Portals[i].PolygonIndex];
                var v = poly.Vertices.Select(cell.Frame.LocalToGlobal).ToArray();
                var n = cell.Frame.LocalToGlobalVector(poly.Plane.Normal);
                float bottom = v.Min(p => p.Z), top = v.Max(p => p.Z);
                if (MathF.Abs(n.Z) > 0.5f || top - bottom < 1.9f) continue; // a hatch, a window: nothing to walk through
                var through = cell.Portals[i].PortalSide ? n : -n; // portal_side: the neighbour lies on the normal's side
                through = System.Numerics.Vector3.Normalize(through with { Z = 0 });
                var centre = v.Aggregate(System.Numerics.Vector3.Zero, (a, p) => a + p) / v.Length;
                var start = (centre with { Z = bottom }) - through * 1.2f + new System.Numerics.Vector3(0, 0, 0.05f);
                float yaw = (MathF.Atan2(through.X, through.Y) * 180 / MathF.PI + 360) % 360;
                sim.Post(s, new ClientMessage.Input(new InputState(0, 0, yaw, 0, Walk: true, Jump: false)));
                sim.Post(s, new ClientMessage.Teleport(null, cell.Id, start));
                for (int k = 0; k < 5; k++) sim.Step();
                if (s.Body.CellId != cell.Id) continue; // no room to stand there
                walks++;
                sim.Post(s, new ClientMessage.Input(new InputState(0.4f, 0, yaw, 0, Walk: true, Jump: false))); // 1.25 m/s
                for (int t = 0; t < 60; t++)
                {
                    sim.Step();
                    var frame = WireFrame.Decode(s.BuildFrame(sim.Ticks, sim, out _));
                    var root = new CellId(frame.EyeCell);
                    var feet = new CellId(frame.Cell);
                    var eye = frame.Eye; // in the camera's landblock, as its cells are
                    var holders = _f.World.Graph.GetLandblock(frame.CameraLandblock)!.EnvCells.Where(c => c.PointInCell(eye)).Select(c => c.Id).ToList();
                    ticks++;
                    if (holders.Count > 0 && !holders.Contains(feet) || holders.Count == 0 && feet.IsEnvCell) apart++;
                    Assert.True(holders.Count > 0 ? holders.Contains(root) : !root.IsEnvCell,
                        $"{cell.Id} portal {i}, tick {t}: the eye {eye} is {(holders.Count > 0 ? "in " + string.Join(", ", holders) : "outdoors")}, PView is rooted at {root} (feet in {feet})");
                }
            }
        }
        _out.WriteLine($"{walks} walks through doorways, {ticks} ticks, {apart} with the eye in a cell that does not hold the feet");
        Assert.True(walks >= 4, $"{walks} walks");
        Assert.True(apart > 0, "through a leaning doorway the eye and the feet are in different cells for some ticks");
    }
}
