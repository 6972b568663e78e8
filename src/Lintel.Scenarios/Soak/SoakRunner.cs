using System.Diagnostics;
using System.Numerics;
using Lintel.World;

namespace Lintel.Scenarios.Soak;

/// <summary>Options of a soak.</summary>
public sealed record SoakOptions
{
    /// <summary>Body-ticks to run in all (bodies × ticks).</summary>
    public long BodyTicks { get; init; } = 100_000;

    /// <summary>Bodies in the world at once.</summary>
    public int Bodies { get; init; } = 16;

    /// <summary>Bodies per group: a group shares one <see cref="ObjectShadows"/> and spawns together, so its bodies meet.</summary>
    public int GroupSize { get; init; } = 4;

    /// <summary>The seed of every random choice: the same seed on the same world gives the same soak.</summary>
    public int Seed { get; init; }

    public double TickSeconds { get; init; } = 1.0 / 30;

    /// <summary>
    /// Ticks between a group's placements (a re-placement where the bodies stand, or a teleport). A capture starts at
    /// the last placement, so it holds at most this many ticks and replays exactly.
    /// </summary>
    public int EpisodeTicks { get; init; } = 300;

    /// <summary>Where captures of violations go (null: none are written).</summary>
    public string? CaptureDirectory { get; init; }

    /// <summary>Most captures one soak writes.</summary>
    public int MaxCaptures { get; init; } = 20;

    /// <summary>
    /// An invariant of the caller's own, checked after the built-in ones on every tick (the body and the soak's round):
    /// a message when it is broken, counted as <see cref="SoakViolationKind.Custom"/> and captured like the others.
    /// </summary>
    public Func<PhysicsBody, long, string?>? CustomInvariant { get; init; }

    /// <summary>Most violations kept with their details (all are counted).</summary>
    public int MaxDetails { get; init; } = 100;

    internal void Validate()
    {
        if (BodyTicks < 0) throw new ArgumentOutOfRangeException(nameof(BodyTicks), BodyTicks, "body-ticks must be ≥ 0");
        if (Bodies < 1 || Bodies > 10_000) throw new ArgumentOutOfRangeException(nameof(Bodies), Bodies, "1..10000 bodies");
        if (GroupSize < 1) throw new ArgumentOutOfRangeException(nameof(GroupSize), GroupSize, "a group has at least one body");
        if (!(TickSeconds > 0) || TickSeconds > 0.1) throw new ArgumentOutOfRangeException(nameof(TickSeconds), TickSeconds, "a tick is in (0, 0.1] s");
        if (EpisodeTicks < 1) throw new ArgumentOutOfRangeException(nameof(EpisodeTicks), EpisodeTicks, "an episode has at least one tick");
    }
}

/// <summary>One violation: what, which body, when, where, and the capture that replays it.</summary>
public sealed record SoakViolation(SoakViolationKind Kind, int Group, int Body, long Round, CellId Cell, Vector3 Position, string Detail, string? Capture);

/// <summary>The outcome of a soak.</summary>
/// <param name="Fingerprint">A hash of every body-tick's committed cell and position: equal for equal soaks.</param>
public sealed record SoakReport(int Seed, long BodyTicks, IReadOnlyDictionary<SoakViolationKind, int> Violations, IReadOnlyList<SoakViolation> Details,
    long CellChanges, long Placements, double Seconds, ulong Fingerprint)
{
    public int TotalViolations => Violations.Values.Sum();
}

/// <summary>
/// The soak: bodies with random goals, speeds, turns, jumps and shoves, pressing into walls and into each other,
/// across every part of a world, with <see cref="SoakInvariants"/> checked after every tick of every body. Bodies
/// run in groups that share an <see cref="ObjectShadows"/>; every <see cref="SoakOptions.EpisodeTicks"/> a group is
/// placed again (where it stands, or somewhere new), fresh bodies carrying the old velocity, so that a violation's
/// capture — the group's headers and every tick since that placement — replays exactly with `lintel walk --replay`.
/// Deterministic for a seed. Single-threaded; tooling, not the engine.
/// </summary>
public sealed class SoakRunner
{
    private readonly CellGraph _graph;
    private readonly BodyShape _shape;
    private readonly IReadOnlyList<Position> _spawns;
    private readonly SoakOptions _options;
    private readonly SoakInvariants _invariants;

