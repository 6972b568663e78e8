using System.CommandLine;
using System.Globalization;
using System.Numerics;
using Lintel.Authoring.Synthetic;
using Lintel.Tools.Checks;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.Cli;

/// <summary>`lintel world …`, `lintel cell` and `lintel locate`: the world model over a folder of dats.</summary>
internal static class WorldCommands
{
    public static IEnumerable<Command> Create(CliConsole console)
    {
        var world = new Command("world", "Build the sample world or describe a world (a folder with client_cell_1.dat and client_portal.dat).");
        world.WithExamples("lintel world build --out ./world", "lintel world info --world ./world");
        world.Subcommands.Add(Build(console));
        world.Subcommands.Add(Synth(console));
        world.Subcommands.Add(WorldSurveyCommands.Info(console));
        world.Subcommands.Add(WorldSurveyCommands.Census(console));
        world.Subcommands.Add(Check(console));
        yield return world;
        yield return Cell(console);
        yield return Locate(console);
    }

    internal static Option<string?> WorldOption() =>
        new Option<string?>("--world") { Description = "World folder (client_cell_1.dat, client_portal.dat, manifest.json). Default: the sample world, built on first use." }.IsPath();

    internal static Option<bool> JsonOption() => new("--json") { Description = "Machine-readable JSON output." };

