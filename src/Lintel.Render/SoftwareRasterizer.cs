using System.Numerics;
using System.Runtime.InteropServices;
using Lintel.Dat.Textures;
using Lintel.Visibility;

namespace Lintel.Render;

/// <summary>A camera-space vertex: position (x right, y up, z depth), texture coordinates and a colour multiplier (0..1).</summary>
public readonly record struct RasterVertex(Vector3 Position, Vector2 UV, Vector3 Color)
{
    public static RasterVertex Lerp(in RasterVertex a, in RasterVertex b, float t) =>
        new(Vector3.Lerp(a.Position, b.Position, t), Vector2.Lerp(a.UV, b.UV, t), Vector3.Lerp(a.Color, b.Color, t));
}

/// <summary>
/// A headless rasterizer: RGBA8 colour, float depth (camera z, smaller is nearer), and per pixel the
/// <see cref="PixelSource"/> and cell id of the last writer. Triangles are clipped in camera space against
/// the near and far planes and a guard band around the view, then filled with perspective-correct
/// attributes. Every operation is restricted to the current region (<see cref="SetRegion"/>). Buffers are
/// allocated once; drawing allocates nothing. One thread at a time.
/// </summary>
public sealed class SoftwareRasterizer
{
    // Geometry is clipped to twice the view's width and height: screen coordinates stay small enough for
    // float edge functions, and the region mask trims the rest.
    private const float GuardBand = 2f;
    private const int MaxClipVertices = 16;

    private readonly uint[] _color;
    private readonly float[] _depth;
    private readonly PixelSource[] _source;
    private readonly uint[] _cells;
    private readonly CoverageMask _mask;
    private readonly RasterVertex[] _clipIn = new RasterVertex[MaxClipVertices];
    private readonly RasterVertex[] _clipOut = new RasterVertex[MaxClipVertices];
    private readonly ScreenVertex[] _screen = new ScreenVertex[MaxClipVertices];
    private float _tanHalfFov = 1f, _aspect = 1f;
    private PixelSource _writer = PixelSource.Cell;
    private uint _writerCell;

    public SoftwareRasterizer(int width, int height)
    {
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(width);
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(height);
        Width = width;
        Height = height;
        int n = width * height;
        _color = new uint[n];
        _depth = new float[n];
        _source = new PixelSource[n];
        _cells = new uint[n];
        _mask = new CoverageMask(width, height);
        _mask.Build(ScreenRegion.FullScreen);
        Clear(Rgba.Magenta);
    }

    public int Width { get; }
    public int Height { get; }
    public TextureFilter Filter { get; set; } = TextureFilter.Nearest;

    /// <summary>The pixels the current region covers.</summary>
    public CoverageMask Region => _mask;

    /// <summary>Takes the projection (field of view, aspect) of this camera; vertices are given in its camera space.</summary>
    public void SetCamera(Camera camera)
    {
        _tanHalfFov = camera.TanHalfFov;
        _aspect = camera.Aspect;
    }

    /// <summary>Restricts all following operations to this region.</summary>
    public void SetRegion(ScreenRegion region) => _mask.Build(region);

    /// <summary>What following draws record in the source and cell buffers.</summary>
    public void SetWriter(PixelSource source, uint cellId = 0)
    {
        _writer = source;
        _writerCell = cellId;
    }

    /// <summary>The whole frame (regardless of region): colour, depth +∞, source <see cref="PixelSource.Clear"/>.</summary>
    public void Clear(Rgba color)
    {
        Array.Fill(_color, color.Packed);
        Array.Fill(_depth, float.PositiveInfinity);
        Array.Clear(_source);
        Array.Clear(_cells);
    }

    /// <summary>Depth only, inside the region (retail's Z-only clear); colour and sources stay.</summary>
    public void ClearDepth()
    {
        for (int y = _mask.YMin; y <= _mask.YMax; y++)
        {
            if (!_mask.RowBounds(y, out int x0, out int x1)) continue;
            for (int i = y * Width + x0, end = y * Width + x1; i <= end; i++)
                if (_mask.CoversIndex(i)) _depth[i] = float.PositiveInfinity;
        }
    }

