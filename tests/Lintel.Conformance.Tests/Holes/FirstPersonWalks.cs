using System.Numerics;
using Lintel.Physics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>A doorway a body can walk through: a portal standing up (leaning allowed) at least 1.9 m tall, with where its sill is and the way through.</summary>
public sealed record Doorway(EnvCell Cell, int Portal, Vector3 Sill, Vector3 Through, bool Exit)
{
    public override string ToString() => $"{Cell.Id} portal {Portal} ({(Exit ? "exit" : Cell.Portals[Portal].OtherCell.ToString())})";
}

/// <summary>The result of walking through every doorway of a world in first person, every tick rendered.</summary>
public sealed record WalkReport(string World, int Walks, int Crossings, int Frames, int FramesWithHoles, int BodyRootFramesWithHoles, FrameHoles Pixels, IReadOnlyList<string> Failures)
{
    public override string ToString() =>
        $"{World}: {Walks} walks through doorways ({Crossings} crossed), {Frames} frames, {FramesWithHoles} with holes ({Pixels}); " +
        $"rooted at the body's cell instead, {BodyRootFramesWithHoles} frames would have had holes";
}

/// <summary>
/// First person through every doorway (issue 22 items 2 and 3): a body walks at 1.3 m/s from 1.2 m before each doorway
/// to 1.2 m past it, looking ahead or across the doorway; every tick the viewer sphere carries the eye's cell from the
/// body's up to the head (<see cref="ViewerCamera.UpdateFirstPerson"/>) and PView, rooted there, is rendered and judged by
/// the oracle — the eye's cell for the rays found from the body's foot, through the cells' polygons.
/// </summary>
public static class FirstPersonWalks
{
    public const float Speed = 1.3f, Lead = 1.2f, EyeHeight = 1.6f;
    private const double Tick = 1.0 / 30;

    /// <summary>Every walkable doorway of the world's cells, seen from each side (each cell lists its own portals).</summary>
    public static IEnumerable<Doorway> Doorways(HoleOracle oracle, Func<EnvCell, bool>? keep = null)
    {
        foreach (ushort lb in oracle.CellLandblocks())
        {
            var rays = oracle.RaysFor(lb);
            foreach (var cell in rays.Cells)
            {
                if (keep != null && !keep(cell)) continue;
                for (int i = 0; i < cell.Portals.Count; i++)
                {
                    var poly = cell.Structure.PortalPolygons[cell.Portals[i].PolygonIndex];
                    var v = poly.Vertices.Select(cell.Frame.LocalToGlobal).ToArray();
                    var n = cell.Frame.LocalToGlobalVector(poly.Plane.Normal);
                    if (MathF.Abs(n.Z) > 0.5f) continue; // a hatch or a skylight: nothing to walk through
                    float bottom = v.Min(p => p.Z), top = v.Max(p => p.Z);
                    if (top - bottom < 1.9f) continue; // a window or a low opening
                    var through = cell.Portals[i].PortalSide ? n : -n; // portal_side: the neighbour is on the normal's side
                    through = Vector3.Normalize(through with { Z = 0 });
                    var centre = v.Aggregate(Vector3.Zero, (a, p) => a + p) / v.Length;
                    yield return new Doorway(cell, i, centre with { Z = bottom }, through, cell.Portals[i].ExitsToOutside);
                }
            }
        }
    }

