using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Ambient sounds (present iff PartsMask has 0x01): u32-counted sound-table descriptions.</summary>
public sealed class SoundDesc
{
    public List<AmbientStbDesc> StbDescs { get; set; } = [];

    public static SoundDesc Read(ref DatReader reader)
    {
        int n = reader.ReadCount32(8, "SoundDesc count");
        var list = new List<AmbientStbDesc>(n);
        for (int i = 0; i < n; i++)
            list.Add(AmbientStbDesc.Read(ref reader));
        return new SoundDesc { StbDescs = list };
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32((uint)StbDescs.Count);
        foreach (var d in StbDescs)
            d.Write(writer);
    }
}

/// <summary>The ambient sounds of one sound table: u32 SoundTable id (0x20……), u32-counted ambient sounds.</summary>
public sealed class AmbientStbDesc
{
    public uint StbId { get; set; }
    public List<AmbientSoundDesc> AmbientSounds { get; set; } = [];

    public static AmbientStbDesc Read(ref DatReader reader)
    {
        var d = new AmbientStbDesc { StbId = reader.ReadUInt32("AmbientSTBDesc sound table id") };
        int n = reader.ReadCount32(AmbientSoundDesc.Size, "AmbientSTBDesc sound count");
        var list = new List<AmbientSoundDesc>(n);
        for (int i = 0; i < n; i++)
            list.Add(AmbientSoundDesc.Read(ref reader));
        d.AmbientSounds = list;
        return d;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(StbId);
        writer.WriteUInt32((uint)AmbientSounds.Count);
        foreach (var s in AmbientSounds)
            s.Write(writer);
    }
}

/// <summary>One ambient sound: u32 sound type, f32 volume, base chance, min rate, max rate (20 bytes).</summary>
public sealed class AmbientSoundDesc
{
    public const int Size = 20;

    public uint SoundType { get; set; }
    public float Volume { get; set; }

    /// <summary>0 means the sound plays continuously (ACE).</summary>
    public float BaseChance { get; set; }

    public float MinRate { get; set; }
    public float MaxRate { get; set; }

    public static AmbientSoundDesc Read(ref DatReader reader) => new()
    {
        SoundType = reader.ReadUInt32("AmbientSoundDesc sound type"),
        Volume = reader.ReadSingle("AmbientSoundDesc volume"),
        BaseChance = reader.ReadSingle("AmbientSoundDesc base chance"),
        MinRate = reader.ReadSingle("AmbientSoundDesc min rate"),
        MaxRate = reader.ReadSingle("AmbientSoundDesc max rate"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(SoundType);
        writer.WriteSingle(Volume);
        writer.WriteSingle(BaseChance);
        writer.WriteSingle(MinRate);
        writer.WriteSingle(MaxRate);
    }
}

/// <summary>Scenery (present iff PartsMask has 0x02): u32-counted scene types.</summary>
public sealed class SceneDesc
{
    public List<SceneType> SceneTypes { get; set; } = [];

    public static SceneDesc Read(ref DatReader reader)
    {
        int n = reader.ReadCount32(8, "SceneDesc scene type count");
        var list = new List<SceneType>(n);
        for (int i = 0; i < n; i++)
            list.Add(SceneType.Read(ref reader));
        return new SceneDesc { SceneTypes = list };
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32((uint)SceneTypes.Count);
        foreach (var t in SceneTypes)
            t.Write(writer);
    }
}

/// <summary>One scene type: u32 sound-table index (DRW "StbIndex"), u32-counted Scene ids (0x12……).</summary>
public sealed class SceneType
{
    public uint StbIndex { get; set; }
    public List<uint> Scenes { get; set; } = [];

    public static SceneType Read(ref DatReader reader)
    {
        var t = new SceneType { StbIndex = reader.ReadUInt32("SceneType sound table index") };
        int n = reader.ReadCount32(4, "SceneType scene count");
        var list = new List<uint>(n);
        for (int i = 0; i < n; i++)
            list.Add(reader.ReadUInt32("SceneType scene id"));
        t.Scenes = list;
        return t;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(StbIndex);
        writer.WriteUInt32((uint)Scenes.Count);
        foreach (var s in Scenes)
            writer.WriteUInt32(s);
    }
}
