using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A graphics object (portal dat, ids 0x01……): a mesh with optional physics and drawing polygons and trees.
/// On disk (no padding): u32 Id, u32 Flags, CompressedUInt n + n × u32 surface ids, <see cref="VertexArray"/>,
/// if Flags &amp; 0x1: CompressedUInt m, m × (u16 id, Polygon), physics BSP; Vector3 sort center; if Flags &amp; 0x2:
/// CompressedUInt k, k × (u16 id, Polygon), drawing BSP; if Flags &amp; 0x8: u32 DIDDegrade.
/// </summary>
public sealed class GfxObj : IDatRecord<GfxObj>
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

    public static GfxObj Read(ref DatReader reader)
    {
        var g = new GfxObj
        {
            Id = reader.ReadUInt32("GfxObj id"),
            Flags = reader.ReadUInt32("GfxObj flags"),
        };
        int numSurfaces = reader.ReadCountCompressed(4, "GfxObj surface count");
        var surfaces = new List<uint>(numSurfaces);
        for (int i = 0; i < numSurfaces; i++)
            surfaces.Add(reader.ReadUInt32("GfxObj surface id"));
        g.Surfaces = surfaces;
        g.Vertices = VertexArray.Read(ref reader);
        if ((g.Flags & FlagHasPhysics) != 0)
        {
            int n = reader.ReadCountCompressed(Polygon.MinKeyedSize, "GfxObj physics polygon count");
            g.PhysicsPolygons = Polygon.ReadKeyedList(ref reader, n, "GfxObj physics polygons");
            g.PhysicsBsp = BspNode.Read(ref reader, BspTreeKind.Physics);
        }
        g.SortCenter = reader.ReadVector3();
        if ((g.Flags & FlagHasDrawing) != 0)
        {
            int n = reader.ReadCountCompressed(Polygon.MinKeyedSize, "GfxObj polygon count");
            g.Polygons = Polygon.ReadKeyedList(ref reader, n, "GfxObj polygons");
            g.DrawingBsp = BspNode.Read(ref reader, BspTreeKind.Drawing);
        }
        if ((g.Flags & FlagHasDidDegrade) != 0)
            g.DidDegrade = reader.ReadUInt32("GfxObj DIDDegrade");
        return g;
    }

    public void Write(DatWriter writer)
    {
        bool physics = (Flags & FlagHasPhysics) != 0, drawing = (Flags & FlagHasDrawing) != 0;
        if (physics != (PhysicsBsp != null) || (!physics && PhysicsPolygons.Count != 0))
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: physics data does not match flag 0x1 in flags 0x{Flags:X}");
        if (drawing != (DrawingBsp != null) || (!drawing && Polygons.Count != 0))
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: drawing data does not match flag 0x2 in flags 0x{Flags:X}");
        if ((Flags & FlagHasDidDegrade) == 0 && DidDegrade != 0)
            throw new InvalidOperationException($"GfxObj 0x{Id:X8}: DidDegrade is set but flag 0x8 is clear");

        writer.WriteUInt32(Id);
        writer.WriteUInt32(Flags);
        writer.WriteCompressedUInt((uint)Surfaces.Count);
        foreach (var s in Surfaces)
            writer.WriteUInt32(s);
        Vertices.Write(writer);
        if (physics)
        {
            writer.WriteCompressedUInt((uint)PhysicsPolygons.Count);
            Polygon.WriteKeyedList(writer, PhysicsPolygons);
            PhysicsBsp!.Write(writer, BspTreeKind.Physics);
        }
        writer.WriteVector3(SortCenter);
        if (drawing)
        {
            writer.WriteCompressedUInt((uint)Polygons.Count);
            Polygon.WriteKeyedList(writer, Polygons);
            DrawingBsp!.Write(writer, BspTreeKind.Drawing);
        }
        if ((Flags & FlagHasDidDegrade) != 0)
            writer.WriteUInt32(DidDegrade);
    }
}
