using Lintel.Dat.Records;
using Lintel.Render;
using Lintel.Samples;
using Lintel.Visibility;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>
/// Issue 29, item 3: one owner per model. Physics (the landblocks' geometry), the renderer (its materials, models
/// and meshes) and the viewer's API (cells, models, surfaces, textures) all read the world's portal records through
/// its one <see cref="Lintel.World.Sources.PortalRecords"/>: each record is parsed once per process and every
/// reader holds the same object.
/// </summary>
public class RecordOwnershipTests
{
    [Fact]
    public void PhysicsTheRendererAndTheViewerParseEachRecordOnceAndShareIt()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        var records = world.Source.Records;

        var used = ReadEverything(world);
        long parses = records.Parses;
        Assert.True(used.Count >= 20, $"only {used.Count} records used");
        Assert.Equal(0, world.Graph.Memory.Evictions); // nothing left the cache, so nothing had cause to be parsed twice
        Assert.Equal(records.Count, parses); // one parse for each record cached, none for another copy
        Assert.Contains(used, id => id >> 24 == 0x05); // the paths reached the surface textures …
        Assert.Contains(used, id => id >> 24 == 0x06); // … and their render surfaces

        // All of it again, with a fresh renderer, mesh cache and API (whose answers are not cached yet): no record is parsed again.
        ReadEverything(world);
        Assert.Equal(parses, records.Parses);
        foreach (uint id in used)
        {
            bool cached = (id >> 24) switch
            {
                0x01 => records.TryGet<GfxObj>(id, out _, out _),
                0x02 => records.TryGet<Setup>(id, out _, out _),
                0x05 => records.TryGet<SurfaceTexture>(id, out _, out _),
                0x06 => records.TryGet<RenderSurface>(id, out _, out _),
                0x08 => records.TryGet<Surface>(id, out _, out _),
                0x0D => records.TryGet<EnvironmentRecord>(id, out _, out _),
                _ => true,
            };
            Assert.True(cached, $"0x{id:X8} is unreadable");
        }
        Assert.Equal(parses, records.Parses);

        // One object per record: the one physics built its geometry from is the one the renderer and the viewer draw.
        foreach (var lb in world.Landblocks)
        {
            var block = world.Graph.GetLandblock(lb)!;
            foreach (var b in block.Buildings) Assert.Same(b.Model.Source, world.Assets.GetGfxObj(b.Model.GfxObjId));
            foreach (var cell in block.EnvCells)
                Assert.Same(records.Get<EnvironmentRecord>(cell.Structure.EnvironmentId).FindCellStruct(cell.Structure.StructureIndex), cell.Structure.Source);
        }
        foreach (var part in world.Assets.GetParts(world.BodySetup.Id)) Assert.Same(records.Get<GfxObj>(part.GfxObj.Id), part.GfxObj);
        Assert.Same(world.BodySetup, records.Get<Setup>(world.BodySetup.Id));
        Assert.Empty(world.Assets.Problems);
    }

    /// <summary>
    /// The lookups a frame makes for each thing it draws — a surface's material, a model's parts, a GfxObj's, an
    /// EnvCell's and a terrain's mesh — go through the shared records and the budget's bookkeeping, and allocate nothing once warm.
    /// </summary>
    [Fact]
    public void AFramesLookupsThroughTheSharedRecordsAllocateNothingOnceWarm()
    {
        using var host = new SampleWorldHost();
        using var world = ViewerWorld.Open(host.Directory);
        var meshes = new MeshCache(world.Graph);
        var blocks = world.Landblocks.Select(lb => world.Graph.GetLandblock(lb)!).ToArray();
        var cells = blocks.SelectMany(b => b.EnvCells).ToArray();
        var models = blocks.SelectMany(b => b.Statics.Concat(b.Scenery)).Select(o => o.ModelId).Concat(cells.SelectMany(c => c.Statics).Select(o => o.ModelId)).Distinct().ToArray();
        var surfaces = cells.SelectMany(c => c.SurfaceIds).Distinct().ToArray();
        Assert.NotEmpty(models);
        Assert.NotEmpty(surfaces);
        long charged = 0;
        void Frame()
        {
            foreach (var b in blocks)
            {
                charged += meshes.For(b, TerrainPalette.Default).TriangleCount;
                for (int i = 0; i < b.Buildings.Count; i++) charged += meshes.For(b.Buildings[i].Model.Source).TriangleCount; // no enumerator: the test's own loops allocate nothing
            }
            foreach (var c in cells) charged += meshes.For(c, world.Graph).TriangleCount;
            foreach (uint m in models)
            {
                var parts = world.Assets.GetParts(m);
                for (int i = 0; i < parts.Count; i++) charged += meshes.For(parts[i].GfxObj).TriangleCount;
            }
            foreach (uint s in surfaces) charged += world.Assets.GetMaterial(s).TextureWidth;
        }
        Frame(); // warm: parses, meshes, decodes
        long before = world.Graph.LoadedBytes;
        ThreadAllocations.AssertNone(Frame);
        Assert.Equal(before, world.Graph.LoadedBytes); // warm lookups charge nothing more
        Assert.True(charged > 0);
    }

    /// <summary>Loads every landblock, renders every view of the manifest and asks the API for everything; returns the record ids that named.</summary>
    private static HashSet<uint> ReadEverything(ViewerWorld world)
    {
        var used = new HashSet<uint>();
        foreach (var lb in world.Landblocks) world.Graph.GetLandblock(lb); // physics: the landblocks' geometry

        var renderer = new FrameRenderer(world.Graph, world.Assets);
        var pview = new PView(world.Graph);
        foreach (var v in world.Manifest!.Views)
        {
            var frame = renderer.Render(pview.BuildFrame(new Camera(v.CellId.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, v.Fov, 4f / 3), v.CellId), 64, 48);
            Assert.Empty(frame.Problems);
        }

        var api = new WorldApi(world);
        foreach (var lb in world.Landblocks)
        {
            api.LandblockJson($"0x{lb:X4}");
            var block = world.Graph.GetLandblock(lb)!;
            foreach (var b in block.Buildings) used.Add(b.Model.GfxObjId);
            foreach (var o in block.Statics.Concat(block.Scenery)) used.Add(o.ModelId);
            foreach (var cell in block.EnvCells)
            {
                api.CellJson(cell.Id.ToString());
                used.Add(cell.Structure.EnvironmentId);
                foreach (uint s in cell.SurfaceIds) used.Add(s);
                foreach (var o in cell.Statics) used.Add(o.ModelId);
            }
        }
        foreach (uint model in used.Where(id => id >> 24 is 0x01 or 0x02).ToList())
        {
            api.ModelJson($"0x{model:X8}");
            foreach (var part in world.Assets.GetParts(model))
            {
                used.Add(part.GfxObj.Id);
                foreach (uint s in part.GfxObj.Surfaces) used.Add(s);
            }
        }
        foreach (uint surface in used.Where(id => id >> 24 == 0x08).ToList())
        {
            api.SurfaceJson($"0x{surface:X8}");
            if (world.Source.Records.Get<Surface>(surface) is { HasTexture: true } textured)
            {
                api.TexturePng($"0x{surface:X8}");
                used.Add(textured.OrigTextureId);
                used.Add(world.Source.Records.Get<SurfaceTexture>(textured.OrigTextureId).RenderSurfaceIds[0]);
            }
        }
        return used;
    }
}
