using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;
using Polygon = Lintel.Dat.Records.Polygon;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>What a ray from the eye meets first.</summary>
public enum RayHit
{
    /// <summary>A drawn side of a cell's polygon.</summary>
    Geometry,

    /// <summary>It left the cells through an exit portal: the landscape (terrain, shells, sky) is what it sees.</summary>
    Landscape,

    /// <summary>Nothing: it slipped out of the cells without meeting a polygon (an open cell, or a ray along a seam).</summary>
    Nothing,
}

/// <summary>
/// The hole oracle's ground truth, written without PView, the rasterizer or the world's BSPs: every EnvCell of a
/// landblock as its own drawing polygons (the dat's CellStruct polygons placed by the cell's frame, in double
/// precision). A ray walks from cell to cell: it meets the nearest polygon of its cell; a portal polygon hands it to
/// the cell behind (or, for an exit, to the landscape), a wall polygon stops it when the side it sees is drawn
/// (the dat's sides type and stippling), and passes when that side is not drawn. A segment walk locates a point
/// from a point known to be in a cell, crossing only portals.
/// </summary>
public sealed class CellRayWorld
{
    /// <summary>One polygon of a cell in landblock space.</summary>
    private sealed class Face
    {
        public required Vector3d[] V;
        public required Vector3d N; // unit normal, front side (the dat's winding, as the renderer's)
        public required double D;
        public required int Behind; // a cell index, Outside, Wall, or Open (a portal polygon with no portal)
        public required bool FrontDrawn;
        public required bool BackDrawn;
        public Vector3d IntoCell; // for a portal: the unit normal pointing into its cell (from the portal's side bit)
    }

    private const int Outside = -1, Wall = -2, Open = -3;

    /// <summary>How far past a portal, along the ray, its copy in the cell entered is ignored (a glancing ray meets it up to millimetres on).</summary>
    private const double BackPortalSlack = 2e-3;

    private readonly List<EnvCell> _cells = [];
    private readonly Dictionary<CellId, int> _index = [];
    private readonly List<Face[]> _faces = [];
    private readonly List<(Vector3d Centre, double Radius)> _bounds = [];

    /// <param name="cells">The EnvCells of one landblock (portals join cells of one landblock only).</param>
    public CellRayWorld(IEnumerable<EnvCell> cells)
    {
        foreach (var c in cells.OrderBy(c => c.Id))
        {
            _index[c.Id] = _cells.Count;
            _cells.Add(c);
        }
        foreach (var cell in _cells)
        {
            var cs = cell.Structure.Source;
            var vertices = new Dictionary<ushort, Vector3>();
            foreach (var v in cs.Vertices.Vertices) vertices.TryAdd(v.Id, v.Position);
            var behind = new Dictionary<ushort, int>();
            var side = new Dictionary<ushort, bool>();
            foreach (var id in cs.PortalPolygonIds) behind[id] = Open;
            foreach (var p in cell.Portals)
            {
                ushort id = cell.Structure.PortalPolygons[p.PolygonIndex].PolygonId;
                behind[id] = p.ExitsToOutside ? Outside : _index.TryGetValue(p.OtherCell, out int o) ? o : Open;
                side[id] = p.PortalSide;
            }
            var faces = new List<Face>();
            var all = new List<Vector3d>();
            foreach (var poly in cs.Polygons)
            {
                if (poly.VertexIds.Length < 3 || !poly.VertexIds.All(vertices.ContainsKey)) continue;
                var v = poly.VertexIds.Select(id => Vector3d.From(cell.Frame.LocalToGlobal(vertices[id]))).ToArray();
                var n = Newell(v);
                if (n.Length() < 1e-12) continue;
                n = n / n.Length();
                all.AddRange(v);
                bool isPortal = behind.TryGetValue(poly.Id, out int b);
                bool pos = poly.HasPosUVIndices;
                faces.Add(new Face
                {
                    V = v,
                    N = n,
                    D = -Vector3d.Dot(n, v[0]),
                    Behind = isPortal ? b : Wall,
                    FrontDrawn = !isPortal && pos,
                    BackDrawn = !isPortal && ((pos && poly.SidesType == Polygon.SidesNone) || poly.SidesType == Polygon.SidesClockwise),
                    // portal_side set: the cell lies behind the polygon's plane (its winding's back side).
                    IntoCell = side.TryGetValue(poly.Id, out bool behindPlane) && behindPlane ? -n : n,
                });
            }
            _faces.Add([.. faces]);
            var centre = all.Count == 0 ? Vector3d.From(cell.Frame.Origin) : all.Aggregate(Vector3d.Zero, (a, p) => a + p) / all.Count;
            _bounds.Add((centre, all.Count == 0 ? 0 : all.Max(p => (p - centre).Length())));
        }
    }

    public IReadOnlyList<EnvCell> Cells => _cells;

    public Action<string>? Trace { get; set; }

