using System.Numerics;
using Lintel.Authoring.Sample;
using Lintel.Dat;
using Lintel.Dat.Records;

namespace Lintel.Authoring.Synthetic;

/// <summary>
/// The structures a synthetic world stamps into its landblocks, each its own Environment (retail has thousands;
/// here <see cref="DefaultBuildingKinds"/> building kinds and <see cref="DefaultDungeonKinds"/> dungeon kinds): buildings of 2–10
/// rooms in a grid joined by doors, with a street door, a back door and a window; dungeons of 30–200 rooms grown as
/// a maze on a 6 m grid with a few loops, some rooms holding a pillar.
/// </summary>
internal static class SynthTemplates
{
    public const int DefaultBuildingKinds = 512;
    public const int DefaultDungeonKinds = 96;
    public const int MaxBuildingKinds = 4096, MaxDungeonKinds = 1024;
    public const uint FirstBuildingEnvironment = 0x0D001000;
    public const uint FirstDungeonEnvironment = FirstBuildingEnvironment + MaxBuildingKinds;
    public const uint FirstShell = 0x01001000;

    /// <summary>The props: outdoor objects and dungeon pillars (GfxObjs with BSPs, a Setup of parts, a Setup of shapes).</summary>
    public const uint Crate = 0x01000F00, Pillar = 0x01000F01, Wall = 0x01000F02, CrateStack = 0x02000F00, Tree = 0x02000F01;

    private static readonly RoomSurfaces[] Interiors = [RoomSurfaces.Default, SampleAssets.Ochre, SampleAssets.Blue, SampleAssets.Mansion, SampleAssets.Cellar];
    private static readonly ShellSurfaces[] Shells = [ShellSurfaces.Default, SampleAssets.MansionShell];

    public static StructureTemplate Building(int index, ulong seed)
    {
        var rng = new SynthRandom(seed, 0xB000_0000UL + (ulong)index);
        int rooms = rng.Next(2, 11);
        int cols = Math.Min(rooms, rng.Next(1, 4));
        int rows = (rooms + cols - 1) / cols;
        float w = 4 + 0.5f * rng.Next(0, 5), d = 4 + 0.5f * rng.Next(0, 5), h = 2.8f + 0.2f * rng.Next(0, 4);
        float x0 = -cols * w / 2, y0 = -rows * d / 2; // the origin in the middle of the footprint
        var s = new StructureBuilder($"b{index}", 0x0000, environmentId: FirstBuildingEnvironment + (uint)index,
            options: new StructureOptions { Surfaces = Interiors[rng.Next(0, Interiors.Length)] });
        var refs = new RoomRef[rooms];
        for (int i = 0; i < rooms; i++)
        {
            int c = i % cols, r = i / cols;
            refs[i] = s.AddRoom($"r{i}", new Box3(new Vector3(x0 + c * w, y0 + r * d, 0), new Vector3(x0 + (c + 1) * w, y0 + (r + 1) * d, h)));
        }
        for (int i = 0; i < rooms; i++)
        {
            if (i % cols + 1 < cols && i + 1 < rooms) s.Connect(refs[i], refs[i + 1], Opening.Door(1.0f, 2.2f));
            if (i + cols < rooms) s.Connect(refs[i], refs[i + cols], Opening.Door(1.0f, 2.2f));
        }
        s.AddExit(refs[0], Face.South, Opening.Door(1.2f, 2.3f));
        if (rows > 1) s.AddExit(refs[rooms - 1], Face.North, Opening.Door(1.0f, 2.2f));
        s.AddExit(refs[cols - 1], Face.East, Opening.Window(1.0f, 1.0f, sill: 1.0f));
        s.AsBuilding(new BuildingOptions(FirstShell + (uint)index) { Surfaces = Shells[rng.Next(0, Shells.Length)], RoofRise = 0.4f * rng.Next(0, 5) });
        float radius = MathF.Sqrt(cols * w * cols * w + rows * d * rows * d) / 2 + 1;
        return new StructureTemplate(s.Build(), radius);
    }

