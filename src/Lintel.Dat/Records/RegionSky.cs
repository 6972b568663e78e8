using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>The sky (present iff PartsMask has 0x10): f64 TickSize, f64 LightTickSize, u32-counted day groups.</summary>
public sealed class SkyDesc : IDatTransferable<SkyDesc>
{
    public double TickSize { get; set; }
    public double LightTickSize { get; set; }
    public List<DayGroup> DayGroups { get; set; } = [];

    public static SkyDesc Read(ref DatReader reader) => DatTransfer.Read<SkyDesc>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SkyDesc IDatTransferable<SkyDesc>.Transfer(ref DatTransfer t, SkyDesc? value)
    {
        var s = value ?? new SkyDesc();
        s.TickSize = t.F64(s.TickSize, "SkyDesc tick size");
        s.LightTickSize = t.F64(s.LightTickSize, "SkyDesc light tick size");
        int n = t.Count32(s.DayGroups?.Count ?? 0, DayGroup.MinSize, "SkyDesc day group count");
        s.DayGroups = t.List(s.DayGroups, n);
        return s;
    }
}

/// <summary>A kind of day (weather): f32 chance, PString name, u32-counted sky objects, u32-counted sky times of day.</summary>
public sealed class DayGroup : IDatTransferable<DayGroup>
{
    internal const int MinSize = 4 + GameTime.MinStringSize + 4 + 4;

    public float ChanceOfOccur { get; set; }
    public string DayName { get; set; } = "";
    public List<SkyObject> SkyObjects { get; set; } = [];
    public List<SkyTimeOfDay> SkyTimes { get; set; } = [];

    public static DayGroup Read(ref DatReader reader) => DatTransfer.Read<DayGroup>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static DayGroup IDatTransferable<DayGroup>.Transfer(ref DatTransfer t, DayGroup? value)
    {
        var g = value ?? new DayGroup();
        g.ChanceOfOccur = t.F32(g.ChanceOfOccur, "DayGroup chance");
        g.DayName = t.PString(g.DayName, "DayGroup name");
        int n = t.Count32(g.SkyObjects?.Count ?? 0, SkyObject.Size, "DayGroup sky object count");
        g.SkyObjects = t.List(g.SkyObjects, n);
        n = t.Count32(g.SkyTimes?.Count ?? 0, SkyTimeOfDay.MinSize, "DayGroup sky time-of-day count");
        g.SkyTimes = t.List(g.SkyTimes, n);
        return g;
    }
}

/// <summary>A sky object (sun, moon, clouds...): six f32, u32 GfxObj, u32 PhysicsScript, u32 properties (36 bytes).</summary>
public sealed class SkyObject : IDatTransferable<SkyObject>
{
    public const int Size = 36;

    public float BeginTime { get; set; }
    public float EndTime { get; set; }
    public float BeginAngle { get; set; }
    public float EndAngle { get; set; }
    public float TexVelocityX { get; set; }
    public float TexVelocityY { get; set; }

    /// <summary>GfxObj id (0x01……).</summary>
    public uint DefaultGfxObjId { get; set; }

    /// <summary>PhysicsScript id (0x33……).</summary>
    public uint DefaultPesObjectId { get; set; }

    public uint Properties { get; set; }

    public static SkyObject Read(ref DatReader reader) => DatTransfer.Read<SkyObject>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SkyObject IDatTransferable<SkyObject>.Transfer(ref DatTransfer t, SkyObject? value)
    {
        var o = value ?? new SkyObject();
        o.BeginTime = t.F32(o.BeginTime, "SkyObject begin time");
        o.EndTime = t.F32(o.EndTime, "SkyObject end time");
        o.BeginAngle = t.F32(o.BeginAngle, "SkyObject begin angle");
        o.EndAngle = t.F32(o.EndAngle, "SkyObject end angle");
        o.TexVelocityX = t.F32(o.TexVelocityX, "SkyObject texture velocity x");
        o.TexVelocityY = t.F32(o.TexVelocityY, "SkyObject texture velocity y");
        o.DefaultGfxObjId = t.U32(o.DefaultGfxObjId, "SkyObject GfxObj id");
        o.DefaultPesObjectId = t.U32(o.DefaultPesObjectId, "SkyObject PhysicsScript id");
        o.Properties = t.U32(o.Properties, "SkyObject properties");
        return o;
    }
}

