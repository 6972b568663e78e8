using System.Numerics;
using System.Text.Json;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.Render;
using Lintel.World;
using Microsoft.Extensions.Caching.Memory;
using LandDefs = Lintel.World.LandDefs;

namespace Lintel.Viewer;

/// <summary>A request for something the world does not have (404), or a malformed id (400).</summary>
internal sealed class ApiException(int status, string message) : Exception(message)
{
    public int Status { get; } = status;
}

/// <summary>
/// The world as the page needs it, one JSON document (or PNG) per id the world holds (404 for any other, never
/// cached), kept in a cache bounded in bytes (the least recently used answer goes first): the manifest's places
/// and views, landblocks (terrain, retail texture merging per land cell, building shells, outdoor statics, the map),
/// EnvCells (geometry as the software renderer meshes it, portals, stab list, statics), models, surfaces and textures.
/// Positions are in each record's own frame, as the dats give them; the page places them.
/// </summary>
internal sealed class WorldApi
{
    private static readonly JsonSerializerOptions Json = new() { PropertyNamingPolicy = JsonNamingPolicy.CamelCase };
    private readonly ViewerWorld _world;
    private readonly MemoryCache _cache;
    private readonly MeshCache _meshes;

    /// <param name="cacheBytes">The most bytes of answers kept.</param>
    public WorldApi(ViewerWorld world, long cacheBytes = 64L << 20)
    {
        _world = world;
        _meshes = new MeshCache(world.Graph); // charged to the world graph's budget, as the records they are built from
        _cache = new MemoryCache(new MemoryCacheOptions { SizeLimit = cacheBytes, TrackStatistics = true, CompactionPercentage = 0.25 });
    }

    /// <summary>Bytes of answers held in the cache now.</summary>
    public long CachedBytes => _cache.GetCurrentStatistics()?.CurrentEstimatedSize ?? 0;

    /// <summary>Answers held in the cache now.</summary>
    public long CachedEntries => _cache.GetCurrentStatistics()?.CurrentEntryCount ?? 0;

    public byte[] Health(int sessions) => Serialize(new
    {
        world = Path.GetFullPath(_world.Directory),
        landblocks = _world.Landblocks.Count,
        cells = _world.EnvCellCount,
        landCells = _world.Landblocks.Count * LandDefs.CellsPerBlock * LandDefs.CellsPerBlock,
        sessions,
    });

    public byte[] WorldInfo() => Cached("world", () => new
    {
        name = _world.Manifest?.Name ?? Path.GetFileName(Path.GetFullPath(_world.Directory)),
        landblocks = _world.Landblocks.Select(Hex16),
        bodySetup = Hex(_world.BodySetup.Id),
        body = new
        {
            spheres = _world.BodyShape.Spheres.Select(s => new { center = V(s.Center), radius = s.Radius }),
            height = _world.BodyShape.Height,
            radius = _world.BodyShape.Radius,
        },
        tickRate = (int)Math.Round(1 / Simulation.TickSeconds),
        places = (_world.Manifest?.Places ?? []).Select(p => new { name = p.Name, cell = p.CellId.ToString(), position = new[] { p.Point.X, p.Point.Y, p.Point.Z }, description = p.Description }),
        views = (_world.Manifest?.Views ?? []).Select(v => new { name = v.Name, cell = v.CellId.ToString(), eye = new[] { v.Eye.Origin.X, v.Eye.Origin.Y, v.Eye.Origin.Z }, yaw = v.Yaw, pitch = v.Pitch, fov = v.Fov, description = v.Description }),
        terrain = TerrainInfo(),
        sky = SkyInfo(),
    });

