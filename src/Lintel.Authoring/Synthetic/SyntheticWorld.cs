using System.Globalization;
using System.Numerics;
using Lintel.Authoring.Sample;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.World;
using Lintel.World.Sources;

namespace Lintel.Authoring.Synthetic;

/// <summary>Options of a <see cref="SyntheticWorld"/>.</summary>
public sealed record SyntheticWorldOptions
{
    /// <summary>How many landblocks (1 … 65,025, the retail map's 255 × 255), laid out row by row in a square from 0x0000.</summary>
    public int Landblocks { get; init; } = 650;

    /// <summary>The seed: the same seed and options give the same bytes.</summary>
    public ulong Seed { get; init; } = 1;

    /// <summary>Kinds of building (each its own Environment and shell), 1 … 4,096.</summary>
    public int BuildingKinds { get; init; } = SynthTemplates.DefaultBuildingKinds;

    /// <summary>Kinds of dungeon (each its own Environment; sizes spread over 30 … 200 rooms), 1 … 1,024.</summary>
    public int DungeonKinds { get; init; } = SynthTemplates.DefaultDungeonKinds;

    /// <summary>How long to wait for another writer of the world's dats (<see cref="Lintel.Dat.Container.DatWriteLock"/>).</summary>
    public TimeSpan LockWait { get; init; } = Lintel.Dat.Container.DatWriteLock.DefaultWait;
}

/// <summary>What a synthetic world holds.</summary>
public sealed record SyntheticWorldSummary(int Landblocks, int BuildingLandblocks, int Buildings, int Dungeons, int EnvCells, int Objects,
    int Environments, long CellDatBytes, long PortalDatBytes);

/// <summary>
/// A deterministic <b>synthetic</b> world of retail size and shape, for benchmarks and scale tests (it is generated,
/// not retail data): every landblock has a LandBlock and a LandBlockInfo; rolling terrain shared across seams whose
/// terrain words carry scene slots, from which the engine generates landscape scenery at load as retail does (the
/// Region's scene tables, Scenes of trees and rocks: <see cref="Lintel.World.Scenery.LandScenes"/>); about a third of the landblocks hold 1–6 buildings (2–10 rooms each) and 3 %
/// are dungeons (30–200 rooms, flat all-zero terrain, some rooms spilling outside the block's square); the others
/// are open land with outdoor objects (GfxObjs, a Setup of parts, a Setup of shapes). The structures are
/// 512 building and 96 dungeon kinds by default, each its own Environment, stamped into the landblocks. At 65,025 landblocks that is about 680,000 EnvCells and 810,000 entries,
/// like a retail client_cell_1.dat. Written with <see cref="DatEditor"/> (beside, flushed, renamed).
/// </summary>
public static class SyntheticWorld
{
    public const int MaxLandblocks = 255 * 255;

    /// <summary>Share of landblocks that are dungeons, and of those that hold buildings.</summary>
    public const float DungeonShare = 0.03f, BuildingShare = 1 / 3f;

    /// <summary>The Unix time stamped on every entry (for reproducible files).</summary>
    public const uint FixedDate = 1_600_000_000;

    public static SyntheticWorldSummary Write(string directory, SyntheticWorldOptions options, IProgress<(int Done, int Total)>? progress = null)
    {
        if (options.Landblocks is < 1 or > MaxLandblocks)
            throw new ArgumentOutOfRangeException(nameof(options), $"Landblocks {options.Landblocks}: use 1..{MaxLandblocks}");
        if (options.BuildingKinds is < 1 or > SynthTemplates.MaxBuildingKinds)
            throw new ArgumentOutOfRangeException(nameof(options), $"BuildingKinds {options.BuildingKinds}: use 1..{SynthTemplates.MaxBuildingKinds}");
        if (options.DungeonKinds is < 1 or > SynthTemplates.MaxDungeonKinds)
            throw new ArgumentOutOfRangeException(nameof(options), $"DungeonKinds {options.DungeonKinds}: use 1..{SynthTemplates.MaxDungeonKinds}");
        Directory.CreateDirectory(directory); // a folder that cannot be made fails before the templates are built
        // Both dats are written beside the world's (a world already there stays whole until they are complete), then
        // renamed into place; the manifest, which marks a complete world, goes last.
        var cellPath = Path.Combine(directory, DatWorldSource.CellDatName);
        var portalPath = Path.Combine(directory, DatWorldSource.PortalDatName);
        var manifestPath = Path.Combine(directory, WorldManifest.FileName);
        // One writer at a time: both dats' write locks are held from before the first byte to the last rename, and a
        // read-only dat is refused before anything is written.
        using var cellLock = Lintel.Dat.Container.DatWriteLock.Acquire(cellPath, options.LockWait);
        using var portalLock = Lintel.Dat.Container.DatWriteLock.Acquire(portalPath, options.LockWait);
        var world = new SynthWorldWriter(options);
        string cellTemp = cellLock.TargetPath + ".synth.tmp", portalTemp = portalLock.TargetPath + ".synth.tmp";
        try
        {
            world.WriteCellDat(cellTemp, progress);
            world.WritePortalDat(portalTemp);
            if (File.Exists(manifestPath)) File.Delete(manifestPath);
            cellLock.Replace(cellTemp);
            portalLock.Replace(portalTemp);
        }
        finally
        {
            foreach (var f in new[] { cellTemp, portalTemp })
            {
                File.Delete(f);
                File.Delete(f + Lintel.Dat.Container.DatWriteLock.LockSuffix); // the temporary file's own lock, held by nobody now
            }
        }
        world.Manifest.Save(manifestPath);
        progress?.Report((options.Landblocks, options.Landblocks));
        return world.Summary(new FileInfo(cellPath).Length, new FileInfo(portalPath).Length);
    }
}

