using Lintel.Tools.Survey;
using Lintel.World;
using Lintel.World.Sources;
using Xunit;

namespace Lintel.Authoring.Tests;

/// <summary>
/// Issue 24, item 3: a CellGraph, a DatWorldSource and its DatFiles used after the source is disposed throw
/// ObjectDisposedException; before the fix a lookup that had to read the dat died with an access violation (the whole
/// process, no catch). The README's loader pattern (the caller keeps the source as long as the graph) is the safe one.
/// </summary>
public class LifetimeTests(SampleWorldFixture world) : IClassFixture<SampleWorldFixture>
{
    /// <summary>The natural loader the README warns about: the source is disposed when the function returns.</summary>
    private static CellGraph LoadGraphTheUnsafeWay(string directory)
    {
        using var source = DatWorldSource.Open(directory);
        return new CellGraph(source);
    }

    [Fact]
    public void AGraphWhoseSourceWasDisposedThrowsObjectDisposedOnItsNextLoad()
    {
        var graph = LoadGraphTheUnsafeWay(world.Directory);
        Assert.Throws<ObjectDisposedException>(() => graph.GetLandblock(0xA9B4));
        Assert.Throws<ObjectDisposedException>(() => graph.GetVisible(new CellId(0xA9B40100)));
        Assert.Throws<ObjectDisposedException>(() => graph.GetEnvCell(new CellId(0xA9B40101)));
        Assert.Throws<ObjectDisposedException>(() => graph.GetLandCell(new CellId(0xA9B40001)));
        Assert.Throws<ObjectDisposedException>(() => graph.GetLandblock(0xA9B4)); // a failed load is not cached as a result
    }

    [Fact]
    public void ASourceAndItsDatsThrowObjectDisposedOnceDisposed()
    {
        var source = DatWorldSource.Open(world.Directory);
        var cell = source.Cell;
        var portal = source.Portal;
        source.Dispose();
        Assert.Throws<ObjectDisposedException>(() => source.LoadLandblock(0xA9B4));
        Assert.Throws<ObjectDisposedException>(() => source.LandblockIds().ToList());
        Assert.Throws<ObjectDisposedException>(() => LandblockSurvey.Stream(source).ToList());
        Assert.Throws<ObjectDisposedException>(() => LandblockSurvey.Take(source, 0xA9B4));
        Assert.Throws<ObjectDisposedException>(() => WorldCensus.Take(source));
        Assert.Throws<ObjectDisposedException>(() => cell.ReadBytes(0xA9B4FFFF));
        Assert.Throws<ObjectDisposedException>(() => portal.Contains(0x02000001));
    }

    [Fact]
    public void WhatTheGraphLoadedBeforeTheSourceWasDisposedStaysReadable()
    {
        var source = DatWorldSource.Open(world.Directory);
        var graph = new CellGraph(source);
        var block = graph.GetLandblock(0xA9B4)!;
        source.Dispose();
        // A loaded landblock is plain objects: it reads no dat.
        Assert.Same(block, graph.GetLandblock(0xA9B4));
        Assert.NotNull(graph.GetVisible(new CellId(0xA9B40100)));
        Assert.Throws<ObjectDisposedException>(() => graph.GetLandblock(0xAAB5)); // not loaded yet: needs the dat
    }

    [Fact]
    public void TheSafeLoaderKeepsTheSourceAsLongAsTheGraph()
    {
        using var loaded = LoadedWorld.Open(world.Directory);
        Assert.NotNull(loaded.Graph.GetLandblock(0xAAB5));
    }

    /// <summary>The README's pattern: one owner holds the source and the graph built on it, and disposes the source last.</summary>
    private sealed class LoadedWorld : IDisposable
    {
        private LoadedWorld(DatWorldSource source)
        {
            Source = source;
            Graph = new CellGraph(source);
        }

        public DatWorldSource Source { get; }
        public CellGraph Graph { get; }

        public static LoadedWorld Open(string directory) => new(DatWorldSource.Open(directory));

        public void Dispose() => Source.Dispose();
    }
}
