using System.CommandLine;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Textures;
using StbImageWriteSharp;

namespace Lintel.Cli;

/// <summary>`lintel dat …`: look inside any dat file, retail or Lintel-written.</summary>
internal static class DatCommands
{
    public static Command Create(CliConsole console)
    {
        var dat = new Command("dat", "Inspect and check .dat files (client_cell_1.dat, client_portal.dat, client_highres.dat).");
        dat.WithExamples("lintel dat info client_cell_1.dat", "lintel dat verify client_portal.dat");
        dat.Subcommands.Add(Info(console));
        dat.Subcommands.Add(List(console));
        dat.Subcommands.Add(Show(console));
        dat.Subcommands.Add(Verify(console));
        dat.Subcommands.Add(Texture(console));
        dat.Subcommands.Add(Put(console));
        dat.Subcommands.Add(Remove(console));
        return dat;
    }

    private static Argument<string> FileArgument() => new Argument<string>("file") { Description = "Path of the .dat file." }.IsPath();

    private static Argument<string> IdArgument(string description) =>
        new Argument<string>("id") { Description = description }.Parses(text => CliIds.Parse(text));

    private static Option<bool> JsonOption() => new("--json") { Description = "Machine-readable JSON output." };

    private static DatFile OpenDat(string path) => DatFile.Open(ExistingDat(path));

    private static string ExistingDat(string path) =>
        File.Exists(path) ? path : throw new FileNotFoundException($"{CliRules.Quote(path)}: no such file");