    /// <summary>
    /// The sky behind everything: fills region pixels that nothing with depth has covered (depth +∞) with the
    /// gradient colour of their view ray. Depth stays +∞, so anything drawn later covers it.
    /// </summary>
    public void FillSky(Camera camera, SkyGradient sky)
    {
        ArgumentNullException.ThrowIfNull(sky);
        float t = camera.TanHalfFov, a = camera.Aspect;
        float fz = camera.Forward.Z, rz = camera.Right.Z, uz = camera.Up.Z;
        for (int y = _mask.YMin; y <= _mask.YMax; y++)
        {
            if (!_mask.RowBounds(y, out int x0, out int x1)) continue;
            float ny = (1 - (y + 0.5f) * 2 / Height) * t;
            for (int x = x0; x <= x1; x++)
            {
                int i = y * Width + x;
                if (!_mask.CoversIndex(i) || !float.IsPositiveInfinity(_depth[i])) continue;
                float nx = ((x + 0.5f) * 2 / Width - 1) * t * a;
                // The ray F + nx·R + ny·U has length √(1 + nx² + ny²) because the basis is orthonormal.
                float sinElevation = (fz + nx * rz + ny * uz) / MathF.Sqrt(1 + nx * nx + ny * ny);
                _color[i] = sky.At(sinElevation).Packed;
                _source[i] = PixelSource.Sky;
                _cells[i] = 0;
            }
        }
    }

    /// <summary>Draws one camera-space triangle (no culling here: callers decide sidedness).</summary>
    public void DrawTriangle(in RasterVertex a, in RasterVertex b, in RasterVertex c, Material material)
    {
        ArgumentNullException.ThrowIfNull(material);
        if (_mask.IsEmpty) return;
        _clipIn[0] = a;
        _clipIn[1] = b;
        _clipIn[2] = c;
        int n = 3;
        for (int plane = 0; plane < 6 && n >= 3; plane++)
            n = ClipAgainst(plane, n);
        if (n < 3) return;
        for (int i = 0; i < n; i++) _screen[i] = Project(_clipIn[i]);
        for (int i = 1; i + 1 < n; i++) Rasterize(_screen[0], _screen[i], _screen[i + 1], material);
    }

    /// <summary>A copy of the buffers as a frame.</summary>
    public RenderedFrame ToFrame(IReadOnlyList<string>? problems = null)
    {
        var bytes = MemoryMarshal.AsBytes(_color.AsSpan()).ToArray();
        return new RenderedFrame(new RgbaImage(Width, Height, bytes), (PixelSource[])_source.Clone(), (uint[])_cells.Clone(), (float[])_depth.Clone(), problems ?? []);
    }

    private float PlaneDistance(int plane, in RasterVertex v)
    {
        var p = v.Position;
        return plane switch
        {
            0 => p.Z - Camera.NearPlane,
            1 => Camera.FarPlane - p.Z,
            2 => GuardBand * _tanHalfFov * _aspect * p.Z - p.X,
            3 => GuardBand * _tanHalfFov * _aspect * p.Z + p.X,
            4 => GuardBand * _tanHalfFov * p.Z - p.Y,
            _ => GuardBand * _tanHalfFov * p.Z + p.Y,
        };
    }

    /// <summary>
    /// Sutherland–Hodgman against one plane, _clipIn → _clipIn (via _clipOut). A crossing point is always interpolated
    /// from the edge's inside vertex to its outside one, so the two triangles sharing an edge cut it at the same point
    /// bit for bit, whichever way each walks it (no crack along a clipped shared edge).
    /// </summary>
    private int ClipAgainst(int plane, int n)
    {
        bool allInside = true;
        for (int i = 0; i < n && allInside; i++) allInside = PlaneDistance(plane, _clipIn[i]) >= 0;
        if (allInside) return n;
        int m = 0;
        for (int i = 0; i < n; i++)
        {
            ref readonly var cur = ref _clipIn[i];
            ref readonly var next = ref _clipIn[(i + 1) % n];
            float dc = PlaneDistance(plane, cur), dn = PlaneDistance(plane, next);
            if (dc >= 0 && m < MaxClipVertices) _clipOut[m++] = cur;
            if ((dc >= 0) != (dn >= 0) && m < MaxClipVertices)
                _clipOut[m++] = dc >= 0 ? RasterVertex.Lerp(cur, next, dc / (dc - dn)) : RasterVertex.Lerp(next, cur, dn / (dn - dc));
        }
        Array.Copy(_clipOut, _clipIn, m);
        return m;
    }

    private ScreenVertex Project(in RasterVertex v)
    {
        float iz = 1f / v.Position.Z;
        float ndcX = v.Position.X * iz / (_tanHalfFov * _aspect), ndcY = v.Position.Y * iz / _tanHalfFov;
        // Snapped to the subpixel grid here, so the triangles that share a vertex share its exact position.
        float x = Snap((ndcX + 1) * 0.5f * Width), y = Snap((1 - ndcY) * 0.5f * Height);
        return new ScreenVertex(x, y, iz, v.UV * iz, v.Color * iz);
    }

