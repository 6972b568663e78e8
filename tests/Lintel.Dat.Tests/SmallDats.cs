using Lintel.Dat.Container;
using Lintel.Dat.Records;

namespace Lintel.Dat.Tests;

/// <summary>A tiny cell dat (a sloped landblock) and portal dat (a paletted texture and its surface chain) for CLI tests.</summary>
internal static class SmallDats
{
    public static void Write(string dir)
    {
        using (var cell = DatEditor.Create(Path.Combine(dir, "client_cell_1.dat"), DatKind.Cell, 256, overwrite: true))
        {
            cell.FixedDate = 1_700_000_000;
            var block = new LandBlock { Id = 0xA9B4FFFF };
            for (int x = 0; x < LandBlock.VerticesPerSide; x++)
                for (int y = 0; y < LandBlock.VerticesPerSide; y++)
                {
                    block.SetHeight(x, y, (byte)(20 + 3 * x + y));
                    block.SetTerrain(x, y, (ushort)((x + y) % 4 << 2));
                }
            cell.Put(block);
            cell.Put(DatIteration.Complete(1));
            cell.Commit();
        }
        using var portal = DatEditor.Create(Path.Combine(dir, "client_portal.dat"), DatKind.Portal, 1024, overwrite: true);
        portal.FixedDate = 1_700_000_000;
        var palette = new Palette { Id = 0x04000001, Colors = [new ColorArgb(0xFF000000), new ColorArgb(0xFFC8A050)] };
        var pixels = new byte[16 * 16];
        for (int i = 0; i < pixels.Length; i++) pixels[i] = (byte)(((i % 16 / 4) + (i / 16 / 4)) & 1);
        portal.Put(palette);
        portal.Put(new RenderSurface { Id = 0x06000001, Width = 16, Height = 16, Format = PixelFormat.P8, SourceData = pixels, DefaultPaletteId = palette.Id });
        portal.Put(new SurfaceTexture { Id = 0x05000001, RenderSurfaceIds = [0x06000001] });
        portal.Put(new Surface { Id = 0x08000001, TypeFlags = (uint)SurfaceType.Base1Image, OrigTextureId = 0x05000001 });
        portal.Put(DatIteration.Complete(1));
        portal.Commit();
    }
}
