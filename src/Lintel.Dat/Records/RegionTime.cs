using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// The Region's calendar: f64 ZeroTimeOfYear, u32 ZeroYear, f32 DayLength, u32 DaysPerYear, PString YearSpec,
/// then u32-counted lists of times of day, day-of-week names and seasons.
/// </summary>
/// <remarks>
/// ACE reads ZeroTimeOfYear as a u64 and DayLength as a u32; DRW (and the spec) as f64 / f32. The bytes are the
/// same either way; we follow the spec.
/// </remarks>
public sealed class GameTime
{
    /// <summary>A safe lower bound for a legacy string on disk (the u16 length alone), used to validate counts.</summary>
    internal const int MinStringSize = 2;

    public double ZeroTimeOfYear { get; set; }
    public uint ZeroYear { get; set; }
    public float DayLength { get; set; }
    public uint DaysPerYear { get; set; }

    /// <summary>"P.Y." in end-of-retail.</summary>
    public string YearSpec { get; set; } = "";

    public List<TimeOfDay> TimesOfDay { get; set; } = [];
    public List<string> DaysOfWeek { get; set; } = [];
    public List<Season> Seasons { get; set; } = [];

    public static GameTime Read(ref DatReader reader)
    {
        var g = new GameTime
        {
            ZeroTimeOfYear = reader.ReadDouble("GameTime ZeroTimeOfYear"),
            ZeroYear = reader.ReadUInt32("GameTime ZeroYear"),
            DayLength = reader.ReadSingle("GameTime DayLength"),
            DaysPerYear = reader.ReadUInt32("GameTime DaysPerYear"),
            YearSpec = reader.ReadPString("GameTime YearSpec"),
        };

        int n = reader.ReadCount32(8 + MinStringSize, "GameTime times-of-day count");
        var times = new List<TimeOfDay>(n);
        for (int i = 0; i < n; i++)
            times.Add(TimeOfDay.Read(ref reader));
        g.TimesOfDay = times;

        n = reader.ReadCount32(MinStringSize, "GameTime days-of-week count");
        var days = new List<string>(n);
        for (int i = 0; i < n; i++)
            days.Add(reader.ReadPString("GameTime day-of-week name"));
        g.DaysOfWeek = days;

        n = reader.ReadCount32(4 + MinStringSize, "GameTime season count");
        var seasons = new List<Season>(n);
        for (int i = 0; i < n; i++)
            seasons.Add(Season.Read(ref reader));
        g.Seasons = seasons;
        return g;
    }

    public void Write(DatWriter writer)
    {
        writer.WriteDouble(ZeroTimeOfYear);
        writer.WriteUInt32(ZeroYear);
        writer.WriteSingle(DayLength);
        writer.WriteUInt32(DaysPerYear);
        writer.WritePString(YearSpec);
        writer.WriteUInt32((uint)TimesOfDay.Count);
        foreach (var t in TimesOfDay)
            t.Write(writer);
        writer.WriteUInt32((uint)DaysOfWeek.Count);
        foreach (var d in DaysOfWeek)
            writer.WritePString(d);
        writer.WriteUInt32((uint)Seasons.Count);
        foreach (var s in Seasons)
            s.Write(writer);
    }
}

/// <summary>One named part of the day: f32 Start (fraction of the day), u32 bool IsNight (kept raw), PString Name.</summary>
public sealed class TimeOfDay
{
    public float Start { get; set; }

    /// <summary>The raw u32 (ACE: night iff == 1; DRW: iff non-zero).</summary>
    public uint IsNight { get; set; }

    public string Name { get; set; } = "";

    public static TimeOfDay Read(ref DatReader reader) => new()
    {
        Start = reader.ReadSingle("TimeOfDay start"),
        IsNight = reader.ReadUInt32("TimeOfDay is-night flag"),
        Name = reader.ReadPString("TimeOfDay name"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteSingle(Start);
        writer.WriteUInt32(IsNight);
        writer.WritePString(Name);
    }
}

/// <summary>A season: u32 start day, PString name.</summary>
public sealed class Season
{
    public uint StartDate { get; set; }
    public string Name { get; set; } = "";

    public static Season Read(ref DatReader reader) => new()
    {
        StartDate = reader.ReadUInt32("Season start date"),
        Name = reader.ReadPString("Season name"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteUInt32(StartDate);
        writer.WritePString(Name);
    }
}
