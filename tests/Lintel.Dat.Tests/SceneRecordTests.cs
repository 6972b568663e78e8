using System.Numerics;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Scene (0x12……): the object descriptions landscape scenery is generated from; byte-exact and strict.</summary>
public class SceneRecordTests
{
    /// <summary>
    /// One object with the end-of-retail values of Scene 0x12000074's first object (obj 0x02000247, freq 0.352,
    /// displacement 7.38 / 7.02, scale 0.7–1.5, rotation 360; DatReaderWriter's EoR test asserts these) and a level
    /// base frame, slopes 0.95–1, align/orient/weenie 0: 8 + 76 bytes, laid out by hand from the field table.
    /// </summary>
    internal const string OneObjectHex =
        "74000012" + "01000000" +
        "47020002" + "00000000" + "00000000" + "00000000" + "0000803F" + "00000000" + "00000000" + "00000000" +
        "5839B43E" + "F628EC40" + "D7A3E040" + "3333333F" + "0000C03F" + "0000B443" + "3333733F" + "0000803F" +
        "00000000" + "00000000" + "00000000";

    [Fact]
    public void TheHandLaidOutSceneReadsFieldForFieldAndWritesBackByteExact()
    {
        var bytes = Convert.FromHexString(OneObjectHex);
        Assert.Equal(84, bytes.Length);
        var scene = RoundTrip.AssertByteExact<Scene>(bytes, 0x12000074);
        Assert.Equal(0x12000074u, scene.Id);
        var o = Assert.Single(scene.Objects);
        Assert.Equal(0x02000247u, o.ObjectId);
        Assert.Equal(Vector3.Zero, o.BaseLoc.Origin);
        Assert.Equal(Quaternion.Identity, o.BaseLoc.Orientation); // stored w first: 1, 0, 0, 0
        Assert.Equal(0.352f, o.Frequency);
        Assert.Equal(7.38f, o.DisplaceX);
        Assert.Equal(7.02f, o.DisplaceY);
        Assert.Equal(0.7f, o.MinScale);
        Assert.Equal(1.5f, o.MaxScale);
        Assert.Equal(360f, o.MaxRotation);
        Assert.Equal(0.95f, o.MinSlope);
        Assert.Equal(1f, o.MaxSlope);
        Assert.Equal(0u, o.Align);
        Assert.Equal(0u, o.Orient);
        Assert.Equal(0u, o.WeenieObj);
    }

    [Fact]
    public void SceneIsATypedPortalRecord()
    {
        Assert.Equal(DatRecordType.Scene, DatRecordTypes.Classify(DatKind.Portal, 0x12000074));
        Assert.True(DatRecordTypes.IsTyped(DatRecordType.Scene));
        var parsed = DatRecordTypes.Parse(DatRecordType.Scene, Convert.FromHexString(OneObjectHex), 0x12000074);
        Assert.IsType<Scene>(parsed);
    }

    [Fact]
    public void ManyObjectsWithEveryFieldSetRoundTrip()
    {
        var scene = new Scene { Id = 0x12000001 };
        for (int i = 0; i < 5; i++)
            scene.Objects.Add(new ObjectDesc
            {
                ObjectId = 0x01000000u + (uint)i,
                BaseLoc = new Frame(new Vector3(i, -i, 0.5f), Quaternion.Normalize(new Quaternion(0.1f * i, 0, 0.2f, 1))),
                Frequency = 0.1f * i,
                DisplaceX = i - 2,
                DisplaceY = 3 - i,
                MinScale = 0.5f,
                MaxScale = 1.5f + i,
                MaxRotation = 90 * i,
                MinSlope = 0.8f,
                MaxSlope = 1,
                Align = (uint)(i & 1),
                Orient = (uint)i,
                WeenieObj = i == 4 ? 1u : 0u,
            });
        var back = RoundTrip.AssertStable(scene);
        Assert.Equal(5, back.Objects.Count);
        Assert.Equal(8 + 5 * ObjectDesc.Size, DatRecord.ToBytes(scene).Length);
        Assert.Equal(1u, back.Objects[4].WeenieObj);
        Assert.Equal(3u, back.Objects[3].Orient);
    }

    [Fact]
    public void AnEmptySceneIsEightBytes()
    {
        var back = RoundTrip.AssertByteExact<Scene>(Convert.FromHexString("0100001200000000"), 0x12000001);
        Assert.Empty(back.Objects);
    }

    [Theory]
    [InlineData("74000012" + "02000000")]                  // two objects claimed, none there
    [InlineData("74000012" + "FFFFFFFF")]                  // a hostile count
    [InlineData("740000")]                                 // truncated id
    public void ACountLargerThanThePayloadIsADatFormatException(string hex)
    {
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<Scene>(Convert.FromHexString(hex), 0x12000074));
        Assert.Contains("0x12000074", ex.Message);
    }

    [Fact]
    public void TrailingBytesAreADatFormatException()
    {
        var bytes = Convert.FromHexString(OneObjectHex + "00");
        var ex = Assert.Throws<DatFormatException>(() => DatRecord.Parse<Scene>(bytes, 0x12000074));
        Assert.Contains("unread", ex.Message);
    }

    [Fact]
    public void ATruncatedObjectIsADatFormatException()
    {
        var bytes = Convert.FromHexString(OneObjectHex)[..80];
        Assert.Throws<DatFormatException>(() => DatRecord.Parse<Scene>(bytes, 0x12000074));
    }
}
