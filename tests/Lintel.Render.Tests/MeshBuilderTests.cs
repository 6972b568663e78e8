using System.Numerics;
using Lintel.Dat.Records;
using Lintel.World.Terrain;
using Xunit;

namespace Lintel.Render.Tests;

/// <summary>Dat polygons to meshes: sides, surfaces, UVs, portals.</summary>
public class MeshBuilderTests
{
    private static CellStruct OnePolygon(int sidesType, byte stippling = 0)
    {
        var vertices = new VertexArray();
        for (ushort i = 0; i < 4; i++)
        {
            var p = new Vector3(i is 1 or 2 ? 1 : 0, i >= 2 ? 1 : 0, 0);
            vertices.Vertices.Add(new SWVertex { Id = (ushort)(10 + i), Position = p, UVs = [new Vector2(9, 9), new Vector2(p.X, p.Y)] });
        }
        var polygon = new Polygon
        {
            Id = 1,
            SidesType = sidesType,
            Stippling = stippling,
            PosSurface = 3,
            NegSurface = 5,
            VertexIds = [10, 11, 12, 13],
            PosUVIndices = stippling == Polygon.StipplingNoPos ? [] : [1, 1, 1, 1],
            NegUVIndices = sidesType == Polygon.SidesClockwise ? [0, 0, 0, 0] : [],
        };
        return new CellStruct { Vertices = vertices, Polygons = [polygon] };
    }

    [Fact]
    public void OneSidedPolygonIsAFanOfCulledTriangles()
    {
        var mesh = MeshBuilder.FromCellStruct(OnePolygon(0));
        Assert.Equal(2, mesh.TriangleCount);
        var part = Assert.Single(mesh.Parts);
        Assert.Equal(new MeshPart(3, 0, 2, TwoSided: false), part);
        Assert.All(mesh.TriangleNormals, n => Assert.Equal(Vector3.UnitZ, n));
        // Per-corner UVs come from each vertex's UV list at the polygon's index (1 here).
        Assert.Equal(new Vector2(1, 1), mesh.UVs[2]);
    }

    [Fact]
    public void SidesTypeOneIsTwoSidedWithThePositiveSurface()
    {
        var part = Assert.Single(MeshBuilder.FromCellStruct(OnePolygon(Polygon.SidesNone)).Parts);
        Assert.True(part.TwoSided);
        Assert.Equal(3, part.SurfaceIndex);
    }

    [Fact]
    public void SidesTypeTwoAddsAReversedNegativeSide()
    {
        var mesh = MeshBuilder.FromCellStruct(OnePolygon(Polygon.SidesClockwise));
        Assert.Equal(4, mesh.TriangleCount);
        var negative = Assert.Single(mesh.Parts, p => p.SurfaceIndex == 5);
        Assert.False(negative.TwoSided);
        Assert.Equal(-Vector3.UnitZ, mesh.TriangleNormals[negative.FirstTriangle]);
        // Its corners use the negative UV list (index 0 → (9, 9)).
        Assert.Equal(new Vector2(9, 9), mesh.UVs[mesh.Indices[3 * negative.FirstTriangle]]);
        // Reversed winding: the geometric normal of the triangle agrees with the stored one.
        int t = negative.FirstTriangle;
        var a = mesh.Positions[mesh.Indices[3 * t]];
        var n = Vector3.Cross(mesh.Positions[mesh.Indices[3 * t + 1]] - a, mesh.Positions[mesh.Indices[3 * t + 2]] - a);
        Assert.True(Vector3.Dot(n, mesh.TriangleNormals[t]) > 0);
    }

    [Fact]
    public void PortalPolygonsAndNoPosPolygonsAreNotDrawn()
    {
        var room = Scenes.BoxRoom();
        var mesh = MeshBuilder.FromCellStruct(room);
        // Eight wall/floor/ceiling quads, no door. Four quads have door corners on an edge (two on the floor's, two on the
        // ceiling's, one on each jamb quad's inner edge) and are fanned from their centre, one triangle per outline edge:
        // 6 + 6 + 5 + 5; the other four are two triangles each.
        Assert.Equal(6 + 6 + 5 + 5 + 4 * 2, mesh.TriangleCount);
        Assert.Equal(0, MeshBuilder.FromCellStruct(OnePolygon(0, Polygon.StipplingNoPos)).TriangleCount);
    }

    [Fact]
    public void GfxObjPortalsFromTheDrawingTreeAreSkipped()
    {
        var box = Scenes.Box(0x01000001, Vector3.One, 0x08000001);
        Assert.Equal(12, MeshBuilder.FromGfxObj(box).TriangleCount);
        box.DrawingBsp = new BspNode { Tag = BspTag.PORT, PositiveChild = new BspNode(), NegativeChild = new BspNode(), Portals = [new BspPortalRef(box.Polygons[0].Id, 0)] };
        Assert.Equal(10, MeshBuilder.FromGfxObj(box).TriangleCount);
    }

    [Fact]
    public void MissingVerticesDropThePolygonNotTheMesh()
    {
        var cs = Scenes.BoxRoom();
        cs.Polygons[0].VertexIds[0] = 60000;
        Assert.Equal(30 - 6, MeshBuilder.FromCellStruct(cs).TriangleCount); // the floor (six triangles round its centre) goes
    }

    /// <summary>No vertex of a cell's mesh lies inside another triangle's edge: polygons meet at shared vertices, so the rasterizer leaves no crack.</summary>
    [Fact]
    public void NoMeshVertexLiesInsideAnotherTrianglesEdge()
    {
        var mesh = MeshBuilder.FromCellStruct(Scenes.BoxRoom());
        var points = mesh.Positions.Distinct().ToArray();
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            for (int k = 0; k < 3; k++)
            {
                var a = mesh.Positions[mesh.Indices[3 * t + k]];
                var b = mesh.Positions[mesh.Indices[3 * t + (k + 1) % 3]];
                foreach (var p in points)
                {
                    float u = Vector3.Dot(p - a, b - a) / Vector3.DistanceSquared(a, b);
                    if (u is <= 1e-3f or >= 1 - 1e-3f) continue;
                    Assert.True(Vector3.Distance(a + (b - a) * u, p) > 1e-3f, $"vertex {p} lies inside the edge {a}–{b}: a T-junction");
                }
            }
        }
    }

    [Fact]
    public void TerrainHasTwoTrianglesPerLandCellColouredByType()
    {
        var words = new ushort[81];
        words[0] = TerrainWord.Make(1, 0, 0); // a road at the SW corner
        var terrain = LandblockTerrain.FromHeights(new World.CellId(0x1010FFFF), new float[81], words);
        var mesh = MeshBuilder.FromTerrain(terrain, TerrainPalette.Default);
        Assert.Equal(128, mesh.TriangleCount);
        Assert.All(mesh.TriangleNormals, n => Assert.True(n.Z > 0.99f));
        Assert.Contains(TerrainPalette.Default.Road, mesh.Colors!);
        var cache = new MeshCache();
        Assert.Same(cache.For(terrain, TerrainPalette.Default), cache.For(terrain, TerrainPalette.Default));
    }
}