    /// <param name="spawns">Where groups appear (see <see cref="SpawnPoints"/>); each must be a placeable spot.</param>
    public SoakRunner(CellGraph graph, BodyShape shape, IReadOnlyList<Position> spawns, SoakOptions options)
    {
        ArgumentNullException.ThrowIfNull(graph);
        ArgumentNullException.ThrowIfNull(shape);
        ArgumentNullException.ThrowIfNull(spawns);
        ArgumentNullException.ThrowIfNull(options);
        options.Validate();
        if (spawns.Count == 0) throw new ArgumentException("a soak needs at least one spawn point", nameof(spawns));
        _graph = graph;
        _shape = shape;
        _spawns = spawns;
        _options = options;
        _invariants = new SoakInvariants(graph);
    }

    /// <summary>
    /// Spawn points over a whole world: every manifest place (town, buildings, cellars, seams, water, dungeons), and
    /// for each landblock up to <paramref name="perLandblock"/> EnvCells (their frame origins) and land cells (their
    /// centres) — so a world without a manifest gets spawns too. Only spots where the shape can be placed are kept.
    /// </summary>
    public static List<Position> SpawnPoints(CellGraph graph, BodyShape shape, IEnumerable<ushort> landblocks, WorldManifest? manifest, int perLandblock = 8)
    {
        var candidates = new List<Position>();
        if (manifest != null) candidates.AddRange(manifest.Places.Select(p => new Position(p.CellId, p.Point)));
        foreach (var lb in landblocks.Order())
        {
            if (graph.GetLandblock(lb) is not { } block) continue;
            var cells = block.EnvCells.OrderBy(c => c.Id).ToList();
            for (int i = 0; i < Math.Min(perLandblock, cells.Count); i++)
            {
                var c = cells[i * cells.Count / Math.Min(perLandblock, cells.Count)];
                if (FloorPoint(c) is { } floor) candidates.Add(new Position(c.Id, floor));
            }
            if (block.Terrain.AllHeightsZero && cells.Count > 0) continue; // a dungeon block: its land is no place to walk
            for (int i = 0; i < perLandblock; i++)
            {
                int cx = (i * 3 + 1) % 8, cy = (i * 5 + 2) % 8;
                var land = block.GetLandCell(cx, cy);
                float x = cx * LandDefs.CellLength + 12, y = cy * LandDefs.CellLength + 12;
                var tri = land.TriangleAt(x, y);
                candidates.Add(new Position(land.Id, new Vector3(x, y, tri.PlaneHeightAt(x, y) + 0.05f)));
            }
        }
        var sweeper = new ShapeSweeper(graph);
        var spawns = new List<Position>();
        foreach (var c in candidates)
            if (sweeper.Place(shape, c).Succeeded && !spawns.Contains(c)) spawns.Add(c);
        return spawns;
    }

    /// <summary>A point just above the middle of an EnvCell's largest walkable floor polygon (landblock frame), if it has one.</summary>
    private static Vector3? FloorPoint(Lintel.World.Cells.EnvCell cell)
    {
        Vector3? best = null;
        float bestArea = 0;
        foreach (var poly in cell.Structure.PhysicsBsp.Polygons)
        {
            if (poly.Plane.Normal.Z < 0.9f || poly.Vertices.Length < 3) continue;
            var v = poly.Vertices;
            var sum = Vector3.Zero;
            float area = 0;
            for (int k = 1; k + 1 < v.Length; k++) area += Vector3.Cross(v[k] - v[0], v[k + 1] - v[0]).Length() / 2;
            foreach (var x in v) sum += x;
            if (area <= bestArea) continue;
            bestArea = area;
            best = cell.Frame.LocalToGlobal(sum / v.Length + poly.Plane.Normal * 0.05f);
        }
        return best;
    }

    private sealed class Walker
    {
        public required PhysicsBody Body;
        public required int Index;
        public CellId ViewerCell;
        public Vector3 Heading = Vector3.UnitY;
        public float Speed;
        public float TurnPerTick;
        public int ModeTicks;
        public Mode Mode;
        public RouteFollower? Route;
        public int Target;
    }

    private enum Mode
    {
        Heading,
        Route,
        Chase,
        Pause,
    }

    private sealed class Group
    {
        public required int Index;
        public required Random Rng;
        public required int Size;
        public Walker[] Walkers = [];
        public ObjectShadows Shadows = new();
        public int EpisodeTick;
        public bool Restart = true;
        public readonly StringWriter Ticks = new();
        public WalkRecorder Recorder => _recorder ??= new WalkRecorder(Ticks);
        private WalkRecorder? _recorder;
        public readonly List<(Position Start, Vector3 Velocity)> Starts = [];
    }

