using System.Numerics;
using Lintel.Samples;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Visibility.Tests;

/// <summary>A portal to a cell the dat lacks is an error for PView only when that portal is in view.</summary>
public sealed class GapWorldViewTests : IDisposable
{
    private const ushort Block = 0xA9B4;
    private readonly string _dir = Path.Combine(Path.GetTempPath(), "lintel-gapview-" + Guid.NewGuid().ToString("N"));

    public void Dispose()
    {
        try
        {
            Directory.Delete(_dir, true);
        }
        catch (IOException)
        {
        }
    }

    [Fact]
    public void PViewThrowsNamingBothCellsOnlyWhenThePortalToAMissingCellIsInView()
    {
        using var source = DatWorldSource.Open(AuthoredWorlds.WriteEditedDungeon(_dir, Block, AuthoredWorlds.DeleteCorridor));
        var graph = new CellGraph(source);
        var pview = new PView(graph);
        var r1 = new CellId(0xA9B40103);
        var eye = new Vector3(1100, 41, 1.6f);
        var away = pview.BuildFrame(LineWorld.Cam(eye.X, eye.Y, eye.Z, yaw: 180), r1); // facing r1's south wall
        Assert.Contains(away.Steps, s => s.Cell == r1);
        var ex = Assert.Throws<WorldDataException>(() => pview.BuildFrame(LineWorld.Cam(eye.X, eye.Y, eye.Z, yaw: 0), r1));
        Assert.Contains("0xA9B40103", ex.Message);
        Assert.Contains("0xA9B40104", ex.Message);
    }
}
