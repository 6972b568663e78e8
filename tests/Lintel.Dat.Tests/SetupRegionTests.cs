using System.Buffers.Binary;
using System.Numerics;
using System.Text;
using System.Text.Json;
using CsCheck;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Setup (0x02……), animation hooks and Region (0x13000000): byte-exact round trips and strict reading.</summary>
public class SetupRegionTests
{
    /// <summary>Little-endian byte builder for hand-written vectors; pad4 is relative to the first byte.</summary>
    private sealed class Bytes
    {
        private readonly List<byte> _b = [];

        public int Count => _b.Count;

        public Bytes U16(ushort v)
        {
            _b.Add((byte)v);
            _b.Add((byte)(v >> 8));
            return this;
        }

        public Bytes U32(uint v)
        {
            Span<byte> s = stackalloc byte[4];
            BinaryPrimitives.WriteUInt32LittleEndian(s, v);
            _b.AddRange(s.ToArray());
            return this;
        }

        public Bytes I32(int v) => U32((uint)v);
        public Bytes F32(float v) => U32(BitConverter.SingleToUInt32Bits(v));

        public Bytes F64(double v)
        {
            Span<byte> s = stackalloc byte[8];
            BinaryPrimitives.WriteDoubleLittleEndian(s, v);
            _b.AddRange(s.ToArray());
            return this;
        }

        public Bytes Vec(float x, float y, float z) => F32(x).F32(y).F32(z);

        /// <summary>Frame: origin, then quaternion W, X, Y, Z.</summary>
        public Bytes Frame(float x, float y, float z, float w = 1, float qx = 0, float qy = 0, float qz = 0) =>
            Vec(x, y, z).F32(w).F32(qx).F32(qy).F32(qz);

        /// <summary>Legacy PString: u16 length, bytes, zero pad to a multiple of 4.</summary>
        public Bytes Str(string s)
        {
            U16((ushort)s.Length);
            _b.AddRange(Encoding.Latin1.GetBytes(s));
            while (_b.Count % 4 != 0) _b.Add(0);
            return this;
        }

        public byte[] ToArray() => [.. _b];
    }

    // ---------------------------------------------------------------- Setup

    /// <summary>A small two-part Setup with one placement frame whose hooks cover several types.</summary>
    private static byte[] HandWrittenSetup()
    {
        var b = new Bytes();
        b.U32(0x02000123);                  // Id
        b.U32(0x00000007);                  // Flags: HasParent | HasDefaultScale | AllowFreeHeading
        b.U32(2);                           // NumParts
        b.U32(0x01000010);                  //   part 0 GfxObj
        b.U32(0x01000011);                  //   part 1 GfxObj
        b.U32(0xFFFFFFFF);                  // ParentIndex[0] (HasParent)
        b.U32(0);                           // ParentIndex[1]
        b.Vec(1, 1, 1);                     // DefaultScale[0] (HasDefaultScale)
        b.Vec(0.5f, 0.5f, 0.5f);            // DefaultScale[1]
        b.I32(1);                           // HoldingLocations count
        b.I32(1);                           //   key (ParentLocation: RightHand)
        b.I32(1);                           //   LocationType.PartId
        b.Frame(0.1f, 0.2f, 0.3f);          //   LocationType.Frame
        b.I32(0);                           // ConnectionPoints count
        b.I32(1);                           // PlacementFrames count
        b.U32(0);                           //   placement key (Default)
        b.Frame(0, 0, 0);                   //   frame for part 0
        b.Frame(0, 0, 0.6f, 0.70710677f, 0, 0, 0.70710677f); // frame for part 1
        b.U32(8);                           //   hook count
        b.U32(0x01).I32(1).U32(0x0A000042); //     Sound, forward, wave id
        b.U32(0x05).I32(0);                 //     ReplaceObject, both
        b.U16(1).U16(0x0123);               //       part 1, short packed id → 0x01000123
        b.U32(0x05).I32(-1);                //     ReplaceObject, backward
        b.U16(0).U16(0x8001).U16(0x2345);   //       part 0, long packed id → 0x01012345
        b.U32(0x05).I32(0);                 //     ReplaceObject, both
        b.U16(0).U16(0xC000).U16(0x0042);   //       long form of a small offset, reserved bit 0x4000 set → 0x01000042
        b.U32(0x03).I32(1);                 //     Attack, forward
        b.U32(1).F32(-0.5f).F32(1).F32(0.5f).F32(1).F32(2).F32(1.5f); // part, left x/y, right x/y, radius, height
        b.U32(0x1A).I32(0);                 //     CreateBlockingParticle (40-byte CreateParticle payload)
        b.U32(0x32000007).U32(1).Frame(0, 0, 1).U32(9); // emitter info, part, offset, emitter id
        b.U32(0x04).I32(0);                 //     AnimationDone, no payload
        b.U32(0x16).I32(-2);                //     SetOmega, "unknown" direction
        b.Vec(0, 0, 3.14159f);              //       omega
        b.U32(1);                           // CylSpheres count
        b.Vec(0, 0, 0).F32(0.3f).F32(1.2f); //   origin, radius, height
        b.U32(2);                           // Spheres count
        b.Vec(0, 0, 0.48f).F32(0.48f);      //   sphere 0
        b.Vec(0, 0, 0.72f).F32(0.48f);      //   sphere 1
        b.F32(1.2f);                        // Height
        b.F32(0.48f);                       // Radius
        b.F32(0.6f);                        // StepUpHeight
        b.F32(1.5f);                        // StepDownHeight
        b.Vec(0, 0, 0.6f).F32(0.8f);        // SortingSphere
        b.Vec(0, 0, 0.6f).F32(0.9f);        // SelectionSphere
        b.I32(1);                           // Lights count
        b.I32(0);                           //   key
        b.Frame(0, 0.5f, 1);                //   LightInfo.ViewSpaceLocation
        b.U32(0xFFFFEECC);                  //   colour (bytes CC EE FF FF)
        b.F32(2).F32(5).F32(0.25f);         //   intensity, falloff, cone angle
        b.U32(0x03000001);                  // DefaultAnimation
        b.U32(0x33000002);                  // DefaultScript
        b.U32(0x09000003);                  // DefaultMotionTable
        b.U32(0x20000004);                  // DefaultSoundTable
        b.U32(0x34000005);                  // DefaultScriptTable
        return b.ToArray();
    }

