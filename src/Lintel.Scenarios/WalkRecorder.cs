using System.Globalization;
using System.Numerics;
using System.Text.Json;
using Lintel.World;

namespace Lintel.Scenarios;

/// <summary>
/// Captures a walk as JSON lines: a header (scenario, mode, body shape, tick length, start), then one line
/// per tick with its input (position, cell, velocity, walk velocity, the offset swept) and output (position,
/// cell, contact, grounded, collision normal, and the last sub-step's candidate as <c>probe</c>). <see cref="WalkReplay"/> re-runs such a file and reports the first divergence.
/// </summary>
public sealed class WalkRecorder : IDisposable
{
    private readonly TextWriter _out;
    private readonly bool _own;

    public WalkRecorder(TextWriter output, bool ownsWriter = false)
    {
        _out = output;
        _own = ownsWriter;
    }

    public static WalkRecorder ToFile(string path) => new(new StreamWriter(path), ownsWriter: true);

    internal static float[] V(Vector3 v) => [v.X, v.Y, v.Z];

    public void WriteHeader(string scenario, MembershipMode mode, BodyShape shape, double tickSeconds, Position start)
    {
        _out.WriteLine(JsonSerializer.Serialize(new WalkRecord
        {
            Kind = "header",
            Scenario = scenario,
            Mode = mode.ToString(),
            TickSeconds = tickSeconds,
            Spheres = shape.Spheres.Select(s => new[] { s.Center.X, s.Center.Y, s.Center.Z, s.Radius }).ToArray(),
            StepUp = shape.StepUpHeight,
            StepDown = shape.StepDownHeight,
            OutCell = start.Cell.ToString(),
            OutPosition = V(start.Origin),
        }, WalkRecord.Json));
    }

    /// <summary>
    /// One tick: <paramref name="before"/> and <paramref name="velocityBefore"/> are the body's state going in,
    /// <paramref name="swept"/> whether a transition ran (its requested offset is then recorded).
    /// </summary>
    public void WriteTick(int tick, Position before, Vector3 velocityBefore, Vector3 walk, bool swept, PhysicsBody body)
    {
        var sweep = body.LastSweep;
        _out.WriteLine(JsonSerializer.Serialize(new WalkRecord
        {
            Kind = "tick",
            Tick = tick,
            InCell = before.Cell.ToString(),
            InPosition = V(before.Origin),
            InVelocity = V(velocityBefore),
            Walk = V(walk),
            Offset = V(swept ? sweep.RequestedOffset : Vector3.Zero),

            OutCell = body.Position.Cell.ToString(),
            OutPosition = V(body.Position.Origin),
            Contact = body.InContact,
            Grounded = body.OnWalkable,
            CollisionNormal = body.LastCollisionNormal is { } n ? V(n) : null,
            Probe = swept ? V(ProbeIn(body)) : null,
        }, WalkRecord.Json));
    }

    /// <summary>The last sub-step's candidate (pushed back or not), expressed in the frame of the body's landblock.</summary>
    private static Vector3 ProbeIn(PhysicsBody body)
    {
        return body.Position.Origin + body.Position.OffsetTo(body.LastSweep.Probe);
    }

    public void Dispose()
    {
        _out.Flush();
        if (_own) _out.Dispose();
    }
}

/// <summary>One line of a walk capture.</summary>
public sealed class WalkRecord
{
    internal static readonly JsonSerializerOptions Json = new()
    {
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        DefaultIgnoreCondition = System.Text.Json.Serialization.JsonIgnoreCondition.WhenWritingNull,
    };

    public string Kind { get; set; } = "tick";
    public string? Scenario { get; set; }
    public string? Mode { get; set; }
    public double? TickSeconds { get; set; }
    public float[][]? Spheres { get; set; }
    public float? StepUp { get; set; }
    public float? StepDown { get; set; }
    public int? Tick { get; set; }
    public string? InCell { get; set; }
    public float[]? InPosition { get; set; }
    public float[]? InVelocity { get; set; }
    public float[]? Walk { get; set; }

