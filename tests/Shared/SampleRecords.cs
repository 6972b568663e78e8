using System.Numerics;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Samples;

/// <summary>
/// Deterministic, realistic records of every typed kind, built from code. Shared (as a linked source file)
/// by the tests (fuzzing, round trips) and the benchmarks (generated dats).
/// </summary>
internal static class SampleRecords
{
    public static VertexArray Vertices(Random rng, int n)
    {
        var va = new VertexArray();
        for (int v = 0; v < n; v++)
            va.Vertices.Add(new SWVertex { Id = (ushort)v, Position = new Vector3(rng.NextSingle(), rng.NextSingle(), rng.NextSingle()), Normal = Vector3.UnitZ, UVs = [new Vector2(rng.NextSingle(), rng.NextSingle())] });
        return va;
    }

    public static List<Polygon> Polygons(Random rng, int n, int vertices)
    {
        var list = new List<Polygon>(n);
        for (int p = 0; p < n; p++)
            list.Add(new Polygon
            {
                Id = (ushort)p,
                Stippling = p % 3 == 0 ? Polygon.StipplingNoPos : (byte)0,
                SidesType = p % 2 == 0 ? Polygon.SidesClockwise : Polygon.SidesNone,
                VertexIds = [(ushort)rng.Next(vertices), (ushort)rng.Next(vertices), (ushort)rng.Next(vertices), (ushort)rng.Next(vertices)],
                PosUVIndices = p % 3 == 0 ? [] : [0, 0, 0, 0],
                NegUVIndices = p % 2 == 0 ? [0, 0, 0, 0] : [],
            });
        return list;
    }

    public static BspNode Tree(Random rng, BspTreeKind kind, int depth, int polygons, bool portals = false)
    {
        if (depth == 0)
            return new BspNode
            {
                Tag = BspTag.LEAF,
                LeafIndex = rng.Next(100),
                Solid = kind == BspTreeKind.Physics ? 1 : 0,
                BoundingSphere = kind == BspTreeKind.Physics ? new DatSphere(Vector3.Zero, 1) : default, // only physics leaves carry one
                PolygonIds = kind == BspTreeKind.Physics ? [(ushort)rng.Next(polygons), (ushort)rng.Next(polygons)] : [],
            };
        bool port = portals && kind == BspTreeKind.Drawing && depth == 1;
        return new BspNode
        {
            Tag = port ? BspTag.PORT : BspTag.BPIN,
            SplittingPlane = new DatPlane(Vector3.UnitX, rng.NextSingle()),
            PositiveChild = Tree(rng, kind, depth - 1, polygons),
            NegativeChild = Tree(rng, kind, depth - 1, polygons),
            BoundingSphere = kind == BspTreeKind.Cell ? default : new DatSphere(Vector3.Zero, 2), // cell trees carry no spheres
            PolygonIds = kind == BspTreeKind.Drawing ? [(ushort)rng.Next(polygons)] : [],
            Portals = port ? [new BspPortalRef(0, 0)] : [],
        };
    }

    public static GfxObj GfxObj(uint id, Random rng) => new()
    {
        Id = id,
        Flags = Lintel.Dat.Records.GfxObj.FlagHasPhysics | Lintel.Dat.Records.GfxObj.FlagHasDrawing,
        Surfaces = [0x08000001, 0x08000002],
        Vertices = Vertices(rng, 48),
        PhysicsPolygons = Polygons(rng, 24, 48),
        PhysicsBsp = Tree(rng, BspTreeKind.Physics, 4, 24),
        SortCenter = Vector3.One,
        Polygons = Polygons(rng, 40, 48),
        DrawingBsp = Tree(rng, BspTreeKind.Drawing, 4, 40, portals: true),
    };

    public static EnvironmentRecord Environment(uint id, Random rng)
    {
        var env = new EnvironmentRecord { Id = id };
        for (uint k = 0; k < 2; k++)
        {
            env.CellStructs.Add(new CellStruct
            {
                Id = k,
                Vertices = Vertices(rng, 32),
                Polygons = Polygons(rng, 20, 32),
                PortalPolygonIds = [0, 1, 2],
                CellBsp = Tree(rng, BspTreeKind.Cell, 3, 20),
                PhysicsPolygons = Polygons(rng, 16, 32),
                PhysicsBsp = Tree(rng, BspTreeKind.Physics, 3, 16),
                DrawingBspFlag = 1,
                DrawingBsp = Tree(rng, BspTreeKind.Drawing, 3, 20, portals: true),
            });
        }
        return env;
    }

    public static Setup Person(uint id) => new()
    {
        Id = id,
        Parts = [0x01000001],
        Spheres = [new DatSphere(new Vector3(0, 0, 0.48f), 0.48f), new DatSphere(new Vector3(0, 0, 1.2f), 0.48f)],
        Height = 1.2f,
        Radius = 0.48f,
        StepUpHeight = 0.6f,
        StepDownHeight = 1.5f,
    };

