using System.CommandLine;
using System.Text;
using System.Text.Json;
using Lintel.Authoring;
using Lintel.Authoring.Import;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>`lintel pvs` (stab lists: check or rewrite) and `lintel import openac` (cell dumps → a world).</summary>
internal static class PvsCommands
{
    public static Command Pvs(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var landblock = new Option<string?>("--landblock") { Description = "Only this landblock (0xA9B4, or any cell id in it)." }.Parses(text => CliIds.Parse(text, "landblock"));
        var check = new Option<bool>("--check") { Description = "Compare each EnvCell's stored stab list and seen_outside with the computed ones; exit 1 on a visibility hole." };
        var write = new Option<bool>("--write") { Description = "Replace the stored stab lists, seen_outside flags and building-portal stab lists with the computed ones (crash-safe)." };
        var json = new Option<bool>("--json") { Description = "Machine-readable JSON output." };
        var wait = CliRules.WaitOption();
        var cmd = new Command("pvs", "Compute every EnvCell's stab list (potentially visible set) and seen_outside from the portal geometry.") { world, landblock, check, write, json, wait };
        cmd.Conflicts(check, "--check compares and changes nothing; --write replaces", write);
        cmd.WithExamples("lintel pvs --check", "lintel pvs --world ./world --landblock 0xA9B4 --write");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            bool doCheck = p.GetValue(check), doWrite = p.GetValue(write);
            if (doCheck == doWrite) throw new CliUsageException("give exactly one of --check and --write");
            ushort? only = null;
            if (p.GetValue(landblock) is { } lbText)
            {
                uint v = CliIds.Parse(lbText, "landblock");
                only = v <= 0xFFFF ? (ushort)v : (ushort)(v >> 16);
            }
            // Streams: landblocks are solved in parallel batches and reported in id order; nothing is kept but the
            // running totals (and, for --write, the computed lists), so a retail-size world fits the graph's budget.
            var opened = OpenedWorld.Open(p.GetValue(world), console);
            string cellDat = opened.Source.Cell.Path;
            var ids = opened.Source.LandblockIds().Where(id => only == null || id == only).ToList();
            if (only is ushort o && ids.Count == 0)
            {
                opened.Dispose();
                throw new CliUsageException($"landblock 0x{o:X4} is not in this world");
            }
            // Only landblocks whose dat holds EnvCells have stab lists (a building's cells are its landblock's): the
            // others, most of a retail world, are not loaded at all.
            ids = [.. ids.Where(id => HasEnvCells(opened.Source.Cell, id))];
            var toWrite = doWrite ? new List<LandblockVisibility>() : null;
            var tally = new PvsTally();
            var report = p.GetValue(json) ? new PvsJson(console.Out) : null;
            var clock = System.Diagnostics.Stopwatch.StartNew();
            try
            {
                // The rows go to stdout: a bar on the terminal only when they go to a file.
                CliProgress.Run(console, Console.IsOutputRedirected, $"solving {ids.Count:N0} landblocks", progress =>
                {
                    foreach (var (seen, checks) in Solved(opened, ids, progress))
                    {
                        toWrite?.Add(seen);
                        tally.Add(seen, checks);
                        if (report != null)
                        {
                            report.Add(checks);
                            continue;
                        }
                        foreach (var w in seen.Warnings) console.Out.WriteLine($"note: {w}");
                        foreach (var c in checks) console.Out.WriteLine(Line(c));
                    }
                    return 0;
                });
            }
            finally
            {
                opened.Dispose(); // the dat is rewritten below: close it first
            }
            int changed = toWrite != null ? StabLists.Write(cellDat, toWrite, DatCommands.SourceDateEpoch(), CliRules.Wait(p, wait)) : 0;
            int holes = tally.Holes;
            double seconds = Math.Round(clock.Elapsed.TotalSeconds, 3);
            if (report != null) report.End(tally, doWrite ? changed : null, seconds);
            else
            {
                console.Out.WriteLine($"{tally.Cells} cells in {ids.Count} landblock{(ids.Count == 1 ? "" : "s")}: {holes} with visibility holes ({tally.Missing} cells missing), {tally.Loose} loose ({tally.Extra} cells beyond the computed sets), in {seconds:F1} s");
                if (doWrite) console.Out.WriteLine($"wrote {changed} records into {cellDat}");
            }
            return doCheck && holes > 0 ? LintelCli.Failure : 0;
        }));
        return cmd;
    }

    /// <summary>Each landblock, solved and compared, in id order; batches run in parallel (the graph is thread-safe).</summary>
    private static IEnumerable<(LandblockVisibility Seen, List<CellCheck> Checks)> Solved(OpenedWorld opened, List<ushort> ids, IProgress<(int, int)>? progress)
    {
        const int Batch = 32;
        var results = new (LandblockVisibility Seen, List<CellCheck> Checks)?[Batch];
        for (int start = 0; start < ids.Count; start += Batch)
        {
            int n = Math.Min(Batch, ids.Count - start);
            Parallel.For(0, n, i =>
            {
                var block = opened.Graph.GetLandblock(ids[start + i])!;
                if (block.EnvCells.Count == 0)
                {
                    results[i] = null;
                    return;
                }
                var seen = LandblockPvs.Solve(block);
                results[i] = (seen, StabLists.Compare(block, seen));
            });
            for (int i = 0; i < n; i++)
                if (results[i] is { } r) yield return r;
            progress?.Report((start + n, ids.Count));
        }
    }

    private static bool HasEnvCells(Lintel.Dat.Container.DatFile cell, ushort landblock)
    {
        uint block = (uint)landblock << 16;
        using var e = cell.Entries(block | CellId.FirstEnvCell, block | CellId.LastEnvCell).GetEnumerator();
        return e.MoveNext();
    }

    private static string Line(CellCheck c)
    {
        string so = c.StoredSeenOutside == c.ComputedSeenOutside ? "" : $"  seen_outside stored {c.StoredSeenOutside}, computed {c.ComputedSeenOutside}";
        string verdict = c.HasHole ? "HOLE " : c.IsLoose ? "loose" : "ok   ";
        return $"{verdict} {c.Cell}  computed {c.Computed.Count,3}, stored {c.Stored.Count,3}" +
            (c.Missing.Count > 0 ? $"  missing {string.Join(" ", c.Missing)}" : "") +
            (c.Extra.Count > 0 ? $"  extra {string.Join(" ", c.Extra)}" : "") + so;
    }

    /// <summary>The running totals of a check.</summary>
    private sealed class PvsTally
    {
        public int Cells, Missing, Extra, Holes, Loose;
        public List<string> Warnings { get; } = [];

        public void Add(LandblockVisibility seen, List<CellCheck> checks)
        {
            Warnings.AddRange(seen.Warnings);
            foreach (var c in checks)
            {
                Cells++;
                Missing += c.Missing.Count;
                Extra += c.Extra.Count;
                if (c.HasHole) Holes++;
                if (c.IsLoose) Loose++;
            }
        }
    }

    /// <summary>The --json document, written as the details come (the totals follow them).</summary>
    private sealed class PvsJson
    {
        private readonly TextWriter _out;
        private readonly MemoryStream _buffer = new();
        private readonly Utf8JsonWriter _w;

        public PvsJson(TextWriter output)
        {
            _out = output;
            _w = new Utf8JsonWriter(_buffer, new JsonWriterOptions { Indented = true, Encoder = CliJson.Options.Encoder });
            _w.WriteStartObject();
            _w.WriteStartArray("details");
        }

        public void Add(List<CellCheck> checks)
        {
            foreach (var c in checks)
            {
                _w.WriteStartObject();
                _w.WriteString("cell", c.Cell.ToString());
                Ids("stored", c.Stored);
                Ids("computed", c.Computed);
                Ids("missing", c.Missing);
                Ids("extra", c.Extra);
                _w.WriteBoolean("storedSeenOutside", c.StoredSeenOutside);
                _w.WriteBoolean("computedSeenOutside", c.ComputedSeenOutside);
                _w.WriteEndObject();
            }
            Flush();
        }

        public void End(PvsTally t, int? written, double seconds)
        {
            _w.WriteEndArray();
            _w.WriteNumber("cells", t.Cells);
            _w.WriteNumber("missing", t.Missing);
            _w.WriteNumber("extra", t.Extra);
            _w.WriteNumber("cellsWithHoles", t.Holes);
            _w.WriteNumber("looseCells", t.Loose);
            _w.WriteNumber("seconds", seconds);
            if (written is int n) _w.WriteNumber("written", n);
            else _w.WriteNull("written");
            _w.WriteStartArray("warnings");
            foreach (var warning in t.Warnings) _w.WriteStringValue(warning);
            _w.WriteEndArray();
            _w.WriteEndObject();
            Flush();
            _out.WriteLine();
        }

        private void Ids(string name, IReadOnlyList<CellId> ids)
        {
            _w.WriteStartArray(name);
            foreach (var id in ids) _w.WriteStringValue(id.ToString());
            _w.WriteEndArray();
        }

        private void Flush()
        {
            _w.Flush();
            _out.Write(Encoding.UTF8.GetString(_buffer.GetBuffer(), 0, (int)_buffer.Length));
            _buffer.SetLength(0);
        }
    }

    public static Command Import(CliConsole console)
    {
        var import = new Command("import", "Make a world from other tools' dumps.");
        import.WithExamples("lintel import openac tests/fixtures/openac-holtburg --out ./holtburg");
        var dirs = new Argument<string[]>("dir") { Description = "Folders of OpenAC cell dumps, imported together (each searched recursively): 0xXXXXXXXX.json cells and *.gfxobj.json shells.", Arity = ArgumentArity.OneOrMore };
        dirs.Parses(text => CliRules.CheckPath(text, dirs.Name));
        var output = new Option<string>("--out") { Description = "World folder to write (client_cell_1.dat, client_portal.dat, manifest.json).", Required = true }.IsPath();
        var region = new Option<string?>("--region") { Description = "A world whose Region to use (with its scene tables, textures and height table, and every record they name). Default: the sample world's Region shape." }.IsPath();
        var json = new Option<bool>("--json") { Description = "Machine-readable JSON output." };
        var wait = CliRules.WaitOption();
        var openac = new Command("openac", "Turn eriknihlen/OpenAC EnvCell dumps into a world every lintel command runs on: every building of every landblock.") { dirs, output, region, json, wait };
        openac.WithExamples("lintel import openac tests/fixtures/openac-holtburg --out ./holtburg", "lintel import openac ./dumps/a ./dumps/b --out ./imported --region ./world --json");
        openac.SetAction(p => LintelCli.Guard(console, () =>
        {
            // Several folders, so a stray word would be read as one: each must be a folder that exists (a usage error, exit
            // 2; checked when run, not when parsed, so that help's examples parse wherever they are read).
            foreach (var d in p.GetValue(dirs)!)
                if (!Directory.Exists(d)) throw new CliUsageException($"{dirs.Name} {CliRules.Quote(d)}: no such folder");
            var options = new OpenAcImportOptions();
            if (p.GetValue(region) is string regionWorld)
            {
                using var source = Lintel.World.Sources.DatWorldSource.Open(regionWorld);
                if (!source.Portal.Contains(Lintel.Dat.Records.Region.DefaultId))
                    throw new CliUsageException($"--region {regionWorld}: its client_portal.dat holds no Region 0x{Lintel.Dat.Records.Region.DefaultId:X8}");
                options = options with { Region = Lintel.Authoring.DatClosure.Of(source.Portal, Lintel.Dat.Records.Region.DefaultId) };
            }
            var imported = OpenAcImport.FromFolders(p.GetValue(dirs)!, options);
            var outDir = p.GetValue(output)!;
            imported.Write(outDir, CliRules.Wait(p, wait));
            var cells = imported.CellRecords.OfType<Lintel.Dat.Records.EnvCell>().ToList();
            var buildings = imported.CellRecords.OfType<Lintel.Dat.Records.LandBlockInfo>().SelectMany(i => i.Buildings).ToList();
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    world = outDir,
                    envCells = cells.Count,
                    buildings = buildings.Count,
                    buildingPortals = buildings.Sum(b => b.Portals.Count),
                    places = imported.Manifest.Places.Select(x => x.Name),
                    views = imported.Manifest.Views.Select(v => v.Name),
                    notes = imported.Notes,
                });
                return 0;
            }
            var o = console.Out;
            foreach (var n in imported.Notes) o.WriteLine($"note: {n}");
            o.WriteLine($"wrote {outDir}: {cells.Count} EnvCells, {buildings.Count} building(s) with {buildings.Sum(b => b.Portals.Count)} door(s), {imported.Manifest.Places.Count} places ({string.Join(", ", imported.Manifest.Places.Select(x => x.Name))})");
            return 0;
        }));
        import.Subcommands.Add(openac);
        return import;
    }
}
