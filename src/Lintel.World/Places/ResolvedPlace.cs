using Lintel.World.Cells;

namespace Lintel.World;

/// <summary>
/// A named place found in a world (<see cref="CellGraph.ResolvePlace(WorldManifest, string)"/>): the cell the world
/// has for it and the position to place a body at, <c>body.Place(resolved.Position)</c>.
/// </summary>
/// <param name="Name">The place's name, as the manifest spells it.</param>
/// <param name="Cell">The place's cell in this world (its landblock loaded).</param>
/// <param name="Position">The place's cell and landblock-local point.</param>
public sealed record ResolvedPlace(string Name, ObjCell Cell, Position Position);
