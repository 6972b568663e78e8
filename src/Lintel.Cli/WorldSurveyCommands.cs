using System.CommandLine;
using System.Text;
using System.Text.Json;
using Lintel.Tools.Survey;

namespace Lintel.Cli;

/// <summary>`lintel world info` and `lintel world census`: whole-world reports that visit each landblock once, streaming, on every core.</summary>
internal static class WorldSurveyCommands
{
    public static Command Info(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var json = WorldCommands.JsonOption();
        var cmd = new Command("info", "Landblocks, cells, buildings and named places of a world (streams: one line per landblock as it is read).") { world, json };
        cmd.WithExamples("lintel world info", "lintel world info --world ./world --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            bool bar = Console.IsOutputRedirected; // the rows go to a file: show progress on the terminal instead
            int total = bar ? opened.Source.LandblockIds().Count() : 0;
            return CliProgress.Run(console, bar, $"reading {total:N0} landblocks", progress =>
            {
                if (p.GetValue(json)) WriteJson(console.Out, opened, progress, total);
                else WriteText(console.Out, opened, progress, total);
                return 0;
            });
        }));
        return cmd;
    }

    private static void WriteText(TextWriter o, OpenedWorld opened, IProgress<(int, int)>? progress, int total)
    {
        o.WriteLine($"world {opened.Directory}");
        long blocks = 0, cells = 0, buildings = 0;
        foreach (var r in LandblockSurvey.Stream(opened.Source))
        {
            o.WriteLine($"  0x{r.Id:X4}  {r.EnvCells,5} EnvCells ({r.SeenOutsideCells} see outside{(r.FarCells > 0 ? $", {r.FarCells} outside the block's square" : "")})  {r.Buildings} buildings{(r.AllHeightsZero ? "  terrain all zero" + (r.IsDungeon ? " (dungeon)" : "") : "")}{Damage(r)}");
            blocks++;
            cells += r.EnvCells;
            buildings += r.Buildings;
            if ((blocks & 255) == 0) progress?.Report(((int)blocks, total));
        }
        o.WriteLine($"{blocks:N0} landblocks, {cells:N0} EnvCells, {buildings:N0} buildings");
        if (opened.Manifest is { } m)
        {
            o.WriteLine($"{m.Places.Count} places:");
            foreach (var place in m.Places) o.WriteLine($"  {place.Name,-28} {place.CellId}  ({WorldCommands.F(place.Point.X)}, {WorldCommands.F(place.Point.Y)}, {WorldCommands.F(place.Point.Z)}){(place.Description != null ? "  " + place.Description : "")}");
            o.WriteLine($"{m.Views.Count} views: {string.Join(", ", m.Views.Select(v => v.Name))}");
        }
    }

    private static string Damage(LandblockSurvey r) =>
        r.MissingCells + r.UnreadableRecords == 0 ? "" : $"  ({r.MissingCells} listed EnvCells missing, {r.UnreadableRecords} records unreadable)";

    /// <summary>The same document as before streaming, written a batch at a time so memory stays bounded.</summary>
    private static void WriteJson(TextWriter o, OpenedWorld opened, IProgress<(int, int)>? progress, int total)
    {
        var buffer = new MemoryStream();
        using var w = new Utf8JsonWriter(buffer, new JsonWriterOptions { Indented = true, Encoder = CliJson.Options.Encoder });
        void Flush()
        {
            w.Flush();
            o.Write(Encoding.UTF8.GetString(buffer.GetBuffer(), 0, (int)buffer.Length));
            buffer.SetLength(0);
        }
        w.WriteStartObject();
        w.WriteString("world", opened.Directory);
        w.WriteStartArray("landblocks");
        long blocks = 0, cells = 0, buildings = 0;
        foreach (var r in LandblockSurvey.Stream(opened.Source))
        {
            w.WriteStartObject();
            w.WriteString("landblock", $"0x{r.Id:X4}");
            w.WriteNumber("envCells", r.EnvCells);
            w.WriteNumber("buildings", r.Buildings);
            w.WriteBoolean("allHeightsZero", r.AllHeightsZero);
            w.WriteBoolean("dungeon", r.IsDungeon);
            w.WriteNumber("seenOutsideCells", r.SeenOutsideCells);
            w.WriteNumber("farCells", r.FarCells);
            w.WriteNumber("missingCells", r.MissingCells);
            w.WriteNumber("unreadableRecords", r.UnreadableRecords);
            w.WriteEndObject();
            blocks++;
            cells += r.EnvCells;
            buildings += r.Buildings;
            if ((blocks & 255) == 0)
            {
                Flush();
                progress?.Report(((int)blocks, total));
            }
        }
        w.WriteEndArray();
        w.WriteNumber("envCells", cells);
        w.WriteNumber("buildings", buildings);
        w.WritePropertyName("places");
        JsonSerializer.Serialize(w, opened.Manifest?.Places.Select(x => new { name = x.Name, cell = x.CellId.ToString(), position = new[] { x.Point.X, x.Point.Y, x.Point.Z }, description = x.Description }), CliJson.Options);
        w.WritePropertyName("views");
        JsonSerializer.Serialize(w, opened.Manifest?.Views.Select(v => v.Name), CliJson.Options);
        w.WriteEndObject();
        Flush();
        o.WriteLine();
    }

    public static Command Census(CliConsole console)
    {
        var world = WorldCommands.WorldOption();
        var json = WorldCommands.JsonOption();
        var cmd = new Command("census", "Count a whole world: landblocks, land and EnvCells, buildings, portals, exits, stab-list sizes, seen_outside, dungeons, "
            + "cells outside their block's square, BSP depths and node counts, record types and bytes. Each landblock is read once, in parallel, in bounded memory.") { world, json };
        cmd.WithExamples("lintel world census", "lintel world census --world ./synth --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            var report = CliProgress.Run(console, true, "census", progress => WorldCensus.Take(opened.Source, progress));
            if (p.GetValue(json)) CliJson.Write(console.Out, new { world = opened.Directory, seconds = Math.Round(report.Elapsed.TotalSeconds, 3), census = report });
            else WriteCensus(console.Out, opened.Directory, report);
            return 0;
        }));
        return cmd;
    }

    private static void WriteCensus(TextWriter o, string directory, WorldCensusReport r)
    {
        o.WriteLine($"world {directory}  (census in {r.Elapsed.TotalSeconds:F1} s)");
        o.WriteLine($"landblocks     {r.Landblocks:N0} ({r.LandblocksWithInfo:N0} with a LandBlockInfo), {r.LandCells:N0} land cells");
        o.WriteLine($"EnvCells       {r.EnvCells:N0} in {r.LandblocksWithEnvCells:N0} landblocks (mean {r.CellsPerLandblock.Mean:F1}, max {r.CellsPerLandblock.Max:N0} per landblock)"
            + (r.MissingCells + r.UnreadableRecords > 0 ? $"; {r.MissingCells:N0} listed but missing, {r.UnreadableRecords:N0} records unreadable" : ""));
        o.WriteLine($"buildings      {r.Buildings:N0} on {r.LandblocksWithBuildings:N0} landblocks, {r.BuildingPortals:N0} building portals");
        o.WriteLine($"objects        {r.OutdoorObjects:N0} outdoor, {r.CellObjects:N0} in EnvCells");
        o.WriteLine($"portals        {r.Portals:N0} EnvCell portals, {r.ExitPortals:N0} of them exits to the outside");
        o.WriteLine($"seen_outside   {r.SeenOutsideCells:N0} EnvCells ({r.SeenOutsideShare:P1})");
        o.WriteLine($"dungeons       {r.Dungeons:N0} ({r.DungeonCells:N0} EnvCells, largest {r.LargestDungeon:N0}); {r.FarCells:N0} EnvCells outside their block's square");
        o.WriteLine($"Environments   {r.EnvironmentsUsed:N0} used by EnvCells");
        o.WriteLine($"stab lists     mean {r.StabListSizes.Mean:F1}, max {r.StabListSizes.Max:N0}: {Histogram(r.StabListSizes)}");
        foreach (var b in r.Bsps.Where(b => b.Trees > 0))
            o.WriteLine($"BSP {b.Kind,-21} {b.Trees,8:N0} trees, nodes mean {b.Nodes.Mean:F1} max {b.Nodes.Max:N0} (total {b.Nodes.Total:N0}), depth mean {b.Depth.Mean:F1} max {b.Depth.Max}");
        o.WriteLine("records");
        foreach (var t in r.RecordTypes)
            o.WriteLine($"  {t.Dat,-6} {t.Type,-18} {t.Count,10:N0}  {t.Bytes,15:N0} B");
    }

    private static string Histogram(Distribution d) =>
        string.Join("  ", d.Buckets.Select((n, k) => (n, k)).Where(x => x.n > 0).Select(x => $"{Distribution.BucketLabel(x.k)}: {x.n:N0}"));
}
