using System.Numerics;
using Lintel.Dat.Records;
using Lintel.World.Terrain;

namespace Lintel.World.Scenery;

/// <summary>
/// One object of a landblock's generated scenery: its model, its frame in the landblock (origin on the terrain), its
/// uniform scale, and where it came from (the Scene, the terrain vertex 9·vx + vy and the object's index in the Scene).
/// </summary>
public readonly record struct SceneryObject(uint ModelId, AFrame Frame, float Scale, uint SceneId, int Vertex, int ObjectIndex);

/// <summary>What scenery generation reads from the dats. Implementations should cache: it is asked once per vertex and object.</summary>
public interface IScenerySource
{
    /// <summary>The Scene record, or null when the dat has none (retail places nothing at that vertex).</summary>
    Scene? GetScene(uint sceneId);

    /// <summary>
    /// The spheres retail's <c>obj_within_block</c> tests for a model, in model space and unscaled (see
    /// <see cref="LandScenes.WithinBlockSpheres(Setup, bool)"/>), or null when the model does not exist (not placed).
    /// </summary>
    Sphere[]? GetWithinBlockSpheres(uint modelId);
}

/// <summary>
/// Retail <c>CLandBlock::get_land_scenes</c>: the scenery of a landblock, generated from its terrain words and the
/// Region's scene tables. Deterministic and pure: the same terrain, tables and dats give the same objects, bit for bit.
/// </summary>
/// <remarks>
/// Every vertex (all 81, the ninth row and column too) picks a Scene by a hash of its global vertex coordinates; each
/// of the Scene's objects is placed when its frequency draw passes, displaced and turned by more hashes, and dropped
/// when it leaves the block, lies on a road, falls in a land cell holding a building, stands on a slope outside its
/// range, or reaches over the block's edge. Hashes are unsigned 32-bit and scaled by exactly 2⁻³² (retail's float
/// constant; ACE's double literal is a hair smaller); products are formed in double and stored as float, as the
/// client's x87 code does.
/// </remarks>
public static class LandScenes
{
    /// <summary>2⁻³²: a hash as a fraction in [0, 1).</summary>
    internal const double NoiseScale = 1.0 / 4294967296.0;

    private const float CellLength = LandDefs.CellLength;
    private const int VertexSide = LandDefs.VerticesPerBlock;

    /// <summary>
    /// Appends the scenery of <paramref name="terrain"/>'s landblock to <paramref name="into"/> (which is not
    /// cleared, so one list can be reused). <paramref name="buildingCells"/> has bit 8·cx + cy set for every land cell
    /// holding a building (<see cref="BuildingCells"/>). Allocates nothing but the list's growth.
    /// </summary>
    /// <exception cref="WorldDataException">The Region's tables name a scene type that does not exist.</exception>
    public static void GetLandScenes(LandblockTerrain terrain, SceneTables tables, ulong buildingCells, IScenerySource source, List<SceneryObject> into)
    {
        ArgumentNullException.ThrowIfNull(terrain);
        ArgumentNullException.ThrowIfNull(tables);
        ArgumentNullException.ThrowIfNull(source);
        ArgumentNullException.ThrowIfNull(into);
        var words = terrain.TerrainWords;
        int blockX = terrain.Id.LandblockX * LandDefs.CellsPerBlock, blockY = terrain.Id.LandblockY * LandDefs.CellsPerBlock;
        for (int i = 0; i < words.Length; i++)
        {
            ushort word = words[i];
            var scenes = tables.Scenes(TerrainWord.Type(word), TerrainWord.Scenery(word));
            if (scenes.IsEmpty) continue;
            int vx = i / VertexSide, vy = i % VertexSide;
            uint gx = (uint)(blockX + vx), gy = (uint)(blockY + vy);
            uint sceneId = scenes[PickScene(gx, gy, scenes.Length)];
            if (sceneId == 0 || source.GetScene(sceneId) is not { } scene) continue;
            for (int k = 0; k < scene.Objects.Count; k++)
            {
                var desc = scene.Objects[k];
                if (TryPlace(terrain, tables.RoadWidth, buildingCells, source, desc, gx, gy, vx, vy, (uint)k, out var frame, out float scale))
                    into.Add(new SceneryObject(desc.ObjectId, frame, scale, sceneId, i, k));
            }
        }
    }