/// <summary>The writing of one synthetic world: its templates, what it has written so far, and its manifest.</summary>
internal sealed class SynthWorldWriter
{
    private const float Slot = 48; // buildings stand in a 4 × 4 grid of 48 m slots

    private readonly SyntheticWorldOptions _options;
    private readonly ulong _seed;
    private readonly StructureTemplate[] _buildings;
    private readonly StructureTemplate[] _dungeons;
    private readonly float[] _table = LandHeightTables.RetailLike();
    private int _buildingBlocks, _buildingCount, _dungeonCount, _envCells, _objects;

    public SynthWorldWriter(SyntheticWorldOptions options)
    {
        _options = options;
        _seed = options.Seed;
        var buildings = new StructureTemplate[options.BuildingKinds];
        var dungeons = new StructureTemplate[options.DungeonKinds];
        ulong seed = _seed;
        Parallel.For(0, buildings.Length + dungeons.Length, i =>
        {
            if (i < buildings.Length) buildings[i] = SynthTemplates.Building(i, seed);
            else dungeons[i - buildings.Length] = SynthTemplates.Dungeon(i - buildings.Length, dungeons.Length, seed);
        });
        (_buildings, _dungeons) = (buildings, dungeons);
        Manifest = new WorldManifest { Name = $"synthetic world: {options.Landblocks} landblocks, seed {_seed} (generated, not retail data)" };
    }

    public WorldManifest Manifest { get; }

    public SyntheticWorldSummary Summary(long cellBytes, long portalBytes) =>
        new(_options.Landblocks, _buildingBlocks, _buildingCount, _dungeonCount, _envCells, _objects, _buildings.Length + _dungeons.Length, cellBytes, portalBytes);

    /// <summary>Per landblock, row by row from 0x0000: its LandBlock, its structures' EnvCells and its LandBlockInfo.</summary>
    public void WriteCellDat(string path, IProgress<(int Done, int Total)>? progress)
    {
        using var cell = DatEditor.Create(path, DatKind.Cell, 256, overwrite: true);
        cell.FixedDate = SyntheticWorld.FixedDate;
        cell.Put(DatIteration.Complete(1));
        int width = (int)Math.Ceiling(Math.Sqrt(_options.Landblocks));
        for (int i = 0; i < _options.Landblocks; i++)
        {
            ushort id = (ushort)((i % width) << 8 | i / width);
            var rng = new SynthRandom(_seed, id);
            float kind = rng.NextSingle();
            var info = new LandBlockInfo { Id = CellDatIds.LandBlockInfoId((byte)(id >> 8), (byte)id) };
            if (kind < SyntheticWorld.DungeonShare) Dungeon(cell, id, info, ref rng);
            else
            {
                cell.Put(TerrainAuthoring.LandBlock(id, _table, Height, Terrain, hasObjects: true));
                var footprints = new List<(Vector2 At, float Radius)>();
                if (kind < SyntheticWorld.DungeonShare + SyntheticWorld.BuildingShare) Buildings(cell, id, info, ref rng, footprints);
                else if (Manifest.FindPlace("synth.open") == null)
                {
                    float z = Height((id >> 8) * 192f + 84, (id & 0xFF) * 192f + 84);
                    Manifest.Places.Add(new ManifestPlace { Name = "synth.open", Position = new Position(new CellId(CellDatIds.CellId((uint)id << 16, 0x001C)), new Vector3(84, 84, z)), Description = "open land in the first open landblock (land cell (3, 3))" });
                }
                Objects(info, id, ref rng, footprints);
            }
            _envCells += (int)info.NumCells;
            _objects += info.Objects.Count;
            cell.Put(info);
            if ((i & 255) == 0) progress?.Report((i, _options.Landblocks));
        }
        cell.Commit();
    }