    /// <summary>Runs the soak; <paramref name="progress"/> sees the body-ticks done so far, now and then.</summary>
    public SoakReport Run(Action<long>? progress = null, CancellationToken cancel = default)
    {
        var clock = Stopwatch.StartNew();
        var counts = Enum.GetValues<SoakViolationKind>().ToDictionary(k => k, _ => 0);
        var details = new List<SoakViolation>();
        var findings = new List<SoakFinding>();
        int captures = 0;
        long done = 0, changes = 0, placements = 0, round = 0;
        ulong fingerprint = 14695981039346656037UL;
        var groups = new List<Group>();
        for (int g = 0, left = _options.Bodies; left > 0; g++, left -= _options.GroupSize)
        {
            groups.Add(new Group { Index = g, Rng = new Random(Mix(_options.Seed, g)), Size = Math.Min(left, _options.GroupSize) });
        }

        while (done < _options.BodyTicks && !cancel.IsCancellationRequested)
        {
            round++;
            foreach (var group in groups)
            {
                if (group.Restart || group.EpisodeTick >= _options.EpisodeTicks) placements += StartEpisode(group, ref changes);
                group.EpisodeTick++;
                foreach (var w in group.Walkers)
                {
                    if (done >= _options.BodyTicks) break;
                    var body = w.Body;
                    var walk = NextWalk(group, w, out var setVelocity);
                    if (setVelocity is { } sv) body.Velocity = sv;
                    var before = body.Position;
                    var start = new SoakTickStart(before, body.Velocity, body.OnWalkable, walk);
                    long transitions = body.TransitionCount;
                    body.Tick(_options.TickSeconds, walk);
                    done++;
                    group.Recorder.WriteTick((int)round, before, start.Velocity, walk, body.TransitionCount != transitions, body, group.Size > 1 ? w.Index : null, setVelocity);
                    findings.Clear();
                    _invariants.Check(body, start, w.ViewerCell, findings);
                    if (_options.CustomInvariant?.Invoke(body, round) is { } custom) findings.Add(new SoakFinding(SoakViolationKind.Custom, custom));
                    if (body.CellId != before.Cell) changes++;
                    fingerprint = Fnv(Fnv(Fnv(Fnv(fingerprint, body.CellId.Value), body.Position.Origin.X), body.Position.Origin.Y), body.Position.Origin.Z);
                    if (findings.Count == 0) continue;
                    string? capture = null;
                    if (_options.CaptureDirectory != null && captures < _options.MaxCaptures)
                    {
                        captures++;
                        capture = WriteCapture(group, w, round, findings[0]);
                    }
                    foreach (var f in findings)
                    {
                        counts[f.Kind]++;
                        if (details.Count < _options.MaxDetails) details.Add(new SoakViolation(f.Kind, group.Index, w.Index, round, body.CellId, body.Position.Origin, f.Detail, capture));
                    }
                    group.Restart = true; // elsewhere, so one fault is one violation, not a cascade
                    break;
                }
            }
            if ((round & 255) == 0) progress?.Invoke(done);
        }
        progress?.Invoke(done);
        return new SoakReport(_options.Seed, done, counts, details, changes, placements, clock.Elapsed.TotalSeconds, fingerprint);
    }

    /// <summary>Places a group afresh: new bodies (no state but the velocity they carry), where the old ones stood or at a new spawn.</summary>
    private long StartEpisode(Group group, ref long changes)
    {
        var rng = group.Rng;
        var olds = group.Walkers;
        bool teleport = group.Restart || olds.Length == 0 || rng.NextDouble() < 0.3;
        group.Restart = false;
        group.EpisodeTick = 0;
        group.Ticks.GetStringBuilder().Clear();
        group.Starts.Clear();
        group.Shadows = new ObjectShadows(); // the old bodies are dropped with their registry
        group.Walkers = new Walker[group.Size];
        var spawn = _spawns[rng.Next(_spawns.Count)];
        long placements = 0;
        for (int i = 0; i < group.Size; i++)
        {
            var old = olds.Length > i ? olds[i] : null;
            var body = new PhysicsBody(_graph, _shape, group.Size > 1 ? group.Shadows : null);
            var w = new Walker { Body = body, Index = i, ModeTicks = 0 };
            body.CellChanged += (_, e) => w.ViewerCell = e.NewCell; // the viewer knows the cell only from the events
            bool placed = false;
            for (int attempt = 0; attempt < 20 && !placed; attempt++)
            {
                Position requested;
                Vector3 velocity;
                if (!teleport && old != null && attempt == 0)
                {
                    requested = old.Body.Position;
                    velocity = old.Body.Velocity;
                }
                else
                {
                    if (attempt > 0) spawn = _spawns[rng.Next(_spawns.Count)];
                    var o = spawn.Frame.Origin + new Vector3((float)(rng.NextDouble() * 6 - 3), (float)(rng.NextDouble() * 6 - 3), 0.05f);
                    requested = new Position(spawn.Cell, o);
                    velocity = Vector3.Zero;
                }
                body.Velocity = velocity;
                try
                {
                    body.Place(requested, keepVelocity: true);
                    if (!InTheOpen(body, requested, mustStand: teleport))
                    {
                        body.RemoveShadows(); // a spawn inside a wall: try another
                        continue;
                    }
                    placed = true;
                    placements++;
                    group.Starts.Add((requested, velocity));
                }
                catch (PlacementException)
                {
                }
            }
            if (!placed) throw new WorldDataException($"soak group {group.Index}: no spawn point takes a body after 20 tries");
            group.Walkers[i] = w;
        }
        return placements;
    }