    /// <summary>Subpixel precision of the fill: 1/1024 pixel. The guard band keeps |coordinate| ≤ 3·size ≤ 24,576 pixels, so fixed-point values fit 25 bits and edge functions 51.</summary>
    private const int SubpixelBits = 10;
    private const float SubpixelScale = 1 << SubpixelBits;

    private static float Snap(float pixels) => MathF.Round(pixels * SubpixelScale) / SubpixelScale;

    private static long Fixed(float snapped) => (long)(snapped * SubpixelScale);

    /// <summary>
    /// Fills a triangle by the rule every triangle shares: a pixel is covered when its centre is strictly inside, or on
    /// an edge that is a left edge or a flat top edge (the top-left rule), with edge functions evaluated exactly in
    /// integers on the snapped vertices. Two triangles sharing an edge see it as exact opposites, so each pixel centre on
    /// or near it is filled by exactly one of them: no crack, no pixel drawn twice.
    /// </summary>
    private void Rasterize(ScreenVertex v0, ScreenVertex v1, ScreenVertex v2, Material material)
    {
        if (!float.IsFinite(v0.X + v0.Y + v1.X + v1.Y + v2.X + v2.Y)) return;
        long x0 = Fixed(v0.X), y0 = Fixed(v0.Y), x1 = Fixed(v1.X), y1 = Fixed(v1.Y), x2 = Fixed(v2.X), y2 = Fixed(v2.Y);
        long area2 = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        if (area2 == 0) return; // degenerate
        if (area2 < 0)
        {
            (v1, v2) = (v2, v1);
            (x1, x2) = (x2, x1);
            (y1, y2) = (y2, y1);
            area2 = -area2;
        }
        var e0 = new FixedEdge(x1, y1, x2, y2);
        var e1 = new FixedEdge(x2, y2, x0, y0);
        var e2 = new FixedEdge(x0, y0, x1, y1);

        // Rows whose centre (j + ½) lies within the triangle's vertical extent.
        const long half = 1L << (SubpixelBits - 1);
        long top = Math.Min(y0, Math.Min(y1, y2)), bottom = Math.Max(y0, Math.Max(y1, y2));
        int yMin = (int)Math.Max(_mask.YMin, CeilDiv(top - half, 1L << SubpixelBits));
        int yMax = (int)Math.Min(_mask.YMax, FloorDiv(bottom - half, 1L << SubpixelBits));
        var g = new Gradients(v0, v1, v2, area2 / (SubpixelScale * SubpixelScale));
        var blend = material.Blend;
        float opacity = material.Opacity;
        var filter = Filter;
        bool textured = material.HasTexture;
        uint solid = material.Color.Packed;

        for (int y = yMin; y <= yMax; y++)
        {
            if (!_mask.RowBounds(y, out int xs, out int xe)) continue;
            long py = ((long)y << SubpixelBits) + half;
            if (!e0.NarrowSpan(py, ref xs, ref xe) || !e1.NarrowSpan(py, ref xs, ref xe) || !e2.NarrowSpan(py, ref xs, ref xe)) continue;
            float fy = y + 0.5f;
            var row = g.Row(fy);
            int rowStart = y * Width;
            for (int x = xs; x <= xe; x++)
            {
                int i = rowStart + x;
                if (!_mask.CoversIndex(i)) continue;
                float px = x + 0.5f;
                float iz = row.Iz + g.Dx.Iz * px;
                if (!(iz > 0)) continue;
                float z = 1f / iz;
                if (!(z < _depth[i])) continue;
                uint texel = textured ? material.Sample((row.Uz + g.Dx.Uz * px) * z, (row.Vz + g.Dx.Vz * px) * z, filter) : solid;
                float cr = (row.R + g.Dx.R * px) * z, cg = (row.G + g.Dx.G * px) * z, cb = (row.B + g.Dx.B * px) * z;
                float alpha = (texel >> 24) * (1f / 255);
                if (blend == MaterialBlend.AlphaTest && alpha < 0.5f) continue;
                uint shaded = Modulate(texel, cr, cg, cb);
                if (blend == MaterialBlend.Translucent)
                {
                    alpha *= opacity;
                    if (alpha <= 0) continue;
                    _color[i] = Over(shaded, _color[i], alpha);
                }
                else
                {
                    _color[i] = shaded;
                    _depth[i] = z;
                }
                _source[i] = _writer;
                _cells[i] = _writerCell;
            }
        }
    }

    private static long FloorDiv(long a, long b) => a >= 0 ? a / b : -((-a + b - 1) / b);

    private static long CeilDiv(long a, long b) => -FloorDiv(-a, b);

    private static uint Modulate(uint texel, float r, float g, float b) =>
        Scale(texel, r) | (Scale(texel >> 8, g) << 8) | (Scale(texel >> 16, b) << 16) | 0xFF000000u;