    /// <summary>The scene-list index a vertex picks (retail's first hash; 0 when the draw lands past the end).</summary>
    internal static int PickScene(uint gx, uint gy, int count)
    {
        uint h = unchecked(gy * (712977289u * gx + 1813693831u) - 1109124029u * gx + 2139937281u);
        int index = (int)(h * NoiseScale * count);
        return count <= 1 || index >= count ? 0 : index;
    }

    /// <summary>The multiplier shared by a vertex's per-object hashes.</summary>
    private static uint Multiplier(uint gx, uint gy) => unchecked(1360117743u * gx * gy + 1888038839u);

    /// <summary>Retail's per-object hash: <c>1813693831·gy − (k + salt)·m − 1109124029·gx</c>, mod 2³², as a fraction.</summary>
    internal static double ObjectNoise(uint gx, uint gy, uint k, uint salt) =>
        unchecked(1813693831u * gy - (k + salt) * Multiplier(gx, gy) - 1109124029u * gx) * NoiseScale;

    /// <summary>Salts of the per-object draws (the frequency draw adds the object index to 23399).</summary>
    internal const uint FrequencySalt = 23399, DisplaceXSalt = 45773, DisplaceYSalt = 72719, HeadingSalt = 63127, ScaleSalt = 32593;

    /// <summary>The quadrant draw of a vertex (one per vertex, shared by its objects).</summary>
    internal static double QuadrantNoise(uint gx, uint gy) =>
        unchecked(1813693831u * gy - gx * (1870387557u * gy + 1109124029u) - 402451965u) * NoiseScale;

    /// <summary>Retail <c>ObjectDesc::Place</c>: the object's offset from its vertex, displaced and turned into one of four quadrants.</summary>
    internal static Vector2 Place(ObjectDesc desc, uint gx, uint gy, uint k)
    {
        var b = desc.BaseLoc.Origin;
        float x = desc.DisplaceX > 0 ? (float)(ObjectNoise(gx, gy, k, DisplaceXSalt) * desc.DisplaceX + b.X) : b.X;
        float y = desc.DisplaceY > 0 ? (float)(ObjectNoise(gx, gy, k, DisplaceYSalt) * desc.DisplaceY + b.Y) : b.Y;
        double q = QuadrantNoise(gx, gy);
        if (q >= 0.75) return new Vector2(y, -x);
        if (q >= 0.5) return new Vector2(-x, -y);
        if (q >= 0.25) return new Vector2(-y, x);
        return new Vector2(x, y);
    }

    /// <summary>Retail <c>ObjectDesc::ScaleObj</c>: max when the range is empty, else min·(max/min)^draw.</summary>
    internal static float ScaleObj(ObjectDesc desc, uint gx, uint gy, uint k)
    {
        if (desc.MinScale == desc.MaxScale) return desc.MaxScale;
        return (float)(Math.Pow((double)desc.MaxScale / desc.MinScale, ObjectNoise(gx, gy, k, ScaleSalt)) * desc.MinScale);
    }

    /// <summary>The random heading (degrees) of an object whose ObjectDesc allows rotation.</summary>
    internal static float RotationDegrees(ObjectDesc desc, uint gx, uint gy, uint k) =>
        (float)(ObjectNoise(gx, gy, k, HeadingSalt) * desc.MaxRotation);

    /// <summary>
    /// Retail <c>CLandBlock::on_road</c>: whether a landblock-local point lies within the road width of the road
    /// corners of its land cell (a band along each road edge, or the corner triangles, by which corners have road bits).
    /// </summary>
    public static bool OnRoad(ReadOnlySpan<ushort> terrainWords, float x, float y, float roadWidth)
    {
        int ix = (int)(x / CellLength), iy = (int)(y / CellLength);
        bool r0 = Road(terrainWords, ix, iy), r1 = Road(terrainWords, ix, iy + 1), r2 = Road(terrainWords, ix + 1, iy), r3 = Road(terrainWords, ix + 1, iy + 1);
        if (!(r0 || r1 || r2 || r3)) return false;
        float dx = x - ix * CellLength, dy = y - iy * CellLength, far = CellLength - roadWidth;
        return (r0, r1, r2, r3) switch
        {
            (true, true, true, true) => true,
            (true, true, true, false) => dx < roadWidth || dy < roadWidth,
            (true, true, false, true) => dx < roadWidth || dy > far,
            (true, false, true, true) => dx > far || dy < roadWidth,
            (false, true, true, true) => dx > far || dy > far,
            (true, true, false, false) => dx < roadWidth,
            (false, false, true, true) => dx > far,
            (true, false, true, false) => dy < roadWidth,
            (false, true, false, true) => dy > far,
            (true, false, false, true) => MathF.Abs(dx - dy) < roadWidth,
            (false, true, true, false) => MathF.Abs(dx + dy - CellLength) < roadWidth,
            (true, false, false, false) => dx + dy < roadWidth,
            (false, true, false, false) => CellLength + dx - dy < roadWidth,
            (false, false, true, false) => CellLength - dx + dy < roadWidth,
            _ => 2 * CellLength - dx - dy < roadWidth,
        };
    }