/// <summary>
/// Lighting and fog from a point of the day on: f32 begin, dir bright, dir heading, dir pitch, ColorARGB dir colour,
/// f32 amb bright, ColorARGB amb colour, f32 min fog, max fog, ColorARGB fog colour, u32 fog mode, then u32-counted
/// sky object replacements.
/// </summary>
public sealed class SkyTimeOfDay : IDatTransferable<SkyTimeOfDay>
{
    internal const int MinSize = 48;

    public float Begin { get; set; }
    public float DirBright { get; set; }
    public float DirHeading { get; set; }
    public float DirPitch { get; set; }
    public ColorArgb DirColor { get; set; }
    public float AmbBright { get; set; }
    public ColorArgb AmbColor { get; set; }
    public float MinWorldFog { get; set; }
    public float MaxWorldFog { get; set; }
    public ColorArgb WorldFogColor { get; set; }

    /// <summary>Fog mode (raw u32).</summary>
    public uint WorldFog { get; set; }

    public List<SkyObjectReplace> SkyObjectReplaces { get; set; } = [];

    public static SkyTimeOfDay Read(ref DatReader reader) => DatTransfer.Read<SkyTimeOfDay>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SkyTimeOfDay IDatTransferable<SkyTimeOfDay>.Transfer(ref DatTransfer t, SkyTimeOfDay? value)
    {
        var s = value ?? new SkyTimeOfDay();
        s.Begin = t.F32(s.Begin, "SkyTimeOfDay begin");
        s.DirBright = t.F32(s.DirBright, "SkyTimeOfDay dir bright");
        s.DirHeading = t.F32(s.DirHeading, "SkyTimeOfDay dir heading");
        s.DirPitch = t.F32(s.DirPitch, "SkyTimeOfDay dir pitch");
        s.DirColor = t.Color(s.DirColor, "SkyTimeOfDay dir colour");
        s.AmbBright = t.F32(s.AmbBright, "SkyTimeOfDay amb bright");
        s.AmbColor = t.Color(s.AmbColor, "SkyTimeOfDay amb colour");
        s.MinWorldFog = t.F32(s.MinWorldFog, "SkyTimeOfDay min fog");
        s.MaxWorldFog = t.F32(s.MaxWorldFog, "SkyTimeOfDay max fog");
        s.WorldFogColor = t.Color(s.WorldFogColor, "SkyTimeOfDay fog colour");
        s.WorldFog = t.U32(s.WorldFog, "SkyTimeOfDay fog mode");
        int n = t.Count32(s.SkyObjectReplaces?.Count ?? 0, SkyObjectReplace.Size, "SkyTimeOfDay replacement count");
        s.SkyObjectReplaces = t.List(s.SkyObjectReplaces, n);
        return s;
    }
}

/// <summary>Overrides a sky object for a time of day: u32 object index, u32 GfxObj, f32 rotate, transparent, luminosity, max bright (24 bytes).</summary>
public sealed class SkyObjectReplace : IDatTransferable<SkyObjectReplace>
{
    public const int Size = 24;

    public uint ObjectIndex { get; set; }
    public uint GfxObjId { get; set; }
    public float Rotate { get; set; }
    public float Transparent { get; set; }
    public float Luminosity { get; set; }
    public float MaxBright { get; set; }

    public static SkyObjectReplace Read(ref DatReader reader) => DatTransfer.Read<SkyObjectReplace>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static SkyObjectReplace IDatTransferable<SkyObjectReplace>.Transfer(ref DatTransfer t, SkyObjectReplace? value)
    {
        var r = value ?? new SkyObjectReplace();
        r.ObjectIndex = t.U32(r.ObjectIndex, "SkyObjectReplace object index");
        r.GfxObjId = t.U32(r.GfxObjId, "SkyObjectReplace GfxObj id");
        r.Rotate = t.F32(r.Rotate, "SkyObjectReplace rotate");
        r.Transparent = t.F32(r.Transparent, "SkyObjectReplace transparent");
        r.Luminosity = t.F32(r.Luminosity, "SkyObjectReplace luminosity");
        r.MaxBright = t.F32(r.MaxBright, "SkyObjectReplace max bright");
        return r;
    }
}
