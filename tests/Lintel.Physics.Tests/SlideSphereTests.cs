using System.Numerics;
using Lintel.World;
using Xunit;
using Plane = Lintel.World.Plane;

namespace Lintel.Physics.Tests;

/// <summary>Retail <c>CSphere::slide_sphere</c>: where a blocked sphere may slide, and where it may not.</summary>
public class SlideSphereTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    private static readonly CellId Cell = new(0x01F00110);

    /// <summary>A grounded transition whose sub-step moves the candidate by <paramref name="step"/> from (10, 10, 0).</summary>
    private Transition Grounded(Vector3 step)
    {
        var t = new Transition(w.Graph);
        t.Init(ObjectInfoState.Contact | ObjectInfoState.OnWalkable, 1, w.Shape.StepUpHeight, w.Shape.StepDownHeight, hasGravity: true);
        t.SpherePath.InitSphere(w.Shape.Spheres, 1);
        var start = new Position(Cell, new Vector3(10, 10, 0));
        t.SpherePath.InitPath(null, start, start);
        t.SpherePath.SetCheckPos(start, null);
        t.SpherePath.AddOffsetToCheckPos(step);
        t.CollisionInfo.SetContactPlane(new Plane(Vector3.UnitZ, 0), Cell, false);
        return t;
    }

    [Fact]
    public void ASurfaceFacingStraightAgainstTheGroundBlocksTheStep()
    {
        // A floor met from below (its normal −Z after negation, the ground +Z): no crease to slide along. The step is
        // blocked and the collision normal turns against it, so the next sub-step slides off instead of pushing in.
        var t = Grounded(new Vector3(0.3f, 0, 0));
        var candidate = t.SpherePath.CheckPos.Frame.Origin;
        var state = t.SlideSphere(-Vector3.UnitZ, t.SpherePath.GlobalCurrCenter[0]);
        Assert.Equal(TransitionState.Collided, state);
        Assert.Equal(candidate, t.SpherePath.CheckPos.Frame.Origin);
        Assert.True(t.CollisionInfo.CollisionNormalValid);
        Assert.Equal(-1, t.CollisionInfo.CollisionNormal.X, 5);
    }

    [Fact]
    public void AWallSlidesTheStepAlongItsCreaseWithTheGround()
    {
        // A wall facing −X met by a step (0.3, 0.4): the step keeps only its part along the wall.
        var t = Grounded(new Vector3(0.3f, 0.4f, 0));
        var state = t.SlideSphere(-Vector3.UnitX, t.SpherePath.GlobalCurrCenter[0]);
        Assert.Equal(TransitionState.Slid, state);
        var moved = t.SpherePath.CheckPos.Frame.Origin - new Vector3(10, 10, 0);
        Assert.Equal(0, moved.X, 5);
        Assert.Equal(0.4f, moved.Y, 5);
    }

    [Fact]
    public void ASurfaceFacingTheSameWayAsTheGroundTakesOnlyTheStepIntoIt()
    {
        // A head's negative hit on a ceiling (negated: +Z, along the ground's normal): the step loses its part along
        // the normal and is otherwise kept.
        var t = Grounded(new Vector3(0.3f, 0, 0.1f));
        var state = t.SlideSphere(Vector3.UnitZ, t.SpherePath.GlobalCurrCenter[0]);
        Assert.Equal(TransitionState.Slid, state);
        var moved = t.SpherePath.CheckPos.Frame.Origin - new Vector3(10, 10, 0);
        Assert.Equal(0.3f, moved.X, 5);
        Assert.Equal(0, moved.Z, 5);
    }
}
