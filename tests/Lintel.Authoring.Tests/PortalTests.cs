using System.Numerics;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

public class PortalTests
{
    private static bool SamePolygon(Vector3[] a, Vector3[] b) =>
        a.Length == b.Length && a.All(v => b.Any(w => Vector3.Distance(v, w) < 1e-3f));

    public static TheoryData<PortalWinding> Windings => [PortalWinding.LikeWall, PortalWinding.TowardNeighbour];

    [Theory]
    [MemberData(nameof(Windings))]
    public void Portals_are_reciprocal_and_share_their_polygon_in_landblock_space(PortalWinding winding)
    {
        var structures = Samples.All().Append(Samples.Row(Placement.At(new Vector3(50, 60, 7), 45), new StructureOptions { PortalWinding = winding })).Append(Samples.Cottage(winding));
        foreach (var s in structures)
        {
            var byPart = s.Cells.ToDictionary(c => (ushort)c.Id);
            foreach (var cell in s.Cells)
            {
                var cs = s.CellStructOf(cell);
                Assert.Equal(cs.PortalPolygonIds.Length, cell.Portals.Length);
                for (int i = 0; i < cell.Portals.Length; i++)
                {
                    var p = cell.Portals[i];
                    Assert.Equal(cs.PortalPolygonIds[i], p.PolygonId);
                    Assert.NotNull(cs.FindPolygon(p.PolygonId));
                    if (p.ExitsToOutside) continue;
                    var other = byPart[p.OtherCellId];
                    var back = other.Portals[p.OtherPortalId];
                    Assert.Equal((ushort)cell.Id, back.OtherCellId);
                    Assert.Equal(i, back.OtherPortalId);
                    Assert.True(SamePolygon(Evaluators.PortalPolygon(s, cell, i), Evaluators.PortalPolygon(s, other, p.OtherPortalId)), $"{s.Name}: portal {i} of 0x{cell.Id:X8} and its reciprocal differ");
                }
            }
        }
    }

    [Theory]
    [MemberData(nameof(Windings))]
    public void Portal_side_says_which_side_of_the_portal_plane_the_other_cell_is_on(PortalWinding winding)
    {
        var s = Samples.Cottage(winding);
        var world = new RayWorld(s);
        var byPart = s.Cells.ToDictionary(c => (ushort)c.Id);
        foreach (var cell in s.Cells)
        {
            for (int i = 0; i < cell.Portals.Length; i++)
            {
                var p = cell.Portals[i];
                var poly = Evaluators.PortalPolygon(s, cell, i);
                var n = Evaluators.Normal(poly);
                var centre = poly.Aggregate(Vector3.Add) / poly.Length;
                // A point of the other side: inside the neighbour, or just outside this cell for an exit.
                var ownSide = world.RandomPoint(cell, new Random(i));
                var otherSide = p.ExitsToOutside ? centre + (centre - ownSide) * 0.01f : world.RandomPoint(byPart[p.OtherCellId], new Random(i));
                float d = Vector3.Dot(n, otherSide - poly[0]);
                Assert.True(Math.Abs(d) > 1e-4f);
                Assert.Equal(d > 0, p.PortalSide);
                Assert.True(p.ExactMatch);
            }
        }
        Assert.All(s.Building!.Portals, bp => Assert.Equal(winding == PortalWinding.TowardNeighbour, bp.PortalSide));
    }

    [Fact]
    public void Exits_open_to_the_outside_and_name_their_building_portal()
    {
        var row = Samples.Row();
        var exit = row.Cell("r0").Portals.Single(p => p.ExitsToOutside);
        Assert.Equal(CellDatIds.OutsideCell, exit.OtherCellId);
        Assert.Equal(0xFFFF, exit.OtherPortalId);

        var cottage = Samples.Cottage();
        var b = cottage.Building!;
        for (int k = 0; k < b.Portals.Count; k++)
        {
            var bp = b.Portals[k];
            var cell = cottage.Cells.Single(c => (ushort)c.Id == bp.OtherCellId);
            Assert.True(cell.Portals[bp.OtherPortalId].ExitsToOutside);
            Assert.Equal(k, cell.Portals[bp.OtherPortalId].OtherPortalId);
        }
    }
}
