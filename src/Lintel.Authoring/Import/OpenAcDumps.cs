using System.Numerics;
using System.Text.Json;
using Lintel.World;

namespace Lintel.Authoring.Import;

/// <summary>A polygon of a dump: its id in its list and its vertices (owner-local), wound around the dumped plane's normal.</summary>
public sealed record DumpPolygon(int Id, IReadOnlyList<Vector3> Vertices);

/// <summary>A portal of a cell dump: the neighbour's low 16 bits (0xFFFF outside), the index of its polygon in the drawing list, and the raw flags.</summary>
public sealed record DumpPortal(ushort OtherCellPart, int PolygonIndex, ushort Flags);

/// <summary>
/// One EnvCell as the eriknihlen/OpenAC project dumps it (a JSON object with CellId, WorldTransform, ResolvedPolygons,
/// PortalPolygons, Portals and VisibleCellIds): its id, its frame in the landblock, physics polygons, drawing
/// polygons (the portal polygons among them), portals and retail's stab list (full ids, itself excluded).
/// </summary>
public sealed record CellDump(string File, uint CellId, AFrame Frame, IReadOnlyList<DumpPolygon> Physics, IReadOnlyList<DumpPolygon> Drawing,
    IReadOnlyList<DumpPortal> Portals, IReadOnlyList<uint> VisibleCells);

/// <summary>A GfxObj as OpenAC dumps it (GfxObjId and ResolvedPolygons, its physics polygons in model space).</summary>
public sealed record GfxObjDump(string File, uint Id, IReadOnlyList<DumpPolygon> Polygons);

/// <summary>
/// Reads OpenAC's JSON dumps. Every problem — not JSON, a missing or mistyped member, a non-finite number, a
/// transform that is not a rotation plus a translation, a polygon index out of range — is a
/// <see cref="WorldDataException"/> naming the file and the member.
/// </summary>
public static class OpenAcDumps
{
    /// <summary>Reads every <c>*.json</c> under <paramref name="directory"/> (recursively, in ordinal path order): GfxObj dumps by file name (<c>*.gfxobj.json</c>), the rest as cells.</summary>
    public static (List<CellDump> Cells, List<GfxObjDump> GfxObjs) ReadFolder(string directory)
    {
        if (!Directory.Exists(directory)) throw new DirectoryNotFoundException($"{directory}: no such folder");
        var cells = new List<CellDump>();
        var models = new List<GfxObjDump>();
        foreach (var file in Directory.EnumerateFiles(directory, "*.json", SearchOption.AllDirectories).Order(StringComparer.Ordinal))
        {
            if (file.EndsWith(".gfxobj.json", StringComparison.OrdinalIgnoreCase)) models.Add(ReadGfxObj(file));
            else cells.Add(ReadCell(file));
        }
        return (cells, models);
    }

    public static CellDump ReadCell(string file)
    {
        using var doc = Parse(file);
        var root = doc.RootElement;
        uint id = UInt(Member(root, "CellId", file), file, "CellId");
        if (!Lintel.Dat.Records.CellDatIds.IsEnvCellId(id)) throw new WorldDataException($"{file}: CellId 0x{id:X8} is not an EnvCell id (low 16 bits 0x0100–0xFFFD)");
        var frame = Transform(Member(root, "WorldTransform", file), file);
        var physics = Polygons(root, "ResolvedPolygons", file);
        var drawing = Polygons(root, "PortalPolygons", file);
        var portals = new List<DumpPortal>();
        int i = 0;
        foreach (var p in Array(root, "Portals", file))
        {
            string at = $"Portals[{i++}]";
            uint other = UInt(Member(p, "OtherCellId", file, at), file, at + ".OtherCellId");
            uint poly = UInt(Member(p, "PolygonId", file, at), file, at + ".PolygonId");
            uint flags = UInt(Member(p, "Flags", file, at), file, at + ".Flags");
            if (other > 0xFFFF || flags > 0xFFFF) throw new WorldDataException($"{file}: {at}: OtherCellId {other} and Flags {flags} must fit 16 bits");
            if (poly >= drawing.Count) throw new WorldDataException($"{file}: {at}.PolygonId {poly} is not one of the {drawing.Count} PortalPolygons");
            portals.Add(new DumpPortal((ushort)other, (int)poly, (ushort)flags));
        }
        var visible = new List<uint>();
        i = 0;
        foreach (var v in Array(root, "VisibleCellIds", file)) visible.Add(UInt(v, file, $"VisibleCellIds[{i++}]"));
        return new CellDump(file, id, frame, physics, drawing, portals, visible);
    }

    public static GfxObjDump ReadGfxObj(string file)
    {
        using var doc = Parse(file);
        var root = doc.RootElement;
        uint id = UInt(Member(root, "GfxObjId", file), file, "GfxObjId");
        if (id >> 24 != 0x01) throw new WorldDataException($"{file}: GfxObjId 0x{id:X8} is not a GfxObj id (0x01……)");
        return new GfxObjDump(file, id, Polygons(root, "ResolvedPolygons", file));
    }

