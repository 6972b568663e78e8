using System.Numerics;
using Lintel.World;

namespace Lintel.Visibility;

/// <summary>A convex polygon in screen space (NDC), counter-clockwise.</summary>
public sealed record ScreenPolygon(IReadOnlyList<Vector2> Vertices)
{
    public float Area
    {
        get
        {
            float a = 0;
            for (int i = 0; i < Vertices.Count; i++)
            {
                var p = Vertices[i];
                var q = Vertices[(i + 1) % Vertices.Count];
                a += p.X * q.Y - q.X * p.Y;
            }
            return a * 0.5f;
        }
    }

    /// <summary>The whole screen.</summary>
    public static ScreenPolygon FullScreen { get; } = new([new(-1, -1), new(1, -1), new(1, 1), new(-1, 1)]);

    public bool Contains(Vector2 p)
    {
        for (int i = 0; i < Vertices.Count; i++)
        {
            var a = Vertices[i];
            var b = Vertices[(i + 1) % Vertices.Count];
            if ((b.X - a.X) * (p.Y - a.Y) - (b.Y - a.Y) * (p.X - a.X) < 0) return false;
        }
        return true;
    }
}

/// <summary>A screen region: the union of convex polygons (exact; no rectangles, no plane cap).</summary>
public sealed record ScreenRegion(IReadOnlyList<ScreenPolygon> Polygons)
{
    public static ScreenRegion Empty { get; } = new([]);
    public static ScreenRegion FullScreen { get; } = new([ScreenPolygon.FullScreen]);
    public bool IsEmpty => Polygons.Count == 0;
    public bool Contains(Vector2 p)
    {
        foreach (var poly in Polygons)
            if (poly.Contains(p)) return true;
        return false;
    }
}

/// <summary>What one step of a frame draws.</summary>
public enum PlanStepKind
{
    /// <summary>Sky, terrain and buildings (exteriors), clipped to the step's region.</summary>
    Landscape,

    /// <summary>Clear the depth buffer only (retail's conditional Z clear after the landscape), inside the region.</summary>
    ClearDepth,

    /// <summary>An EnvCell's drawing polygons (and then its objects), clipped to the region.</summary>
    Cell,
}

/// <summary>One ordered step of a frame plan.</summary>
public sealed record PlanStep(PlanStepKind Kind, CellId Cell, ScreenRegion Region)
{
    /// <summary>
    /// The objects this step draws, clipped to its region (retail draws each visible cell's object lists in that
    /// cell's turn): for a cell step the cell's statics and the bodies shadowed into it; for a landscape step the
    /// outdoor statics and bodies of the land cells it draws. An object in a cell that is not visible is in no step.
    /// </summary>
    public IReadOnlyList<Lintel.World.Cells.CellObject> Objects { get; init; } = [];
}

/// <summary>
/// The output of visibility for one frame, in draw order: the seam between PView and any renderer. From an
/// EnvCell: the landscape clipped to the outside view (only when a reachable cell can see outside), a
/// depth-only clear, then each visible cell clipped to its view region. From a land cell: the landscape over
/// the whole screen, then every building interior seen through its doors, clipped to those doors.
/// </summary>
public sealed record FramePlan(
    Camera Camera,
    CellId Root,
    bool LandscapeDrawn,
    ScreenRegion OutsideView,
    IReadOnlyList<PlanStep> Steps,
    PViewStats Stats)
{
    /// <summary>The EnvCells drawn, in draw order.</summary>
    public IEnumerable<CellId> VisibleCells => Steps.Where(s => s.Kind == PlanStepKind.Cell).Select(s => s.Cell);
}

/// <summary>Counters of one traversal.</summary>
public readonly record struct PViewStats(int CellsVisited, int PortalsTested, int ClipsMade, int Reprocessed);
