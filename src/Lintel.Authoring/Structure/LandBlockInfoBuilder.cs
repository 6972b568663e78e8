using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring;

/// <summary>
/// Collects the structures and static objects of one landblock into its LandBlockInfo (0xXXYYFFFE). The
/// structures' cells must together number 0x0100 … 0x0100 + NumCells − 1 without gaps or overlaps (the format
/// only stores the count); buildings are listed in the order their structures are added.
/// </summary>
public sealed class LandBlockInfoBuilder
{
    private readonly List<BuiltStructure> _structures = [];
    private readonly List<Stab> _objects = [];

    public LandBlockInfoBuilder(ushort landblock) => Landblock = landblock;

    public ushort Landblock { get; }

    public LandBlockInfoBuilder Add(BuiltStructure structure)
    {
        if (structure.Landblock != Landblock)
            throw new ArgumentException($"structure '{structure.Name}' belongs to landblock 0x{structure.Landblock:X4}, not 0x{Landblock:X4}");
        _structures.Add(structure);
        return this;
    }

    /// <summary>A static object (GfxObj or Setup id) at a landblock-local frame.</summary>
    public LandBlockInfoBuilder AddObject(uint modelId, Frame frame)
    {
        _objects.Add(new Stab(modelId, frame));
        return this;
    }

    public LandBlockInfo Build()
    {
        int next = CellDatIds.FirstEnvCellPart;
        foreach (var s in _structures.OrderBy(s => s.FirstCellPart))
        {
            if (s.FirstCellPart != next)
                throw new InvalidOperationException($"structure '{s.Name}' starts at cell 0x{s.FirstCellPart:X4} but the next free cell part is 0x{next:X4}: a landblock's cells must be numbered from 0x0100 without gaps or overlaps");
            next += s.Cells.Count;
        }
        return new LandBlockInfo
        {
            Id = CellDatIds.LandBlockInfoId((byte)(Landblock >> 8), (byte)Landblock),
            NumCells = (uint)(next - CellDatIds.FirstEnvCellPart),
            Objects = [.. _objects],
            Buildings = [.. _structures.Where(s => s.Building != null).Select(s => s.Building!)],
        };
    }
}