    private static bool Road(ReadOnlySpan<ushort> words, int vx, int vy) => TerrainWord.HasRoad(words[vx * VertexSide + vy]);

    /// <summary>
    /// The land cells holding a building (retail <c>init_buildings</c>: a building sits in the cell containing its
    /// frame's origin, with |v| &lt; ε snapped to 0; an origin outside the block attaches nothing). Bit 8·cx + cy.
    /// </summary>
    public static ulong BuildingCells(IEnumerable<Vector3> buildingOrigins)
    {
        ulong mask = 0;
        foreach (var o in buildingOrigins)
        {
            float x = MathF.Abs(o.X) < Geometry.Epsilon ? 0 : o.X, y = MathF.Abs(o.Y) < Geometry.Epsilon ? 0 : o.Y;
            if (!(x >= 0 && x < LandDefs.BlockLength && y >= 0 && y < LandDefs.BlockLength)) continue;
            mask |= 1ul << ((int)(x / CellLength) * LandDefs.CellsPerBlock + (int)(y / CellLength));
        }
        return mask;
    }

    /// <summary>
    /// The shape retail's <c>obj_within_block</c> tests for a Setup, chosen by the first rule that applies: a Setup
    /// with a physics BSP (<paramref name="hasPhysicsBsp"/>: some part has one) or with spheres uses its sorting sphere;
    /// else its cylinders, each by its low point and radius; else its origin with radius 0.
    /// </summary>
    public static Sphere[] WithinBlockSpheres(Setup setup, bool hasPhysicsBsp)
    {
        ArgumentNullException.ThrowIfNull(setup);
        var sorting = new Sphere(setup.SortingSphere.Center, setup.SortingSphere.Radius);
        if (hasPhysicsBsp) return [sorting];
        if (setup.CylSpheres.Count > 0) return [.. setup.CylSpheres.Select(c => new Sphere(c.Origin, c.Radius))];
        if (setup.Spheres.Count > 0) return [sorting];
        return [new Sphere(Vector3.Zero, 0)];
    }

    /// <summary>
    /// A bare GfxObj is wrapped as a one-part Setup whose sorting sphere is its physics BSP's root sphere, else its
    /// drawing BSP's (retail <c>makeSimpleSetup</c>); with neither, its origin.
    /// </summary>
    public static Sphere[] WithinBlockSpheres(GfxObj gfx)
    {
        ArgumentNullException.ThrowIfNull(gfx);
        if ((gfx.PhysicsBsp ?? gfx.DrawingBsp) is { } root) return [new Sphere(root.BoundingSphere.Center, root.BoundingSphere.Radius)];
        return [new Sphere(Vector3.Zero, 0)];
    }

    /// <summary>Retail <c>obj_within_block</c>: every tested centre, carried by the frame, lies at least its radius inside the block in x and y.</summary>
    internal static bool ObjWithinBlock(AFrame frame, ReadOnlySpan<Sphere> spheres)
    {
        foreach (var s in spheres)
            if (!LandDefs.InBlock(frame.LocalToGlobal(s.Center), s.Radius)) return false;
        return true;
    }

