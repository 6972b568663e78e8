using System.Numerics;
using System.Text.Json.Serialization;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>The animation hook types (the first u32 of every hook). 0 and anything above 0x1A are rejected.</summary>
public enum AnimationHookType : uint
{
    Sound = 0x01,
    SoundTable = 0x02,
    Attack = 0x03,
    AnimationDone = 0x04,
    ReplaceObject = 0x05,
    Ethereal = 0x06,
    TransparentPart = 0x07,
    Luminous = 0x08,
    LuminousPart = 0x09,
    Diffuse = 0x0A,
    DiffusePart = 0x0B,
    Scale = 0x0C,
    CreateParticle = 0x0D,
    DestroyParticle = 0x0E,
    StopParticle = 0x0F,
    NoDraw = 0x10,
    DefaultScript = 0x11,
    DefaultScriptPart = 0x12,
    CallPes = 0x13,
    Transparent = 0x14,
    SoundTweaked = 0x15,
    SetOmega = 0x16,
    TextureVelocity = 0x17,
    TextureVelocityPart = 0x18,
    SetLight = 0x19,
    CreateBlockingParticle = 0x1A,
}

/// <summary>
/// When a hook fires, stored as an i32 (second field of every hook). Values outside the named ones are kept
/// as they are (an enum holds any i32), so the round trip is exact.
/// </summary>
public enum AnimationHookDirection
{
    /// <summary>0xFFFFFFFE; named "Unknown" by DRW.</summary>
    Unknown = -2,
    Backward = -1,
    Both = 0,
    Forward = 1,
}

/// <summary>
/// One animation hook: u32 type, i32 direction, then a payload fixed by the type. A small class hierarchy;
/// <see cref="Read"/> dispatches on the type and rejects unknown types (the stream cannot be resynchronised).
/// JSON: polymorphic with the discriminator "$hook" (the type name). Note that the <see cref="Vector3"/>,
/// <see cref="Frame"/> payloads need <c>JsonSerializerOptions.IncludeFields = true</c> to serialise their
/// components, as for every record using the System.Numerics types.
/// </summary>
[JsonPolymorphic(TypeDiscriminatorPropertyName = "$hook")]
[JsonDerivedType(typeof(SoundHook), "Sound")]
[JsonDerivedType(typeof(SoundTableHook), "SoundTable")]
[JsonDerivedType(typeof(AttackHook), "Attack")]
[JsonDerivedType(typeof(AnimationDoneHook), "AnimationDone")]
[JsonDerivedType(typeof(ReplaceObjectHook), "ReplaceObject")]
[JsonDerivedType(typeof(EtherealHook), "Ethereal")]
[JsonDerivedType(typeof(TransparentPartHook), "TransparentPart")]
[JsonDerivedType(typeof(LuminousHook), "Luminous")]
[JsonDerivedType(typeof(LuminousPartHook), "LuminousPart")]
[JsonDerivedType(typeof(DiffuseHook), "Diffuse")]
[JsonDerivedType(typeof(DiffusePartHook), "DiffusePart")]
[JsonDerivedType(typeof(ScaleHook), "Scale")]
[JsonDerivedType(typeof(CreateParticleHook), "CreateParticle")]
[JsonDerivedType(typeof(DestroyParticleHook), "DestroyParticle")]
[JsonDerivedType(typeof(StopParticleHook), "StopParticle")]
[JsonDerivedType(typeof(NoDrawHook), "NoDraw")]
[JsonDerivedType(typeof(DefaultScriptHook), "DefaultScript")]
[JsonDerivedType(typeof(DefaultScriptPartHook), "DefaultScriptPart")]
[JsonDerivedType(typeof(CallPesHook), "CallPes")]
[JsonDerivedType(typeof(TransparentHook), "Transparent")]
[JsonDerivedType(typeof(SoundTweakedHook), "SoundTweaked")]
[JsonDerivedType(typeof(SetOmegaHook), "SetOmega")]
[JsonDerivedType(typeof(TextureVelocityHook), "TextureVelocity")]
[JsonDerivedType(typeof(TextureVelocityPartHook), "TextureVelocityPart")]
[JsonDerivedType(typeof(SetLightHook), "SetLight")]
[JsonDerivedType(typeof(CreateBlockingParticleHook), "CreateBlockingParticle")]
public abstract class AnimationHook
{
    /// <summary>Smallest possible hook on disk: type + direction.</summary>
    public const int MinSize = 8;

    /// <summary>The hook type written to disk; fixed by the subclass.</summary>
    [JsonIgnore]
    public abstract AnimationHookType Type { get; }

