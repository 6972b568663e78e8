using System.Numerics;
using Lintel.Authoring;

namespace Lintel.Samples;

/// <summary>
/// Random dungeons of concave cells for the PVS solver: a grid of 4 m tiles, 3 m high, cut into polyomino cells (L,
/// T, S and straight shapes, so most cells are concave); cells sharing an edge get portals on it — random convex
/// polygons of 3 to 10 vertices, or the whole edge — and some outer edges are exits. A ray tracer walks the grid as
/// ground truth: tile edges inside a cell are open, other edges are walls except where a portal polygon is.
/// </summary>
internal sealed class GridDungeon
{
    public const float Tile = 4, Height = 3;

    /// <summary>A portal on a tile edge: the edge (tile x, y and 0 = its east edge, 1 = its north edge) and its polygon in (along-edge, z).</summary>
    public sealed record EdgePortal(int X, int Y, int Side, Vector2[] Shape);

    private readonly int[,] _owner;
    private readonly Dictionary<(int X, int Y, int Side), Vector2[]> _portals = [];

    public GridDungeon(int width, int height, int[,] owner, IEnumerable<EdgePortal> portals)
    {
        Width = width;
        Depth = height;
        _owner = owner;
        CellCount = owner.Cast<int>().Max() + 1;
        foreach (var p in portals) _portals[(p.X, p.Y, p.Side)] = p.Shape;
    }

    public int Width { get; }
    public int Depth { get; }
    public int CellCount { get; }

    public int Owner(int x, int y) => x < 0 || y < 0 || x >= Width || y >= Depth ? -1 : _owner[x, y];

    public IEnumerable<(int X, int Y)> Tiles(int cell)
    {
        for (int x = 0; x < Width; x++)
            for (int y = 0; y < Depth; y++)
                if (_owner[x, y] == cell) yield return (x, y);
    }

    /// <summary>A random dungeon of about <paramref name="cells"/> cells.</summary>
    public static GridDungeon Random(int seed, int cells, double exitChance = 0.04, double fullEdgeChance = 0.25)
    {
        var rng = new Random(seed);
        int side = Math.Max(2, (int)Math.Ceiling(Math.Sqrt(cells * 2.5)));
        var owner = new int[side, side];
        for (int x = 0; x < side; x++)
            for (int y = 0; y < side; y++) owner[x, y] = -1;
        int next = 0;
        var order = Enumerable.Range(0, side * side).OrderBy(_ => rng.Next()).ToList();
        foreach (int t in order)
        {
            int x = t % side, y = t / side;
            if (owner[x, y] >= 0) continue;
            int id = next++, size = 1 + rng.Next(4);
            owner[x, y] = id;
            var grown = new List<(int, int)> { (x, y) };
            for (int k = 1; k < size; k++)
            {
                var (gx, gy) = grown[rng.Next(grown.Count)];
                var (dx, dy) = rng.Next(4) switch { 0 => (1, 0), 1 => (-1, 0), 2 => (0, 1), _ => (0, -1) };
                int nx = gx + dx, ny = gy + dy;
                if (nx < 0 || ny < 0 || nx >= side || ny >= side || owner[nx, ny] >= 0) continue;
                owner[nx, ny] = id;
                grown.Add((nx, ny));
            }
        }
        var portals = new List<EdgePortal>();
        var paired = new Dictionary<(int, int), int>();
        var edges = new List<(int X, int Y, int Side, int A, int B)>();
        for (int x = 0; x < side; x++)
            for (int y = 0; y < side; y++)
                for (int s = 0; s < 2; s++)
                {
                    int nx = x + (s == 0 ? 1 : 0), ny = y + (s == 1 ? 1 : 0);
                    int a = owner[x, y], b = nx < side && ny < side ? owner[nx, ny] : -1;
                    if (a == b) continue;
                    edges.Add((x, y, s, a, b));
                }
        // Outer edges of the grid's west and south sides as well (exits can be there too).
        for (int y = 0; y < side; y++) edges.Add((-1, y, 0, -1, owner[0, y]));
        for (int x = 0; x < side; x++) edges.Add((x, -1, 1, -1, owner[x, 0]));
        foreach (var e in edges.OrderBy(_ => rng.Next()))
        {
            bool exit = e.A < 0 || e.B < 0;
            if (exit)
            {
                if (rng.NextDouble() < exitChance) portals.Add(new EdgePortal(e.X, e.Y, e.Side, Shape(rng, fullEdgeChance)));
                continue;
            }
            var key = (Math.Min(e.A, e.B), Math.Max(e.A, e.B));
            int count = paired.GetValueOrDefault(key);
            if (count == 0 || (count == 1 && rng.NextDouble() < 0.15))
            {
                paired[key] = count + 1;
                portals.Add(new EdgePortal(e.X, e.Y, e.Side, Shape(rng, fullEdgeChance)));
            }
        }
        return new GridDungeon(side, side, owner, portals);
    }

