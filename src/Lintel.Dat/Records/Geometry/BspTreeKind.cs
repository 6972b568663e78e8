namespace Lintel.Dat.Records;

/// <summary>
/// Which of the three BSP encodings a tree uses. The node tag alone does not say what follows it; the bytes of
/// each node depend on the kind of tree being parsed.
/// </summary>
public enum BspTreeKind
{
    /// <summary>CellStruct.CellBSP: planes and leaf indices only.</summary>
    Cell,

    /// <summary>GfxObj / CellStruct PhysicsBSP: adds bounding spheres, leaf solidity and leaf polygon lists.</summary>
    Physics,

    /// <summary>GfxObj / CellStruct DrawingBSP: adds spheres and polygon lists on internal nodes, and portal refs.</summary>
    Drawing,
}