    /// <summary>
    /// The Region's sky (its first day group, as retail picks one a day by chance and the viewer takes the first): the
    /// time-of-day keyframes (fog, ambient and directional colours, the light's heading and pitch, sky object
    /// replacements) and the sky objects with their time windows and arcs; null when the Region has none. Times are
    /// fractions of the day, whose length in seconds is the Region's GameTime.
    /// </summary>
    private object? SkyInfo()
    {
        var region = _world.Source.Region;
        if (region.Sky is not { DayGroups.Count: > 0 } sky || sky.DayGroups[0].SkyTimes.Count == 0) return null;
        var group = sky.DayGroups[0];
        static int[] Rgb(Lintel.Dat.ColorArgb c) => [c.R, c.G, c.B];
        return new
        {
            dayLength = region.GameTime.DayLength,
            dayGroup = group.DayName,
            times = group.SkyTimes.OrderBy(t => t.Begin).Select(t => new
            {
                begin = t.Begin,
                fog = Rgb(t.WorldFogColor),
                fogMin = t.MinWorldFog,
                fogMax = t.MaxWorldFog,
                ambient = Rgb(t.AmbColor),
                ambientBright = t.AmbBright,
                light = Rgb(t.DirColor),
                lightBright = t.DirBright,
                lightHeading = t.DirHeading,
                lightPitch = t.DirPitch,
                replaces = t.SkyObjectReplaces.Select(r => new { index = r.ObjectIndex, gfx = r.GfxObjId == 0 ? null : Hex(r.GfxObjId), rotate = r.Rotate, transparent = r.Transparent, luminosity = r.Luminosity }),
            }),
            objects = group.SkyObjects.Select(o => new
            {
                beginTime = o.BeginTime,
                endTime = o.EndTime,
                beginAngle = o.BeginAngle,
                endAngle = o.EndAngle,
                gfx = o.DefaultGfxObjId == 0 ? null : Hex(o.DefaultGfxObjId),
            }),
        };
    }

    /// <summary>The Region's terrain textures and alpha maps (surface-texture ids the page fetches as PNG), or null when it has none.</summary>
    private object? TerrainInfo()
    {
        var merge = _world.Source.Region.Terrain.LandSurfaces.TexMerge;
        if (merge.TerrainDescs.Count == 0) return null;
        var types = Enumerable.Range(0, TerrainBlend.RoadType + 1).Select(t => TerrainBlend.TerrainTexture(merge, t) is { } tex ? new { texture = Hex(tex.TextureId), tiling = Math.Max(1u, tex.TexTiling) } : null);
        return new { types, alphaMaps = TerrainBlend.AlphaMaps(merge).Select(Hex) };
    }

    public byte[] LandblockJson(string idText)
    {
        ushort id = ParseLandblock(idText);
        return Cached("lb" + id, () =>
        {
            var block = _world.Graph.GetLandblock(id) ?? throw new ApiException(404, $"landblock 0x{id:X4} is not in this world");
            var t = block.Terrain;
            var merge = _world.Source.Region.Terrain.LandSurfaces.TexMerge;
            var palette = TerrainPalette.Default;
            var cells = new List<object>(64);
            for (int cx = 0; cx < LandDefs.CellsPerBlock; cx++)
            {
                for (int cy = 0; cy < LandDefs.CellsPerBlock; cy++)
                {
                    uint code = TerrainBlend.PaletteCode(t.TerrainWord(cx, cy), t.TerrainWord(cx + 1, cy), t.TerrainWord(cx + 1, cy + 1), t.TerrainWord(cx, cy + 1));
                    var blend = merge.TerrainDescs.Count > 0 ? TerrainBlend.Select(merge, code) : null;
                    cells.Add(new
                    {
                        split = t.CellSplitsSouthWestToNorthEast(cx, cy) ? "sw-ne" : "se-nw",
                        blend = blend == null ? null : new
                        {
                            baseType = blend.BaseType,
                            overlays = blend.Overlays.Select(o => new[] { o.TerrainType, o.AlphaMap, o.Rotation }),
                            roads = blend.Roads.Select(o => new[] { o.TerrainType, o.AlphaMap, o.Rotation }),
                        },
                    });
                }
            }
            var colors = new List<int[]>(81);
            for (int vx = 0; vx <= LandDefs.CellsPerBlock; vx++)
                for (int vy = 0; vy <= LandDefs.CellsPerBlock; vy++)
                {
                    var c = palette.For(t.TerrainWord(vx, vy));
                    colors.Add([c.R, c.G, c.B]);
                }
            return new
            {
                id = Hex16(id),
                heights = t.Heights.ToArray().Select(h => MathF.Round(h, 3)),
                normals = Normals(id),
                colors,
                cells,
                flatDungeon = t.AllHeightsZero && block.Buildings.Count == 0 && block.EnvCells.Count > 0,
                buildings = block.Buildings.Select(b => new
                {
                    model = Hex(b.Model.GfxObjId),
                    frame = F(b.ShellFrame),
                    scale = b.Model.Scale,
                    portals = b.Portals.Select(p => p.OtherCell.ToString()),
                }),
                // The order PView lists a landblock's objects in: its statics, then its scenery.
                statics = block.Statics.Concat(block.Scenery).Select(s => new { model = Hex(s.ModelId), frame = F(s.Frame), scale = s.Scale }),
                envCells = block.EnvCells.OrderBy(c => c.Id.Value).Select(c => new { id = c.Id.ToString(), bounds = Bounds(c), seenOutside = c.SeenOutside }),
            };
        });
    }

