using System.Numerics;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Visibility;

/// <summary>
/// Retail <c>PView</c>: one portal-visibility traversal rooted at the viewer's physics cell. Produces the
/// visible cells in draw order, each with the exact screen region (a union of convex polygons) through which
/// it is seen, and the outside view — the region through which exit portals show the landscape.
/// An instance keeps its working storage between frames (no allocation per traversal once warm) and no
/// static state, so several PViews can run at once on different threads over the same <see cref="CellGraph"/>.
/// Per-cell state is stamped with the traversal number instead of being cleared, so a traversal costs what it
/// visits, not what is loaded.
/// </summary>
public sealed class PView
{
    /// <summary>A cell re-entered through new portals more often than this stops accepting new view pieces.</summary>
    public const int MaxReprocessPerCell = 64;

    private sealed class CellState
    {
        public int Stamp;
        public EnvCell Cell = null!;
        public readonly List<int> Polygons = new(8);
        public int Processed;
        public int Reprocessed;
        public bool Drawn;
        public bool Queued;
        public float Distance;
        public int CountedFrame;
    }

    private readonly CellGraph _graph;
    private readonly IShadowObjectSource? _shadows;
    private readonly Dictionary<CellId, CellState> _states = new();
    private readonly List<Vector2> _vertices = new(1024);
    private readonly List<(int Start, int Count)> _polygons = new(256);
    private readonly List<CellState> _todo = new(64);
    private readonly List<CellState> _drawList = new(64);
    private readonly List<int> _outside = new(8);
    private readonly List<CellId> _occupied = new(64);
    private readonly FramePlanBuffer _planScratch = new();
    private int _stamp;
    private int _sweepAt = StateSweepFloor;
    private int _frame;
    private Camera _camera;
    private ViewBasis _basis;
    private EnvCell? _stabRoot;

    /// <summary>Cells whose portal the eye has just crossed (by up to <see cref="JustCrossed"/>): their stab lists count too.</summary>
    private readonly EnvCell?[] _crossedInto = new EnvCell?[4];
    private int _crossedCount;
    private bool _drawLandscape;
    private int _portalsTested, _clips, _reprocessed;

    /// <param name="graph">The world.</param>
    /// <param name="shadows">Where the bodies shadowed into cells come from (a physics registry); null to list only static objects.</param>
    public PView(CellGraph graph, IShadowObjectSource? shadows = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        _graph = graph;
        _shadows = shadows;
    }

    /// <summary>Landblocks drawn around the camera's by a landscape step: 1 = the 3×3 block (retail's near landscape).</summary>
    public const int LandscapeRadius = 1;

    // ---------------------------------------------------------------- the decision

    /// <summary>
    /// Retail <c>SmartBox::RenderNormalMode</c>: one decision per frame from the viewer's physics cell. A land cell
    /// draws the landscape (and building interiors through their doors); an EnvCell draws inside, with the
    /// landscape only through exit portals and only when the cell's <c>seen_outside</c> allows. Allocates the
    /// returned plan; a per-frame caller uses <see cref="BuildFrame(Camera, CellId, FramePlanBuffer)"/>.
    /// </summary>
    public FramePlan BuildFrame(Camera camera, CellId root)
    {
        BuildFrame(camera, root, _planScratch);
        return _planScratch.ToPlan();
    }

    /// <summary>
    /// <see cref="BuildFrame(Camera, CellId)"/> into reusable storage: the same plan, with each step's objects (the
    /// cell's statics and the bodies shadowed into it), and no allocation once <paramref name="into"/> and this
    /// instance are warm.
    /// </summary>
    public void BuildFrame(Camera camera, CellId root, FramePlanBuffer into)
    {
        ArgumentNullException.ThrowIfNull(into);
        Validate(camera);
        var cell = _graph.GetVisible(root) ?? throw new ArgumentException($"cell {root} is not in the world", nameof(root));
        into.Begin(camera, root);
        if (cell is EnvCell env) DrawInside(camera, env, into);
        else DrawOutside(camera, into);
    }

