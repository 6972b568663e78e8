using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;
using Lintel.Authoring;
using Lintel.World;

namespace Lintel.Scenarios;

/// <summary>
/// A scripted walk, stored as JSON in the repository's scenarios/ folder: where the body starts (a named
/// place or a cell and point), and a list of legs — each a number of ticks with a walking velocity, or a walk
/// towards a target point — plus optional expectations the tests check.
/// </summary>
public sealed class WalkScenario
{
    private static readonly JsonSerializerOptions Json = new()
    {
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        ReadCommentHandling = JsonCommentHandling.Skip,
        AllowTrailingCommas = true,
        DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
        WriteIndented = true,
    };

    public string Name { get; set; } = "";
    public string? Description { get; set; }

    /// <summary>The world the scenario is written for: null = the sample world; "openac-holtburg" = the world <c>lintel import openac</c> makes of the real Holtburg cells.</summary>
    public string? World { get; set; }

    /// <summary>A manifest place to start at (its cell and point).</summary>
    public string? StartPlace { get; set; }

    /// <summary>Or an explicit start cell ("0xA9B40031") and landblock-local point.</summary>
    public string? StartCell { get; set; }
    public float[]? StartPosition { get; set; }

    /// <summary>Seconds per tick (default 1/30 s, the retail tick rate).</summary>
    public double TickSeconds { get; set; } = 1.0 / 30.0;

    public List<WalkLeg> Legs { get; set; } = [];

    /// <summary>Run the whole list of legs this many times (e.g. in and out of a door 100 times).</summary>
    public int Repeat { get; set; } = 1;

    public WalkExpectations? Expect { get; set; }

    public static WalkScenario Load(string path) => Parse(File.ReadAllText(path), path);

    /// <summary>Parses scenario JSON; <paramref name="source"/> names it in errors.</summary>
    public static WalkScenario Parse(string json, string source)
    {
        var path = source;
        try
        {
            var s = JsonSerializer.Deserialize<WalkScenario>(json, Json) ?? throw new WorldDataException($"{path}: empty scenario");
            if (string.IsNullOrEmpty(s.Name)) s.Name = Path.GetFileNameWithoutExtension(path);
            s.Validate(path);
            return s;
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{path}: not a valid scenario ({ex.Message})", ex);
        }
    }

    public string ToJson() => JsonSerializer.Serialize(this, Json);

    private void Validate(string path)
    {
        if (StartPlace == null && (StartCell == null || StartPosition is not { Length: 3 }))
            throw new WorldDataException($"{path}: a scenario needs startPlace, or startCell with a 3-number startPosition");
        if (!(TickSeconds > 0) || TickSeconds > 1) throw new WorldDataException($"{path}: tickSeconds must be in (0, 1]");
        if (Repeat is < 1 or > 100_000) throw new WorldDataException($"{path}: repeat must be 1..100000");
        // JSON reads 1e39 into a float as infinity: every number must be finite (found by fuzzing the scenario reader).
        if (StartPosition is { } start && !start.All(float.IsFinite)) throw new WorldDataException($"{path}: startPosition must be finite numbers");
        for (int i = 0; i < Legs.Count; i++)
        {
            var leg = Legs[i];
            if (leg.Ticks is < 1 or > 1_000_000) throw new WorldDataException($"{path}: leg {i} needs 1..1000000 ticks");
            if (leg.Velocity is { Length: not 3 } || leg.Towards is { Length: not 3 })
                throw new WorldDataException($"{path}: leg {i}: velocity and towards take 3 numbers");
            if (leg.Velocity is { } v && !v.All(float.IsFinite) || leg.Towards is { } t && !t.All(float.IsFinite))
                throw new WorldDataException($"{path}: leg {i}: velocity and towards must be finite numbers");
            if (!(leg.Speed >= 0 && leg.Speed <= 1000)) throw new WorldDataException($"{path}: leg {i}: speed must be in [0, 1000] m/s");
            if (leg.Straight && leg.ToPlace == null) throw new WorldDataException($"{path}: leg {i}: straight needs toPlace");
        }
        if (Expect is { } e && (e.MinFinalZ is { } lo && !float.IsFinite(lo) || e.MaxFinalZ is { } hi && !float.IsFinite(hi)))
            throw new WorldDataException($"{path}: expect.minFinalZ and maxFinalZ must be finite numbers");
    }

    /// <summary>The start position, from the manifest place or the explicit cell and point.</summary>
    public Position ResolveStart(WorldManifest? manifest)
    {
        if (StartPlace != null)
        {
            var place = manifest?.FindPlace(StartPlace) ?? throw new WorldDataException($"scenario '{Name}': the world has no place '{StartPlace}'");
            return new Position(place.CellId, place.Point);
        }
        if (!CellId.TryParse(StartCell, out var id)) throw new WorldDataException($"scenario '{Name}': '{StartCell}' is not a cell id");
        return new Position(id, new Vector3(StartPosition![0], StartPosition[1], StartPosition[2]));
    }
}

/// <summary>One leg: <see cref="Ticks"/> ticks walking at <see cref="Velocity"/> (m/s), towards a landblock-local point, or to a named place, at <see cref="Speed"/>.</summary>
public sealed class WalkLeg
{
    /// <summary>The most ticks this leg may take (a route leg ends earlier when it arrives).</summary>
    public int Ticks { get; set; }

    /// <summary>Walk to a manifest place along a route through the doors and portals (see <see cref="RoutePlanner"/>).</summary>
    public string? ToPlace { get; set; }

    /// <summary>With <see cref="ToPlace"/>: walk straight at the place instead (through whatever lies between, a doorway cell or a hatch's lip).</summary>
    public bool Straight { get; set; }
    public float[]? Velocity { get; set; }
    public float[]? Towards { get; set; }
    public float Speed { get; set; } = 4;
}

/// <summary>What a scenario promises; checked by the conformance tests.</summary>
public sealed class WalkExpectations
{
    public string? FinalCell { get; set; }
    public int? MinCellChanges { get; set; }
    public int? MaxCellChanges { get; set; }
    public List<string>? VisitsCells { get; set; }
    public bool? EndsGrounded { get; set; }
    public float? MinFinalZ { get; set; }
    public float? MaxFinalZ { get; set; }
}
