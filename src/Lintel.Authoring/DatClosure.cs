using Lintel.Dat.Container;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// A portal-dat record and every record it names, transitively: a Region's Scenes, terrain textures and sky objects, a Scene's
/// models, a Setup's parts, a GfxObj's surfaces and degrade info, a Surface's texture and palette, a texture's render
/// surfaces, a render surface's default palette. What another world needs to carry the record whole (for instance
/// <c>lintel import openac --region WORLD</c> takes that world's Region with everything it names).
/// </summary>
public static class DatClosure
{
    /// <summary>The record <paramref name="root"/> first, then what it names in the order first met; ids the dat lacks are left out.</summary>
    /// <exception cref="ArgumentException"><paramref name="root"/> is not in the dat.</exception>
    public static List<IDatRecord> Of(DatFile portal, uint root)
    {
        ArgumentNullException.ThrowIfNull(portal);
        if (!portal.Contains(root)) throw new ArgumentException($"0x{root:X8} is not in {portal.Path}", nameof(root));
        var result = new List<IDatRecord>();
        var seen = new HashSet<uint> { root };
        var queue = new Queue<uint>([root]);
        while (queue.Count > 0)
        {
            uint id = queue.Dequeue();
            if (!portal.Contains(id)) continue;
            var type = DatRecordTypes.Classify(DatKind.Portal, id);
            if (!DatRecordTypes.IsTyped(type) || DatRecordTypes.Parse(type, portal.ReadBytes(id), id) is not { } record) continue;
            result.Add(record);
            foreach (uint next in Names(record))
                if (next != 0 && seen.Add(next)) queue.Enqueue(next);
        }
        return result;
    }

    private static IEnumerable<uint> Names(IDatRecord record)
    {
        switch (record)
        {
            case Region r:
                if (r.Scene != null)
                    foreach (var t in r.Scene.SceneTypes)
                        foreach (var s in t.Scenes) yield return s;
                var merge = r.Terrain.LandSurfaces.TexMerge;
                foreach (var m in merge.CornerTerrainMaps.Concat(merge.SideTerrainMaps)) yield return m.TextureId;
                foreach (var m in merge.RoadMaps) yield return m.TextureId;
                foreach (var d in merge.TerrainDescs)
                {
                    yield return d.TerrainTex.TextureId;
                    yield return d.TerrainTex.DetailTextureId;
                }
                // The sky's objects (sun, moon, clouds) and the models a time of day replaces them with.
                foreach (var g in r.Sky?.DayGroups ?? [])
                {
                    foreach (var o in g.SkyObjects) yield return o.DefaultGfxObjId;
                    foreach (var t in g.SkyTimes)
                        foreach (var x in t.SkyObjectReplaces) yield return x.GfxObjId;
                }
                break;
            case Scene s:
                foreach (var o in s.Objects)
                    if (o.WeenieObj == 0) yield return o.ObjectId;
                break;
            case Setup s:
                foreach (var p in s.Parts) yield return p;
                break;
            case GfxObj g:
                foreach (var s in g.Surfaces) yield return s;
                if ((g.Flags & GfxObj.FlagHasDidDegrade) != 0) yield return g.DidDegrade;
                break;
            case Surface s:
                if (s.HasTexture) yield return s.OrigTextureId;
                yield return s.OrigPaletteId;
                break;
            case SurfaceTexture t:
                foreach (var r in t.RenderSurfaceIds) yield return r;
                break;
            case RenderSurface r:
                if (r.DefaultPaletteId is uint palette) yield return palette;
                break;
        }
    }
}