    private static Command Info(CliConsole console)
    {
        var file = FileArgument();
        var json = JsonOption();
        var cmd = new Command("info", "Header, kind, block size, entry count and iteration.") { file, json };
        cmd.WithExamples("lintel dat info client_cell_1.dat", "lintel dat info client_portal.dat --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var d = OpenDat(p.GetValue(file)!);
            var h = d.Header;
            DatIteration? iteration = d.Contains(DatIteration.RecordId) ? d.ReadRecord<DatIteration>(DatIteration.RecordId) : null;
            var info = new
            {
                file = d.Path,
                kind = d.Kind.ToString(),
                blockSize = d.BlockSize,
                fileSize = d.Length,
                headerFileSize = h.FileSize,
                entries = d.Count,
                iteration = iteration?.Current,
                iterationComplete = iteration?.IsComplete,
                subset = h.SubSet,
                engineVersion = h.EngineVersion,
                gameVersion = h.GameVersion,
                minorVersion = h.MinorVersion,
                rootOffset = h.RootOffset,
                freeBlocks = h.FreeCount,
            };
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, info);
                return 0;
            }
            var o = console.Out;
            o.WriteLine($"file         {info.file}");
            o.WriteLine($"kind         {info.kind} (dataset type {(uint)d.Kind}, subset {h.SubSet})");
            o.WriteLine($"block size   {info.blockSize} bytes ({d.BlockSize - 4} payload bytes per block)");
            o.WriteLine($"file size    {info.fileSize:N0} bytes{(h.FileSize != d.Length ? $" (header says {h.FileSize:N0})" : "")}");
            o.WriteLine($"entries      {info.entries:N0}");
            o.WriteLine($"iteration    {(iteration == null ? "(no 0xFFFF0001 record)" : $"{iteration.Current}{(iteration.IsComplete ? "" : " (incomplete)")}")}");
            o.WriteLine($"versions     engine {h.EngineVersion}, game {h.GameVersion}, minor {h.MinorVersion}");
            o.WriteLine($"root node    0x{h.RootOffset:X}");
            return 0;
        }));
        return cmd;
    }

    private static Command List(CliConsole console)
    {
        var file = FileArgument();
        var json = JsonOption();
        var type = new Option<string?>("--type") { Description = "Only records of this type (e.g. EnvCell, GfxObj, Setup) or with this id prefix (e.g. 0x0D)." };
        var range = new Option<string?>("--range") { Description = "Only ids in A-B (inclusive, hex or decimal)." }.Parses(text => CliIds.ParseRange(text));
        var cmd = new Command("ls", "List entries in id order.") { file, type, range, json };
        cmd.WithExamples("lintel dat ls client_cell_1.dat --type EnvCell", "lintel dat ls client_portal.dat --range 0x0D000000-0x0D0000FF --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var d = OpenDat(p.GetValue(file)!);
            var (min, max) = p.GetValue(range) is string r ? CliIds.ParseRange(r) : (0u, uint.MaxValue);
            Func<uint, bool> keep = _ => true;
            if (p.GetValue(type) is string t)
            {
                if (t.StartsWith("0x", StringComparison.OrdinalIgnoreCase) && t.Length <= 4)
                {
                    uint prefix = CliIds.Parse(t, "type prefix");
                    keep = id => id >> 24 == prefix;
                }
                else if (DatRecordTypes.TryParseName(t, out var rt)) keep = id => DatRecordTypes.Classify(d.Kind, id) == rt;
                else throw new CliUsageException($"unknown record type '{t}': use one of {string.Join(", ", Enum.GetNames<DatRecordType>())} or an id prefix like 0x0D");
            }
            var rows = d.Entries(min, max).Where(e => keep(e.Id));
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, rows.Select(e => new
                {
                    id = CliIds.Hex(e.Id),
                    type = DatRecordTypes.Classify(d.Kind, e.Id).ToString(),
                    size = e.Size,
                    compressed = e.IsCompressed,
                    iteration = e.Iteration,
                    date = e.Date,
                }).ToList());
                return 0;
            }
            int n = 0;
            foreach (var e in rows)
            {
                console.Out.WriteLine($"{CliIds.Hex(e.Id)}  {DatRecordTypes.Classify(d.Kind, e.Id),-18} {e.Size,9:N0} B{(e.IsCompressed ? "  zlib" : "")}  it {e.Iteration}");
                n++;
            }
            console.Error.WriteLine($"{n:N0} entries");
            return 0;
        }));
        return cmd;
    }

    private static Command Show(CliConsole console)
    {
        var file = FileArgument();
        var id = IdArgument("Entry id, hex (0x0D00012A) or decimal.");
        var cmd = new Command("show", "Print one record as JSON (typed when Lintel knows the type, else its entry and the first bytes).") { file, id };
        cmd.WithExamples("lintel dat show client_cell_1.dat 0xA9B40100", "lintel dat show client_portal.dat 0x02000001");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var d = OpenDat(p.GetValue(file)!);
            uint key = CliIds.Parse(p.GetValue(id)!);
            var entry = d.GetEntry(key);
            var type = DatRecordTypes.Classify(d.Kind, key);
            var record = DatRecordTypes.Read(d, key);
            object shown = record != null
                ? new { id = CliIds.Hex(key), type = type.ToString(), size = entry.Size, record = (object)record }
                : new
                {
                    id = CliIds.Hex(key),
                    type = type.ToString(),
                    size = entry.Size,
                    note = "no typed reader for this record type; showing the first bytes",
                    head = Convert.ToHexString(d.ReadBytes(entry).AsSpan(0, (int)Math.Min(256, entry.Size))),
                };
            CliJson.Write(console.Out, shown);
            return 0;
        }));
        return cmd;
    }

    private static Command Verify(CliConsole console)
    {
        var file = FileArgument();
        var json = JsonOption();
        var cmd = new Command("verify", "Walk the directory and every block chain, parse every known record, report each problem with id and byte offset. Exit 0 only when clean.") { file, json };
        cmd.WithExamples("lintel dat verify client_cell_1.dat", "lintel dat verify client_portal.dat --json");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var d = OpenDat(p.GetValue(file)!);
            bool interactive = !p.GetValue(json) && d.Length > 32 << 20;
            var report = CliProgress.Run(console, interactive, $"verifying {Path.GetFileName(d.Path)}", progress => DatVerifier.Verify(d, progress));
            if (p.GetValue(json))
            {
                CliJson.Write(console.Out, new
                {
                    file = report.File,
                    clean = report.IsClean,
                    entries = report.Entries,
                    typedRecords = report.TypedRecords,
                    rawRecords = report.RawRecords,
                    problems = report.Problems.Select(x => new { id = x.Id is uint i ? CliIds.Hex(i) : null, fileOffset = x.FileOffset, message = x.Message }),
                    warnings = report.Warnings.Select(x => new { id = x.Id is uint i ? CliIds.Hex(i) : null, fileOffset = x.FileOffset, message = x.Message }),
                });
            }
            else
            {
                foreach (var problem in report.Problems) console.Out.WriteLine(problem);
                foreach (var warning in report.Warnings) console.Out.WriteLine($"warning: {warning}");
                console.Out.WriteLine(report.IsClean
                    ? $"{report.File}: OK — {report.Entries:N0} entries, {report.TypedRecords:N0} parsed as typed records, {report.RawRecords:N0} kept raw{(report.Warnings.Count > 0 ? $" ({report.Warnings.Count} warnings)" : "")}"
                    : $"{report.File}: {report.Problems.Count} problem(s) in {report.Entries:N0} entries");
            }
            return report.IsClean ? 0 : LintelCli.Failure;
        }));
        return cmd;
    }

    private static Command Texture(CliConsole console)
    {
        var file = FileArgument();
        var id = IdArgument("A RenderSurface (0x06…), SurfaceTexture (0x05…) or Surface (0x08…) id.");
        var output = new Option<string>("--out") { Description = "PNG file to write.", Required = true }.IsPath();
        var paletteDat = new Option<string?>("--palette-dat") { Description = "Dat holding the palettes (default: the same file; use client_portal.dat for client_highres.dat textures)." };
        var cmd = new Command("texture", "Decode a texture to PNG.") { file, id, output, paletteDat };
        cmd.WithExamples("lintel dat texture client_portal.dat 0x06000100 --out texture.png", "lintel dat texture client_highres.dat 0x06000100 --out hi.png --palette-dat client_portal.dat");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            using var d = OpenDat(p.GetValue(file)!);
            using var palettes = p.GetValue(paletteDat) is string pd ? OpenDat(pd) : null;
            uint key = CliIds.Parse(p.GetValue(id)!);
            var image = DecodeTexture(d, palettes ?? d, key);
            var outPath = p.GetValue(output)!;
            WritePng(outPath, image);
            console.Out.WriteLine($"wrote {outPath} ({image.Width}×{image.Height})");
            return 0;
        }));
        return cmd;
    }

    private static Command Put(CliConsole console)
    {
        var file = FileArgument();
        var id = IdArgument("Entry id, hex or decimal.");
        var from = new Option<string>("--from") { Description = "File whose bytes become the entry's payload.", Required = true }.IsPath();
        var compress = new Option<bool>("--compress") { Description = "Store zlib-compressed (not understood by the retail client)." };
        var wait = CliRules.WaitOption();
        var cmd = new Command("put", "Insert or replace one entry. The dat is rewritten beside itself and renamed into place, so an interruption never damages it; one writer at a time (others wait up to --wait seconds).") { file, id, from, compress, wait };
        cmd.WithExamples("lintel dat put client_cell_1.dat 0xA9B40100 --from cell.bin", "lintel dat put client_portal.dat 0x0D000001 --from env.bin --wait 30");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            uint key = CliIds.Parse(p.GetValue(id)!);
            var payload = File.ReadAllBytes(p.GetValue(from)!);
            using var editor = DatEditor.Open(ExistingDat(p.GetValue(file)!), CliRules.Wait(p, wait));
            editor.FixedDate = SourceDateEpoch();
            bool existed = editor.Contains(key);
            editor.Put(key, payload, p.GetValue(compress));
            editor.Commit();
            console.Out.WriteLine($"{(existed ? "replaced" : "inserted")} {CliIds.Hex(key)} ({payload.Length:N0} bytes)");
            return 0;
        }));
        return cmd;
    }

    private static Command Remove(CliConsole console)
    {
        var file = FileArgument();
        var id = IdArgument("Entry id, hex or decimal.");
        var wait = CliRules.WaitOption();
        var cmd = new Command("rm", "Delete one entry (crash-safe and one writer at a time, like put).") { file, id, wait };
        cmd.WithExamples("lintel dat rm client_cell_1.dat 0xA9B40100", "lintel dat rm client_portal.dat 0x0D000001 --wait 30");
        cmd.SetAction(p => LintelCli.Guard(console, () =>
        {
            uint key = CliIds.Parse(p.GetValue(id)!);
            using var editor = DatEditor.Open(ExistingDat(p.GetValue(file)!), CliRules.Wait(p, wait));
            if (!editor.Delete(key)) throw new DatEntryNotFoundException(editor.Path, key);
            editor.Commit();
            console.Out.WriteLine($"deleted {CliIds.Hex(key)}");
            return 0;
        }));
        return cmd;
    }

    /// <summary>
    /// The entry date to stamp: $SOURCE_DATE_EPOCH (the reproducible-builds convention: seconds since 1970) when set,
    /// so the same edit gives the same bytes; else null (now).
    /// </summary>
    internal static uint? SourceDateEpoch() =>
        uint.TryParse(Environment.GetEnvironmentVariable("SOURCE_DATE_EPOCH"), out var seconds) ? seconds : null;

    /// <summary>Follows Surface → SurfaceTexture → RenderSurface (+ palette) and decodes, applying the clip-map rule for clip-map surfaces.</summary>
    internal static RgbaImage DecodeTexture(DatFile dat, DatFile paletteDat, uint id)
    {
        Surface? surface = null;
        if (id >> 24 == 0x08)
        {
            surface = dat.ReadRecord<Surface>(id);
            if (!surface.HasTexture) throw new CliUsageException($"surface {CliIds.Hex(id)} is a solid colour (0x{surface.Color.Value:X8}), not a texture");
            id = surface.OrigTextureId;
        }
        if (id >> 24 == 0x05 || id >> 24 == 0x15)
        {
            var st = dat.ReadRecord<SurfaceTexture>(id);
            if (st.RenderSurfaceIds.Count == 0) throw new CliUsageException($"surface texture {CliIds.Hex(id)} lists no render surfaces");
            id = st.RenderSurfaceIds[0];
        }
        if (id >> 24 is not (0x06 or 0x07)) throw new CliUsageException($"{CliIds.Hex(id)} is not a texture id (expected 0x05…, 0x06… or 0x08…)");
        var rs = dat.ReadRecord<RenderSurface>(id);
        Palette? palette = null;
        uint paletteId = rs.DefaultPaletteId ?? 0;
        if (surface is { OrigPaletteId: not 0 }) paletteId = surface.OrigPaletteId;
        if (TextureDecoder.RequiresPalette(rs.Format) && paletteId != 0) palette = paletteDat.ReadRecord<Palette>(paletteId);
        var options = surface != null ? TextureDecodeOptions.For(surface) : TextureDecodeOptions.Default;
        return TextureDecoder.Decode(rs, palette, options);
    }

    internal static void WritePng(string path, RgbaImage image)
    {
        var temp = path + ".tmp";
        using (var stream = File.Create(temp))
            new ImageWriter().WritePng(image.Pixels, image.Width, image.Height, ColorComponents.RedGreenBlueAlpha, stream);
        File.Move(temp, path, overwrite: true);
    }
}