    private static void Validate(in Camera c)
    {
        bool finite = float.IsFinite(c.Eye.X) && float.IsFinite(c.Eye.Y) && float.IsFinite(c.Eye.Z) && float.IsFinite(c.YawDegrees) && float.IsFinite(c.PitchDegrees);
        if (!finite || !(c.FovYDegrees is > 1 and < 179) || !(c.Aspect > 0) || !float.IsFinite(c.Aspect))
            throw new ArgumentException($"camera eye {c.Eye}, yaw {c.YawDegrees}, pitch {c.PitchDegrees}, fov {c.FovYDegrees}, aspect {c.Aspect}: needs finite values, 1 < fov < 179 and aspect > 0", nameof(c));
    }

    /// <summary>Retail <c>PView::DrawInside</c>: stab-list seeded traversal from an EnvCell, then <c>DrawCells</c>' order.</summary>
    private void DrawInside(Camera camera, EnvCell root, FramePlanBuffer into)
    {
        BeginFrame(camera);
        _fullScreenHandle[0] = _screenHandle = AddPolygon(ScreenPolygonFull);
        ConstructView(camera, root, _fullScreenHandle, drawLandscape: root.SeenOutside, stabRoot: root);
        if (_outside.Count > 0)
        {
            int first = CopyPolygons(_outside, into);
            into.SetOutsideView(first, _outside.Count);
            int objects = into.ObjectTotal;
            AddLandscapeObjects(camera, into);
            into.AddStep(PlanStepKind.Landscape, CellId.None, first, _outside.Count, objects);
            into.AddStep(PlanStepKind.ClearDepth, CellId.None, first, _outside.Count, into.ObjectTotal); // retail's conditional Z-only clear
        }
        AddCellSteps(into);
        into.Finish(Stats());
    }

    /// <summary>The landscape pass: everything outdoors, plus each building interior seen through its doors (retail <c>ConstructView(CBldPortal*)</c>).</summary>
    private void DrawOutside(Camera camera, FramePlanBuffer into)
    {
        BeginFrame(camera);
        int full = into.AddPolygon(ScreenPolygonFull);
        into.SetOutsideView(full, 1);
        AddLandscapeObjects(camera, into);
        into.AddStep(PlanStepKind.Landscape, CellId.None, full, 1, 0);
        _frame++;
        int portals = 0, clips = 0, cells = 0, reprocessed = 0;
        for (int dx = -LandscapeRadius; dx <= LandscapeRadius; dx++)
        {
            for (int dy = -LandscapeRadius; dy <= LandscapeRadius; dy++)
            {
                if (LandscapeBlock(camera, dx, dy) is not { } block) continue;
                var buildings = block.Buildings;
                for (int b = 0; b < buildings.Count; b++) // indexed: an interface's foreach would allocate its enumerator
                {
                    var doors = buildings[b].Portals;
                    for (int d = 0; d < doors.Count; d++)
                    {
                        var door = doors[d];
                        portals++;
                        if (!_graph.TryGetEnvCell(door.OtherCell, out var interior) || door.OtherPortalIndex >= interior.Portals.Count) continue;
                        var exit = interior.Portals[door.OtherPortalIndex];
                        int doorHandle = ProjectDoor(interior, exit);
                        if (doorHandle < 0) continue;
                        clips++;
                        _fullScreenHandle[0] = doorHandle;
                        ConstructView(camera, interior, _fullScreenHandle, drawLandscape: false, stabRoot: null);
                        portals += _portalsTested;
                        clips += _clips;
                        reprocessed += _reprocessed;
                        int doorPolygon = CopyPolygon(doorHandle, into);
                        into.AddStep(PlanStepKind.ClearDepth, CellId.None, doorPolygon, 1, into.ObjectTotal);
                        foreach (var s in _drawList)
                        {
                            if (s.CountedFrame != _frame)
                            {
                                s.CountedFrame = _frame;
                                cells++;
                            }
                        }
                        AddCellSteps(into);
                    }
                }
            }
        }
        into.Finish(new PViewStats(cells, portals, clips, reprocessed));
    }

