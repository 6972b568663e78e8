using System.Numerics;
using System.Text;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;
using Lintel.World.Terrain;

namespace Lintel.Fuzz;

/// <summary>
/// The readers a user's file reaches, as fuzz targets: each takes arbitrary bytes and may throw only the typed
/// exceptions a caller is promised (<see cref="IsTyped"/>); anything else — another exception, a hang, a crash — is a
/// finding. Shared by the AFL++ harness (Program.cs) and the corpus replay in the normal tests.
/// </summary>
public static class FuzzTargets
{
    /// <summary>Every target by name.</summary>
    public static readonly IReadOnlyDictionary<string, Action<byte[]>> All = new Dictionary<string, Action<byte[]>>
    {
        ["dat"] = Dat,
        ["record"] = Record,
        ["texture"] = Texture,
        ["scenario"] = Scenario,
        ["capture"] = Capture,
        ["viewer-message"] = ViewerMessage,
        ["cli-args"] = CliArguments,
    };

    /// <summary>The exceptions a reader may throw at bad input: Lintel's typed ones.</summary>
    public static bool IsTyped(Exception ex) => ex is DatFormatException or DatEntryNotFoundException or TextureDecodeException or WorldDataException
        or Lintel.Physics.PlacementException or Lintel.Viewer.ClientMessageException;

    /// <summary>Runs one input through a target, turning a typed exception into "rejected" (false).</summary>
    public static bool Accepts(string target, byte[] input)
    {
        try
        {
            All[target](input);
            return true;
        }
        catch (Exception ex) when (IsTyped(ex))
        {
            return false;
        }
    }

    // ------------------------------------------------------------------ the command line

    /// <summary>
    /// A `lintel` command line, one argument per line of the input: parsed and validated exactly as the command does
    /// before it runs anything (the commands themselves are not run: they write worlds and serve). It must never throw,
    /// and a line it refuses must be refused in exactly one `lintel:` line; a refusal is no finding, a second line or an
    /// exception is.
    /// </summary>
    public static void CliArguments(byte[] input)
    {
        var args = Encoding.UTF8.GetString(input).Split('\n');
        if (args.Length > 64) return; // long, not wrong
        var error = new StringWriter();
        if (Lintel.Cli.LintelCli.Parse(args, new Lintel.Cli.CliConsole(TextWriter.Null, error)) != null) return;
        var lines = error.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        if (lines.Length != 1 || !lines[0].StartsWith("lintel: ", StringComparison.Ordinal) || lines[0].Length > 1000)
            throw new InvalidOperationException($"a refused command line must give one `lintel:` line of at most 1,000 characters, got {lines.Length}: {string.Join(" | ", lines.Take(2))}");
    }

    // ------------------------------------------------------------------ the dat container

    /// <summary>A whole .dat: open it, verify it (which must never throw), and parse every entry the tree lists.</summary>
    public static void Dat(byte[] input)
    {
        var path = ScratchFile("dat");
        File.WriteAllBytes(path, input);
        using var dat = DatFile.Open(path);
        DatVerifier.Verify(dat);
        int n = 0;
        foreach (var e in dat.Entries())
        {
            if (++n > 4096) break;
            try
            {
                DatRecordTypes.Read(dat, e.Id);
            }
            catch (DatEntryNotFoundException)
            {
                // A damaged tree can list an id a lookup then cannot reach: typed, and expected.
            }
        }
    }

    // ------------------------------------------------------------------ typed records

    /// <summary>The record types with a typed reader, in the order the first input byte selects them.</summary>
    public static readonly (DatKind Kind, uint Id, DatRecordType Type)[] RecordTypes =
    [
        (DatKind.Cell, 0xA9B4FFFF, DatRecordType.LandBlock),
        (DatKind.Cell, 0xA9B4FFFE, DatRecordType.LandBlockInfo),
        (DatKind.Cell, 0xA9B40100, DatRecordType.EnvCell),
        (DatKind.Portal, 0x01000001, DatRecordType.GfxObj),
        (DatKind.Portal, 0x02000001, DatRecordType.Setup),
        (DatKind.Portal, 0x04000001, DatRecordType.Palette),
        (DatKind.Portal, 0x05000001, DatRecordType.SurfaceTexture),
        (DatKind.Portal, 0x06000001, DatRecordType.RenderSurface),
        (DatKind.Portal, 0x08000001, DatRecordType.Surface),
        (DatKind.Portal, 0x0D000001, DatRecordType.Environment),
        (DatKind.Portal, 0x13000000, DatRecordType.Region),
        (DatKind.Portal, 0x15000001, DatRecordType.RenderTexture),
        (DatKind.Portal, DatIteration.RecordId, DatRecordType.Iteration),
    ];

