using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Scenarios;

/// <summary>How a walk decides which cell the body is in after a move.</summary>
public enum MembershipMode
{
    /// <summary>Retail: the cell is carried through the sweep and committed once (the latch). What a <see cref="PhysicsBody"/> does.</summary>
    Swept,

    /// <summary>
    /// The bug retail does not have, kept only so tests and benchmarks can show the difference: after every tick the
    /// cell is re-derived from the final resting position by a static point-in-cell search (<see cref="StaticRederiveBaseline"/>).
    /// </summary>
    StaticRederive,
}

/// <summary>
/// The comparison baseline: what a client that re-derives the cell from the resting position does (the study's
/// acdream defect). After each tick it searches the body's landblock for an EnvCell containing the foot centre,
/// else takes the land cell under it, and when that differs from the body's swept cell it moves the body there
/// through placement (retail's teleport path, the only public way to set a cell from scratch). Never used by the
/// engine itself.
/// </summary>
public sealed class StaticRederiveBaseline
{
    private readonly CellGraph _graph;
    private readonly PhysicsBody _body;

    public StaticRederiveBaseline(CellGraph graph, PhysicsBody body)
    {
        _graph = graph;
        _body = body;
    }

    /// <summary>Re-derivations that disagreed with the swept cell (and so moved the body).</summary>
    public int Overrides { get; private set; }

    /// <summary>Call after every tick of the body.</summary>
    public void AfterTick()
    {
        var p = _body.Position;
        if (_body.Cell == null || StaticCellAt(p) is not { } rederived || rederived.Id == _body.Cell.Id) return;
        Overrides++;
        var origin = p.Frame.Origin - LandDefs.GetBlockOffset(p.Cell, rederived.Id);
        try
        {
            _body.Place(new Position(rederived.Id, new AFrame(origin, p.Frame.Orientation)), keepVelocity: true);
        }
        catch (PlacementException)
        {
            // The re-derived cell cannot hold the body here: the baseline keeps the swept answer this tick.
        }
    }

    /// <summary>The baseline's static resolution: an EnvCell of the landblock containing the foot centre, else the land cell under it.</summary>
    private ObjCell? StaticCellAt(Position p)
    {
        var foot = p.Frame.LocalToGlobal(_body.Shape.Foot.Center);
        var block = _graph.GetLandblock(p.Cell.Landblock);
        if (block == null) return null;
        foreach (var env in block.EnvCells)
            if (env.PointInCell(foot)) return env;
        var id = p.Cell;
        var origin = p.Frame.Origin;
        return LandDefs.AdjustToOutside(ref id, ref origin) ? _graph.GetLandCell(id) : null;
    }
}