    /// <summary>
    /// Retail <c>Frame::set_heading</c>: aim the forward (+Y) axis along (sin d, cos d, f) normalised, where f is the z of
    /// <paramref name="orientation"/>'s forward axis and d = <paramref name="degrees"/> clockwise from north, with no
    /// roll: R = Rz(−heading)·Rx(asin of the aim's z). The base's heading is replaced; a level orientation becomes
    /// (w, x, y, z) = (cos(d/2), 0, 0, −sin(d/2)).
    /// </summary>
    internal static Quaternion SetHeading(Quaternion orientation, float degrees)
    {
        double rad = degrees * (Math.PI / 180);
        var q = orientation;
        double fz = 2.0 * ((double)q.Y * q.Z + (double)q.W * q.X);
        double hx = Math.Sin(rad), hy = Math.Cos(rad);
        double len = Math.Sqrt(hx * hx + hy * hy + fz * fz);
        if (len < Geometry.Epsilon) return orientation;
        hx /= len;
        hy /= len;
        fz /= len;
        // set_vector_heading: X angle asin(n.z), Z angle −compass(n).
        double heading = Compass(hx, hy);
        double pitch = Math.Asin(Math.Clamp(fz, -1, 1));
        double zAngle = -heading * (Math.PI / 180);
        double cz = Math.Cos(zAngle / 2), sz = Math.Sin(zAngle / 2), cx = Math.Cos(pitch / 2), sx = Math.Sin(pitch / 2);
        var result = new Quaternion((float)(cz * sx), (float)(sz * sx), (float)(sz * cx), (float)(cz * cx));
        float n = result.Length();
        return float.IsFinite(n) && n > 0 ? Quaternion.Normalize(result) : orientation;
    }

    /// <summary>Compass heading in degrees [0, 360) of a horizontal direction: 0 north (+y), 90 east (+x).</summary>
    private static double Compass(double x, double y)
    {
        double h = (450 - Math.Atan2(y, x) * (180 / Math.PI)) % 360;
        return h < 0 ? h + 360 : h;
    }

    /// <summary>Retail <c>ObjAlign</c>'s heading: the compass heading of (−N.x, −N.y), which points up the slope; 0 on level ground.</summary>
    internal static float AlignHeading(Vector3 terrainNormal)
    {
        double x = -terrainNormal.X, y = -terrainNormal.Y, len = Math.Sqrt(x * x + y * y);
        if (len < Geometry.Epsilon) return 0;
        return (float)Compass(x / len, y / len);
    }

    /// <summary>One object of a vertex's Scene through the retail chain; false at the first rule that rejects it.</summary>
    private static bool TryPlace(LandblockTerrain terrain, float roadWidth, ulong buildingCells, IScenerySource source, ObjectDesc desc,
        uint gx, uint gy, int vx, int vy, uint k, out AFrame frame, out float scale)
    {
        frame = default;
        scale = 0;
        if (!(ObjectNoise(gx, gy, k, FrequencySalt) < desc.Frequency) || desc.WeenieObj != 0) return false;

        var offset = Place(desc, gx, gy, k);
        float x = vx * CellLength + offset.X, y = vy * CellLength + offset.Y;
        if (!(x >= 0 && x < LandDefs.BlockLength && y >= 0 && y < LandDefs.BlockLength)) return false; // NaN fails too
        if (OnRoad(terrain.TerrainWords, x, y, roadWidth)) return false;
        int cx = (int)(x / CellLength), cy = (int)(y / CellLength);
        if ((buildingCells & (1ul << (cx * LandDefs.CellsPerBlock + cy))) != 0) return false;

        int t = terrain.FindTerrainPoly(cx, cy, x, y);
        if (t < 0) return false;
        var plane = terrain.CellTriangle(cx, cy, t).Plane;
        var n = plane.Normal;
        if (!(n.Z >= desc.MinSlope && n.Z <= desc.MaxSlope)) return false;
        // Plane::set_height (the base frame's z is not used).
        float z = (float)(-((double)n.X * x + (double)n.Y * y + plane.D) / n.Z);

        var orientation = desc.BaseLoc.Orientation;
        if (desc.Align != 0) orientation = SetHeading(orientation, AlignHeading(n));
        else if (desc.MaxRotation > 0) orientation = SetHeading(orientation, RotationDegrees(desc, gx, gy, k));
        frame = new AFrame(new Vector3(x, y, z), orientation);

        // makeObject, then obj_within_block on the unscaled object; the scale comes last.
        if (desc.ObjectId == 0 || source.GetWithinBlockSpheres(desc.ObjectId) is not { } spheres) return false;
        if (!ObjWithinBlock(frame, spheres)) return false;
        scale = ScaleObj(desc, gx, gy, k);
        return true;
    }
}
