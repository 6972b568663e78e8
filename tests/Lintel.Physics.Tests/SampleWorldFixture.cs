using Lintel.Samples;
using Lintel.World;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Physics.Tests;

/// <summary>The sample world, built once, and the body shape of its Setup 0x02000001.</summary>
public sealed class SampleWorldFixture : IDisposable
{
    private readonly SampleWorldHost _host = new();

    public SampleWorldFixture() => Shape = BodyShape.FromSetup(_host.Source.Portal.ReadRecord<Setup>(0x02000001));

    public WorldManifest Manifest => _host.Manifest;
    public CellGraph Graph => _host.Graph;
    public BodyShape Shape { get; }

    /// <summary>The world's dats, for a second graph over the same files.</summary>
    public Lintel.World.Sources.DatWorldSource Source => _host.Source;

    /// <summary>The landblocks the world's cell dat holds.</summary>
    public IReadOnlyList<ushort> Landblocks => [.. _host.Source.LandblockIds()];

    public static string ScenarioPath(string name) => Path.Combine(AppContext.BaseDirectory, "scenarios", name + ".json");

    public void Dispose() => _host.Dispose();
}
