namespace Lintel.World.Cells;

/// <summary>What a <see cref="CellObject"/> is.</summary>
public enum CellObjectKind : byte
{
    /// <summary>A static object of the cell (an EnvCell's own, or an outdoor one standing in a land cell).</summary>
    Static,

    /// <summary>A moving body shadowed into the cell (retail <c>shadow_object_list</c>).</summary>
    Body,
}

/// <summary>
/// One object a cell holds, for drawing (retail <c>CObjCell::object_list</c> and <c>shadow_object_list</c>): its
/// model (a GfxObj 0x01…… or Setup 0x02……), where it stands and which cell's list it came from. A body shadowed
/// into several cells appears in each of them, so each of those cells' draws can clip it to that cell's region.
/// </summary>
/// <param name="Cell">The cell whose list holds the object.</param>
/// <param name="Landblock">The landblock (0xXXYY) whose frame <paramref name="Frame"/> is in.</param>
/// <param name="Scale">Uniform scale of the model.</param>
/// <param name="Radius">A body's cylinder radius (its Setup's), for a stand-in when the model has nothing to draw; 0 for statics.</param>
/// <param name="Height">A body's height (its Setup's); 0 for statics.</param>
/// <param name="Owner">The object behind the entry (a body), so a caller can tell its own body from others; null for statics.</param>
public readonly record struct CellObject(CellObjectKind Kind, uint ModelId, CellId Cell, ushort Landblock, AFrame Frame, float Scale, float Radius, float Height, object? Owner);

/// <summary>
/// Where the moving objects of cells come from (retail <c>CObjCell::shadow_object_list</c>): a physics registry
/// implements it, so visibility can list the bodies of the cells it draws without depending on physics.
/// Implementations must not allocate once warm; callers call them from one thread at a time per registry.
/// </summary>
public interface IShadowObjectSource
{
    /// <summary>Appends the objects shadowed into <paramref name="cell"/>, with <see cref="CellObject.Cell"/> = <paramref name="cell"/>.</summary>
    void AddShadowObjects(CellId cell, List<CellObject> into);

    /// <summary>Appends every cell that holds at least one shadowed object (so a landscape pass asks only those).</summary>
    void AddOccupiedCells(List<CellId> into);
}
