using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A graphics object (portal dat, ids 0x01……): a mesh with optional physics and drawing polygons and trees.
/// On disk (no padding): u32 Id, u32 Flags, CompressedUInt n + n × u32 surface ids, <see cref="VertexArray"/>,
/// if Flags &amp; 0x1: CompressedUInt m, m × (u16 id, Polygon), physics BSP; Vector3 sort center; if Flags &amp; 0x2:
/// CompressedUInt k, k × (u16 id, Polygon), drawing BSP; if Flags &amp; 0x8: u32 DIDDegrade.
/// </summary>
public sealed class GfxObj : IDatRecord<GfxObj>, IDatTransferable<GfxObj>
{
    /// <summary>The first id of the GfxObj range.</summary>
    public const uint IdPrefix = 0x01000000;

    /// <summary>Physics polygons and tree present.</summary>
    public const uint FlagHasPhysics = 0x1;

    /// <summary>Drawing polygons and tree present.</summary>
    public const uint FlagHasDrawing = 0x2;

    /// <summary>Meaning unknown to both public readers; carries no data.</summary>
    public const uint FlagUnknown4 = 0x4;

    /// <summary>A DIDDegrade id follows.</summary>
    public const uint FlagHasDidDegrade = 0x8;

    public uint Id { get; set; }

    /// <summary>Raw flags (unknown bits kept).</summary>
    public uint Flags { get; set; }

    /// <summary>Surface ids (full 0x08…… ids); polygon surface indices index this list.</summary>
    public List<uint> Surfaces { get; set; } = [];

    /// <summary>Vertices shared by physics and drawing polygons.</summary>
    public VertexArray Vertices { get; set; } = new();

    /// <summary>Physics polygons (empty unless <see cref="FlagHasPhysics"/>).</summary>
    public List<Polygon> PhysicsPolygons { get; set; } = [];

    /// <summary>Physics tree; present iff <see cref="FlagHasPhysics"/>.</summary>
    public BspNode? PhysicsBsp { get; set; }

    public Vector3 SortCenter { get; set; }

    /// <summary>Drawing polygons (empty unless <see cref="FlagHasDrawing"/>).</summary>
    public List<Polygon> Polygons { get; set; } = [];

    /// <summary>Drawing tree; present iff <see cref="FlagHasDrawing"/>.</summary>
    public BspNode? DrawingBsp { get; set; }

    /// <summary>Id of a GfxObjDegradeInfo (0x11……); stored only with <see cref="FlagHasDidDegrade"/>, else 0.</summary>
    public uint DidDegrade { get; set; }

    public Polygon? FindPolygon(ushort id) => Polygons.FindById(id);

    public Polygon? FindPhysicsPolygon(ushort id) => PhysicsPolygons.FindById(id);

    public static GfxObj Read(ref DatReader reader) => DatTransfer.Read<GfxObj>(ref reader);

    /// <summary>Writes the payload. Throws when the optional parts do not match their flags (they would be lost or invented).</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout: u32 id, u32 flags, compressed-counted u32 surfaces, the vertex array; flag 0x1: compressed-counted
    /// keyed physics polygons and the physics BSP; Vector3 sort centre; flag 0x2: compressed-counted keyed polygons and
    /// the drawing BSP; flag 0x8: u32 DIDDegrade.
    /// </summary>
    static GfxObj IDatTransferable<GfxObj>.Transfer(ref DatTransfer t, GfxObj? value)
    {
        var g = value ?? new GfxObj();
        if (t.IsWriting) g.CheckWritable();
        g.Id = t.U32(g.Id, "GfxObj id");
        g.Flags = t.U32(g.Flags, "GfxObj flags");
        int numSurfaces = t.CountCompressed(g.Surfaces?.Count ?? 0, 4, "GfxObj surface count");
        g.Surfaces = t.U32s(g.Surfaces, numSurfaces, "GfxObj surface ids");
        g.Vertices = t.Item(g.Vertices);
        if ((g.Flags & FlagHasPhysics) != 0)
        {
            int n = t.CountCompressed(g.PhysicsPolygons?.Count ?? 0, Polygon.MinKeyedSize, "GfxObj physics polygon count");
            g.PhysicsPolygons = t.List(g.PhysicsPolygons, n);
            g.PhysicsBsp = BspNode.Transfer(ref t, g.PhysicsBsp, BspTreeKind.Physics);
        }
        g.SortCenter = t.Vector3(g.SortCenter, "GfxObj sort centre");
        if ((g.Flags & FlagHasDrawing) != 0)
        {
            int n = t.CountCompressed(g.Polygons?.Count ?? 0, Polygon.MinKeyedSize, "GfxObj polygon count");
            g.Polygons = t.List(g.Polygons, n);
            g.DrawingBsp = BspNode.Transfer(ref t, g.DrawingBsp, BspTreeKind.Drawing);
        }
        if ((g.Flags & FlagHasDidDegrade) != 0)
            g.DidDegrade = t.U32(g.DidDegrade, "GfxObj DIDDegrade");
        return g;
    }

    private void CheckWritable()
    {
        bool physics = (Flags & FlagHasPhysics) != 0, drawing = (Flags & FlagHasDrawing) != 0;
        if (physics != (PhysicsBsp != null) || (!physics && PhysicsPolygons.Count != 0))
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: physics data does not match flag 0x1 in flags 0x{Flags:X}");
        if (drawing != (DrawingBsp != null) || (!drawing && Polygons.Count != 0))
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: drawing data does not match flag 0x2 in flags 0x{Flags:X}");
        if ((Flags & FlagHasDidDegrade) == 0 && DidDegrade != 0)
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: DidDegrade is set but flag 0x8 is clear");
    }
}