    /// <summary>One typed record: byte 0 picks the type, the rest is the payload. What parses must write and parse again.</summary>
    public static void Record(byte[] input)
    {
        if (input.Length == 0) return;
        var (_, id, type) = RecordTypes[input[0] % RecordTypes.Length];
        var record = DatRecordTypes.Parse(type, input.AsSpan(1), id);
        if (record == null) return;
        var written = DatRecord.ToBytes(record);
        var again = DatRecordTypes.Parse(type, written, id)!;
        if (!written.AsSpan().SequenceEqual(DatRecord.ToBytes(again)))
            throw new InvalidOperationException($"{type}: a parsed record does not write the same bytes twice");
    }

    // ------------------------------------------------------------------ textures

    // Lazy, like every static here: instrumented code must not run before SharpFuzz has set up its coverage map.
    private static readonly Lazy<Palette> Grey = new(() => new Palette { Id = 0x04000001, Colors = Enumerable.Range(0, 256).Select(c => new ColorArgb(0xFF000000u | (uint)(c * 0x010101))).ToList() });

    /// <summary>A RenderSurface payload, decoded with a palette; byte 0's low bit picks the clip-map rule.</summary>
    public static void Texture(byte[] input)
    {
        if (input.Length == 0) return;
        var rs = DatRecord.Parse<RenderSurface>(input.AsSpan(1), 0x06000001);
        TextureDecoder.Decode(rs, Grey.Value, new TextureDecodeOptions { ClipMap = (input[0] & 1) != 0 });
    }

    // ------------------------------------------------------------------ scenario and capture files

    /// <summary>A walk scenario (JSON), parsed and its start resolved without a manifest.</summary>
    public static void Scenario(byte[] input)
    {
        var s = WalkScenario.Parse(Encoding.UTF8.GetString(input), "fuzz.json");
        if (s.StartPlace == null) s.ResolveStart(null);
        s.ToJson();
    }

    /// <summary>A walk capture (JSON lines), replayed on a flat world; at most 2,000 ticks are replayed.</summary>
    public static void Capture(byte[] input)
    {
        var path = ScratchFile("jsonl");
        int ticks = 0;
        foreach (var b in input)
            if (b == '\n' && ++ticks > 2000) return; // long captures are slow, not wrong: the limit keeps executions fast
        File.WriteAllBytes(path, input);
        WalkReplay.Replay(FlatWorld.Graph.Value, path);
    }

    // ------------------------------------------------------------------ the viewer's WebSocket messages

    /// <summary>
    /// One client → server WebSocket text message, through the parser the viewer's server applies to each one
    /// (<c>ClientMessage.Parse</c>). What it accepts must also be what the protocol promises the simulation: finite
    /// values inside their documented ranges (docs/viewer-protocol.md), or the fuzzer reports it.
    /// </summary>
    public static void ViewerMessage(byte[] input)
    {
        switch (Lintel.Viewer.ClientMessage.Parse(input))
        {
            case Lintel.Viewer.ClientMessage.Input { State: var s }:
                Within(s.Forward, -1, 1, "forward");
                Within(s.Strafe, -1, 1, "strafe");
                Within(s.Yaw, 0, 360, "yaw");
                Within(s.Pitch, -89, 89, "pitch");
                break;
            case Lintel.Viewer.ClientMessage.Teleport t:
                if (t.Place == null && (!t.Cell.IsInRange || !float.IsFinite(t.Position.X) || !float.IsFinite(t.Position.Y) || !float.IsFinite(t.Position.Z)))
                    throw new InvalidOperationException($"teleport accepted with cell {t.Cell} and position {t.Position}");
                break;
            case Lintel.Viewer.ClientMessage.Viewport v:
                Within(v.Aspect, 0.2f, 5, "aspect");
                Within(v.Fov, 20, 120, "fov");
                break;
        }
    }