    public AnimationHookDirection Direction { get; set; }

    /// <summary>Reads one hook. Throws <see cref="DatFormatException"/> for type 0 or a type above 0x1A.</summary>
    public static AnimationHook Read(ref DatReader reader)
    {
        int start = reader.Position;
        uint type = reader.ReadUInt32("animation hook type");
        AnimationHook hook = type switch
        {
            0x01 => new SoundHook(),
            0x02 => new SoundTableHook(),
            0x03 => new AttackHook(),
            0x04 => new AnimationDoneHook(),
            0x05 => new ReplaceObjectHook(),
            0x06 => new EtherealHook(),
            0x07 => new TransparentPartHook(),
            0x08 => new LuminousHook(),
            0x09 => new LuminousPartHook(),
            0x0A => new DiffuseHook(),
            0x0B => new DiffusePartHook(),
            0x0C => new ScaleHook(),
            0x0D => new CreateParticleHook(),
            0x0E => new DestroyParticleHook(),
            0x0F => new StopParticleHook(),
            0x10 => new NoDrawHook(),
            0x11 => new DefaultScriptHook(),
            0x12 => new DefaultScriptPartHook(),
            0x13 => new CallPesHook(),
            0x14 => new TransparentHook(),
            0x15 => new SoundTweakedHook(),
            0x16 => new SetOmegaHook(),
            0x17 => new TextureVelocityHook(),
            0x18 => new TextureVelocityPartHook(),
            0x19 => new SetLightHook(),
            0x1A => new CreateBlockingParticleHook(),
            _ => throw new DatFormatException(
                $"an animation hook type 0x01..0x1A, found unknown hook type 0x{type:X8} ({type}); its payload size is unknown, so the record cannot be read on",
                recordId: reader.RecordId, payloadOffset: start),
        };
        hook.Direction = (AnimationHookDirection)reader.ReadInt32("animation hook direction");
        hook.ReadPayload(ref reader);
        return hook;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32((uint)Type);
        writer.WriteInt32((int)Direction);
        WritePayload(writer);
    }

    /// <summary>Reads the bytes after type and direction.</summary>
    protected abstract void ReadPayload(ref DatReader reader);

    /// <summary>Writes the bytes after type and direction.</summary>
    protected abstract void WritePayload(DatWriter writer);
}

/// <summary>0x01: play a wave. Payload: u32 wave id (0x0A……).</summary>
public sealed class SoundHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.Sound;
    public uint WaveId { get; set; }
    protected override void ReadPayload(ref DatReader reader) => WaveId = reader.ReadUInt32("sound hook wave id");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(WaveId);
}

/// <summary>0x02: play a sound from the object's sound table. Payload: u32 sound type.</summary>
public sealed class SoundTableHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SoundTable;
    public uint SoundType { get; set; }
    protected override void ReadPayload(ref DatReader reader) => SoundType = reader.ReadUInt32("sound table hook sound type");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(SoundType);
}

/// <summary>0x03: an attack cone. Payload: u32 part, f32 left x/y, right x/y, radius, height (28 bytes).</summary>
public sealed class AttackHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.Attack;
    public uint PartIndex { get; set; }
    public float LeftX { get; set; }
    public float LeftY { get; set; }
    public float RightX { get; set; }
    public float RightY { get; set; }
    public float Radius { get; set; }
    public float Height { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        PartIndex = reader.ReadUInt32("attack hook part");
        LeftX = reader.ReadSingle("attack hook left x");
        LeftY = reader.ReadSingle("attack hook left y");
        RightX = reader.ReadSingle("attack hook right x");
        RightY = reader.ReadSingle("attack hook right y");
        Radius = reader.ReadSingle("attack hook radius");
        Height = reader.ReadSingle("attack hook height");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(PartIndex);
        writer.WriteSingle(LeftX);
        writer.WriteSingle(LeftY);
        writer.WriteSingle(RightX);
        writer.WriteSingle(RightY);
        writer.WriteSingle(Radius);
        writer.WriteSingle(Height);
    }
}

/// <summary>0x04: the animation has finished. No payload.</summary>
public sealed class AnimationDoneHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.AnimationDone;
    protected override void ReadPayload(ref DatReader reader) { }
    protected override void WritePayload(DatWriter writer) { }
}

/// <summary>
/// 0x05: replace a part's GfxObj. Payload: u16 part index, then the GfxObj id as a packed data id of known type
/// (base 0x01000000): a u16 offset when its bit 0x8000 is clear, otherwise that u16's low 14 bits are the high
/// half of the offset and a second u16 the low half.
/// </summary>
public sealed class ReplaceObjectHook : AnimationHook
{
    /// <summary>The type prefix added to the packed offset.</summary>
    public const uint GfxObjBase = 0x01000000;

