using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A static object placement (32 bytes): full model id (0x01…… GfxObj or 0x02…… Setup), then a Frame in
/// landblock-local coordinates. Used by <see cref="LandBlockInfo"/> and <see cref="EnvCell"/>.
/// </summary>
public sealed class Stab : IDatTransferable<Stab>
{
    /// <summary>Serialised size.</summary>
    public const int Size = 32;

    public Stab() { }

    public Stab(uint id, Frame frame)
    {
        Id = id;
        Frame = frame;
    }

    /// <summary>Full GfxObj or Setup id.</summary>
    public uint Id { get; set; }

    /// <summary>Placement (landblock-local metres; quaternion stored W, X, Y, Z).</summary>
    public Frame Frame { get; set; } = Frame.Identity;

    public static Stab Read(ref DatReader reader) => DatTransfer.Read<Stab>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 id, Frame (32 bytes).</summary>
    static Stab IDatTransferable<Stab>.Transfer(ref DatTransfer t, Stab? value)
    {
        var s = value ?? new Stab();
        s.Id = t.U32(s.Id, "stab id");
        s.Frame = t.Frame(s.Frame, "stab frame");
        return s;
    }
}