    private static void Within(float v, float lo, float hi, string name)
    {
        if (!(v >= lo && v <= hi)) throw new InvalidOperationException($"{name} {v} accepted outside {lo}..{hi}");
    }

    /// <summary>A scratch file per process and kind, reused by every execution.</summary>
    private static string ScratchFile(string ext) =>
        Path.Combine(Directory.Exists("/dev/shm") ? "/dev/shm" : Path.GetTempPath(), $"lintel-fuzz-{Environment.ProcessId}.{ext}");

    /// <summary>An in-memory world of flat land at z 10, for replaying captures.</summary>
    private sealed class FlatWorld : IWorldSource
    {
        public static readonly Lazy<CellGraph> Graph = new(() => new CellGraph(new FlatWorld()));

        public Landblock? LoadLandblock(ushort landblock)
        {
            byte bx = (byte)(landblock >> 8), by = (byte)landblock;
            var id = CellId.FromParts(bx, by, CellId.LandBlockPart);
            var terrain = LandblockTerrain.FromHeights(id, Enumerable.Repeat(10f, 81).ToArray());
            var cells = new LandCell[64];
            for (int cx = 0; cx < 8; cx++)
                for (int cy = 0; cy < 8; cy++)
                {
                    var (a, b) = terrain.CellTriangles(cx, cy);
                    cells[cx * 8 + cy] = new LandCell(CellId.LandCell(bx, by, cx, cy), a, b, null);
                }
            return new Landblock(landblock, terrain, cells, [], [], []);
        }
    }

    /// <summary>Seeds for every target, built from code (for a fresh corpus; the committed one lives in fuzz/corpus).</summary>
    public static IEnumerable<(string Target, string Name, byte[] Bytes)> Seeds(IEnumerable<(DatKind Kind, IDatRecord Record)> records, byte[] smallCellDat, byte[] smallPortalDat, IEnumerable<(string Name, string Json)> scenarios)
    {
        yield return ("dat", "cell.dat", smallCellDat);
        yield return ("dat", "portal.dat", smallPortalDat);
        foreach (var (kind, r) in records)
        {
            var type = DatRecordTypes.Classify(kind, r.Id);
            int k = Array.FindIndex(RecordTypes, t => t.Type == type);
            if (k < 0) continue;
            var payload = DatRecord.ToBytes(r);
            yield return ("record", $"{RecordTypes[k].Type}-{r.Id:X8}", [(byte)k, .. payload]);
            if (r is RenderSurface) yield return ("texture", $"{r.Id:X8}", [0, .. payload]);
        }
        foreach (var (name, json) in scenarios) yield return ("scenario", name, Encoding.UTF8.GetBytes(json));
        yield return ("capture", "flat-walk.jsonl", Encoding.UTF8.GetBytes(FlatCapture()));
        foreach (var (name, json) in ViewerMessages) yield return ("viewer-message", name, Encoding.UTF8.GetBytes(json));
        foreach (var (name, line) in CommandLines) yield return ("cli-args", name, Encoding.UTF8.GetBytes(line));
    }