    public static Scene Scene(uint id) => new()
    {
        Id = id,
        Objects =
        [
            new ObjectDesc { ObjectId = 0x02000001, BaseLoc = Frame.Identity, Frequency = 0.35f, DisplaceX = 7.4f, DisplaceY = 7f, MinScale = 0.7f, MaxScale = 1.5f, MaxRotation = 360, MinSlope = 0.9f, MaxSlope = 1 },
            new ObjectDesc { ObjectId = 0x01000001, BaseLoc = new Frame(new Vector3(1, -2, 0), Quaternion.Identity), Frequency = 1, DisplaceX = -1, DisplaceY = 2, MinScale = 1, MaxScale = 1, Align = 1, MinSlope = 0, MaxSlope = 1 },
            new ObjectDesc { Frequency = 1, MinScale = 1, MaxScale = 1, WeenieObj = 1 },
        ],
    };

    public static Palette Palette(uint id) => new() { Id = id, Colors = Enumerable.Range(0, 256).Select(c => new ColorArgb(0xFF000000u | (uint)(c * 0x010101))).ToList() };

    public static LandBlock LandBlock(uint id, Random rng)
    {
        var lb = new LandBlock { Id = id, HasObjects = 1 };
        for (int i = 0; i < Lintel.Dat.Records.LandBlock.VertexCount; i++)
        {
            lb.Height[i] = (byte)rng.Next(256);
            lb.Terrain[i] = (ushort)rng.Next(1 << 16);
        }
        return lb;
    }

    public static EnvCell EnvCell(uint id, Random rng) => new()
    {
        Id = id,
        Flags = EnvCellFlags.SeenOutside | EnvCellFlags.HasStaticObjs,
        Surfaces = [1, 2, 3],
        EnvironmentId = 0x0123,
        CellStructure = 1,
        Position = new Frame(new Vector3(rng.NextSingle() * 192, rng.NextSingle() * 192, -6), Quaternion.Identity),
        Portals = [new CellPortal { Flags = (PortalFlags)1, PolygonId = 0, OtherCellId = 0xFFFF, OtherPortalId = 0 }, new CellPortal { Flags = (PortalFlags)3, PolygonId = 1, OtherCellId = (ushort)((id & 0xFFFF) + 1), OtherPortalId = 0 }],
        VisibleCells = [(ushort)((id & 0xFFFF) + 1), (ushort)((id & 0xFFFF) + 2)],
        StaticObjects = [new Stab(0x01000010, Frame.Identity)],
    };

    public static LandBlockInfo LandBlockInfo(uint id) => new()
    {
        Id = id,
        NumCells = 3,
        Objects = [new Stab(0x02000001, Frame.Identity)],
        Buildings =
        [
            new BuildInfo
            {
                ModelId = 0x01000100,
                NumLeaves = 7,
                Portals = [new BuildingPortal { Flags = (PortalFlags)1, OtherCellId = 0x0100, OtherPortalId = 0, StabList = [0x0100, 0x0101, 0x0102] }],
            },
        ],
    };

    public static Region Region()
    {
        var region = new Region { RegionNumber = 1, Version = 1, Name = "Lintel" };
        region.LandDefs.NumBlockLength = 255;
        region.LandDefs.NumBlockWidth = 255;
        region.LandDefs.SquareLength = 24;
        region.LandDefs.LBlockLength = 8;
        region.LandDefs.VertexPerCell = 1;
        for (int i = 0; i < 256; i++) region.LandDefs.LandHeightTable[i] = i * 2f;
        return region;
    }

    /// <summary>One record of every portal-dat type.</summary>
    public static IDatRecord[] PortalSamples(Random rng) =>
    [
        GfxObj(0x01000001, rng),
        Person(0x02000001),
        Palette(0x04000001),
        new SurfaceTexture { Id = 0x05000001, RenderSurfaceIds = [0x06000001] },
        new RenderSurface { Id = 0x06000001, Width = 4, Height = 4, Format = PixelFormat.P8, SourceData = new byte[16], DefaultPaletteId = 0x04000001 },
        new RenderSurface { Id = 0x06000002, Width = 4, Height = 4, Format = PixelFormat.Dxt1, SourceData = new byte[8] },
        new RenderSurface { Id = 0x06000003, Width = 2, Height = 2, Format = PixelFormat.A8R8G8B8, SourceData = new byte[16] },
        new Surface { Id = 0x08000001, TypeFlags = 2, OrigTextureId = 0x05000001 },
        new Surface { Id = 0x08000002, TypeFlags = 1, Color = new ColorArgb(0xFF336699) },
        Environment(0x0D000001, rng),
        Scene(0x12000001),
        Region(),
        DatIteration.Complete(3),
    ];

    /// <summary>One record of every cell-dat type.</summary>
    public static IDatRecord[] CellSamples(Random rng) =>
    [
        EnvCell(0xA9B40100, rng),
        EnvCell(0xA9B40101, rng),
        LandBlockInfo(0xA9B4FFFE),
        LandBlock(0xA9B4FFFF, rng),
        DatIteration.Complete(3),
    ];
}