    /// <summary>
    /// Whether a placement's spot is one a body can walk from: it stays the kind of cell asked for, a body placed
    /// outdoors does not overlap any interior, and (<paramref name="mustStand"/>, for a teleport) it stands on walkable
    /// ground. A spot inside a building's walls or under the terrain, in no cell, is resolved by placement to the land
    /// cell under it (retail <c>AdjustPosition</c>, and the ring search of <c>find_placement_pos</c> when the asked-for
    /// spot is taken), from where the interior walls and that cell's terrain are never collided; the soak tests walking,
    /// not placements into walls, so it picks another spot (see docs/reliability.md). A body placed again where it stood
    /// may be in the air.
    /// </summary>
    internal bool InTheOpen(PhysicsBody body, Position requested, bool mustStand)
    {
        // Standing on ground: a spot under a ramp or stairs (inside the cell's volume, below its floor) is not one.
        if (mustStand && !body.OnWalkable) return false;
        if (requested.Cell.IsEnvCell != body.CellId.IsEnvCell) return false;
        if (body.CellId.IsEnvCell) return true;
        var foot = body.Position.Frame.LocalToGlobal(body.Shape.Foot.Center);
        var block = _graph.GetLandblock(body.CellId.Landblock);
        if (block == null) return false;
        foreach (var env in block.EnvCells)
            if (env.SphereIntersectsCell(new Sphere(foot, body.Shape.Foot.Radius)) != Lintel.World.BoundingType.Outside) return false;
        foreach (var building in block.Buildings)
            if (InsideShell(building, foot)) return false;
        return true;
    }

    /// <summary>
    /// Whether a landblock point lies inside a building's shell solid but in none of its cells (under a ramp, between a
    /// wall's faces): straight up from it, the nearest shell polygon is met from behind. A body placed there is in the
    /// land cell with the building's walls all round it — a placement into a wall, not a walk (hostile soak seed
    /// 203255078 placed one under the tower's ramp, whose cell it then rose into from below).
    /// </summary>
    private static bool InsideShell(Lintel.World.Cells.Building building, Vector3 point)
    {
        if (building.Model.PhysicsBsp is not { } bsp) return false;
        var frame = building.ShellFrame;
        var origin = frame.GlobalToLocal(point) / building.Model.Scale;
        var up = frame.GlobalToLocalVector(Vector3.UnitZ);
        float nearest = float.MaxValue;
        bool fromBehind = false;
        foreach (var poly in bsp.Polygons)
        {
            float along = Vector3.Dot(up, poly.Plane.Normal);
            if (MathF.Abs(along) < 1e-6f) continue;
            float t = -poly.Plane.Distance(origin) / along;
            if (t < 0 || t >= nearest || !poly.PointInPolygon(origin + up * t)) continue;
            nearest = t;
            fromBehind = along > 0;
        }
        return fromBehind;
    }

    /// <summary>The walk for this tick: the body's current intent, a new one when it runs out; sometimes a jump or a shove.</summary>
    private Vector3 NextWalk(Group group, Walker w, out Vector3? setVelocity)
    {
        var rng = group.Rng;
        var body = w.Body;
        setVelocity = null;
        if (w.ModeTicks <= 0) ChooseIntent(group, w);
        w.ModeTicks--;
        if (body.OnWalkable)
        {
            double r = rng.NextDouble();
            if (r < 1.0 / 120) setVelocity = body.Velocity + new Vector3(0, 0, 3 + 4 * (float)rng.NextDouble()); // a jump
            else if (r < 1.0 / 120 + 1.0 / 400)
            {
                float a = (float)(rng.NextDouble() * 2 * Math.PI);
                setVelocity = body.Velocity + new Vector3(MathF.Sin(a) * 6, MathF.Cos(a) * 6, 1); // a shove
            }
        }
        switch (w.Mode)
        {
            case Mode.Pause:
                return Vector3.Zero;
            case Mode.Route when w.Route is { } route:
                if (route.TryNextVelocity(body, w.Speed, out var v))
                {
                    w.Route = route;
                    return v;
                }
                w.ModeTicks = 0;
                return Vector3.Zero;
            case Mode.Chase:
                {
                    var other = group.Walkers[w.Target].Body;
                    var d = other.Position.Origin - LandDefs.GetBlockOffset(other.Position.Cell, body.Position.Cell) - body.Position.Origin;
                    d.Z = 0;
                    return d.LengthSquared() > 1e-4f ? Vector3.Normalize(d) * w.Speed : Vector3.Zero;
                }
            default:
                {
                    float turn = w.TurnPerTick;
                    w.Heading = Vector3.Transform(w.Heading, Quaternion.CreateFromAxisAngle(Vector3.UnitZ, turn));
                    return w.Heading * w.Speed;
                }
        }
    }

