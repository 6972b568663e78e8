using System.Numerics;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Render;

/// <summary>
/// Executes a <see cref="FramePlan"/> in order on a <see cref="SoftwareRasterizer"/>: a landscape step draws the
/// sky, the terrain of the camera's landblock and its neighbours, the building shells, outdoor statics and scenery; a depth-clear step
/// clears depth only; a cell step draws that EnvCell and its GfxObj statics. Each step is clipped to its region.
/// Keeps its buffers between frames of the same size, so use one instance per thread.
/// </summary>
public sealed class FrameRenderer
{
    private readonly CellGraph _graph;
    private readonly IMaterialSource _materials;
    private readonly IModelSource? _models;
    private readonly MeshCache _meshes;
    private SoftwareRasterizer? _raster;
    private MeshRenderer? _meshRenderer;

    /// <summary>A renderer for a world whose materials and models come from one source (the world's <see cref="DatAssetSource"/>).</summary>
    public FrameRenderer(CellGraph graph, IAssetSource assets, MeshCache? meshes = null)
        : this(graph, assets, (IModelSource)assets, meshes)
    {
    }

    /// <param name="graph">The world the plans are made on (the one PView ran on).</param>
    /// <param name="materials">Where surfaces' materials come from.</param>
    /// <param name="models">Where statics' models come from; without it statics are not drawn.</param>
    /// <param name="meshes">A cache to share between renderers (one charged to <paramref name="graph"/>'s budget is made otherwise).</param>
    public FrameRenderer(CellGraph graph, IMaterialSource materials, IModelSource? models = null, MeshCache? meshes = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        ArgumentNullException.ThrowIfNull(materials);
        _graph = graph;
        _materials = materials;
        _models = models;
        _meshes = meshes ?? new MeshCache(graph);
    }

    /// <summary>Executes <paramref name="plan"/> into a frame of <paramref name="width"/> × <paramref name="height"/> pixels.</summary>
    public RenderedFrame Render(FramePlan plan, int width, int height, RenderOptions? options = null)
    {
        ArgumentNullException.ThrowIfNull(plan);
        var graph = _graph;
        var materials = _materials;
        options ??= RenderOptions.Default;
        var raster = Buffers(width, height);
        var camera = plan.Camera;
        raster.Filter = options.Filter;
        raster.SetCamera(camera);
        raster.Clear(options.ClearColor);
        var frame = new FrameContext(camera, graph, materials, options, CameraShading(camera, options), []);

        foreach (var step in plan.Steps)
        {
            if (step.Region.IsEmpty) continue;
            raster.SetRegion(step.Region);
            switch (step.Kind)
            {
                case PlanStepKind.Landscape:
                    DrawLandscape(frame);
                    DrawObjects(frame, step.Objects, PixelSource.BuildingExterior, 0);
                    break;
                case PlanStepKind.ClearDepth:
                    raster.ClearDepth();
                    break;
                case PlanStepKind.Cell:
                    if (DrawCell(frame, step.Cell)) DrawObjects(frame, step.Objects, PixelSource.Cell, step.Cell.Value);
                    break;
                default:
                    frame.Problems.Add($"unknown plan step {step.Kind}");
                    break;
            }
        }

        var result = raster.ToFrame(frame.Problems);
        if (options.Overlay) OverlayPainter.Draw(result, plan);
        return result;
    }

    /// <summary>
    /// Model space → camera space for geometry of <paramref name="landblock"/> placed by <paramref name="frame"/>:
    /// rotate, place relative to the eye (the model's origin minus the eye, taken in double: a dungeon wing a kilometre
    /// from its landblock's origin would otherwise lose a tenth of a millimetre to float rounding, enough to shift an
    /// edge off its portal's region), then view.
    /// </summary>
    public static Matrix4x4 ModelToCamera(Camera camera, ushort landblock, AFrame frame)
    {
        var from = CellId.FromParts((byte)(camera.Landblock >> 8), (byte)camera.Landblock, CellId.LandBlockPart);
        var to = CellId.FromParts((byte)(landblock >> 8), (byte)landblock, CellId.LandBlockPart);
        var shift = LandDefs.GetBlockOffset(from, to); // (to − from)·192: a point of `to` in `from`'s frame is p + shift
        var o = frame.Origin;
        var e = camera.Eye;
        var fromEye = new Vector3((float)((double)o.X + shift.X - e.X), (float)((double)o.Y + shift.Y - e.Y), (float)((double)o.Z + shift.Z - e.Z));
        var model = Matrix4x4.CreateFromQuaternion(frame.Orientation) * Matrix4x4.CreateTranslation(fromEye);
        return model * Basis(camera);
    }

    /// <summary>Camera landblock frame → camera space (x right, y up, z forward), as <see cref="Camera.ToCamera"/>.</summary>
    public static Matrix4x4 View(Camera camera) => Matrix4x4.CreateTranslation(-camera.Eye) * Basis(camera);

    /// <summary>Eye-relative landblock directions → camera space.</summary>
    private static Matrix4x4 Basis(Camera camera)
    {
        Vector3 r = camera.Right, u = camera.Up, f = camera.Forward;
        return new Matrix4x4(
            r.X, u.X, f.X, 0,
            r.Y, u.Y, f.Y, 0,
            r.Z, u.Z, f.Z, 0,
            0, 0, 0, 1);
    }