    /// <summary>The landblock (dx, dy) from the camera's, if it is in range and in the world.</summary>
    private Landblock? LandscapeBlock(in Camera camera, int dx, int dy)
    {
        int bx = (camera.Landblock >> 8) + dx, by = (camera.Landblock & 0xFF) + dy;
        if ((uint)bx > 0xFE || (uint)by > 0xFE) return null;
        return _graph.GetLandblock((ushort)(bx << 8 | by));
    }

    /// <summary>Appends the draw list as cell steps, each with its view polygons and its objects (retail <c>DrawCells</c> → <c>DrawObjCellForDummies</c>).</summary>
    private void AddCellSteps(FramePlanBuffer into)
    {
        foreach (var s in _drawList)
        {
            int first = CopyPolygons(s.Polygons, into);
            int objects = into.ObjectTotal;
            AddCellObjects(s.Cell, into.ObjectList);
            into.AddStep(PlanStepKind.Cell, s.Cell.Id, first, s.Polygons.Count, objects);
        }
    }

    /// <summary>An EnvCell's objects: its statics (in its landblock's frame), then the bodies shadowed into it.</summary>
    private void AddCellObjects(EnvCell cell, List<CellObject> into)
    {
        var statics = cell.Statics;
        for (int i = 0; i < statics.Count; i++)
            into.Add(new CellObject(CellObjectKind.Static, statics[i].ModelId, cell.Id, cell.Id.Landblock, statics[i].Frame, statics[i].Scale, 0, 0, null));
        _shadows?.AddShadowObjects(cell.Id, into);
    }

    /// <summary>
    /// The objects of the land cells the landscape draws (retail <c>LScape::draw</c> over each land cell's object list):
    /// every outdoor static and scenery object of the landscape's landblocks, attributed to the land cell holding its origin, and the
    /// bodies shadowed into their land cells.
    /// </summary>
    private void AddLandscapeObjects(in Camera camera, FramePlanBuffer into)
    {
        var list = into.ObjectList;
        for (int dx = -LandscapeRadius; dx <= LandscapeRadius; dx++)
        {
            for (int dy = -LandscapeRadius; dy <= LandscapeRadius; dy++)
            {
                if (LandscapeBlock(camera, dx, dy) is not { } block) continue;
                AddOutdoorObjects(block, block.Statics, list);
                AddOutdoorObjects(block, block.Scenery, list);
            }
        }
        if (_shadows == null) return;
        _occupied.Clear();
        _shadows.AddOccupiedCells(_occupied);
        foreach (var id in _occupied)
        {
            if (!id.IsLandCell) continue;
            int dx = (id.Landblock >> 8) - (camera.Landblock >> 8), dy = (id.Landblock & 0xFF) - (camera.Landblock & 0xFF);
            if (Math.Abs(dx) > LandscapeRadius || Math.Abs(dy) > LandscapeRadius) continue;
            _shadows.AddShadowObjects(id, list);
        }
    }

    /// <summary>A landblock's outdoor objects (statics or scenery), each attributed to the land cell holding its origin.</summary>
    private static void AddOutdoorObjects(Landblock block, IReadOnlyList<StaticObject> objects, List<CellObject> into)
    {
        for (int i = 0; i < objects.Count; i++)
            into.Add(new CellObject(CellObjectKind.Static, objects[i].ModelId, LandCellOf(block.Id, objects[i].Frame.Origin), block.Id, objects[i].Frame, objects[i].Scale, 0, 0, null));
    }

    /// <summary>The land cell of <paramref name="landblock"/> under a landblock-local point (clamped to the block: an object standing just past its edge belongs to its last cell).</summary>
    private static CellId LandCellOf(ushort landblock, Vector3 p)
    {
        int cx = Math.Clamp((int)MathF.Floor(p.X / LandDefs.CellLength), 0, LandDefs.CellsPerBlock - 1);
        int cy = Math.Clamp((int)MathF.Floor(p.Y / LandDefs.CellLength), 0, LandDefs.CellsPerBlock - 1);
        return CellId.LandCell((byte)(landblock >> 8), (byte)landblock, cx, cy);
    }

