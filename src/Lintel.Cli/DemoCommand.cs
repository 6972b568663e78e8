using System.CommandLine;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;

namespace Lintel.Cli;

/// <summary>
/// `lintel demo`: the newcomer's first run. At this stage it writes a small cell dat and portal dat in the
/// real format (a sloped landblock, a paletted texture and its surface chain), reads them back, verifies
/// them, decodes the texture to PNG and prints what is inside.
/// </summary>
internal static class DemoCommand
{
    public static Command Create(CliConsole console)
    {
        var output = new Option<string>("--out") { Description = "Folder for the demo's files.", DefaultValueFactory = _ => "lintel-demo" };
        var cmd = new Command("demo", "Write a small world as real .dat files, read it back and show what is in it.") { output };
        cmd.SetAction(p => LintelCli.Guard(console, () => Run(console, p.GetValue(output)!)));
        return cmd;
    }

    private static int Run(CliConsole console, string dir)
    {
        Directory.CreateDirectory(dir);
        var o = console.Out;
        var cellPath = Path.Combine(dir, "client_cell_1.dat");
        var portalPath = Path.Combine(dir, "client_portal.dat");

        using (var cell = DatEditor.Create(cellPath, DatKind.Cell, 256, overwrite: true))
        {
            cell.FixedDate = 1_700_000_000;
            var block = new LandBlock { Id = 0xA9B4FFFF, HasObjects = 0 };
            for (int x = 0; x < LandBlock.VerticesPerSide; x++)
                for (int y = 0; y < LandBlock.VerticesPerSide; y++)
                {
                    block.SetHeight(x, y, (byte)(20 + 3 * x + y)); // a slope rising to the east
                    block.SetTerrain(x, y, (ushort)((x + y) % 4 << 2));
                }
            cell.Put(block);
            cell.Put(DatIteration.Complete(1));
            cell.Commit();
        }
        using (var portal = DatEditor.Create(portalPath, DatKind.Portal, 1024, overwrite: true))
        {
            portal.FixedDate = 1_700_000_000;
            var palette = new Palette { Id = 0x04000001 };
            palette.Colors.Add(new ColorArgb(0xFF000000));
            palette.Colors.Add(new ColorArgb(0xFFC8A050));
            var pixels = new byte[16 * 16];
            for (int i = 0; i < pixels.Length; i++) pixels[i] = (byte)(((i % 16 / 4) + (i / 16 / 4)) & 1);
            portal.Put(palette);
            portal.Put(new RenderSurface { Id = 0x06000001, Width = 16, Height = 16, Format = PixelFormat.P8, SourceData = pixels, DefaultPaletteId = palette.Id });
            portal.Put(new SurfaceTexture { Id = 0x05000001, RenderSurfaceIds = [0x06000001] });
            portal.Put(new Surface { Id = 0x08000001, TypeFlags = (uint)SurfaceType.Base1Image, OrigTextureId = 0x05000001 });
            portal.Put(DatIteration.Complete(1));
            portal.Commit();
        }

        foreach (var path in new[] { cellPath, portalPath })
        {
            using var d = DatFile.Open(path);
            o.WriteLine($"{path}: {d.Kind} dat, {d.BlockSize}-byte blocks, {d.Count} entries, {d.Length:N0} bytes");
            foreach (var e in d.Entries())
                o.WriteLine($"  {CliIds.Hex(e.Id)}  {DatRecordTypes.Classify(d.Kind, e.Id),-15} {e.Size,6} B");
            var report = DatVerifier.Verify(d);
            o.WriteLine($"  verify: {(report.IsClean ? "clean" : string.Join("; ", report.Problems))}");
            if (!report.IsClean) return LintelCli.Failure;
        }

        using (var cell = DatFile.Open(cellPath))
        {
            var block = cell.ReadRecord<LandBlock>(0xA9B4FFFF);
            o.WriteLine($"landblock 0xA9B4FFFF: height index at the south-west corner {block.GetHeight(0, 0)}, north-east {block.GetHeight(8, 8)}");
        }
        using (var portal = DatFile.Open(portalPath))
        {
            var image = DatCommands.DecodeTexture(portal, portal, 0x08000001);
            var png = Path.Combine(dir, "texture-0x08000001.png");
            DatCommands.WritePng(png, image);
            o.WriteLine($"surface 0x08000001 → texture 0x05000001 → render surface 0x06000001 (P8 via palette 0x04000001): wrote {png}");
        }
        o.WriteLine("Try: lintel dat ls " + portalPath + " ; lintel dat show " + portalPath + " 0x08000001 ; lintel dat verify " + cellPath);
        return 0;
    }
}
