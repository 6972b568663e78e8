using System.Numerics;

namespace Lintel.World;

/// <summary>The file's form: ids as strings and points as arrays, checked field by field before they become the model.</summary>
internal sealed partial class ManifestFile
{
    public int Version { get; set; } = 1;
    public string Name { get; set; } = "";
    public string BodySetup { get; set; } = "0x02000001";
    public string? Import { get; set; }
    public List<PlaceFile> Places { get; set; } = [];
    public List<ViewFile> Views { get; set; } = [];
    public List<ManifestScenario> Scenarios { get; set; } = [];

    /// <summary>
    /// Names are looked up case-insensitively: two that differ only in case would make one unreachable. The body's
    /// Setup must be a Setup id (0x02……): another record read as a Setup is garbage.
    /// </summary>
    private void CheckNamesAndSetup(string path)
    {
        if (CellId.TryParse(BodySetup, out var setup) && setup.Value >> 24 != 0x02)
            throw new WorldDataException($"{path}: bodySetup {setup} is not a Setup id (0x02……)");
        Check(Places.Select(p => p.Name), "places");
        Check(Views.Select(v => v.Name), "views");

        void Check(IEnumerable<string> names, string list)
        {
            var seen = new HashSet<string>(StringComparer.OrdinalIgnoreCase);
            int i = 0;
            foreach (var name in names)
            {
                if (!seen.Add(name)) throw new WorldDataException($"{path}: {list}[{i}].name {WorldDataException.Quote(name)} is defined twice (names are compared without case)");
                i++;
            }
        }
    }

    /// <summary>The error for a name a manifest does not have: it lists some that it has.</summary>
    internal static WorldDataException NotFound(string world, string what, string name, IEnumerable<string> names)
    {
        var known = names.Take(8).Select(n => WorldDataException.Quote(n)).ToList();
        string list = known.Count == 0 ? $"it has no {what}s" : $"{what}s: {string.Join(", ", known)}{(known.Count == 8 ? ", …" : "")}";
        return new WorldDataException($"the world {WorldDataException.Quote(world)} has no {what} {WorldDataException.Quote(name)} ({list})");
    }

    public WorldManifest ToModel() => new()
    {
        Version = Version,
        Name = Name,
        BodySetup = CellId.TryParse(BodySetup, out var setup) ? setup.Value : WorldManifest.DefaultBodySetup,
        Import = Import,
        Places = Places.ConvertAll(p => new ManifestPlace { Name = p.Name, Position = new Position(Id(p.Cell), Point(p.Position)), Description = p.Description }),
        Views = Views.ConvertAll(v => new ManifestView { Name = v.Name, Eye = new Position(Id(v.Cell), Point(v.Eye)), Yaw = v.Yaw, Pitch = v.Pitch, Fov = v.Fov, Description = v.Description }),
        Scenarios = Scenarios,
    };

    public static ManifestFile From(WorldManifest m) => new()
    {
        Version = m.Version,
        Name = m.Name,
        BodySetup = $"0x{m.BodySetup:X8}",
        Import = m.Import,
        Places = m.Places?.ConvertAll(p => p == null ? null! : new PlaceFile { Name = p.Name, Cell = p.CellId.ToString(), Position = Array(p.Point), Description = p.Description })!,
        Views = m.Views?.ConvertAll(v => v == null ? null! : new ViewFile { Name = v.Name, Cell = v.CellId.ToString(), Eye = Array(v.Eye.Origin), Yaw = v.Yaw, Pitch = v.Pitch, Fov = v.Fov, Description = v.Description })!,
        Scenarios = m.Scenarios!,
    };

    private static CellId Id(string text) => CellId.TryParse(text, out var id) ? id : throw new InvalidOperationException("validated");
    private static Vector3 Point(float[] p) => new(p[0], p[1], p[2]);
    private static float[] Array(Vector3 p) => [p.X, p.Y, p.Z];
}

internal sealed class PlaceFile
{
    public string Name { get; set; } = "";
    public string Cell { get; set; } = "";
    public float[] Position { get; set; } = [0, 0, 0];
    public string? Description { get; set; }
}

internal sealed class ViewFile
{
    public string Name { get; set; } = "";
    public string Cell { get; set; } = "";
    public float[] Eye { get; set; } = [0, 0, 0];
    public float Yaw { get; set; }
    public float Pitch { get; set; }
    public float Fov { get; set; } = 70;
    public string? Description { get; set; }
}
