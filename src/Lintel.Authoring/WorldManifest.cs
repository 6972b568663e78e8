using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;
using Lintel.World;

namespace Lintel.Authoring;

/// <summary>
/// manifest.json beside a world's dats: named places (a cell and a point), named camera views and named
/// scenarios, so tools, tests and the demo can say "cottage.vestibule" instead of 0xA9B40101.
/// </summary>
public sealed class WorldManifest
{
    public const string FileName = "manifest.json";

    private static readonly JsonSerializerOptions Json = new()
    {
        WriteIndented = true,
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
    };

    public int Version { get; set; } = 1;
    public string Name { get; set; } = "";

    /// <summary>The Setup (0x02……) whose spheres and step heights a walking body uses; retail's human is 0x02000001.</summary>
    public string BodySetup { get; set; } = "0x02000001";

    /// <summary>
    /// What the world was imported from (<c>"openac"</c> for <c>lintel import openac</c>), or null for a world written
    /// whole. An import holds some of retail's cells under their retail ids, so `world check` reads the ids in their stab
    /// lists of cells it does not hold as notes, not defects.
    /// </summary>
    public string? Import { get; set; }

    public List<ManifestPlace> Places { get; set; } = [];
    public List<ManifestView> Views { get; set; } = [];
    public List<ManifestScenario> Scenarios { get; set; } = [];

    public ManifestPlace? FindPlace(string name) => Places.Find(p => string.Equals(p.Name, name, StringComparison.OrdinalIgnoreCase));
    public ManifestView? FindView(string name) => Views.Find(v => string.Equals(v.Name, name, StringComparison.OrdinalIgnoreCase));

    /// <summary>
    /// Reads and validates a manifest: every place and view must name a cell id and hold finite numbers (a place's
    /// position and a view's eye three of them, within ±1,000,000 m; a view's yaw in [−360, 360], pitch in [−90, 90],
    /// fov in (1, 179) degrees), names must be given, and bodySetup must be an id. A manifest that is not so is a
    /// <see cref="WorldDataException"/> naming the field (<c>views[2].fov</c>), with the user's strings quoted to at most
    /// <see cref="WorldDataException.MaxQuoted"/> characters.
    /// </summary>
    public static WorldManifest Load(string path)
    {
        WorldManifest manifest;
        try
        {
            using var stream = File.OpenRead(path);
            manifest = JsonSerializer.Deserialize<WorldManifest>(stream, Json) ?? throw new WorldDataException($"{path}: empty manifest");
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{path}: not a valid manifest ({ex.Message})", ex);
        }
        manifest.Validate(path);
        return manifest;
    }

    /// <summary>The largest coordinate a place or view may hold, metres from its landblock's corner.</summary>
    public const float MaxCoordinate = 1_000_000;

