using System.Numerics;
using Lintel.Authoring;
using Lintel.Dat;
using Lintel.Dat.Container;
using Lintel.Dat.Records;

namespace Lintel.Samples;

/// <summary>
/// Writes small authored worlds as real dats for tests (shared as a linked source file): one landblock of
/// terrain at a height function, the given structures, a Region and a person Setup 0x02000001.
/// </summary>
internal static class AuthoredWorlds
{
    public static string Write(string directory, ushort landblock, Func<float, float, float> height, params BuiltStructure[] structures) =>
        Write(directory, landblock, height, [], structures);

    /// <summary>As <see cref="Write(string, ushort, Func{float, float, float}, BuiltStructure[])"/>, with extra portal-dat records (props).</summary>
    public static string Write(string directory, ushort landblock, Func<float, float, float> height, IReadOnlyList<IDatRecord> portalRecords, params BuiltStructure[] structures) =>
        Write(directory, landblock, height, portalRecords, Array.Empty<Stab>(), structures);

    /// <summary>
    /// As <see cref="Write(string, ushort, Func{float, float, float}, IReadOnlyList{IDatRecord}, BuiltStructure[])"/>,
    /// with the landblock's own static objects (its LandBlockInfo objects, frames landblock-local).
    /// </summary>
    public static string Write(string directory, ushort landblock, Func<float, float, float> height, IReadOnlyList<IDatRecord> portalRecords, IReadOnlyList<Stab> objects, params BuiltStructure[] structures)
    {
        Directory.CreateDirectory(directory);
        var region = TerrainAuthoring.CreateRegion();
        var table = region.LandDefs.LandHeightTable;
        using (var cell = DatEditor.Create(Path.Combine(directory, "client_cell_1.dat"), DatKind.Cell, 256, overwrite: true))
        {
            cell.FixedDate = 1_700_000_000;
            cell.Put(TerrainAuthoring.LandBlock(landblock, table, height, hasObjects: true)); // a LandBlockInfo is always written
            var info = new LandBlockInfoBuilder(landblock);
            foreach (var s in structures)
            {
                info.Add(s);
                foreach (var r in s.CellDatRecords) cell.Put(r);
            }
            foreach (var o in objects) info.AddObject(o.Id, o.Frame);
            cell.Put(info.Build());
            cell.Put(DatIteration.Complete(1));
            cell.Commit();
        }
        using (var portal = DatEditor.Create(Path.Combine(directory, "client_portal.dat"), DatKind.Portal, 1024, overwrite: true))
        {
            portal.FixedDate = 1_700_000_000;
            portal.Put(region);
            // The sample world's materials and human parts, with this world's own (rounder, shorter) body spheres.
            foreach (var r in Lintel.Authoring.Sample.SampleWorld.SharedPortalRecords())
            {
                if (r is Setup human)
                {
                    human.Spheres = [new DatSphere(new Vector3(0, 0, 0.48f), 0.48f), new DatSphere(new Vector3(0, 0, 1.2f), 0.48f)];
                    human.Height = 1.8f;
                    human.Radius = 0.48f;
                    human.StepUpHeight = 0.6f;
                    human.StepDownHeight = 1.5f;
                }
                if (!portalRecords.Any(p => p.Id == r.Id)) portal.Put(r);
            }
            foreach (var s in structures)
                foreach (var r in s.PortalDatRecords) portal.Put(r);
            foreach (var r in portalRecords) portal.Put(r);
            portal.Put(DatIteration.Complete(1));
            portal.Commit();
        }
        return directory;
    }

    /// <summary>
    /// A building of three 4 m rooms in a line along +Y (a, b, c), joined by doors, with a street door in a's
    /// south wall; structure origin at landblock (99, 99, 0), yaw 0, on flat ground at z = 0.
    /// </summary>
    public static BuiltStructure RoomLine(ushort landblock)
    {
        var s = new StructureBuilder("line", landblock, placement: Placement.At(new Vector3(99, 99, 0)));
        var a = s.AddRoom("a", new Box3(new(-2, 0, 0), new(2, 4, 3)));
        var b = s.AddRoom("b", new Box3(new(-2, 4, 0), new(2, 8, 3)));
        var c = s.AddRoom("c", new Box3(new(-2, 8, 0), new(2, 12, 3)));
        s.Connect(a, b, Opening.Door());
        s.Connect(b, c, Opening.Door());
        s.AddExit(a, Face.South, Opening.Door());
        s.AsBuilding(new BuildingOptions(0x01000A00));
        return s.Build();
    }

