using System.Numerics;
using System.Text.Json.Nodes;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Render;

/// <summary>What a <see cref="GltfExporter"/> writes: a landblock, one EnvCell, or one building with its interior.</summary>
public abstract record GltfScope
{
    private GltfScope()
    {
    }

    /// <summary>A landblock: its terrain (none for a dungeon's flat, building-less landblock), building shells, outdoor statics and scenery, and every EnvCell.</summary>
    public sealed record WholeLandblock(ushort Landblock) : GltfScope;

    /// <summary>One EnvCell and its statics.</summary>
    public sealed record OneCell(CellId Cell) : GltfScope;

    /// <summary>A building (by its index in the landblock's list): its shell and every interior cell its doors lead into.</summary>
    public sealed record OneBuilding(ushort Landblock, int Index) : GltfScope;
}

/// <summary>
/// Writes part of a world as one binary glTF 2.0 file (.glb) with its textures: one node per cell, each carrying the
/// cell graph in its <c>extras</c> (cell id, portals with their neighbours and sides, stab list, seen_outside), plus
/// nodes for building shells, statics and terrain. Geometry is what the software renderer draws (<see cref="MeshBuilder"/>);
/// AC's z-up frame is turned to glTF's y-up by the root node. Unknown ids are an <see cref="ArgumentException"/>.
/// </summary>
public static class GltfExporter
{
    private const float RoundTo = 1e-5f;

    /// <summary>Writes <paramref name="scope"/> of <paramref name="graph"/> to <paramref name="output"/>.</summary>
    public static void Write(CellGraph graph, IAssetSource assets, GltfScope scope, Stream output)
    {
        ArgumentNullException.ThrowIfNull(graph);
        ArgumentNullException.ThrowIfNull(assets);
        ArgumentNullException.ThrowIfNull(scope);
        ArgumentNullException.ThrowIfNull(output);
        var w = new Writer(assets);
        switch (scope)
        {
            case GltfScope.WholeLandblock lb:
                {
                    var block = graph.GetLandblock(lb.Landblock) ?? throw new ArgumentException($"landblock 0x{lb.Landblock:X4} is not in this world", nameof(scope));
                    // A dungeon's landblock is all zero heights and no buildings: its terrain is never seen (retail draws no
                    // landscape there), and exported it would be a grey plane through the cells at z = 0.
                    bool dungeon = block.Terrain.AllHeightsZero && block.Buildings.Count == 0 && block.EnvCells.Count > 0;
                    if (!dungeon) w.Terrain(block);
                    for (int i = 0; i < block.Buildings.Count; i++) w.Shell(block, i);
                    foreach (var s in block.Statics) w.Static(s, block.Id, CellId.None, "static");
                    foreach (var s in block.Scenery) w.Static(s, block.Id, CellId.None, "scenery");
                    foreach (var cell in block.EnvCells.OrderBy(c => c.Id.Value)) w.Cell(cell);
                    break;
                }
            case GltfScope.OneCell one:
                w.Cell(graph.GetEnvCell(one.Cell) ?? throw new ArgumentException($"EnvCell {one.Cell} is not in this world", nameof(scope)));
                break;
            case GltfScope.OneBuilding b:
                {
                    var block = graph.GetLandblock(b.Landblock) ?? throw new ArgumentException($"landblock 0x{b.Landblock:X4} is not in this world", nameof(scope));
                    if (b.Index < 0 || b.Index >= block.Buildings.Count) throw new ArgumentException($"landblock 0x{b.Landblock:X4} has {block.Buildings.Count} buildings; no building {b.Index}", nameof(scope));
                    w.Shell(block, b.Index);
                    foreach (var cell in Interior(graph, block.Buildings[b.Index])) w.Cell(cell);
                    break;
                }
        }
        w.WriteGlb(output);
    }