    [Fact]
    public void HandWrittenSetup_RoundTripsByteExact_AndExposesFields()
    {
        var bytes = HandWrittenSetup();
        var s = RoundTrip.AssertByteExact<Setup>(bytes, 0x02000123);

        Assert.Equal(0x02000123u, s.Id);
        Assert.Equal(SetupFlags.HasParent | SetupFlags.HasDefaultScale | SetupFlags.AllowFreeHeading, s.Flags);
        Assert.Equal([0x01000010u, 0x01000011u], s.Parts);
        Assert.Equal([0xFFFFFFFFu, 0u], s.ParentIndices);
        Assert.Equal(new Vector3(0.5f), s.DefaultScales[1]);
        Assert.Single(s.HoldingLocations);
        Assert.Equal(new Vector3(0.1f, 0.2f, 0.3f), s.HoldingLocations[0].Frame.Origin);
        Assert.Empty(s.ConnectionPoints);

        Assert.Equal(1.2f, s.Height);
        Assert.Equal(0.48f, s.Radius);
        Assert.Equal(0.6f, s.StepUpHeight);
        Assert.Equal(1.5f, s.StepDownHeight);
        Assert.Equal(2, s.Spheres.Count);
        Assert.All(s.Spheres, sp => Assert.Equal(0.48f, sp.Radius));
        Assert.Equal(0.72f, s.Spheres[1].Center.Z);
        Assert.Equal(new CylSphere(Vector3.Zero, 0.3f, 1.2f), s.CylSpheres[0]);
        Assert.Equal(0.9f, s.SelectionSphere.Radius);
        Assert.Equal(0xFFFFEECCu, s.Lights[0].Color.Value);
        Assert.Equal(0.25f, s.Lights[0].ConeAngle);
        Assert.Equal(0x34000005u, s.DefaultScriptTable);

        var frame = Assert.Single(s.PlacementFrames);
        Assert.Equal(0u, frame.Placement);
        Assert.Equal(2, frame.AnimationFrame.Frames.Count);
        Assert.Equal(0.70710677f, frame.AnimationFrame.Frames[1].Orientation.W);
        Assert.Equal(0.70710677f, frame.AnimationFrame.Frames[1].Orientation.Z);

        var hooks = frame.AnimationFrame.Hooks;
        Assert.Equal(8, hooks.Count);
        var sound = Assert.IsType<SoundHook>(hooks[0]);
        Assert.Equal(AnimationHookDirection.Forward, sound.Direction);
        Assert.Equal(0x0A000042u, sound.WaveId);

        var shortForm = Assert.IsType<ReplaceObjectHook>(hooks[1]);
        Assert.Equal((ushort)1, shortForm.PartIndex);
        Assert.Equal(0x01000123u, shortForm.GfxObjId);
        Assert.False(shortForm.LongForm);

        var longForm = Assert.IsType<ReplaceObjectHook>(hooks[2]);
        Assert.Equal(AnimationHookDirection.Backward, longForm.Direction);
        Assert.Equal(0x01012345u, longForm.GfxObjId);
        Assert.True(longForm.LongForm);

        var longSmall = Assert.IsType<ReplaceObjectHook>(hooks[3]);
        Assert.Equal(0x01000042u, longSmall.GfxObjId);
        Assert.True(longSmall.LongForm); // kept, so the 6-byte form is written back
        Assert.True(longSmall.LongFormBit14); // ignored by readers, kept for the round trip
        Assert.False(longForm.LongFormBit14);

        var attack = Assert.IsType<AttackHook>(hooks[4]);
        Assert.Equal(1.5f, attack.Height);
        Assert.Equal(-0.5f, attack.LeftX);

        var blocking = Assert.IsType<CreateBlockingParticleHook>(hooks[5]);
        Assert.Equal(AnimationHookType.CreateBlockingParticle, blocking.Type);
        Assert.Equal(0x32000007u, blocking.EmitterInfoId);
        Assert.Equal(9u, blocking.EmitterId);
        Assert.Equal(1f, blocking.Offset.Origin.Z);

        Assert.IsType<AnimationDoneHook>(hooks[6]);
        var omega = Assert.IsType<SetOmegaHook>(hooks[7]);
        Assert.Equal(AnimationHookDirection.Unknown, omega.Direction);
        Assert.Equal(3.14159f, omega.Axis.Z);
    }

