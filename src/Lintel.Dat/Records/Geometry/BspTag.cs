namespace Lintel.Dat.Records;

/// <summary>
/// BSP node tags: u32 little-endian four-character codes, so the ASCII appears reversed on disk
/// (<see cref="LEAF"/> is stored as bytes <c>46 41 45 4C</c>). In the internal-node tags letter 2 is
/// <c>P</c>/<c>p</c> (positive child present / absent) and letter 4 is <c>N</c>/<c>n</c> (negative child);
/// letter 3 (<c>I</c>/<c>n</c>, in-plane polygons) is a rendering hint that does not change the encoding.
/// </summary>
public static class BspTag
{
    /// <summary>Positive child only.</summary>
    public const uint BPnn = 0x42506E6E;

    /// <summary>Positive child only (in-plane polygons).</summary>
    public const uint BPIn = 0x4250496E;

    /// <summary>Negative child only (in-plane polygons).</summary>
    public const uint BpIN = 0x4270494E;

    /// <summary>Negative child only.</summary>
    public const uint BpnN = 0x42706E4E;

    /// <summary>Positive then negative child (in-plane polygons).</summary>
    public const uint BPIN = 0x4250494E;

    /// <summary>Positive then negative child.</summary>
    public const uint BPnN = 0x42506E4E;

    /// <summary>Leaf node.</summary>
    public const uint LEAF = 0x4C454146;

    /// <summary>Portal node: always positive then negative child.</summary>
    public const uint PORT = 0x504F5254;

    /// <summary>Listed by DatReaderWriter's enum; read as an internal node with no children (both readers' default path).</summary>
    public const uint BPOL = 0x42504F4C;

    /// <summary>Listed by DatReaderWriter's enum; read as an internal node with no children (both readers' default path).</summary>
    public const uint BPFL = 0x4250464C;

    /// <summary>Whether Lintel knows how to parse a node with this tag.</summary>
    public static bool IsKnown(uint tag) => tag switch
    {
        BPnn or BPIn or BpIN or BpnN or BPIN or BPnN or LEAF or PORT or BPOL or BPFL => true,
        _ => false,
    };

    /// <summary>Whether a node with this tag serialises a positive child.</summary>
    public static bool HasPositiveChild(uint tag) => tag is BPnn or BPIn or BPIN or BPnN or PORT;

    /// <summary>Whether a node with this tag serialises a negative child.</summary>
    public static bool HasNegativeChild(uint tag) => tag is BpIN or BpnN or BPIN or BPnN or PORT;

    /// <summary>The tag in its conventional reading (e.g. "LEAF"); non-printable bytes shown as '.'.</summary>
    public static string ToAscii(uint tag)
    {
        Span<char> c = stackalloc char[4];
        for (int i = 0; i < 4; i++)
        {
            byte b = (byte)(tag >> (24 - 8 * i));
            c[i] = b is >= 0x20 and < 0x7F ? (char)b : '.';
        }
        return new string(c);
    }
}
