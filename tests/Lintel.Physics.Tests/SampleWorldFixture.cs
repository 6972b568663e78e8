using Lintel.Authoring.Sample;
using Lintel.World;
using Lintel.World.Sources;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Physics.Tests;

/// <summary>The sample world, built once into a temporary folder and opened through the dats.</summary>
public sealed class SampleWorldFixture : IDisposable
{
    public SampleWorldFixture()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-sample-" + Guid.NewGuid().ToString("N"));
        Manifest = SampleWorld.Build(Directory);
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
        Shape = BodyShape.FromSetup(Source.Portal.ReadRecord<Setup>(0x02000001));
    }

    public string Directory { get; }
    public WorldManifest Manifest { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }
    public BodyShape Shape { get; }

    public static string ScenarioPath(string name) => Path.Combine(AppContext.BaseDirectory, "scenarios", name + ".json");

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
