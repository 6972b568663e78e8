using Lintel.Dat.Records;
using Lintel.Physics;
using Lintel.Render;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Viewer;

/// <summary>
/// A world folder opened for the viewer: its dats, the one <see cref="CellGraph"/> every session shares, the
/// manifest's named places, the body Setup sessions walk with and the assets the page draws (read from the source's
/// one <see cref="DatWorldSource.Records"/>, so the graph's budget covers them).
/// </summary>
public sealed class ViewerWorld : IDisposable
{
    private ViewerWorld(string directory, DatWorldSource source, WorldManifest? manifest, Setup bodySetup)
    {
        Directory = directory;
        Source = source;
        Manifest = manifest;
        Graph = new CellGraph(source);
        Assets = new DatAssetSource(source.Records); // the records physics reads, charged to the graph's budget
        BodySetup = bodySetup;
        BodyShape = BodyShape.FromSetup(bodySetup);
        Landblocks = source.LandblockIds().ToArray();
        foreach (var lb in Landblocks)
        {
            var info = CellId.FromParts((byte)(lb >> 8), (byte)lb, CellId.LandBlockInfoPart);
            if (source.Cell.Contains(info)) EnvCellCount += (int)source.Cell.ReadRecord<LandBlockInfo>(info).NumCells;
        }
    }

    /// <summary>Opens <paramref name="directory"/> (client_cell_1.dat, client_portal.dat and, if present, manifest.json).</summary>
    /// <exception cref="WorldDataException">The dats or the manifest are not a usable world (no body Setup, bad records).</exception>
    public static ViewerWorld Open(string directory)
    {
        var source = DatWorldSource.Open(directory);
        try
        {
            var manifest = WorldManifest.TryLoadFrom(directory);
            uint setupId = manifest?.BodySetup ?? WorldManifest.DefaultBodySetup;
            if (setupId >> 24 != 0x02)
                throw new WorldDataException($"{directory}: body Setup 0x{setupId:X8} is not a Setup id (0x02……)");
            if (!source.Portal.Contains(setupId)) throw new WorldDataException($"{source.Portal.Path}: no body Setup 0x{setupId:X8}");
            return new ViewerWorld(directory, source, manifest, source.Records.Get<Setup>(setupId));
        }
        catch
        {
            source.Dispose();
            throw;
        }
    }

    public string Directory { get; }
    public DatWorldSource Source { get; }
    public WorldManifest? Manifest { get; }
    public CellGraph Graph { get; }
    public DatAssetSource Assets { get; }
    public Setup BodySetup { get; }
    public BodyShape BodyShape { get; }

    /// <summary>The landblocks that have a LandBlock record.</summary>
    public IReadOnlyList<ushort> Landblocks { get; }

    /// <summary>EnvCells over all landblocks (their LandBlockInfos' counts).</summary>
    public int EnvCellCount { get; }

    public void Dispose() => Source.Dispose();
}

/// <summary>Hex or decimal 32-bit ids, as the CLI accepts them.</summary>
internal static class CellIdLike
{
    public static bool TryParseHex(string text, out uint value)
    {
        var s = text.Trim();
        return s.StartsWith("0x", StringComparison.OrdinalIgnoreCase)
            ? uint.TryParse(s.AsSpan(2), System.Globalization.NumberStyles.AllowHexSpecifier, System.Globalization.CultureInfo.InvariantCulture, out value)
            : uint.TryParse(s, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out value);
    }
}