    /// <summary>Walks every doorway; <paramref name="compareBodyRoot"/> also renders each tick rooted at the body's cell, to show what that root would lose.</summary>
    public static WalkReport Run(HoleOracle oracle, BodyShape shape, int width, int height, Func<EnvCell, bool>? keep = null, bool compareBodyRoot = false)
    {
        var pview = new PView(oracle.Graph);
        var renderer = new FrameRenderer(oracle.Graph, oracle.Assets);
        var failures = new List<string>();
        var total = default(FrameHoles);
        int walks = 0, crossings = 0, frames = 0, failed = 0, bodyRootFailed = 0;
        var eyeOffset = new Vector3(0, 0, EyeHeight);
        foreach (var (door, k) in Doorways(oracle, keep).Select((d, k) => (d, k)))
        {
            if (Place(oracle, shape, door) is not { } body) continue; // the floor before this doorway is not where a body can stand
            walks++;
            var viewer = new ViewerCamera(oracle.Graph);
            // Ahead, or looking across the doorway at 40° either way (the diagonal looks that lost it).
            float heading = MathF.Atan2(door.Through.X, door.Through.Y) * 180 / MathF.PI + (k % 3) switch { 0 => 0, 1 => 40, _ => -40 };
            bool crossed = false;
            int ticks = (int)Math.Ceiling(2 * Lead / Speed / Tick);
            for (int t = 0; t < ticks; t++)
            {
                body.Tick(Tick, door.Through * Speed);
                if (body.CellId != door.Cell.Id) crossed = true;
                viewer.UpdateFirstPerson(body, eyeOffset);
                if (viewer.Cell == null) throw new InvalidOperationException($"{door}, tick {t}: the eye has no cell");
                var camera = new Camera(viewer.Position.Cell.Landblock, viewer.Position.Origin, heading, 0, 70, (float)width / height);
                var foot = body.Position.Frame.LocalToGlobal(shape.Foot.Center) + LandDefs.GetBlockOffset(viewer.Position.Cell, body.Position.Cell);
                var holes = Judge(oracle, pview, renderer, camera, viewer.CellId, body.CellId, foot, width, height);
                frames++;
                total += holes;
                if (holes.Holes > 0 || holes.Unjudged > 0)
                {
                    failed++;
                    if (failures.Count < 20) failures.Add($"{door}, tick {t}: {holes.Holes} hole pixels, {holes.Unjudged} unjudged; eye {viewer.Position.Origin} in {viewer.CellId}, body in {body.CellId}, heading {heading}");
                }
                if (compareBodyRoot && Judge(oracle, pview, renderer, camera with { Landblock = body.Position.Cell.Landblock, Eye = viewer.Position.Origin + LandDefs.GetBlockOffset(body.Position.Cell, viewer.Position.Cell) }, body.CellId, body.CellId,
                        body.Position.Frame.LocalToGlobal(shape.Foot.Center), width, height).Holes > 0)
                    bodyRootFailed++;
            }
            if (crossed) crossings++;
        }
        return new WalkReport(oracle.Name, walks, crossings, frames, failed, bodyRootFailed, total, failures);
    }

    /// <summary>A body at rest on the floor <see cref="Lead"/> before the doorway (the floor may rise or fall to it: a ramp, a step), or null.</summary>
    private static PhysicsBody? Place(HoleOracle oracle, BodyShape shape, Doorway door)
    {
        foreach (float lift in new[] { 0.02f, 0.35f, 0.7f, 1.1f, 1.5f })
        {
            var body = new PhysicsBody(oracle.Graph, shape);
            var start = door.Sill - door.Through * Lead + new Vector3(0, 0, shape.Foot.Radius - shape.Foot.Center.Z + lift);
            try
            {
                body.Place(new Position(door.Cell.Id, start));
            }
            catch (PlacementException)
            {
                continue;
            }
            for (int t = 0; t < 20; t++) body.Tick(Tick, Vector3.Zero); // settle onto the floor
            if (body.CellId == door.Cell.Id) return body;
        }
        return null;
    }

    private static FrameHoles Judge(HoleOracle oracle, PView pview, FrameRenderer renderer, Camera camera, CellId root, CellId anchorCell, Vector3 anchor, int width, int height)
    {
        var frame = renderer.Render(pview.BuildFrame(camera, root), width, height, HoleOracle.Options);
        return oracle.Count(frame, camera, root, anchorCell, anchor);
    }
}