    /// <summary>
    /// The terrain's vertex normals (9×9 × xyz, index <c>vx·9 + vy</c>): the heightfield's gradient by central
    /// differences over 24 m, reaching into the neighbouring landblocks where the world has them, so a vertex on a cell
    /// or landblock edge has one normal for every triangle round it (lit without seams).
    /// </summary>
    private float[] Normals(ushort id)
    {
        int bx = id >> 8, by = id & 0xFF;
        var blocks = new Lintel.World.Terrain.LandblockTerrain?[3, 3];
        for (int dx = -1; dx <= 1; dx++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int x = bx + dx, y = by + dy;
                if (x is >= 0 and <= 0xFE && y is >= 0 and <= 0xFE) blocks[dx + 1, dy + 1] = _world.Graph.GetLandblock((ushort)(x << 8 | y))?.Terrain;
            }
        // The height at vertex (vx, vy) of this landblock's grid, vx and vy in -1..9; null where no landblock has it.
        float? H(int vx, int vy)
        {
            int dx = vx < 0 ? -1 : vx > 8 ? 1 : 0, dy = vy < 0 ? -1 : vy > 8 ? 1 : 0;
            var t = blocks[dx + 1, dy + 1];
            if (t == null) return null;
            return t.Heights[(vx - dx * 8) * 9 + (vy - dy * 8)];
        }
        var normals = new float[81 * 3];
        for (int vx = 0; vx <= 8; vx++)
            for (int vy = 0; vy <= 8; vy++)
            {
                float h = H(vx, vy)!.Value;
                float Slope(float? before, float? after) =>
                    before is { } b && after is { } a ? (a - b) / (2 * LandDefs.CellLength) : after is { } a1 ? (a1 - h) / LandDefs.CellLength : before is { } b1 ? (h - b1) / LandDefs.CellLength : 0;
                var n = Vector3.Normalize(new Vector3(-Slope(H(vx - 1, vy), H(vx + 1, vy)), -Slope(H(vx, vy - 1), H(vx, vy + 1)), 1));
                normals[(vx * 9 + vy) * 3] = R(n.X);
                normals[(vx * 9 + vy) * 3 + 1] = R(n.Y);
                normals[(vx * 9 + vy) * 3 + 2] = R(n.Z);
            }
        return normals;
    }

    public byte[] CellJson(string idText)
    {
        var id = ParseCell(idText);
        return Cached("cell" + id.Value, () =>
        {
            var cell = _world.Graph.GetEnvCell(id) ?? throw new ApiException(404, $"EnvCell {id} is not in this world");
            var polys = cell.Structure.PortalPolygons;
            return new
            {
                id = id.ToString(),
                frame = F(cell.Frame),
                seenOutside = cell.SeenOutside,
                stabList = cell.StabList.Select(s => s.ToString()),
                portals = cell.Portals.Select(p => new
                {
                    other = p.ExitsToOutside ? null : p.OtherCell.ToString(),
                    vertices = polys[p.PolygonIndex].Vertices.Select(V),
                }),
                mesh = MeshJson(_meshes.For(cell.Structure)),
                surfaces = cell.SurfaceIds.Select(Hex),
                statics = cell.Statics.Select(s => new { model = Hex(s.ModelId), frame = F(s.Frame), scale = s.Scale }),
                bounds = Bounds(cell),
            };
        });
    }

