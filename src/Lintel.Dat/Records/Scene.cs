using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A Scene (portal dat 0x12……): the object descriptions landscape scenery is generated from (retail
/// <c>CLandBlock::get_land_scenes</c> picks one Scene per terrain vertex through the Region's scene tables).
/// On disk: u32 id, u32 object count, then that many 76-byte <see cref="ObjectDesc"/>s. No padding.
/// </summary>
public sealed class Scene : IDatRecord<Scene>, IDatTransferable<Scene>
{
    /// <summary>The first id of the Scene range.</summary>
    public const uint IdPrefix = 0x12000000;

    public uint Id { get; set; }

    public List<ObjectDesc> Objects { get; set; } = [];

    public static Scene Read(ref DatReader reader) => DatTransfer.Read<Scene>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, u32-counted object descriptions.</summary>
    static Scene IDatTransferable<Scene>.Transfer(ref DatTransfer t, Scene? value)
    {
        var s = value ?? new Scene();
        s.Id = t.U32(s.Id, "Scene id");
        int n = t.Count32(s.Objects?.Count ?? 0, ObjectDesc.Size, "Scene object count");
        s.Objects = t.List(s.Objects, n);
        return s;
    }
}

/// <summary>
/// One object of a <see cref="Scene"/> (76 bytes): the model, its base frame and the ranges the scenery generator
/// draws from — frequency, displacement, scale, rotation, slope — plus the align/orient words and the weenie flag.
/// </summary>
public sealed class ObjectDesc : IDatTransferable<ObjectDesc>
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

    public static ObjectDesc Read(ref DatReader reader) => DatTransfer.Read<ObjectDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 object id, Frame, eight f32 (frequency … max slope), u32 align, orient, weenie (76 bytes).</summary>
    static ObjectDesc IDatTransferable<ObjectDesc>.Transfer(ref DatTransfer t, ObjectDesc? value)
    {
        var o = value ?? new ObjectDesc();
        o.ObjectId = t.U32(o.ObjectId, "ObjectDesc object id");
        o.BaseLoc = t.Frame(o.BaseLoc, "ObjectDesc base location");
        o.Frequency = t.F32(o.Frequency, "ObjectDesc frequency");
        o.DisplaceX = t.F32(o.DisplaceX, "ObjectDesc displace x");
        o.DisplaceY = t.F32(o.DisplaceY, "ObjectDesc displace y");
        o.MinScale = t.F32(o.MinScale, "ObjectDesc min scale");
        o.MaxScale = t.F32(o.MaxScale, "ObjectDesc max scale");
        o.MaxRotation = t.F32(o.MaxRotation, "ObjectDesc max rotation");
        o.MinSlope = t.F32(o.MinSlope, "ObjectDesc min slope");
        o.MaxSlope = t.F32(o.MaxSlope, "ObjectDesc max slope");
        o.Align = t.U32(o.Align, "ObjectDesc align");
        o.Orient = t.U32(o.Orient, "ObjectDesc orient");
        o.WeenieObj = t.U32(o.WeenieObj, "ObjectDesc weenie object");
        return o;
    }
}
