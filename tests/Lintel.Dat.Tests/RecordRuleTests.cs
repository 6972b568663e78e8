using System.Numerics;
using Lintel.Dat.Container;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// The rules the cell, animation, Setup and Region records enforce at their edges: a count exactly at its field's
/// limit is written and one past it is refused (never silently truncated); a count read from a file that the bytes
/// left cannot hold is refused at the count, naming it; flag setters touch only their own bit; accessors refuse
/// indices outside their grid. Each test is one a user would hit by building records in code or by opening a damaged
/// file. (Written against the mutants Stryker.NET left alive, docs/reliability.md §6.)
/// </summary>
public class RecordRuleTests
{
    private static byte[] Write(Action<DatWriter> write)
    {
        var w = new DatWriter();
        write(w);
        return w.ToArray();
    }

    private static DatFormatException ReadFails<T>(byte[] payload)
        where T : IDatRecord<T> => Assert.Throws<DatFormatException>(() => DatRecord.Parse<T>(payload, 0x12345678));

    // ---------------------------------------------------------------- counts at their field's limit (writing)

    [Fact]
    public void AnEnvCellWritesUpTo255SurfacesAndPortalsAndRefusesOneMore()
    {
        var cell = new EnvCell { Id = 0x01020100, EnvironmentId = 5 };
        cell.Surfaces = new ushort[255];
        cell.Portals = [.. Enumerable.Range(0, 255).Select(i => new CellPortal { OtherCellId = 0x0101, PolygonId = (ushort)i })];
        var parsed = RoundTrip.AssertStable(cell);
        Assert.Equal(255, parsed.Surfaces.Length);
        Assert.Equal(255, parsed.Portals.Length);

        cell.Surfaces = [.. cell.Surfaces, 0];
        var surfaces = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
        Assert.Contains("0x01020100", surfaces.Message, StringComparison.Ordinal);
        Assert.Contains("256 surfaces", surfaces.Message, StringComparison.Ordinal);

        cell.Surfaces = cell.Surfaces[1..];
        cell.Portals = [.. cell.Portals, new CellPortal { OtherCellId = 0x0101 }];
        var portals = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
        Assert.Contains("256 portals", portals.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void AnEnvCellWritesUpTo65535VisibleCellsAndRefusesOneMore()
    {
        var cell = new EnvCell { Id = 0x01020100, EnvironmentId = 5 };
        cell.VisibleCells = [.. Enumerable.Range(0, ushort.MaxValue).Select(i => (ushort)i)];
        Assert.Equal(ushort.MaxValue, DatRecord.Parse<EnvCell>(DatRecord.ToBytes(cell), cell.Id).VisibleCells.Length);

        cell.VisibleCells = [.. cell.VisibleCells, 7];
        var e = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
        Assert.Contains("65536 visible cells", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ALandBlockInfoWritesUpTo65535BuildingsAndRestrictionsAndRefusesOneMore()
    {
        var info = new LandBlockInfo { Id = CellDatIds.LandBlockInfoId(0xA9, 0xB4), HasRestrictionTable = true };
        for (int i = 0; i < ushort.MaxValue; i++) info.Buildings.Add(new BuildInfo { ModelId = 0x01000001 });
        for (int i = 0; i < ushort.MaxValue; i++) info.Restrictions.Add(new RestrictionEntry((uint)i, 0x75000001));
        var parsed = DatRecord.Parse<LandBlockInfo>(DatRecord.ToBytes(info), info.Id);
        Assert.Equal(ushort.MaxValue, parsed.Buildings.Count);
        Assert.Equal(ushort.MaxValue, parsed.Restrictions.Count);

        info.Buildings.Add(new BuildInfo { ModelId = 0x01000001 });
        var buildings = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(info));
        Assert.Contains("0xA9B4FFFE", buildings.Message, StringComparison.Ordinal);
        Assert.Contains("65536 buildings", buildings.Message, StringComparison.Ordinal);

        info.Buildings.RemoveAt(0);
        info.Restrictions.Add(new RestrictionEntry(0x10000, 0x75000001));
        var restrictions = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(info));
        Assert.Contains("65536 restriction entries", restrictions.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ABuildingPortalWritesUpTo65535StabsAndRefusesOneMore()
    {
        var portal = new BuildingPortal { OtherCellId = 0x0100 };
        portal.StabList.AddRange(Enumerable.Range(0, ushort.MaxValue).Select(i => (ushort)i));
        var bytes = Write(portal.Write);
        var reader = new DatReader(bytes);
        Assert.Equal(ushort.MaxValue, BuildingPortal.Read(ref reader).StabList.Count);

        portal.StabList.Add(0x0100);
        var e = Assert.Throws<ArgumentException>(() => Write(portal.Write));
        Assert.Contains("65536 stabs", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void ALandBlockWithAWrongSizedGridNamesTheSizeItHas()
    {
        var block = new LandBlock { Id = 0xA9B4FFFF, Terrain = new ushort[80] };
        var terrain = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(block));
        Assert.Contains("has 80", terrain.Message, StringComparison.Ordinal);

        block = new LandBlock { Id = 0xA9B4FFFF, Height = new byte[82] };
        var height = Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(block));
        Assert.Contains("Height", height.Message, StringComparison.Ordinal);
        Assert.Contains("has 82", height.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void LandDefsWithAWrongSizedHeightTableNamesTheSizeItHas()
    {
        var region = SetupRegionTests.FullRegion();
        region.LandDefs.LandHeightTable = new float[255];
        var e = Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));
        Assert.Contains("has 255", e.Message, StringComparison.Ordinal);
    }

    // ---------------------------------------------------------------- optional parts and their flags

    [Theory]
    [InlineData(RegionParts.HasSkyInfo)]
    [InlineData(RegionParts.HasSoundInfo)]
    [InlineData(RegionParts.HasSceneInfo)]
    [InlineData(RegionParts.HasRegionMisc)]
    public void ARegionPartWithoutItsMaskBitIsRefusedNotDropped(RegionParts bit)
    {
        var region = SetupRegionTests.FullRegion();
        region.PartsMask &= ~bit;
        var e = Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));
        Assert.Contains($"lacks {bit}", e.Message, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(RegionParts.HasSkyInfo)]
    [InlineData(RegionParts.HasSoundInfo)]
    [InlineData(RegionParts.HasSceneInfo)]
    [InlineData(RegionParts.HasRegionMisc)]
    public void ARegionMaskBitWithoutItsPartIsRefused(RegionParts bit)
    {
        var region = SetupRegionTests.FullRegion();
        switch (bit)
        {
            case RegionParts.HasSkyInfo: region.Sky = null; break;
            case RegionParts.HasSoundInfo: region.Sound = null; break;
            case RegionParts.HasSceneInfo: region.Scene = null; break;
            default: region.Misc = null; break;
        }
        var e = Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));
        Assert.Contains($"PartsMask has {bit}", e.Message, StringComparison.Ordinal);
        Assert.Contains("is null", e.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void SetupFlagsAndTheirPerPartListsMustAgreeInBothDirections()
    {
        var parents = new Setup { Parts = [0x01000001], ParentIndices = [0] };
        Assert.Contains("HasParent flag is clear", Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(parents)).Message, StringComparison.Ordinal);

        var scales = new Setup { Parts = [0x01000001], Flags = SetupFlags.HasDefaultScale };
        Assert.Contains("DefaultScales needs 1 entries", Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(scales)).Message, StringComparison.Ordinal);

        var stray = new Setup { Parts = [0x01000001], DefaultScales = [Vector3.One] };
        Assert.Contains("HasDefaultScale flag is clear", Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(stray)).Message, StringComparison.Ordinal);

        scales.DefaultScales.Add(new Vector3(2, 2, 2));
        Assert.Equal(new Vector3(2, 2, 2), Assert.Single(RoundTrip.AssertStable(scales).DefaultScales));
    }

