using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat.Container;

namespace Lintel.Readme.Tests.Samples;

/// <summary>The example of src/Lintel.Authoring/README.md.</summary>
internal static class AuthoringSample
{
    public static BuiltStructure Run(string cellDatPath)
    {
        // README:begin
        var s = new StructureBuilder("shed", landblock: 0xA9B4, firstCellPart: 0x0100, environmentId: 0x0D000100,
            placement: Placement.At(new Vector3(96, 90, 40), yawDegrees: 30));
        var porch = s.AddRoom("porch", new Box3(new(-1.5f, 0, 0), new(1.5f, 3, 3)));
        var store = s.AddRoom("store", new Box3(new(-3, 3, 0), new(3, 8, 3.2f)));
        s.Connect(porch, store, Opening.Door());
        s.AddExit(porch, Face.South, Opening.Door());
        BuiltStructure shed = s.Build(); // EnvCells with portals, stab lists and all three BSPs, plus their Environment

        using var cells = DatEditor.Create(cellDatPath, DatKind.Cell, blockSize: 256);
        foreach (var record in shed.CellDatRecords) cells.Put(record);
        cells.Commit(); // written beside the target and renamed into place
        Console.WriteLine($"porch 0x{shed.CellId("porch"):X8}, store 0x{shed.CellId("store"):X8}");
        // README:end
        return shed;
    }
}
