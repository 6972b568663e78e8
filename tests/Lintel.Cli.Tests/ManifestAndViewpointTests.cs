using System.Text.Json.Nodes;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>
/// Issue 24, item 4 on a real world: the edges of every stated viewpoint range render (nothing the CLI accepts crashes
/// PView), and a manifest with a short or infinite place position or a bad view is one line naming the field, exit 1,
/// where it used to end `pview` and `render` with a stack trace (exit 134). A huge string is quoted, not echoed.
/// </summary>
public class ManifestAndViewpointTests(BuiltWorld built) : IClassFixture<BuiltWorld>
{
    private static (int Code, string Out, string Err) Run(params string[] args) => WorldCliTests.Run(args);

    [Theory]
    [InlineData("--yaw", "-360")]
    [InlineData("--yaw", "360")]
    [InlineData("--pitch", "-90")]
    [InlineData("--pitch", "90")]
    [InlineData("--fov", "1.001")]
    [InlineData("--fov", "178.999")]
    public void TheEdgesOfEveryViewpointRangeRender(string option, string value)
    {
        var png = Path.Combine(built.Directory, $"edge{option}{value}.png");
        foreach (var args in new[]
        {
            new[] { "pview", "--cell", "0xA9B40100", "--eye", "30,98.6,28.3", option, value, "--world", built.Directory },
            ["render", "--cell", "0xA9B40100", "--eye", "30,98.6,28.3", option, value, "--size", "32x18", "--out", png, "--world", built.Directory],
        })
        {
            var (code, _, err) = Run(args);
            Assert.True(code == 0, err);
        }
    }

    /// <summary>A copy of the world whose manifest has one field changed.</summary>
    private string WorldWith(Action<JsonObject> change)
    {
        var dir = Path.Combine(built.Directory, "bad-" + Guid.NewGuid().ToString("N")[..8]);
        Directory.CreateDirectory(dir);
        foreach (var f in Directory.GetFiles(built.Directory, "*.dat")) File.Copy(f, Path.Combine(dir, Path.GetFileName(f)));
        var manifest = JsonNode.Parse(File.ReadAllText(Path.Combine(built.Directory, "manifest.json")))!.AsObject();
        change(manifest);
        File.WriteAllText(Path.Combine(dir, "manifest.json"), manifest.ToJsonString());
        return dir;
    }

    public static TheoryData<string, string> BadManifests => new()
    {
        { "short-position", "places[0] ('street.cottage-door').position must be 3 numbers, found 2" },
        { "infinite-position", "places[0] ('street.cottage-door').position must be finite numbers" },
        { "null-position", "places[0] ('street.cottage-door').position must be 3 numbers, found none" },
        { "bad-cell", "places[0] ('street.cottage-door').cell 'not-a-cell' is not a cell id" },
        { "view-fov", "views[0] (" },
        { "view-pitch", ".pitch 1000 must be a finite number in [-90, 90]" },
        { "view-eye", ".eye must be finite numbers" },
        { "huge-name", "… (10,000,000 characters)" },
    };

    [Theory]
    [MemberData(nameof(BadManifests))]
    public void ABadManifestIsOneLineNamingTheFieldNotACrash(string kind, string expected)
    {
        var dir = WorldWith(m =>
        {
            var place = m["places"]![0]!.AsObject();
            var view = m["views"]![0]!.AsObject();
            switch (kind)
            {
                case "short-position": place["position"] = new JsonArray(1, 2); break;
                case "infinite-position": place["position"] = JsonNode.Parse("[1e39, 2, 3]"); break;
                case "null-position": place["position"] = null; break;
                case "bad-cell": place["cell"] = "not-a-cell"; break;
                case "view-fov": view["fov"] = 500; break;
                case "view-pitch": view["pitch"] = 1000; break;
                case "view-eye": view["eye"] = JsonNode.Parse("[1, -1e39, 3]"); break;
                case "huge-name":
                    place["name"] = new string('n', 10_000_000);
                    place["position"] = new JsonArray(1, 2);
                    break;
            }
        });
        var name = JsonNode.Parse(File.ReadAllText(Path.Combine(built.Directory, "manifest.json")))!["views"]![0]!["name"]!.GetValue<string>();
        foreach (var args in new[]
        {
            new[] { "pview", "--view", name, "--world", dir },
            ["render", "--view", name, "--out", Path.Combine(dir, "x.png"), "--world", dir],
            ["walk", "--scenario", "cottage-door", "--world", dir],
        })
        {
            var (code, _, err) = Run(args);
            Assert.Equal(1, code);
            var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
            Assert.StartsWith("lintel: ", line);
            Assert.Contains("manifest.json: ", line);
            Assert.Contains(expected, line);
            Assert.True(line.Length < 600, $"{line.Length} characters");
        }
    }

    [Fact]
    public void AScenarioWithAHugeStringQuotesItNotEchoesIt()
    {
        var path = Path.Combine(built.Directory, "huge.json");
        File.WriteAllText(path, $$"""{ "name": "huge", "startCell": "{{new string('A', 10_000_000)}}", "startPosition": [1, 2, 3], "legs": [] }""");
        var (code, _, err) = Run("walk", "--scenario", path, "--world", built.Directory);
        Assert.Equal(1, code);
        var line = Assert.Single(err.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        Assert.Contains("startCell 'AAAA", line);
        Assert.Contains("(10,000,000 characters)", line);
        Assert.True(line.Length < 600, $"{line.Length} characters");
    }
}
