using System.Numerics;
using System.Text.Json;
using CsCheck;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Cell dat records (spec §2). The byte vectors below are assembled field by field from the spec with a tiny
/// little-endian builder that is independent of <see cref="DatWriter"/>.
/// </summary>
public class CellRecordTests
{
    // ---------------------------------------------------------------- hand-made byte vectors

    /// <summary>Little-endian byte builder for the hand-written vectors (deliberately not DatWriter).</summary>
    private sealed class Bytes
    {
        private readonly List<byte> _b = [];
        public int Offset => _b.Count;
        public Bytes U8(byte v) { _b.Add(v); return this; }
        public Bytes U16(ushort v) { _b.Add((byte)v); _b.Add((byte)(v >> 8)); return this; }
        public Bytes U32(uint v) { for (int i = 0; i < 4; i++) _b.Add((byte)(v >> (8 * i))); return this; }
        public Bytes F32(float f) => U32(BitConverter.SingleToUInt32Bits(f));
        public Bytes Raw(params byte[] bytes) { _b.AddRange(bytes); return this; }

        /// <summary>Frame: origin x, y, z then quaternion W, X, Y, Z (28 bytes).</summary>
        public Bytes Frame(float x, float y, float z, float qw, float qx, float qy, float qz) =>
            F32(x).F32(y).F32(z).F32(qw).F32(qx).F32(qy).F32(qz);

        public byte[] ToArray() => [.. _b];
    }

    private const uint LandBlockId = 0x7D64FFFF;
    private const uint InfoId = 0xA9B4FFFE;
    private const uint CellId = 0xA9B40170;

    /// <summary>252-byte LandBlock with a few distinctive vertices.</summary>
    private static byte[] LandBlockBytes()
    {
        var b = new byte[252];
        // 0x00 u32 Id = 0x7D64FFFF
        b[0x00] = 0xFF; b[0x01] = 0xFF; b[0x02] = 0x64; b[0x03] = 0x7D;
        // 0x04 u32 HasObjects = 1
        b[0x04] = 0x01;
        // 0x08 u16[81] terrain, word i at 0x08 + 2i
        // vertex (0,1): i = 1 -> 0x0A: road 2 only = 0x0002
        b[0x0A] = 0x02; b[0x0B] = 0x00;
        // vertex (2,3): i = 21 -> 0x32: road 1 | type 3 (0x0C) | unused bit 7 (0x80) | scenery 1 (0x0800) = 0x088D
        b[0x32] = 0x8D; b[0x33] = 0x08;
        // vertex (8,8): i = 80 -> 0xA8: type 31 (0x7C) | scenery 31 (0xF800) = 0xF87C
        b[0xA8] = 0x7C; b[0xA9] = 0xF8;
        // 0xAA u8[81] height indices, index i at 0xAA + i
        b[0xAA + 1] = 0x07;  // (0,1)
        b[0xAA + 21] = 0x42; // (2,3)
        b[0xAA + 80] = 0xFF; // (8,8)
        // 0xFB pad4 (zero)
        return b;
    }

    /// <summary>Offset of the static-object count in <see cref="EnvCellBytes"/>.</summary>
    private const int EnvCellStaticCountOffset = 66;

    /// <summary>
    /// EnvCell with 3 surfaces, 1 portal (raw flags 5), 2 visible cells, 1 static object and a restriction
    /// object. No padding anywhere, so the static-object count lands at offset 66 (≡ 2 mod 4).
    /// </summary>
    private static byte[] EnvCellBytes()
    {
        var b = new Bytes()
            .U32(CellId)          // 0  id
            .U32(0x0000000F)      // 4  flags: SeenOutside | HasStaticObjs | unknown 0x4 | HasRestrictionObj
            .U32(CellId)          // 8  id again
            .U8(3)                // 12 numSurfaces
            .U8(1)                // 13 numPortals
            .U16(2)               // 14 numVisibleCells
            .U16(0x0032).U16(0x0033).U16(0x01F4) // 16 surfaces (low 16 bits of 0x08……)
            .U16(0x02E6)          // 22 environment id (0x0D0002E6)
            .U16(0x0002)          // 24 cell structure
            .Frame(10f, -40f, -12f, 0.5f, 0.5f, 0.5f, -0.5f) // 26 position: origin, quaternion W X Y Z
            .U16(0x0005)          // 54 portal flags: ExactMatch | unknown 0x4 (raw 5, bit 0x2 clear)
            .U16(0x0007)          // 56 portal polygon id
            .U16(0xFFFF)          // 58 other cell: outside
            .U16(0x0000)          // 60 other portal
            .U16(0x0171).U16(0x0172); // 62 visible cells
        Assert.Equal(EnvCellStaticCountOffset, b.Offset);
        b.U32(1)                  // 66 static-object count (unaligned: no padding before it)
            .U32(0x02000ABC)      // 70 stab id
            .Frame(1f, 2f, 3f, 1f, 0f, 0f, 0f) // 74 stab frame
            .U32(0x7526200C);     // 102 restriction object
        var bytes = b.ToArray();
        Assert.Equal(106, bytes.Length);
        return bytes;
    }

