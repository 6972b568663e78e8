using System.Numerics;
using Xunit;

namespace Lintel.World.Tests;

/// <summary>AFrame: local ↔ global for rotated frames, and the unrotated shortcut giving the quaternion's answers.</summary>
public class FrameTests
{
    private static IEnumerable<Vector3> Points()
    {
        var rng = new Random(12);
        float[] awkward = [0f, -0f, 1e-30f, -1e-30f, 192f, -192f];
        for (int i = 0; i < 20_000; i++)
        {
            var v = new Vector3(rng.NextSingle() * 400 - 200, rng.NextSingle() * 400 - 200, rng.NextSingle() * 400 - 200);
            if (i % 3 == 0) v.X = awkward[rng.Next(awkward.Length)];
            if (i % 5 == 0) v.Y = awkward[rng.Next(awkward.Length)];
            if (i % 7 == 0) v.Z = awkward[rng.Next(awkward.Length)];
            yield return v;
        }
    }

    [Fact]
    public void AnUnrotatedFrameGivesExactlyWhatTheQuaternionGives()
    {
        var frame = new AFrame(new Vector3(30, 102, 26.7f), Quaternion.Identity);
        foreach (var v in Points())
        {
            // Compared as values (−0 equals 0: .NET 8's quaternion arithmetic signs its zeros differently from .NET 10's).
            Assert.Equal(frame.Origin + Vector3.Transform(v, Quaternion.Identity), frame.LocalToGlobal(v));
            Assert.Equal(Vector3.Transform(v - frame.Origin, Quaternion.Conjugate(Quaternion.Identity)), frame.GlobalToLocal(v));
            Assert.Equal(Vector3.Transform(v, Quaternion.Identity), frame.LocalToGlobalVector(v));
            Assert.Equal(v, frame.GlobalToLocalVector(v));
        }
    }

    [Fact]
    public void ARotatedFrameRoundTripsAndTurnsTheRightWay()
    {
        // A quarter turn about +z (AC headings: a cell rotated to face west): local +x is global +y.
        var frame = new AFrame(new Vector3(10, 20, 3), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, MathF.PI / 2));
        var g = frame.LocalToGlobal(Vector3.UnitX);
        Assert.Equal(10, g.X, 5);
        Assert.Equal(21, g.Y, 5);
        Assert.Equal(3, g.Z, 5);
        foreach (var v in Points().Take(2000))
        {
            var back = frame.GlobalToLocal(frame.LocalToGlobal(v));
            Assert.True(Vector3.Distance(back, v) < 1e-4f * MathF.Max(1, v.Length()), $"{v} came back as {back}");
        }
    }
}
