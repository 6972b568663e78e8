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

    public static WorldManifest Load(string path)
    {
        try
        {
            using var stream = File.OpenRead(path);
            return JsonSerializer.Deserialize<WorldManifest>(stream, Json) ?? throw new WorldDataException($"{path}: empty manifest");
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{path}: not a valid manifest ({ex.Message})", ex);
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
    public CellId CellId => CellId.TryParse(Cell, out var id) ? id : throw new WorldDataException($"place '{Name}': '{Cell}' is not a cell id");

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
    public CellId CellId => CellId.TryParse(Cell, out var id) ? id : throw new WorldDataException($"view '{Name}': '{Cell}' is not a cell id");
}

/// <summary>A named movement scenario and the file (relative to the repository's scenarios folder) that holds it.</summary>
public sealed class ManifestScenario
{
    public string Name { get; set; } = "";
    public string File { get; set; } = "";
    public string? Description { get; set; }
}
