using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A Scene (portal dat 0x12……): the object descriptions landscape scenery is generated from (retail
/// <c>CLandBlock::get_land_scenes</c> picks one Scene per terrain vertex through the Region's scene tables).
/// On disk: u32 id, u32 object count, then that many 76-byte <see cref="ObjectDesc"/>s. No padding.
/// </summary>
public sealed class Scene : IDatRecord<Scene>
{
    /// <summary>The first id of the Scene range.</summary>
    public const uint IdPrefix = 0x12000000;

    public uint Id { get; set; }

    public List<ObjectDesc> Objects { get; set; } = [];

    public static Scene Read(ref DatReader reader)
    {
        var s = new Scene { Id = reader.ReadUInt32("Scene id") };
        int n = reader.ReadCount32(ObjectDesc.Size, "Scene object count");
        var objects = new List<ObjectDesc>(n);
        for (int i = 0; i < n; i++)
            objects.Add(ObjectDesc.Read(ref reader));
        s.Objects = objects;
        return s;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(Id);
        writer.WriteUInt32((uint)Objects.Count);
        foreach (var o in Objects)
            o.Write(writer);
    }
}

/// <summary>
/// One object of a <see cref="Scene"/> (76 bytes): the model, its base frame and the ranges the scenery generator
/// draws from — frequency, displacement, scale, rotation, slope — plus the align/orient words and the weenie flag.
/// </summary>
public sealed class ObjectDesc
{
    public const int Size = 76;

    /// <summary>A GfxObj (0x01……) or Setup (0x02……); 0 on server placeholders.</summary>
    public uint ObjectId { get; set; }

    /// <summary>Base frame relative to the terrain vertex. Its z is not used by placement (retail sets z on the terrain).</summary>
    public Frame BaseLoc { get; set; } = Frame.Identity;

    /// <summary>Probability in [0, 1] that the object is placed at a vertex.</summary>
    public float Frequency { get; set; }

    /// <summary>Random X displacement range in metres; ≤ 0 means none.</summary>
    public float DisplaceX { get; set; }

    /// <summary>Random Y displacement range in metres; ≤ 0 means none.</summary>
    public float DisplaceY { get; set; }

    public float MinScale { get; set; }
    public float MaxScale { get; set; }

    /// <summary>Random heading range in degrees; 0 keeps the base orientation.</summary>
    public float MaxRotation { get; set; }

    /// <summary>Lowest accepted terrain normal z (a cosine), inclusive.</summary>
    public float MinSlope { get; set; }

    /// <summary>Highest accepted terrain normal z (a cosine), inclusive.</summary>
    public float MaxSlope { get; set; }

    /// <summary>Non-zero: turn the object to face up the terrain slope.</summary>
    public uint Align { get; set; }

    /// <summary>Read and kept; no placement code is known to use it.</summary>
    public uint Orient { get; set; }

    /// <summary>Non-zero: a server-side placeholder the scenery generator never places.</summary>
    public uint WeenieObj { get; set; }

    public static ObjectDesc Read(ref DatReader reader) => new()
    {
        ObjectId = reader.ReadUInt32("ObjectDesc object id"),
        BaseLoc = reader.ReadFrame(),
        Frequency = reader.ReadSingle("ObjectDesc frequency"),
        DisplaceX = reader.ReadSingle("ObjectDesc displace x"),
        DisplaceY = reader.ReadSingle("ObjectDesc displace y"),
        MinScale = reader.ReadSingle("ObjectDesc min scale"),
        MaxScale = reader.ReadSingle("ObjectDesc max scale"),
        MaxRotation = reader.ReadSingle("ObjectDesc max rotation"),
        MinSlope = reader.ReadSingle("ObjectDesc min slope"),
        MaxSlope = reader.ReadSingle("ObjectDesc max slope"),
        Align = reader.ReadUInt32("ObjectDesc align"),
        Orient = reader.ReadUInt32("ObjectDesc orient"),
        WeenieObj = reader.ReadUInt32("ObjectDesc weenie object"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(ObjectId);
        writer.WriteFrame(BaseLoc);
        writer.WriteSingle(Frequency);
        writer.WriteSingle(DisplaceX);
        writer.WriteSingle(DisplaceY);
        writer.WriteSingle(MinScale);
        writer.WriteSingle(MaxScale);
        writer.WriteSingle(MaxRotation);
        writer.WriteSingle(MinSlope);
        writer.WriteSingle(MaxSlope);
        writer.WriteUInt32(Align);
        writer.WriteUInt32(Orient);
        writer.WriteUInt32(WeenieObj);
    }
}
