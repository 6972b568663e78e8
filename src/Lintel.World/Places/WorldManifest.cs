using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Lintel.World;

/// <summary>
/// manifest.json beside a world's dats: named places (a cell and a point), named camera views and named
/// scenarios, so tools, tests and the demo can say "cottage.vestibule" instead of 0xA9B40101. Part of the world
/// model: read it with <see cref="TryLoadFrom"/> (or <see cref="Load"/>), look a place up with
/// <see cref="GetPlace"/> and resolve it in a world with <see cref="CellGraph.ResolvePlace(WorldManifest, string)"/>.
/// </summary>
/// <remarks>The file: camelCase JSON, ids as hex strings (<c>"cell": "0xA9B40019"</c>), points as three numbers (<c>"position": [30, 92, 20.3]</c>).</remarks>
public sealed class WorldManifest
{
    public const string FileName = "manifest.json";

    /// <summary>Retail's human, the Setup a walking body uses when a manifest names none.</summary>
    public const uint DefaultBodySetup = 0x02000001;

    internal static readonly JsonSerializerOptions Json = new()
    {
        WriteIndented = true,
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
    };

    public int Version { get; set; } = 1;
    public string Name { get; set; } = "";

    /// <summary>The Setup (0x02……) whose spheres and step heights a walking body uses; retail's human is 0x02000001.</summary>
    public uint BodySetup { get; set; } = DefaultBodySetup;

    /// <summary>
    /// What the world was imported from (<c>"openac"</c> for <c>lintel import openac</c>), or null for a world written
    /// whole. An import holds some of retail's cells under their retail ids, so `world check` reads the ids in their stab
    /// lists of cells it does not hold as notes, not defects.
    /// </summary>
    public string? Import { get; set; }

    public List<ManifestPlace> Places { get; set; } = [];
    public List<ManifestView> Views { get; set; } = [];
    public List<ManifestScenario> Scenarios { get; set; } = [];

    /// <summary>The place of that name (case-insensitive), or null.</summary>
    public ManifestPlace? FindPlace(string name) => Places.Find(p => string.Equals(p.Name, name, StringComparison.OrdinalIgnoreCase));

    /// <summary>The view of that name (case-insensitive), or null.</summary>
    public ManifestView? FindView(string name) => Views.Find(v => string.Equals(v.Name, name, StringComparison.OrdinalIgnoreCase));

    /// <summary>The place of that name (case-insensitive).</summary>
    /// <exception cref="WorldDataException">The manifest has no such place (the message lists some that it has).</exception>
    public ManifestPlace GetPlace(string name) => FindPlace(name) ?? throw ManifestFile.NotFound(Name, "place", name, Places.Select(p => p.Name));

    /// <summary>The view of that name (case-insensitive).</summary>
    /// <exception cref="WorldDataException">The manifest has no such view (the message lists some that it has).</exception>
    public ManifestView GetView(string name) => FindView(name) ?? throw ManifestFile.NotFound(Name, "view", name, Views.Select(v => v.Name));


    /// <summary>
    /// Reads and validates a manifest: every place and view must name a cell id and hold finite numbers (a place's
    /// position and a view's eye three of them, within ±1,000,000 m; a view's yaw in [−360, 360], pitch in [−90, 90],
    /// fov in (1, 179) degrees), names must be given, and bodySetup must be an id. A manifest that is not so is a
    /// <see cref="WorldDataException"/> naming the field (<c>views[2].fov</c>), with the user's strings quoted to at most
    /// <see cref="WorldDataException.MaxQuoted"/> characters.
    /// </summary>
    /// <exception cref="WorldDataException">The file is not JSON, or not a valid manifest (the message names the file and the field).</exception>
    /// <exception cref="IOException">The file cannot be read.</exception>
    public static WorldManifest Load(string path)
    {
        ManifestFile manifest;
        try
        {
            using var stream = File.OpenRead(path);
            manifest = JsonSerializer.Deserialize<ManifestFile>(stream, Json) ?? throw new WorldDataException($"{path}: empty manifest");
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{path}: not a valid manifest ({ex.Message})", ex);
        }
        manifest.Validate(path);
        return manifest.ToModel();
    }

