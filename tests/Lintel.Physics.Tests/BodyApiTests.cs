using System.Numerics;
using Lintel.World;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>The public body API as a caller meets it: ticking at a frame rate, cell-change events, diagnostics.</summary>
public class BodyApiTests
{
    private static readonly CellId Start = CellId.LandCell(0xA9, 0xB4, 2, 2);

    private static PhysicsBody Flat()
    {
        var body = new PhysicsBody(new CellGraph(new TerrainWorld((x, y) => 10)), TerrainWorld.Person);
        body.Place(new Position(Start, new Vector3(60, 60, 10)));
        return body;
    }

    [Fact]
    public void TickingAt30HzMovesTheBodyEveryTick()
    {
        var body = Flat();
        var walk = new Vector3(3, 0, 0);
        for (int i = 1; i <= 30; i++)
        {
            long before = body.TransitionCount;
            body.Tick(1.0 / 30, walk);
            Assert.Equal(before + 1, body.TransitionCount);
            Assert.Equal(60 + 0.1f * i, body.Position.Origin.X, 3);
        }
    }

    [Fact]
    public void UpdateObjectKeepsRetailsStrictQuantumRule()
    {
        // Retail update_object steps a remainder only when it is strictly greater than 1/30 s: at exactly 30 Hz
        // the first call waits and the second steps twice the distance at once.
        var body = Flat();
        var walk = new Vector3(3, 0, 0);
        long start = body.TransitionCount;
        body.UpdateObject(1.0 / 30, walk);
        Assert.Equal(start, body.TransitionCount);
        Assert.Equal(60, body.Position.Origin.X, 4);
        body.UpdateObject(1.0 / 30, walk);
        Assert.Equal(start + 1, body.TransitionCount);
        Assert.Equal(60.2f, body.Position.Origin.X, 3);
    }

    [Fact]
    public void TickingAFractionOfAQuantumWaitsAndALongFrameIsSplitIntoQuanta()
    {
        var body = Flat();
        var walk = new Vector3(3, 0, 0);
        long start = body.TransitionCount;
        body.Tick(0.01, walk);
        Assert.Equal(start, body.TransitionCount); // 10 ms: less than a quantum, carried over
        body.Tick(0.25, walk);                       // 260 ms: 0.1 + 0.1 + 0.06
        Assert.Equal(start + 3, body.TransitionCount);
        Assert.Equal(60 + 3 * 0.26f, body.Position.Origin.X, 3);
    }

    [Fact]
    public void CellChangesArriveAsNamedEventArgumentsWithThePosition()
    {
        var body = new PhysicsBody(new CellGraph(new TerrainWorld((x, y) => 10)), TerrainWorld.Person);
        var seen = new List<CellChangedEventArgs>();
        object? sender = null;
        body.CellChanged += (s, e) =>
        {
            sender = s;
            seen.Add(e);
        };
        body.Place(new Position(Start, new Vector3(70, 60, 10)));
        for (int i = 0; i < 30; i++) body.Tick(1.0 / 30, new Vector3(3, 0, 0)); // crosses x = 72 into cell (3, 2)
        Assert.Same(body, sender);
        Assert.Equal(2, seen.Count);
        Assert.Equal((CellId.None, Start), (seen[0].OldCell, seen[0].NewCell));
        Assert.Equal((Start, CellId.LandCell(0xA9, 0xB4, 3, 2)), (seen[1].OldCell, seen[1].NewCell));
        Assert.Equal(seen[1].NewCell, seen[1].Position.Cell);
        Assert.InRange(seen[1].Position.Origin.X, 72, 72.2f);
        Assert.Equal(body.CellId, seen[1].NewCell);
    }

    [Fact]
    public void TheLastSweepIsReadableAndStandingStillRunsNone()
    {
        var body = Flat();
        body.Tick(1.0 / 30, new Vector3(3, 0, 0));
        Assert.True(body.LastSweep.Ran);
        Assert.Equal(0.1f, body.LastSweep.RequestedOffset.X, 4);
        Assert.True(body.LastSweep.SubSteps >= 1);
        Assert.Equal(body.CellId, body.LastSweep.SweptCell);
        Assert.True(body.LastSweep.CellArrayCount >= 1);
        var cells = Enumerable.Range(0, body.LastSweep.CellArrayCount).Select(body.LastSweep.CellArrayAt).ToList();
        Assert.Contains(body.CellId, cells);
        body.Tick(1.0 / 30, Vector3.Zero);
        Assert.False(body.LastSweep.Ran);
    }

    [Fact]
    public void PlacingCanKeepTheVelocity()
    {
        var body = Flat();
        body.Velocity = new Vector3(1, 2, 0);
        body.Place(new Position(Start, new Vector3(50, 50, 10)), keepVelocity: true);
        Assert.Equal(new Vector3(1, 2, 0), body.Velocity);
        body.Place(new Position(Start, new Vector3(50, 50, 10)));
        Assert.Equal(Vector3.Zero, body.Velocity);
    }

    [Fact]
    public void TheSweepsTypesAreNotPartOfThePublicApi()
    {
        var exported = typeof(PhysicsBody).Assembly.GetExportedTypes().Select(t => t.Name).ToHashSet();
        foreach (var name in new[] { "Transition", "SpherePath", "CollisionInfo", "ObjectInfo", "CellArray", "CellDiscovery", "CellCollisions", "BspCollision", "ShapeCollision", "TransitionState", "InsertType", "ObjectInfoState", "PhysicsGlobals" })
            Assert.DoesNotContain(name, exported);
        // Nothing outside the assembly can write a body's cell: no public or protected setter or method takes one.
        var cellProperty = typeof(PhysicsBody).GetProperty(nameof(PhysicsBody.Cell))!;
        Assert.False(cellProperty.SetMethod?.IsPublic ?? false);
        Assert.DoesNotContain(typeof(PhysicsBody).GetMethods(), m => m.IsPublic && m.Name is "SetPositionInternal" or "UpdateObjectInternal");
    }
}

/// <summary>Issue 25 item 5: the last sweep's cell array is reported whether the sweep moved or was fully blocked.</summary>
public class BlockedSweepDiagnosticsTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    [Fact]
    public void AFullyBlockedSweepReportsTheCellArrayItUsedWithTheBodysOwnCell()
    {
        // Into the vestibule's west wall (x 28.5) until the sweep cannot move at all.
        var vestibule = new CellId(0xA9B40100);
        var body = new PhysicsBody(w.Graph, w.Shape);
        body.Place(new Position(vestibule, new Vector3(29.2f, 97.75f, 26.705f)));
        int blocked = 0;
        for (int tick = 0; tick < 30; tick++)
        {
            var before = body.Position.Origin;
            body.Tick(1.0 / 30, new Vector3(-3, 0, 0));
            Assert.True(body.LastSweep.Ran);
            var cells = Enumerable.Range(0, body.LastSweep.CellArrayCount).Select(body.LastSweep.CellArrayAt).ToList();
            Assert.Contains(body.CellId, cells);
            Assert.Equal(vestibule, body.LastSweep.SweptCell);
            if (Vector3.Distance(before, body.Position.Origin) < 1e-5f) blocked++;
        }
        Assert.True(blocked > 10, $"only {blocked} fully blocked ticks");
        Assert.Equal(vestibule, body.CellId);
    }
}
