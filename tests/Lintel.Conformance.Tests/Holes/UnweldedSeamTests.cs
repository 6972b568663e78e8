using System.Numerics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Xunit;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>
/// The crack the hole oracle found on the hostile tower (seed 22007, 1 pixel in 4,000 poses): looking down the west
/// ramp from its upper cell, a pixel centre fell between the upper cell's wall and the lower cell's wall, which meet at
/// the slanted portal's corner — each cell's copy of that corner a few float ulps from the other's. The builder now
/// welds a building's shared corners, and the renderer draws a shared point from one owner's copy, so the pose is whole
/// even on the world built without the weld.
/// </summary>
public class UnweldedSeamTests
{
    [Fact]
    public void TheRampCornerPoseHasNoCrackWhereTheCellsCornersDiffer()
    {
        using var opened = OracleWorlds.Open(OracleWorlds.UnweldedHostile);
        var o = opened.Oracle;
        var eye = new Vector3(128.17636f, 108.38085f, 44.37549f);
        var pose = new EyePose(new CellId(0xB0B00112), eye, eye, 0.9742695f, -55.43502f, 70, "the ramp corner");
        // The world really does differ: cells joined by a portal hold copies of a shared corner that are not the same floats.
        int differing = 0;
        foreach (var cell in o.Graph.GetLandblock(0xB0B0)!.EnvCells)
        {
            var own = cell.Structure.Source.Vertices.Vertices.Select(v => v.Position).ToHashSet();
            var mine = own.Select(cell.Frame.LocalToGlobal).ToList();
            foreach (var portal in cell.Portals)
            {
                if (portal.ExitsToOutside || o.Graph.GetEnvCell(portal.OtherCell) is not { } other) continue;
                // A neighbour's corner this cell does not hold as the same float, but holds within 0.1 mm.
                foreach (var v in other.Structure.Source.Vertices.Vertices)
                {
                    var at = other.Frame.LocalToGlobal(v.Position);
                    if (!own.Contains(v.Position) && mine.Exists(m => m != at && Vector3.Distance(m, at) < 1e-4f)) differing++;
                }
            }
        }
        // (How many depends on the runtime's float arithmetic: dozens on .NET 10, a few on .NET 8.)
        Assert.True(differing > 0, "no shared corner differs between cells: the unwelded world does not test the seams");

        var holes = o.Check(new PView(o.Graph), new FrameRenderer(o.Graph, o.Assets), pose, 96, 54, out _);
        Assert.True(holes.Holes == 0, $"{holes}: {pose.Command("hostile-unwelded")}");
    }
}
