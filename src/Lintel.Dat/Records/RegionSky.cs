using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>The sky (present iff PartsMask has 0x10): f64 TickSize, f64 LightTickSize, u32-counted day groups.</summary>
public sealed class SkyDesc
{
    public double TickSize { get; set; }
    public double LightTickSize { get; set; }
    public List<DayGroup> DayGroups { get; set; } = [];

    public static SkyDesc Read(ref DatReader reader)
    {
        var s = new SkyDesc
        {
            TickSize = reader.ReadDouble("SkyDesc tick size"),
            LightTickSize = reader.ReadDouble("SkyDesc light tick size"),
        };
        int n = reader.ReadCount32(DayGroup.MinSize, "SkyDesc day group count");
        var groups = new List<DayGroup>(n);
        for (int i = 0; i < n; i++)
            groups.Add(DayGroup.Read(ref reader));
        s.DayGroups = groups;
        return s;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteDouble(TickSize);
        writer.WriteDouble(LightTickSize);
        writer.WriteUInt32((uint)DayGroups.Count);
        foreach (var g in DayGroups)
            g.Write(writer);
    }
}

/// <summary>A kind of day (weather): f32 chance, PString name, u32-counted sky objects, u32-counted sky times of day.</summary>
public sealed class DayGroup
{
    internal const int MinSize = 4 + GameTime.MinStringSize + 4 + 4;

    public float ChanceOfOccur { get; set; }
    public string DayName { get; set; } = "";
    public List<SkyObject> SkyObjects { get; set; } = [];
    public List<SkyTimeOfDay> SkyTimes { get; set; } = [];

    public static DayGroup Read(ref DatReader reader)
    {
        var g = new DayGroup
        {
            ChanceOfOccur = reader.ReadSingle("DayGroup chance"),
            DayName = reader.ReadPString("DayGroup name"),
        };
        int n = reader.ReadCount32(SkyObject.Size, "DayGroup sky object count");
        var objects = new List<SkyObject>(n);
        for (int i = 0; i < n; i++)
            objects.Add(SkyObject.Read(ref reader));
        g.SkyObjects = objects;

        n = reader.ReadCount32(SkyTimeOfDay.MinSize, "DayGroup sky time-of-day count");
        var times = new List<SkyTimeOfDay>(n);
        for (int i = 0; i < n; i++)
            times.Add(SkyTimeOfDay.Read(ref reader));
        g.SkyTimes = times;
        return g;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteSingle(ChanceOfOccur);
        writer.WritePString(DayName);
        writer.WriteUInt32((uint)SkyObjects.Count);
        foreach (var o in SkyObjects)
            o.Write(writer);
        writer.WriteUInt32((uint)SkyTimes.Count);
        foreach (var t in SkyTimes)
            t.Write(writer);
    }
}

/// <summary>A sky object (sun, moon, clouds...): six f32, u32 GfxObj, u32 PhysicsScript, u32 properties (36 bytes).</summary>
public sealed class SkyObject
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

    public static SkyObject Read(ref DatReader reader) => new()
    {
        BeginTime = reader.ReadSingle("SkyObject begin time"),
        EndTime = reader.ReadSingle("SkyObject end time"),
        BeginAngle = reader.ReadSingle("SkyObject begin angle"),
        EndAngle = reader.ReadSingle("SkyObject end angle"),
        TexVelocityX = reader.ReadSingle("SkyObject texture velocity x"),
        TexVelocityY = reader.ReadSingle("SkyObject texture velocity y"),
        DefaultGfxObjId = reader.ReadUInt32("SkyObject GfxObj id"),
        DefaultPesObjectId = reader.ReadUInt32("SkyObject PhysicsScript id"),
        Properties = reader.ReadUInt32("SkyObject properties"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteSingle(BeginTime);
        writer.WriteSingle(EndTime);
        writer.WriteSingle(BeginAngle);
        writer.WriteSingle(EndAngle);
        writer.WriteSingle(TexVelocityX);
        writer.WriteSingle(TexVelocityY);
        writer.WriteUInt32(DefaultGfxObjId);
        writer.WriteUInt32(DefaultPesObjectId);
        writer.WriteUInt32(Properties);
    }
}