    [Fact]
    public void EachFlagSetterTogglesOnlyItsOwnBit()
    {
        var cell = new EnvCell { Flags = EnvCellFlags.SeenOutside | EnvCellFlags.HasRestrictionObj };
        cell.HasStaticObjs = true;
        Assert.Equal(EnvCellFlags.SeenOutside | EnvCellFlags.HasRestrictionObj | EnvCellFlags.HasStaticObjs, cell.Flags);
        cell.HasStaticObjs = true;
        Assert.Equal(EnvCellFlags.SeenOutside | EnvCellFlags.HasRestrictionObj | EnvCellFlags.HasStaticObjs, cell.Flags);
        cell.HasRestrictionObj = false;
        Assert.Equal(EnvCellFlags.SeenOutside | EnvCellFlags.HasStaticObjs, cell.Flags);
        cell.SeenOutside = false;
        cell.HasStaticObjs = false;
        Assert.Equal((EnvCellFlags)0, cell.Flags);

        var info = new LandBlockInfo { PackMask = 0x0006 };
        info.HasRestrictionTable = true;
        Assert.Equal(0x0007, info.PackMask);
        info.HasRestrictionTable = false;
        Assert.Equal(0x0006, info.PackMask);
        Assert.False(info.HasRestrictionTable);

        var flags = (PortalFlags)0x00F5; // ExactMatch (0x1) with other bits, the portal-side bit 0x2 clear
        Assert.Equal((PortalFlags)0x00F4, flags.WithExactMatch(false));
        Assert.Equal(flags, flags.WithExactMatch(false).WithExactMatch(true));
        Assert.Equal((PortalFlags)0x00F4, ((PortalFlags)0x00F4).WithExactMatch(false));
    }

