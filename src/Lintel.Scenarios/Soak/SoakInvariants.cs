using System.Numerics;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Scenarios.Soak;

/// <summary>What a soak checks after every tick of every body.</summary>
public enum SoakViolationKind
{
    /// <summary>A sphere reaches more than 1 mm into solid geometry (<see cref="Penetration.Measure"/>).</summary>
    Penetration,

    /// <summary>The committed cell does not contain the foot centre, not even within 1 mm of its boundary.</summary>
    CellDoesNotContainFoot,

    /// <summary>The cell changed, but the foot centre's path crossed no portal or land-cell edge from the old cell to the new one.</summary>
    ChangeWithoutCrossing,

    /// <summary>A position, orientation, velocity or contact plane holds a NaN or an infinity.</summary>
    NotFinite,

    /// <summary>Outdoors, the foot centre is under the terrain surface (less the water a body may sink into).</summary>
    BelowTerrain,

    /// <summary>PView, rooted at the cell a viewer learnt from the body's CellChanged events, is not rooted at the body's cell.</summary>
    PViewRootMismatch,

    /// <summary>A body standing still on the ground (no velocity, no walk) changed cell.</summary>
    StandingChangedCell,

    /// <summary>The caller's own invariant (<see cref="SoakOptions.CustomInvariant"/>).</summary>
    Custom,
}

/// <summary>One broken invariant.</summary>
public sealed record SoakFinding(SoakViolationKind Kind, string Detail);

/// <summary>A body's state going into a tick, as the invariants need it.</summary>
public readonly record struct SoakTickStart(Position Position, Vector3 Velocity, bool OnWalkable, Vector3 Walk);

/// <summary>
/// The soak's invariants over one body's tick. One instance per thread (it owns a <see cref="PView"/>). The limits:
/// 1 mm of penetration, 1 mm outside the committed cell's boundary, a crossing within the length of the requested
/// move of the path (see <see cref="CellCrossing"/>).
/// </summary>
public sealed class SoakInvariants
{
    /// <summary>How far into geometry or outside a cell a foot may be before it counts.</summary>
    public const float Tolerance = 0.001f;

    private readonly CellGraph _graph;
    private readonly PView _pview;

    public SoakInvariants(CellGraph graph)
    {
        _graph = graph;
        _pview = new PView(graph);
    }

    /// <summary>Checks <paramref name="body"/> after a tick that started in <paramref name="start"/>; <paramref name="viewerCell"/> is the cell a viewer following its CellChanged events holds.</summary>
    public void Check(PhysicsBody body, SoakTickStart start, CellId viewerCell, List<SoakFinding> findings)
    {
        var pos = body.Position;
        if (!Finite(body, out var what))
        {
            findings.Add(new SoakFinding(SoakViolationKind.NotFinite, what));
            return; // nothing else can be measured on NaN
        }
        var cell = body.CellId;
        var foot = pos.Frame.LocalToGlobal(body.Shape.Foot.Center);
        var footBefore = start.Position.Frame.LocalToGlobal(body.Shape.Foot.Center);

        float pen = Penetration.Measure(_graph, body);
        if (pen > Tolerance) findings.Add(new SoakFinding(SoakViolationKind.Penetration, $"{pen * 1000:F2} mm into geometry in {cell} at {WalkRecord.Fmt(pos.Origin)}"));

        float outside = OutsideDistance(cell, foot);
        if (outside > Tolerance) findings.Add(new SoakFinding(SoakViolationKind.CellDoesNotContainFoot, $"foot centre {WalkRecord.Fmt(foot)} is {outside * 1000:F1} mm outside {cell}"));

        if (cell != start.Position.Cell)
        {
            float tol = (body.LastSweep.Ran ? body.LastSweep.RequestedOffset.Length() : 0) + 0.02f;
            if (!CellCrossing.Explains(_graph, start.Position.Cell, footBefore, cell, foot, tol))
                findings.Add(new SoakFinding(SoakViolationKind.ChangeWithoutCrossing, $"{start.Position.Cell} → {cell}: the foot's path {WalkRecord.Fmt(footBefore)} → {WalkRecord.Fmt(foot)} crosses no portal or land-cell edge between them"));
            if (start.OnWalkable && start.Velocity == Vector3.Zero && start.Walk == Vector3.Zero)
                findings.Add(new SoakFinding(SoakViolationKind.StandingChangedCell, $"{start.Position.Cell} → {cell} while standing still"));
        }

        float below = DepthBelowTerrain(body);
        if (below > Tolerance) findings.Add(new SoakFinding(SoakViolationKind.BelowTerrain, $"foot centre {below * 1000:F1} mm under the ground (less any water) in {cell} at {WalkRecord.Fmt(foot)}"));

        var eye = pos.Origin + new Vector3(0, 0, MathF.Max(body.Shape.Height, 1) * 0.9f);
        var yaw = MathF.Atan2(start.Walk.X, start.Walk.Y) * 180 / MathF.PI;
        var plan = _pview.BuildFrame(new Camera(pos.Cell.Landblock, eye, float.IsFinite(yaw) ? yaw : 0, -8, 70, 16f / 9), viewerCell);
        if (plan.Root != cell) findings.Add(new SoakFinding(SoakViolationKind.PViewRootMismatch, $"PView rooted at {plan.Root}, the body is in {cell}"));
    }

