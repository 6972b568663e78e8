using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Records;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;
using Xunit;
using EnvCell = Lintel.World.Cells.EnvCell;

namespace Lintel.Physics.Tests;

/// <summary>
/// The static re-derive baseline against the latch, on a world built to make them disagree: two rooms whose volumes
/// overlap (as retail cells do round stair wells), joined by a portal. In the overlap both contain the foot; the latch
/// keeps the cell it is in (retail <c>find_cell_list</c> tries the current cell first), the baseline takes the first
/// cell of the landblock — so a body weaving across the edge of the overlap flickers under the baseline and not
/// under the latch.
/// </summary>
public class StaticBaselineTests
{
    private static readonly CellId First = new(0xA9B40100), Second = new(0xA9B40101);

    /// <summary>Open volumes (no walls, so nothing pushes back): A = x 50..60, B = x 55..65, both y 50..60, z 0..5.</summary>
    private sealed class OverlapWorld : IWorldSource
    {
        public Landblock? LoadLandblock(ushort landblock)
        {
            if (landblock != 0xA9B4) return null;
            var id = CellId.FromParts(0xA9, 0xB4, CellId.LandBlockPart);
            var terrain = LandblockTerrain.FromHeights(id, new float[81]);
            var land = new LandCell[64];
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++)
                {
                    var (a, b) = terrain.CellTriangles(cx, cy);
                    land[cx * 8 + cy] = new LandCell(CellId.LandCell(0xA9, 0xB4, cx, cy), a, b, null);
                }
            // The landblock lists B (0x0100) first: the baseline's static search tries it before A.
            var b0 = Box(First, new Vector3(55, 50, 0), portalX: 0, other: Second);
            var a0 = Box(Second, new Vector3(50, 50, 0), portalX: 10, other: First);
            return new Landblock(landblock, terrain, land, [b0, a0], [], []);
        }

        private static EnvCell Box(CellId id, Vector3 origin, float portalX, CellId other)
        {
            var cellBsp = CellBspBuilder.Chain(
            [
                new DatPlane(Vector3.UnitX, 0), new DatPlane(-Vector3.UnitX, 10),
                new DatPlane(Vector3.UnitY, 0), new DatPlane(-Vector3.UnitY, 10),
                new DatPlane(Vector3.UnitZ, 0), new DatPlane(-Vector3.UnitZ, 5),
            ]);
            Vector3[] portal = [new(portalX, 0, 0), new(portalX, 10, 0), new(portalX, 10, 5), new(portalX, 0, 5)];
            var structure = new CellStructure(0x0D000001, 0, CellBsp.FromDat(cellBsp), PhysicsBsp.FromDat(new BspNode(), [], new VertexArray()), [new PortalPolygon(1, portal)], new CellStruct());
            return new EnvCell(id, new AFrame(origin, Quaternion.Identity), [other], seenOutside: false, structure,
                [new EnvCellPortal(other, 0, 0, false, true, 0)], [], [], 0x0D000001);
        }
    }

    /// <summary>Cell changes, those at the edge of the overlap (x = 55, where B's portal is) and the baseline's overrides of the sweep.</summary>
    private static (int Changes, int AtTheEdge, int Overrides) Weave(MembershipMode mode)
    {
        var graph = new CellGraph(new OverlapWorld());
        var body = new PhysicsBody(graph, TerrainWorld.Person) { HasGravity = false };
        var baseline = mode == MembershipMode.StaticRederive ? new StaticRederiveBaseline(graph, body) : null;
        body.Place(new Position(Second, new Vector3(54.9f, 55, 1)));
        Assert.Equal(Second, body.CellId);
        var changes = new List<CellChange>();
        int tick = 0;
        body.CellChanged += (_, e) => changes.Add(new CellChange(tick, e.OldCell, e.NewCell, e.Position.Origin));
        // Weave across x = 55, the edge of the overlap, 0.2 m either way every four ticks.
        for (tick = 1; tick <= 240; tick++)
        {
            body.Velocity = new Vector3((tick / 4 % 2 == 0 ? 1.5f : -1.5f), 0, 0);
            body.Tick(1 / 30.0, Vector3.Zero);
            baseline?.AfterTick();
        }
        return (changes.Count, changes.Count(c => Math.Abs(c.Position.X - 55) < 0.5f), baseline?.Overrides ?? 0);
    }

    [Fact]
    public void WhereCellsOverlapTheBaselineFlickersAndTheLatchDoesNot()
    {
        var latch = Weave(MembershipMode.Swept);
        var baseline = Weave(MembershipMode.StaticRederive);
        Assert.Equal(0, latch.Changes); // it never leaves A: A holds the whole weave
        Assert.True(baseline.Overrides >= 20, $"the baseline overrode the sweep {baseline.Overrides} times");
        // Every one at the overlap's edge, flip and flop while the body never leaves A.
        Assert.True(baseline.AtTheEdge >= 20 && baseline.AtTheEdge == baseline.Changes, $"{baseline.AtTheEdge} of {baseline.Changes} changes at the overlap's edge");
    }
}