    /// <summary>The cells reachable from a building's doors through cell portals.</summary>
    private static List<EnvCell> Interior(CellGraph graph, Building building)
    {
        var seen = new HashSet<CellId>();
        var queue = new Queue<CellId>(building.Portals.Select(p => p.OtherCell));
        var cells = new List<EnvCell>();
        while (queue.Count > 0)
        {
            var id = queue.Dequeue();
            if (!seen.Add(id) || graph.GetEnvCell(id) is not { } cell) continue;
            cells.Add(cell);
            foreach (var p in cell.Portals)
                if (!p.ExitsToOutside) queue.Enqueue(p.OtherCell);
        }
        return [.. cells.OrderBy(c => c.Id.Value)];
    }

    private sealed class Writer(IAssetSource assets)
    {
        private readonly MemoryStream _bin = new();
        private readonly JsonArray _nodes = [], _meshes = [], _accessors = [], _views = [], _materials = [], _textures = [], _images = [];
        private readonly JsonArray _rootChildren = [];
        private readonly Dictionary<(Mesh, string), int> _meshIndex = new(ReferenceTupleComparer.Instance);
        private readonly Dictionary<(uint Surface, bool TwoSided), int> _materialIndex = [];
        private readonly Dictionary<uint, int> _imageIndex = [];
        private readonly MeshCache _cache = new();
        private ushort? _origin;

        /// <summary>The first landblock written is the file's origin; others are offset from it.</summary>
        private Vector3 Offset(ushort landblock)
        {
            _origin ??= landblock;
            var from = CellId.FromParts((byte)(_origin.Value >> 8), (byte)_origin.Value, CellId.LandBlockPart);
            var to = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, CellId.LandBlockPart);
            return LandDefs.GetBlockOffset(from, to);
        }

        public void Terrain(Landblock block)
        {
            var mesh = MeshBuilder.FromTerrain(block.Terrain, TerrainPalette.Default);
            int m = MeshOf(mesh, null, $"terrain 0x{block.Id:X4}");
            AddNode(new JsonObject { ["name"] = $"terrain 0x{block.Id:X4}", ["mesh"] = m, ["translation"] = Vec(Offset(block.Id)), ["extras"] = new JsonObject { ["landblock"] = $"0x{block.Id:X4}" } });
        }

        public void Shell(Landblock block, int index)
        {
            var b = block.Buildings[index];
            var gfx = b.Model.Source;
            int m = MeshOf(_cache.For(gfx), gfx.Surfaces, $"shell 0x{b.Model.GfxObjId:X8}");
            var node = Placed($"building {index} of 0x{block.Id:X4}", b.ShellFrame, block.Id, b.Model.Scale);
            node["mesh"] = m;
            node["extras"] = new JsonObject
            {
                ["building"] = index,
                ["model"] = $"0x{b.Model.GfxObjId:X8}",
                ["doors"] = new JsonArray([.. b.Portals.Select(p => (JsonNode)new JsonObject { ["cell"] = p.OtherCell.ToString(), ["portal"] = p.OtherPortalIndex, ["portalSide"] = p.PortalSide, ["stabList"] = Ids(p.StabList) })]),
            };
            AddNode(node);
        }

        public void Cell(EnvCell cell)
        {
            int m = MeshOf(_cache.For(cell.Structure.Source), cell.SurfaceIds, $"cell structure 0x{cell.EnvironmentId:X8}/{cell.Structure.StructureIndex}");
            var node = Placed($"cell {cell.Id}", cell.Frame, cell.Id.Landblock, 1);
            node["mesh"] = m;
            node["extras"] = new JsonObject
            {
                ["cell"] = cell.Id.ToString(),
                ["seenOutside"] = cell.SeenOutside,
                ["stabList"] = Ids(cell.StabList),
                ["portals"] = new JsonArray([.. cell.Portals.Select(p => (JsonNode)new JsonObject
                {
                    ["other"] = p.ExitsToOutside ? null : p.OtherCell.ToString(),
                    ["exit"] = p.ExitsToOutside,
                    ["otherPortal"] = p.OtherPortalIndex,
                    ["portalSide"] = p.PortalSide,
                    ["polygon"] = new JsonArray([.. cell.Structure.PortalPolygons[p.PolygonIndex].Vertices.Select(v => (JsonNode)Vec(v))]),
                })]),
            };
            AddNode(node);
            foreach (var s in cell.Statics) Static(s, cell.Id.Landblock, cell.Id, "static");
        }

