using Lintel.Authoring.Hostile;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Samples;

/// <summary>
/// The hostile world (<see cref="HostileWorld"/>: leaning, sloped and 3–12-sided portals, doorway slabs, a hatch over a
/// lip cell, concave rooms, window panes, rooms stacked three high) built into a temporary folder and opened through its
/// dats, as <see cref="SampleWorldHost"/> does the sample world: <c>using var w = new HostileWorldHost();</c>.
/// </summary>
internal sealed class HostileWorldHost : IDisposable
{
    public HostileWorldHost()
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-hostile-" + Guid.NewGuid().ToString("N"));
        Manifest = HostileWorld.Build(Directory);
        Source = DatWorldSource.Open(Directory);
        Graph = new CellGraph(Source);
    }

    public string Directory { get; }
    public WorldManifest Manifest { get; }
    public DatWorldSource Source { get; }
    public CellGraph Graph { get; }

    /// <summary>The landblocks the world's cell dat holds (the buildings' 0xB0B0 and its eight flat neighbours).</summary>
    public IReadOnlyList<ushort> Landblocks => [.. Source.LandblockIds()];

    /// <summary>The places on either side of each portal, as (portal, first side, second side): <c>house.slab-front</c>, <c>house.slab-front.hall</c>, <c>house.slab-front.slab</c>.</summary>
    public IEnumerable<(string Portal, ManifestPlace A, ManifestPlace B)> PortalSides() =>
        Manifest.Places.Where(p => p.Name.Count(c => c == '.') == 2)
            .GroupBy(p => p.Name[..p.Name.LastIndexOf('.')])
            .Where(g => g.Count() == 2)
            .Select(g => (g.Key, g.First(), g.Last()));

    public void Dispose()
    {
        Source.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}
