using System.Numerics;
using System.Runtime.InteropServices;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Visibility;

/// <summary>One step of a <see cref="FramePlanBuffer"/>: its kind and cell, and where its region's polygons and its objects lie in the buffer.</summary>
public readonly record struct BufferedStep(PlanStepKind Kind, CellId Cell, int FirstPolygon, int PolygonCount, int FirstObject, int ObjectCount);

/// <summary>
/// A frame plan in reusable storage: <see cref="PView.BuildFrame(Camera, CellId, FramePlanBuffer)"/> fills it without
/// allocating once warm, encoders and renderers read it, and <see cref="ToPlan"/> makes the immutable
/// <see cref="FramePlan"/> from it. The same content as a <see cref="FramePlan"/>: steps in draw order, each with its
/// exact region (a union of convex screen polygons) and the objects drawn in it. Not thread-safe; one per caller.
/// </summary>
public sealed class FramePlanBuffer
{
    private readonly List<Vector2> _vertices = new(512);
    private readonly List<(int Start, int Count)> _polygons = new(64);
    private readonly List<BufferedStep> _steps = new(32);
    private readonly List<CellObject> _objects = new(64);
    private int _outsideFirst, _outsideCount;

    public Camera Camera { get; private set; }

    /// <summary>The PView root: the viewer's physics cell.</summary>
    public CellId Root { get; private set; }

    /// <summary>Whether any step draws the landscape.</summary>
    public bool LandscapeDrawn { get; private set; }

    public PViewStats Stats { get; private set; }

    public ReadOnlySpan<BufferedStep> Steps => CollectionsMarshal.AsSpan(_steps);

    /// <summary>Number of EnvCell steps (the visible cells; a cell reached through two doors counts twice).</summary>
    public int CellStepCount
    {
        get
        {
            int n = 0;
            foreach (var s in Steps)
                if (s.Kind == PlanStepKind.Cell) n++;
            return n;
        }
    }

    /// <summary>The polygons of the outside view (the region the landscape shows through): indices for <see cref="Polygon"/>.</summary>
    public (int First, int Count) OutsideView => (_outsideFirst, _outsideCount);

    /// <summary>Polygon <paramref name="index"/> (counter-clockwise, screen NDC).</summary>
    public ReadOnlySpan<Vector2> Polygon(int index)
    {
        var (start, count) = _polygons[index];
        return CollectionsMarshal.AsSpan(_vertices).Slice(start, count);
    }

    /// <summary>The objects drawn in a step, in the order of its cell's lists (statics, then bodies).</summary>
    public ReadOnlySpan<CellObject> Objects(in BufferedStep step) => CollectionsMarshal.AsSpan(_objects).Slice(step.FirstObject, step.ObjectCount);

    /// <summary>Every object of the frame.</summary>
    public ReadOnlySpan<CellObject> AllObjects => CollectionsMarshal.AsSpan(_objects);

    internal void Begin(Camera camera, CellId root)
    {
        Camera = camera;
        Root = root;
        LandscapeDrawn = false;
        Stats = default;
        _vertices.Clear();
        _polygons.Clear();
        _steps.Clear();
        _objects.Clear();
        _outsideFirst = _outsideCount = 0;
    }

    internal int AddPolygon(ReadOnlySpan<Vector2> vertices)
    {
        int start = _vertices.Count;
        foreach (var v in vertices) _vertices.Add(v);
        _polygons.Add((start, vertices.Length));
        return _polygons.Count - 1;
    }

    internal int PolygonTotal => _polygons.Count;

    internal int ObjectTotal => _objects.Count;

    internal List<CellObject> ObjectList => _objects;

    internal void AddStep(PlanStepKind kind, CellId cell, int firstPolygon, int polygonCount, int firstObject)
    {
        if (kind == PlanStepKind.Landscape) LandscapeDrawn = true;
        _steps.Add(new BufferedStep(kind, cell, firstPolygon, polygonCount, firstObject, _objects.Count - firstObject));
    }

    internal void SetOutsideView(int first, int count)
    {
        _outsideFirst = first;
        _outsideCount = count;
    }

    internal void Finish(PViewStats stats) => Stats = stats;

    /// <summary>The immutable plan with the same content (allocates: for tools, tests and the software renderer).</summary>
    public FramePlan ToPlan()
    {
        var steps = new List<PlanStep>(_steps.Count);
        foreach (var s in _steps)
            steps.Add(new PlanStep(s.Kind, s.Cell, Region(s.FirstPolygon, s.PolygonCount)) { Objects = Objects(s).ToArray() });
        return new FramePlan(Camera, Root, LandscapeDrawn, Region(_outsideFirst, _outsideCount), steps, Stats);
    }

    private ScreenRegion Region(int first, int count)
    {
        if (count == 0) return ScreenRegion.Empty;
        var polys = new List<ScreenPolygon>(count);
        for (int i = first; i < first + count; i++) polys.Add(new ScreenPolygon(Polygon(i).ToArray()));
        return new ScreenRegion(polys);
    }
}