    [Fact]
    public void AnimationHookFlagsReadAsBooleansFromTheirRawWord()
    {
        Assert.False(new EtherealHook { Ethereal = 0 }.IsEthereal);
        Assert.True(new EtherealHook { Ethereal = 2 }.IsEthereal);
        Assert.False(new NoDrawHook { NoDraw = 0 }.IsNoDraw);
        Assert.True(new NoDrawHook { NoDraw = 0xFFFFFFFF }.IsNoDraw);
        Assert.False(new SetLightHook { LightsOn = 0 }.IsLightsOn);
        Assert.True(new SetLightHook { LightsOn = 1 }.IsLightsOn);
    }

    // ---------------------------------------------------------------- the ReplaceObject hook's packed id

    private static ReplaceObjectHook RoundTripHook(ReplaceObjectHook hook)
    {
        var bytes = Write(hook.Write);
        var reader = new DatReader(bytes);
        return Assert.IsType<ReplaceObjectHook>(AnimationHook.Read(ref reader));
    }

    [Fact]
    public void AReplaceObjectHookPacksEveryIdFromTheBaseToThe30BitLimit()
    {
        Assert.Equal(ReplaceObjectHook.GfxObjBase, RoundTripHook(new ReplaceObjectHook { GfxObjId = ReplaceObjectHook.GfxObjBase }).GfxObjId);
        uint top = ReplaceObjectHook.GfxObjBase + 0x3FFFFFFF;
        var longest = RoundTripHook(new ReplaceObjectHook { GfxObjId = top, PartIndex = 3 });
        Assert.Equal(top, longest.GfxObjId);
        Assert.True(longest.LongForm);
        Assert.Equal(3, longest.PartIndex);

        var below = Assert.Throws<InvalidOperationException>(() => Write(new ReplaceObjectHook { GfxObjId = ReplaceObjectHook.GfxObjBase - 1 }.Write));
        Assert.Contains("below the GfxObj base", below.Message, StringComparison.Ordinal);
        var above = Assert.Throws<InvalidOperationException>(() => Write(new ReplaceObjectHook { GfxObjId = top + 1 }.Write));
        Assert.Contains("too large", above.Message, StringComparison.Ordinal);
    }

    [Fact]
    public void AnAnimationFrameWrittenAloneReadsBackWithItsPartsAndHooks()
    {
        var frame = new AnimationFrame
        {
            Frames = [new Frame(new Vector3(1, 2, 3), Quaternion.Identity), Frame.Identity],
            Hooks = [new EtherealHook { Ethereal = 1 }, new NoDrawHook { NoDraw = 0 }],
        };
        var bytes = Write(frame.Write);
        Assert.Equal((2 * 28) + 4 + (2 * (8 + 4)), bytes.Length);
        var reader = new DatReader(bytes);
        var read = AnimationFrame.Read(ref reader, numParts: 2);
        Assert.Equal(frame.Frames, read.Frames);
        Assert.True(Assert.IsType<EtherealHook>(read.Hooks[0]).IsEthereal);
        Assert.False(Assert.IsType<NoDrawHook>(read.Hooks[1]).IsNoDraw);
        Assert.Equal(0, reader.Remaining);
    }

    // ---------------------------------------------------------------- counts read from a file