    private int CopyPolygons(List<int> handles, FramePlanBuffer into)
    {
        int first = into.PolygonTotal;
        foreach (int h in handles) CopyPolygon(h, into);
        return first;
    }

    private int CopyPolygon(int handle, FramePlanBuffer into)
    {
        var (start, count) = _polygons[handle];
        return into.AddPolygon(System.Runtime.InteropServices.CollectionsMarshal.AsSpan(_vertices).Slice(start, count));
    }

    // ---------------------------------------------------------------- the traversal

    /// <summary>
    /// The traversal alone from an EnvCell (what <see cref="BuildFrame(Camera, CellId)"/> runs inside), for benchmarks and tools:
    /// fills <see cref="VisibleCount"/> / <see cref="VisibleCell"/> and the outside view without building a plan.
    /// Allocation-free once warm.
    /// </summary>
    public void ConstructView(Camera camera, EnvCell root)
    {
        BeginFrame(camera);
        _fullScreenHandle[0] = _screenHandle = AddPolygon(ScreenPolygonFull);
        ConstructView(camera, root, _fullScreenHandle, drawLandscape: root.SeenOutside, stabRoot: root);
    }

    /// <summary>
    /// Retail <c>PView::ConstructView(CEnvCell*)</c>: breadth-first through the portals, nearest cell first. Each
    /// portal the eye can look through is projected, clipped exactly against the view pieces its cell gained
    /// since it was last processed, and handed to the neighbour (merging when the neighbour was already reached,
    /// which sends it round again). Exit portals add their clipped region to the outside view when the landscape
    /// may be drawn. Allocation-free once the instance is warm.
    /// </summary>
    private void ConstructView(Camera camera, EnvCell root, ReadOnlySpan<int> rootRegion, bool drawLandscape, EnvCell? stabRoot)
    {
        _stamp++;
        if (_states.Count > _sweepAt) SweepStates();
        _camera = camera;
        _basis = new ViewBasis(camera);
        _drawLandscape = drawLandscape;
        _stabRoot = stabRoot;
        _crossedCount = 0;
        _todo.Clear();
        _drawList.Clear();
        _outside.Clear();
        _portalsTested = _clips = _reprocessed = 0;
        var rootState = InitCell(root);
        foreach (int p in rootRegion) rootState.Polygons.Add(p);
        Enqueue(rootState);
        while (_todo.Count > 0)
        {
            var state = _todo[^1];
            _todo.RemoveAt(_todo.Count - 1);
            state.Queued = false;
            if (!state.Drawn)
            {
                state.Drawn = true;
                _drawList.Add(state);
            }
            ClipPortals(state);
        }
    }

    /// <summary>Per-cell states kept before old ones are swept; the sweep runs again only when the states have doubled.</summary>
    private const int StateSweepFloor = 4_096;

    /// <summary>Traversals a cell's state survives unvisited before a sweep may drop it.</summary>
    private const int StateLifetime = 256;

    /// <summary>
    /// Drops the states of cells no recent traversal visited, so a camera crossing the world keeps neither a state per
    /// cell it ever saw nor the cells of landblocks the graph has since unloaded. Amortised O(1) per state; allocates nothing.
    /// </summary>
    private void SweepStates()
    {
        foreach (var (id, state) in _states)
            if (_stamp - state.Stamp > StateLifetime) _states.Remove(id);
        _sweepAt = Math.Max(StateSweepFloor, 2 * _states.Count);
    }

    /// <summary>Retail <c>PView::InitCell</c>: a fresh state for this traversal (stamped, never bulk-cleared).</summary>
    private CellState InitCell(EnvCell cell)
    {
        if (!_states.TryGetValue(cell.Id, out var s))
        {
            s = new CellState();
            _states[cell.Id] = s;
        }
        if (s.Stamp != _stamp || !ReferenceEquals(s.Cell, cell))
        {
            s.Stamp = _stamp;
            s.Cell = cell;
            s.Polygons.Clear();
            s.Processed = 0;
            s.Reprocessed = 0;
            s.Drawn = false;
            s.Queued = false;
            var centre = cell.Frame.Origin - LandDefs.GetBlockOffset(cell.Id.LandBlockId, CameraBlock);
            s.Distance = Vector3.DistanceSquared(centre, _camera.Eye);
        }
        return s;
    }