    private static JsonDocument Parse(string file)
    {
        try
        {
            using var stream = File.OpenRead(file);
            var doc = JsonDocument.Parse(stream, new JsonDocumentOptions { AllowTrailingCommas = true, CommentHandling = JsonCommentHandling.Skip });
            if (doc.RootElement.ValueKind != JsonValueKind.Object)
            {
                doc.Dispose();
                throw new WorldDataException($"{file}: expected a JSON object");
            }
            return doc;
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{file}: not valid JSON ({ex.Message})", ex);
        }
    }

    private static JsonElement Member(JsonElement e, string name, string file, string? at = null)
    {
        if (e.ValueKind == JsonValueKind.Object)
            foreach (var p in e.EnumerateObject())
                if (string.Equals(p.Name, name, StringComparison.OrdinalIgnoreCase)) return p.Value;
        throw new WorldDataException($"{file}: {(at == null ? "" : at + ": ")}no member {name}");
    }

    private static JsonElement.ArrayEnumerator Array(JsonElement e, string name, string file)
    {
        var a = Member(e, name, file);
        if (a.ValueKind != JsonValueKind.Array) throw new WorldDataException($"{file}: {name} must be an array");
        return a.EnumerateArray();
    }

    private static uint UInt(JsonElement e, string file, string at) =>
        e.ValueKind == JsonValueKind.Number && e.TryGetUInt32(out var v) ? v : throw new WorldDataException($"{file}: {at} must be a whole number 0…4294967295");

    private static float Float(JsonElement e, string file, string at)
    {
        if (e.ValueKind != JsonValueKind.Number || !e.TryGetDouble(out var d) || !double.IsFinite(d) || Math.Abs(d) > 1e7)
            throw new WorldDataException($"{file}: {at} must be a finite number");
        return (float)d;
    }

    private static Vector3 Vector(JsonElement e, string file, string at) =>
        new(Float(Member(e, "X", file, at), file, at + ".X"), Float(Member(e, "Y", file, at), file, at + ".Y"), Float(Member(e, "Z", file, at), file, at + ".Z"));

    private static List<DumpPolygon> Polygons(JsonElement root, string name, string file)
    {
        var list = new List<DumpPolygon>();
        int i = 0;
        foreach (var p in Array(root, name, file))
        {
            string at = $"{name}[{i}]";
            var vertices = new List<Vector3>();
            int k = 0;
            var vs = Member(p, "Vertices", file, at);
            if (vs.ValueKind != JsonValueKind.Array) throw new WorldDataException($"{file}: {at}.Vertices must be an array");
            foreach (var v in vs.EnumerateArray()) vertices.Add(Vector(v, file, $"{at}.Vertices[{k++}]"));
            if (vertices.Count < 3) throw new WorldDataException($"{file}: {at} has {vertices.Count} vertices; a polygon needs 3");
            // Wind the vertices around the dumped plane normal, as retail's plane formula would give it.
            var normal = Vector(Member(Member(p, "Plane", file, at), "Normal", file, at + ".Plane"), file, at + ".Plane.Normal");
            var n = Vector3.Zero;
            for (int j = 1; j + 1 < vertices.Count; j++) n += Vector3.Cross(vertices[j] - vertices[0], vertices[j + 1] - vertices[0]);
            if (Vector3.Dot(n, normal) < 0) vertices.Reverse();
            list.Add(new DumpPolygon(i, vertices));
            i++;
        }
        return list;
    }

    // A System.Numerics row-vector matrix: rows 1–3 are the images of the axes, row 4 the translation.
    private static AFrame Transform(JsonElement m, string file)
    {
        float F(string name) => Float(Member(m, name, file, "WorldTransform"), file, "WorldTransform." + name);
        var matrix = new Matrix4x4(F("M11"), F("M12"), F("M13"), F("M14"), F("M21"), F("M22"), F("M23"), F("M24"),
            F("M31"), F("M32"), F("M33"), F("M34"), F("M41"), F("M42"), F("M43"), F("M44"));
        Vector3 r1 = new(matrix.M11, matrix.M12, matrix.M13), r2 = new(matrix.M21, matrix.M22, matrix.M23), r3 = new(matrix.M31, matrix.M32, matrix.M33);
        bool rigid = MathF.Abs(r1.Length() - 1) < 1e-3f && MathF.Abs(r2.Length() - 1) < 1e-3f && MathF.Abs(r3.Length() - 1) < 1e-3f
            && MathF.Abs(Vector3.Dot(r1, r2)) < 1e-3f && MathF.Abs(Vector3.Dot(r1, r3)) < 1e-3f && MathF.Abs(Vector3.Dot(r2, r3)) < 1e-3f
            && Vector3.Dot(Vector3.Cross(r1, r2), r3) > 0.99f
            && MathF.Abs(matrix.M14) < 1e-5f && MathF.Abs(matrix.M24) < 1e-5f && MathF.Abs(matrix.M34) < 1e-5f && MathF.Abs(matrix.M44 - 1) < 1e-5f;
        if (!rigid) throw new WorldDataException($"{file}: WorldTransform is not a rotation and a translation");
        var q = Quaternion.Normalize(Quaternion.CreateFromRotationMatrix(matrix));
        return new AFrame(new Vector3(matrix.M41, matrix.M42, matrix.M43), q);
    }
}
