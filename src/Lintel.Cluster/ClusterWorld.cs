using Lintel.Physics;
using Lintel.Scenarios;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Cluster;

/// <summary>
/// The world every silo and the coordinator of a run hold alike: the landblock whose terrain <see cref="CrowdRun"/>
/// clones, and the shape of its bodies. Each machine builds its own from the same files; a region's results are
/// the same on any of them.
/// </summary>
public sealed class ClusterWorld
{
    public ClusterWorld(Landblock source, BodyShape shape)
    {
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(shape);
        Source = source;
        Shape = shape;
    }

    /// <summary>The landblock whose terrain is cloned over the run's square of landblocks.</summary>
    public Landblock Source { get; }

    /// <summary>Every body's collision shape.</summary>
    public BodyShape Shape { get; }

    /// <summary>The run's world as a cell graph of this process (a region's own: a graph is not shared across runs).</summary>
    internal CellGraph NewGraph(ClusterScenario scenario) =>
        new(Terrain(scenario), new CellGraphOptions { MemoryBudgetBytes = long.MaxValue });

    internal ClonedTerrainWorld Terrain(ClusterScenario scenario) => new(Source, Origin, Origin, CrowdRun.ColumnsFor(scenario.Landblocks));

    /// <summary>The south-west landblock's x and y (as <see cref="CrowdRun"/> lays the world out).</summary>
    internal const byte Origin = 0x40;

    /// <summary>The scenario's bodies placed as <see cref="CrowdRun"/> places them (one thread: placement order is body order).</summary>
    internal CrowdRun Seed(ClusterScenario scenario) => new(Source, Shape, scenario.Bodies, scenario.Landblocks, workers: 1, scenario.Seed);
}