        /// <summary>
        /// An object (a static or a scenery instance): a node per part, each an instance of the part's one shared mesh
        /// (written once however many objects use it). A scaled object scales its parts' offsets as well as the parts.
        /// </summary>
        public void Static(StaticObject s, ushort landblock, CellId cell, string kind)
        {
            foreach (var part in assets.GetParts(s.ModelId))
            {
                int m = MeshOf(_cache.For(part.GfxObj), part.GfxObj.Surfaces, $"model 0x{part.GfxObj.Id:X8}");
                var partFrame = s.Scale == 1 ? part.Frame : new AFrame(part.Frame.Origin * s.Scale, part.Frame.Orientation);
                var node = Placed($"{kind} 0x{s.ModelId:X8}", s.Frame.Combine(partFrame), landblock, part.Scale * s.Scale);
                node["mesh"] = m;
                node["extras"] = new JsonObject { ["model"] = $"0x{s.ModelId:X8}", ["kind"] = kind, ["cell"] = cell == CellId.None ? null : cell.ToString() };
                AddNode(node);
            }
        }

        private JsonObject Placed(string name, AFrame frame, ushort landblock, float scale)
        {
            var q = frame.Orientation;
            var node = new JsonObject
            {
                ["name"] = name,
                ["translation"] = Vec(frame.Origin + Offset(landblock)),
                ["rotation"] = new JsonArray(R(q.X), R(q.Y), R(q.Z), R(q.W)),
            };
            if (scale != 1) node["scale"] = new JsonArray(scale, scale, scale);
            return node;
        }

        private void AddNode(JsonObject node)
        {
            _nodes.Add(node);
            _rootChildren.Add(_nodes.Count - 1);
        }

        private int MeshOf(Mesh mesh, IReadOnlyList<uint>? surfaces, string name)
        {
            string key = surfaces == null ? "" : string.Join(',', surfaces);
            if (_meshIndex.TryGetValue((mesh, key), out int existing)) return existing;
            var primitives = new JsonArray();
            if (mesh.TriangleCount > 0)
            {
                int pos = Accessor(mesh.Positions, true);
                int? uv = surfaces != null ? Accessor(mesh.UVs) : null; // vertex-coloured terrain has no texture to map
                int? color = mesh.Colors != null ? Accessor(mesh.Colors.Select(c => new Vector3(c.R, c.G, c.B) / 255f).ToArray(), false) : null;
                foreach (var part in mesh.Parts)
                {
                    if (part.TriangleCount == 0) continue;
                    var attributes = new JsonObject { ["POSITION"] = pos };
                    if (uv is int u) attributes["TEXCOORD_0"] = u;
                    if (color is int c) attributes["COLOR_0"] = c;
                    var p = new JsonObject { ["attributes"] = attributes, ["indices"] = Indices(mesh.Indices.AsSpan(part.FirstTriangle * 3, part.TriangleCount * 3)), ["mode"] = 4 };
                    uint surface = part.SurfaceIndex >= 0 && surfaces != null && part.SurfaceIndex < surfaces.Count ? surfaces[part.SurfaceIndex] : 0;
                    p["material"] = MaterialOf(surface, part.TwoSided);
                    primitives.Add(p);
                }
            }
            if (primitives.Count == 0) return -1;
            _meshes.Add(new JsonObject { ["name"] = name, ["primitives"] = primitives });
            int index = _meshes.Count - 1;
            _meshIndex[(mesh, key)] = index;
            return index;
        }

