namespace Lintel.Dat.Textures;

/// <summary>
/// A decoded 8-bit RGBA image: <see cref="Pixels"/> holds <see cref="Width"/> × <see cref="Height"/> pixels, four
/// bytes each in the order R, G, B, A, row-major with the top row first and no row padding. Alpha is straight
/// (not premultiplied).
/// </summary>
public sealed class RgbaImage
{
    /// <summary>Creates a fully transparent black image.</summary>
    public RgbaImage(int width, int height)
        : this(width, height, new byte[CheckedLength(width, height)])
    {
    }

    /// <summary>Wraps existing pixel bytes (not copied); the array must be exactly width × height × 4 long.</summary>
    public RgbaImage(int width, int height, byte[] pixels)
    {
        ArgumentNullException.ThrowIfNull(pixels);
        long need = CheckedLength(width, height);
        if (pixels.Length != need)
            throw new ArgumentException($"a {width}×{height} RGBA image needs {need} bytes, got {pixels.Length}", nameof(pixels));
        Width = width;
        Height = height;
        Pixels = pixels;
    }

    public int Width { get; }
    public int Height { get; }

    /// <summary>Bytes per row (Width × 4).</summary>
    public int Stride => Width * 4;

    /// <summary>The pixel bytes, R, G, B, A per pixel, top row first.</summary>
    public byte[] Pixels { get; }

    public (byte R, byte G, byte B, byte A) GetPixel(int x, int y)
    {
        int i = Offset(x, y);
        return (Pixels[i], Pixels[i + 1], Pixels[i + 2], Pixels[i + 3]);
    }

    public void SetPixel(int x, int y, byte r, byte g, byte b, byte a)
    {
        int i = Offset(x, y);
        Pixels[i] = r;
        Pixels[i + 1] = g;
        Pixels[i + 2] = b;
        Pixels[i + 3] = a;
    }

    private int Offset(int x, int y)
    {
        if ((uint)x >= (uint)Width) throw new ArgumentOutOfRangeException(nameof(x), x, $"image is {Width} wide");
        if ((uint)y >= (uint)Height) throw new ArgumentOutOfRangeException(nameof(y), y, $"image is {Height} high");
        return ((y * Width) + x) * 4;
    }

    private static int CheckedLength(int width, int height)
    {
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(width);
        ArgumentOutOfRangeException.ThrowIfNegativeOrZero(height);
        long n = (long)width * height * 4;
        if (n > Array.MaxLength)
            throw new ArgumentOutOfRangeException(nameof(width), $"a {width}×{height} RGBA image is too large");
        return (int)n;
    }
}