    public static StructureTemplate Dungeon(int index, int kinds, ulong seed)
    {
        const float Size = 6, Height = 4;
        var rng = new SynthRandom(seed, 0xD000_0000UL + (ulong)index);
        int rooms = kinds == 1 ? 115 : 30 + (int)((long)index * 170 / (kinds - 1)); // 30 … 200, spread evenly over the kinds
        var s = new StructureBuilder($"d{index}", 0x0000, environmentId: FirstDungeonEnvironment + (uint)index,
            options: new StructureOptions { Surfaces = SampleAssets.Dungeon });
        var at = new Dictionary<(int X, int Y), RoomRef>();
        var order = new List<(int X, int Y)>();
        var joined = new HashSet<((int, int), (int, int))>();
        (int, int)[] steps = [(1, 0), (-1, 0), (0, 1), (0, -1)];
        RoomRef Add((int X, int Y) g)
        {
            var r = s.AddRoom($"g{g.X}_{g.Y}", new Box3(new Vector3(g.X * Size, g.Y * Size, 0), new Vector3((g.X + 1) * Size, (g.Y + 1) * Size, Height)));
            at[g] = r;
            order.Add(g);
            if (rng.Chance(0.1f)) s.AddStatic(r, Pillar, new Vector3((g.X + 0.3f) * Size, (g.Y + 0.3f) * Size, 0), 15 * rng.Next(0, 6));
            return r;
        }
        Add((0, 0));
        while (order.Count < rooms)
        {
            var from = order[rng.Next(Math.Max(0, order.Count - 8), order.Count)]; // grow near the newest: corridors, not blobs
            var (dx, dy) = steps[rng.Next(0, 4)];
            var to = (from.X + dx, from.Y + dy);
            if (at.ContainsKey(to)) continue;
            var room = Add(to);
            s.Connect(at[from], room, Opening.Door(1.4f, 2.6f));
            joined.Add((from, to));
            joined.Add((to, from));
        }
        // A few loops: doors between neighbours the maze did not join.
        foreach (var g in order)
        {
            var east = (g.X + 1, g.Y);
            if (at.TryGetValue(east, out var other) && rng.Chance(0.08f) && !joined.Contains((g, east))) s.Connect(at[g], other, Opening.Door(1.4f, 2.6f));
        }
        return new StructureTemplate(s.Build(), 0);
    }

    /// <summary>Props for outdoor objects and dungeon pillars.</summary>
    public static IEnumerable<IDatRecord> Props()
    {
        yield return Lintel.Authoring.Props.Box(Crate, new Box3(new Vector3(-0.5f, -0.5f, 0), new Vector3(0.5f, 0.5f, 1)), SampleAssets.Cellar.Wall);
        yield return Lintel.Authoring.Props.Box(Pillar, new Box3(new Vector3(-0.3f, -0.3f, 0), new Vector3(0.3f, 0.3f, 3.5f)), SampleAssets.Dungeon.Wall);
        yield return Lintel.Authoring.Props.Box(Wall, new Box3(new Vector3(-2f, -0.25f, -0.5f), new Vector3(2f, 0.25f, 1.5f)), SampleAssets.MansionShell.Trim);
        yield return new Setup
        {
            Id = CrateStack,
            Flags = SetupFlags.HasDefaultScale,
            Parts = [Crate, Crate],
            DefaultScales = [Vector3.One, new Vector3(0.8f)],
            PlacementFrames = [new PlacementFrame { Placement = 0, AnimationFrame = new AnimationFrame { Frames = [Frame.Identity, new Frame(new Vector3(0.1f, 0, 1), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 0.4f))] } }],
            Height = 1.8f,
            Radius = 0.8f,
        };
        yield return new Setup
        {
            Id = Tree,
            Flags = SetupFlags.None,
            CylSpheres = [new CylSphere(Vector3.Zero, 0.4f, 5f)],
            Height = 5f,
            Radius = 0.4f,
        };
    }
}