        private int MaterialOf(uint surface, bool twoSided)
        {
            if (_materialIndex.TryGetValue((surface, twoSided), out int existing)) return existing;
            var pbr = new JsonObject { ["metallicFactor"] = 0.0, ["roughnessFactor"] = 1.0 };
            var material = new JsonObject { ["name"] = surface == 0 ? "vertex colours" : $"0x{surface:X8}", ["pbrMetallicRoughness"] = pbr, ["doubleSided"] = twoSided };
            if (surface != 0)
            {
                var m = assets.GetMaterial(surface);
                if (m.ToImage() is { } image) pbr["baseColorTexture"] = new JsonObject { ["index"] = Texture(surface, image) };
                else pbr["baseColorFactor"] = new JsonArray(m.Color.R / 255.0, m.Color.G / 255.0, m.Color.B / 255.0, m.Blend == MaterialBlend.Translucent ? m.Opacity : 1.0);
                if (m.Blend == MaterialBlend.AlphaTest) material["alphaMode"] = "MASK";
                else if (m.Blend == MaterialBlend.Translucent) material["alphaMode"] = "BLEND";
            }
            _materials.Add(material);
            _materialIndex[(surface, twoSided)] = _materials.Count - 1;
            return _materials.Count - 1;
        }

        private int Texture(uint surface, Lintel.Dat.Textures.RgbaImage image)
        {
            if (!_imageIndex.TryGetValue(surface, out int img))
            {
                _images.Add(new JsonObject { ["bufferView"] = View(PngFile.Encode(image), null), ["mimeType"] = "image/png", ["name"] = $"0x{surface:X8}" });
                img = _images.Count - 1;
                _imageIndex[surface] = img;
            }
            _textures.Add(new JsonObject { ["source"] = img, ["sampler"] = 0 });
            return _textures.Count - 1;
        }