    /// <summary>
    /// The room line (0x0100–0x0102) and the sealed dungeon (r1, corridor, r2) numbered from 0x0103, written to
    /// <paramref name="directory"/>, then edited in the cell dat: <paramref name="edit"/> gets the dungeon's EnvCells
    /// (as records it may change and put back) and the open editor. For worlds with gaps real data has.
    /// </summary>
    public static string WriteEditedDungeon(string directory, ushort landblock, Action<List<EnvCell>, DatEditor> edit)
    {
        var dungeon = SealedDungeon(landblock, firstCellPart: 0x0103);
        Write(directory, landblock, (_, _) => 0, RoomLine(landblock), dungeon);
        using var editor = DatEditor.Open(Path.Combine(directory, "client_cell_1.dat"));
        var cells = dungeon.Cells.Select(c => DatRecord.Parse<EnvCell>(DatRecord.ToBytes(c), c.Id)).ToList();
        edit(cells, editor);
        editor.Commit();
        return directory;
    }

    /// <summary>For <see cref="WriteEditedDungeon"/>: renumbers the dungeon 0x0104–0x0106, leaving 0x0103 unused.</summary>
    public static void ShiftDungeonUp(List<EnvCell> cells, DatEditor editor)
    {
        foreach (var c in cells) editor.Delete(c.Id);
        foreach (var c in cells)
        {
            c.Id += 1;
            for (int i = 0; i < c.Portals.Length; i++)
                if (c.Portals[i].OtherCellId != 0xFFFF) c.Portals[i] = c.Portals[i] with { OtherCellId = (ushort)(c.Portals[i].OtherCellId + 1) };
            c.VisibleCells = [.. c.VisibleCells.Select(v => (ushort)(v + 1))];
            editor.Put(c);
        }
    }

    /// <summary>For <see cref="WriteEditedDungeon"/>: deletes the corridor (0x0104), which r1 (0x0103) and r2 still name.</summary>
    public static void DeleteCorridor(List<EnvCell> cells, DatEditor editor) => editor.Delete(cells[1].Id);

    /// <summary>A sealed dungeon: two rooms and a corridor, no exits, far outside the block's square.</summary>
    public static BuiltStructure SealedDungeon(ushort landblock, ushort firstCellPart = 0x0100)
    {
        var s = new StructureBuilder("dungeon", landblock, firstCellPart, environmentId: 0x0D000200, placement: Placement.At(new Vector3(1100, 40, 0)));
        var r1 = s.AddRoom("r1", new Box3(new(-3, 0, 0), new(3, 6, 4)));
        var cor = s.AddRoom("corridor", new Box3(new(-1, 6, 0), new(1, 14, 3)));
        var r2 = s.AddRoom("r2", new Box3(new(-3, 14, 0), new(3, 20, 4)));
        s.Connect(r1, cor, Opening.Full());
        s.Connect(cor, r2, Opening.Full());
        return s.Build();
    }
}

/// <summary>An authored world written to a temporary folder and opened; deleted on dispose.</summary>
internal sealed class TempWorld : IDisposable
{
    public TempWorld(ushort landblock, Func<float, float, float> height, params BuiltStructure[] structures)
        : this(landblock, height, [], structures)
    {
    }

    public TempWorld(ushort landblock, Func<float, float, float> height, IReadOnlyList<IDatRecord> portalRecords, params BuiltStructure[] structures)
        : this(landblock, height, portalRecords, Array.Empty<Stab>(), structures)
    {
    }

    /// <summary>With the landblock's own static objects (LandBlockInfo objects) as well.</summary>
    public TempWorld(ushort landblock, Func<float, float, float> height, IReadOnlyList<IDatRecord> portalRecords, IReadOnlyList<Stab> objects, params BuiltStructure[] structures)
        : this(landblock, height, portalRecords, objects, audit: true, structures)
    {
    }

    /// <summary>
    /// As above; <paramref name="audit"/> false for a world a test damages on purpose. Otherwise the world must be clean
    /// for `world check` and `pvs --check` (<see cref="WorldAudit"/>): every world the tests build is checked.
    /// </summary>
    public TempWorld(ushort landblock, Func<float, float, float> height, IReadOnlyList<IDatRecord> portalRecords, IReadOnlyList<Stab> objects, bool audit, params BuiltStructure[] structures)
    {
        Directory = Path.Combine(Path.GetTempPath(), "lintel-world-" + Guid.NewGuid().ToString("N"));
        AuthoredWorlds.Write(Directory, landblock, height, portalRecords, objects, structures);
        if (audit) WorldAudit.AssertClean(Directory);
        Source = Lintel.World.Sources.DatWorldSource.Open(Directory);
        Graph = new Lintel.World.CellGraph(Source);
    }

    public string Directory { get; }
    public Lintel.World.Sources.DatWorldSource Source { get; }
    public Lintel.World.CellGraph Graph { get; }

    public void Dispose()
    {
        Source.Dispose();
        try
        {
            System.IO.Directory.Delete(Directory, true);
        }
        catch (IOException)
        {
        }
    }
}