    private static uint Scale(uint channel, float f)
    {
        float v = (channel & 0xFF) * f + 0.5f;
        return v >= 255 ? 255u : v <= 0 ? 0u : (uint)v;
    }

    private static uint Over(uint src, uint dst, float alpha)
    {
        uint result = 0xFF000000u;
        for (int shift = 0; shift < 24; shift += 8)
        {
            float s = (src >> shift) & 0xFF, d = (dst >> shift) & 0xFF;
            result |= (uint)(d + (s - d) * alpha + 0.5f) << shift;
        }
        return result;
    }

    /// <summary>A projected vertex: pixel position and attributes divided by depth.</summary>
    private readonly record struct ScreenVertex(float X, float Y, float Iz, Vector2 UvIz, Vector3 ColorIz);

    /// <summary>Attributes linear in screen space (1/z, u/z, v/z, colour/z).</summary>
    private readonly record struct Attributes(float Iz, float Uz, float Vz, float R, float G, float B)
    {
        public static Attributes Of(in ScreenVertex v) => new(v.Iz, v.UvIz.X, v.UvIz.Y, v.ColorIz.X, v.ColorIz.Y, v.ColorIz.Z);

        public static Attributes operator -(in Attributes a, in Attributes b) => new(a.Iz - b.Iz, a.Uz - b.Uz, a.Vz - b.Vz, a.R - b.R, a.G - b.G, a.B - b.B);

        public static Attributes operator +(in Attributes a, in Attributes b) => new(a.Iz + b.Iz, a.Uz + b.Uz, a.Vz + b.Vz, a.R + b.R, a.G + b.G, a.B + b.B);

        public static Attributes operator *(in Attributes a, float s) => new(a.Iz * s, a.Uz * s, a.Vz * s, a.R * s, a.G * s, a.B * s);
    }

    /// <summary>Plane equations of the attributes: value(x, y) = Origin + Dx·x + Dy·y.</summary>
    private readonly struct Gradients
    {
        public Gradients(in ScreenVertex v0, in ScreenVertex v1, in ScreenVertex v2, float area)
        {
            var a0 = Attributes.Of(v0);
            var d1 = Attributes.Of(v1) - a0;
            var d2 = Attributes.Of(v2) - a0;
            float inv = 1f / area;
            Dx = (d1 * (v2.Y - v0.Y) - d2 * (v1.Y - v0.Y)) * inv;
            Dy = (d2 * (v1.X - v0.X) - d1 * (v2.X - v0.X)) * inv;
            Origin = a0 - Dx * v0.X - Dy * v0.Y;
        }

        public Attributes Origin { get; }
        public Attributes Dx { get; }
        public Attributes Dy { get; }

        /// <summary>Value at (0, y); add Dx·x for a pixel of the row.</summary>
        public Attributes Row(float y) => Origin + Dy * y;
    }

    /// <summary>
    /// Edge a→b of a positively oriented triangle in fixed point: E(p) = (b − a) × (p − a), positive inside. A pixel
    /// centre exactly on the edge is inside only for a left edge or a flat top edge (the top-left rule), so of two
    /// triangles sharing the edge (which see it as a→b and b→a, E and −E exactly) just one covers it.
    /// </summary>
    private readonly struct FixedEdge
    {
        private readonly long _ax, _ay, _dx, _dy, _bias;

        public FixedEdge(long ax, long ay, long bx, long by)
        {
            _ax = ax;
            _ay = ay;
            _dx = bx - ax;
            _dy = by - ay;
            _bias = _dy > 0 || (_dy == 0 && _dx < 0) ? 0 : 1; // inside when E ≥ bias
        }

        /// <summary>Shrinks [x0, x1] to the columns of the row at fixed-point centre y whose centres are inside (exact).</summary>
        public bool NarrowSpan(long py, ref int x0, ref int x1)
        {
            // E(x) = dx·(py − ay) − dy·(px − ax), px = (x << bits) + half: E(x) = c − a·x with a = dy << bits.
            const long half = 1L << (SubpixelBits - 1);
            long c = _dx * (py - _ay) - _dy * (half - _ax);
            long a = _dy << SubpixelBits;
            if (a == 0) return c >= _bias && x0 <= x1;
            // c − a·x ≥ bias: for a > 0, x ≤ (c − bias) / a; for a < 0, x ≥ (c − bias) / a.
            long n = c - _bias;
            if (a > 0) x1 = (int)Math.Min(x1, Math.Max(FloorDiv(n, a), -1));
            else x0 = (int)Math.Max(x0, Math.Min(CeilDiv(-n, -a), int.MaxValue / 2));
            return x0 <= x1;
        }
    }
}