    /// <summary>
    /// The Region (the sample world's scene tables and terrain texturing), the body, the materials, the landscape
    /// textures, the scenery's Scenes and models, the props and every template's Environment and shell.
    /// </summary>
    public void WritePortalDat(string path)
    {
        using var portal = DatEditor.Create(path, DatKind.Portal, 1024, overwrite: true);
        portal.FixedDate = SyntheticWorld.FixedDate;
        portal.Put(DatIteration.Complete(1));
        portal.Put(SampleTerrain.RetailShapedRegion("Lintel synthetic", _table));
        portal.Put(SampleBody.Setup());
        foreach (var r in SampleBody.Parts()) portal.Put(r);
        foreach (var r in SampleAssets.MaterialRecords()) portal.Put(r);
        foreach (var r in SampleLandscape.Records()) portal.Put(r);
        foreach (var r in SampleScenery.Records()) portal.Put(r);
        foreach (var r in SynthTemplates.Props()) portal.Put(r);
        foreach (var t in _buildings.Concat(_dungeons))
        {
            portal.Put(t.Environment);
            if (t.Shell is { } shell) portal.Put(shell);
        }
        portal.Commit();
    }

    /// <summary>A dungeon landblock: flat all-zero terrain, one dungeon 30 m below, no buildings, no outdoor objects.</summary>
    private void Dungeon(DatEditor cell, ushort id, LandBlockInfo info, ref SynthRandom rng)
    {
        var t = _dungeons[rng.Next(0, _dungeons.Length)];
        var placement = new Frame(new Vector3(rng.Next(0, 96), rng.Next(0, 96), -30), Quaternion.Identity);
        cell.Put(TerrainAuthoring.FlatLandBlock(id));
        foreach (var c in t.Cells(id, CellDatIds.FirstEnvCellPart, placement)) cell.Put(c);
        info.NumCells = (uint)t.CellCount;
        if (_dungeonCount++ == 0) Place("synth.dungeon", t.Cells(id, CellDatIds.FirstEnvCellPart, placement).First(), "the first room of the first dungeon");
    }

    /// <summary>1–6 buildings in distinct 48 m slots, each turned a multiple of 90° and standing on the highest ground under it.</summary>
    private void Buildings(DatEditor cell, ushort id, LandBlockInfo info, ref SynthRandom rng, List<(Vector2 At, float Radius)> footprints)
    {
        _buildingBlocks++;
        ushort next = CellDatIds.FirstEnvCellPart;
        int count = rng.Next(1, 7);
        var slots = new List<int>(16);
        for (int k = 0; k < 16; k++) slots.Insert(rng.Next(0, slots.Count + 1), k);
        foreach (int slot in slots.Take(count))
        {
            var t = _buildings[rng.Next(0, _buildings.Length)];
            float room = MathF.Max(0, Slot / 2 - t.FootprintRadius);
            var at = new Vector2((slot % 4 + 0.5f) * Slot + (rng.NextSingle() * 2 - 1) * room, (slot / 4 + 0.5f) * Slot + (rng.NextSingle() * 2 - 1) * room);
            var placement = Placement.At(new Vector3(at, GroundUnder(id, at, t.FootprintRadius)), 90 * rng.Next(0, 4));
            foreach (var c in t.Cells(id, next, placement)) cell.Put(c);
            info.Buildings.Add(t.Building(next, placement)!);
            if (_buildingCount++ == 0) Place("synth.building", t.Cells(id, next, placement).First(), "the street-door room of the first building");
            next += (ushort)t.CellCount;
            footprints.Add((at, t.FootprintRadius));
        }
        info.NumCells = (uint)(next - CellDatIds.FirstEnvCellPart);
    }

    /// <summary>Outdoor objects of a landblock: 0–8 props on open ground (clear of the buildings), some by the seams.</summary>
    private void Objects(LandBlockInfo info, ushort id, ref SynthRandom rng, List<(Vector2 At, float Radius)> footprints)
    {
        uint[] models = [SynthTemplates.Crate, SynthTemplates.Pillar, SynthTemplates.Wall, SynthTemplates.CrateStack, SynthTemplates.Tree];
        int n = rng.Next(0, 9);
        for (int k = 0, tries = 0; k < n && tries < 40; tries++)
        {
            var p = new Vector2(rng.NextSingle() * 190 + 1, rng.NextSingle() * 190 + 1);
            if (footprints.Any(f => Vector2.Distance(f.At, p) < f.Radius + 3)) continue;
            float z = Height((id >> 8) * 192f + p.X, (id & 0xFF) * 192f + p.Y);
            info.Objects.Add(new Stab(models[rng.Next(0, models.Length)], Placement.At(new Vector3(p, z), rng.Next(0, 360))));
            k++;
        }
    }

