using System.Runtime.InteropServices;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A portal reference in a drawing-tree <c>PORT</c> node (4 bytes): u16 polygon id (key into the drawing
/// polygons), then u16 portal index. ACE names the same two shorts the other way round; the bytes are the same.
/// </summary>
[StructLayout(LayoutKind.Sequential)] // in memory as in the file, so a node's refs read as one copy
public record struct BspPortalRef(ushort PolygonId, ushort PortalIndex) : IDatTransferable<BspPortalRef>
{
    static BspPortalRef IDatTransferable<BspPortalRef>.Transfer(ref DatTransfer t, BspPortalRef value) =>
        new(t.U16(value.PolygonId, "portal polygon id"), t.U16(value.PortalIndex, "portal index"));
}