    private SoftwareRasterizer Buffers(int width, int height)
    {
        if (_raster == null || _raster.Width != width || _raster.Height != height)
        {
            _raster = new SoftwareRasterizer(width, height);
            _meshRenderer = new MeshRenderer(_raster);
        }
        return _raster;
    }

    private static Shading CameraShading(Camera camera, RenderOptions options)
    {
        if (!options.Shading) return Shading.Unlit;
        var l = options.LightDirection;
        return new Shading(Vector3.Normalize(new Vector3(Vector3.Dot(l, camera.Right), Vector3.Dot(l, camera.Up), Vector3.Dot(l, camera.Forward))));
    }

    private void DrawLandscape(FrameContext f)
    {
        var raster = _raster!;
        raster.SetWriter(PixelSource.Sky);
        raster.FillSky(f.Camera, f.Options.Sky);
        int bx = f.Camera.Landblock >> 8, by = f.Camera.Landblock & 0xFF, radius = Math.Max(0, f.Options.LandscapeRadius);
        for (int dx = -radius; dx <= radius; dx++)
        {
            for (int dy = -radius; dy <= radius; dy++)
            {
                int x = bx + dx, y = by + dy;
                if (x is < 0 or > 0xFE || y is < 0 or > 0xFE) continue; // 0xFF is not a landblock
                var landblock = TryLandblock(f, (ushort)((x << 8) | y));
                if (landblock != null) DrawLandblockExterior(f, landblock);
            }
        }
    }

    /// <summary>A neighbour that fails to load costs its terrain, not the frame.</summary>
    private static Landblock? TryLandblock(FrameContext f, ushort id)
    {
        try
        {
            return f.Graph.GetLandblock(id);
        }
        catch (Exception e) when (e is WorldDataException or Lintel.Dat.DatFormatException)
        {
            f.Problems.Add($"landblock 0x{id:X4}: {e.Message}");
            return null;
        }
    }

    private void DrawLandblockExterior(FrameContext f, Landblock landblock)
    {
        var raster = _raster!;
        raster.SetWriter(PixelSource.Terrain);
        var terrain = _meshes.For(landblock, f.Options.Terrain);
        _meshRenderer!.Draw(terrain, new MeshPlacement(f.Camera, landblock.Id, AFrame.Identity, Vector3.One), null, f.Materials, f.Shading);
        raster.SetWriter(PixelSource.BuildingExterior);
        foreach (var building in landblock.Buildings)
        {
            var gfx = building.Model.Source;
            DrawModel(f, landblock.Id, gfx, building.ShellFrame, building.Model.Scale);
        }
    }

    private bool DrawCell(FrameContext f, CellId id)
    {
        var cell = f.Graph.GetEnvCell(id);
        if (cell == null)
        {
            f.Problems.Add($"plan names EnvCell {id}, which the graph does not have");
            return false;
        }
        _raster!.SetWriter(PixelSource.Cell, id.Value);
        var mesh = _meshes.For(cell, f.Graph);
        _meshRenderer!.Draw(mesh, new MeshPlacement(f.Camera, id.Landblock, cell.Frame, Vector3.One), cell.SurfaceIds, f.Materials, f.Shading);
        return true;
    }

    /// <summary>
    /// A step's objects (retail <c>DrawObjCellForDummies</c>: the cell's object lists, clipped to its region like the
    /// cell): statics and bodies by their model's parts; a body whose model has nothing to draw as a stand-in prism of
    /// its cylinder, so it is never invisible.
    /// </summary>
    private void DrawObjects(FrameContext f, IReadOnlyList<CellObject> objects, PixelSource source, uint cell)
    {
        if (!f.Options.CellStatics || objects.Count == 0) return;
        for (int i = 0; i < objects.Count; i++)
        {
            var o = objects[i];
            _raster!.SetWriter(o.Kind == CellObjectKind.Body ? PixelSource.Body : source, cell);
            var parts = _models?.GetParts(o.ModelId) ?? [];
            foreach (var part in parts) // a scaled object (scenery) scales its parts' offsets as well as the parts
                DrawModel(f, o.Landblock, part.GfxObj, o.Frame.Combine(part.Frame with { Origin = part.Frame.Origin * o.Scale }), part.Scale * o.Scale);
            if (parts.Count == 0 && o.Kind == CellObjectKind.Body && o.Radius > 0 && o.Height > 0)
            {
                var placement = new MeshPlacement(f.Camera, o.Landblock, o.Frame, new Vector3(o.Radius, o.Radius, o.Height));
                _meshRenderer!.Draw(BodyStandIn.Mesh, placement, null, BodyStandIn.Materials, f.Shading);
            }
        }
    }

    /// <summary>A GfxObj placed by <paramref name="frame"/> in <paramref name="landblock"/>'s frame, uniformly scaled.</summary>
    private void DrawModel(FrameContext f, ushort landblock, Lintel.Dat.Records.GfxObj gfx, AFrame frame, float scale)
    {
        _meshRenderer!.Draw(_meshes.For(gfx), new MeshPlacement(f.Camera, landblock, frame, new Vector3(scale)), gfx.Surfaces, f.Materials, f.Shading);
    }

    private sealed record FrameContext(Camera Camera, CellGraph Graph, IMaterialSource Materials, RenderOptions Options, Shading Shading, List<string> Problems);
}
