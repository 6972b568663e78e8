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
    private readonly (FileStream Stream, string Temp, string Target)? _file;

    public WalkRecorder(TextWriter output, bool ownsWriter = false)
    {
        _out = output;
        _own = ownsWriter;
    }

    private WalkRecorder(FileStream stream, string temp, string target)
        : this(new StreamWriter(stream), ownsWriter: true) => _file = (stream, temp, target);

    /// <summary>
    /// A capture file. It is written beside the target and renamed over it when the recorder is disposed (flushed to
    /// disk first), so a killed or failing walk never leaves a half-written capture where an old one was.
    /// </summary>
    public static WalkRecorder ToFile(string path)
    {
        var full = Path.GetFullPath(path);
        var temp = Path.Combine(Path.GetDirectoryName(full)!, $".{Path.GetFileName(full)}.{Guid.NewGuid():N}.tmp");
        return new WalkRecorder(new FileStream(temp, FileMode.CreateNew, FileAccess.Write, FileShare.None, 1 << 16), temp, full);
    }

    internal static float[] V(Vector3 v) => [v.X, v.Y, v.Z];

    /// <summary>The header of the body: its shape, the tick length and where it was placed.</summary>
    public void WriteHeader(string scenario, MembershipMode mode, BodyShape shape, double tickSeconds, Position start) =>
        WriteHeader(scenario, mode, shape, tickSeconds, start, null, null, null);

    /// <summary>
    /// The header of one body. A capture of several bodies sharing one <see cref="ObjectShadows"/> (a soak's group) has
    /// one header per body, numbered by <paramref name="body"/>, placed in that order; <paramref name="startVelocity"/>
    /// is kept through the placement; <paramref name="note"/> says why the capture was written (a soak violation and its seed).
    /// </summary>
    public void WriteHeader(string scenario, MembershipMode mode, BodyShape shape, double tickSeconds, Position start, int? body, Vector3? startVelocity, string? note)
    {
        _out.WriteLine(JsonSerializer.Serialize(new WalkRecord
        {
            Kind = "header",
            Body = body,
            Note = note,
            InVelocity = startVelocity is { } v ? V(v) : null,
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
    public void WriteTick(int tick, Position before, Vector3 velocityBefore, Vector3 walk, bool swept, PhysicsBody body) =>
        WriteTick(tick, before, velocityBefore, walk, swept, body, null, null);

    /// <summary>As <see cref="WriteTick(int, Position, Vector3, Vector3, bool, PhysicsBody)"/>, for one body of several, with a velocity the driver set.</summary>
    /// <param name="bodyIndex">Which body of a several-body capture ticked.</param>
    /// <param name="setVelocity">A velocity the driver gave the body just before the tick (a jump, a shove): replayed.</param>
    public void WriteTick(int tick, Position before, Vector3 velocityBefore, Vector3 walk, bool swept, PhysicsBody body, int? bodyIndex, Vector3? setVelocity)
    {
        var sweep = body.LastSweep;
        _out.WriteLine(JsonSerializer.Serialize(new WalkRecord
        {
            Kind = "tick",
            Tick = tick,
            Body = bodyIndex,
            SetVelocity = setVelocity is { } sv ? V(sv) : null,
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

    /// <summary>Copies already-written capture lines (a soak keeps a group's ticks in memory until a violation needs them).</summary>
    public void WriteRaw(string lines) => _out.Write(lines);

    /// <summary>The last sub-step's candidate (pushed back or not), expressed in the frame of the body's landblock.</summary>
    private static Vector3 ProbeIn(PhysicsBody body)
    {
        return body.Position.Origin + body.Position.OffsetTo(body.LastSweep.Probe);
    }

    public void Dispose()
    {
        _out.Flush();
        if (_file is { } f)
        {
            try
            {
                f.Stream.Flush(flushToDisk: true);
                _out.Dispose();
                File.Move(f.Temp, f.Target, overwrite: true);
            }
            catch
            {
                _out.Dispose();
                File.Delete(f.Temp);
                throw;
            }
            return;
        }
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

    /// <summary>Which body of a several-body capture (absent: the only one).</summary>
    public int? Body { get; set; }

    /// <summary>Why the capture was written (header only): a soak violation, its seed and tick.</summary>
    public string? Note { get; set; }

    /// <summary>A velocity the driver set just before this tick (a jump, a shove), applied again on replay.</summary>
    public float[]? SetVelocity { get; set; }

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
public sealed record ReplayResult(int TicksCompared, string? Divergence)
{
    /// <summary>The capture's note (why it was written: a soak violation), if it has one.</summary>
    public string? Note { get; init; }
}

/// <summary>Re-runs a walk capture with the same body and inputs and compares every tick's output.</summary>
public static class WalkReplay
{
    /// <summary>
    /// Re-runs a capture: places each body as its header says (several bodies share one <see cref="ObjectShadows"/>,
    /// placed in header order), then ticks them in the recorded order with the recorded walks and set velocities, and
    /// compares every tick's cell, position and grounding.
    /// </summary>
    public static ReplayResult Replay(CellGraph graph, string capturePath, float tolerance = 1e-4f) => Replay(graph, capturePath, tolerance, null);

    /// <summary>As <see cref="Replay(CellGraph, string, float)"/>; <paramref name="afterTick"/> sees each replayed tick: the body's index and the body (for checks of one's own).</summary>
    public static ReplayResult Replay(CellGraph graph, string capturePath, float tolerance, Action<int, PhysicsBody>? afterTick)
    {
        using var reader = new StreamReader(capturePath);
        var headers = new List<WalkRecord>();
        string? text;
        int line = 0;
        WalkRecord? first = null;
        while ((text = reader.ReadLine()) != null)
        {
            line++;
            if (text.Length == 0) continue;
            var rec = Parse(text, capturePath, line);
            if (rec.Kind != "header")
            {
                first = rec;
                break;
            }
            if (rec.Spheres is not { Length: > 0 and <= 2 } || rec.Spheres.Any(s => s is not { Length: 4 } || !s.All(float.IsFinite) || !(s[3] > 0 && s[3] <= 100)))
                throw new WorldDataException($"{capturePath}:{line}: a header needs one or two spheres of 4 finite numbers with a radius in (0, 100]");
            if (rec.TickSeconds is not (> 0 and <= 1)) throw new WorldDataException($"{capturePath}:{line}: tickSeconds must be in (0, 1]");
            if (rec.StepUp is { } up && !(up >= 0 && up <= 100) || rec.StepDown is { } down && !(down >= 0 && down <= 100))
                throw new WorldDataException($"{capturePath}:{line}: stepUp and stepDown must be in [0, 100]");
            Finite(rec.OutPosition, "outPosition", capturePath, line);
            Finite(rec.InVelocity, "inVelocity", capturePath, line);
            if ((rec.Body ?? 0) != headers.Count) throw new WorldDataException($"{capturePath}:{line}: header of body {rec.Body}, expected body {headers.Count}");
            headers.Add(rec);
        }
        if (headers.Count == 0) throw new WorldDataException($"{capturePath}: line 1 is not a walk capture header");
        var shadows = headers.Count > 1 ? new ObjectShadows() : null;
        var bodies = new List<(PhysicsBody Body, StaticRederiveBaseline? Baseline, double TickSeconds)>();
        foreach (var header in headers)
        {
            var shape = new BodyShape(header.Spheres!.Select(s => new Sphere(new Vector3(s[0], s[1], s[2]), s[3])).ToArray(), header.StepUp ?? 0, header.StepDown ?? 0, 0, header.Spheres![0][3]);
            var mode = Enum.TryParse<MembershipMode>(header.Mode, out var m) ? m : MembershipMode.Swept;
            var body = new PhysicsBody(graph, shape, shadows);
            var baseline = mode == MembershipMode.StaticRederive ? new StaticRederiveBaseline(graph, body) : null;
            if (!CellId.TryParse(header.OutCell, out var startCell) || !startCell.IsInRange) throw new WorldDataException($"{capturePath}: bad start cell '{header.OutCell}'");
            body.Velocity = WalkRecord.ToVector(header.InVelocity);
            body.Place(new Position(startCell, WalkRecord.ToVector(header.OutPosition)), keepVelocity: header.InVelocity != null);
            bodies.Add((body, baseline, header.TickSeconds!.Value));
        }
        int compared = 0;
        var note = headers[0].Note;
        for (var rec = first; rec != null; rec = NextRecord(reader, capturePath, ref line))
        {
            int index = rec.Body ?? 0;
            if (index < 0 || index >= bodies.Count) throw new WorldDataException($"{capturePath}:{line}: tick of body {index}, the capture has {bodies.Count}");
            Finite(rec.Walk, "walk", capturePath, line);
            Finite(rec.SetVelocity, "setVelocity", capturePath, line);
            var (body, baseline, seconds) = bodies[index];
            if (rec.SetVelocity != null) body.Velocity = WalkRecord.ToVector(rec.SetVelocity);
            body.Tick(seconds, WalkRecord.ToVector(rec.Walk));
            baseline?.AfterTick();
            compared++;
            afterTick?.Invoke(index, body);
            var pos = body.Position.Origin;
            var want = WalkRecord.ToVector(rec.OutPosition);
            string who = bodies.Count > 1 ? $"body {index} " : "";
            if (body.Position.Cell.ToString() != rec.OutCell)
                return new ReplayResult(compared, $"{who}tick {rec.Tick}: cell {body.Position.Cell}, recorded {rec.OutCell}") { Note = note };
            if (Vector3.Distance(pos, want) > tolerance)
                return new ReplayResult(compared, $"{who}tick {rec.Tick}: position {WalkRecord.Fmt(pos)}, recorded {WalkRecord.Fmt(want)}") { Note = note };
            if (rec.Grounded is bool g && g != body.OnWalkable)
                return new ReplayResult(compared, $"{who}tick {rec.Tick}: grounded {body.OnWalkable}, recorded {g}") { Note = note };
        }
        return new ReplayResult(compared, null) { Note = note };
    }

    /// <summary>A vector field, when present, must be three finite numbers.</summary>
    private static void Finite(float[]? v, string name, string path, int line)
    {
        if (v != null && (v.Length != 3 || !v.All(float.IsFinite))) throw new WorldDataException($"{path}:{line}: {name} must be three finite numbers");
    }

    private static WalkRecord? NextRecord(StreamReader reader, string path, ref int line)
    {
        string? text;
        while ((text = reader.ReadLine()) != null)
        {
            line++;
            if (text.Length > 0) return Parse(text, path, line);
        }
        return null;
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
