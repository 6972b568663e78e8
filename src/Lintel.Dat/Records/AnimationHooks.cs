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
public abstract class AnimationHook : IDatTransferable<AnimationHook>
{
    /// <summary>Smallest possible hook on disk: type + direction.</summary>
    public const int MinSize = 8;

    /// <summary>The hook type written to disk; fixed by the subclass.</summary>
    [JsonIgnore]
    public abstract AnimationHookType Type { get; }

    public AnimationHookDirection Direction { get; set; }

    /// <summary>Reads one hook: its type picks the payload.</summary>
    public static AnimationHook Read(ref DatReader reader)
    {
        var t = DatTransfer.Reading(reader);
        var hook = Transfer(ref t, null);
        reader = t.Reader;
        return hook;
    }

    public void Write(DatWriter writer)
    {
        var t = DatTransfer.Writing(writer);
        Transfer(ref t, this);
    }

    /// <summary>
    /// The layout: u32 hook type, i32 direction, then the type's payload. An unknown type stops the read: its payload's
    /// size is not known, so nothing after it can be found.
    /// </summary>
    static AnimationHook IDatTransferable<AnimationHook>.Transfer(ref DatTransfer t, AnimationHook? value) => Transfer(ref t, value);

    private static AnimationHook Transfer(ref DatTransfer t, AnimationHook? value)
    {
        int start = t.Position;
        uint type = t.U32((uint)(value?.Type ?? 0), "animation hook type");
        var hook = value ?? Create(type) ?? throw new DatFormatException(
            $"an animation hook type 0x01..0x1A, found unknown hook type 0x{type:X8} ({type}); its payload size is unknown, so the record cannot be read on",
            recordId: t.RecordId, payloadOffset: start);
        hook.Direction = (AnimationHookDirection)t.I32((int)hook.Direction, "animation hook direction");
        hook.TransferPayload(ref t);
        return hook;
    }

    private static AnimationHook? Create(uint type) => type switch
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
        _ => null,
    };

    /// <summary>The hook type's own fields, after type and direction.</summary>
    private protected abstract void TransferPayload(ref DatTransfer t);
}

/// <summary>0x01: play a wave. Payload: u32 wave id (0x0A……).</summary>
public sealed class SoundHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.Sound;
    public uint WaveId { get; set; }
    private protected override void TransferPayload(ref DatTransfer t) => WaveId = t.U32(WaveId, "sound hook wave id");
}

/// <summary>0x02: play a sound from the object's sound table. Payload: u32 sound type.</summary>
public sealed class SoundTableHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SoundTable;
    public uint SoundType { get; set; }
    private protected override void TransferPayload(ref DatTransfer t) => SoundType = t.U32(SoundType, "sound table hook sound type");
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

    private protected override void TransferPayload(ref DatTransfer t)
    {
        PartIndex = t.U32(PartIndex, "attack hook part");
        LeftX = t.F32(LeftX, "attack hook left x");
        LeftY = t.F32(LeftY, "attack hook left y");
        RightX = t.F32(RightX, "attack hook right x");
        RightY = t.F32(RightY, "attack hook right y");
        Radius = t.F32(Radius, "attack hook radius");
        Height = t.F32(Height, "attack hook height");
    }
}

/// <summary>0x04: the animation has finished. No payload.</summary>
public sealed class AnimationDoneHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.AnimationDone;
    private protected override void TransferPayload(ref DatTransfer t) { }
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

    /// <summary>
    /// u16 part index, then the packed id: one u16 below 0x8000 (short form), or two (long form: bit 0x8000 set, bit
    /// 0x4000 kept, 30 bits of offset from <see cref="GfxObjBase"/>, the high half first).
    /// </summary>
    private protected override void TransferPayload(ref DatTransfer t)
    {
        uint offset = 0;
        ushort packed = 0;
        if (t.IsWriting)
        {
            if (GfxObjId < GfxObjBase)
                throw new InvalidOperationException($"ReplaceObject hook GfxObj id 0x{GfxObjId:X8} is below the GfxObj base 0x{GfxObjBase:X8} and cannot be packed");
            offset = GfxObjId - GfxObjBase;
            if (offset > 0x3FFFFFFF)
                throw new InvalidOperationException($"ReplaceObject hook GfxObj id 0x{GfxObjId:X8} is too large for a packed data id (offset above 0x3FFFFFFF)");
            packed = !LongForm && offset <= 0x7FFF ? (ushort)offset : (ushort)(0x8000u | (LongFormBit14 ? 0x4000u : 0u) | (offset >> 16));
        }
        PartIndex = t.U16(PartIndex, "replace object hook part index");
        ushort first = t.U16(packed, "replace object hook packed GfxObj id");
        if ((first & 0x8000) == 0)
        {
            if (t.IsReading) (LongForm, LongFormBit14, GfxObjId) = (false, false, GfxObjBase + first);
            return;
        }
        ushort low = t.U16((ushort)offset, "replace object hook packed GfxObj id (low half)");
        if (t.IsReading) (LongForm, LongFormBit14, GfxObjId) = (true, (first & 0x4000) != 0, GfxObjBase + (((uint)(first & 0x3FFF) << 16) | low));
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

    private protected override void TransferPayload(ref DatTransfer t) => Ethereal = t.U32(Ethereal, "ethereal hook flag");
}

/// <summary>Shared payload of the "fade" hooks: f32 start, f32 end, f32 time.</summary>
public abstract class FadeHook : AnimationHook
{
    public float Start { get; set; }
    public float End { get; set; }
    public float Time { get; set; }

    private protected override void TransferPayload(ref DatTransfer t)
    {
        Start = t.F32(Start, "hook start");
        End = t.F32(End, "hook end");
        Time = t.F32(Time, "hook time");
    }
}