    /// <summary>Offset of the static-object count in <see cref="LandBlockInfoBytes"/>.</summary>
    private const int InfoObjectCountOffset = 8;

    /// <summary>
    /// LandBlockInfo: 1 static object, 1 building with two portals (3 stabs → 2 pad bytes; 2 stabs → no pad),
    /// pack mask 1 and a two-entry restriction table.
    /// </summary>
    private static byte[] LandBlockInfoBytes()
    {
        var b = new Bytes()
            .U32(InfoId)          // 0  id
            .U32(3)               // 4  NumCells
            .U32(1)               // 8  numObjects
            .U32(0x01000123)      // 12 stab id
            .Frame(96f, 48f, 0f, 1f, 0f, 0f, 0f) // 16 stab frame
            .U16(1)               // 44 numBuildings
            .U16(0x0001)          // 46 pack mask: bit 0 → restriction table present
            .U32(0x01000456)      // 48 building model id
            .Frame(100f, 100f, 5f, 0f, 0f, 0f, 1f) // 52 building frame
            .U32(127)             // 80 NumLeaves
            .U32(2);              // 84 numPortals
        Assert.Equal(88, b.Offset); // portal 0
        b.U16(0x0003)             // 88 flags: ExactMatch | raw PortalSide bit
            .U16(0x0100)          // 90 other cell
            .U16(0x0000)          // 92 other portal
            .U16(3)               // 94 numStabs (odd)
            .U16(0x0100).U16(0x0101).U16(0x0102); // 96 stabs
        Assert.Equal(102, b.Offset);
        b.Raw(0, 0);              // 102 pad4 → 104
        b.U16(0x0000)             // 104 portal 1 flags
            .U16(0x0101)          // 106 other cell
            .U16(0x0001)          // 108 other portal
            .U16(2)               // 110 numStabs (even)
            .U16(0x0101).U16(0x0102); // 112 stabs → 116, already aligned, no pad
        Assert.Equal(116, b.Offset);
        b.U16(2)                  // 116 restriction count
            .U16(8)               // 118 bucket count
            .U32(0xA9B4FFFF).U32(0x7526200C)  // 120 entry 0
            .U32(0x00000000).U32(0x75262011); // 128 entry 1
        var bytes = b.ToArray();
        Assert.Equal(136, bytes.Length);
        return bytes;
    }

    // ---------------------------------------------------------------- LandBlock

    [Fact]
    public void LandBlock_ReadsSpecLayout()
    {
        var bytes = LandBlockBytes();
        Assert.Equal(LandBlock.PayloadSize, bytes.Length);
        var lb = RoundTrip.AssertByteExact<LandBlock>(bytes, LandBlockId);

        Assert.Equal(LandBlockId, lb.Id);
        Assert.Equal(1u, lb.HasObjects);
        Assert.True(lb.ObjectsPresent);
        Assert.Equal(81, lb.Terrain.Length);
        Assert.Equal(81, lb.Height.Length);

        Assert.Equal(1, LandBlock.VertexIndex(0, 1));
        Assert.Equal(21, LandBlock.VertexIndex(2, 3));
        Assert.Equal(80, LandBlock.VertexIndex(8, 8));
        Assert.Equal((2, 3), LandBlock.VertexCoordinates(21));

        Assert.Equal(0x0002, lb.GetTerrain(0, 1));
        Assert.Equal(2, TerrainWord.Road(lb.GetTerrain(0, 1)));
        Assert.Equal(0, TerrainWord.Type(lb.GetTerrain(0, 1)));

        ushort w = lb.GetTerrain(2, 3);
        Assert.Equal(0x088D, w);
        Assert.Equal(1, TerrainWord.Road(w));
        Assert.True(TerrainWord.HasRoad(w));
        Assert.Equal(3, TerrainWord.Type(w));
        Assert.Equal(1, TerrainWord.Scenery(w));
        Assert.Equal(1, TerrainWord.Unused(w));
        Assert.Equal(w, TerrainWord.Make(1, 3, 1, unused: 1));

        ushort ne = lb.GetTerrain(8, 8);
        Assert.Equal(31, TerrainWord.Type(ne));
        Assert.Equal(31, TerrainWord.Scenery(ne));
        Assert.False(TerrainWord.HasRoad(ne));

        Assert.Equal(0x07, lb.GetHeight(0, 1));
        Assert.Equal(0x42, lb.GetHeight(2, 3));
        Assert.Equal(0xFF, lb.GetHeight(8, 8));
        Assert.Equal(0, lb.GetHeight(0, 0));
    }

