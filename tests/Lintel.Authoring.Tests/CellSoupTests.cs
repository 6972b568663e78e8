using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Authoring.Tests;

/// <summary>Cells from polygon soups: all three trees, portals of any vertex count, panes on portals, concave cells, bad input.</summary>
public class CellSoupTests
{
    private const uint CellId = 0xA9B40150;

    // Corners in cyclic order, wound so the retail normal points along `facing`.
    private static Vector3[] Quad(Vector3 facing, params Vector3[] corners) => Mesh.Facing(corners, facing);

    /// <summary>A 4 × 3 × 2.5 m room (x 0..4, y 0..3): walls facing in, a heptagonal window in the east wall (x = 4)
    /// with a pane, and a door (a quad) in the west wall.</summary>
    private static CellSoup Room()
    {
        var window = Enumerable.Range(0, 7).Select(i => new Vector3(4, 1.5f + 0.6f * MathF.Cos(i * MathF.Tau / 7), 1.4f + 0.5f * MathF.Sin(i * MathF.Tau / 7))).ToArray();
        Vector3[] door = [new(0, 1, 0), new(0, 2, 0), new(0, 2, 2), new(0, 1, 2)];
        var walls = new List<SoupPolygon>
        {
            new(Quad(Vector3.UnitZ, new(0, 0, 0), new(4, 0, 0), new(4, 3, 0), new(0, 3, 0)), 1),
            new(Quad(-Vector3.UnitZ, new(0, 0, 2.5f), new(4, 0, 2.5f), new(4, 3, 2.5f), new(0, 3, 2.5f)), 2),
            new(Quad(Vector3.UnitY, new(0, 0, 0), new(4, 0, 0), new(4, 0, 2.5f), new(0, 0, 2.5f))),
            new(Quad(-Vector3.UnitY, new(0, 3, 0), new(4, 3, 0), new(4, 3, 2.5f), new(0, 3, 2.5f))),
            new(Quad(-Vector3.UnitX, new(4, 0, 0), new(4, 3, 0), new(4, 3, 2.5f), new(4, 0, 2.5f))), // (the window's hole is left to the drawing)
            new(Quad(Vector3.UnitX, new(0, 0, 0), new(0, 3, 0), new(0, 3, 2.5f), new(0, 0, 2.5f))),
        };
        return new CellSoup
        {
            CellId = CellId,
            Position = new Frame(new Vector3(100, 50, 20), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.7f)),
            Drawing = walls,
            Physics = [.. walls, new SoupPolygon(Mesh.Facing([.. window], -Vector3.UnitX))], // the pane lies on the window portal
            Portals =
            [
                new SoupPortal(Mesh.Facing([.. window], Vector3.UnitX), CellDatIds.OutsideCell, 0, PortalFlags.ExactMatch),
                new SoupPortal(Mesh.Facing(door, Vector3.UnitX), 0x0151, 2, PortalFlags.ExactMatch | PortalFlags.PortalSideBit),
            ],
            Surfaces = [0x0100, 0x0101, 0x0102],
            EnvironmentId = 0xA9B4,
            CellStructure = 7,
            StabList = [0x0151],
            SeenOutside = true,
        };
    }

    [Fact]
    public void ASoupBecomesACellStructWithAllThreeTreesAndAnEnvCellThatNamesItsPortalPolygons()
    {
        var built = CellSoupBuilder.Build(Room());
        var cs = built.Structure;
        var cell = built.Cell;
        Assert.Equal(7u, cs.Id);
        Assert.Equal(2, cs.PortalPolygonIds.Length);
        Assert.Equal(cs.PortalPolygonIds, cell.Portals.Select(p => p.PolygonId));
        Assert.Equal(7, cs.FindPolygon(cs.PortalPolygonIds[0])!.Value.VertexIds.Length); // the heptagon survives as one polygon
        Assert.Equal(7, cs.PhysicsPolygons.Count); // six walls and the pane, kept as given
        Assert.Equal([CellDatIds.OutsideCell, (ushort)0x0151], cell.Portals.Select(p => p.OtherCellId));
        Assert.True(cell.Portals[0].PortalSide && !cell.Portals[1].PortalSide);
        Assert.True(cell.SeenOutside);
        // Retail shape: every tree's root is an internal node; the drawing tree carries both portals in PORT nodes.
        Assert.False(cs.CellBsp.IsLeaf);
        Assert.False(cs.DrawingBsp!.IsLeaf);
        var ports = Evaluators.Nodes(cs.DrawingBsp).SelectMany(n => n.Portals).ToList();
        Assert.Equal([(cs.PortalPolygonIds[0], (ushort)0), (cs.PortalPolygonIds[1], (ushort)1)], ports.Select(p => (p.PolygonId, p.PortalIndex)).Order());
        // The cell tree is the box's six inward planes: inside exactly the room.
        Assert.Equal(6, Evaluators.ChainPlanes(cs.CellBsp).Count);
        var rng = new Random(5);
        for (int i = 0; i < 2000; i++)
        {
            var p = new Vector3(rng.NextSingle() * 6 - 1, rng.NextSingle() * 5 - 1, rng.NextSingle() * 4.5f - 1);
            bool inRoom = p.X >= 0 && p.X <= 4 && p.Y >= 0 && p.Y <= 3 && p.Z >= 0 && p.Z <= 2.5f;
            bool near = MathF.Min(MathF.Min(MathF.Abs(p.X), MathF.Abs(p.X - 4)), MathF.Min(MathF.Min(MathF.Abs(p.Y), MathF.Abs(p.Y - 3)), MathF.Min(MathF.Abs(p.Z), MathF.Abs(p.Z - 2.5f)))) < 1e-3f;
            if (!near) Assert.Equal(inRoom, Evaluators.PointInCell(cs.CellBsp, p));
        }
        // Both records write and read back byte for byte.
        var w = new DatWriter();
        cs.Write(w);
        var bytes = w.WrittenSpan.ToArray();
        var r = new DatReader(bytes, 0);
        var again = CellStruct.Read(ref r);
        var w2 = new DatWriter();
        again.Write(w2);
        Assert.Equal(bytes, w2.WrittenSpan.ToArray());
        var cellBytes = DatRecord.ToBytes(cell);
        Assert.Equal(cellBytes, DatRecord.ToBytes(DatRecord.Parse<EnvCell>(cellBytes, CellId)));
    }

    [Fact]
    public void AConcaveCellsTreeIsItsHullHoldingEveryPointOfTheCell()
    {
        // An L (x 0..6, y 0..6 less the quadrant x > 3, y > 3), 3 m high, extruded.
        Vector2[] outline = [new(0, 0), new(6, 0), new(6, 3), new(3, 3), new(3, 6), new(0, 6)];
        var polys = new List<SoupPolygon>
        {
            new([.. outline.Select(v => new Vector3(v, 0))]),
            new([.. Enumerable.Reverse(outline).Select(v => new Vector3(v, 3))]),
        };
        for (int i = 0; i < outline.Length; i++)
        {
            var a = outline[i];
            var b = outline[(i + 1) % outline.Length];
            polys.Add(new SoupPolygon([new(a, 3), new(b, 3), new(b, 0), new(a, 0)])); // wound to face into the L
        }
        var boundary = polys.Select(p => p.Vertices).ToList();
        Assert.False(CellBspBuilder.IsConvex(boundary));
        var built = CellSoupBuilder.Build(new CellSoup { CellId = CellId, Position = Frame.Identity, Drawing = polys, Physics = polys });
        var planes = Evaluators.ChainPlanes(built.Structure.CellBsp);
        Assert.Equal(7, planes.Count); // floor, ceiling, four outer walls and the diagonal facet across the notch
        bool InL(Vector3 p) => p.X is >= 0 and <= 6 && p.Y is >= 0 and <= 6 && p.Z is >= 0 and <= 3 && !(p.X > 3 && p.Y > 3);
        var rng = new Random(3);
        var notch = new List<Vector3>();
        for (int i = 0; i < 3000; i++)
        {
            var p = new Vector3(rng.NextSingle() * 7 - 0.5f, rng.NextSingle() * 7 - 0.5f, rng.NextSingle() * 3.4f - 0.2f);
            if (InL(p)) Assert.True(Evaluators.PointInCell(built.Structure.CellBsp, p), $"{p} is in the L but not in its cell");
            bool onBoundary = new[] { p.X, 6 - p.X, p.Y, 6 - p.Y, p.Z, 3 - p.Z }.Any(d => MathF.Abs(d) < 2e-3f);
            if (!onBoundary) notch.Add(p); // within the plane tolerance of the outer box every cell tree claims a sliver
        }
        var over = CellBspBuilder.ConcavityOverlaps(boundary, notch, InL).ToList();
        Assert.NotEmpty(over);
        Assert.All(over, p => Assert.True(p.X > 3 && p.Y > 3 && p.X + p.Y <= 9.01f)); // only the notch's near half
    }

    [Fact]
    public void BadSoupsAreRejectedNamingTheCellAndThePolygon()
    {
        var room = Room();
        var nan = new CellSoup { CellId = CellId, Position = room.Position, Drawing = [new SoupPolygon([new(0, 0, 0), new(1, 0, float.NaN), new(1, 1, 0)])], Portals = room.Portals };
        var ex = Assert.Throws<ArgumentException>(() => CellSoupBuilder.Build(nan));
        Assert.Contains("cell 0xA9B40150: drawing polygon 0", ex.Message);
        var bent = new CellSoup { CellId = CellId, Position = room.Position, Drawing = [new SoupPolygon([new(0, 0, 0), new(1, 0, 0), new(1, 1, 0.5f), new(0, 1, 0)])] };
        Assert.Contains("not flat", Assert.Throws<ArgumentException>(() => CellSoupBuilder.Build(bent)).Message);
        var nowhere = new CellSoup { CellId = CellId, Position = room.Position, Drawing = room.Drawing, Portals = [room.Portals[1] with { OtherCellPart = 0x0042 }] };
        Assert.Contains("portal 0 leads to 0x0042", Assert.Throws<ArgumentException>(() => CellSoupBuilder.Build(nowhere)).Message);
        Assert.Throws<ArgumentException>(() => CellSoupBuilder.Build(new CellSoup { CellId = 0xA9B40010, Position = room.Position, Drawing = room.Drawing }));
        var flat = new CellSoup { CellId = CellId, Position = room.Position, Drawing = [room.Drawing[0]] };
        Assert.Contains("volume", Assert.Throws<ArgumentException>(() => CellSoupBuilder.Build(flat)).Message);
    }
}