    /// <summary>Command lines, one argument per line: good ones and the hostile values of issue 24.</summary>
    private static readonly (string Name, string Args)[] CommandLines =
    [
        ("pview-view.txt", "pview\n--view\ncottage-door-from-inside"),
        ("pview-adhoc.txt", "pview\n--cell\n0xA9B40100\n--eye\n30,98.6,28.3\n--yaw\n180\n--pitch\n-10\n--fov\n70"),
        ("pview-yaw-nan.txt", "pview\n--cell\n0xA9B40100\n--eye\n30,98.6,28.3\n--yaw\nNaN"),
        ("pview-pitch-huge.txt", "pview\n--cell\n0xA9B40100\n--eye\n30,98.6,28.3\n--pitch\n1e39"),
        ("render-fov.txt", "render\n--view\ndungeon-hall\n--fov\n500\n--out\nx.png\n--size\n960x540"),
        ("render-size.txt", "render\n--view\ndungeon-hall\n--out\nx.png\n--size\n99999x1"),
        ("walk-to.txt", "walk\n--from\n0xA9B40014:70,84,26.7\n--to\n80,84,26.7\n--speed\n4"),
        ("walk-speed-nan.txt", "walk\n--from\n0xA9B40014:70,84,26.7\n--to\n80,84,26.7\n--speed\nNaN"),
        ("walk-speed-negative.txt", "walk\n--from\n0xA9B40014:70,84,26.7\n--to\n80,84,26.7\n--speed\n-4"),
        ("walk-mode.txt", "walk\n--scenario\ncottage-door\n--mode\nsideways"),
        ("shoot.txt", "shoot\n--cell\n0xA9B40100\n--from\n1,2,3\n--velocity\n0,10,0\n--radius\n0.1\n--seconds\n2"),
        ("camera.txt", "camera\n--cell\n0xA9B40100\n--head\n1,2,3\n--eye\nInfinity,0,0"),
        ("locate.txt", "locate\n1e39\n2\n3\n--landblock\n0xA9B4"),
        ("dat-put.txt", "dat\nput\nx.dat\n0x01000001\n--from\np.bin\n--wait\n2.5"),
        ("dat-put-wait.txt", "dat\nput\nx.dat\n0x01000001\n--from\np.bin\n--wait\n-1"),
        ("dat-ls-range.txt", "dat\nls\nx.dat\n--range\n0x10-0x01"),
        ("world-build.txt", "world\nbuild\n--out\n\n--grid\n0"),
        ("world-synth.txt", "world\nsynth\n--landblocks\n65026\n--out\nw"),
        ("soak.txt", "soak\n--body-ticks\n99999999999999999999\n--bodies\n16"),
        ("serve.txt", "serve\n--port\n65536"),
        ("bench-crowd.txt", "bench\ncrowd\n--bodies\n0\n--workers\n2"),
        ("export.txt", "export\ngltf\n--building\n0xA9B4:x\n--out\nx.glb"),
        ("unknown.txt", "frobnicate\n--json"),
    ];

    /// <summary>The messages a page sends (docs/viewer-protocol.md), as seeds.</summary>
    private static readonly (string Name, string Json)[] ViewerMessages =
    [
        ("input.json", """{"type":"input","forward":1,"strafe":0,"yaw":180,"pitch":-5,"walk":false,"jump":false}"""),
        ("input-jump.json", """{"type":"input","forward":-0.5,"strafe":1,"yaw":-90.25,"pitch":89,"walk":true,"jump":true}"""),
        ("input-empty.json", """{"type":"input"}"""),
        ("teleport-place.json", """{"type":"teleport","place":"cottage.cellar"}"""),
        ("teleport-cell.json", """{"type":"teleport","cell":"0xA9B40101","position":[30,102,26.7]}"""),
        ("teleport-land.json", """{"type":"teleport","cell":"0xA9B4000C","position":[1e2,-0.5,0]}"""),
        ("viewport.json", """{"type":"viewport","aspect":1.78,"fov":70}"""),
        ("unknown.json", """{"type":"dance"}"""),
    ];

    /// <summary>A short capture of a walk on the flat world.</summary>
    private static string FlatCapture()
    {
        var shape = new Lintel.Physics.BodyShape([new Sphere(new Vector3(0, 0, 0.48f), 0.48f), new Sphere(new Vector3(0, 0, 1.2f), 0.48f)], 0.6f, 1.5f, 1.8f, 0.48f);
        var scenario = new WalkScenario { Name = "flat", StartCell = "0xA9B40012", StartPosition = [30, 30, 10], Legs = [new WalkLeg { Ticks = 12, Velocity = [3, 1, 0] }] };
        using var text = new StringWriter();
        using (var rec = new WalkRecorder(text))
            new WalkRunner(FlatWorld.Graph.Value, null, shape).Run(scenario, MembershipMode.Swept, recorder: rec);
        return text.ToString();
    }
}
