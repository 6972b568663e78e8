using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The geometry of one indoor cell shape, stored in an <see cref="EnvironmentRecord"/> under a u32 key. On disk:
/// u32 numPolygons, u32 numPhysicsPolygons, u32 numPortals, <see cref="VertexArray"/>, numPolygons × (u16 id,
/// <see cref="Polygon"/>) drawing polygons, numPortals × u16 portal polygon ids, pad4, cell BSP, numPhysicsPolygons
/// × (u16 id, Polygon), physics BSP, u32 hasDrawingBSP, the drawing BSP if that is non-zero, pad4.
/// Padding is relative to the start of the record payload.
/// </summary>
public sealed class CellStruct
{
    /// <summary>Smallest encoding: counts, empty vertex array, minimal cell and physics trees, the flag.</summary>
    public static readonly int MinSize =
        12 + VertexArray.MinSize + BspNode.MinTreeSize(BspTreeKind.Cell) + BspNode.MinTreeSize(BspTreeKind.Physics) + 4;

    /// <summary>The key in the Environment's dictionary (what EnvCell.CellStructure refers to). Not part of the CellStruct bytes.</summary>
    public uint Id { get; set; }

    /// <summary>Vertices shared by drawing and physics polygons.</summary>
    public VertexArray Vertices { get; set; } = new();

    /// <summary>Drawing (render) polygons in file order.</summary>
    public List<Polygon> Polygons { get; set; } = [];

    /// <summary>Ids of the drawing polygons that are portals, in portal-index order.</summary>
    public List<ushort> PortalPolygonIds { get; set; } = [];

    /// <summary>The cell tree (point-in-cell tests).</summary>
    public BspNode CellBsp { get; set; } = new();

    /// <summary>Physics polygons in file order.</summary>
    public List<Polygon> PhysicsPolygons { get; set; } = [];

    /// <summary>The physics tree (collision).</summary>
    public BspNode PhysicsBsp { get; set; } = new();

    /// <summary>Raw hasDrawingBSP u32 (non-zero = a drawing tree follows); kept as stored.</summary>
    public uint DrawingBspFlag { get; set; }

    /// <summary>The drawing tree; present iff <see cref="DrawingBspFlag"/> is non-zero.</summary>
    public BspNode? DrawingBsp { get; set; }

    public Polygon? FindPolygon(ushort id) => Polygons.FindById(id);

    public Polygon? FindPhysicsPolygon(ushort id) => PhysicsPolygons.FindById(id);

    /// <summary>Reads a CellStruct body (without its key; <see cref="Id"/> is left 0).</summary>
    public static CellStruct Read(ref DatReader r)
    {
        int numPolygons = r.ReadCount32(Polygon.MinKeyedSize, "CellStruct polygon count");
        int numPhysics = r.ReadCount32(Polygon.MinKeyedSize, "CellStruct physics polygon count");
        int numPortals = r.ReadCount32(2, "CellStruct portal count");
        var c = new CellStruct { Vertices = VertexArray.Read(ref r) };
        c.Polygons = Polygon.ReadKeyedList(ref r, numPolygons, "CellStruct polygons");
        c.PortalPolygonIds = GeometryIO.ReadUInt16List(ref r, numPortals, "CellStruct portal polygon ids");
        r.Align4();
        c.CellBsp = BspNode.Read(ref r, BspTreeKind.Cell);
        c.PhysicsPolygons = Polygon.ReadKeyedList(ref r, numPhysics, "CellStruct physics polygons");
        c.PhysicsBsp = BspNode.Read(ref r, BspTreeKind.Physics);
        c.DrawingBspFlag = r.ReadUInt32("CellStruct hasDrawingBSP");
        if (c.DrawingBspFlag != 0)
            c.DrawingBsp = BspNode.Read(ref r, BspTreeKind.Drawing);
        r.Align4();
        return c;
    }

    /// <summary>Writes the CellStruct body (without its key), zero padding included.</summary>
    public void Write(DatWriter w)
    {
        if ((DrawingBspFlag != 0) != (DrawingBsp != null))
            throw new InvalidOperationException(
                $"CellStruct {Id}: DrawingBspFlag is {DrawingBspFlag} but DrawingBsp is {(DrawingBsp == null ? "null" : "set")}");
        w.WriteUInt32((uint)Polygons.Count);
        w.WriteUInt32((uint)PhysicsPolygons.Count);
        w.WriteUInt32((uint)PortalPolygonIds.Count);
        Vertices.Write(w);
        Polygon.WriteKeyedList(w, Polygons);
        GeometryIO.WriteUInt16List(w, PortalPolygonIds);
        w.Align4();
        CellBsp.Write(w, BspTreeKind.Cell);
        Polygon.WriteKeyedList(w, PhysicsPolygons);
        PhysicsBsp.Write(w, BspTreeKind.Physics);
        w.WriteUInt32(DrawingBspFlag);
        DrawingBsp?.Write(w, BspTreeKind.Drawing);
        w.Align4();
    }
}
