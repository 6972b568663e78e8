using System.Numerics;
using Lintel.Visibility;
using Lintel.Visibility.Tests;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>PView on the sample world: conservative (rays through the real portals never reach a cell it missed) and tight (within the root's stab list).</summary>
public class PViewSampleTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public PViewSampleTests(SampleWorldFixture w) => _w = w;

    [Fact]
    public void OverTenThousandPosesNoRayCanSeeACellPViewMissed()
    {
        var cells = new List<EnvCell>();
        foreach (ushort lb in new ushort[] { 0xA9B4, 0xAAB4, 0x01F0 })
            cells.AddRange(_w.Graph.GetLandblock(lb)!.EnvCells);
        var pv = new PView(_w.Graph);
        var rng = new Random(20261214);
        var reached = new List<CellId>();
        int poses = 0, rays = 0, multiCell = 0;
        for (int attempt = 0; poses < 10_000 && attempt < 200_000; attempt++)
        {
            var cell = cells[rng.Next(cells.Count)];
            var src = cell.Structure.Source;
            var min = new Vector3(float.MaxValue);
            var max = new Vector3(float.MinValue);
            foreach (var v in src.Vertices.Vertices)
            {
                min = Vector3.Min(min, v.Position);
                max = Vector3.Max(max, v.Position);
            }
            var local = new Vector3(Lerp(min.X, max.X, rng), Lerp(min.Y, max.Y, rng), Lerp(min.Z, max.Z, rng));
            var eye = cell.Frame.LocalToGlobal(local);
            if (!cell.PointInCell(eye)) continue;
            var cam = new Camera(cell.Id.Landblock, eye, rng.NextSingle() * 360, rng.NextSingle() * 120 - 60, 70, 16f / 9);
            var plan = pv.BuildFrame(cam, cell.Id);
            var visible = plan.VisibleCells.ToHashSet();
            Assert.All(visible, c => Assert.True(c == cell.Id || cell.StabListContains(c), $"{c} is outside {cell.Id}'s stab list"));
            poses++;
            for (int r = 0; r < 8; r++)
            {
                reached.Clear();
                PortalRays.Cast(_w.Graph, cell, eye, PortalRays.RandomViewRay(cam, rng), reached, out bool outside);
                rays++;
                if (reached.Count > 1) multiCell++;
                foreach (var c in reached) Assert.True(visible.Contains(c), $"a ray from {cell.Id} at {eye} reaches {c}, which PView did not list");
                if (outside && cell.SeenOutside) Assert.True(plan.LandscapeDrawn, $"a ray leaves through an exit from {cell.Id} but the landscape is not drawn");
            }
        }
        Assert.Equal(10_000, poses);
        Assert.True(multiCell > 5_000, $"only {multiCell} rays crossed a portal; the test would prove little");
    }

    private static float Lerp(float a, float b, Random rng) => a + (b - a) * (0.05f + 0.9f * rng.NextSingle());
}