    private CellId CameraBlock => CellId.FromParts((byte)(_camera.Landblock >> 8), (byte)_camera.Landblock, CellId.LandBlockPart);

    /// <summary>Retail <c>InsCellTodoList</c>: keep the todo list ordered so the nearest cell comes out first.</summary>
    private void Enqueue(CellState s)
    {
        if (s.Queued) return;
        s.Queued = true;
        int i = _todo.Count;
        while (i > 0 && _todo[i - 1].Distance < s.Distance) i--;
        _todo.Insert(i, s);
    }

    /// <summary>Retail <c>PView::ClipPortals</c> + <c>AddViewToPortals</c> for the view pieces this cell gained since last time.</summary>
    private void ClipPortals(CellState state)
    {
        var cell = state.Cell;
        int from = state.Processed, to = state.Polygons.Count;
        state.Processed = to;
        if (from >= to) return;
        Span<Vector2> portal = stackalloc Vector2[ScreenClip.MaxVertices];
        Span<Vector2> clipped = stackalloc Vector2[ScreenClip.MaxVertices];
        for (int p = 0; p < cell.Portals.Count; p++)
        {
            var cp = cell.Portals[p];
            _portalsTested++;
            CellState? target = null;
            if (!cp.ExitsToOutside)
            {
                if (!_graph.TryGetEnvCell(cp.OtherCell, out var other))
                {
                    if (PortalInView(state, cp, from, to)) throw _graph.PortalError(cell.Id, p, cp.OtherCell); // used: seen through
                    continue;
                }
                if (!InStabList(other.Id)) continue; // DrawInside seeds from the stab list
                target = InitCellIfNew(other);
                if (target == null) continue; // re-entered too often
            }
            else if (!_drawLandscape) continue;
            int n = ProjectPortalInto(cell, cp, portal, requireEyeOutside: false, out bool crossed);
            if (n == 0) continue;
            if (crossed && target != null) NoteCrossed(target.Cell);
            for (int k = from; k < to; k++)
            {
                int handle;
                if (state.Polygons[k] == _screenHandle) handle = AddPolygon(portal[..n]); // the region already lies in the screen
                else
                {
                    var (start, count) = _polygons[state.Polygons[k]];
                    _clips++;
                    int m = ScreenClip.ClipConvex(portal[..n], System.Runtime.InteropServices.CollectionsMarshal.AsSpan(_vertices).Slice(start, count), clipped);
                    if (m == 0) continue;
                    handle = AddPolygon(clipped[..m]);
                }
                if (target == null) _outside.Add(handle);
                else AddView(target, handle);
            }
        }
    }

    /// <summary>Does portal <paramref name="cp"/> of the cell show through any of its view pieces <paramref name="from"/>..<paramref name="to"/>?</summary>
    private bool PortalInView(CellState state, EnvCellPortal cp, int from, int to)
    {
        Span<Vector2> portal = stackalloc Vector2[ScreenClip.MaxVertices];
        Span<Vector2> clipped = stackalloc Vector2[ScreenClip.MaxVertices];
        int n = ProjectPortalInto(state.Cell, cp, portal, requireEyeOutside: false, out _);
        for (int k = from; k < to && n > 0; k++)
        {
            var (start, count) = _polygons[state.Polygons[k]];
            if (ScreenClip.ClipConvex(portal[..n], System.Runtime.InteropServices.CollectionsMarshal.AsSpan(_vertices).Slice(start, count), clipped) > 0) return true;
        }
        return false;
    }

    /// <summary>
    /// Whether the traversal may enter <paramref name="id"/>: DrawInside keeps to the root's stab list — and, once the eye
    /// is found just past one of its portals (the root lagging the eye by a few centimetres), to that cell's
    /// too, since what the eye sees is what that cell sees.
    /// </summary>
    private bool InStabList(CellId id)
    {
        if (_stabRoot == null || id == _stabRoot.Id || _stabRoot.StabListContains(id)) return true;
        for (int i = 0; i < _crossedCount; i++)
            if (_crossedInto[i]!.Id == id || _crossedInto[i]!.StabListContains(id)) return true;
        return false;
    }

