using System.Globalization;
using System.Runtime.CompilerServices;

namespace Lintel.World;

/// <summary>
/// An objcell id 0xXXYYcccc: landblock X (west→east) in bits 31–24, landblock Y (south→north) in 23–16,
/// the cell part in 15–0. Cell parts 0x0001–0x0040 are outdoor land cells (1 + 8·cx + cy), 0x0100–0xFFFD
/// EnvCells, 0xFFFE the landblock info and 0xFFFF the landblock itself.
/// </summary>
public readonly record struct CellId(uint Value) : IComparable<CellId>
{
    public const ushort FirstEnvCell = 0x0100;
    public const ushort LastEnvCell = 0xFFFD;
    public const ushort LandBlockInfoPart = 0xFFFE;
    public const ushort LandBlockPart = 0xFFFF;
    public const ushort FirstLandCell = 0x0001;
    public const ushort LastLandCell = 0x0040;

    public static CellId None => default;

    public byte LandblockX => (byte)(Value >> 24);
    public byte LandblockY => (byte)(Value >> 16);

    /// <summary>
    /// The landblock part 0xXXYY, a <see cref="ushort"/> (what <see cref="CellGraph.GetLandblock"/> takes): print it
    /// as hex, <c>$"0x{id.Landblock:X4}"</c>, as Lintel prints every id, or print <see cref="LandBlockId"/>.
    /// </summary>
    public ushort Landblock => (ushort)(Value >> 16);

    /// <summary>The cell part (low 16 bits).</summary>
    public ushort CellPart => (ushort)Value;

    /// <summary>Outdoor land cell (0x0001–0x0040). Retail decides indoor vs outdoor by cell part &lt; 0x100.</summary>
    public bool IsLandCell => CellPart is >= FirstLandCell and <= LastLandCell;

    /// <summary>Interior cell: a building room, cellar or dungeon room (0x0100–0xFFFD).</summary>
    public bool IsEnvCell => CellPart is >= FirstEnvCell and <= LastEnvCell;

    /// <summary>Retail's outdoor test: the cell part is below 0x100.</summary>
    public bool IsOutdoor => CellPart < FirstEnvCell;

    /// <summary>ACE/retail <c>cell_in_range</c>: 0xFFFF, 0x0001–0x0040 or 0x0100–0xFFFD.</summary>
    public bool IsInRange => CellPart == LandBlockPart || IsLandCell || IsEnvCell;

    /// <summary>East index (0..7) of a land cell inside its landblock.</summary>
    public int LandCellX => (CellPart - 1) / 8;

    /// <summary>North index (0..7) of a land cell inside its landblock.</summary>
    public int LandCellY => (CellPart - 1) % 8;

    /// <summary>Global land-cell x (lcoord): 8·blockX + cx, 0..2039.</summary>
    public int GlobalCellX => LandblockX * LandDefs.CellsPerBlock + LandCellX;

    /// <summary>Global land-cell y (lcoord): 8·blockY + cy, 0..2039.</summary>
    public int GlobalCellY => LandblockY * LandDefs.CellsPerBlock + LandCellY;

    /// <summary>The landblock record id 0xXXYYFFFF.</summary>
    public CellId LandBlockId => new((Value & 0xFFFF0000) | LandBlockPart);

    /// <summary>The landblock-info record id 0xXXYYFFFE.</summary>
    public CellId LandBlockInfoId => new((Value & 0xFFFF0000) | LandBlockInfoPart);

    /// <summary>Another cell part in the same landblock (widens a u16 reference from the dat).</summary>
    public CellId WithCellPart(ushort part) => new((Value & 0xFFFF0000) | part);

    public static CellId FromParts(byte blockX, byte blockY, ushort cellPart) => new(((uint)blockX << 24) | ((uint)blockY << 16) | cellPart);

    /// <summary>The land cell (cx, cy), each 0..7, of a landblock: cell part 1 + 8·cx + cy.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public static CellId LandCell(byte blockX, byte blockY, int cx, int cy)
    {
        if ((uint)cx >= LandDefs.CellsPerBlock || (uint)cy >= LandDefs.CellsPerBlock)
            throw new ArgumentOutOfRangeException(nameof(cx), $"land cell ({cx}, {cy}) is outside 0..7");
        return FromParts(blockX, blockY, (ushort)(1 + 8 * cx + cy));
    }

    /// <summary>The land cell at global lcoord (gx, gy); false outside 0..2039.</summary>
    public static bool TryFromGlobalCell(int gx, int gy, out CellId id)
    {
        if ((uint)gx >= LandDefs.LandLength || (uint)gy >= LandDefs.LandLength)
        {
            id = None;
            return false;
        }
        id = LandCell((byte)(gx >> 3), (byte)(gy >> 3), gx & 7, gy & 7);
        return true;
    }

    public int CompareTo(CellId other) => Value.CompareTo(other.Value);

    public override string ToString() => $"0x{Value:X8}";

    /// <summary>Parses "0xA9B40170" (hex) or a decimal number.</summary>
    public static bool TryParse(string? text, out CellId id)
    {
        id = None;
        if (string.IsNullOrWhiteSpace(text)) return false;
        var s = text.Trim();
        bool ok = s.StartsWith("0x", StringComparison.OrdinalIgnoreCase)
            ? uint.TryParse(s.AsSpan(2), NumberStyles.AllowHexSpecifier, CultureInfo.InvariantCulture, out var v)
            : uint.TryParse(s, NumberStyles.None, CultureInfo.InvariantCulture, out v);
        if (ok) id = new CellId(v);
        return ok;
    }

    public static implicit operator uint(CellId id) => id.Value;
}
