using System.Numerics;
using System.Text.Json;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Tests;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 24, item 6: `dat show` prints every tree Lintel.Dat reads — BSPs to <see cref="BspNode.MaxDepth"/> levels — where
/// the serializer's default depth of 64 used to end it with an unhandled JsonException (a 58-level cell BSP, a
/// 60-level drawing BSP) while `dat verify` called the file clean.
/// </summary>
public class DeepTreeCliTests
{
    /// <summary>A chain of <paramref name="levels"/> nodes: internal nodes with a positive child only, a leaf at the bottom.</summary>
    private static BspNode Chain(BspTreeKind kind, int levels)
    {
        var node = new BspNode { Tag = BspTag.LEAF, LeafIndex = 0, Solid = kind == BspTreeKind.Physics ? 1 : 0 };
        if (kind == BspTreeKind.Physics) node.BoundingSphere = new DatSphere(Vector3.Zero, 1);
        for (int level = levels - 1; level >= 1; level--)
            node = new BspNode
            {
                Tag = BspTag.BPnn,
                SplittingPlane = new DatPlane(Vector3.UnitZ, -level),
                PositiveChild = node,
                BoundingSphere = kind == BspTreeKind.Cell ? default : new DatSphere(Vector3.Zero, level),
            };
        return node;
    }

    [Theory]
    [InlineData(58)]
    [InlineData(BspNode.MaxDepth)]
    public void DatShowPrintsAnEnvironmentAndAGfxObjWhoseTreesAreAsDeepAsLintelReads(int levels)
    {
        using var dir = new TempDir();
        var path = dir.File("deep.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            var env = new EnvironmentRecord { Id = 0x0D000001 };
            env.CellStructs.Add(new CellStruct
            {
                Id = 0,
                CellBsp = Chain(BspTreeKind.Cell, levels),
                PhysicsBsp = Chain(BspTreeKind.Physics, levels),
                DrawingBspFlag = 1,
                DrawingBsp = Chain(BspTreeKind.Drawing, levels),
            });
            ed.Put(env);
            ed.Put(new GfxObj
            {
                Id = 0x01000001,
                Flags = GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing,
                PhysicsBsp = Chain(BspTreeKind.Physics, levels),
                DrawingBsp = Chain(BspTreeKind.Drawing, levels),
            });
            ed.Commit();
        }
        Assert.Equal(0, DatCliTests.Run("dat", "verify", path).Code);
        foreach (var id in new[] { "0x0D000001", "0x01000001" })
        {
            var (code, output, err) = DatCliTests.Run("dat", "show", path, id);
            Assert.True(code == 0, err);
            using var doc = JsonDocument.Parse(output, new JsonDocumentOptions { MaxDepth = CliJson.MaxNesting });
            var record = doc.RootElement.GetProperty("record");
            var tree = id == "0x0D000001" ? record.GetProperty("cellStructs")[0].GetProperty("cellBsp") : record.GetProperty("drawingBsp");
            int depth = 1;
            while (tree.TryGetProperty("positiveChild", out var child) && child.ValueKind == JsonValueKind.Object)
            {
                tree = child;
                depth++;
            }
            Assert.Equal(levels, depth);
            Assert.Equal("LEAF", tree.GetProperty("tagName").GetString());
        }
    }
}
