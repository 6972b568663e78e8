using System.Numerics;
using Lintel.Render;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Render/README.md.</summary>
internal static class RenderSample
{
    public static RenderedFrame Run(string worldDirectory, string pngPath)
    {
        // README:begin
        using var source = DatWorldSource.Open(worldDirectory);
        var graph = new CellGraph(source);
        var camera = new Camera(Landblock: 0xA9B4, Eye: new Vector3(30, 91.2f, 28.3f), YawDegrees: 0, PitchDegrees: -3, FovYDegrees: 70, Aspect: 4 / 3f);
        var plan = new PView(graph).BuildFrame(camera, root: new CellId(0xA9B4000C)); // from the street

        var renderer = new FrameRenderer(graph, new DatAssetSource(source.Records)); // textures and models from the world's records
        var frame = renderer.Render(plan, 640, 480);
        PngFile.Write(pngPath, frame.Color);
        // README:end
        return frame;
    }
}