    [Fact]
    public void ASetupsPlacementCountIsCheckedAgainstWhatAFrameOfItsPartsNeeds()
    {
        // Three parts: a placement is a u32 key, three 28-byte frames and a u32 hook count, 92 bytes at least. After
        // the count come 176 bytes (the cylsphere/sphere counts, 64 bytes of heights and spheres, two 48-byte lights,
        // the light count and five default ids): room for one placement, not two.
        var setup = new Setup { Id = 0x02000001, Parts = [0x01000001, 0x01000002, 0x01000003], Lights = [new SetupLight(), new SetupLight()] };
        var bytes = DatRecord.ToBytes(setup);
        int countAt = bytes.Length - 176 - 4;
        Assert.Equal(0, BitConverter.ToInt32(bytes, countAt));

        BitConverter.GetBytes(2).CopyTo(bytes, countAt);
        var e = ReadFails<Setup>(bytes);
        Assert.Contains("Setup placement frame count: count 2 needs at least 184 bytes but only 176 remain", e.Message, StringComparison.Ordinal);
        Assert.Equal(countAt, e.PayloadOffset);
    }

    [Fact]
    public void AGameTimesCountsAreCheckedAgainstTheirSmallestEntry()
    {
        var time = new GameTime { YearSpec = "" };
        var bytes = Write(time.Write);
        int todAt = bytes.Length - 12, seasonsAt = bytes.Length - 4;

        // A time of day is at least 10 bytes (f32 start, u32 night flag, an empty string's u16 length); 8 bytes follow.
        var tod = (byte[])bytes.Clone();
        BitConverter.GetBytes(1).CopyTo(tod, todAt);
        var e = Assert.Throws<DatFormatException>(() => { var r = new DatReader(tod); GameTime.Read(ref r); });
        Assert.Contains("times-of-day count: count 1 needs at least 10 bytes but only 8 remain", e.Message, StringComparison.Ordinal);

        // A season is at least 6 bytes (u32 start day, the name's u16 length); here 4 bytes follow.
        var seasons = new byte[bytes.Length + 4];
        bytes.CopyTo(seasons, 0);
        BitConverter.GetBytes(1).CopyTo(seasons, seasonsAt);
        e = Assert.Throws<DatFormatException>(() => { var r = new DatReader(seasons); GameTime.Read(ref r); });
        Assert.Contains("season count: count 1 needs at least 6 bytes but only 4 remain", e.Message, StringComparison.Ordinal);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(1)]
    [InlineData(0x10)]
    public void AnIterationRecordRefusesAPairThatDoesNotCountDown(int count)
    {
        // Current 3, then a (count, start) pair whose count is not negative: the list of pairs would never end.
        var bytes = Write(w =>
        {
            w.WriteInt32(3);
            for (int i = 0; i < 8; i++)
            {
                w.WriteInt32(count);
                w.WriteInt32(1);
            }
        });
        var e = ReadFails<DatIteration>(bytes);
        Assert.Contains($"a negative iteration count", e.Message, StringComparison.Ordinal);
        Assert.Contains($"found {count}", e.Message, StringComparison.Ordinal);
        Assert.Equal(12, e.PayloadOffset);
    }

    [Fact]
    public void AnIterationIsCompleteOnlyAsOnePairOfMinusNFromOne()
    {
        Assert.True(DatIteration.Complete(5).IsComplete);
        Assert.False(new DatIteration { Current = 5, Ranges = [new IterationRange(-5, 2)] }.IsComplete);
        Assert.False(new DatIteration { Current = 5, Ranges = [new IterationRange(-4, 1)] }.IsComplete);
        Assert.False(new DatIteration { Current = 5, Ranges = [new IterationRange(-4, 1), new IterationRange(-1, 5)] }.IsComplete);
        Assert.False(new DatIteration { Current = 5, Ranges = [] }.IsComplete);
    }

    // ---------------------------------------------------------------- grids and ids