    private void ChooseIntent(Group group, Walker w)
    {
        var rng = group.Rng;
        double r = rng.NextDouble();
        w.Speed = 0.5f + 7.5f * (float)rng.NextDouble();
        w.Route = null;
        if (r < 0.35 && TryRoute(rng, w)) return;
        if (r < 0.5 && group.Size > 1)
        {
            w.Mode = Mode.Chase;
            w.Target = (w.Index + 1 + rng.Next(group.Size - 1)) % group.Size;
            w.ModeTicks = 30 + rng.Next(90);
            return;
        }
        if (r < 0.7)
        {
            w.Mode = Mode.Pause;
            w.ModeTicks = 5 + rng.Next(55);
            return;
        }
        w.Mode = Mode.Heading;
        float a = (float)(rng.NextDouble() * 2 * Math.PI);
        w.Heading = new Vector3(MathF.Sin(a), MathF.Cos(a), 0);
        w.TurnPerTick = rng.NextDouble() < 0.5 ? 0 : (float)((rng.NextDouble() * 2 - 1) * 0.1);
        w.ModeTicks = 30 + rng.Next(120);
    }

    /// <summary>A route through doors and portals to a spawn point of the body's landblock (or the next), when one exists.</summary>
    private bool TryRoute(Random rng, Walker w)
    {
        var body = w.Body;
        var here = body.Position.Cell;
        var target = _spawns[rng.Next(_spawns.Count)];
        int dx = Math.Abs(target.Cell.LandblockX - here.LandblockX), dy = Math.Abs(target.Cell.LandblockY - here.LandblockY);
        if (dx > 1 || dy > 1) return false;
        try
        {
            var route = RoutePlanner.Route(_graph, body.Position, target.Cell, target.Frame.Origin);
            w.Route = new RouteFollower(route, here);
            w.Mode = Mode.Route;
            w.ModeTicks = 30 * 60;
            return true;
        }
        catch (WorldDataException)
        {
            return false;
        }
    }

    private string WriteCapture(Group group, Walker w, long round, SoakFinding finding)
    {
        Directory.CreateDirectory(_options.CaptureDirectory!);
        var path = Path.Combine(_options.CaptureDirectory!, $"soak-{_options.Seed}-round{round}-group{group.Index}-body{w.Index}-{finding.Kind}.jsonl");
        using var file = WalkRecorder.ToFile(path);
        string note = $"soak seed {_options.Seed}, round {round}, group {group.Index}, body {w.Index}: {finding.Kind}: {finding.Detail}";
        for (int i = 0; i < group.Starts.Count; i++)
        {
            var (start, velocity) = group.Starts[i];
            file.WriteHeader("soak", MembershipMode.Swept, _shape, _options.TickSeconds, start, group.Size > 1 ? i : null, velocity, i == 0 ? note : null);
        }
        file.WriteRaw(group.Ticks.ToString());
        return path;
    }

    private static ulong Fnv(ulong h, float v) => Fnv(h, BitConverter.SingleToUInt32Bits(v));

    private static ulong Fnv(ulong h, uint v)
    {
        for (int i = 0; i < 4; i++, v >>= 8) h = (h ^ (v & 0xFF)) * 1099511628211UL;
        return h;
    }

    /// <summary>A group's seed from the soak's (splitmix-style, so neighbouring seeds give unrelated groups).</summary>
    private static int Mix(int seed, int group)
    {
        ulong z = (ulong)(uint)seed * 0x9E3779B97F4A7C15UL + (ulong)group * 0xBF58476D1CE4E5B9UL + 0x94D049BB133111EBUL;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
        return (int)((z ^ (z >> 31)) & 0x7FFFFFFF);
    }
}
