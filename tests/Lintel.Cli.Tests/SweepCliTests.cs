using System.Text.Json;
using Xunit;

namespace Lintel.Cli.Tests;

/// <summary>`lintel camera` and `lintel shoot` on the sample world.</summary>
public class SweepCliTests : IClassFixture<BuiltWorld>
{
    private readonly string _world;

    public SweepCliTests(BuiltWorld w) => _world = w.Directory;

    private JsonElement Json(params string[] args)
    {
        var (code, output, err) = WorldCliTests.Run([.. args, "--world", _world, "--json"]);
        Assert.True(code == 0, err);
        return JsonDocument.Parse(output).RootElement;
    }

    private static float[] Vec(JsonElement e) => [.. e.EnumerateArray().Select(x => x.GetSingle())];

    [Fact]
    public void TheCameraStopsShortOfTheVestibuleWallAndFollowsOutOfTheDoor()
    {
        var wall = Json("camera", "--cell", "0xA9B40100", "--head", "30,97.75,28.2", "--eye", "34,97.75,28.2");
        Assert.Equal("0xA9B40100", wall.GetProperty("cell").GetString());
        Assert.True(wall.GetProperty("clipped").GetBoolean());
        Assert.InRange(Vec(wall.GetProperty("position"))[0], 31.18f, 31.201f); // 0.3 m short of the wall at x 31.5

        var door = Json("camera", "--cell", "0xA9B40100", "--head", "30,97.2,28.2", "--eye", "30,92,28.2");
        Assert.Equal("0xA9B4000C", door.GetProperty("cell").GetString());
        Assert.False(door.GetProperty("clipped").GetBoolean());
    }

    [Fact]
    public void AShotThroughTheDoorHitsTheMainRoomsFarWall()
    {
        var shot = Json("shoot", "--cell", "0xA9B40100", "--from", "30,97.75,27.7", "--velocity", "0,20,0");
        Assert.True(shot.GetProperty("hit").GetBoolean());
        Assert.Equal("cell", shot.GetProperty("what").GetString());
        Assert.Equal("0xA9B40101", shot.GetProperty("cell").GetString());
        var point = Vec(shot.GetProperty("point"));
        Assert.Equal(-1, Vec(shot.GetProperty("normal"))[1], 3);
        Assert.Equal((point[1] - 0.1 - 97.75) / 20, shot.GetProperty("time").GetDouble(), 3);
    }

    [Theory]
    [InlineData("camera", "--cell", "0xA9B40100", "--head", "30,97.75", "--eye", "1,2,3")]
    [InlineData("shoot", "--cell", "0xA9B40100", "--from", "30,97.75,27", "--velocity", "nan,0,0")]
    [InlineData("shoot", "--cell", "0xA9B40100", "--from", "30,97.75,27", "--velocity", "0,1,0", "--radius", "0")]
    public void BadArgumentsAreUsageErrors(params string[] args)
    {
        var (code, _, err) = WorldCliTests.Run([.. args, "--world", _world]);
        Assert.Equal(2, code);
        Assert.StartsWith("lintel: ", err);
    }

    [Fact]
    public void AHeadInNoCellIsABadDataError()
    {
        var (code, _, err) = WorldCliTests.Run("camera", "--cell", "0xA9B401F0", "--head", "30,97,28", "--eye", "30,90,28", "--world", _world);
        Assert.Equal(1, code);
        Assert.Contains("no cell holds the head", err);
    }
}
