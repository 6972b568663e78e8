using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The geometry of one indoor cell shape, stored in an <see cref="EnvironmentRecord"/> under a u32 key. On disk:
/// u32 numPolygons, u32 numPhysicsPolygons, u32 numPortals, <see cref="VertexArray"/>, numPolygons × (u16 id,
/// <see cref="Polygon"/>) drawing polygons, numPortals × u16 portal polygon ids, pad4, cell BSP, numPhysicsPolygons
/// × (u16 id, Polygon), physics BSP, u32 hasDrawingBSP, the drawing BSP if that is non-zero, pad4.
/// Padding is relative to the start of the record payload.
/// </summary>
public sealed class CellStruct : IDatTransferable<CellStruct>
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
    public ushort[] PortalPolygonIds { get; set; } = [];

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
        var t = DatTransfer.Reading(r);
        var c = TransferBody(ref t, null);
        r = t.Reader;
        return c;
    }

    /// <summary>Writes the CellStruct body (without its key), zero padding included.</summary>
    public void Write(DatWriter w)
    {
        var t = DatTransfer.Writing(w);
        TransferBody(ref t, this);
    }

    /// <summary>
    /// The layout: u32 polygon, physics polygon and portal counts, the vertex array, the keyed polygons, the u16 portal
    /// polygon ids, pad to 4, the cell BSP, the keyed physics polygons, the physics BSP, u32 drawing-BSP flag, the
    /// drawing BSP when the flag is non-zero, pad to 4.
    /// </summary>
    private static CellStruct TransferBody(ref DatTransfer t, CellStruct? value)
    {
        var c = value ?? new CellStruct();
        if (t.IsWriting && (c.DrawingBspFlag != 0) != (c.DrawingBsp != null))
        {
            throw new InvalidOperationException(
                $"CellStruct {c.Id}: DrawingBspFlag is {c.DrawingBspFlag} but DrawingBsp is {(c.DrawingBsp == null ? "null" : "set")}");
        }
        int numPolygons = t.Count32(c.Polygons?.Count ?? 0, Polygon.MinKeyedSize, "CellStruct polygon count");
        int numPhysics = t.Count32(c.PhysicsPolygons?.Count ?? 0, Polygon.MinKeyedSize, "CellStruct physics polygon count");
        int numPortals = t.Count32(c.PortalPolygonIds?.Length ?? 0, 2, "CellStruct portal count");
        c.Vertices = t.Item(c.Vertices);
        c.Polygons = t.List(c.Polygons, t.CheckCount(numPolygons, Polygon.MinKeyedSize, "CellStruct polygons"));
        c.PortalPolygonIds = t.U16Array(c.PortalPolygonIds, numPortals, "CellStruct portal polygon ids");
        t.Align4();
        c.CellBsp = BspNode.Transfer(ref t, c.CellBsp, BspTreeKind.Cell);
        c.PhysicsPolygons = t.List(c.PhysicsPolygons, t.CheckCount(numPhysics, Polygon.MinKeyedSize, "CellStruct physics polygons"));
        c.PhysicsBsp = BspNode.Transfer(ref t, c.PhysicsBsp, BspTreeKind.Physics);
        c.DrawingBspFlag = t.U32(c.DrawingBspFlag, "CellStruct hasDrawingBSP");
        if (c.DrawingBspFlag != 0)
            c.DrawingBsp = BspNode.Transfer(ref t, c.DrawingBsp, BspTreeKind.Drawing);
        t.Align4();
        return c;
    }

    /// <summary>A CellStruct as an Environment stores it: u32 key (<see cref="Id"/>), then the body.</summary>
    static CellStruct IDatTransferable<CellStruct>.Transfer(ref DatTransfer t, CellStruct? value)
    {
        uint key = t.U32(value?.Id ?? 0, "cell struct key");
        var c = TransferBody(ref t, value);
        c.Id = key;
        return c;
    }
}
