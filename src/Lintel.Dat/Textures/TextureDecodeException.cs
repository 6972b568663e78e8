using Lintel.Dat.Records;

namespace Lintel.Dat.Textures;

/// <summary>
/// A RenderSurface could not be turned into pixels: bad size, source length that does not fit the format,
/// unsupported format, missing palette, palette index out of range or an undecodable JPEG. The message names
/// the texture id, the format and the problem.
/// </summary>
public sealed class TextureDecodeException : Exception
{
    public TextureDecodeException(uint textureId, PixelFormat format, string problem, Exception? inner = null)
        : base($"texture 0x{textureId:X8} ({FormatName(format)}): {problem}", inner)
    {
        TextureId = textureId;
        Format = format;
        Problem = problem;
    }

    /// <summary>Id of the RenderSurface (0x06……) being decoded.</summary>
    public uint TextureId { get; }

    /// <summary>Its pixel format (possibly a value not named in <see cref="PixelFormat"/>).</summary>
    public PixelFormat Format { get; }

    /// <summary>What was wrong, without the id/format prefix.</summary>
    public string Problem { get; }

    /// <summary>"Dxt1 0x31545844" for known formats, "unknown format 0x000000AB" otherwise.</summary>
    public static string FormatName(PixelFormat format) =>
        Enum.IsDefined(format) ? $"{format} 0x{(uint)format:X}" : $"unknown format 0x{(uint)format:X8}";
}
