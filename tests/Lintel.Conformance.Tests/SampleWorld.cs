using Lintel.Render;
using Lintel.Samples;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Conformance.Tests;

/// <summary>The sample world, built once, with a renderer over its dats.</summary>
public sealed class SampleWorldFixture : IDisposable
{
    private readonly SampleWorldHost _host = new();

    public SampleWorldFixture() => Assets = new DatAssetSource(_host.Source.Records);

    public WorldManifest Manifest => _host.Manifest;
    public CellGraph Graph => _host.Graph;
    public Lintel.World.Sources.DatWorldSource Source => _host.Source;
    public DatAssetSource Assets { get; }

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

    public void Dispose() => _host.Dispose();
}