    private static Command Build(CliConsole console)
    {
        var output = new Option<string?>("--out") { Description = "Folder to write the world into (default: the sample-world cache)." }.IsPath();
        var grid = new Option<int?>("--grid") { Description = "Also write an N×N grid dungeon of rooms joined by doorways, N in 1..128 (N = 32 gives 1,024 cells)." }.Within(1, 128);
        var corridor = new Option<int?>("--corridor") { Description = "Length of the benchmark corridor dungeon, 2..20000 (default 500 cells)." }.Within(2, 20_000);
        var hostile = new Option<bool>("--hostile") { Description = "Write the hostile world instead (needs --out): the cell shapes real data has — leaning, sloped and 3–12-sided portals, doorway slabs, hatches over lip cells, concave rooms, window panes, rooms stacked three high." };
        var wait = CliRules.WaitOption();
        var cmd = new Command("build", "Write the deterministic sample world (or, with --hostile, the hostile world) as real dats, with manifest.json.") { output, grid, corridor, hostile, wait };
        cmd.WithExamples("lintel world build", "lintel world build --out ./world", "lintel world build --out ./grid-world --grid 32", "lintel world build --hostile --out ./hostile");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            if (p.GetValue(hostile))
            {
                if (p.GetValue(grid) != null || p.GetValue(corridor) != null) throw new CliUsageException("--hostile takes no --grid or --corridor");
                var into = p.GetValue(output) ?? throw new CliUsageException("--hostile needs --out DIR");
                var clock = System.Diagnostics.Stopwatch.StartNew();
                var m = Lintel.Authoring.Hostile.HostileWorld.Build(into, CliRules.Wait(p, wait));
                console.Out.WriteLine($"wrote {into} in {clock.Elapsed.TotalSeconds:F1} s (hostile world v{Lintel.Authoring.Hostile.HostileWorld.Version}): {m.Places.Count} places, {m.Views.Count} views");
                return 0;
            }
            int? n = p.GetValue(grid);
            int? c = p.GetValue(corridor);
            var dir = p.GetValue(output) ?? SampleWorldCache.DefaultDirectory;
            var sw = System.Diagnostics.Stopwatch.StartNew();
            var manifest = SampleWorldCache.BuildInto(dir, n, c, CliRules.Wait(p, wait));
            console.Out.WriteLine($"wrote {dir} in {sw.Elapsed.TotalSeconds:F1} s: {manifest.Places.Count} places, {manifest.Views.Count} views");
            return 0;
        }));
        return cmd;
    }

    private static Command Synth(CliConsole console)
    {
        var landblocks = new Option<int>("--landblocks") { Description = $"How many landblocks (1..{SyntheticWorld.MaxLandblocks}; 65025 is the retail map).", Required = true }.Within(1, SyntheticWorld.MaxLandblocks);
        var seed = new Option<ulong>("--seed") { Description = "Seed (default 1): the same seed and size give the same bytes.", DefaultValueFactory = _ => 1 };
        var output = new Option<string>("--out") { Description = "Folder to write the world into.", Required = true }.IsPath();
        var buildingKinds = new Option<int>("--building-kinds") { Description = "Kinds of building, each its own Environment, 1..4096 (default 512).", DefaultValueFactory = _ => new SyntheticWorldOptions().BuildingKinds }.Within(1, 4096);
        var dungeonKinds = new Option<int>("--dungeon-kinds") { Description = "Kinds of dungeon, 30–200 rooms, each its own Environment, 1..1024 (default 96).", DefaultValueFactory = _ => new SyntheticWorldOptions().DungeonKinds }.Within(1, 1024);
        var wait = CliRules.WaitOption();
        var cmd = new Command("synth", "Write a deterministic synthetic world of retail size and shape (generated, not retail data) for benchmarks and scale tests.") { landblocks, seed, output, buildingKinds, dungeonKinds, wait };
        cmd.WithExamples("lintel world synth --landblocks 1024 --out ./synth", "lintel world synth --landblocks 65025 --seed 7 --out ./retail-size");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            int n = p.GetValue(landblocks);
            var dir = p.GetValue(output)!;
            var sw = System.Diagnostics.Stopwatch.StartNew();
            int bk = p.GetValue(buildingKinds), dk = p.GetValue(dungeonKinds);
            var options = new SyntheticWorldOptions { Landblocks = n, Seed = p.GetValue(seed), BuildingKinds = bk, DungeonKinds = dk, LockWait = CliRules.Wait(p, wait) };
            var s = CliProgress.Run(console, n >= 1000, $"writing {n:N0} landblocks", progress => SyntheticWorld.Write(dir, options, progress));
            console.Out.WriteLine($"wrote {dir} in {sw.Elapsed.TotalSeconds:F1} s (synthetic, seed {options.Seed}): {s.Landblocks:N0} landblocks, {s.EnvCells:N0} EnvCells, "
                + $"{s.Buildings:N0} buildings on {s.BuildingLandblocks:N0} landblocks, {s.Dungeons:N0} dungeons, {s.Objects:N0} outdoor objects, {s.Environments} Environments; "
                + $"client_cell_1.dat {s.CellDatBytes / 1e6:F1} MB, client_portal.dat {s.PortalDatBytes / 1e6:F1} MB");
            return 0;
        }));
        return cmd;
    }

    private static Command Check(CliConsole console)
    {
        var world = WorldOption();
        var json = JsonOption();
        var cmd = new Command("check", "Lint a world for what readers of retail data trip on: leaf BSP roots, dangling ids, portals that disagree, missing cells, bad frames, creatures without parts, HasObjects flags, terrain scene slots, cell counts. Exit 0 only when clean (an import's notes do not count).") { world, json };
        cmd.WithExamples("lintel world check", "lintel world check --world ./holtburg --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var dir = p.GetValue(world) ?? SampleWorldCache.GetOrBuild(console);
            var creatures = new List<uint> { 0x02000001 };
            var manifest = WorldManifest.TryLoadFrom(dir);
            if (manifest?.BodySetup is { } bodyId && !creatures.Contains(bodyId)) creatures.Add(bodyId);
            bool import = manifest?.Import != null;
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var all = CliProgress.Run(console, true, "checking", progress => WorldChecker.Check(dir, new WorldCheckOptions { CreatureSetups = creatures, Progress = progress, Import = import }));
            double seconds = Math.Round(clock.Elapsed.TotalSeconds, 3);
            var findings = all.Where(f => !f.IsNote).ToList();
            var notes = all.Where(f => f.IsNote).ToList();
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    world = dir,
                    clean = findings.Count == 0,
                    count = findings.Count,
                    notes = notes.Count,
                    import = manifest?.Import,
                    seconds,
                    findings = all.Select(f => new { record = $"0x{f.RecordId:X8}", kind = f.Kind.ToString(), note = f.IsNote, message = f.Message }),
                });
            }
            else
            {
                foreach (var f in all) console.Out.WriteLine(f.ToString());
                string noted = notes.Count == 0 ? ""
                    : $"; {notes.Count} note(s): stab-list ids of cells this {manifest!.Import} import does not hold, kept from retail's lists (not defects)";
                console.Out.WriteLine((findings.Count == 0
                    ? $"{dir}: clean"
                    : $"{dir}: {findings.Count} finding(s) in {findings.Select(f => f.RecordId).Distinct().Count()} record(s)") + noted + $" (checked in {seconds:F1} s)");
            }
            return findings.Count == 0 ? 0 : LintelCli.Failure;
        }));
        return cmd;
    }

    private static Command Cell(CliConsole console)
    {
        var id = new Argument<string>("id") { Description = "Cell id (0xA9B40100) or a place name from the manifest." };
        var world = WorldOption();
        var json = JsonOption();
        var cmd = new Command("cell", "One cell: portals, stab list, seen_outside, a geometry summary, its colliders and what the load left out.") { id, world, json };
        cmd.WithExamples("lintel cell 0xA9B40100", "lintel cell cottage.cellar --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var cellId = opened.ResolveCell(p.GetValue(id)!);
            var cell = opened.Graph.GetVisible(cellId) ?? throw new CliUsageException($"cell {cellId} is not in this world");
            var leftOut = LeftOut(opened.Graph.GetLandblock(cellId.Landblock)!, cell);
            if (p.GetValue(json)) CliJson.Write(console.Out, Describe(cell, leftOut));
            else
            {
                WriteCell(console.Out, cell);
                foreach (var f in leftOut) console.Out.WriteLine($"left out     {f.Kind}: {f.Message}");
            }
            return 0;
        }));
        return cmd;
    }

    /// <summary>What the load left out that concerns this cell: its own dropped objects; for a land cell, its landblock's outdoor ones.</summary>
    private static List<LandblockFault> LeftOut(Landblock block, ObjCell cell) =>
        [.. block.Faults.Where(f => f.Cell == cell.Id || (cell is LandCell && f.Cell == block.LandBlockId))];

    private static object Describe(ObjCell cell, List<LandblockFault> leftOut)
    {
        if (cell is EnvCell e)
        {
            var src = e.Structure.Source;
            return new
            {
                id = e.Id.ToString(),
                kind = "EnvCell",
                seenOutside = e.SeenOutside,
                environment = $"0x{e.EnvironmentId:X8}",
                structure = e.Structure.StructureIndex,
                origin = Vec(e.Frame.Origin),
                portals = e.Portals.Select((x, i) => new
                {
                    index = i,
                    to = x.ExitsToOutside ? "outside" : x.OtherCell.ToString(),
                    otherPortal = x.OtherPortalIndex,
                    polygon = e.Structure.PortalPolygons[x.PolygonIndex].PolygonId,
                    portalSide = x.PortalSide,
                    exactMatch = x.ExactMatch,
                }),
                stabList = e.StabList.Select(s => s.ToString()),
                geometry = new { vertices = src.Vertices.Vertices.Count, drawingPolygons = src.Polygons.Count, physicsPolygons = src.PhysicsPolygons.Count, portalPolygons = src.PortalPolygonIds.Length },
                statics = e.Statics.Count,
                colliders = Colliders(e.StaticParts, e.StaticShapes),
                leftOut = leftOut.Select(f => new { kind = f.Kind.ToString(), message = f.Message }),
            };
        }
        var l = (LandCell)cell;
        return new
        {
            id = l.Id.ToString(),
            kind = "LandCell",
            seenOutside = true,
            centre = Vec(l.Frame.Origin),
            triangles = new[] { l.First, l.Second }.Select(t => new[] { Vec(t.A), Vec(t.B), Vec(t.C) }),
            building = l.Building is { } b ? new { index = b.Index, model = $"0x{b.ModelId:X8}", portals = b.Portals.Select(x => new { to = x.OtherCell.ToString(), otherPortal = x.OtherPortalIndex, stabList = x.StabList.Select(s => s.ToString()) }) } : null,
            colliders = Colliders(l.StaticParts, l.StaticShapes),
            leftOut = leftOut.Select(f => new { kind = f.Kind.ToString(), message = f.Message }),
        };
    }

    /// <summary>The static-object colliders a cell holds (an outdoor one in every land cell it reaches over).</summary>
    private static object[] Colliders(IReadOnlyList<StaticPart> parts, IReadOnlyList<StaticShape> shapes) =>
    [
        .. parts.Select(p => (object)new { kind = "bsp", model = $"0x{p.GfxObjId:X8}", origin = Vec(p.Frame.Origin), scale = p.Scale, scenery = p.IsScenery }),
        .. shapes.Select(s => (object)new { kind = s.Kind == StaticShapeKind.CylSphere ? "cylsphere" : "sphere", model = $"0x{s.SetupId:X8}", origin = Vec(s.PlacedCenter), radius = s.PlacedRadius, height = s.PlacedHeight, scenery = s.IsScenery }),
    ];

    private static void WriteColliders(TextWriter o, IReadOnlyList<StaticPart> parts, IReadOnlyList<StaticShape> shapes)
    {
        int scenery = parts.Count(p => p.IsScenery) + shapes.Count(s => s.IsScenery);
        o.WriteLine($"colliders    {parts.Count + shapes.Count} static-object part(s){(scenery > 0 ? $", {scenery} of them scenery" : "")}");
        foreach (var p in parts) o.WriteLine($"  BSP of 0x{p.GfxObjId:X8} at ({string.Join(", ", Vec(p.Frame.Origin).Select(F))}){(p.Scale != 1 ? $" ×{F(p.Scale)}" : "")}{(p.IsScenery ? "  (scenery)" : "")}");
        foreach (var s in shapes)
            o.WriteLine($"  {(s.Kind == StaticShapeKind.CylSphere ? "cylinder" : "sphere")} of 0x{s.SetupId:X8} at ({string.Join(", ", Vec(s.PlacedCenter).Select(F))}), radius {F(s.PlacedRadius)}{(s.Kind == StaticShapeKind.CylSphere ? $", height {F(s.PlacedHeight)}" : "")}{(s.IsScenery ? "  (scenery)" : "")}");
    }

    private static void WriteCell(TextWriter o, ObjCell cell)
    {
        if (cell is EnvCell e)
        {
            var src = e.Structure.Source;
            o.WriteLine($"{e.Id}  EnvCell  environment 0x{e.EnvironmentId:X8} structure {e.Structure.StructureIndex}  at ({string.Join(", ", Vec(e.Frame.Origin).Select(F))})");
            o.WriteLine($"seen_outside {(e.SeenOutside ? "yes" : "no")}");
            o.WriteLine($"geometry     {src.Vertices.Vertices.Count} vertices, {src.Polygons.Count} drawing polygons, {src.PhysicsPolygons.Count} physics polygons, {src.PortalPolygonIds.Length} portal polygons");
            o.WriteLine($"portals      {e.Portals.Count}");
            for (int i = 0; i < e.Portals.Count; i++)
            {
                var x = e.Portals[i];
                o.WriteLine($"  [{i}] → {(x.ExitsToOutside ? "outside (exit portal)" : $"{x.OtherCell} (its portal {x.OtherPortalIndex})")}  polygon {e.Structure.PortalPolygons[x.PolygonIndex].PolygonId}  portal_side {x.PortalSide}");
            }
            o.WriteLine($"stab list    {e.StabList.Count}: {string.Join(" ", e.StabList)}");
            WriteColliders(o, e.StaticParts, e.StaticShapes);
            return;
        }
        var l = (LandCell)cell;
        o.WriteLine($"{l.Id}  LandCell ({l.Id.LandCellX}, {l.Id.LandCellY}) of landblock 0x{l.Id.Landblock:X4}, global ({l.Id.GlobalCellX}, {l.Id.GlobalCellY})");
        o.WriteLine($"triangles    {Tri(l.First)} / {Tri(l.Second)}");
        if (l.Building is { } b)
        {
            o.WriteLine($"building     #{b.Index} model 0x{b.ModelId:X8}, {b.Portals.Count} door(s)");
            foreach (var x in b.Portals) o.WriteLine($"  door → {x.OtherCell} (its portal {x.OtherPortalIndex}), stab list {string.Join(" ", x.StabList)}");
        }
        else o.WriteLine("building     none");
        WriteColliders(o, l.StaticParts, l.StaticShapes);
    }

    private static string Tri(Lintel.World.Terrain.TerrainTriangle t) => $"[{string.Join(" ", new[] { t.A, t.B, t.C }.Select(v => $"({F(v.X)},{F(v.Y)},{F(v.Z)})"))}]";

    private static Command Locate(CliConsole console)
    {
        var x = new Argument<float>("x") { Description = "East, metres from the landblock's south-west corner (0..192 inside it), finite within ±1e6." }.Within(-1e6f, 1e6f);
        var y = new Argument<float>("y") { Description = "North, metres from the landblock's south-west corner (0..192 inside it), finite within ±1e6." }.Within(-1e6f, 1e6f);
        var z = new Argument<float>("z") { Description = "Height in metres (the terrain is near 0..200; a dungeon's floors are near 0), finite within ±1e6." }.Within(-1e6f, 1e6f);
        var landblock = new Option<string>("--landblock") { Description = "Landblock (0xA9B4, or any cell id in it).", Required = true }.Parses(text => CliIds.Parse(text, "landblock"));
        var world = WorldOption();
        var json = JsonOption();
        var cmd = new Command("locate", "Which cells contain a landblock-local point, and which one the retail pick chooses (an interior cell wins).") { x, y, z, landblock, world, json };
        cmd.WithExamples("lintel locate 30 97.2 26.7 --landblock 0xA9B4", "lintel locate 13 16 0.5 --landblock 0x01F0 --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            var point = new Vector3(p.GetValue(x), p.GetValue(y), p.GetValue(z));
            if (!float.IsFinite(point.X) || !float.IsFinite(point.Y) || !float.IsFinite(point.Z))
                throw new CliUsageException($"point ({point.X}, {point.Y}, {point.Z}) is not finite");
            uint lbValue = CliIds.Parse(p.GetValue(landblock)!, "landblock");
            ushort lb = lbValue <= 0xFFFF ? (ushort)lbValue : (ushort)(lbValue >> 16);
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            if (opened.Graph.GetLandblock(lb) == null) throw new CliUsageException($"landblock 0x{lb:X4} is not in this world");
            var loc = CellLocator.Locate(opened.Graph, lb, point);
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new { point = Vec(point), landblock = $"0x{lb:X4}", containing = loc.Containing.Select(c => c.Id.ToString()), picked = loc.Picked?.Id.ToString() });
                return 0;
            }
            console.Out.WriteLine($"point ({F(point.X)}, {F(point.Y)}, {F(point.Z)}) in landblock 0x{lb:X4}");
            foreach (var c in loc.Containing) console.Out.WriteLine($"  contained by {c.Id} ({(c is EnvCell ? "EnvCell" : "LandCell")})");
            if (loc.Containing.Count == 0) console.Out.WriteLine("  contained by no cell (off the block and in no room)");
            console.Out.WriteLine($"retail pick: {(loc.Picked?.Id.ToString() ?? "none")}{(loc.Picked is EnvCell ? " (interior wins)" : "")}");
            return 0;
        }));
        return cmd;
    }

    internal static float[] Vec(Vector3 v) => [MathF.Round(v.X, 3), MathF.Round(v.Y, 3), MathF.Round(v.Z, 3)];

    internal static string F(float v) => v.ToString("0.###", CultureInfo.InvariantCulture);
}

