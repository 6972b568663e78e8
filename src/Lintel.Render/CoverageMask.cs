using Lintel.Visibility;

namespace Lintel.Render;

/// <summary>
/// The pixels of a <see cref="ScreenRegion"/>: a pixel is covered when its centre lies in one of the region's
/// convex polygons, boundary included (as <see cref="ScreenPolygon.Contains"/>), or within <see cref="Slack"/> of it.
/// Built by exact scanline spans per polygon; each row also keeps the bounds of its covered pixels so that drawing
/// skips empty parts. Reused between steps: rebuilding clears only the rows the previous region touched.
/// </summary>
public sealed class CoverageMask
{
    private readonly byte[] _mask;
    private readonly int[] _rowMin;
    private readonly int[] _rowMax;

    /// <summary>
    /// How far outside its polygons (in pixels) a region still covers a pixel centre. A portal's region and the walls
    /// round its opening come from the same vertices by two float paths (PView's projection, the rasterizer's snapped
    /// one) that differ by far less than this; without it a pixel centre between the two would belong to neither and stay
    /// at the clear colour. Too small to show: what a region over-covers by it is drawn again by depth, or hidden by the
    /// walls that surround every opening.
    /// </summary>
    public const double Slack = 1.0 / 256;

    public CoverageMask(int width, int height)
    {
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(width);
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(height);
        Width = width;
        Height = height;
        _mask = new byte[width * height];
        _rowMin = new int[height];
        _rowMax = new int[height];
        Array.Fill(_rowMin, int.MaxValue);
        Array.Fill(_rowMax, -1);
        YMin = height;
        YMax = -1;
    }

    public int Width { get; }
    public int Height { get; }

    /// <summary>First covered row (Height when empty).</summary>
    public int YMin { get; private set; }

    /// <summary>Last covered row (−1 when empty).</summary>
    public int YMax { get; private set; }

    public bool IsEmpty => YMax < YMin;

    public bool Covers(int x, int y) => (uint)x < (uint)Width && (uint)y < (uint)Height && _mask[y * Width + x] != 0;

    /// <summary>Covers(x, y) for an index y·Width + x known to be on screen.</summary>
    internal bool CoversIndex(int index) => _mask[index] != 0;

    /// <summary>Bounds of row y's covered pixels; false if none.</summary>
    public bool RowBounds(int y, out int x0, out int x1)
    {
        x0 = _rowMin[y];
        x1 = _rowMax[y];
        return x0 <= x1;
    }

    public int CoveredCount()
    {
        int n = 0;
        for (int y = YMin; y <= YMax; y++)
            for (int x = Math.Max(_rowMin[y], 0); x <= _rowMax[y]; x++)
                n += _mask[y * Width + x];
        return n;
    }

    public void Build(ScreenRegion region)
    {
        ArgumentNullException.ThrowIfNull(region);
        Reset();
        foreach (var polygon in region.Polygons) Add(polygon);
    }

    private void Reset()
    {
        for (int y = YMin; y <= YMax; y++)
        {
            if (_rowMin[y] <= _rowMax[y]) Array.Clear(_mask, y * Width + _rowMin[y], _rowMax[y] - _rowMin[y] + 1);
            _rowMin[y] = int.MaxValue;
            _rowMax[y] = -1;
        }
        YMin = Height;
        YMax = -1;
    }

    private void Add(ScreenPolygon polygon)
    {
        var v = polygon.Vertices;
        int n = v.Count;
        if (n < 3) return;
        // Orientation from the signed area, so a clockwise polygon is still filled rather than lost.
        double area = 0, yLo = double.MaxValue, yHi = double.MinValue;
        for (int i = 0; i < n; i++)
        {
            var p = v[i];
            var q = v[(i + 1) % n];
            area += (double)p.X * q.Y - (double)q.X * p.Y;
            yLo = Math.Min(yLo, p.Y);
            yHi = Math.Max(yHi, p.Y);
        }
        if (!(Math.Abs(area) > 1e-12)) return;
        double sign = area > 0 ? 1 : -1;

        // NDC y of row j's centre is 1 − (j + ½)·2/H.
        int j0 = Math.Max(0, (int)Math.Ceiling((1 - yHi) * Height / 2 - 0.5 - Slack));
        int j1 = Math.Min(Height - 1, (int)Math.Floor((1 - yLo) * Height / 2 - 0.5 + Slack));
        // An NDC unit is W/2 pixels across and H/2 down: an edge a→b admits centres within Slack pixels of its line when
        // its cross product, an NDC quantity, is ≥ −Slack·√(dx²·sy² + dy²·sx²).
        double sx = 2.0 / Width, sy = 2.0 / Height;
        for (int j = j0; j <= j1; j++)
        {
            double y = 1 - (j + 0.5) * 2 / Height;
            double lo = double.NegativeInfinity, hi = double.PositiveInfinity;
            bool empty = false;
            for (int i = 0; i < n && !empty; i++)
            {
                var a = v[i];
                var b = v[(i + 1) % n];
                // Inside: sign·((b − a) × (p − a)) ≥ −slack, linear in p.x: c − dy·x ≥ 0.
                double dx = sign * ((double)b.X - a.X), dy = sign * ((double)b.Y - a.Y);
                double c = dx * (y - a.Y) + dy * a.X + Slack * Math.Sqrt(dx * dx * sy * sy + dy * dy * sx * sx);
                if (dy > 0) hi = Math.Min(hi, c / dy);
                else if (dy < 0) lo = Math.Max(lo, c / dy);
                else if (c < 0) empty = true;
            }
            if (empty || lo > hi) continue;
            // NDC x of column i's centre is (i + ½)·2/W − 1.
            int i0 = (int)Math.Max(0, Math.Ceiling((lo + 1) * Width / 2 - 0.5));
            int i1 = (int)Math.Min(Width - 1, Math.Floor((hi + 1) * Width / 2 - 0.5));
            if (i0 > i1) continue;
            Array.Fill(_mask, (byte)1, j * Width + i0, i1 - i0 + 1);
            _rowMin[j] = Math.Min(_rowMin[j], i0);
            _rowMax[j] = Math.Max(_rowMax[j], i1);
            YMin = Math.Min(YMin, j);
            YMax = Math.Max(YMax, j);
        }
    }
}