    /// <summary>Outdoors, how far (metres) the foot centre lies under the terrain surface less the water it may sink into; 0 when above it or indoors.</summary>
    public float DepthBelowTerrain(PhysicsBody body)
    {
        var cell = body.CellId;
        if (!cell.IsLandCell || _graph.GetLandCell(cell) is not { } land) return 0;
        var foot = body.Position.Frame.LocalToGlobal(body.Shape.Foot.Center);
        var t = land.TriangleAt(foot.X, foot.Y);
        float ground = t.PlaneHeightAt(foot.X, foot.Y) - land.Water.DepthAt(foot.X, foot.Y);
        return MathF.Max(0, ground - foot.Z);
    }

    /// <summary>How far (metres) a landblock-local point lies outside a cell: 0 inside or on its boundary.</summary>
    public float OutsideDistance(CellId id, Vector3 point)
    {
        switch (_graph.GetVisible(id))
        {
            case EnvCell env:
                {
                    var local = env.Frame.GlobalToLocal(point);
                    float worst = 0;
                    var nodes = env.Structure.CellBsp.Nodes;
                    int i = nodes.Length == 0 ? -1 : 0;
                    while (i >= 0)
                    {
                        ref readonly var n = ref nodes[i];
                        worst = MathF.Max(worst, -(Vector3.Dot(n.Normal, local) + n.D));
                        i = n.Positive;
                    }
                    return worst;
                }
            case LandCell:
                {
                    float x0 = id.LandCellX * LandDefs.CellLength, y0 = id.LandCellY * LandDefs.CellLength;
                    float dx = MathF.Max(0, MathF.Max(x0 - point.X, point.X - (x0 + LandDefs.CellLength)));
                    float dy = MathF.Max(0, MathF.Max(y0 - point.Y, point.Y - (y0 + LandDefs.CellLength)));
                    return MathF.Max(dx, dy);
                }
            default:
                return float.PositiveInfinity;
        }
    }

    private static bool Finite(PhysicsBody body, out string what)
    {
        var p = body.Position.Frame;
        var q = p.Orientation;
        var v = body.Velocity;
        var plane = body.Contact.Plane;
        what = "";
        if (!F(p.Origin)) what = $"position {p.Origin}";
        else if (!(float.IsFinite(q.X) && float.IsFinite(q.Y) && float.IsFinite(q.Z) && float.IsFinite(q.W))) what = $"orientation {q}";
        else if (!F(v)) what = $"velocity {v}";
        else if (body.InContact && !(F(plane.Normal) && float.IsFinite(plane.D))) what = $"contact plane {plane}";
        return what.Length == 0;

        static bool F(Vector3 x) => float.IsFinite(x.X) && float.IsFinite(x.Y) && float.IsFinite(x.Z);
    }
}
