// Prints a landblock's EnvCells with their portals and stab lists, from a user's own dats.
// Usage: ListCells <folder with client_cell_1.dat and client_portal.dat> <landblock, e.g. 0xA9B4>
using System.Globalization;
using Lintel.Dat;
using Lintel.World;
using Lintel.World.Sources;

if (args.Length != 2 || !TryParseLandblock(args[1], out ushort landblock))
{
    Console.Error.WriteLine("usage: ListCells <world folder> <landblock, e.g. 0xA9B4>");
    return 2;
}
try
{
    using var source = DatWorldSource.Open(args[0]);
    var graph = new CellGraph(source);
    var block = graph.GetLandblock(landblock);
    if (block == null)
    {
        Console.Error.WriteLine($"ListCells: the world has no landblock 0x{landblock:X4}");
        return 1;
    }
    Console.WriteLine($"landblock 0x{landblock:X4}: {block.EnvCells.Count} EnvCells");
    foreach (var cell in block.EnvCells)
    {
        Console.WriteLine($"{cell.Id}  seen outside: {(cell.SeenOutside ? "yes" : "no")}");
        foreach (var portal in cell.Portals)
            Console.WriteLine(portal.ExitsToOutside ? "  portal → outside" : $"  portal → {portal.OtherCell}");
        Console.WriteLine($"  stab list: {string.Join(" ", cell.StabList)}");
    }
    return 0;
}
catch (Exception e) when (e is DatFormatException or WorldDataException or IOException)
{
    Console.Error.WriteLine($"ListCells: {e.Message}");
    return 1;
}

static bool TryParseLandblock(string text, out ushort value) =>
    text.StartsWith("0x", StringComparison.OrdinalIgnoreCase)
        ? ushort.TryParse(text[2..], NumberStyles.HexNumber, CultureInfo.InvariantCulture, out value)
        : ushort.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out value);