    private static Vector2[] Shape(Random rng, double fullEdgeChance)
    {
        if (rng.NextDouble() < fullEdgeChance) return [new(0, 0), new(Tile, 0), new(Tile, Height), new(0, Height)];
        int n = 3 + rng.Next(8);
        float rx = 0.3f + rng.NextSingle() * 1.5f, rz = 0.3f + rng.NextSingle() * 1.1f;
        var c = new Vector2(rx + 0.05f + rng.NextSingle() * (Tile - 2 * rx - 0.1f), rz + 0.05f + rng.NextSingle() * (Height - 2 * rz - 0.1f));
        float phase = rng.NextSingle() * MathF.Tau;
        return [.. Enumerable.Range(0, n).Select(i => c + new Vector2(rx * MathF.Cos(phase + i * MathF.Tau / n), rz * MathF.Sin(phase + i * MathF.Tau / n)))];
    }

    // The 3D polygon of a portal on edge (x, y, side), wound so its normal points along +X (east edge) or +Y (north edge).
    private static Vector3[] Polygon(int x, int y, int side, Vector2[] shape)
    {
        if (side == 0) return [.. shape.Select(p => new Vector3((x + 1) * Tile, y * Tile + p.X, p.Y))]; // (Y, Z) counter-clockwise: +X
        return [.. Enumerable.Reverse(shape).Select(p => new Vector3(x * Tile + p.X, (y + 1) * Tile, p.Y))]; // (X, Z) clockwise: +Y
    }

    /// <summary>The solver's view: every cell's portals, normals towards the neighbour.</summary>
    public List<PvsCell> ToPvs()
    {
        var portals = Enumerable.Range(0, CellCount).Select(_ => new List<(PvsPortal Portal, (int, int, int) Key)>()).ToList();
        foreach (var ((x, y, side), shape) in _portals.OrderBy(p => p.Key))
        {
            int a = Owner(x, y), b = Owner(x + (side == 0 ? 1 : 0), y + (side == 1 ? 1 : 0));
            var forward = Polygon(x, y, side, shape);
            if (a >= 0) portals[a].Add((new PvsPortal(forward, b), (x, y, side)));
            if (b >= 0) portals[b].Add((new PvsPortal([.. Enumerable.Reverse(forward)], a), (x, y, side)));
        }
        var cells = new List<PvsCell>();
        for (int c = 0; c < CellCount; c++)
        {
            var list = portals[c].Select(p =>
            {
                if (p.Portal.IsExit) return p.Portal;
                int back = portals[p.Portal.Neighbour].FindIndex(q => q.Key == p.Key);
                return p.Portal with { NeighbourPortal = back };
            }).ToList();
            cells.Add(new PvsCell(list));
        }
        return cells;
    }

    /// <summary>True when the cell's tiles do not fill their bounding rectangle (an L, T or S: a concave cell).</summary>
    public bool IsConcave(int cell) => !IsRectangle(cell);