    public int IndexOf(CellId id) => _index.TryGetValue(id, out int i) ? i : throw new ArgumentException($"{id} is not in this ray world");

    /// <summary>The exit and cell-to-cell portal polygons of a cell, in landblock space, with the cell behind (−1 = outside).</summary>
    public IEnumerable<(Vector3[] Vertices, Vector3 IntoCellNormal, int Behind)> Portals(int cell)
    {
        foreach (var f in _faces[cell])
        {
            if (f.Behind is Wall or Open) continue;
            yield return (f.V.Select(p => p.ToVector3()).ToArray(), f.IntoCell.ToVector3(), f.Behind);
        }
    }

    /// <summary>The distance from <paramref name="point"/> to the nearest wall polygon of any cell near it.</summary>
    public double WallDistance(Vector3 point, double reach)
    {
        var p = Vector3d.From(point);
        double best = double.PositiveInfinity;
        for (int c = 0; c < _cells.Count; c++)
        {
            var (centre, radius) = _bounds[c];
            if ((p - centre).Length() > radius + reach) continue;
            foreach (var f in _faces[c])
                if (f.Behind == Wall) best = Math.Min(best, PolygonDistance(f, p));
        }
        return best;
    }

    /// <summary>
    /// Walks the segment <paramref name="from"/> → <paramref name="to"/>, from cell <paramref name="cell"/> (which
    /// holds <paramref name="from"/>): the cell index holding <paramref name="to"/>, −1 when the segment left through an
    /// exit, null when a wall is in the way.
    /// </summary>
    public int? Locate(int cell, Vector3 from, Vector3 to)
    {
        var o = Vector3d.From(from);
        var delta = Vector3d.From(to) - o;
        double length = delta.Length();
        if (length < 1e-12) return cell;
        var d = delta / length;
        double travelled = 0;
        int cameFrom = Wall;
        for (int hop = 0; hop < 256; hop++)
        {
            if (cell < 0)
            {
                // Outside: back in only through a door the rest of the segment crosses.
                var door = NearestDoor(o, d, hop == 0 ? 0 : 1e-7, out double td, out int into);
                if (door == null || travelled + td > length) return -1;
                travelled += td;
                o += d * td;
                cameFrom = Outside;
                cell = into;
                continue;
            }
            var f = Nearest(cell, o, d, hop == 0 ? 0 : 1e-7, out double t, drawnWallsOnly: false, cameFrom);
            if (f == null || travelled + t > length) return cell;
            if (f.Behind == Wall || f.Behind == Open) return null;
            travelled += t;
            o += d * t;
            cameFrom = cell;
            cell = f.Behind; // Outside is −1
        }
        return null;
    }

    /// <summary>What a ray from <paramref name="eye"/> in cell <paramref name="cell"/> (−1: outside) meets first; the cells it passes through are added to <paramref name="path"/> when given.</summary>
    public RayHit Cast(int cell, Vector3 eye, Vector3 direction, out CellId hitCell, out double distance, List<CellId>? path = null)
    {
        _path = path;
        hitCell = CellId.None;
        distance = 0;
        var o = Vector3d.From(eye);
        var d = Vector3d.From(direction);
        d /= d.Length();
        if (cell < 0) return FromOutside(o, d, ref hitCell, ref distance);
        return CastFrom(cell, o, d, Wall, ref hitCell, ref distance);
    }

    private List<CellId>? _path;

    private RayHit CastFrom(int cell, Vector3d o, Vector3d d, int cameFrom, ref CellId hitCell, ref double distance)
    {
        for (int hop = 0; hop < 512; hop++)
        {
            _path?.Add(_cells[cell].Id);
            var f = Nearest(cell, o, d, hop == 0 ? 0 : 1e-7, out double t, drawnWallsOnly: true, cameFrom);
            Trace?.Invoke($"hop {hop} in {_cells[cell].Id} from {o.ToVector3()}: {(f == null ? "none" : $"behind {f.Behind} at t {t}, face {string.Join(" ", f.V.Select(v => v.ToVector3()))}")}");
            if (f == null) return RayHit.Nothing;
            distance += t;
            o += d * t;
            switch (f.Behind)
            {
                case Wall:
                    hitCell = _cells[cell].Id;
                    return RayHit.Geometry;
                case Outside:
                    return RayHit.Landscape;
                case Open:
                    return RayHit.Nothing;
                default:
                    cameFrom = cell;
                    cell = f.Behind;
                    break;
            }
        }
        return RayHit.Nothing;
    }

    /// <summary>From outside: through the door it meets first, or the landscape (which the sky closes: it always meets something).</summary>
    private RayHit FromOutside(Vector3d o, Vector3d d, ref CellId hitCell, ref double distance)
    {
        if (NearestDoor(o, d, 0, out double best, out int into) == null) return RayHit.Landscape;
        distance = best;
        return CastFrom(into, o + d * best, d, Outside, ref hitCell, ref distance);
    }