    [Theory]
    [InlineData(-1, 0)]
    [InlineData(0, -1)]
    [InlineData(9, 0)]
    [InlineData(0, 9)]
    public void ALandBlockVertexOutsideTheNineByNineGridIsRefused(int x, int y)
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => LandBlock.VertexIndex(x, y));
        Assert.Throws<ArgumentOutOfRangeException>(() => new LandBlock().GetTerrain(x, y));
    }

    [Fact]
    public void ALandBlockVertexIndexAndItsCoordinatesAreInverseOverTheWholeGrid()
    {
        for (int i = 0; i < LandBlock.VertexCount; i++)
        {
            var (x, y) = LandBlock.VertexCoordinates(i);
            Assert.Equal(i, LandBlock.VertexIndex(x, y));
        }
        Assert.Equal((8, 8), LandBlock.VertexCoordinates(80));
        Assert.Throws<ArgumentOutOfRangeException>(() => LandBlock.VertexCoordinates(-1));
        Assert.Throws<ArgumentOutOfRangeException>(() => LandBlock.VertexCoordinates(81));
    }

    [Fact]
    public void ALandBlocksEnvCellIdsRunFrom0x0100To0xFFFDAndNoFurther()
    {
        var info = new LandBlockInfo { Id = CellDatIds.LandBlockInfoId(0xA9, 0xB4) };
        Assert.Equal(0xA9B40100u, info.EnvCellId(0));
        int last = CellDatIds.LastEnvCellPart - CellDatIds.FirstEnvCellPart;
        Assert.Equal(0xA9B4FFFDu, info.EnvCellId(last));
        Assert.Throws<ArgumentOutOfRangeException>(() => info.EnvCellId(last + 1));
        Assert.Throws<ArgumentOutOfRangeException>(() => info.EnvCellId(-1));
    }

    [Theory]
    [InlineData(-1, 0, 0, 0)]
    [InlineData(4, 0, 0, 0)]
    [InlineData(0, -1, 0, 0)]
    [InlineData(0, 32, 0, 0)]
    [InlineData(0, 0, -1, 0)]
    [InlineData(0, 0, 32, 0)]
    [InlineData(0, 0, 0, -1)]
    [InlineData(0, 0, 0, 16)]
    public void ATerrainWordRefusesAFieldOutsideItsBits(int road, int type, int scenery, int unused) =>
        Assert.Throws<ArgumentOutOfRangeException>(() => TerrainWord.Make(road, type, scenery, unused));

    [Fact]
    public void ATerrainWordPacksEachFieldAtItsTopValueIntoItsOwnBits()
    {
        ushort word = TerrainWord.Make(road: 3, type: 31, scenery: 31, unused: 15);
        Assert.Equal(0xFFFF, word);
        Assert.Equal(0x0780, TerrainWord.Make(0, 0, 0, unused: 15));
        Assert.Equal(0xF800, TerrainWord.Make(0, 0, scenery: 31));
        Assert.Equal((3, 31, 31, 15), (TerrainWord.Road(word), TerrainWord.Type(word), TerrainWord.Scenery(word), TerrainWord.Unused(word)));
    }

    [Fact]
    public void AStabBuiltFromAnIdAndFrameKeepsBoth()
    {
        var frame = new Frame(new Vector3(10, 20, 30), Quaternion.CreateFromAxisAngle(Vector3.UnitZ, 1));
        var stab = new Stab(0x02000042, frame);
        Assert.Equal(0x02000042u, stab.Id);
        Assert.Equal(frame, stab.Frame);
    }

    [Theory]
    [InlineData("GfxObj", true)]
    [InlineData("envcell", true)]
    [InlineData("LANDBLOCK", true)]
    [InlineData("999", false)]
    [InlineData("-1", false)]
    [InlineData("Dungeon", false)]
    [InlineData("", false)]
    public void ARecordTypeNameIsKnownOnlyWhenItNamesAType(string name, bool known)
    {
        Assert.Equal(known, DatRecordTypes.TryParseName(name, out var type));
        if (known) Assert.True(Enum.IsDefined(type));
    }

    [Fact]
    public void ReadingByKindFromNoDatIsRefusedByName()
    {
        var e = Assert.Throws<ArgumentNullException>(() => DatRecordTypes.ReadTyped(null!, default));
        Assert.Equal("dat", e.ParamName);
        Assert.Equal("dat", Assert.Throws<ArgumentNullException>(() => DatRecordTypes.Read(null!, default(DatEntry))).ParamName);
        Assert.Equal("dat", Assert.Throws<ArgumentNullException>(() => DatRecordTypes.Read(null!, 0xA9B40100u)).ParamName);
    }

    [Fact]
    public void ADamagedRecordReadByItsKindNamesTheFileAndTheRecord()
    {
        using var dir = new TempDir();
        string path = Path.Combine(dir.Path, "client_cell_1.dat");
        using (var editor = DatEditor.Create(path, DatKind.Cell, 256, overwrite: true))
        {
            var cell = new EnvCell { Id = 0xA9B40100, EnvironmentId = 5 };
            var bytes = DatRecord.ToBytes(cell);
            editor.Put(cell.Id, bytes.AsSpan(0, bytes.Length - 3)); // cut short inside the frame
            editor.Commit();
        }
        using var dat = DatFile.Open(path);
        var e = Assert.Throws<DatFormatException>(() => DatRecordTypes.Read(dat, 0xA9B40100u));
        Assert.Equal(path, e.File);
        Assert.Equal(0xA9B40100u, e.RecordId);
        Assert.NotNull(e.FileOffset);
    }
}