    [Fact]
    public void LandBlock_PadAt0xFB_IsIgnoredOnReadAndWrittenAsZero()
    {
        var bytes = LandBlockBytes();
        bytes[0xFB] = 0xCD;
        var lb = DatRecord.Parse<LandBlock>(bytes, LandBlockId);
        var written = DatRecord.ToBytes(lb);
        Assert.Equal(252, written.Length);
        Assert.Equal(0, written[0xFB]);
        Assert.Equal(bytes.AsSpan(0, 0xFB).ToArray(), written.AsSpan(0, 0xFB).ToArray());
    }

    [Fact]
    public void LandBlock_TerrainWordHelpers_KeepOtherBits()
    {
        ushort w = TerrainWord.Make(road: 3, type: 0x14, scenery: 17, unused: 0xA);
        Assert.Equal(3, TerrainWord.Road(w));
        Assert.Equal(0x14, TerrainWord.Type(w));
        Assert.Equal(17, TerrainWord.Scenery(w));
        Assert.Equal(0xA, TerrainWord.Unused(w));
        ushort w2 = TerrainWord.WithType(TerrainWord.WithScenery(TerrainWord.WithRoad(w, 0), 2), 5);
        Assert.Equal(0, TerrainWord.Road(w2));
        Assert.Equal(5, TerrainWord.Type(w2));
        Assert.Equal(2, TerrainWord.Scenery(w2));
        Assert.Equal(0xA, TerrainWord.Unused(w2));
        Assert.Throws<ArgumentOutOfRangeException>(() => TerrainWord.Make(4, 0, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => TerrainWord.Make(0, 32, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => LandBlock.VertexIndex(9, 0));
        Assert.Throws<ArgumentOutOfRangeException>(() => LandBlock.VertexIndex(0, -1));
    }

    [Fact]
    public void LandBlock_FromCode_IsAlways252Bytes()
    {
        var lb = new LandBlock { Id = CellDatIds.LandBlockId(0x12, 0x34), HasObjects = 1 };
        lb.SetTerrain(4, 4, TerrainWord.Make(0, 2, 0));
        lb.SetHeight(4, 4, 10);
        var bytes = DatRecord.ToBytes(lb);
        Assert.Equal(252, bytes.Length);
        Assert.Equal(0x1234FFFFu, BitConverter.ToUInt32(bytes, 0));
        Assert.Equal(TerrainWord.Make(0, 2, 0), BitConverter.ToUInt16(bytes, 8 + 2 * 40));
        Assert.Equal(10, bytes[0xAA + 40]);
        RoundTrip.AssertStable(lb);
    }

    [Fact]
    public void LandBlock_WrongArrayLengths_ThrowArgumentException()
    {
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(new LandBlock { Terrain = new ushort[80] }));
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(new LandBlock { Height = new byte[82] }));
    }

    // ---------------------------------------------------------------- EnvCell

    [Fact]
    public void EnvCell_ReadsSpecLayout_NoPadding()
    {
        var bytes = EnvCellBytes();
        var cell = RoundTrip.AssertByteExact<EnvCell>(bytes, CellId);

        Assert.Equal(CellId, cell.Id);
        Assert.Null(cell.RepeatedId);
        Assert.Equal((EnvCellFlags)0xF, cell.Flags);
        Assert.True(cell.SeenOutside);
        Assert.True(cell.HasStaticObjs);
        Assert.True(cell.HasRestrictionObj);

        Assert.Equal([0x0032, 0x0033, 0x01F4], cell.Surfaces);
        Assert.Equal(0x08000032u, cell.SurfaceFullId(0));
        Assert.Equal(0x080001F4u, cell.SurfaceFullId(2));
        Assert.Equal(0x02E6, cell.EnvironmentId);
        Assert.Equal(0x0D0002E6u, cell.EnvironmentFullId);
        Assert.Equal(2, cell.CellStructure);

        Assert.Equal(new Vector3(10, -40, -12), cell.Position.Origin);
        Assert.Equal(0.5f, cell.Position.Orientation.W); // W is stored first
        Assert.Equal(-0.5f, cell.Position.Orientation.Z);

        var portal = Assert.Single(cell.Portals);
        Assert.Equal((PortalFlags)5, portal.Flags);
        Assert.Equal(7, portal.PolygonId);
        Assert.True(portal.ExitsToOutside);
        Assert.Null(portal.OtherCellFullId(cell.Id));
        Assert.Null(cell.PortalTargetFullId(0));

        Assert.Equal([0x0171, 0x0172], cell.VisibleCells);
        Assert.Equal(0xA9B40171u, cell.VisibleCellFullId(0));
        Assert.Equal(0xA9B40172u, cell.VisibleCellFullId(1));

        var stab = Assert.Single(cell.StaticObjects);
        Assert.Equal(0x02000ABCu, stab.Id);
        Assert.Equal(new Vector3(1, 2, 3), stab.Frame.Origin);
        Assert.Equal(Quaternion.Identity, stab.Frame.Orientation);
        Assert.Equal(0x7526200Cu, cell.RestrictionObj);

        // The static-object count sits at an offset ≡ 2 (mod 4): nothing was padded before it.
        Assert.Equal(2, EnvCellStaticCountOffset % 4);
        Assert.Equal(1u, BitConverter.ToUInt32(bytes, EnvCellStaticCountOffset));
    }

