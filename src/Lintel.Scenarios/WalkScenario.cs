using System.Numerics;
using System.Text.Json;
using System.Text.Json.Serialization;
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
        var path = source.Length <= WorldDataException.MaxQuoted ? source : WorldDataException.Quote(source);
        try
        {
            var s = JsonSerializer.Deserialize<WalkScenario>(json, Json) ?? throw new WorldDataException($"{path}: empty scenario");
            if (string.IsNullOrEmpty(s.Name)) s.Name = Path.GetFileNameWithoutExtension(source);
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
        string Q(string? text) => WorldDataException.Quote(text);
        if (StartPlace == null && (StartCell == null || StartPosition is not { Length: 3 }))
            throw new WorldDataException($"{path}: a scenario needs startPlace, or startCell with a 3-number startPosition");
        if (StartPlace != null && StartPlace.Length == 0) throw new WorldDataException($"{path}: startPlace is empty");
        if (StartPlace == null && !CellId.TryParse(StartCell, out _)) throw new WorldDataException($"{path}: startCell {Q(StartCell)} is not a cell id");
        if (!(TickSeconds > 0) || TickSeconds > 1) throw new WorldDataException($"{path}: tickSeconds must be in (0, 1]");
        if (Repeat is < 1 or > 100_000) throw new WorldDataException($"{path}: repeat must be 1..100000");
        // JSON reads 1e39 into a float as infinity: every number must be finite (found by fuzzing the scenario reader).
        if (StartPosition is { } start && !start.All(float.IsFinite)) throw new WorldDataException($"{path}: startPosition must be finite numbers");
        if (Legs == null) throw new WorldDataException($"{path}: legs must be a list");
        for (int i = 0; i < Legs.Count; i++)
        {
            var leg = Legs[i] ?? throw new WorldDataException($"{path}: legs[{i}] is null");
            if (leg.Ticks is < 1 or > 1_000_000) throw new WorldDataException($"{path}: legs[{i}].ticks must be 1..1000000");
            if (leg.Velocity is { Length: not 3 } || leg.Towards is { Length: not 3 })
                throw new WorldDataException($"{path}: legs[{i}]: velocity and towards take 3 numbers");
            if (leg.Velocity is { } v && !v.All(float.IsFinite) || leg.Towards is { } t && !t.All(float.IsFinite))
                throw new WorldDataException($"{path}: legs[{i}]: velocity and towards must be finite numbers");
            if (!(leg.Speed >= 0 && leg.Speed <= 1000)) throw new WorldDataException($"{path}: legs[{i}].speed must be in [0, 1000] m/s");
            if (leg.ToPlace is { Length: 0 }) throw new WorldDataException($"{path}: legs[{i}].toPlace is empty");
            if (leg.Straight && leg.ToPlace == null) throw new WorldDataException($"{path}: legs[{i}].straight needs toPlace");
        }
        if (Expect is not { } e) return;
        if (e.MinFinalZ is { } lo && !float.IsFinite(lo) || e.MaxFinalZ is { } hi && !float.IsFinite(hi))
            throw new WorldDataException($"{path}: expect.minFinalZ and maxFinalZ must be finite numbers");
        if (e.FinalCell != null && !CellId.TryParse(e.FinalCell, out _)) throw new WorldDataException($"{path}: expect.finalCell {Q(e.FinalCell)} is not a cell id");
        for (int i = 0; i < (e.VisitsCells?.Count ?? 0); i++)
            if (!CellId.TryParse(e.VisitsCells![i], out _)) throw new WorldDataException($"{path}: expect.visitsCells[{i}] {Q(e.VisitsCells[i])} is not a cell id");
        if (e.MinCellChanges is < 0 || e.MaxCellChanges is < 0) throw new WorldDataException($"{path}: expect.minCellChanges and maxCellChanges must be 0 or more");
        if (e.MinCellChanges > e.MaxCellChanges) throw new WorldDataException($"{path}: expect.minCellChanges is more than maxCellChanges");
    }

    /// <summary>The start position, from the manifest place or the explicit cell and point.</summary>
    public Position ResolveStart(WorldManifest? manifest)
    {
        if (StartPlace != null)
        {
            var place = manifest?.FindPlace(StartPlace) ?? throw new WorldDataException($"scenario {WorldDataException.Quote(Name)}: the world has no place {WorldDataException.Quote(StartPlace)}");
            return new Position(place.CellId, place.Point);
        }
        if (!CellId.TryParse(StartCell, out var id)) throw new WorldDataException($"scenario {WorldDataException.Quote(Name)}: startCell {WorldDataException.Quote(StartCell)} is not a cell id");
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

/// <summary>What a scenario promises; checked by <see cref="Check"/> (the tests and <c>lintel walk</c>).</summary>
public sealed class WalkExpectations
{
    /// <summary>Every promise the walk broke, each naming the field, what was promised and what happened; empty when all hold.</summary>
    public IReadOnlyList<string> Check(WalkResult result)
    {
        var failed = new List<string>();
        if (FinalCell != null && !string.Equals(FinalCell, result.FinalCell.ToString(), StringComparison.OrdinalIgnoreCase))
            failed.Add($"expect.finalCell {WorldDataException.Quote(FinalCell)}, but it ended in {result.FinalCell}");
        if (MinCellChanges is int min && result.CellChanges.Count < min)
            failed.Add($"expect.minCellChanges {min}, but it changed cell {result.CellChanges.Count} time(s)");
        if (MaxCellChanges is int max && result.CellChanges.Count > max)
            failed.Add($"expect.maxCellChanges {max}, but it changed cell {result.CellChanges.Count} time(s)");
        foreach (var c in VisitsCells ?? [])
            if (!result.VisitedCells.Any(v => string.Equals(v.ToString(), c, StringComparison.OrdinalIgnoreCase)))
                failed.Add($"expect.visitsCells {WorldDataException.Quote(c)}, which it never entered");
        if (EndsGrounded is bool g && g != result.EndsGrounded)
            failed.Add($"expect.endsGrounded {(g ? "true" : "false")}, but it ended {(result.EndsGrounded ? "grounded" : "airborne")}");
        if (MinFinalZ is float lo && !(result.FinalPosition.Z >= lo))
            failed.Add($"expect.minFinalZ {lo.ToString(System.Globalization.CultureInfo.InvariantCulture)}, but it ended at z {result.FinalPosition.Z.ToString(System.Globalization.CultureInfo.InvariantCulture)}");
        if (MaxFinalZ is float hi && !(result.FinalPosition.Z <= hi))
            failed.Add($"expect.maxFinalZ {hi.ToString(System.Globalization.CultureInfo.InvariantCulture)}, but it ended at z {result.FinalPosition.Z.ToString(System.Globalization.CultureInfo.InvariantCulture)}");
        return failed;
    }

    public string? FinalCell { get; set; }
    public int? MinCellChanges { get; set; }
    public int? MaxCellChanges { get; set; }
    public List<string>? VisitsCells { get; set; }
    public bool? EndsGrounded { get; set; }
    public float? MinFinalZ { get; set; }
    public float? MaxFinalZ { get; set; }
}