    [Theory]
    [InlineData(0x00u)]
    [InlineData(0x1Bu)]
    [InlineData(0xDEADBEEFu)]
    public void UnknownHookType_Throws_NamingTheType(uint type)
    {
        var b = new Bytes();
        b.U32(0x02000001).U32(0).U32(0);    // id, flags, no parts
        b.I32(0).I32(0);                    // no holding locations / connection points
        b.I32(1).U32(0);                    // one placement, key 0, (no part frames)
        b.U32(1);                           // one hook
        b.U32(type).I32(0).U32(0).U32(0);   // the bad hook plus some bytes
        var bytes = b.ToArray();
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<Setup>(bytes, 0x02000001));
        Assert.Contains($"0x{type:X8}", ex.Message);
        Assert.Contains("hook type", ex.Message);
        Assert.Equal(0x02000001u, ex.RecordId);
        Assert.Equal(32, ex.PayloadOffset); // the hook's type field
    }

    [Fact]
    public void EveryStrictPrefixOfASetup_ThrowsDatFormatException()
    {
        var bytes = HandWrittenSetup();
        AssertEveryPrefixThrows<Setup>(bytes, 0x02000123);
    }

    [Fact]
    public void PersonSetup_BuiltFromCode_IsStable()
    {
        var person = new Setup
        {
            Id = 0x02000001,
            Parts = [0x01000001],
            PlacementFrames = [new PlacementFrame { AnimationFrame = new AnimationFrame { Frames = [Frame.Identity] } }],
            Spheres = [new DatSphere(new Vector3(0, 0, 0.48f), 0.48f), new DatSphere(new Vector3(0, 0, 0.72f), 0.48f)],
            Height = 1.2f,
            Radius = 0.48f,
            StepUpHeight = 0.6f,
            StepDownHeight = 1.5f,
            SortingSphere = new DatSphere(new Vector3(0, 0, 0.6f), 0.6f),
            SelectionSphere = new DatSphere(new Vector3(0, 0, 0.6f), 0.6f),
        };
        var back = RoundTrip.AssertStable(person);
        Assert.Equal(1.2f, back.Height);
        Assert.Equal(0.6f, back.StepUpHeight);
        Assert.Equal(1.5f, back.StepDownHeight);
        Assert.Equal(2, back.Spheres.Count);
        // 4+4+4+4 (id, flags, count, part) + 4+4 (holding, connection) + 4+4+28+4 (placement) + 4+4+32 (cyl, spheres)
        // + 16 (height..step-down) + 32 (sorting, selection) + 4 (lights) + 20 (defaults)
        Assert.Equal(176, DatRecord.ToBytes(person).Length);
    }

    [Fact]
    public void SetupWrite_RejectsInconsistentPerPartLists()
    {
        var s = new Setup { Parts = [0x01000001, 0x01000002], Flags = SetupFlags.HasParent, ParentIndices = [0] };
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(s));

        s = new Setup
        {
            Parts = [0x01000001, 0x01000002],
            PlacementFrames = [new PlacementFrame { AnimationFrame = new AnimationFrame { Frames = [Frame.Identity] } }],
        };
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(s));
    }

    [Fact]
    public void ReplaceObjectHook_PicksTheLongFormWhenTheOffsetNeedsIt()
    {
        static byte[] Encode(ReplaceObjectHook h)
        {
            var w = new DatWriter();
            h.Write(w);
            return w.ToArray();
        }

        Assert.Equal(12, Encode(new ReplaceObjectHook { GfxObjId = 0x01007FFF }).Length);
        var big = Encode(new ReplaceObjectHook { PartIndex = 3, GfxObjId = 0x01008000 });
        Assert.Equal("050000000000000003000080" + "0080", Convert.ToHexString(big));
        Assert.Throws<InvalidOperationException>(() => Encode(new ReplaceObjectHook { GfxObjId = 0x00FFFFFF }));
    }

    [Fact]
    public void Setup_WithHooks_SurvivesJson()
    {
        var options = new JsonSerializerOptions { IncludeFields = true };
        var s = DatRecord.Parse<Setup>(HandWrittenSetup(), 0x02000123);
        var json = JsonSerializer.Serialize(s, options);
        Assert.Contains("\"$hook\":\"ReplaceObject\"", json);
        var back = JsonSerializer.Deserialize<Setup>(json, options)!;
        Assert.Equal(Convert.ToHexString(HandWrittenSetup()), Convert.ToHexString(DatRecord.ToBytes(back)));
    }

    // ---------------------------------------------------------------- Setup property test

    private static readonly Gen<float> GenAnyFloat = Gen.UInt.Select(BitConverter.UInt32BitsToSingle);

    private static readonly Gen<Frame> GenFrame =
        Gen.Select(GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat,
            (x, y, z, w, qx, qy, qz) => new Frame(new Vector3(x, y, z), new Quaternion(qx, qy, qz, w)));

    /// <summary>Payload sizes per hook type, written from the spec table (§3.7); 0x05 is variable.</summary>
    private static readonly int[] HookPayloadSize =
        [-1, 4, 4, 28, 0, -1, 4, 16, 12, 16, 12, 16, 8, 40, 4, 4, 4, 0, 4, 8, 12, 16, 12, 8, 12, 4, 40];

    /// <summary>A random hook, made as raw bytes (any bit patterns) and parsed, so every type and payload shape is covered.</summary>
    private static readonly Gen<AnimationHook> GenHook =
        Gen.Select(Gen.UInt[1, 0x1A], Gen.Int, Gen.Byte.Array[40], Gen.Bool).Select((type, dir, payload, longForm) =>
        {
            var b = new Bytes();
            b.U32(type).I32(dir);
            int size = HookPayloadSize[type];
            var raw = new List<byte>(payload);
            if (type == 0x05)
            {
                raw[3] = longForm ? (byte)(raw[3] | 0x80) : (byte)(raw[3] & 0x7F);
                size = longForm ? 6 : 4;
            }
            var bytes = b.ToArray().Concat(raw.Take(size)).ToArray();
            var reader = new DatReader(bytes);
            var hook = AnimationHook.Read(ref reader);
            reader.ExpectEnd("hook");
            Assert.Equal((AnimationHookType)type, hook.Type);
            return hook;
        });

    private static Gen<AnimationFrame> GenAnimationFrame(int parts) =>
        Gen.Select(GenFrame.List[parts, parts], GenHook.List[0, 5],
            (frames, hooks) => new AnimationFrame { Frames = frames, Hooks = hooks });

    private static readonly Gen<SetupLocation> GenLocation =
        Gen.Select(Gen.Int, Gen.Int, GenFrame, (k, p, f) => new SetupLocation { Key = k, PartId = p, Frame = f });

    private static readonly Gen<DatSphere> GenSphere =
        Gen.Select(GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, (x, y, z, r) => new DatSphere(new Vector3(x, y, z), r));

    private static readonly Gen<SetupLight> GenLight =
        Gen.Select(Gen.Int, GenFrame, Gen.UInt, GenAnyFloat, GenAnyFloat, GenAnyFloat,
            (k, f, c, i, fo, a) => new SetupLight { Key = k, ViewSpaceLocation = f, Color = new ColorArgb(c), Intensity = i, Falloff = fo, ConeAngle = a });

    private static readonly Gen<Setup> GenSetup =
        from parts in Gen.UInt.List[0, 4]
        from flags in Gen.UInt
        from parents in Gen.UInt.List[parts.Count, parts.Count]
        from scales in Gen.Select(GenAnyFloat, GenAnyFloat, GenAnyFloat, (x, y, z) => new Vector3(x, y, z)).List[parts.Count, parts.Count]
        from holding in GenLocation.List[0, 3]
        from connection in GenLocation.List[0, 3]
        from placements in Gen.Select(Gen.UInt, GenAnimationFrame(parts.Count),
            (k, f) => new PlacementFrame { Placement = k, AnimationFrame = f }).List[0, 3]
        from cyl in Gen.Select(GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat, GenAnyFloat,
            (x, y, z, r, h) => new CylSphere(new Vector3(x, y, z), r, h)).List[0, 3]
        from spheres in GenSphere.List[0, 3]
        from heights in GenAnyFloat.Array[4]
        from sort in GenSphere
        from selection in GenSphere
        from lights in GenLight.List[0, 2]
        from defaults in Gen.UInt.Array[5]
        select new Setup
        {
            Id = defaults[0] | 0x02000000,
            Flags = (SetupFlags)flags,
            Parts = parts,
            ParentIndices = (flags & 1) != 0 ? parents : [],
            DefaultScales = (flags & 2) != 0 ? scales : [],
            HoldingLocations = holding,
            ConnectionPoints = connection,
            PlacementFrames = placements,
            CylSpheres = cyl,
            Spheres = spheres,
            Height = heights[0],
            Radius = heights[1],
            StepUpHeight = heights[2],
            StepDownHeight = heights[3],
            SortingSphere = sort,
            SelectionSphere = selection,
            Lights = lights,
            DefaultAnimation = defaults[0],
            DefaultScript = defaults[1],
            DefaultMotionTable = defaults[2],
            DefaultSoundTable = defaults[3],
            DefaultScriptTable = defaults[4],
        };

    [Fact]
    public void RandomSetups_RoundTripByteExact()
    {
        GenSetup.Sample(setup =>
        {
            var parsed = RoundTrip.AssertStable(setup); // every field of the parsed Setup equals the written one
            Assert.Equal(setup.Parts, parsed.Parts);
            Assert.Equal(setup.PlacementFrames.Count, parsed.PlacementFrames.Count);
            Assert.Equal(BitConverter.SingleToUInt32Bits(setup.StepDownHeight), BitConverter.SingleToUInt32Bits(parsed.StepDownHeight));
        }, iter: 300);
    }

    [Fact]
    public void RandomSetups_TruncatedAnywhere_ThrowDatFormatException()
    {
        Gen.Select(GenSetup, Gen.Int[0, int.MaxValue]).Sample((setup, cut) =>
        {
            var bytes = DatRecord.ToBytes(setup);
            var prefix = bytes.AsSpan(0, cut % bytes.Length).ToArray();
            Assert.Throws<DatFormatException>(() => DatRecord.Parse<Setup>(prefix, setup.Id));
        }, iter: 300);
    }

    // ---------------------------------------------------------------- Region

    private static float HeightFor(int i) => i * 2f + (i * i / 1000f);

    internal static Region FullRegion()
    {
        var landDefs = new LandDefs
        {
            NumBlockLength = 255,
            NumBlockWidth = 255,
            SquareLength = 24,
            LBlockLength = 8,
            VertexPerCell = 1,
            MaxObjHeight = 200,
            SkyHeight = 1000,
            RoadWidth = 5,
        };
        for (int i = 0; i < 256; i++)
            landDefs.LandHeightTable[i] = HeightFor(i);

        return new Region
        {
            RegionNumber = 1,
            Version = 3,
            Name = "Dereth",
            LandDefs = landDefs,
            GameTime = new GameTime
            {
                ZeroTimeOfYear = 3600.5,
                ZeroYear = 10,
                DayLength = 7620,
                DaysPerYear = 360,
                YearSpec = "P.Y.",
                TimesOfDay =
                [
                    new TimeOfDay { Start = 0, IsNight = 1, Name = "Darktide" },
                    new TimeOfDay { Start = 0.25f, IsNight = 0, Name = "Dawnsong" },
                ],
                DaysOfWeek = ["Snowreap", "Coldeve", "Wintersebb"],
                Seasons = [new Season { StartDate = 0, Name = "Winter" }, new Season { StartDate = 90, Name = "Spring" }],
            },
            PartsMask = RegionParts.HasSkyInfo | RegionParts.HasSoundInfo | RegionParts.HasSceneInfo | RegionParts.HasRegionMisc,
            Sky = new SkyDesc
            {
                TickSize = 0.5,
                LightTickSize = 0.25,
                DayGroups =
                [
                    new DayGroup
                    {
                        ChanceOfOccur = 1,
                        DayName = "Sunny",
                        SkyObjects = [new SkyObject { BeginTime = 0.1f, EndTime = 0.9f, DefaultGfxObjId = 0x01004C36, Properties = 5 }],
                        SkyTimes =
                        [
                            new SkyTimeOfDay
                            {
                                Begin = 0.2f,
                                DirBright = 1,
                                DirColor = new ColorArgb(0xFFFFEEDD),
                                AmbColor = new ColorArgb(0xFF404040),
                                WorldFogColor = new ColorArgb(0xFF8090A0),
                                MaxWorldFog = 500,
                                WorldFog = 1,
                                SkyObjectReplaces = [new SkyObjectReplace { ObjectIndex = 0, GfxObjId = 0x01004C37, Luminosity = 1 }],
                            },
                        ],
                    },
                ],
            },
            Sound = new SoundDesc
            {
                StbDescs =
                [
                    new AmbientStbDesc
                    {
                        StbId = 0x20000010,
                        AmbientSounds = [new AmbientSoundDesc { SoundType = 7, Volume = 0.5f, BaseChance = 0.1f, MinRate = 1, MaxRate = 5 }],
                    },
                ],
            },
            Scene = new SceneDesc { SceneTypes = [new SceneType { StbIndex = 0, Scenes = [0x12000001, 0x12000002] }] },
            Terrain = new TerrainDesc
            {
                TerrainTypes =
                [
                    new TerrainTypeInfo { TerrainName = "BarrenRock", TerrainColor = new ColorArgb(0xFF808080), SceneTypes = [0] },
                    new TerrainTypeInfo { TerrainName = "Grassland", TerrainColor = new ColorArgb(0xFF00A000), SceneTypes = [0, 1] },
                ],
                LandSurfaces = new LandSurf
                {
                    TexMerge = new TexMerge
                    {
                        BaseTexSize = 512,
                        CornerTerrainMaps = [new TerrainAlphaMap { TCode = 8, TextureId = 0x05003000 }],
                        SideTerrainMaps = [new TerrainAlphaMap { TCode = 9, TextureId = 0x05003001 }],
                        RoadMaps = [new RoadAlphaMap { RCode = 5, TextureId = 0x05003002 }],
                        TerrainDescs =
                        [
                            new TerrainTextureDesc
                            {
                                TerrainType = 1,
                                TerrainTex = new TerrainTex { TextureId = 0x05000101, TexTiling = 4, DetailTexTiling = 8, DetailTextureId = 0x05000200 },
                            },
                        ],
                    },
                },
            },
            Misc = new RegionMisc { Version = 1, GameMapId = 0x06000001, AutotestMapId = 2, AutotestMapSize = 3, ClearCellId = 4, ClearMonsterId = 5 },
        };
    }

    [Fact]
    public void CodeBuiltRegion_WithAllParts_IsStable()
    {
        var region = FullRegion();
        var bytes = DatRecord.ToBytes(region);
        var back = RoundTrip.AssertStable(region);
        RoundTrip.AssertByteExact<Region>(bytes, Region.DefaultId);

        Assert.Equal(Region.DefaultId, back.Id);
        Assert.Equal("Dereth", back.Name);
        Assert.Equal(256, back.LandDefs.LandHeightTable.Length);
        for (int i = 0; i < 256; i++)
            Assert.Equal(HeightFor(i), back.LandDefs.LandHeightTable[i]);
        Assert.Equal(24f, back.LandDefs.SquareLength);
        Assert.Equal(255, back.LandDefs.NumBlockWidth);

        // Layout: id, number, version (12), "Dereth" (2 + 6 = 8, already aligned), then LandDefs (32 + 1024).
        Assert.Equal(HeightFor(1), BinaryPrimitives.ReadSingleLittleEndian(bytes.AsSpan(20 + 32 + 4)));
        Assert.Equal(HeightFor(255), BinaryPrimitives.ReadSingleLittleEndian(bytes.AsSpan(20 + 32 + (4 * 255))));
        Assert.Equal(7620f, BitConverter.ToSingle(bytes, 20 + LandDefs.Size + 12)); // GameTime.DayLength

        Assert.Equal(["Snowreap", "Coldeve", "Wintersebb"], back.GameTime.DaysOfWeek);
        Assert.Equal(1u, back.GameTime.TimesOfDay[0].IsNight);
        Assert.Equal("Spring", back.GameTime.Seasons[1].Name);
        Assert.NotNull(back.Sky);
        Assert.Equal(0x01004C37u, back.Sky.DayGroups[0].SkyTimes[0].SkyObjectReplaces[0].GfxObjId);
        Assert.NotNull(back.Sound);
        Assert.Equal(0x20000010u, back.Sound.StbDescs[0].StbId);
        Assert.NotNull(back.Scene);
        Assert.Equal([0x12000001u, 0x12000002u], back.Scene.SceneTypes[0].Scenes);
        Assert.Equal("Grassland", back.Terrain.TerrainTypes[1].TerrainName);
        Assert.Equal(0x05000200u, back.Terrain.LandSurfaces.TexMerge.TerrainDescs[0].TerrainTex.DetailTextureId);
        Assert.NotNull(back.Misc);
        Assert.Equal(5u, back.Misc.ClearMonsterId);

        // The last 24 bytes are RegionMisc (it comes after the terrain description).
        Assert.Equal(5u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(bytes.Length - 4)));
        Assert.Equal(0x06000001u, BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(bytes.Length - 20)));
    }

    [Fact]
    public void Region_OptionalPartsAreInSkySoundSceneOrder()
    {
        var bytes = DatRecord.ToBytes(FullRegion());
        int sky = FindU32(bytes, 0x01004C36);     // a SkyObject GfxObj
        int sound = FindU32(bytes, 0x20000010);   // the ambient sound table id
        int scene = FindU32(bytes, 0x12000001);   // a Scene id
        int terrain = FindU32(bytes, 0x05003000); // a corner alpha map texture
        Assert.True(sky > 0 && sky < sound && sound < scene && scene < terrain, $"{sky} {sound} {scene} {terrain}");
    }

    private static int FindU32(byte[] bytes, uint value)
    {
        for (int i = 0; i + 4 <= bytes.Length; i++)
        {
            if (BinaryPrimitives.ReadUInt32LittleEndian(bytes.AsSpan(i)) == value)
                return i;
        }
        return -1;
    }

    [Fact]
    public void Region_WithoutOptionalParts_RoundTrips()
    {
        var region = FullRegion();
        region.Sky = null;
        region.Sound = null;
        region.Scene = null;
        region.Misc = null;
        region.PartsMask = (RegionParts)0x4; // an undefined bit, carries no data, kept as read
        var bytes = DatRecord.ToBytes(region);
        var back = RoundTrip.AssertByteExact<Region>(bytes, Region.DefaultId);
        Assert.Null(back.Sky);
        Assert.Null(back.Sound);
        Assert.Null(back.Scene);
        Assert.Null(back.Misc);
        Assert.Equal((RegionParts)0x4, back.PartsMask);
        Assert.Equal(2, back.Terrain.TerrainTypes.Count);
        Assert.Equal(HeightFor(100), back.LandDefs.LandHeightTable[100]);
    }

    [Fact]
    public void HandWrittenMinimalRegion_RoundTripsByteExact()
    {
        var b = new Bytes();
        b.U32(0x13000000);                  // Id
        b.U32(1);                           // RegionNumber
        b.U32(2);                           // Version
        b.Str("Dereth");                    // RegionName (u16 6, "Dereth", no pad needed: 2 + 6 = 8)
        b.I32(255).I32(255).F32(24);        // LandDefs: NumBlockLength, NumBlockWidth, SquareLength
        b.I32(8).I32(1);                    //   LBlockLength, VertexPerCell
        b.F32(200).F32(1000).F32(5);        //   MaxObjHeight, SkyHeight, RoadWidth
        for (int i = 0; i < 256; i++)
            b.F32(i * 2);                   //   LandHeightTable[i]
        b.F64(0);                           // GameTime.ZeroTimeOfYear
        b.U32(10).F32(7620).U32(360);       //   ZeroYear, DayLength, DaysPerYear
        b.Str("P.Y.");                      //   YearSpec (2 + 4 = 6 → 2 pad bytes)
        b.U32(1).F32(0.5f).U32(0).Str("Midsong"); // one time of day (start, is-night, name + pad)
        b.U32(1).Str("Morningthaw");        //   one day of the week
        b.U32(0);                           //   no seasons
        b.U32(0x0);                         // PartsMask: nothing optional
        b.U32(1).Str("Water").U32(0xFF0000FF).U32(1).U32(3); // TerrainDesc: one type (name, colour, 1 scene type: 3)
        b.U32(0);                           // LandSurf.Type
        b.U32(256);                         // TexMerge.BaseTexSize
        b.U32(0).U32(0).U32(0);             //   no corner / side / road maps
        b.U32(0);                           //   no terrain textures
        var bytes = b.ToArray();
        var r = RoundTrip.AssertByteExact<Region>(bytes, 0x13000000);
        Assert.Equal(510f, r.LandDefs.LandHeightTable[255]);
        Assert.Equal("P.Y.", r.GameTime.YearSpec);
        Assert.Equal("Midsong", r.GameTime.TimesOfDay[0].Name);
        Assert.Equal("Water", r.Terrain.TerrainTypes[0].TerrainName);
        Assert.Equal([3u], r.Terrain.TerrainTypes[0].SceneTypes);
        Assert.Null(r.Sky);
    }

    [Fact]
    public void RegionWrite_RejectsMaskAndPartsThatDisagree()
    {
        var region = FullRegion();
        region.Sky = null;
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));

        region = FullRegion();
        region.PartsMask &= ~RegionParts.HasRegionMisc;
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));

        region = FullRegion();
        region.LandDefs.LandHeightTable = new float[255];
        Assert.Throws<InvalidOperationException>(() => DatRecord.ToBytes(region));
    }

    [Fact]
    public void EveryStrictPrefixOfARegion_ThrowsDatFormatException()
    {
        AssertEveryPrefixThrows<Region>(DatRecord.ToBytes(FullRegion()), Region.DefaultId);
    }

    [Fact]
    public void Region_SurvivesJson()
    {
        var options = new JsonSerializerOptions { IncludeFields = true };
        var bytes = DatRecord.ToBytes(FullRegion());
        var json = JsonSerializer.Serialize(DatRecord.Parse<Region>(bytes, Region.DefaultId), options);
        var back = JsonSerializer.Deserialize<Region>(json, options)!;
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(DatRecord.ToBytes(back)));
    }

    [Fact]
    public void HostileCounts_AreRejectedBeforeAllocation()
    {
        var b = new Bytes();
        b.U32(0x02000001).U32(0).U32(0x40000000); // id, flags, a part count far beyond the payload
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<Setup>(b.ToArray(), 0x02000001));
        Assert.Contains("part count", ex.Message);

        b = new Bytes();
        b.U32(0x02000001).U32(0).U32(0).I32(-1); // negative holding-location count
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<Setup>(b.ToArray(), 0x02000001));
    }

    private static void AssertEveryPrefixThrows<T>(byte[] bytes, uint id)
        where T : IDatRecord<T>
    {
        for (int len = 0; len < bytes.Length; len++)
        {
            var prefix = bytes.AsSpan(0, len).ToArray();
            try
            {
                DatRecord.Parse<T>(prefix, id);
                Assert.Fail($"a {len}-byte prefix of a {bytes.Length}-byte {typeof(T).Name} parsed without error");
            }
            catch (DatFormatException)
            {
            }
        }
    }
}
