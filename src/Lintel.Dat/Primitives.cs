using System.Numerics;

namespace Lintel.Dat;

/// <summary>A position and orientation: origin, then a quaternion stored W, X, Y, Z on disk (28 bytes).</summary>
public record struct Frame(Vector3 Origin, Quaternion Orientation)
{
    public static Frame Identity => new(Vector3.Zero, Quaternion.Identity);
}

/// <summary>A plane N·p + D = 0 (16 bytes: normal, then D).</summary>
public record struct DatPlane(Vector3 Normal, float D);

// DatTransfer reads a run of DatSphere, CylSphere or ColorArgb (like Vector2 and Vector3) as one copy of its bytes:
// their fields are their file layout, 4-byte fields in file order, and must stay so.

/// <summary>A sphere: centre, then radius (16 bytes).</summary>
public record struct DatSphere(Vector3 Center, float Radius);

/// <summary>A vertical cylinder: low point, radius, height (20 bytes).</summary>
public record struct CylSphere(Vector3 Origin, float Radius, float Height);

/// <summary>A colour stored as a little-endian u32 0xAARRGGBB (bytes B, G, R, A).</summary>
public record struct ColorArgb(uint Value)
{
    public byte A => Channel(24);
    public byte R => Channel(16);
    public byte G => Channel(8);
    public byte B => Channel(0);

    private byte Channel(int shift) => (byte)(Value >> shift);
}
