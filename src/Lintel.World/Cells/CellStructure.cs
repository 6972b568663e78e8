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
        PortalPolygons = portalPolygons;
        Source = source;
    }

    public uint EnvironmentId { get; }
    public uint StructureIndex { get; }

    /// <summary>Containment (point/sphere in cell).</summary>
    public CellBsp CellBsp { get; }

    /// <summary>Collision.</summary>
    public PhysicsBsp PhysicsBsp { get; }

    /// <summary>Portal polygons by their position in the CellStruct's portal list.</summary>
    public IReadOnlyList<PortalPolygon> PortalPolygons { get; }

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
}
