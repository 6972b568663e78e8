using System.Numerics;
using Lintel.Dat;
using Lintel.Samples;
using Lintel.World;
using Xunit;

namespace Lintel.Visibility.Tests;

/// <summary>
/// Issue 15: a cell the world cannot build is an error only where it is used. The room line a–b–c with room b's
/// frame broken (NaN): looking through a's doorway at b is a typed error naming both cells; looking anywhere else
/// from a renders as before.
/// </summary>
public sealed class DegradedPViewTests : IDisposable
{
    private const ushort Block = 0xA9B4;
    private readonly TempWorld _world;
    private readonly CellId _a, _b;

    public DegradedPViewTests()
    {
        var line = AuthoredWorlds.RoomLine(Block);
        line.Cell("b").Position = new Frame(new Vector3(99, float.NaN, 0), Quaternion.Identity);
        _world = new TempWorld(Block, (x, y) => 0, [], [], audit: false, line); // damaged on purpose
        _a = new CellId(line.CellId("a"));
        _b = new CellId(line.CellId("b"));
    }

    public void Dispose() => _world.Dispose();

    [Fact]
    public void LookingAwayFromTheBrokenRoomDrawsAsBefore()
    {
        var plan = new PView(_world.Graph).BuildFrame(LineWorld.Cam(99, 102, 1.6f, 180), _a);
        Assert.Equal([_a], plan.VisibleCells.ToArray());
        Assert.True(plan.LandscapeDrawn); // the street door is in view
    }

    [Fact]
    public void LookingThroughTheDoorwayIntoTheBrokenRoomIsATypedErrorNamingBothCells()
    {
        var ex = Assert.Throws<WorldDataException>(() => new PView(_world.Graph).BuildFrame(LineWorld.Cam(99, 101, 1.6f, 0), _a));
        Assert.Contains(_a.ToString(), ex.Message);
        Assert.Contains(_b.ToString(), ex.Message);
        Assert.Contains("non-finite", ex.Message);
    }
}