    private bool IsRectangle(int cell)
    {
        var tiles = Tiles(cell).ToList();
        int w = tiles.Max(t => t.X) - tiles.Min(t => t.X) + 1, h = tiles.Max(t => t.Y) - tiles.Min(t => t.Y) + 1;
        return w * h == tiles.Count;
    }

    /// <summary>A random eye inside the cell (in one of its tiles, off the floor and ceiling).</summary>
    public Vector3 RandomEye(int cell, Random rng)
    {
        var tiles = Tiles(cell).ToList();
        var (x, y) = tiles[rng.Next(tiles.Count)];
        return new Vector3((x + 0.02f + 0.96f * rng.NextSingle()) * Tile, (y + 0.02f + 0.96f * rng.NextSingle()) * Tile, 0.05f + 2.9f * rng.NextSingle());
    }

    /// <summary>A random point of a random portal polygon (as a ray target).</summary>
    public Vector3 RandomPortalPoint(Random rng)
    {
        var all = _portals.OrderBy(p => p.Key).ToList();
        var ((x, y, side), shape) = all[rng.Next(all.Count)];
        return PolygonRays.PointOn(Polygon(x, y, side, shape), rng);
    }

    /// <summary>The ground truth: the cells a ray from <paramref name="eye"/> (in <paramref name="start"/>) passes through, start excluded, and whether it leaves through an exit.</summary>
    public (List<int> Cells, bool Outside) Cast(int start, Vector3 eye, Vector3 dir)
    {
        var reached = new List<int>();
        int tx = (int)MathF.Floor(eye.X / Tile), ty = (int)MathF.Floor(eye.Y / Tile);
        int cell = start;
        var p = eye;
        for (int step = 0; step < 10_000; step++)
        {
            // The next tile edge the ray crosses, and where (floor and ceiling stop it).
            float tX = dir.X > 0 ? ((tx + 1) * Tile - p.X) / dir.X : dir.X < 0 ? (tx * Tile - p.X) / dir.X : float.PositiveInfinity;
            float tY = dir.Y > 0 ? ((ty + 1) * Tile - p.Y) / dir.Y : dir.Y < 0 ? (ty * Tile - p.Y) / dir.Y : float.PositiveInfinity;
            float tZ = dir.Z > 0 ? (Height - p.Z) / dir.Z : dir.Z < 0 ? -p.Z / dir.Z : float.PositiveInfinity;
            float t = MathF.Min(tX, tY);
            if (tZ <= t) break;
            p += dir * t;
            bool alongX = tX <= tY;
            int nx = tx + (alongX ? Math.Sign(dir.X) : 0), ny = ty + (alongX ? 0 : Math.Sign(dir.Y));
            int next = Owner(nx, ny);
            if (next != cell)
            {
                // A cell boundary: through only where a portal polygon is.
                var key = alongX ? (Math.Min(tx, nx), ty, 0) : (tx, Math.Min(ty, ny), 1);
                if (!_portals.TryGetValue(key, out var shape)) break;
                var local = alongX ? new Vector2(p.Y - ty * Tile, p.Z) : new Vector2(p.X - tx * Tile, p.Z);
                if (!InsideConvex(shape, local)) break;
                if (next < 0) return (reached, true);
                cell = next;
                if (cell != start && !reached.Contains(cell)) reached.Add(cell);
            }
            tx = nx;
            ty = ny;
        }
        return (reached, false);
    }

    private static bool InsideConvex(Vector2[] poly, Vector2 q)
    {
        int sign = 0;
        for (int i = 0; i < poly.Length; i++)
        {
            var a = poly[i];
            var b = poly[(i + 1) % poly.Length];
            float cross = (b.X - a.X) * (q.Y - a.Y) - (b.Y - a.Y) * (q.X - a.X);
            int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
            if (s == 0) continue;
            if (sign == 0) sign = s;
            else if (s != sign) return false;
        }
        return true;
    }
}