    private void Validate(string path)
    {
        static string Q(string? text) => WorldDataException.Quote(text);
        WorldDataException Bad(string field, string what) => new($"{path}: {field} {what}");
        if (Name == null) throw Bad("name", "must be a string");
        if (BodySetup == null || !CellId.TryParse(BodySetup, out _)) throw Bad("bodySetup", $"{Q(BodySetup)} is not an id (hex 0x02000001 or decimal)");
        if (Places == null || Views == null || Scenarios == null) throw Bad(Places == null ? "places" : Views == null ? "views" : "scenarios", "must be a list");
        for (int i = 0; i < Places.Count; i++)
        {
            var p = Places[i] ?? throw Bad($"places[{i}]", "is null");
            string at = $"places[{i}] ({Q(p.Name)})";
            if (string.IsNullOrEmpty(p.Name)) throw Bad($"places[{i}].name", "is empty");
            if (p.Cell == null || !CellId.TryParse(p.Cell, out _)) throw Bad($"{at}.cell", $"{Q(p.Cell)} is not a cell id");
            CheckPoint(p.Position, $"{at}.position");
        }
        for (int i = 0; i < Views.Count; i++)
        {
            var v = Views[i] ?? throw Bad($"views[{i}]", "is null");
            string at = $"views[{i}] ({Q(v.Name)})";
            if (string.IsNullOrEmpty(v.Name)) throw Bad($"views[{i}].name", "is empty");
            if (v.Cell == null || !CellId.TryParse(v.Cell, out _)) throw Bad($"{at}.cell", $"{Q(v.Cell)} is not a cell id");
            CheckPoint(v.Eye, $"{at}.eye");
            if (!(v.Yaw >= -360 && v.Yaw <= 360)) throw Bad($"{at}.yaw", $"{v.Yaw} must be a finite number in [-360, 360] degrees");
            if (!(v.Pitch >= -90 && v.Pitch <= 90)) throw Bad($"{at}.pitch", $"{v.Pitch} must be a finite number in [-90, 90] degrees");
            if (!(v.Fov > 1 && v.Fov < 179)) throw Bad($"{at}.fov", $"{v.Fov} must be a finite number in (1, 179) degrees (what PView projects)");
        }
        for (int i = 0; i < Scenarios.Count; i++)
        {
            var sc = Scenarios[i] ?? throw Bad($"scenarios[{i}]", "is null");
            if (string.IsNullOrEmpty(sc.Name)) throw Bad($"scenarios[{i}].name", "is empty");
        }

        void CheckPoint(float[]? point, string field)
        {
            if (point is not { Length: 3 }) throw Bad(field, $"must be 3 numbers, found {(point == null ? "none" : point.Length.ToString(System.Globalization.CultureInfo.InvariantCulture))}");
            foreach (var c in point)
                if (!float.IsFinite(c) || MathF.Abs(c) > MaxCoordinate) throw Bad(field, $"must be finite numbers within ±{MaxCoordinate:0} m, found {c}");
        }
    }

    /// <summary>Loads manifest.json from a world folder, or returns null if there is none.</summary>
    public static WorldManifest? TryLoadFrom(string directory)
    {
        var path = Path.Combine(directory, FileName);
        return File.Exists(path) ? Load(path) : null;
    }

    public void Save(string path)
    {
        var temp = path + ".tmp";
        File.WriteAllText(temp, JsonSerializer.Serialize(this, Json));
        File.Move(temp, path, overwrite: true);
    }
}

/// <summary>A named place: a cell and a landblock-local point in it.</summary>
public sealed class ManifestPlace
{
    public string Name { get; set; } = "";
    public string Cell { get; set; } = "";
    public float[] Position { get; set; } = [0, 0, 0];
    public string? Description { get; set; }

    [JsonIgnore]
    public CellId CellId => CellId.TryParse(Cell, out var id) ? id : throw new WorldDataException($"place {WorldDataException.Quote(Name)}: {WorldDataException.Quote(Cell)} is not a cell id");

    [JsonIgnore]
    public Vector3 Point => new(Position[0], Position[1], Position[2]);
}

/// <summary>A named camera view: the viewer's physics cell, the eye point and angles (degrees).</summary>
public sealed class ManifestView
{
    public string Name { get; set; } = "";
    public string Cell { get; set; } = "";
    public float[] Eye { get; set; } = [0, 0, 0];
    public float Yaw { get; set; }
    public float Pitch { get; set; }
    public float Fov { get; set; } = 70;
    public string? Description { get; set; }

    [JsonIgnore]
    public CellId CellId => CellId.TryParse(Cell, out var id) ? id : throw new WorldDataException($"view {WorldDataException.Quote(Name)}: {WorldDataException.Quote(Cell)} is not a cell id");
}

/// <summary>A named movement scenario and the file (relative to the repository's scenarios folder) that holds it.</summary>
public sealed class ManifestScenario
{
    public string Name { get; set; } = "";
    public string File { get; set; } = "";
    public string? Description { get; set; }
}