    public byte[] ModelJson(string idText)
    {
        uint id = ParseId(idText, "model");
        return Cached("model" + id, () =>
        {
            if (id >> 24 == 0x02)
            {
                if (!_world.Source.Portal.Contains(id)) throw new ApiException(404, $"Setup 0x{id:X8} is not in this world");
                var parts = _world.Assets.GetParts(id);
                return (object)new { kind = "setup", parts = parts.Select(p => new { gfx = Hex(p.GfxObj.Id), frame = F(p.Frame), scale = p.Scale }) };
            }
            var gfx = _world.Assets.GetGfxObj(id) ?? throw new ApiException(404, $"GfxObj 0x{id:X8} is not in this world (or cannot be read)");
            return new { kind = "gfx", mesh = MeshJson(_meshes.For(gfx)), surfaces = gfx.Surfaces.Select(Hex) };
        });
    }

    public byte[] SurfaceJson(string idText)
    {
        uint id = ParseId(idText, "surface");
        if (id >> 24 != 0x08) throw new ApiException(400, $"0x{id:X8} is not a Surface id (0x08……)");
        if (!_world.Source.Portal.Contains(id)) throw new ApiException(404, $"Surface 0x{id:X8} is not in this world");
        return Cached("surface" + id, () =>
        {
            var m = _world.Assets.GetMaterial(id);
            return new
            {
                // Numbers, not a byte array (which JSON would carry as base64).
                color = new int[] { m.Color.R, m.Color.G, m.Color.B },
                blend = m.Blend switch { MaterialBlend.AlphaTest => "alphatest", MaterialBlend.Translucent => "translucent", _ => "opaque" },
                opacity = m.Opacity,
                luminous = m.Luminous,
                texture = m.HasTexture,
                // The texture's mean colour: what a page draws while the texture is on its way.
                average = m.HasTexture && m.ToImage() is { } image ? Average(image) : null,
                fallback = m.IsFallback,
            };
        });
    }

    /// <summary>A Surface's texture (0x08……, through the clip-map rule) or a SurfaceTexture's (0x05……, for terrain and alpha maps) as PNG.</summary>
    public byte[] TexturePng(string idText)
    {
        uint id = ParseId(idText, "texture");
        uint kind = id >> 24;
        if (kind is not (0x08 or 0x05)) throw new ApiException(400, $"0x{id:X8} is neither a Surface (0x08……) nor a SurfaceTexture (0x05……)");
        if (!_world.Source.Portal.Contains(id)) throw new ApiException(404, $"0x{id:X8} is not in this world");
        return CachedBytesFor("tex" + id, () =>
        {
            RgbaImage? image = kind == 0x08 ? _world.Assets.GetMaterial(id).ToImage() : DecodeSurfaceTexture(id);
            return PngFile.Encode(image ?? throw new ApiException(404, $"0x{id:X8} has no texture"));
        });
    }

    private static int[] Average(RgbaImage image)
    {
        long r = 0, g = 0, b = 0, n = 0;
        var px = image.Pixels;
        for (int i = 0; i + 3 < px.Length; i += 4)
        {
            if (px[i + 3] < 128) continue; // holes of a clip map are not its colour
            r += px[i];
            g += px[i + 1];
            b += px[i + 2];
            n++;
        }
        return n == 0 ? [255, 255, 255] : [(int)(r / n), (int)(g / n), (int)(b / n)];
    }