        private int Accessor(Vector3[] values, bool bounds)
        {
            var bytes = new byte[values.Length * 12];
            var min = new Vector3(float.MaxValue);
            var max = new Vector3(float.MinValue);
            for (int i = 0; i < values.Length; i++)
            {
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 12), values[i].X);
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 12 + 4), values[i].Y);
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 12 + 8), values[i].Z);
                min = Vector3.Min(min, values[i]);
                max = Vector3.Max(max, values[i]);
            }
            var a = new JsonObject { ["bufferView"] = View(bytes, 34962), ["componentType"] = 5126, ["count"] = values.Length, ["type"] = "VEC3" };
            if (bounds)
            {
                a["min"] = new JsonArray(min.X, min.Y, min.Z);
                a["max"] = new JsonArray(max.X, max.Y, max.Z);
            }
            _accessors.Add(a);
            return _accessors.Count - 1;
        }

        private int Accessor(Vector2[] values)
        {
            var bytes = new byte[values.Length * 8];
            for (int i = 0; i < values.Length; i++)
            {
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 8), values[i].X);
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 8 + 4), values[i].Y);
            }
            _accessors.Add(new JsonObject { ["bufferView"] = View(bytes, 34962), ["componentType"] = 5126, ["count"] = values.Length, ["type"] = "VEC2" });
            return _accessors.Count - 1;
        }

        private int Indices(ReadOnlySpan<int> indices)
        {
            var bytes = new byte[indices.Length * 4];
            int max = 0, min = int.MaxValue;
            for (int i = 0; i < indices.Length; i++)
            {
                BitConverter.TryWriteBytes(bytes.AsSpan(i * 4), (uint)indices[i]);
                max = Math.Max(max, indices[i]);
                min = Math.Min(min, indices[i]);
            }
            _accessors.Add(new JsonObject { ["bufferView"] = View(bytes, 34963), ["componentType"] = 5125, ["count"] = indices.Length, ["type"] = "SCALAR", ["min"] = new JsonArray(min), ["max"] = new JsonArray(max) });
            return _accessors.Count - 1;
        }

        /// <summary>Appends bytes to the binary chunk (4-byte aligned) and returns the buffer view.</summary>
        private int View(byte[] bytes, int? target)
        {
            while (_bin.Length % 4 != 0) _bin.WriteByte(0);
            var view = new JsonObject { ["buffer"] = 0, ["byteOffset"] = _bin.Length, ["byteLength"] = bytes.Length };
            if (target is int t) view["target"] = t;
            _bin.Write(bytes);
            _views.Add(view);
            return _views.Count - 1;
        }

        public void WriteGlb(Stream output)
        {
            while (_bin.Length % 4 != 0) _bin.WriteByte(0);
            // AC is z-up, glTF y-up: the root turns −90° about x, so (x, y, z) → (x, z, −y).
            float h = MathF.Sqrt(0.5f);
            _nodes.Add(new JsonObject { ["name"] = "lintel world (AC frame, z up)", ["rotation"] = new JsonArray(-h, 0, 0, h), ["children"] = _rootChildren });
            var root = new JsonObject
            {
                ["asset"] = new JsonObject { ["version"] = "2.0", ["generator"] = "Lintel (lintel export gltf)" },
                ["scene"] = 0,
                ["scenes"] = new JsonArray(new JsonObject { ["nodes"] = new JsonArray(_nodes.Count - 1) }),
                ["nodes"] = _nodes,
                ["buffers"] = new JsonArray(new JsonObject { ["byteLength"] = _bin.Length }),
                ["bufferViews"] = _views,
                ["accessors"] = _accessors,
            };
            if (_meshes.Count > 0) root["meshes"] = _meshes;
            if (_materials.Count > 0) root["materials"] = _materials;
            if (_textures.Count > 0)
            {
                root["textures"] = _textures;
                root["images"] = _images;
                root["samplers"] = new JsonArray(new JsonObject { ["magFilter"] = 9728, ["minFilter"] = 9987, ["wrapS"] = 10497, ["wrapT"] = 10497 });
            }
            // Nodes whose mesh came out empty (-1) carry no mesh.
            foreach (var n in _nodes.OfType<JsonObject>())
                if (n["mesh"] is JsonValue v && v.GetValue<int>() < 0) n.Remove("mesh");
            var json = System.Text.Encoding.UTF8.GetBytes(root.ToJsonString());
            int jsonPadded = (json.Length + 3) & ~3;
            long total = 12 + 8 + jsonPadded + 8 + _bin.Length;
            using var bw = new BinaryWriter(output, System.Text.Encoding.UTF8, leaveOpen: true);
            bw.Write(0x46546C67u); // "glTF"
            bw.Write(2u);
            bw.Write((uint)total);
            bw.Write((uint)jsonPadded);
            bw.Write(0x4E4F534Au); // "JSON"
            bw.Write(json);
            for (int i = json.Length; i < jsonPadded; i++) bw.Write((byte)' ');
            bw.Write((uint)_bin.Length);
            bw.Write(0x004E4942u); // "BIN\0"
            bw.Write(_bin.GetBuffer(), 0, (int)_bin.Length);
        }

        private static JsonArray Vec(Vector3 v) => new(R(v.X), R(v.Y), R(v.Z));

        private static float R(float v) => MathF.Abs(v) < RoundTo ? 0 : v;

        private static JsonArray Ids(IEnumerable<CellId> ids) => new([.. ids.Select(i => (JsonNode)i.ToString())]);
    }

    private sealed class ReferenceTupleComparer : IEqualityComparer<(Mesh, string)>
    {
        public static readonly ReferenceTupleComparer Instance = new();

        public bool Equals((Mesh, string) a, (Mesh, string) b) => ReferenceEquals(a.Item1, b.Item1) && a.Item2 == b.Item2;

        public int GetHashCode((Mesh, string) k) => HashCode.Combine(System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(k.Item1), k.Item2);
    }
}
