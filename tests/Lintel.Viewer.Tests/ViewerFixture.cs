using Lintel.Samples;
using Xunit;

namespace Lintel.Viewer.Tests;

/// <summary>The sample world (built once into a temporary folder) served by a <see cref="ViewerServer"/> on a free loopback port.</summary>
public sealed class ViewerFixture : IAsyncLifetime
{
    private readonly SampleWorldHost _host = new();

    public ViewerWorld World { get; private set; } = null!;
    public ViewerServer Server { get; private set; } = null!;
    public Uri Url => Server.LocalUrl!;
    public string Directory => _host.Directory;

    public async Task InitializeAsync()
    {
        World = ViewerWorld.Open(_host.Directory);
        Server = new ViewerServer(World, new ViewerOptions { Port = 0 });
        await Server.StartAsync();
    }

    public async Task DisposeAsync()
    {
        await Server.DisposeAsync();
        World.Dispose();
        _host.Dispose();
    }
}