    /// <summary>The nearest exit portal (a door, seen from outside) the ray meets beyond <paramref name="tMin"/>, and the cell behind it.</summary>
    private Face? NearestDoor(Vector3d o, Vector3d d, double tMin, out double tBest, out int into)
    {
        tBest = double.PositiveInfinity;
        into = -1;
        Face? best = null;
        for (int c = 0; c < _cells.Count; c++)
            foreach (var f in _faces[c])
                if (f.Behind == Outside && Intersect(f, o, d, tMin, out double t) && t < tBest)
                {
                    tBest = t;
                    into = c;
                    best = f;
                }
        return best;
    }

    /// <summary>The nearest polygon of the cell the ray meets beyond <paramref name="tMin"/>; walls whose seen side is not drawn are passed when asked.</summary>
    private Face? Nearest(int cell, Vector3d o, Vector3d d, double tMin, out double tBest, bool drawnWallsOnly, int cameFrom = Wall)
    {
        tBest = double.PositiveInfinity;
        Face? best = null;
        foreach (var f in _faces[cell])
        {
            if (!Intersect(f, o, d, tMin, out double t) || t >= tBest) continue;
            // The two cells' copies of a portal need not coincide exactly (each is rounded in its own cell's frame): just
            // through one, the other — leading straight back — is not a crossing.
            if (f.Behind == cameFrom && t < BackPortalSlack) continue;
            if (drawnWallsOnly && f.Behind == Wall)
            {
                bool front = Vector3d.Dot(f.N, d) < 0; // the ray looks at the front side
                if (front ? !f.FrontDrawn : !f.BackDrawn) continue;
            }
            tBest = t;
            best = f;
        }
        return best;
    }

    /// <summary>Ray against a convex polygon, its edges widened by a micrometre so that a ray along a shared edge meets one of the two.</summary>
    private static bool Intersect(Face f, Vector3d o, Vector3d d, double tMin, out double t)
    {
        t = 0;
        double denom = Vector3d.Dot(f.N, d);
        if (Math.Abs(denom) < 1e-12) return false;
        t = -(Vector3d.Dot(f.N, o) + f.D) / denom;
        if (!(t > tMin)) return false;
        var p = o + d * t;
        var v = f.V;
        for (int i = 0; i < v.Length; i++)
        {
            var a = v[i];
            var b = v[(i + 1) % v.Length];
            var edge = b - a;
            double len = edge.Length();
            if (len < 1e-12) continue;
            // Signed distance of p from the edge line, positive inside (for the front winding).
            if (Vector3d.Dot(Vector3d.Cross(edge, p - a), f.N) / len < -1e-6) return false;
        }
        return true;
    }

    private static double PolygonDistance(Face f, Vector3d p)
    {
        double h = Vector3d.Dot(f.N, p) + f.D;
        var q = p - f.N * h;
        var v = f.V;
        bool inside = true;
        double edgeBest = double.PositiveInfinity;
        for (int i = 0; i < v.Length; i++)
        {
            var a = v[i];
            var b = v[(i + 1) % v.Length];
            var ab = b - a;
            if (Vector3d.Dot(Vector3d.Cross(ab, q - a), f.N) < 0) inside = false;
            double s = Math.Clamp(Vector3d.Dot(p - a, ab) / Math.Max(1e-18, Vector3d.Dot(ab, ab)), 0, 1);
            edgeBest = Math.Min(edgeBest, (p - (a + ab * s)).Length());
        }
        return inside ? Math.Abs(h) : edgeBest;
    }

    private static Vector3d Newell(Vector3d[] v)
    {
        var n = Vector3d.Zero;
        for (int i = 1; i + 1 < v.Length; i++) n += Vector3d.Cross(v[i] - v[0], v[i + 1] - v[0]);
        return n;
    }
}

/// <summary>A double-precision vector for the oracle (the code under test is single precision).</summary>
public readonly record struct Vector3d(double X, double Y, double Z)
{
    public static Vector3d Zero => default;

    public static Vector3d From(Vector3 v) => new(v.X, v.Y, v.Z);

    public Vector3 ToVector3() => new((float)X, (float)Y, (float)Z);

    public double Length() => Math.Sqrt(X * X + Y * Y + Z * Z);

    public static double Dot(Vector3d a, Vector3d b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    public static Vector3d Cross(Vector3d a, Vector3d b) => new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    public static Vector3d operator +(Vector3d a, Vector3d b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);

    public static Vector3d operator -(Vector3d a, Vector3d b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);

    public static Vector3d operator -(Vector3d a) => new(-a.X, -a.Y, -a.Z);

    public static Vector3d operator *(Vector3d a, double s) => new(a.X * s, a.Y * s, a.Z * s);

    public static Vector3d operator /(Vector3d a, double s) => new(a.X / s, a.Y / s, a.Z / s);
}
