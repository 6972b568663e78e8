namespace Lintel.Render;

/// <summary>An 8-bit RGBA colour; <see cref="Packed"/> is its in-memory form (bytes R, G, B, A on a little-endian machine).</summary>
public readonly record struct Rgba(byte R, byte G, byte B, byte A = 255)
{
    /// <summary>The loud clear colour: holes in a frame are obvious.</summary>
    public static Rgba Magenta { get; } = new(255, 0, 255);

    public static Rgba White { get; } = new(255, 255, 255);

    public static Rgba Black { get; } = new(0, 0, 0);

    public uint Packed => R | ((uint)G << 8) | ((uint)B << 16) | ((uint)A << 24);

    public static Rgba FromPacked(uint p) => new((byte)p, (byte)(p >> 8), (byte)(p >> 16), (byte)(p >> 24));

    public override string ToString() => $"({R}, {G}, {B}, {A})";
}
