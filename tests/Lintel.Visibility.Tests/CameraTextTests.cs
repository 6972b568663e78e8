using System.Numerics;
using Xunit;

namespace Lintel.Visibility.Tests;

public class CameraTextTests
{
    [Fact]
    public void ACameraPrintsItsLandblockInHex()
    {
        var camera = new Camera(0xA9B4, new Vector3(30, 98.5f, 28.25f), 180, -5, 70, 16 / 9f);
        Assert.StartsWith("Camera { Landblock = 0xA9B4, Eye = <30, 98.5, 28.25>, YawDegrees = 180, PitchDegrees = -5, FovYDegrees = 70, Aspect = 1.7777", camera.ToString());
        Assert.DoesNotContain("43444", camera.ToString());
    }
}
