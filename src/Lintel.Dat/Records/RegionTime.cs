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
public sealed class GameTime : IDatTransferable<GameTime>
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

    public static GameTime Read(ref DatReader reader) => DatTransfer.Read<GameTime>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static GameTime IDatTransferable<GameTime>.Transfer(ref DatTransfer t, GameTime? value)
    {
        var g = value ?? new GameTime();
        g.ZeroTimeOfYear = t.F64(g.ZeroTimeOfYear, "GameTime ZeroTimeOfYear");
        g.ZeroYear = t.U32(g.ZeroYear, "GameTime ZeroYear");
        g.DayLength = t.F32(g.DayLength, "GameTime DayLength");
        g.DaysPerYear = t.U32(g.DaysPerYear, "GameTime DaysPerYear");
        g.YearSpec = t.PString(g.YearSpec, "GameTime YearSpec");
        int n = t.Count32(g.TimesOfDay?.Count ?? 0, 8 + MinStringSize, "GameTime times-of-day count");
        g.TimesOfDay = t.List(g.TimesOfDay, n);
        n = t.Count32(g.DaysOfWeek?.Count ?? 0, MinStringSize, "GameTime days-of-week count");
        g.DaysOfWeek = t.PStrings(g.DaysOfWeek, n, "GameTime day-of-week name");
        n = t.Count32(g.Seasons?.Count ?? 0, 4 + MinStringSize, "GameTime season count");
        g.Seasons = t.List(g.Seasons, n);
        return g;
    }
}

/// <summary>One named part of the day: f32 Start (fraction of the day), u32 bool IsNight (kept raw), PString Name.</summary>
public sealed class TimeOfDay : IDatTransferable<TimeOfDay>
{
    public float Start { get; set; }

    /// <summary>The raw u32 (ACE: night iff == 1; DRW: iff non-zero).</summary>
    public uint IsNight { get; set; }

    public string Name { get; set; } = "";

    public static TimeOfDay Read(ref DatReader reader) => DatTransfer.Read<TimeOfDay>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static TimeOfDay IDatTransferable<TimeOfDay>.Transfer(ref DatTransfer t, TimeOfDay? value)
    {
        var d = value ?? new TimeOfDay();
        d.Start = t.F32(d.Start, "TimeOfDay start");
        d.IsNight = t.U32(d.IsNight, "TimeOfDay is-night flag");
        d.Name = t.PString(d.Name, "TimeOfDay name");
        return d;
    }
}

/// <summary>A season: u32 start day, PString name.</summary>
public sealed class Season : IDatTransferable<Season>
{
    public uint StartDate { get; set; }
    public string Name { get; set; } = "";

    public static Season Read(ref DatReader reader) => DatTransfer.Read<Season>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    static Season IDatTransferable<Season>.Transfer(ref DatTransfer t, Season? value)
    {
        var s = value ?? new Season();
        s.StartDate = t.U32(s.StartDate, "Season start date");
        s.Name = t.PString(s.Name, "Season name");
        return s;
    }
}