/// <summary>
/// Lighting and fog from a point of the day on: f32 begin, dir bright, dir heading, dir pitch, ColorARGB dir colour,
/// f32 amb bright, ColorARGB amb colour, f32 min fog, max fog, ColorARGB fog colour, u32 fog mode, then u32-counted
/// sky object replacements.
/// </summary>
public sealed class SkyTimeOfDay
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

    public static SkyTimeOfDay Read(ref DatReader reader)
    {
        var t = new SkyTimeOfDay
        {
            Begin = reader.ReadSingle("SkyTimeOfDay begin"),
            DirBright = reader.ReadSingle("SkyTimeOfDay dir bright"),
            DirHeading = reader.ReadSingle("SkyTimeOfDay dir heading"),
            DirPitch = reader.ReadSingle("SkyTimeOfDay dir pitch"),
            DirColor = reader.ReadColor(),
            AmbBright = reader.ReadSingle("SkyTimeOfDay amb bright"),
            AmbColor = reader.ReadColor(),
            MinWorldFog = reader.ReadSingle("SkyTimeOfDay min fog"),
            MaxWorldFog = reader.ReadSingle("SkyTimeOfDay max fog"),
            WorldFogColor = reader.ReadColor(),
            WorldFog = reader.ReadUInt32("SkyTimeOfDay fog mode"),
        };
        int n = reader.ReadCount32(SkyObjectReplace.Size, "SkyTimeOfDay replacement count");
        var list = new List<SkyObjectReplace>(n);
        for (int i = 0; i < n; i++)
            list.Add(SkyObjectReplace.Read(ref reader));
        t.SkyObjectReplaces = list;
        return t;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteSingle(Begin);
        writer.WriteSingle(DirBright);
        writer.WriteSingle(DirHeading);
        writer.WriteSingle(DirPitch);
        writer.WriteColor(DirColor);
        writer.WriteSingle(AmbBright);
        writer.WriteColor(AmbColor);
        writer.WriteSingle(MinWorldFog);
        writer.WriteSingle(MaxWorldFog);
        writer.WriteColor(WorldFogColor);
        writer.WriteUInt32(WorldFog);
        writer.WriteUInt32((uint)SkyObjectReplaces.Count);
        foreach (var r in SkyObjectReplaces)
            r.Write(writer);
    }
}

/// <summary>Overrides a sky object for a time of day: u32 object index, u32 GfxObj, f32 rotate, transparent, luminosity, max bright (24 bytes).</summary>
public sealed class SkyObjectReplace
{
    public const int Size = 24;

    public uint ObjectIndex { get; set; }
    public uint GfxObjId { get; set; }
    public float Rotate { get; set; }
    public float Transparent { get; set; }
    public float Luminosity { get; set; }
    public float MaxBright { get; set; }

    public static SkyObjectReplace Read(ref DatReader reader) => new()
    {
        ObjectIndex = reader.ReadUInt32("SkyObjectReplace object index"),
        GfxObjId = reader.ReadUInt32("SkyObjectReplace GfxObj id"),
        Rotate = reader.ReadSingle("SkyObjectReplace rotate"),
        Transparent = reader.ReadSingle("SkyObjectReplace transparent"),
        Luminosity = reader.ReadSingle("SkyObjectReplace luminosity"),
        MaxBright = reader.ReadSingle("SkyObjectReplace max bright"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(ObjectIndex);
        writer.WriteUInt32(GfxObjId);
        writer.WriteSingle(Rotate);
        writer.WriteSingle(Transparent);
        writer.WriteSingle(Luminosity);
        writer.WriteSingle(MaxBright);
    }
}