/// <summary>Shared payload of the per-part "fade" hooks: u32 part, f32 start, f32 end, f32 time.</summary>
public abstract class PartFadeHook : FadeHook
{
    public uint PartIndex { get; set; }

    private protected override void TransferPayload(ref DatTransfer t)
    {
        PartIndex = t.U32(PartIndex, "hook part");
        base.TransferPayload(ref t);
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

    private protected override void TransferPayload(ref DatTransfer t)
    {
        End = t.F32(End, "scale hook end");
        Time = t.F32(Time, "scale hook time");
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

    private protected sealed override void TransferPayload(ref DatTransfer t)
    {
        EmitterInfoId = t.U32(EmitterInfoId, "particle hook emitter info id");
        PartIndex = t.U32(PartIndex, "particle hook part");
        Offset = t.Frame(Offset, "particle hook offset");
        EmitterId = t.U32(EmitterId, "particle hook emitter id");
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
    private protected override void TransferPayload(ref DatTransfer t) => EmitterId = t.U32(EmitterId, "destroy particle hook emitter id");
}

/// <summary>0x0F: stop a particle emitter. Payload: u32 emitter id.</summary>
public sealed class StopParticleHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.StopParticle;
    public uint EmitterId { get; set; }
    private protected override void TransferPayload(ref DatTransfer t) => EmitterId = t.U32(EmitterId, "stop particle hook emitter id");
}

/// <summary>0x10: hide or show the object. Payload: u32 bool, kept raw.</summary>
public sealed class NoDrawHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.NoDraw;

    /// <summary>The raw u32 (0 = draw, anything else = don't draw).</summary>
    public uint NoDraw { get; set; }

    [JsonIgnore]
    public bool IsNoDraw => NoDraw != 0;

    private protected override void TransferPayload(ref DatTransfer t) => NoDraw = t.U32(NoDraw, "no-draw hook flag");
}

/// <summary>0x11: run the object's default script. No payload.</summary>
public sealed class DefaultScriptHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.DefaultScript;
    private protected override void TransferPayload(ref DatTransfer t) { }
}

/// <summary>0x12: run the default script on one part. Payload: u32 part.</summary>
public sealed class DefaultScriptPartHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.DefaultScriptPart;
    public uint PartIndex { get; set; }
    private protected override void TransferPayload(ref DatTransfer t) => PartIndex = t.U32(PartIndex, "default script part hook part");
}

/// <summary>0x13: call a physics effect script. Payload: u32 script id (0x33……), f32 pause.</summary>
public sealed class CallPesHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.CallPes;
    public uint ScriptId { get; set; }
    public float Pause { get; set; }

    private protected override void TransferPayload(ref DatTransfer t)
    {
        ScriptId = t.U32(ScriptId, "call-PES hook script id");
        Pause = t.F32(Pause, "call-PES hook pause");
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

    private protected override void TransferPayload(ref DatTransfer t)
    {
        WaveId = t.U32(WaveId, "sound tweaked hook wave id");
        Priority = t.F32(Priority, "sound tweaked hook priority");
        Probability = t.F32(Probability, "sound tweaked hook probability");
        Volume = t.F32(Volume, "sound tweaked hook volume");
    }
}

/// <summary>0x16: set the object's angular velocity. Payload: Vector3.</summary>
public sealed class SetOmegaHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.SetOmega;
    public Vector3 Axis { get; set; }
    private protected override void TransferPayload(ref DatTransfer t) => Axis = t.Vector3(Axis, "set omega hook axis");
}

/// <summary>0x17: scroll the object's textures. Payload: f32 u speed, f32 v speed.</summary>
public sealed class TextureVelocityHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.TextureVelocity;
    public float USpeed { get; set; }
    public float VSpeed { get; set; }

    private protected override void TransferPayload(ref DatTransfer t)
    {
        USpeed = t.F32(USpeed, "texture velocity hook u speed");
        VSpeed = t.F32(VSpeed, "texture velocity hook v speed");
    }
}

/// <summary>0x18: scroll one part's textures. Payload: u32 part, f32 u speed, f32 v speed.</summary>
public sealed class TextureVelocityPartHook : AnimationHook
{
    public override AnimationHookType Type => AnimationHookType.TextureVelocityPart;
    public uint PartIndex { get; set; }
    public float USpeed { get; set; }
    public float VSpeed { get; set; }

    private protected override void TransferPayload(ref DatTransfer t)
    {
        PartIndex = t.U32(PartIndex, "texture velocity part hook part");
        USpeed = t.F32(USpeed, "texture velocity part hook u speed");
        VSpeed = t.F32(VSpeed, "texture velocity part hook v speed");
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

    private protected override void TransferPayload(ref DatTransfer t) => LightsOn = t.U32(LightsOn, "set light hook flag");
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
        var t = DatTransfer.Reading(reader);
        var frame = Transfer(ref t, null, numParts);
        reader = t.Reader;
        return frame;
    }

    /// <summary>Writes the frames and hooks. The caller checks that <see cref="Frames"/> matches its part count.</summary>
    public void Write(DatWriter writer)
    {
        var t = DatTransfer.Writing(writer);
        Transfer(ref t, this, Frames.Count);
    }

    /// <summary>The layout: one Frame per part (the count is the owner's), then u32-counted hooks.</summary>
    internal static AnimationFrame Transfer(ref DatTransfer t, AnimationFrame? value, int numParts)
    {
        var f = value ?? new AnimationFrame();
        f.Frames = t.Frames(f.Frames, numParts, "animation frame part frames");
        int hooks = t.Count32(f.Hooks?.Count ?? 0, AnimationHook.MinSize, "animation frame hook count");
        f.Hooks = t.List(f.Hooks, hooks);
        return f;
    }
}
