using System.Numerics;
using Lintel.World.Bsp;

namespace Lintel.World.Cells;

/// <summary>
/// Runtime form of a CellStruct (retail <c>CCellStruct</c>): the three BSP trees and the portal polygons,
/// all in cell space. Built once per (Environment, CellStruct) and shared by every EnvCell that uses it.
/// </summary>
public sealed class CellStructure
{
    public CellStructure(uint environmentId, uint structureIndex, CellBsp cellBsp, PhysicsBsp physicsBsp, IReadOnlyList<PortalPolygon> portalPolygons, Lintel.Dat.Records.CellStruct source)
    {
        EnvironmentId = environmentId;
        StructureIndex = structureIndex;
        CellBsp = cellBsp;
        PhysicsBsp = physicsBsp;
        ArgumentNullException.ThrowIfNull(portalPolygons);
        PortalPolygonArray = portalPolygons as PortalPolygon[] ?? [.. portalPolygons];
        Source = source;
        long bytes = 64 + cellBsp.EstimatedBytes + physicsBsp.EstimatedBytes + Caching.MemoryEstimate.Array(portalPolygons.Count, 8);
        foreach (var p in portalPolygons) bytes += 64 + Caching.MemoryEstimate.Array(p.Vertices.Length, 12);
        EstimatedBytes = bytes;
    }

    /// <summary>Estimated managed bytes of the structure and its trees (for the graph's memory budget; the dat record is charged in the source's <see cref="Sources.PortalRecords"/>).</summary>
    internal long EstimatedBytes { get; }

    public uint EnvironmentId { get; }
    public uint StructureIndex { get; }

    /// <summary>Containment (point/sphere in cell).</summary>
    public CellBsp CellBsp { get; }

    /// <summary>Collision.</summary>
    public PhysicsBsp PhysicsBsp { get; }

    /// <summary>Portal polygons by their position in the CellStruct's portal list.</summary>
    public IReadOnlyList<PortalPolygon> PortalPolygons => PortalPolygonArray;

    /// <summary><see cref="PortalPolygons"/> as its array, for the sweep.</summary>
    internal readonly PortalPolygon[] PortalPolygonArray;

    /// <summary>The dat record (drawing polygons, vertices, drawing BSP) for renderers.</summary>
    public Lintel.Dat.Records.CellStruct Source { get; }

    /// <summary>Finds the portal polygon with the given drawing-polygon id.</summary>
    public PortalPolygon? FindPortalPolygon(ushort polygonId)
    {
        for (int i = 0; i < PortalPolygons.Count; i++)
            if (PortalPolygons[i].PolygonId == polygonId) return PortalPolygons[i];
        return null;
    }
}

/// <summary>A portal polygon in cell space with its plane.</summary>
public sealed class PortalPolygon
{
    public PortalPolygon(ushort polygonId, Vector3[] vertices)
    {
        PolygonId = polygonId;
        Vertices = vertices;
        Plane = Plane.FromPolygon(vertices);
    }

    public ushort PolygonId { get; }
    public Vector3[] Vertices { get; }
    public Plane Plane { get; }

    /// <summary>Does a sphere (cell space) touch the polygon: within its radius of the plane, over the polygon or near an edge?</summary>
    public bool SphereTouches(Vector3 center, float radius)
    {
        float d = Plane.Distance(center);
        if (!(MathF.Abs(d) <= radius)) return false;
        var onPlane = center - Plane.Normal * d;
        float reach2 = radius * radius - d * d;
        bool inside = true;
        float nearest2 = float.PositiveInfinity;
        for (int i = 0; i < Vertices.Length; i++)
        {
            var a = Vertices[i];
            var edge = Vertices[(i + 1) % Vertices.Length] - a;
            var toPoint = onPlane - a;
            if (Vector3.Dot(Vector3.Cross(edge, toPoint), Plane.Normal) < 0) inside = false;
            float t = Math.Clamp(Vector3.Dot(toPoint, edge) / MathF.Max(edge.LengthSquared(), 1e-12f), 0, 1);
            nearest2 = MathF.Min(nearest2, (toPoint - edge * t).LengthSquared());
        }
        return inside || nearest2 <= reach2;
    }
}
