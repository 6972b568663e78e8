using System.CommandLine;
using Lintel.Authoring;
using Lintel.Authoring.Import;
using Lintel.World.Cells;

namespace Lintel.Cli;

/// <summary>`lintel pvs` (stab lists: check or rewrite) and `lintel import openac` (cell dumps → a world).</summary>
internal static class PvsCommands
{
    public static Command Pvs(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var landblock = new Option<string?>("--landblock") { Description = "Only this landblock (0xA9B4, or any cell id in it)." };
        var check = new Option<bool>("--check") { Description = "Compare each EnvCell's stored stab list and seen_outside with the computed ones; exit 1 on a visibility hole." };
        var write = new Option<bool>("--write") { Description = "Replace the stored stab lists, seen_outside flags and building-portal stab lists with the computed ones (crash-safe)." };
        var json = new Option<bool>("--json") { Description = "Machine-readable JSON output." };
        var cmd = new Command("pvs", "Compute every EnvCell's stab list (potentially visible set) and seen_outside from the portal geometry.") { world, landblock, check, write, json };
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
            var blocks = new List<(Landblock Block, LandblockVisibility Seen, List<CellCheck> Checks)>();
            string cellDat;
            using (var opened = OpenedWorld.Open(p.GetValue(world), console))
            {
                cellDat = opened.Source.Cell.Path;
                var ids = opened.Source.LandblockIds().Where(id => only == null || id == only).ToList();
                if (only is ushort o && ids.Count == 0) throw new CliUsageException($"landblock 0x{o:X4} is not in this world");
                foreach (var id in ids)
                {
                    var block = opened.Graph.GetLandblock(id)!;
                    if (block.EnvCells.Count == 0) continue;
                    var seen = LandblockPvs.Solve(block);
                    blocks.Add((block, seen, StabLists.Compare(block, seen)));
                }
            }
            var checks = blocks.SelectMany(b => b.Checks).ToList();
            var warnings = blocks.SelectMany(b => b.Seen.Warnings).ToList();
            int missing = checks.Sum(c => c.Missing.Count), extra = checks.Sum(c => c.Extra.Count);
            int holes = checks.Count(c => c.HasHole);
            int changed = doWrite ? StabLists.Write(cellDat, blocks.Select(b => b.Seen)) : 0;
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    cells = checks.Count,
                    missing,
                    extra,
                    cellsWithHoles = holes,
                    looseCells = checks.Count(c => c.IsLoose),
                    written = doWrite ? changed : (int?)null,
                    warnings,
                    details = checks.Select(c => new
                    {
                        cell = c.Cell.ToString(),
                        stored = c.Stored.Select(s => s.ToString()),
                        computed = c.Computed.Select(s => s.ToString()),
                        missing = c.Missing.Select(s => s.ToString()),
                        extra = c.Extra.Select(s => s.ToString()),
                        storedSeenOutside = c.StoredSeenOutside,
                        computedSeenOutside = c.ComputedSeenOutside,
                    }),
                });
            }
            else
            {
                var o = console.Out;
                foreach (var w in warnings) o.WriteLine($"note: {w}");
                foreach (var c in checks)
                {
                    string so = c.StoredSeenOutside == c.ComputedSeenOutside ? "" : $"  seen_outside stored {c.StoredSeenOutside}, computed {c.ComputedSeenOutside}";
                    string verdict = c.HasHole ? "HOLE " : c.IsLoose ? "loose" : "ok   ";
                    o.WriteLine($"{verdict} {c.Cell}  computed {c.Computed.Count,3}, stored {c.Stored.Count,3}" +
                        (c.Missing.Count > 0 ? $"  missing {string.Join(" ", c.Missing)}" : "") +
                        (c.Extra.Count > 0 ? $"  extra {string.Join(" ", c.Extra)}" : "") + so);
                }
                o.WriteLine($"{checks.Count} cells: {holes} with visibility holes ({missing} cells missing), {checks.Count(c => c.IsLoose)} loose ({extra} cells beyond the computed sets)");
                if (doWrite) o.WriteLine($"wrote {changed} records into {cellDat}");
            }
            return doCheck && holes > 0 ? LintelCli.Failure : 0;
        }));
        return cmd;
    }

    public static Command Import(CliConsole console)
    {
        var import = new Command("import", "Make a world from other tools' dumps.");
        var dir = new Argument<string>("dir") { Description = "Folder of OpenAC cell dumps (searched recursively): 0xXXXXXXXX.json cells and *.gfxobj.json shells." };
        var output = new Option<string>("--out") { Description = "World folder to write (client_cell_1.dat, client_portal.dat, manifest.json).", Required = true };
        var json = new Option<bool>("--json") { Description = "Machine-readable JSON output." };
        var openac = new Command("openac", "Turn eriknihlen/OpenAC EnvCell dumps into a world every lintel command runs on.") { dir, output, json };
        openac.SetAction(p => LintelCli.Guard(console, () =>
        {
            var imported = OpenAcImport.FromFolder(p.GetValue(dir)!);
            var outDir = p.GetValue(output)!;
            imported.Write(outDir);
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