    /// <summary>The largest coordinate a place or view may hold, metres from its landblock's corner.</summary>
    public const float MaxCoordinate = 1_000_000;

    /// <summary>Loads manifest.json from a world folder, or returns null if there is none.</summary>
    /// <exception cref="WorldDataException">The folder's manifest.json is not a valid manifest.</exception>
    public static WorldManifest? TryLoadFrom(string directory)
    {
        var path = Path.Combine(directory, FileName);
        return File.Exists(path) ? Load(path) : null;
    }

    /// <summary>
    /// Writes the manifest to <paramref name="path"/> (beside and renamed into place, so a reader never sees half a
    /// file), after the checks <see cref="Load"/> makes: what is saved can be loaded.
    /// </summary>
    /// <exception cref="WorldDataException">A place or view breaks a rule <see cref="Load"/> enforces (nothing is written).</exception>
    public void Save(string path)
    {
        var file = ManifestFile.From(this);
        file.Validate(path);
        var temp = path + ".tmp";
        File.WriteAllText(temp, JsonSerializer.Serialize(file, Json));
        File.Move(temp, path, overwrite: true);
    }
}

/// <summary>
/// A named place: a <see cref="World.Position"/> (a cell and a point, landblock-local to the cell's landblock) a body
/// can be placed at, as <c>body.Place(place.Position)</c>. <see cref="CellId"/> and <see cref="Point"/> are its two halves.
/// </summary>
public sealed class ManifestPlace
{
    public string Name { get; set; } = "";

    /// <summary>Where the place is: its cell and its point (in the file, <c>cell</c> and <c>position</c>).</summary>
    public Position Position { get; set; }

    public string? Description { get; set; }

    /// <summary>The place's cell (<see cref="Position"/>'s).</summary>
    public CellId CellId => Position.Cell;

    /// <summary>The place's point, landblock-local (<see cref="Position"/>'s origin).</summary>
    public Vector3 Point => Position.Origin;

    public override string ToString() => $"{Name} ({CellId} at {Point})";
}

/// <summary>A named camera view: the eye (the viewer's physics cell and the eye point in it) and its angles (degrees).</summary>
public sealed class ManifestView
{
    public string Name { get; set; } = "";

    /// <summary>The eye: the cell PView is rooted at and the point, landblock-local (in the file, <c>cell</c> and <c>eye</c>).</summary>
    public Position Eye { get; set; }

    /// <summary>Degrees clockwise from north (+y), as the CLI's <c>--yaw</c>.</summary>
    public float Yaw { get; set; }

    /// <summary>Degrees up from level, −90…90.</summary>
    public float Pitch { get; set; }

    /// <summary>Vertical field of view, degrees (1, 179).</summary>
    public float Fov { get; set; } = 70;

    public string? Description { get; set; }

    /// <summary>The eye's cell (<see cref="Eye"/>'s).</summary>
    public CellId CellId => Eye.Cell;

    public override string ToString() => $"{Name} ({CellId} at {Eye.Origin}, yaw {Yaw}, pitch {Pitch}, fov {Fov})";
}

/// <summary>A named movement scenario and the file (relative to the repository's scenarios folder) that holds it.</summary>
public sealed class ManifestScenario
{
    public string Name { get; set; } = "";
    public string File { get; set; } = "";
    public string? Description { get; set; }
}

/// <summary>The file's checks (its form is in ManifestFile.cs).</summary>
internal sealed partial class ManifestFile
{
    private const float MaxCoordinate = WorldManifest.MaxCoordinate;

    public void Validate(string path)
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
        CheckNamesAndSetup(path);

        void CheckPoint(float[]? point, string field)
        {
            if (point is not { Length: 3 }) throw Bad(field, $"must be 3 numbers, found {(point == null ? "none" : point.Length.ToString(System.Globalization.CultureInfo.InvariantCulture))}");
            foreach (var c in point)
                if (!float.IsFinite(c) || MathF.Abs(c) > MaxCoordinate) throw Bad(field, $"must be finite numbers within ±{MaxCoordinate:0} m, found {c}");
        }
    }
}
