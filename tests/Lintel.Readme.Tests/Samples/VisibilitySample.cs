using System.Numerics;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Visibility/README.md.</summary>
internal static class VisibilitySample
{
    public static FramePlan Run(string worldDirectory)
    {
        // README:begin
        using var source = DatWorldSource.Open(worldDirectory);
        var graph = new CellGraph(source);
        var pview = new PView(graph); // one per thread; allocates nothing per traversal once warm

        // The eye in the vestibule (the cell holding the eye is PView's root), looking south out of the door.
        var camera = new Camera(Landblock: 0xA9B4, Eye: new Vector3(30, 98.6f, 28.3f), YawDegrees: 180, PitchDegrees: -5, FovYDegrees: 70, Aspect: 4 / 3f);
        var plan = pview.BuildFrame(camera, root: new CellId(0xA9B40100));
        Console.WriteLine($"visible cells: {string.Join(", ", plan.VisibleCells)}");
        Console.WriteLine(plan.LandscapeDrawn ? "the landscape is drawn, clipped to the doorway" : "no landscape");
        // README:end
        return plan;
    }
}
