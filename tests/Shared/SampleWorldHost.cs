using Lintel.Authoring.Sample;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Samples;

/// <summary>The sample world built into a temporary folder and opened through its dats (shared by tests and benchmarks).</summary>
internal sealed class SampleWorldHost : IDisposable
{
    public SampleWorldHost(SampleWorldOptions? options = null)
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-sample-" + Guid.NewGuid().ToString("N"));
        Manifest = SampleWorld.Build(Directory, options);
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
    }

    public string Directory { get; }
    public WorldManifest Manifest { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }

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