    private RgbaImage DecodeSurfaceTexture(uint id)
    {
        try
        {
            var records = _world.Source.Records; // the decoded image is not kept: the bounded cache keeps the PNG
            var tex = records.Get<SurfaceTexture>(id);
            if (tex.RenderSurfaceIds.Count == 0) throw new ApiException(404, $"SurfaceTexture 0x{id:X8} lists no render surfaces");
            var render = records.Get<RenderSurface>(tex.RenderSurfaceIds[0]);
            var palette = TextureDecoder.RequiresPalette(render.Format) && render.DefaultPaletteId is uint p and not 0 ? records.Get<Palette>(p) : null;
            return TextureDecoder.Decode(render, palette, default);
        }
        catch (Exception e) when (e is WorldDataException or Lintel.Dat.DatFormatException or TextureDecodeException)
        {
            throw new ApiException(404, $"SurfaceTexture 0x{id:X8}: {e.Message}");
        }
    }

    private static object MeshJson(Mesh mesh) => new
    {
        positions = mesh.Positions.SelectMany(p => new[] { R(p.X), R(p.Y), R(p.Z) }),
        uvs = mesh.UVs.SelectMany(p => new[] { R(p.X), R(p.Y) }),
        indices = mesh.Indices,
        parts = mesh.Parts.Select(p => new { surface = p.SurfaceIndex, first = p.FirstTriangle, count = p.TriangleCount, twoSided = p.TwoSided }),
    };

    /// <summary>An EnvCell's box in its landblock's frame (for the map).</summary>
    private object Bounds(Lintel.World.Cells.EnvCell cell)
    {
        var mesh = _meshes.For(cell.Structure);
        var min = new Vector3(float.MaxValue);
        var max = new Vector3(float.MinValue);
        foreach (var p in mesh.Positions.Length > 0 ? mesh.Positions : [Vector3.Zero])
        {
            var g = cell.Frame.LocalToGlobal(p);
            min = Vector3.Min(min, g);
            max = Vector3.Max(max, g);
        }
        return new { min = V(min), max = V(max) };
    }

    private byte[] Cached(string key, Func<object> build) => CachedBytesFor(key, () => Serialize(build()));

    /// <summary>The cached answer for <paramref name="key"/>, else built and cached with its size (an ApiException is not cached).</summary>
    private byte[] CachedBytesFor(string key, Func<byte[]> build)
    {
        if (_cache.TryGetValue(key, out byte[]? hit) && hit != null) return hit;
        var bytes = build();
        _cache.Set(key, bytes, new MemoryCacheEntryOptions { Size = bytes.Length + key.Length * 2 + 64 });
        return bytes;
    }

    private static byte[] Serialize(object value) => JsonSerializer.SerializeToUtf8Bytes(value, Json);

    private static float R(float v) => MathF.Round(v, 4);

    private static float[] V(Vector3 v) => [R(v.X), R(v.Y), R(v.Z)];

    private static object F(AFrame f) => new { origin = V(f.Origin), orientation = new[] { f.Orientation.X, f.Orientation.Y, f.Orientation.Z, f.Orientation.W } };

    private static string Hex(uint id) => $"0x{id:X8}";

    private static string Hex16(ushort id) => $"0x{id:X4}";

    private static uint ParseId(string text, string what) =>
        CellIdLike.TryParseHex(text, out uint id) ? id : throw new ApiException(400, $"'{text}' is not a {what} id");

    private static CellId ParseCell(string text) =>
        CellId.TryParse(text, out var id) && id.IsEnvCell ? id : throw new ApiException(400, $"'{text}' is not an EnvCell id (0xXXYY0100–0xXXYYFFFD)");

    /// <summary>A landblock id 0xXXYY (each part 0x00–0xFE), or a cell id naming one; anything else is a 400 naming the text.</summary>
    private static ushort ParseLandblock(string text)
    {
        if (CellIdLike.TryParseHex(text, out uint v) && v <= 0xFFFF)
        {
            if ((v >> 8) <= 0xFE && (v & 0xFF) <= 0xFE) return (ushort)v;
            throw new ApiException(400, $"'{text}' is not a landblock id: 0x{v:X4} has a part past 0xFE");
        }
        return CellId.TryParse(text, out var c) && c.IsInRange ? c.Landblock : throw new ApiException(400, $"'{text}' is not a landblock id (0xXXYY)");
    }
}
