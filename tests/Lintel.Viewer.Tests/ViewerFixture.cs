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

/// <summary>
/// A fresh sample world built into its own temporary folder, its portal dat changed by <see cref="EditPortal"/> before
/// it is opened, served on a free loopback port; the folder is deleted afterwards.
/// </summary>
public abstract class EditedSampleWorldFixture(string prefix) : IAsyncLifetime
{
    public string Directory { get; } = Path.Combine(Path.GetTempPath(), prefix + "-" + Guid.NewGuid().ToString("N"));

    public ViewerWorld World { get; private set; } = null!;

    public ViewerServer Server { get; private set; } = null!;

    /// <summary>Changes the world's client_portal.dat (<paramref name="portal"/>) before the viewer opens it.</summary>
    protected abstract void EditPortal(string portal);

    public async Task InitializeAsync()
    {
        Lintel.Authoring.Sample.SampleWorld.Build(Directory);
        EditPortal(Path.Combine(Directory, "client_portal.dat"));
        World = ViewerWorld.Open(Directory);
        Server = new ViewerServer(World, new ViewerOptions { Port = 0 });
        await Server.StartAsync();
    }

    public async Task DisposeAsync()
    {
        await Server.DisposeAsync();
        World.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}
