using System.CommandLine;
using Lintel.Render;

namespace Lintel.Cli;

/// <summary>`lintel export gltf`: part of a world as one binary glTF file with its textures and the cell graph in each node's extras.</summary>
internal static class ExportCommands
{
    public static Command Create(CliConsole console)
    {
        var export = new Command("export", "Write part of a world in another format.");
        export.WithExamples("lintel export gltf --landblock 0xA9B4 --out a9b4.glb");
        var world = WorldCommands.WorldOption();
        var landblock = new Option<string?>("--landblock") { Description = "A landblock 0xXXYY: terrain, shells, outdoor statics and every EnvCell." }.Parses(text => Landblock(text));
        var cell = new Option<string?>("--cell") { Description = "One EnvCell (id or place) and its statics." };
        var building = new Option<string?>("--building") { Description = "A building as LANDBLOCK:INDEX (e.g. 0xA9B4:0, see `lintel world info`): its shell and interior." }.Parses(text => Building(text));
        var output = new Option<string>("--out") { Description = "The .glb file to write.", Required = true }.IsPath();
        var gltf = new Command("gltf", "Binary glTF 2.0 (.glb): one node per cell with its portals, stab list and seen_outside in extras; textures embedded.") { world, landblock, cell, building, output };
        gltf.Conflicts(landblock, "the export is one landblock, one cell or one building", cell, building);
        gltf.Conflicts(cell, "the export is one landblock, one cell or one building", building);
        gltf.WithExamples("lintel export gltf --landblock 0xA9B4 --out a9b4.glb", "lintel export gltf --cell cottage.cellar --out cellar.glb", "lintel export gltf --building 0xA9B4:0 --world ./world --out cottage.glb");
        gltf.SetAction(p => LintelCli.Guard(console, () =>
        {
            var given = new[] { p.GetValue(landblock), p.GetValue(cell), p.GetValue(building) }.Count(x => x != null);
            if (given != 1) throw new CliUsageException("give exactly one of --landblock LB, --cell ID or --building LB:INDEX");
            using var opened = OpenedWorld.Open(p.GetValue(world), console);
            GltfScope scope;
            if (p.GetValue(landblock) is string lbText) scope = new GltfScope.WholeLandblock(Landblock(lbText));
            else if (p.GetValue(cell) is string cellText)
            {
                var id = opened.ResolveCell(cellText);
                if (!id.IsEnvCell) throw new CliUsageException($"--cell {id} is not an EnvCell (export its landblock with --landblock)");
                scope = new GltfScope.OneCell(id);
            }
            else
            {
                var (lb, index) = Building(p.GetValue(building)!);
                scope = new GltfScope.OneBuilding(lb, index);
            }
            var path = p.GetValue(output)!;
            var full = Path.GetFullPath(path);
            var temp = Path.Combine(Path.GetDirectoryName(full)!, $".{Path.GetFileName(full)}.{Guid.NewGuid():N}.tmp");
            try
            {
                using (var stream = File.Create(temp))
                {
                    try
                    {
                        GltfExporter.Write(opened.Graph, opened.Assets, scope, stream);
                    }
                    catch (ArgumentException e)
                    {
                        throw new CliUsageException(e.Message.Split(" (Parameter")[0]);
                    }
                    stream.Flush(true);
                }
                File.Move(temp, full, overwrite: true); // written beside, then renamed: an existing file is never half overwritten
            }
            finally
            {
                if (File.Exists(temp)) File.Delete(temp);
            }
            console.Out.WriteLine($"wrote {path} ({new FileInfo(full).Length:N0} bytes)");
            return 0;
        }));
        export.Subcommands.Add(gltf);
        return export;
    }

    private static (ushort Landblock, int Index) Building(string text)
    {
        int colon = text.IndexOf(':');
        if (colon < 0 || !int.TryParse(text[(colon + 1)..], System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out int index) || index > 0xFFFF)
            throw new CliUsageException($"--building {CliRules.Quote(text)}: use LANDBLOCK:INDEX, e.g. 0xA9B4:0");
        return (Landblock(text[..colon]), index);
    }

    private static ushort Landblock(string text)
    {
        uint v = CliIds.Parse(text, "landblock");
        ushort lb = v <= 0xFFFF ? (ushort)v : (ushort)(v >> 16);
        if ((lb >> 8) > 0xFE || (lb & 0xFF) > 0xFE) throw new CliUsageException($"{CliRules.Quote(text)} is not a landblock (0xXXYY, each part 0x00–0xFE)");
        return lb;
    }
}
