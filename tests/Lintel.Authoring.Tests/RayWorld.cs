using System.Numerics;
using Lintel.Dat;

namespace Lintel.Authoring.Tests;

/// <summary>
/// Casts rays through a built structure using only its records: each cell is the intersection of its cell-BSP
/// half-spaces; a ray leaving a cell continues into the neighbour only if it leaves through one of the cell's
/// portal polygons; anything else is a wall.
/// </summary>
internal sealed class RayWorld
{
    private sealed record Portal(Vector3[] Polygon, ushort Other);

    private sealed record Cell(List<DatPlane> Planes, List<Portal> Portals, Vector3 Min, Vector3 Max);

    private readonly Dictionary<ushort, Cell> _cells = [];

    public RayWorld(BuiltStructure s)
    {
        foreach (var env in s.Cells)
        {
            var cs = s.CellStructOf(env);
            var planes = Evaluators.ChainPlanes(cs.CellBsp).Select(p =>
            {
                var n = Vector3.Transform(p.Normal, env.Position.Orientation);
                return new DatPlane(n, p.D - Vector3.Dot(n, env.Position.Origin));
            }).ToList();
            var portals = env.Portals.Select((p, i) => new Portal(Evaluators.PortalPolygon(s, env, i), p.OtherCellId)).ToList();
            var local = cs.Vertices.Vertices.Select(v => v.Position).ToList();
            var min = local.Aggregate(Vector3.Min);
            var max = local.Aggregate(Vector3.Max);
            _cells[(ushort)env.Id] = new Cell(planes, portals, min, max);
        }
    }

    /// <summary>A random point well inside a cell, in landblock space (sampled in its local bounding box).</summary>
    public Vector3 RandomPoint(Lintel.Dat.Records.EnvCell env, Random rng)
    {
        var c = _cells[(ushort)env.Id];
        var size = c.Max - c.Min;
        var local = c.Min + new Vector3(0.001f + 0.998f * rng.NextSingle(), 0.001f + 0.998f * rng.NextSingle(), 0.001f + 0.998f * rng.NextSingle()) * size;
        return Evaluators.ToLandblock(env, local);
    }

    public static Vector3 RandomDirection(Random rng)
    {
        while (true)
        {
            var v = new Vector3(2 * rng.NextSingle() - 1, 2 * rng.NextSingle() - 1, 2 * rng.NextSingle() - 1);
            float l = v.Length();
            if (l > 0.05f && l <= 1) return v / l;
        }
    }

    /// <summary>The cells a ray from <paramref name="start"/> enters (start excluded), and whether it leaves through an exit.</summary>
    public (List<ushort> Cells, bool Outside) March(ushort start, Vector3 origin, Vector3 dir)
    {
        var reached = new List<ushort>();
        ushort cell = start;
        var p = origin;
        for (int step = 0; step < 10_000; step++)
        {
            var c = _cells[cell];
            float tExit = float.PositiveInfinity;
            foreach (var plane in c.Planes)
            {
                float rate = Vector3.Dot(plane.Normal, dir);
                if (rate >= -1e-9f) continue;
                float t = -Evaluators.Distance(plane, p) / rate;
                tExit = MathF.Min(tExit, MathF.Max(t, 0));
            }
            if (float.IsInfinity(tExit)) return (reached, false);
            var q = p + dir * tExit;
            var through = c.Portals.FirstOrDefault(portal => OnPlane(portal.Polygon, q) && Evaluators.InsideConvex(portal.Polygon, q, 1e-4f));
            if (through is null) return (reached, false);
            if (through.Other == Lintel.Dat.Records.CellDatIds.OutsideCell) return (reached, true);
            cell = through.Other;
            reached.Add(cell);
            p = q;
        }
        throw new InvalidOperationException("ray did not terminate");
    }

    private static bool OnPlane(Vector3[] poly, Vector3 q) => MathF.Abs(Vector3.Dot(Evaluators.Normal(poly), q - poly[0])) < 1e-3f;
}