    public override AnimationHookType Type => AnimationHookType.ReplaceObject;

    public ushort PartIndex { get; set; }

    /// <summary>The full GfxObj id (0x01……).</summary>
    public uint GfxObjId { get; set; }

    /// <summary>
    /// True if the id was (or is to be) stored in the 4-byte form. The writer also uses the long form whenever
    /// the offset does not fit the short form (≥ 0x8000), so code-built hooks may leave this false.
    /// </summary>
    public bool LongForm { get; set; }

    /// <summary>
    /// Bit 0x4000 of the first u16 of the long form. Both public readers mask it off (it is not part of the id);
    /// kept only so that read→write is byte-identical. Ignored for the short form.
    /// </summary>
    public bool LongFormBit14 { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        PartIndex = reader.ReadUInt16("replace object hook part index");
        ushort first = reader.ReadUInt16("replace object hook packed GfxObj id");
        if ((first & 0x8000) == 0)
        {
            LongForm = false;
            LongFormBit14 = false;
            GfxObjId = GfxObjBase + first;
        }
        else
        {
            ushort low = reader.ReadUInt16("replace object hook packed GfxObj id (low half)");
            LongForm = true;
            LongFormBit14 = (first & 0x4000) != 0;
            GfxObjId = GfxObjBase + (((uint)(first & 0x3FFF) << 16) | low);
        }
    }

    protected override void WritePayload(DatWriter writer)
    {
        if (GfxObjId < GfxObjBase)
            throw new InvalidOperationException($"ReplaceObject hook GfxObj id 0x{GfxObjId:X8} is below the GfxObj base 0x{GfxObjBase:X8} and cannot be packed");
        uint offset = GfxObjId - GfxObjBase;
        if (offset > 0x3FFFFFFF)
            throw new InvalidOperationException($"ReplaceObject hook GfxObj id 0x{GfxObjId:X8} is too large for a packed data id (offset above 0x3FFFFFFF)");
        writer.WriteUInt16(PartIndex);
        if (!LongForm && offset <= 0x7FFF)
        {
            writer.WriteUInt16((ushort)offset);
            return;
        }
        uint high = 0x8000u | (LongFormBit14 ? 0x4000u : 0u) | (offset >> 16);
        writer.WriteUInt16((ushort)high);
        writer.WriteUInt16((ushort)offset);
    }
}

/// <summary>0x06: set or clear ethereal. Payload: u32 bool, kept raw.</summary>
public sealed class EtherealHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.Ethereal;

    /// <summary>The raw u32 (0 = false, anything else true).</summary>
    public uint Ethereal { get; set; }

    [JsonIgnore]
    public bool IsEthereal => Ethereal != 0;

    protected override void ReadPayload(ref DatReader reader) => Ethereal = reader.ReadUInt32("ethereal hook flag");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(Ethereal);
}

/// <summary>Shared payload of the "fade" hooks: f32 start, f32 end, f32 time.</summary>
public abstract class FadeHook : AnimationHook
{
    public float Start { get; set; }
    public float End { get; set; }
    public float Time { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        Start = reader.ReadSingle("hook start");
        End = reader.ReadSingle("hook end");
        Time = reader.ReadSingle("hook time");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteSingle(Start);
        writer.WriteSingle(End);
        writer.WriteSingle(Time);
    }
}

/// <summary>Shared payload of the per-part "fade" hooks: u32 part, f32 start, f32 end, f32 time.</summary>
public abstract class PartFadeHook : FadeHook
{
    public uint PartIndex { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        PartIndex = reader.ReadUInt32("hook part");
        base.ReadPayload(ref reader);
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(PartIndex);
        base.WritePayload(writer);
    }
}

/// <summary>0x07: fade one part's transparency.</summary>
public sealed class TransparentPartHook : PartFadeHook
{
    public override AnimationHookType Type => AnimationHookType.TransparentPart;
}

/// <summary>0x08: fade the whole object's luminosity.</summary>
public sealed class LuminousHook : FadeHook
{
    public override AnimationHookType Type => AnimationHookType.Luminous;
}

/// <summary>0x09: fade one part's luminosity.</summary>
public sealed class LuminousPartHook : PartFadeHook
{
    public override AnimationHookType Type => AnimationHookType.LuminousPart;
}

/// <summary>0x0A: fade the whole object's diffuse term.</summary>
public sealed class DiffuseHook : FadeHook
{
    public override AnimationHookType Type => AnimationHookType.Diffuse;
}

