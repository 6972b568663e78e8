namespace Lintel.Dat.Records;

/// <summary>
/// Id arithmetic of the cell dat (spec §5): an id is <c>0xXXYYcccc</c> with XX the landblock's X (east),
/// YY its Y (north) and cccc the cell part. Cell-dat records store many ids as u16 values that the format
/// widens with a fixed type prefix (surfaces, environments) or with the landblock part of the referring id
/// (cells). Pure id arithmetic, no world logic.
/// </summary>
public static class CellDatIds
{
    /// <summary>Cell part of a <see cref="LandBlock"/> id.</summary>
    public const ushort LandBlockCellPart = 0xFFFF;

    /// <summary>Cell part of a <see cref="LandBlockInfo"/> id.</summary>
    public const ushort LandBlockInfoCellPart = 0xFFFE;

    /// <summary>Cell part of the first <see cref="EnvCell"/> of a landblock.</summary>
    public const ushort FirstEnvCellPart = 0x0100;

    /// <summary>Highest valid <see cref="EnvCell"/> cell part.</summary>
    public const ushort LastEnvCellPart = 0xFFFD;

    /// <summary>The iteration record present in every dat; its low 16 bits look like a land cell but it is not one.</summary>
    public const uint IterationRecordId = 0xFFFF0001;

    /// <summary>Type prefix of Surface ids (0x08……).</summary>
    public const uint SurfacePrefix = 0x08000000;

    /// <summary>Type prefix of Environment ids (0x0D……).</summary>
    public const uint EnvironmentPrefix = 0x0D000000;

    /// <summary>The u16 cell reference meaning "the outside" in portals.</summary>
    public const ushort OutsideCell = 0xFFFF;

    /// <summary>The landblock part (high 16 bits, low 16 bits zero) of any cell-dat id.</summary>
    public static uint LandblockPart(uint id) => id & 0xFFFF0000u;

    /// <summary>The cell part (low 16 bits) of a cell-dat id.</summary>
    public static ushort CellPart(uint id) => (ushort)id;

    /// <summary>Landblock X (bits 31–24).</summary>
    public static byte LandblockX(uint id) => (byte)(id >> 24);

    /// <summary>Landblock Y (bits 23–16).</summary>
    public static byte LandblockY(uint id) => (byte)(id >> 16);

    /// <summary>Builds <c>0xXXYYcccc</c>.</summary>
    public static uint Make(byte landblockX, byte landblockY, ushort cellPart) =>
        ((uint)landblockX << 24) | ((uint)landblockY << 16) | cellPart;

    /// <summary>Id of the landblock's terrain record, <c>0xXXYYFFFF</c>.</summary>
    public static uint LandBlockId(byte landblockX, byte landblockY) => Make(landblockX, landblockY, LandBlockCellPart);

    /// <summary>Id of the landblock's object/building record, <c>0xXXYYFFFE</c>.</summary>
    public static uint LandBlockInfoId(byte landblockX, byte landblockY) => Make(landblockX, landblockY, LandBlockInfoCellPart);

    /// <summary>True for <c>0xXXYYFFFF</c>.</summary>
    public static bool IsLandBlockId(uint id) => CellPart(id) == LandBlockCellPart;

    /// <summary>True for <c>0xXXYYFFFE</c>.</summary>
    public static bool IsLandBlockInfoId(uint id) => CellPart(id) == LandBlockInfoCellPart;

    /// <summary>True for <c>0xXXYYnnnn</c> with nnnn in 0x0100..0xFFFD (the iteration record excluded).</summary>
    public static bool IsEnvCellId(uint id) =>
        id != IterationRecordId && CellPart(id) >= FirstEnvCellPart && CellPart(id) <= LastEnvCellPart;

    /// <summary>Full Surface id of a stored u16: <c>0x08000000 | value</c>.</summary>
    public static uint SurfaceId(ushort value) => SurfacePrefix | value;

    /// <summary>Full Environment id of a stored u16: <c>0x0D000000 | value</c>.</summary>
    public static uint EnvironmentId(ushort value) => EnvironmentPrefix | value;

    /// <summary>
    /// Widens a u16 cell reference with the landblock part of <paramref name="referringId"/> (any id in the
    /// same landblock). Does not treat <see cref="OutsideCell"/> specially; callers check that sentinel first.
    /// </summary>
    public static uint CellId(uint referringId, ushort cellPart) => LandblockPart(referringId) | cellPart;
}
