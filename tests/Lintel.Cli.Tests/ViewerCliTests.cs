using System.Diagnostics;
using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>`lintel serve` and `lintel export gltf` as a user runs them.</summary>
public class ViewerCliTests : IClassFixture<BuiltWorld>
{
    private readonly string _world;

    public ViewerCliTests(BuiltWorld w) => _world = w.Directory;

    [Fact]
    public async Task ServePrintsItsUrlFirstAndAnswersHealth()
    {
        var psi = LintelProcess.StartInfo("serve", "--world", _world, "--port", "0");
        using var p = Process.Start(psi)!;
        try
        {
            var first = await p.StandardOutput.ReadLineAsync().WaitAsync(TimeSpan.FromSeconds(60));
            Assert.NotNull(first);
            var url = new Uri(first!);
            Assert.Equal("127.0.0.1", url.Host);
            using var http = new HttpClient();
            var health = JsonDocument.Parse(await http.GetStringAsync(new Uri(url, "api/health"))).RootElement;
            Assert.Equal(Path.GetFullPath(_world), health.GetProperty("world").GetString());
            Assert.True(health.GetProperty("cells").GetInt32() > 500);
            Assert.Contains("<canvas", await http.GetStringAsync(url)); // the page
        }
        finally
        {
            p.Kill(entireProcessTree: true);
            await p.WaitForExitAsync();
        }
    }

    [Fact]
    public void BadServeArgumentsAreOneLineAndExitTwo()
    {
        var (code, _, err) = WorldCliTests.Run("serve", "--world", _world, "--port", "70000");
        Assert.Equal(2, code);
        Assert.StartsWith("lintel: --port 70000", err);
        (code, _, err) = WorldCliTests.Run("serve", "--world", _world, "--place", "nowhere");
        Assert.Equal(2, code);
        Assert.Contains("nowhere", err);
    }

    [Fact]
    public void ExportGltfWritesAGlbAndRefusesBadScopes()
    {
        var path = Path.Combine(Path.GetTempPath(), $"lintel-{Guid.NewGuid():N}.glb");
        try
        {
            var (code, output, err) = WorldCliTests.Run("export", "gltf", "--world", _world, "--cell", "cottage.vestibule", "--out", path);
            Assert.True(code == 0, err);
            Assert.Contains("wrote", output);
            var bytes = File.ReadAllBytes(path);
            Assert.Equal("glTF", System.Text.Encoding.ASCII.GetString(bytes, 0, 4));
            (code, _, err) = WorldCliTests.Run("export", "gltf", "--world", _world, "--cell", "0xA9B40999", "--out", path);
            Assert.Equal(2, code);
            Assert.StartsWith("lintel: EnvCell 0xA9B40999", err);
            Assert.Equal(bytes, File.ReadAllBytes(path)); // the refused export left the earlier file as it was
            (code, _, err) = WorldCliTests.Run("export", "gltf", "--world", _world, "--landblock", "0xA9B4", "--cell", "0xA9B40100", "--out", path);
            Assert.Equal(2, code);
            (code, _, err) = WorldCliTests.Run("export", "gltf", "--world", _world, "--building", "0xA9B4", "--out", path);
            Assert.Equal(2, code);
            Assert.Contains("LANDBLOCK:INDEX", err);
        }
        finally
        {
            File.Delete(path);
        }
    }
}