/// <summary>0x0B: fade one part's diffuse term.</summary>
public sealed class DiffusePartHook : PartFadeHook
{
    public override AnimationHookType Type => AnimationHookType.DiffusePart;
}

/// <summary>0x0C: scale the object. Payload: f32 end, f32 time.</summary>
public sealed class ScaleHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.Scale;
    public float End { get; set; }
    public float Time { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        End = reader.ReadSingle("scale hook end");
        Time = reader.ReadSingle("scale hook time");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteSingle(End);
        writer.WriteSingle(Time);
    }
}

/// <summary>
/// 0x0D: start a particle emitter. Payload: u32 emitter-info id (0x32……), u32 part, Frame offset, u32 emitter id
/// (40 bytes). Not sealed: <see cref="CreateBlockingParticleHook"/> derives from it, as in the client.
/// </summary>
public class CreateParticleHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.CreateParticle;
    public uint EmitterInfoId { get; set; }
    public uint PartIndex { get; set; }
    public Frame Offset { get; set; } = Frame.Identity;
    public uint EmitterId { get; set; }

    protected sealed override void ReadPayload(ref DatReader reader)
    {
        EmitterInfoId = reader.ReadUInt32("particle hook emitter info id");
        PartIndex = reader.ReadUInt32("particle hook part");
        Offset = reader.ReadFrame();
        EmitterId = reader.ReadUInt32("particle hook emitter id");
    }

    protected sealed override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(EmitterInfoId);
        writer.WriteUInt32(PartIndex);
        writer.WriteFrame(Offset);
        writer.WriteUInt32(EmitterId);
    }
}

/// <summary>
/// 0x1A: start a particle emitter that blocks the animation.
/// Decision (spec §4, disputed): DRW gives this hook no payload, ACE the CreateParticle payload. The client's
/// CreateBlockingParticleHook class derives from CreateParticleHook and so inherits its 40-byte unpacker; we
/// follow ACE and read/write the same 40 bytes as <see cref="CreateParticleHook"/>.
/// </summary>
public sealed class CreateBlockingParticleHook : CreateParticleHook
{
    public override AnimationHookType Type => AnimationHookType.CreateBlockingParticle;
}

/// <summary>0x0E: destroy a particle emitter. Payload: u32 emitter id.</summary>
public sealed class DestroyParticleHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.DestroyParticle;
    public uint EmitterId { get; set; }
    protected override void ReadPayload(ref DatReader reader) => EmitterId = reader.ReadUInt32("destroy particle hook emitter id");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(EmitterId);
}

/// <summary>0x0F: stop a particle emitter. Payload: u32 emitter id.</summary>
public sealed class StopParticleHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.StopParticle;
    public uint EmitterId { get; set; }
    protected override void ReadPayload(ref DatReader reader) => EmitterId = reader.ReadUInt32("stop particle hook emitter id");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(EmitterId);
}

/// <summary>0x10: hide or show the object. Payload: u32 bool, kept raw.</summary>
public sealed class NoDrawHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.NoDraw;

    /// <summary>The raw u32 (0 = draw, anything else = don't draw).</summary>
    public uint NoDraw { get; set; }

    [JsonIgnore]
    public bool IsNoDraw => NoDraw != 0;

    protected override void ReadPayload(ref DatReader reader) => NoDraw = reader.ReadUInt32("no-draw hook flag");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(NoDraw);
}

/// <summary>0x11: run the object's default script. No payload.</summary>
public sealed class DefaultScriptHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.DefaultScript;
    protected override void ReadPayload(ref DatReader reader) { }
    protected override void WritePayload(DatWriter writer) { }
}

/// <summary>0x12: run the default script on one part. Payload: u32 part.</summary>
public sealed class DefaultScriptPartHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.DefaultScriptPart;
    public uint PartIndex { get; set; }
    protected override void ReadPayload(ref DatReader reader) => PartIndex = reader.ReadUInt32("default script part hook part");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(PartIndex);
}

/// <summary>0x13: call a physics effect script. Payload: u32 script id (0x33……), f32 pause.</summary>
public sealed class CallPesHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.CallPes;
    public uint ScriptId { get; set; }
    public float Pause { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        ScriptId = reader.ReadUInt32("call-PES hook script id");
        Pause = reader.ReadSingle("call-PES hook pause");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(ScriptId);
        writer.WriteSingle(Pause);
    }
}

/// <summary>0x14: fade the whole object's transparency.</summary>
public sealed class TransparentHook : FadeHook
{
    public override AnimationHookType Type => AnimationHookType.Transparent;
}

