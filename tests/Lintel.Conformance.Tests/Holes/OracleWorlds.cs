using Lintel.Authoring.Sample;
using Lintel.Samples;
using Lintel.World.Cells;

namespace Lintel.Conformance.Tests.Holes;

/// <summary>A world opened for the oracle: the oracle over its dats, which cells to judge, and what to dispose after.</summary>
public sealed class OpenedWorld(HoleOracle oracle, Func<EnvCell, bool>? keep, IDisposable? owner) : IDisposable
{
    public HoleOracle Oracle { get; } = oracle;

    /// <summary>The cells to pose the eye in and walk from (null: every cell).</summary>
    public Func<EnvCell, bool>? Keep { get; } = keep;

    public void Dispose()
    {
        Oracle.Dispose();
        owner?.Dispose();
    }
}

/// <summary>A world the hole oracle, the first-person walks, the eye-cell and the seam tests run on, by name.</summary>
/// <param name="Name">How the tests and their failures name it.</param>
/// <param name="Open">Builds (if need be) and opens it; the caller disposes it.</param>
public sealed record OracleWorld(string Name, Func<OpenedWorld> Open)
{
    /// <summary>
    /// A world any builder writes into a fresh temporary folder (<c>dir =&gt; HostileWorld.Build(dir)</c>), opened
    /// through its dats as a user's would be, and deleted afterwards.
    /// </summary>
    public static OracleWorld Built(string name, Action<string> build, Func<EnvCell, bool>? keep = null) => new(name, () =>
    {
        var folder = new TempFolder("lintel-oracle-" + name);
        try
        {
            build(folder.Path);
            return new OpenedWorld(HoleOracle.Open(folder.Path), keep, folder);
        }
        catch
        {
            folder.Dispose();
            throw;
        }
    });

    /// <summary>A world folder already on disk (client_cell_1.dat, client_portal.dat): a user's own, left as it is.</summary>
    public static OracleWorld Folder(string name, string folder, Func<EnvCell, bool>? keep = null) =>
        new(name, () => new OpenedWorld(HoleOracle.Open(folder), keep, null));

    public override string ToString() => Name;

    private sealed class TempFolder(string prefix) : IDisposable
    {
        public string Path { get; } = System.IO.Path.Combine(System.IO.Path.GetTempPath(), prefix + "-" + Guid.NewGuid().ToString("N"));

        public void Dispose()
        {
            try { Directory.Delete(Path, true); }
            catch (DirectoryNotFoundException) { }
        }
    }
}

/// <summary>
/// The worlds the oracle runs on. Another world is one line in <see cref="All"/> — a builder delegate
/// (<c>OracleWorld.Built("hostile", dir =&gt; HostileWorld.Build(dir))</c>) or a folder — or, without a rebuild,
/// <c>LINTEL_HOLE_WORLDS=/path/one:/path/two</c> adds world folders by path (named by their folder's name).
/// </summary>
public static class OracleWorlds
{
    /// <summary>The sample world's grid dungeon landblock (SampleIds.Grid).</summary>
    private const ushort GridLandblock = 0x20F0;

    /// <summary>LINTEL_HOLE_FULL=1: the full-size corridor (500 cells) and grid (32×32) instead of CI's small ones.</summary>
    public static bool Full => Environment.GetEnvironmentVariable("LINTEL_HOLE_FULL") == "1";

    /// <summary>The hostile world without its shared corners welded.</summary>
    public const string UnweldedHostile = "hostile-unwelded";

    public static IReadOnlyList<OracleWorld> All { get; } =
    [
        new("sample", () => Host(new SampleWorldOptions { CorridorLength = Full ? 500 : 12 }, null)),
        new("grid", () => Host(new SampleWorldOptions { GridSize = Full ? 32 : 5, CorridorLength = 2 }, c => c.Id.Landblock == GridLandblock)),
        new("holtburg", () =>
        {
            var holtburg = new HoltburgWorld();
            return new OpenedWorld(HoleOracle.Open(holtburg.Directory), null, holtburg);
        }),
        OracleWorld.Built("hostile", dir => Lintel.Authoring.Hostile.HostileWorld.Build(dir)),
        // The same, each cell keeping its own float corners (a few ulps from its neighbour's, as real cells often are):
        // seams must close where cells do not share their points exactly.
        OracleWorld.Built(UnweldedHostile, dir => Lintel.Authoring.Hostile.HostileWorld.Build(dir, null, weldSharedVertices: false)),
        .. FromEnvironment(),
    ];

    /// <summary>Every world's name, for <c>[MemberData]</c>.</summary>
    public static Xunit.TheoryData<string> Names
    {
        get
        {
            var data = new Xunit.TheoryData<string>();
            foreach (var w in All) data.Add(w.Name);
            return data;
        }
    }

    public static OpenedWorld Open(string name) =>
        (All.FirstOrDefault(w => w.Name == name) ?? throw new ArgumentException($"no oracle world '{name}' (known: {string.Join(", ", All.Select(w => w.Name))})")).Open();

    private static OpenedWorld Host(SampleWorldOptions options, Func<EnvCell, bool>? keep)
    {
        var host = new SampleWorldHost(options);
        return new OpenedWorld(new HoleOracle(host.Source, host.Graph, host.Directory), keep, host);
    }

    private static IEnumerable<OracleWorld> FromEnvironment() =>
        (Environment.GetEnvironmentVariable("LINTEL_HOLE_WORLDS") ?? "")
            .Split(':', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries)
            .Select(path => OracleWorld.Folder("folder:" + System.IO.Path.GetFileName(System.IO.Path.TrimEndingDirectorySeparator(path)), path));
}