    private void NoteCrossed(EnvCell cell)
    {
        for (int i = 0; i < _crossedCount; i++)
            if (ReferenceEquals(_crossedInto[i], cell)) return;
        if (_crossedCount < _crossedInto.Length) _crossedInto[_crossedCount++] = cell;
    }

    private CellState? InitCellIfNew(EnvCell other)
    {
        var s = InitCell(other);
        return s.Reprocessed > MaxReprocessPerCell ? null : s;
    }

    /// <summary>Retail <c>AddToCell</c>: merge a view piece; a cell already processed goes round again with it.</summary>
    private void AddView(CellState target, int handle)
    {
        var (start, count) = _polygons[handle];
        var verts = System.Runtime.InteropServices.CollectionsMarshal.AsSpan(_vertices).Slice(start, count);
        // A piece inside one the cell already has adds nothing.
        foreach (int existing in target.Polygons)
            if (ContainsAll(existing, verts)) return;
        target.Polygons.Add(handle);
        if (target.Drawn)
        {
            target.Reprocessed++;
            _reprocessed++;
        }
        Enqueue(target);
    }

    private bool ContainsAll(int polygon, ReadOnlySpan<Vector2> points)
    {
        var (start, count) = _polygons[polygon];
        var clip = System.Runtime.InteropServices.CollectionsMarshal.AsSpan(_vertices).Slice(start, count);
        foreach (var p in points)
        {
            for (int i = 0; i < clip.Length; i++)
            {
                var a = clip[i];
                var b = clip[(i + 1) % clip.Length];
                if ((b.X - a.X) * (p.Y - a.Y) - (b.Y - a.Y) * (p.X - a.X) < -1e-6f) return false;
            }
        }
        return true;
    }

    /// <summary>
    /// Retail <c>PView::InitCell</c>'s per-portal test from the viewer's side, then <c>GetClip</c>'s projection: the screen
    /// region whose rays pass through the portal into what lies behind it. The study (C9) has InitCell set each portal's
    /// <c>inflag</c>/<c>seen</c> from the side of its plane the viewpoint is on (<c>portal_side</c>); a viewpoint in the plane
    /// (within <see cref="Geometry.Epsilon"/>, retail's on-plane band) counts as looking through, not as facing it.
    /// <list type="bullet">
    /// <item>The eye on the near side, off the plane: the exact region (<see cref="ScreenClip.ProjectThrough"/>: clipped
    /// to the view pyramid's sides, no near plane), so a portal millimetres away keeps every ray through it.</item>
    /// <item>The eye in the plane (or within the band on the near side), over the polygon: every ray into the far side
    /// passes through it — the half of the screen facing that side. Beside the polygon it is seen edge-on: nothing.</item>
    /// <item>The eye just past the plane (by a hair, up to <see cref="JustCrossed"/>), over the polygon: the
    /// root lags the eye, and all the eye sees — the far cell's own walls round the opening too, at any grazing angle —
    /// lies behind the portal: the whole parent view goes on, unclipped.</item>
    /// </list>
    /// <paramref name="requireEyeOutside"/> turns it round for a building's door seen from the street: the eye is on the
    /// outside and the region leads into <paramref name="cell"/>. Returns the vertex count written to <paramref name="output"/>;
    /// <paramref name="crossed"/> says the eye was just past the plane.
    /// </summary>
    private int ProjectPortalInto(EnvCell cell, EnvCellPortal portal, Span<Vector2> output, bool requireEyeOutside, out bool crossed)
    {
        crossed = false;
        var poly = cell.Structure.PortalPolygons[portal.PolygonIndex];
        var toCamera = LandDefs.GetBlockOffset(cell.Id.LandBlockId, CameraBlock);
        var eyeLocal = cell.Frame.GlobalToLocal(_camera.Eye + toCamera);
        // The eye's height above the plane on the side the view comes from (the cell's side, portal_side clear = the
        // normal's side; for a door seen from the street, the outside): positive = looking through from the right side.
        float sign = (portal.PortalSide ? -1 : 1) * (requireEyeOutside ? -1 : 1);
        float s = sign * poly.Plane.Distance(eyeLocal);
        if (s > Geometry.Epsilon)
        {
            // Relative to the eye, the cell's origin offset taken in double (a far dungeon wing's coordinates are large).
            var o = cell.Frame.Origin;
            var e = _camera.Eye;
            var origin = new Vector3((float)((double)o.X - toCamera.X - e.X), (float)((double)o.Y - toCamera.Y - e.Y), (float)((double)o.Z - toCamera.Z - e.Z));
            Span<Vector3> fromEye = stackalloc Vector3[poly.Vertices.Length];
            for (int i = 0; i < fromEye.Length; i++) fromEye[i] = cell.Frame.LocalToGlobalVector(poly.Vertices[i]) + origin;
            return ScreenClip.ProjectThrough(_basis, fromEye, output);
        }
        if (s < -JustCrossed || !InsidePolygon(poly, eyeLocal)) return 0;
        if (s >= 0)
            return ScreenClip.HalfScreen(_basis, cell.Frame.LocalToGlobalVector(poly.Plane.Normal * -sign), output);
        crossed = true;
        ScreenPolygonFull.CopyTo(output);
        return ScreenPolygonFull.Length;
    }

