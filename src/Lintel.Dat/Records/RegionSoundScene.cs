using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Ambient sounds (present iff PartsMask has 0x01): u32-counted sound-table descriptions.</summary>
public sealed class SoundDesc : IDatTransferable<SoundDesc>
{
    public List<AmbientStbDesc> StbDescs { get; set; } = [];

    public static SoundDesc Read(ref DatReader reader) => DatTransfer.Read<SoundDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SoundDesc IDatTransferable<SoundDesc>.Transfer(ref DatTransfer t, SoundDesc? value)
    {
        var d = value ?? new SoundDesc();
        int n = t.Count32(d.StbDescs?.Count ?? 0, 8, "SoundDesc count");
        d.StbDescs = t.List(d.StbDescs, n);
        return d;
    }
}

/// <summary>The ambient sounds of one sound table: u32 SoundTable id (0x20……), u32-counted ambient sounds.</summary>
public sealed class AmbientStbDesc : IDatTransferable<AmbientStbDesc>
{
    public uint StbId { get; set; }
    public List<AmbientSoundDesc> AmbientSounds { get; set; } = [];

    public static AmbientStbDesc Read(ref DatReader reader) => DatTransfer.Read<AmbientStbDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static AmbientStbDesc IDatTransferable<AmbientStbDesc>.Transfer(ref DatTransfer t, AmbientStbDesc? value)
    {
        var d = value ?? new AmbientStbDesc();
        d.StbId = t.U32(d.StbId, "AmbientSTBDesc sound table id");
        int n = t.Count32(d.AmbientSounds?.Count ?? 0, AmbientSoundDesc.Size, "AmbientSTBDesc sound count");
        d.AmbientSounds = t.List(d.AmbientSounds, n);
        return d;
    }
}

/// <summary>One ambient sound: u32 sound type, f32 volume, base chance, min rate, max rate (20 bytes).</summary>
public sealed class AmbientSoundDesc : IDatTransferable<AmbientSoundDesc>
{
    public const int Size = 20;

    public uint SoundType { get; set; }
    public float Volume { get; set; }

    /// <summary>0 means the sound plays continuously (ACE).</summary>
    public float BaseChance { get; set; }

    public float MinRate { get; set; }
    public float MaxRate { get; set; }

    public static AmbientSoundDesc Read(ref DatReader reader) => DatTransfer.Read<AmbientSoundDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static AmbientSoundDesc IDatTransferable<AmbientSoundDesc>.Transfer(ref DatTransfer t, AmbientSoundDesc? value)
    {
        var d = value ?? new AmbientSoundDesc();
        d.SoundType = t.U32(d.SoundType, "AmbientSoundDesc sound type");
        d.Volume = t.F32(d.Volume, "AmbientSoundDesc volume");
        d.BaseChance = t.F32(d.BaseChance, "AmbientSoundDesc base chance");
        d.MinRate = t.F32(d.MinRate, "AmbientSoundDesc min rate");
        d.MaxRate = t.F32(d.MaxRate, "AmbientSoundDesc max rate");
        return d;
    }
}

/// <summary>Scenery (present iff PartsMask has 0x02): u32-counted scene types.</summary>
public sealed class SceneDesc : IDatTransferable<SceneDesc>
{
    public List<SceneType> SceneTypes { get; set; } = [];

    public static SceneDesc Read(ref DatReader reader) => DatTransfer.Read<SceneDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SceneDesc IDatTransferable<SceneDesc>.Transfer(ref DatTransfer t, SceneDesc? value)
    {
        var d = value ?? new SceneDesc();
        int n = t.Count32(d.SceneTypes?.Count ?? 0, 8, "SceneDesc scene type count");
        d.SceneTypes = t.List(d.SceneTypes, n);
        return d;
    }
}

/// <summary>One scene type: u32 sound-table index (DRW "StbIndex"), u32-counted Scene ids (0x12……).</summary>
public sealed class SceneType : IDatTransferable<SceneType>
{
    public uint StbIndex { get; set; }
    public List<uint> Scenes { get; set; } = [];

    public static SceneType Read(ref DatReader reader) => DatTransfer.Read<SceneType>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SceneType IDatTransferable<SceneType>.Transfer(ref DatTransfer t, SceneType? value)
    {
        var s = value ?? new SceneType();
        s.StbIndex = t.U32(s.StbIndex, "SceneType sound table index");
        int n = t.Count32(s.Scenes?.Count ?? 0, 4, "SceneType scene count");
        s.Scenes = t.U32s(s.Scenes, n, "SceneType scene ids");
        return s;
    }
}
