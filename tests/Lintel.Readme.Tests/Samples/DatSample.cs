using Lintel.Dat.Container;
using Lintel.Dat.Records;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Dat/README.md.</summary>
internal static class DatSample
{
    public static void Run(string worldDirectory)
    {
        // README:begin
        using var cellDat = DatFile.Open(Path.Combine(worldDirectory, "client_cell_1.dat"));
        var cell = cellDat.ReadRecord<EnvCell>(0xA9B40100);
        Console.WriteLine($"0x{cell.Id:X8}: environment 0x{cell.EnvironmentFullId:X8}, {cell.Portals.Length} portals");
        for (int i = 0; i < cell.Portals.Length; i++)
            Console.WriteLine(cell.PortalTargetFullId(i) is { } other ? $"  portal to 0x{other:X8}" : "  portal to the outside");
        Console.WriteLine($"  stab list: {string.Join(", ", cell.VisibleCells.Select((_, i) => $"0x{cell.VisibleCellFullId(i):X8}"))}");
        Console.WriteLine($"  seen outside: {cell.SeenOutside}");
        // README:end
    }
}
