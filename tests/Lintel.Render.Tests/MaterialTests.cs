using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>Surface → SurfaceTexture → RenderSurface → Palette through a real (temporary) portal dat.</summary>
public class MaterialTests
{
    private const uint Solid = 0x08000001, Argb = 0x08000002, Paletted = 0x08000003, Clip = 0x08000004, Broken = 0x08000005, Missing = 0x08000099;

    private static DatFile PortalDat(TempDir dir)
    {
        var path = dir.File("client_portal.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            ed.Put(new Surface { Id = Solid, Type = SurfaceType.Base1Solid, Color = new ColorArgb(0xFF102030) });
            ed.Put(new Surface { Id = Argb, Type = SurfaceType.Base1Image, OrigTextureId = 0x05000001 });
            ed.Put(new SurfaceTexture { Id = 0x05000001, RenderSurfaceIds = [0x06000001] });
            // 2×1 A8R8G8B8, bytes B, G, R, A: red then green.
            ed.Put(new RenderSurface { Id = 0x06000001, Width = 2, Height = 1, Format = PixelFormat.A8R8G8B8, SourceData = [0, 0, 255, 255, 0, 255, 0, 255] });
            ed.Put(new Surface { Id = Paletted, Type = SurfaceType.Base1Image, OrigTextureId = 0x05000002 });
            ed.Put(new SurfaceTexture { Id = 0x05000002, RenderSurfaceIds = [0x06000002] });
            ed.Put(new RenderSurface { Id = 0x06000002, Width = 1, Height = 2, Format = PixelFormat.P8, SourceData = [1, 2], DefaultPaletteId = 0x04000001 });
            ed.Put(new Palette { Id = 0x04000001, Colors = [new(0xFF000000), new(0xFF0000FF), new(0xFFFFFF00)] });
            ed.Put(new Surface { Id = Clip, Type = SurfaceType.Base1ClipMap, OrigTextureId = 0x05000001 });
            ed.Put(new Surface { Id = Broken, Type = SurfaceType.Base1Image, OrigTextureId = 0x05000077 });
            ed.Commit();
        }
        return DatFile.Open(path);
    }

    /// <summary>Issue 24, item 3: the source throws once its dat is disposed, instead of an access violation or a cached fallback.</summary>
    [Fact]
    public void AnAssetSourceWhoseDatWasDisposedThrowsObjectDisposed()
    {
        using var dir = new TempDir();
        var dat = PortalDat(dir);
        var source = new DatAssetSource(new PortalRecords(dat));
        Assert.False(source.GetMaterial(Solid).HasTexture);
        dat.Dispose();
        Assert.Throws<ObjectDisposedException>(() => source.GetMaterial(Argb));
        Assert.Throws<ObjectDisposedException>(() => source.GetGfxObj(0x01000001));
        Assert.Throws<ObjectDisposedException>(() => source.GetParts(0x02000001));
        Assert.Empty(source.Problems);
    }

    [Fact]
    public void SurfacesResolveToColoursAndTextures()
    {
        using var dir = new TempDir();
        using var dat = PortalDat(dir);
        var source = new DatAssetSource(new PortalRecords(dat));

        var solid = source.GetMaterial(Solid);
        Assert.False(solid.HasTexture);
        Assert.Equal(new Rgba(0x10, 0x20, 0x30), solid.Color);

        var argb = source.GetMaterial(Argb);
        Assert.True(argb.HasTexture);
        Assert.Equal(MaterialBlend.Opaque, argb.Blend);
        Assert.Equal(new Rgba(255, 0, 0).Packed, argb.Sample(0.25f, 0.5f, TextureFilter.Nearest));
        Assert.Equal(new Rgba(0, 255, 0).Packed, argb.Sample(0.75f, 0.5f, TextureFilter.Nearest));

        var paletted = source.GetMaterial(Paletted);
        Assert.Equal(new Rgba(0, 0, 255).Packed, paletted.Sample(0.5f, 0.25f, TextureFilter.Nearest));
        Assert.Equal(new Rgba(255, 255, 0).Packed, paletted.Sample(0.5f, 0.75f, TextureFilter.Nearest));

        Assert.Equal(MaterialBlend.AlphaTest, source.GetMaterial(Clip).Blend);
        Assert.Same(argb, source.GetMaterial(Argb)); // cached
        Assert.Empty(source.Problems);
    }

    [Fact]
    public void UnreadableSurfacesGetTheFallbackAndAreReported()
    {
        using var dir = new TempDir();
        using var dat = PortalDat(dir);
        var source = new DatAssetSource(new PortalRecords(dat));
        foreach (uint id in new[] { Broken, Missing })
        {
            var m = source.GetMaterial(id);
            Assert.True(m.IsFallback);
            Assert.Equal(Rgba.Magenta.Packed, m.Sample(0.1f, 0.1f, TextureFilter.Nearest));
        }
        Assert.Equal(2, source.Problems.Count);
        Assert.Null(source.GetGfxObj(0x01000042));
        Assert.Null(source.GetGfxObj(0x02000001)); // Setups are not models here
    }
}

/// <summary>Models of static objects through a real portal dat: a Setup is drawn by its parts at rest.</summary>
public class ModelPartTests
{
    [Fact]
    public void ASetupResolvesToItsPartsAtTheirRestingPlacementAndScale()
    {
        using var dir = new TempDir();
        var path = dir.File("client_portal.dat");
        var crate = Scenes.Box(0x01000050, new System.Numerics.Vector3(1, 1, 1), 0x08000050);
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            ed.Put(crate);
            ed.Put(new Setup
            {
                Id = 0x02000050,
                Flags = SetupFlags.HasDefaultScale,
                Parts = [crate.Id, crate.Id],
                DefaultScales = [System.Numerics.Vector3.One, new System.Numerics.Vector3(2, 2, 2)],
                PlacementFrames =
                [
                    new PlacementFrame { Placement = 0, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, Frame.Identity] } },
                    new PlacementFrame { Placement = 0x65, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, new Frame(new System.Numerics.Vector3(3, 0, 0), System.Numerics.Quaternion.Identity)] } },
                ],
            });
            ed.Commit();
        }
        using var dat = DatFile.Open(path);
        var source = new DatAssetSource(new PortalRecords(dat));
        var parts = source.GetParts(0x02000050);
        Assert.Equal(2, parts.Count);
        Assert.Equal(new System.Numerics.Vector3(3, 0, 0), parts[1].Frame.Origin); // the resting placement (0x65) wins over the default
        Assert.Equal(2, parts[1].Scale);
        Assert.Single(source.GetParts(crate.Id));
        Assert.Empty(source.GetParts(0x02000099)); // missing: nothing drawn, reported
        Assert.Single(source.Problems);
    }
}
