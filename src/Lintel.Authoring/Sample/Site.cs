using System.Numerics;
using Lintel.Dat;

namespace Lintel.Authoring.Sample;

/// <summary>Where a structure stands: its landblock and placement frame (structure space → landblock space).</summary>
internal readonly record struct Site(ushort Landblock, Frame Frame)
{
    /// <summary>A site at a landblock-local origin turned <paramref name="yawDegrees"/> counter-clockwise.</summary>
    public static Site At(ushort landblock, Vector3 origin, float yawDegrees = 0) => new(landblock, Placement.At(origin, yawDegrees));

    /// <summary>A structure-space point in landblock space.</summary>
    public Vector3 At(float x, float y, float z) => Frame.LocalToGlobal(new Vector3(x, y, z));

    /// <summary>A structure-space direction in landblock space.</summary>
    public Vector3 Direction(float x, float y, float z) => Vector3.Transform(new Vector3(x, y, z), Frame.Orientation);

    /// <summary>Compass heading (0 = north, 90 = east) of a horizontal structure-space direction.</summary>
    public float Heading(float x, float y) => SampleManifest.Heading(Direction(x, y, 0));

    /// <summary>The box's four corners at z (structure space) in landblock space.</summary>
    public IEnumerable<Vector3> Corners(float x0, float y0, float x1, float y1, float z) =>
        [At(x0, y0, z), At(x1, y0, z), At(x1, y1, z), At(x0, y1, z)];
}