    /// <summary>The offset the tick's transition was asked to sweep (zero when the body did not move).</summary>
    public float[]? Offset { get; set; }

    public string? OutCell { get; set; }
    public float[]? OutPosition { get; set; }
    public bool? Contact { get; set; }
    public bool? Grounded { get; set; }
    public float[]? CollisionNormal { get; set; }

    /// <summary>Where the last sub-step's collision left the candidate before it was accepted or reset (diagnostic; not replayed).</summary>
    public float[]? Probe { get; set; }

    internal static Vector3 ToVector(float[]? v) => v is { Length: 3 } ? new Vector3(v[0], v[1], v[2]) : Vector3.Zero;

    internal static string Fmt(Vector3 v) => string.Create(CultureInfo.InvariantCulture, $"({v.X:0.####}, {v.Y:0.####}, {v.Z:0.####})");
}

/// <summary>The result of replaying a capture: null <see cref="Divergence"/> when every tick matched.</summary>
public sealed record ReplayResult(int TicksCompared, string? Divergence);

/// <summary>Re-runs a walk capture with the same body and inputs and compares every tick's output.</summary>
public static class WalkReplay
{
    public static ReplayResult Replay(CellGraph graph, string capturePath, float tolerance = 1e-4f)
    {
        using var reader = new StreamReader(capturePath);
        var header = Parse(reader.ReadLine(), capturePath, 1);
        if (header.Kind != "header" || header.Spheres == null || header.TickSeconds == null)
            throw new WorldDataException($"{capturePath}: line 1 is not a walk capture header");
        var shape = new BodyShape(header.Spheres.Select(s => new Sphere(new Vector3(s[0], s[1], s[2]), s[3])).ToArray(), header.StepUp ?? 0, header.StepDown ?? 0, 0, header.Spheres[0][3]);
        var mode = Enum.TryParse<MembershipMode>(header.Mode, out var m) ? m : MembershipMode.Swept;
        var body = new PhysicsBody(graph, shape);
        var baseline = mode == MembershipMode.StaticRederive ? new StaticRederiveBaseline(graph, body) : null;
        if (!CellId.TryParse(header.OutCell, out var startCell)) throw new WorldDataException($"{capturePath}: bad start cell '{header.OutCell}'");
        body.Place(new Position(startCell, WalkRecord.ToVector(header.OutPosition)));
        int compared = 0;
        for (int line = 2; reader.ReadLine() is { } text; line++)
        {
            if (text.Length == 0) continue;
            var rec = Parse(text, capturePath, line);
            body.Tick(header.TickSeconds.Value, WalkRecord.ToVector(rec.Walk));
            baseline?.AfterTick();
            compared++;
            var pos = body.Position.Origin;
            var want = WalkRecord.ToVector(rec.OutPosition);
            if (body.Position.Cell.ToString() != rec.OutCell)
                return new ReplayResult(compared, $"tick {rec.Tick}: cell {body.Position.Cell}, recorded {rec.OutCell}");
            if (Vector3.Distance(pos, want) > tolerance)
                return new ReplayResult(compared, $"tick {rec.Tick}: position {WalkRecord.Fmt(pos)}, recorded {WalkRecord.Fmt(want)}");
            if (rec.Grounded is bool g && g != body.OnWalkable)
                return new ReplayResult(compared, $"tick {rec.Tick}: grounded {body.OnWalkable}, recorded {g}");
        }
        return new ReplayResult(compared, null);
    }

    private static WalkRecord Parse(string? line, string path, int number)
    {
        if (line == null) throw new WorldDataException($"{path}: empty capture");
        try
        {
            return JsonSerializer.Deserialize<WalkRecord>(line, WalkRecord.Json) ?? throw new WorldDataException($"{path}:{number}: empty record");
        }
        catch (JsonException ex)
        {
            throw new WorldDataException($"{path}:{number}: not a walk record ({ex.Message})", ex);
        }
    }
}
