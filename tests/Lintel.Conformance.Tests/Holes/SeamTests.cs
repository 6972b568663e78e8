using System.Numerics;
using Lintel.Render;
using Lintel.World.Cells;
using Xunit;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>
/// Issue 22 item 5 across cells: where two cells meet at a portal (the real cottage's hatch, whose edge is one cell's
/// full wall edge and part of the other's), their meshes as drawn meet at the same points: no vertex of either lies
/// inside an edge of the other along the portal, so the fill rule closes the seam as it closes edges within a mesh.
/// </summary>
public class SeamTests
{
    [Theory]
    [MemberData(nameof(OracleWorlds.Names), MemberType = typeof(OracleWorlds))]
    public void CellsMeetAtTheSameVerticesAlongEveryPortal(string world)
    {
        using var opened = HoleOracleTests.OpenWorld(world, out _);
        var graph = opened.Oracle.Graph;
        var meshes = new MeshCache();
        int portals = 0, junctionEdges = 0;
        foreach (ushort lb in opened.Oracle.CellLandblocks())
        {
            foreach (var cell in graph.GetLandblock(lb)!.EnvCells)
            {
                var mine = World(cell, meshes.For(cell, graph));
                foreach (var portal in cell.Portals)
                {
                    if (portal.ExitsToOutside || !graph.TryGetEnvCell(portal.OtherCell, out var other)) continue;
                    portals++;
                    var outline = cell.Structure.PortalPolygons[portal.PolygonIndex].Vertices.Select(cell.Frame.LocalToGlobal).ToArray();
                    var theirs = World(other, meshes.For(other, graph)).Positions.Distinct().Where(p => OnOutline(outline, p)).ToArray();
                    foreach (var (a, b) in mine.Edges.Where(e => Vector3.DistanceSquared(e.A, e.B) > 1e-10f && OnOutline(outline, e.A) && OnOutline(outline, e.B)))
                    {
                        junctionEdges++;
                        foreach (var p in theirs)
                        {
                            float t = Vector3.Dot(p - a, b - a) / Vector3.DistanceSquared(a, b);
                            if (t is <= 1e-3f or >= 1 - 1e-3f) continue;
                            Assert.True(Vector3.Distance(a + (b - a) * t, p) > 1e-4f, $"{other.Id}'s vertex {p} lies inside {cell.Id}'s edge {a}–{b} along their portal: a crack can open there");
                        }
                    }
                }
            }
        }
        Assert.True(portals > 10 && junctionEdges > 10, $"{portals} portals, {junctionEdges} edges along them");
    }

    private static bool OnOutline(Vector3[] outline, Vector3 p)
    {
        for (int i = 0; i < outline.Length; i++)
        {
            var a = outline[i];
            var e = outline[(i + 1) % outline.Length] - a;
            float t = Math.Clamp(Vector3.Dot(p - a, e) / e.LengthSquared(), 0, 1);
            if (Vector3.Distance(a + e * t, p) < 1e-3f) return true;
        }
        return false;
    }

    private static (Vector3[] Positions, List<(Vector3 A, Vector3 B)> Edges) World(EnvCell cell, Mesh mesh)
    {
        var positions = mesh.Positions.Select(cell.Frame.LocalToGlobal).ToArray();
        var edges = new List<(Vector3, Vector3)>();
        for (int t = 0; t < mesh.TriangleCount; t++)
            for (int k = 0; k < 3; k++)
                edges.Add((positions[mesh.Indices[3 * t + k]], positions[mesh.Indices[3 * t + (k + 1) % 3]]));
        return (positions, edges);
    }
}
