namespace Lintel.Dat.Container;

/// <summary>The dataset type stored at header offset 0x14C.</summary>
public enum DatKind : uint
{
    /// <summary>client_portal.dat and client_highres.dat (geometry, textures, the Region).</summary>
    Portal = 1,

    /// <summary>client_cell_1.dat (landblocks, landblock infos, EnvCells).</summary>
    Cell = 2,

    /// <summary>client_local_English.dat (strings, fonts).</summary>
    Local = 3,
}
