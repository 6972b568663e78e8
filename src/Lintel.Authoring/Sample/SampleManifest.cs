using System.Globalization;
using System.Numerics;
using Lintel.World;

namespace Lintel.Authoring.Sample;

/// <summary>Collects the manifest's places, views and scenarios while the world is authored.</summary>
internal sealed class SampleManifest
{
    /// <summary>Eye height above the foot for views.</summary>
    public const float EyeHeight = 1.6f;

    private readonly WorldManifest _manifest = new() { Name = "Lintel sample world", BodySetup = SampleIds.BodySetup };

    public WorldManifest Manifest => _manifest;

    /// <summary>A named place: a cell and a landblock-local foot point in it.</summary>
    public void Place(string name, uint cell, Vector3 foot, string description)
    {
        if (_manifest.FindPlace(name) != null) throw new InvalidOperationException($"place '{name}' is defined twice");
        _manifest.Places.Add(new ManifestPlace { Name = name, Position = new Position(new CellId(cell), Round(foot)), Description = description });
    }

    /// <summary>A named place on a level floor or level ground: the foot where the human rests on it (0.005 m above it).</summary>
    public void PlaceOnFloor(string name, uint cell, Vector3 floorPoint, string description) =>
        Place(name, cell, floorPoint + new Vector3(0, 0, SampleBody.RestLift(1)), description);

    /// <summary>A named view: the cell holding the foot point, the eye <see cref="EyeHeight"/> above it.</summary>
    public void View(string name, uint cell, Vector3 foot, float yaw, float pitch, string description, float fov = 70)
    {
        if (_manifest.FindView(name) != null) throw new InvalidOperationException($"view '{name}' is defined twice");
        _manifest.Views.Add(new ManifestView
        {
            Name = name,
            Eye = new Position(new CellId(cell), Round(foot + new Vector3(0, 0, EyeHeight))),
            Yaw = MathF.Round(Normalize(yaw), 2),
            Pitch = pitch,
            Fov = fov,
            Description = description,
        });
    }

    public void Scenario(string name, string description) =>
        _manifest.Scenarios.Add(new ManifestScenario { Name = name, File = "", Description = description });

    public static string Hex(uint id) => $"0x{id:X8}";

    public static string Hex(CellId id) => Hex(id.Value);

    /// <summary>Metres with three decimals, invariant culture (for descriptions).</summary>
    public static string F(float v) => MathF.Round(v, 3).ToString("0.###", CultureInfo.InvariantCulture);

    public static string P(Vector3 v) => $"({F(v.X)}, {F(v.Y)}, {F(v.Z)})";

    /// <summary>Compass heading (0 = +Y north, 90 = +X east) of a landblock direction.</summary>
    public static float Heading(Vector3 direction) => Normalize(MathF.Atan2(direction.X, direction.Y) * 180 / MathF.PI);

    private static float Normalize(float degrees)
    {
        float d = degrees % 360;
        if (d < 0) d += 360;
        return MathF.Abs(d - 360) < 1e-3f ? 0 : d;
    }

    private static Vector3 Round(Vector3 v) => new(MathF.Round(v.X, 3), MathF.Round(v.Y, 3), MathF.Round(v.Z, 3));
}