    private float Height(float x, float y) => SynthTerrain.Height(_seed, x, y);

    /// <summary>The terrain word at a world point (a land vertex): a type by height, and a scene slot drawn for that type.</summary>
    private ushort Terrain(float x, float y)
    {
        float h = Height(x, y);
        int type = h < SynthTerrain.WaterLevel ? 19 : h < 30 ? 3 : h < 55 ? 1 : h < 70 ? 21 : h < 80 ? 14 : 15; // water, lush, grass, forest, rock, snow
        return TerrainWord.Make(0, type, SceneSlot(type, SynthRandom.Mix(_seed ^ (ulong)(uint)(int)x << 20 ^ (ulong)(uint)(int)y)));
    }

    /// <summary>
    /// A vertex's scene slot. Every terrain type of the Region lists the scene types none, woodland, rocky (slots 0–2,
    /// <see cref="SampleScenery"/>): woods on the forest floor, copses on the grass, boulders on rock and snow. Only
    /// slots the Region lists: a slot past a terrain type's list crashes readers that index it (issue 25).
    /// </summary>
    internal static int SceneSlot(int terrainType, ulong hash)
    {
        float draw = (hash >> 40) * (1f / (1 << 24));
        var (woods, rocks) = terrainType switch
        {
            21 => (0.6f, 0.05f), // ForestFloor
            1 or 3 => (0.1f, 0.03f), // Grassland, LushGrass
            14 => (0.02f, 0.3f), // SemiBarrenRock
            15 => (0f, 0.1f), // Snow
            _ => (0f, 0f),
        };
        if (draw < woods) return SampleScenery.Woodland;
        if (draw < woods + rocks) return SampleScenery.Rocky;
        return SampleScenery.NoScenery;
    }

    private float GroundUnder(ushort id, Vector2 at, float radius)
    {
        float top = 0;
        for (int k = 0; k <= 8; k++)
        {
            var p = k == 8 ? at : at + radius * new Vector2(MathF.Cos(k * MathF.PI / 4), MathF.Sin(k * MathF.PI / 4));
            top = MathF.Max(top, Height((id >> 8) * 192f + p.X, (id & 0xFF) * 192f + p.Y));
        }
        return MathF.Round(top + 0.05f, 2);
    }

    private void Place(string name, EnvCell cell, string description) =>
        Manifest.Places.Add(new ManifestPlace { Name = name, Position = new Position(new CellId(cell.Id), cell.Position.Origin), Description = description });

    private static string Hex(uint id) => "0x" + id.ToString("X8", CultureInfo.InvariantCulture);
}

/// <summary>The synthetic world's terrain: value noise in world metres (so landblocks agree on their seams), 0 … ~95 m.</summary>
internal static class SynthTerrain
{
    public const float WaterLevel = 12;

    public static float Height(ulong seed, float x, float y) =>
        MathF.Max(0, 42 + 34 * Noise(seed, x / 1536, y / 1536, 1) + 12 * Noise(seed, x / 384, y / 384, 2) + 3 * Noise(seed, x / 96, y / 96, 3));

    /// <summary>Smooth value noise in [−1, 1]: hashed lattice values, smoothstep-interpolated.</summary>
    private static float Noise(ulong seed, float x, float y, int octave)
    {
        int x0 = (int)MathF.Floor(x), y0 = (int)MathF.Floor(y);
        float fx = x - x0, fy = y - y0;
        fx = fx * fx * (3 - 2 * fx);
        fy = fy * fy * (3 - 2 * fy);
        float a = Lattice(seed, x0, y0, octave), b = Lattice(seed, x0 + 1, y0, octave), c = Lattice(seed, x0, y0 + 1, octave), d = Lattice(seed, x0 + 1, y0 + 1, octave);
        return a + (b - a) * fx + (c - a) * fy + (a - b - c + d) * fx * fy;
    }

    private static float Lattice(ulong seed, int x, int y, int octave) =>
        (SynthRandom.Mix(seed * 31 + (ulong)octave << 48 ^ (ulong)(uint)x << 24 ^ (uint)y) >> 40) * (2f / (1 << 24)) - 1;
}