/// <summary>0x15: play a wave with explicit parameters. Payload: u32 wave id, f32 priority, probability, volume.</summary>
public sealed class SoundTweakedHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SoundTweaked;
    public uint WaveId { get; set; }
    public float Priority { get; set; }
    public float Probability { get; set; }
    public float Volume { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        WaveId = reader.ReadUInt32("sound tweaked hook wave id");
        Priority = reader.ReadSingle("sound tweaked hook priority");
        Probability = reader.ReadSingle("sound tweaked hook probability");
        Volume = reader.ReadSingle("sound tweaked hook volume");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(WaveId);
        writer.WriteSingle(Priority);
        writer.WriteSingle(Probability);
        writer.WriteSingle(Volume);
    }
}

/// <summary>0x16: set the object's angular velocity. Payload: Vector3.</summary>
public sealed class SetOmegaHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SetOmega;
    public Vector3 Axis { get; set; }
    protected override void ReadPayload(ref DatReader reader) => Axis = reader.ReadVector3();
    protected override void WritePayload(DatWriter writer) => writer.WriteVector3(Axis);
}

/// <summary>0x17: scroll the object's textures. Payload: f32 u speed, f32 v speed.</summary>
public sealed class TextureVelocityHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.TextureVelocity;
    public float USpeed { get; set; }
    public float VSpeed { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        USpeed = reader.ReadSingle("texture velocity hook u speed");
        VSpeed = reader.ReadSingle("texture velocity hook v speed");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteSingle(USpeed);
        writer.WriteSingle(VSpeed);
    }
}

/// <summary>0x18: scroll one part's textures. Payload: u32 part, f32 u speed, f32 v speed.</summary>
public sealed class TextureVelocityPartHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.TextureVelocityPart;
    public uint PartIndex { get; set; }
    public float USpeed { get; set; }
    public float VSpeed { get; set; }

    protected override void ReadPayload(ref DatReader reader)
    {
        PartIndex = reader.ReadUInt32("texture velocity part hook part");
        USpeed = reader.ReadSingle("texture velocity part hook u speed");
        VSpeed = reader.ReadSingle("texture velocity part hook v speed");
    }

    protected override void WritePayload(DatWriter writer)
    {
        writer.WriteUInt32(PartIndex);
        writer.WriteSingle(USpeed);
        writer.WriteSingle(VSpeed);
    }
}

/// <summary>0x19: switch the object's lights. Payload: u32 bool, kept raw.</summary>
public sealed class SetLightHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SetLight;

    /// <summary>The raw u32 (0 = off, anything else = on).</summary>
    public uint LightsOn { get; set; }

    [JsonIgnore]
    public bool IsLightsOn => LightsOn != 0;

    protected override void ReadPayload(ref DatReader reader) => LightsOn = reader.ReadUInt32("set light hook flag");
    protected override void WritePayload(DatWriter writer) => writer.WriteUInt32(LightsOn);
}

/// <summary>
/// One key frame of an animation or a Setup placement: one <see cref="Frame"/> per part (the count is not stored;
/// it is the owner's part count), then a u32 hook count and the hooks.
/// </summary>
public sealed class AnimationFrame
{
    /// <summary>Smallest size of a frame with <paramref name="numParts"/> parts (frames + hook count), clamped well below int.MaxValue.</summary>
    public static int MinSize(int numParts) => (int)Math.Min(int.MaxValue / 2, 4L + (28L * Math.Max(numParts, 0)));

    /// <summary>Per-part frames; must have exactly as many entries as the owner has parts when written.</summary>
    public List<Frame> Frames { get; set; } = [];

    public List<AnimationHook> Hooks { get; set; } = [];

    public static AnimationFrame Read(ref DatReader reader, int numParts)
    {
        int n = reader.CheckCount(numParts, 28, "animation frame part frames");
        var frames = new List<Frame>(n);
        for (int i = 0; i < n; i++)
            frames.Add(reader.ReadFrame());
        int hookCount = reader.ReadCount32(AnimationHook.MinSize, "animation frame hook count");
        var hooks = new List<AnimationHook>(hookCount);
        for (int i = 0; i < hookCount; i++)
            hooks.Add(AnimationHook.Read(ref reader));
        return new AnimationFrame { Frames = frames, Hooks = hooks };
    }

    /// <summary>Writes the frames and hooks. The caller checks that <see cref="Frames"/> matches its part count.</summary>
    public void Write(DatWriter writer)
    {
        foreach (var f in Frames)
            writer.WriteFrame(f);
        writer.WriteUInt32((uint)Hooks.Count);
        foreach (var h in Hooks)
            h.Write(writer);
    }
}