    /// <summary>
    /// How far past a portal's plane the eye may be and still count as just through it (the whole view handed on). The
    /// promise is the near plane's distance; twice it keeps an eye rounded to just beyond it on the safe side (a superset
    /// of the view costs nothing visible: depth sorts it).
    /// </summary>
    private const float JustCrossed = 2 * Camera.NearPlane;

    private static bool InsidePolygon(PortalPolygon poly, Vector3 p)
    {
        var n = poly.Plane.Normal;
        var v = poly.Vertices;
        for (int i = 0; i < v.Length; i++)
            if (Vector3.Dot(Vector3.Cross(v[(i + 1) % v.Length] - v[i], p - v[i]), n) < -1e-5f) return false;
        return true;
    }

    /// <summary>A building door seen from outside (retail <c>ConstructView(CBldPortal*)</c>'s sidedness test and clip); the polygon handle, or −1.</summary>
    private int ProjectDoor(EnvCell interior, EnvCellPortal exit)
    {
        Span<Vector2> buf = stackalloc Vector2[ScreenClip.MaxVertices];
        int n = ProjectPortalInto(interior, exit, buf, requireEyeOutside: true, out _);
        return n == 0 ? -1 : AddPolygon(buf[..n]);
    }

    private static readonly Vector2[] ScreenPolygonFull = [new(-1, -1), new(1, -1), new(1, 1), new(-1, 1)];

    private readonly int[] _fullScreenHandle = new int[1];

    /// <summary>This frame's handle of the whole screen as a view piece (−1 when none): a portal region needs no clip against it.</summary>
    private int _screenHandle = -1;

    /// <summary>Starts a frame: the screen-polygon store is reused, not reallocated.</summary>
    private void BeginFrame(Camera camera)
    {
        _screenHandle = -1;
        _camera = camera;
        _basis = new ViewBasis(camera);
        _vertices.Clear();
        _polygons.Clear();
    }

    private int AddPolygon(ReadOnlySpan<Vector2> vertices)
    {
        int start = _vertices.Count;
        foreach (var v in vertices) _vertices.Add(v);
        _polygons.Add((start, vertices.Length));
        return _polygons.Count - 1;
    }

    // ---------------------------------------------------------------- results

    /// <summary>The cells drawn by the last traversal, in draw order.</summary>
    public int VisibleCount => _drawList.Count;

    public CellId VisibleCell(int index) => _drawList[index].Cell.Id;

    /// <summary>Polygons of the outside view of the last traversal.</summary>
    public int OutsidePolygonCount => _outside.Count;

    private PViewStats Stats() => new(_drawList.Count, _portalsTested, _clips, _reprocessed);
}
