using Lintel.World.Cells;

namespace Lintel.World.Sources;

/// <summary>Where a <see cref="CellGraph"/> gets landblocks from. Implementations must be safe to call from several threads.</summary>
public interface IWorldSource
{
    /// <summary>Builds the landblock 0xXXYY, or returns null if the world has no such landblock.</summary>
    Landblock? LoadLandblock(ushort landblock);
}
