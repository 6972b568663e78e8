using System.Numerics;
using Lintel.Dat.Records;

namespace Lintel.World.Terrain;

/// <summary>A terrain triangle in landblock-local coordinates.</summary>
public readonly record struct TerrainTriangle(Vector3 A, Vector3 B, Vector3 C)
{
    public Plane Plane => Plane.FromPolygon([A, B, C]);
}

/// <summary>
/// A landblock's terrain: the 9×9 height grid through the Region's LandHeightTable, and the two triangles
/// of every 24 m land cell split by the retail formula.
/// </summary>
public sealed class LandblockTerrain
{
    public static LandblockTerrain FromDat(LandBlock block, ReadOnlySpan<float> landHeightTable) => throw new NotImplementedException();

    public CellId Id => throw new NotImplementedException();

    /// <summary>World z of vertex (vx, vy), each 0..8.</summary>
    public float VertexHeight(int vx, int vy) => throw new NotImplementedException();

    /// <summary>Retail split direction for the cell whose SW corner is global vertex (gx, gy): true = diagonal SW–NE.</summary>
    public static bool SplitsSouthWestToNorthEast(int gx, int gy) => throw new NotImplementedException();

    /// <summary>The two triangles of land cell (cx, cy), landblock-local.</summary>
    public (TerrainTriangle First, TerrainTriangle Second) CellTriangles(int cx, int cy) => throw new NotImplementedException();

    /// <summary>Terrain height at a landblock-local (x, y) in 0..192.</summary>
    public float HeightAt(float x, float y) => throw new NotImplementedException();

    /// <summary>Upward unit normal of the triangle under (x, y).</summary>
    public Vector3 NormalAt(float x, float y) => throw new NotImplementedException();

    /// <summary>Every height is zero (a dungeon landblock: a fact of the data, not a mode).</summary>
    public bool AllHeightsZero => throw new NotImplementedException();
}
