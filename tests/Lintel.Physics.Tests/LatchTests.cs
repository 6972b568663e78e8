using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Physics.Tests;

/// <summary>The seed's D16 conformance tests 2–4 at the level of the sweep's own functions, on the sample cottage.</summary>
public class LatchTests : IClassFixture<SampleWorldFixture>
{
    private static readonly CellId Vestibule = new(0xA9B40100);
    private static readonly CellId DoorLandCell = new(0xA9B4000D);
    private readonly SampleWorldFixture _w;

    public LatchTests(SampleWorldFixture w) => _w = w;

    private Transition NewTransition(CellId cell, Vector3 at)
    {
        var t = new Transition(_w.Graph);
        t.Init(ObjectInfoState.Contact | ObjectInfoState.OnWalkable, 1, _w.Shape.StepUpHeight, _w.Shape.StepDownHeight, hasGravity: true);
        t.SpherePath.InitSphere(_w.Shape.Spheres, 1);
        var p = new Position(cell, at);
        t.SpherePath.InitPath(_w.Graph.GetVisible(cell), p, p);
        t.SpherePath.SetCheckPos(p, _w.Graph.GetVisible(cell));
        return t;
    }

    [Fact]
    public void ABlockedSubStepDoesNotChangeTheCellEvenWhenPushedAcrossTheBoundary()
    {
        // Accepted in the vestibule, 8 cm inside its door plane (y = 96.5) ...
        var t = NewTransition(Vestibule, new Vector3(30, 96.58f, 26.7f));
        // ... then a push-back nudges the candidate 8 cm across it, into the door's land cell, and the sub-step is blocked.
        t.SpherePath.SetCheckPos(new Position(Vestibule, new Vector3(30, 96.42f, 26.7f)), _w.Graph.GetVisible(DoorLandCell));
        t.ValidateTransition(TransitionState.Collided);
        Assert.Equal(Vestibule, t.SpherePath.CurCell!.Id);
        Assert.Equal(Vestibule, t.SpherePath.CheckCell!.Id); // the candidate is reset to the accepted cell
        Assert.InRange(t.SpherePath.CheckPos.Origin.Y, 96.579f, 96.581f);

        // The same sub-step accepted does advance membership.
        var u = NewTransition(Vestibule, new Vector3(30, 96.58f, 26.7f));
        u.SpherePath.SetCheckPos(new Position(DoorLandCell, new Vector3(30, 96.42f, 26.7f)), _w.Graph.GetVisible(DoorLandCell));
        u.ValidateTransition(TransitionState.OK);
        Assert.Equal(DoorLandCell, u.SpherePath.CurCell!.Id);
    }

    [Fact]
    public void InteriorWinsWhenTheCentreIsInBothTheDoorwayLandCellAndTheVestibule()
    {
        var t = NewTransition(DoorLandCell, new Vector3(30, 96.7f, 26.7f));
        var foot = t.SpherePath.GlobalSphere[0].Center;
        Assert.True(_w.Graph.GetVisible(DoorLandCell)!.PointInCell(foot), "the land cell contains the centre too");
        var picked = t.Discovery.FindCellList(t.CellArray, t.SpherePath.CheckPos, t.SpherePath.NumSphere, t.SpherePath.GlobalSphere, t.SpherePath, pick: true);
        Assert.Equal(Vestibule, picked!.Id);
    }

    [Fact]
    public void ThePruneRemovesCandidatesOutsideTheStabList()
    {
        // In the vestibule right at the door: the exit portal's plane test pulls the outdoor cells in ...
        var t = NewTransition(Vestibule, new Vector3(30, 96.8f, 26.7f));
        var path = t.SpherePath;
        t.CellArray.DoNotLoadCells = false;
        t.Discovery.FindCellList(t.CellArray, path.CheckPos, path.NumSphere, path.GlobalSphere, path, pick: true);
        var unpruned = Enumerable.Range(0, t.CellArray.Count).Select(i => t.CellArray[i].Id).ToList();
        Assert.Contains(unpruned, id => id.IsLandCell);
        // ... and the retail prune (break, then prune) drops every candidate that is not the cell or in its stab list.
        t.CellArray.DoNotLoadCells = true;
        t.Discovery.FindCellList(t.CellArray, path.CheckPos, path.NumSphere, path.GlobalSphere, path, pick: true);
        var vestibule = (EnvCell)_w.Graph.GetVisible(Vestibule)!;
        for (int i = 0; i < t.CellArray.Count; i++)
            Assert.True(t.CellArray[i].Id == Vestibule || vestibule.StabListContains(t.CellArray[i].Id), $"{t.CellArray[i].Id} survived the prune");
        Assert.True(t.CellArray.Count < unpruned.Count);
    }
}
