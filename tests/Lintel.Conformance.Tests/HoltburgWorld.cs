using Lintel.Authoring.Import;
using Lintel.Render;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;
using Lintel.World.Sources;

namespace Lintel.Conformance.Tests;

/// <summary>
/// The real Holtburg cottage (tests/fixtures/openac-holtburg, OpenAC's dumps of retail cells 0xA9B40140–0x014F)
/// imported with <see cref="OpenAcImport"/> into a temporary world and opened through its dats, as a user would.
/// </summary>
public sealed class HoltburgWorld : IDisposable
{
    public const ushort Landblock = 0xA9B4;

    public HoltburgWorld()
    {
        FixtureFolder = Path.Combine(AppContext.BaseDirectory, "fixtures", "openac-holtburg");
        Directory = Path.Combine(Path.GetTempPath(), "lintel-holtburg-" + Guid.NewGuid().ToString("N"));
        Imported = OpenAcImport.FromFolder(FixtureFolder);
        Imported.Write(Directory);
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
        Manifest = WorldManifest.TryLoadFrom(Directory)!;
        Assets = new DatAssetSource(Source.Records);
        Dumps = OpenAcDumps.ReadFolder(FixtureFolder).Cells.ToDictionary(c => new CellId(c.CellId));
    }

    public string FixtureFolder { get; }
    public string Directory { get; }
    public ImportedWorld Imported { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }
    public WorldManifest Manifest { get; }
    public DatAssetSource Assets { get; }

    /// <summary>The dumps as read, by cell id (retail's stab lists are their VisibleCells).</summary>
    public IReadOnlyDictionary<CellId, CellDump> Dumps { get; }

    public Landblock Block => Graph.GetLandblock(Landblock)!;

    public IReadOnlyList<EnvCell> Cells => [.. Block.EnvCells.OrderBy(c => c.Id)];

    /// <summary>Every EnvCell as drawing polygons in landblock space: walls stop rays, portals hand them on.</summary>
    internal (PolygonRays Rays, List<EnvCell> Order) RayWorld() => LandblockRays.Of(Block);

    public (Camera Camera, CellId Root) View(string name, float aspect = 16f / 9)
    {
        var v = Manifest.FindView(name) ?? throw new ArgumentException($"no view {name}");
        return (new Camera(v.CellId.Landblock, v.Eye.Origin, v.Yaw, v.Pitch, v.Fov, aspect), v.CellId);
    }

    public (FramePlan Plan, RenderedFrame Frame) Render(string view, int width, int height)
    {
        var (camera, root) = View(view, (float)width / height);
        var plan = new PView(Graph).BuildFrame(camera, root);
        var frame = new FrameRenderer(Graph, Assets).Render(plan, width, height);
        return (plan, frame);
    }

    public void Dispose()
    {
        Source.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}