    [Fact]
    public void EnvCell_MinimalWithoutOptionalTails()
    {
        var bytes = new Bytes()
            .U32(0x00020102)      // 0  id
            .U32(0x00000000)      // 4  flags: none → no statics, no restriction
            .U32(0x00020102)      // 8  id again
            .U8(0).U8(0).U16(0)   // 12 counts
            .U16(0x02E6)          // 16 environment
            .U16(0x0002)          // 18 cell structure
            .Frame(0f, -40f, -12f, 1f, 0f, 0f, 0f) // 20 frame
            .ToArray();
        Assert.Equal(48, bytes.Length);
        var cell = RoundTrip.AssertByteExact<EnvCell>(bytes, 0x00020102);
        Assert.Empty(cell.Surfaces);
        Assert.Empty(cell.Portals);
        Assert.Empty(cell.StaticObjects);
        Assert.False(cell.SeenOutside);
    }

    [Fact]
    public void EnvCell_DifferingRepeatedId_IsKept()
    {
        var bytes = EnvCellBytes();
        bytes[8] = 0x99; // the second id no longer equals the first
        var cell = RoundTrip.AssertByteExact<EnvCell>(bytes, CellId);
        Assert.Equal(0xA9B40199u, cell.RepeatedId);
    }

    [Fact]
    public void EnvCell_FromCode_WritesIdTwiceAndChecksFlags()
    {
        var cell = new EnvCell { Id = 0x01020100, EnvironmentId = 5 };
        var bytes = DatRecord.ToBytes(cell);
        Assert.Equal(48, bytes.Length);
        Assert.Equal(0x01020100u, BitConverter.ToUInt32(bytes, 8));
        Assert.Equal(1f, BitConverter.ToSingle(bytes, 32)); // identity frame: W at 20 + 12

        cell.StaticObjects.Add(new Stab(0x01000001, Frame.Identity));
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
        cell.HasStaticObjs = true;
        Assert.Equal(48 + 4 + 32, DatRecord.ToBytes(cell).Length);

        cell.RestrictionObj = 0x7000_0001;
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
        cell.HasRestrictionObj = true;
        var parsed = RoundTrip.AssertStable(cell);
        Assert.Equal(0x7000_0001u, parsed.RestrictionObj);

        cell.Surfaces = new ushort[256];
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(cell));
    }

    // ---------------------------------------------------------------- CellPortal / PortalSide

    [Fact]
    public void CellPortal_UnknownFlagBit_IsPreserved()
    {
        byte[] bytes =
        [
            0x05, 0x00, // flags 5: ExactMatch | undocumented 0x4
            0x10, 0x00, // polygon id 0x10
            0x71, 0x01, // other cell 0x0171
            0x02, 0x00, // other portal 2
        ];
        var reader = new DatReader(bytes);
        var portal = CellPortal.Read(ref reader);
        Assert.True(reader.AtEnd);
        Assert.Equal(5, (ushort)portal.Flags);
        Assert.True(portal.ExactMatch);
        Assert.True(portal.PortalSide); // bit 0x2 clear → client portal_side true
        Assert.False(portal.ExitsToOutside);
        Assert.Equal(0xA9B40171u, portal.OtherCellFullId(0xA9B40170));
        Assert.Equal(2, portal.OtherPortalId);

        var w = new DatWriter();
        portal.Write(w);
        Assert.Equal(bytes, w.ToArray());
    }

    [Theory]
    [InlineData((ushort)0, true, false)]
    [InlineData((ushort)1, true, true)]
    [InlineData((ushort)2, false, false)]
    [InlineData((ushort)3, false, true)]
    [InlineData((ushort)5, true, true)]
    [InlineData((ushort)6, false, false)]
    public void PortalSide_IsTrueIffRawBit2Clear(ushort raw, bool portalSide, bool exactMatch)
    {
        var cp = new CellPortal { Flags = (PortalFlags)raw };
        var bp = new BuildingPortal { Flags = (PortalFlags)raw };
        Assert.Equal(portalSide, cp.PortalSide);
        Assert.Equal(portalSide, bp.PortalSide);
        Assert.Equal(exactMatch, cp.ExactMatch);
        Assert.Equal(exactMatch, bp.ExactMatch);
    }

    [Fact]
    public void PortalSide_Setter_TogglesOnlyBit2()
    {
        var cp = new CellPortal { Flags = (PortalFlags)0x5 };
        cp = cp with { PortalSide = false };
        Assert.Equal(0x7, (ushort)cp.Flags);
        cp = cp with { PortalSide = true };
        Assert.Equal(0x5, (ushort)cp.Flags);
        cp = cp with { ExactMatch = false };
        Assert.Equal(0x4, (ushort)cp.Flags);

        var bp = new BuildingPortal();
        bp.PortalSide = false;
        Assert.Equal(PortalFlags.PortalSideBit, bp.Flags);
    }

    // ---------------------------------------------------------------- LandBlockInfo

    [Fact]
    public void LandBlockInfo_ReadsSpecLayout_WithPortalPadAndRestrictions()
    {
        var bytes = LandBlockInfoBytes();
        var info = RoundTrip.AssertByteExact<LandBlockInfo>(bytes, InfoId);

        Assert.Equal(InfoId, info.Id);
        Assert.Equal(3u, info.NumCells);
        Assert.Equal(0xA9B40100u, info.EnvCellId(0));
        Assert.Equal(0xA9B40102u, info.EnvCellId(2));

        var obj = Assert.Single(info.Objects);
        Assert.Equal(0x01000123u, obj.Id);
        Assert.Equal(new Vector3(96, 48, 0), obj.Frame.Origin);

        Assert.Equal(1, info.PackMask);
        Assert.True(info.HasRestrictionTable);

        var bld = Assert.Single(info.Buildings);
        Assert.Equal(0x01000456u, bld.ModelId);
        Assert.Equal(new Vector3(100, 100, 5), bld.Frame.Origin);
        Assert.Equal(1f, bld.Frame.Orientation.Z);
        Assert.Equal(0f, bld.Frame.Orientation.W);
        Assert.Equal(127u, bld.NumLeaves);
        Assert.Equal(2, bld.Portals.Count);

        var p0 = bld.Portals[0];
        Assert.Equal((PortalFlags)3, p0.Flags);
        Assert.False(p0.PortalSide);
        Assert.True(p0.ExactMatch);
        Assert.Equal(0x0100, p0.OtherCellId);
        Assert.Equal(0xA9B40100u, p0.OtherCellFullId(info.Id));
        Assert.Equal([0x0100, 0x0101, 0x0102], p0.StabList);
        Assert.Equal(0xA9B40102u, p0.StabFullId(info.Id, 2));

        var p1 = bld.Portals[1];
        Assert.True(p1.PortalSide);
        Assert.Equal(0x0101, p1.OtherCellId);
        Assert.Equal(1, p1.OtherPortalId);
        Assert.Equal([0x0101, 0x0102], p1.StabList);

        Assert.Equal(8, info.RestrictionBucketCount);
        Assert.Equal(2, info.Restrictions.Count);
        Assert.Equal(0xA9B4FFFFu, info.Restrictions[0].Key);
        Assert.Equal(0x7526200Cu, info.Restrictions[0].Value);
        Assert.Equal(0x75262011u, info.Restrictions[1].Value);
    }

    [Fact]
    public void LandBlockInfo_PortalPad_IsIgnoredOnReadAndWrittenAsZero()
    {
        var bytes = LandBlockInfoBytes();
        bytes[102] = 0xCD;
        bytes[103] = 0xCD;
        var info = DatRecord.Parse<LandBlockInfo>(bytes, InfoId);
        var written = DatRecord.ToBytes(info);
        Assert.Equal(0, written[102]);
        Assert.Equal(0, written[103]);
        bytes[102] = bytes[103] = 0;
        Assert.Equal(bytes, written);
    }

    [Theory]
    [InlineData((ushort)0)]
    [InlineData((ushort)2)] // non-zero but bit 0 clear: no table (ACE rule), raw value kept
    public void LandBlockInfo_PackMaskBit0Clear_HasNoTable(ushort packMask)
    {
        var bytes = new Bytes()
            .U32(InfoId)          // 0  id
            .U32(0)               // 4  NumCells
            .U32(0)               // 8  numObjects
            .U16(0)               // 12 numBuildings
            .U16(packMask)        // 14 pack mask
            .ToArray();
        var info = RoundTrip.AssertByteExact<LandBlockInfo>(bytes, InfoId);
        Assert.Equal(packMask, info.PackMask);
        Assert.False(info.HasRestrictionTable);
        Assert.Empty(info.Restrictions);
    }

    [Fact]
    public void LandBlockInfo_FromCode()
    {
        var info = new LandBlockInfo { Id = CellDatIds.LandBlockInfoId(0xA9, 0xB4), NumCells = 1 };
        info.Objects.Add(new Stab(0x02000001, new Frame(new Vector3(1, 2, 3), Quaternion.Identity)));
        info.Buildings.Add(new BuildInfo
        {
            ModelId = 0x01000001,
            Portals = { new BuildingPortal { OtherCellId = 0x0100, StabList = { 0x0100 } } },
        });
        Assert.Equal(4 + 4 + 4 + 32 + 2 + 2 + 40 + 8 + 2 + 2, DatRecord.ToBytes(info).Length);

        info.Restrictions.Add(new RestrictionEntry(0, 0x75000001));
        Assert.Throws<ArgumentException>(() => DatRecord.ToBytes(info));
        info.HasRestrictionTable = true;
        var parsed = RoundTrip.AssertStable(info);
        Assert.Equal(8, parsed.RestrictionBucketCount);
        Assert.Equal(0x75000001u, Assert.Single(parsed.Restrictions).Value);
    }

    // ---------------------------------------------------------------- ids

    [Fact]
    public void CellDatIds_Widening()
    {
        Assert.Equal(0x08000123u, CellDatIds.SurfaceId(0x0123));
        Assert.Equal(0x0D0002E6u, CellDatIds.EnvironmentId(0x02E6));
        Assert.Equal(0xA9B40105u, CellDatIds.CellId(0xA9B4FFFE, 0x0105));
        Assert.True(CellDatIds.IsLandBlockId(0xA9B4FFFF));
        Assert.True(CellDatIds.IsLandBlockInfoId(0xA9B4FFFE));
        Assert.True(CellDatIds.IsEnvCellId(0xA9B40100));
        Assert.True(CellDatIds.IsEnvCellId(0xA9B4FFFD));
        Assert.False(CellDatIds.IsEnvCellId(0xA9B40040));
        Assert.False(CellDatIds.IsEnvCellId(CellDatIds.IterationRecordId));
        Assert.Equal(0xA9, CellDatIds.LandblockX(0xA9B40170));
        Assert.Equal(0xB4, CellDatIds.LandblockY(0xA9B40170));
    }

    // ---------------------------------------------------------------- hostile input

    [Fact]
    public void EveryStrictPrefix_ThrowsDatFormatException()
    {
        AssertAllPrefixesThrow<LandBlock>(LandBlockBytes(), LandBlockId);
        AssertAllPrefixesThrow<EnvCell>(EnvCellBytes(), CellId);
        AssertAllPrefixesThrow<LandBlockInfo>(LandBlockInfoBytes(), InfoId);
    }

    private static void AssertAllPrefixesThrow<T>(byte[] valid, uint id)
        where T : IDatRecord<T>
    {
        DatRecord.Parse<T>(valid, id); // the whole payload is fine
        for (int len = 0; len < valid.Length; len++)
        {
            var prefix = valid.AsSpan(0, len).ToArray();
            var ex = Record.Exception(() => DatRecord.Parse<T>(prefix, id));
            Assert.True(ex is DatFormatException, $"{typeof(T).Name} prefix of {len} bytes: expected DatFormatException, got {ex?.GetType().Name ?? "no exception"}");
        }
    }

    [Theory]
    [InlineData(0x7FFFFFFFu)]
    [InlineData(0xFFFFFFFFu)]
    [InlineData(2u)]
    public void EnvCell_StaticCountBeyondPayload_ThrowsBeforeAllocating(uint count)
    {
        var bytes = EnvCellBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(EnvCellStaticCountOffset), count);
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<EnvCell>(bytes, CellId));
        Assert.Equal(CellId, ex.RecordId);
        Assert.Equal(EnvCellStaticCountOffset, ex.PayloadOffset); // reported at the count field itself
    }

    [Theory]
    [InlineData(0x7FFFFFFFu)]
    [InlineData(0xFFFFFFFFu)]
    public void LandBlockInfo_ObjectCountBeyondPayload_Throws(uint count)
    {
        var bytes = LandBlockInfoBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(InfoObjectCountOffset), count);
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes, InfoId));
        Assert.Equal(InfoObjectCountOffset, ex.PayloadOffset);
    }

    [Fact]
    public void LandBlockInfo_HugePortalAndRestrictionCounts_Throw()
    {
        var bytes = LandBlockInfoBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(84), 0x7FFFFFFFu); // building portal count
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes, InfoId));

        bytes = LandBlockInfoBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(94), (ushort)0xFFFF); // portal stab count
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes, InfoId));

        bytes = LandBlockInfoBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(116), (ushort)0xFFFF); // restriction count
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes, InfoId));

        bytes = LandBlockInfoBytes();
        BitConverter.TryWriteBytes(bytes.AsSpan(44), (ushort)0xFFFF); // building count
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<LandBlockInfo>(bytes, InfoId));
    }

    [Fact]
    public void EnvCell_TrailingBytes_AreRejected()
    {
        var bytes = EnvCellBytes().Concat(new byte[] { 0 }).ToArray();
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<EnvCell>(bytes, CellId));
    }

    // ---------------------------------------------------------------- JSON

    [Fact]
    public void Records_SurviveJsonRoundTrip()
    {
        var options = new JsonSerializerOptions { IncludeFields = true };
        AssertJson<EnvCell>(EnvCellBytes(), CellId, options);
        AssertJson<LandBlockInfo>(LandBlockInfoBytes(), InfoId, options);
        AssertJson<LandBlock>(LandBlockBytes(), LandBlockId, options);
    }

    private static void AssertJson<T>(byte[] bytes, uint id, JsonSerializerOptions options)
        where T : IDatRecord<T>
    {
        var record = DatRecord.Parse<T>(bytes, id);
        var json = JsonSerializer.Serialize(record, options);
        var back = JsonSerializer.Deserialize<T>(json, options);
        Assert.NotNull(back);
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(DatRecord.ToBytes(back)));
    }

    // ---------------------------------------------------------------- properties

    private static readonly Gen<float> GenAnyFloat = Gen.UInt.Select(BitConverter.UInt32BitsToSingle);

    private static readonly Gen<Frame> GenFrame =
        Gen.Select(GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat,
            (x, y, z, qw, qx, qy, qz) => new Frame(new Vector3(x, y, z), new Quaternion(qx, qy, qz, qw)));

    private static readonly Gen<Stab> GenStab = Gen.Select(Gen.UInt, GenFrame, (id, f) => new Stab(id, f));

    private static readonly Gen<CellPortal> GenCellPortal =
        Gen.Select(Gen.UShort, Gen.UShort, Gen.UShort, Gen.UShort,
            (f, poly, other, op) => new CellPortal { Flags = (PortalFlags)f, PolygonId = poly, OtherCellId = other, OtherPortalId = op });

    private static readonly Gen<EnvCell> GenEnvCell =
        Gen.Select(
            Gen.Select(Gen.UInt, Gen.UInt, Gen.Bool, Gen.UInt, Gen.UShort.List[0, 20], Gen.UShort, (a, b, c, d, e, f) => (a, b, c, d, e, f)),
            Gen.Select(Gen.UShort, GenFrame, GenCellPortal.List[0, 12], Gen.UShort.List[0, 30], GenStab.List[0, 6], Gen.UInt, (a, b, c, d, e, f) => (a, b, c, d, e, f)),
            (head, tail) =>
            {
                var (id, flags, sameId, second, surfaces, env) = head;
                var (cs, frame, portals, visible, statics, restriction) = tail;
                var f = (EnvCellFlags)flags;
                return new EnvCell
                {
                    Id = id,
                    Flags = f,
                    RepeatedId = sameId || second == id ? null : second, // null is how a record repeating its own id reads back
                    Surfaces = [.. surfaces],
                    EnvironmentId = env,
                    CellStructure = cs,
                    Position = frame,
                    Portals = [.. portals],
                    VisibleCells = [.. visible],
                    StaticObjects = (f & EnvCellFlags.HasStaticObjs) != 0 ? statics : [],
                    RestrictionObj = (f & EnvCellFlags.HasRestrictionObj) != 0 ? restriction : 0,
                };
            });

    private static readonly Gen<BuildingPortal> GenBuildingPortal =
        Gen.Select(Gen.UShort, Gen.UShort, Gen.UShort, Gen.UShort.List[0, 9],
            (f, other, op, stabs) => new BuildingPortal { Flags = (PortalFlags)f, OtherCellId = other, OtherPortalId = op, StabList = stabs });

    private static readonly Gen<BuildInfo> GenBuildInfo =
        Gen.Select(Gen.UInt, GenFrame, Gen.UInt, GenBuildingPortal.List[0, 5],
            (model, frame, leaves, portals) => new BuildInfo { ModelId = model, Frame = frame, NumLeaves = leaves, Portals = portals });

    private static readonly Gen<LandBlockInfo> GenLandBlockInfo =
        Gen.Select(Gen.UInt, Gen.UInt, GenStab.List[0, 6], GenBuildInfo.List[0, 4], Gen.UShort, Gen.UShort,
            Gen.Select(Gen.UInt, Gen.UInt, (k, v) => new RestrictionEntry(k, v)).List[0, 6],
            (id, cells, objects, buildings, mask, buckets, restrictions) =>
            {
                var info = new LandBlockInfo
                {
                    Id = id,
                    NumCells = cells,
                    Objects = objects,
                    Buildings = buildings,
                    PackMask = mask,
                };
                if (info.HasRestrictionTable)
                {
                    info.RestrictionBucketCount = buckets;
                    info.Restrictions = restrictions;
                }
                return info;
            });

    [Fact]
    public void Property_EnvCell_WriteReadWrite_IsStable() =>
        GenEnvCell.Sample(cell =>
        {
            var bytes = DatRecord.ToBytes(cell);
            int expected = 12 + 4 + 2 * cell.Surfaces.Length + 4 + 28 + 8 * cell.Portals.Length + 2 * cell.VisibleCells.Length
                + (cell.HasStaticObjs ? 4 + 32 * cell.StaticObjects.Count : 0) + (cell.HasRestrictionObj ? 4 : 0);
            Assert.Equal(expected, bytes.Length); // no padding anywhere
            var parsed = RoundTrip.AssertStable(cell);
            Assert.Equal(cell.Flags, parsed.Flags);
            Assert.Equal(cell.RepeatedId == cell.Id ? null : cell.RepeatedId, parsed.RepeatedId);
            Assert.Equal(cell.Surfaces, parsed.Surfaces);
            Assert.Equal(cell.VisibleCells, parsed.VisibleCells);
            Assert.Equal(cell.Portals.Length, parsed.Portals.Length);
            Assert.Equal(cell.StaticObjects.Count, parsed.StaticObjects.Count);
        }, iter: 500);

    [Fact]
    public void Property_LandBlockInfo_WriteReadWrite_IsStable() =>
        GenLandBlockInfo.Sample(info =>
        {
            var bytes = DatRecord.ToBytes(info);
            // 16 fixed bytes, 32 per object; each building 40 + its portals, each portal padded to 4.
            int expected = 16 + 32 * info.Objects.Count + (info.HasRestrictionTable ? 4 + 8 * info.Restrictions.Count : 0);
            foreach (var b in info.Buildings)
            {
                expected += 40;
                foreach (var p in b.Portals)
                    expected += (8 + 2 * p.StabList.Count + 3) & ~3;
            }
            Assert.Equal(expected, bytes.Length);
            var parsed = RoundTrip.AssertStable(info);
            Assert.Equal(info.PackMask, parsed.PackMask);
            Assert.Equal(info.Objects.Count, parsed.Objects.Count);
            Assert.Equal(info.Buildings.Count, parsed.Buildings.Count);
            for (int i = 0; i < info.Buildings.Count; i++)
            {
                Assert.Equal(info.Buildings[i].Portals.Count, parsed.Buildings[i].Portals.Count);
                for (int j = 0; j < info.Buildings[i].Portals.Count; j++)
                    Assert.Equal(info.Buildings[i].Portals[j].StabList, parsed.Buildings[i].Portals[j].StabList);
            }
            Assert.Equal(info.Restrictions.Count, parsed.Restrictions.Count);
        }, iter: 500);

    [Fact]
    public void Property_LandBlock_RandomContent_RoundTripsByteExact() =>
        Gen.Select(Gen.UInt, Gen.UInt, Gen.UShort.Array[81], Gen.Byte.Array[81])
            .Sample((id, has, terrain, height) =>
            {
                var lb = new LandBlock { Id = id, HasObjects = has, Terrain = terrain, Height = height };
                var bytes = DatRecord.ToBytes(lb);
                Assert.Equal(252, bytes.Length);
                RoundTrip.AssertByteExact<LandBlock>(bytes, id);
                var parsed = RoundTrip.AssertStable(lb);
                Assert.Equal(terrain, parsed.Terrain);
                Assert.Equal(height, parsed.Height);
            }, iter: 200);

    [Fact]
    public void Property_EnvCell_RandomPrefixes_OnlyEverThrowDatFormatException() =>
        Gen.Select(GenEnvCell, Gen.Int[0, int.MaxValue]).Sample((cell, cut) =>
        {
            var bytes = DatRecord.ToBytes(cell);
            int len = cut % bytes.Length;
            var ex = Record.Exception(() => DatRecord.Parse<EnvCell>(bytes.AsSpan(0, len).ToArray(), cell.Id));
            Assert.IsType<DatFormatException>(ex);
        }, iter: 300);
}