/// <summary>A world folder opened for a command: its dats, its cell graph and its manifest.</summary>
internal sealed class OpenedWorld : IDisposable
{
    private OpenedWorld(string directory, DatWorldSource source, WorldManifest? manifest)
    {
        Directory = directory;
        Source = source;
        Manifest = manifest;
        Graph = new CellGraph(source);
        _assets = new(() => new Lintel.Render.DatAssetSource(source.Records));
        _meshes = new(() => new Lintel.Render.MeshCache(Graph));
    }

    private readonly Lazy<Lintel.Render.DatAssetSource> _assets;
    private readonly Lazy<Lintel.Render.MeshCache> _meshes;

    public string Directory { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }

    /// <summary>The world's materials and models, one for every frame a command renders (decoded once, charged to the graph's budget).</summary>
    public Lintel.Render.DatAssetSource Assets => _assets.Value;

    /// <summary>The world's meshes, shared by every frame a command renders.</summary>
    public Lintel.Render.MeshCache Meshes => _meshes.Value;
    public WorldManifest? Manifest { get; }

    /// <summary>Opens --world, or the sample world (building it on first use).</summary>
    public static OpenedWorld Open(string? worldDir, CliConsole console)
    {
        var dir = worldDir ?? SampleWorldCache.GetOrBuild(console);
        return new OpenedWorld(dir, DatWorldSource.Open(dir), WorldManifest.TryLoadFrom(dir));
    }

    /// <summary>A cell id, or the cell of a named place.</summary>
    public CellId ResolveCell(string text)
    {
        if (CellId.TryParse(text, out var id)) return id;
        if (Manifest?.FindPlace(text) is { } place) return place.CellId;
        throw new CliUsageException($"{CliRules.Quote(text)} is neither a cell id nor a place in the manifest{(Manifest != null ? $" (places: {CliRules.Quote(string.Join(", ", Manifest.Places.Select(x => x.Name)))})" : "")}");
    }

    public void Dispose() => Source.Dispose();
}
