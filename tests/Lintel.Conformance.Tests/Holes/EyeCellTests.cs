using System.Numerics;
using Lintel.Physics;
using Lintel.World;
using Xunit;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>
/// Issue 22 item 2: the first-person eye's cell is carried from the body's up to the head by the viewer sweep, so it is
/// the cell that holds the eye — through the real cottage's leaning doorway the eye crosses before the body's foot does —
/// and the body's own cell and path are exactly what they are without a camera.
/// </summary>
public class EyeCellTests
{
    [Theory]
    [MemberData(nameof(OracleWorlds.Names), MemberType = typeof(OracleWorlds))]
    public void TheEyesCellHoldsTheEyeEveryTickAndTheBodyIsUntouched(string world)
    {
        using var opened = HoleOracleTests.OpenWorld(world, out _);
        var oracle = opened.Oracle;
        var shape = BodyShape.FromSetup(oracle.Source.Portal.ReadRecord<Lintel.Dat.Records.Setup>(0x02000001));
        var eyeOffset = new Vector3(0, 0, FirstPersonWalks.EyeHeight);
        int ticks = 0, apart = 0, walks = 0;
        foreach (var door in FirstPersonWalks.Doorways(oracle).Where(d => !d.Exit).Take(world == "sample" ? 40 : 100))
        {
            var start = door.Sill - door.Through * FirstPersonWalks.Lead + new Vector3(0, 0, shape.Foot.Radius - shape.Foot.Center.Z + 0.02f);
            PhysicsBody withEye = new(oracle.Graph, shape), alone = new(oracle.Graph, shape);
            try
            {
                withEye.Place(new Position(door.Cell.Id, start));
                alone.Place(new Position(door.Cell.Id, start));
            }
            catch (PlacementException)
            {
                continue;
            }
            walks++;
            var viewer = new ViewerCamera(oracle.Graph);
            var rays = oracle.RaysFor(door.Cell.Id.Landblock);
            for (int t = 0; t < 60; t++)
            {
                withEye.Tick(1 / 30.0, door.Through * FirstPersonWalks.Speed);
                alone.Tick(1 / 30.0, door.Through * FirstPersonWalks.Speed);
                viewer.UpdateFirstPerson(withEye, eyeOffset);
                // Physics is unchanged: the body with a camera is bit for bit the body without one.
                Assert.Equal(alone.Position, withEye.Position);
                Assert.Equal(alone.CellId, withEye.CellId);
                if (!viewer.CellId.IsEnvCell || !withEye.CellId.IsEnvCell) continue;
                ticks++;
                // The eye's cell holds the eye: walk the segment from the body's foot (in its cell) to the eye through the
                // cells' own polygons, independently of the sweep.
                var foot = withEye.Position.Frame.LocalToGlobal(shape.Foot.Center);
                var eye = viewer.Position.Origin + LandDefs.GetBlockOffset(withEye.Position.Cell, viewer.Position.Cell);
                int? truth = rays.Locate(rays.IndexOf(withEye.CellId), foot, eye);
                Assert.True(truth is int c && c >= 0 && rays.Cells[c].Id == viewer.CellId,
                    $"{door}, tick {t}: the eye at {eye} is in {(truth is int k && k >= 0 ? rays.Cells[k].Id : "no cell")}, the viewer says {viewer.CellId} (body in {withEye.CellId})");
                if (viewer.CellId != withEye.CellId) apart++;
            }
        }
        Assert.True(walks >= 4 && ticks > 200, $"{walks} walks, {ticks} ticks");
        if (world == "holtburg") Assert.True(apart > 0, "through the leaning doorway the eye's cell and the body's differ for some ticks");
    }
}
