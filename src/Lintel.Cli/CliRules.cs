using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;
using System.Numerics;
using Lintel.World;

namespace Lintel.Cli;

/// <summary>
/// The stated range of every numeric option and argument, checked while the command line is parsed, so a value out of
/// range is one line and exit 2 before anything runs: finite numbers only (System.CommandLine reads NaN, Infinity and
/// 1e39 into a float as values), whole numbers within bounds, and text options that must parse (vectors, sizes, ids).
/// The value is quoted as given, at most <see cref="WorldDataException.MaxQuoted"/> characters.
/// </summary>
internal static class CliRules
{
    /// <summary>A finite float in [min, max], or with the exclusive ends (min, max).</summary>
    public static Option<float> Within(this Option<float> o, float min, float max, bool minExclusive = false, bool maxExclusive = false)
    {
        Add(o, o.Name, (float v) => InRange(v, min, max, minExclusive, maxExclusive), RangeText(min, max, minExclusive, maxExclusive));
        return o;
    }

    public static Option<float?> Within(this Option<float?> o, float min, float max, bool minExclusive = false, bool maxExclusive = false)
    {
        Add(o, o.Name, (float? v) => v is not float f || InRange(f, min, max, minExclusive, maxExclusive), RangeText(min, max, minExclusive, maxExclusive));
        return o;
    }

    public static Option<double> Within(this Option<double> o, double min, double max, bool minExclusive = false, bool maxExclusive = false)
    {
        Add(o, o.Name, (double v) => double.IsFinite(v) && (minExclusive ? v > min : v >= min) && (maxExclusive ? v < max : v <= max), RangeText(min, max, minExclusive, maxExclusive));
        return o;
    }

    public static Argument<float> Within(this Argument<float> a, float min, float max)
    {
        Add(a, a.Name, (float v) => InRange(v, min, max, false, false), RangeText(min, max, false, false));
        return a;
    }

    public static Option<int> Within(this Option<int> o, int min, int max)
    {
        Add(o, o.Name, (int v) => v >= min && v <= max, WholeText(min, max));
        return o;
    }

    public static Option<int?> Within(this Option<int?> o, int min, int max)
    {
        Add(o, o.Name, (int? v) => v is not int i || (i >= min && i <= max), WholeText(min, max));
        return o;
    }

    public static Option<long> Within(this Option<long> o, long min, long max)
    {
        Add(o, o.Name, (long v) => v >= min && v <= max, WholeText(min, max));
        return o;
    }

    /// <summary>A text option that must parse: <paramref name="parse"/> throws <see cref="CliUsageException"/> naming what is wrong.</summary>
    public static Option<T> Parses<T>(this Option<T> o, Action<string> parse)
    {
        o.Validators.Add(r => Check(r, parse));
        return o;
    }

    public static Argument<T> Parses<T>(this Argument<T> a, Action<string> parse)
    {
        a.Validators.Add(r => Check(r, parse));
        return a;
    }

    /// <summary>A file or folder: not empty, and no control characters (a NUL is no path at all; the others are mistakes, and they would garble the one-line messages that quote it).</summary>
    public static Option<T> IsPath<T>(this Option<T> o) => o.Parses(text => CheckPath(text, o.Name));

    public static Argument<T> IsPath<T>(this Argument<T> a) => a.Parses(text => CheckPath(text, a.Name));

    public static void CheckPath(string text, string what)
    {
        if (text.Length == 0) throw new CliUsageException($"{what}: the path is empty");
        if (text.Any(char.IsControl)) throw new CliUsageException($"{what} {Quote(text)}: a path cannot hold control characters");
    }

    /// <summary>
    /// Rejects, while parsing, <paramref name="option"/> given with any of <paramref name="others"/> (which it would
    /// silently override): one line naming both and <paramref name="why"/>.
    /// </summary>
    public static void Conflicts(this Command command, Option option, string why, params Option[] others) =>
        command.Validators.Add(r =>
        {
            if (!Given(r, option)) return;
            if (others.FirstOrDefault(o => Given(r, o)) is Option other)
                r.AddError($"{option.Name} and {other.Name} cannot be used together: {why}");
        });

    private static bool Given(CommandResult r, Option o) => r.GetResult(o) is OptionResult { Implicit: false };

    /// <summary>The one wait option of every dat writer: how long to wait for another writer of the same file.</summary>
    public static Option<double> WaitOption() =>
        new Option<double>("--wait") { Description = "Seconds to wait for another writer of the same dat to finish (0..3600, default 5).", DefaultValueFactory = _ => 5 }
            .Within(0, 3600);

    public static TimeSpan Wait(ParseResult p, Option<double> wait) => TimeSpan.FromSeconds(p.GetValue(wait));

    /// <summary>Three finite numbers X,Y,Z, each within ±<paramref name="limit"/>.</summary>
    public static Vector3 ParseVector(string text, string what, float limit = 1e6f)
    {
        var parts = text.Split(',');
        var v = new float[3];
        if (parts.Length != 3 || !parts.Select((x, i) => float.TryParse(x, NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) && float.IsFinite(v[i]) && MathF.Abs(v[i]) <= limit).All(ok => ok))
            throw new CliUsageException($"{what} {Quote(text)}: use three finite numbers X,Y,Z, each within ±{limit.ToString("G", CultureInfo.InvariantCulture)}");
        return new Vector3(v[0], v[1], v[2]);
    }

    public static string Quote(string? text) => WorldDataException.Quote(text);

    /// <summary>A short plain token as typed (`--fov 500`), anything else quoted and cut (<see cref="Quote"/>).</summary>
    public static string Show(string text) =>
        text.Length is > 0 and <= 40 && text.All(c => !char.IsWhiteSpace(c) && !char.IsControl(c)) ? text : Quote(text);

    private static void Check(SymbolResult r, Action<string> parse)
    {
        foreach (var token in r.Tokens)
        {
            try
            {
                parse(token.Value);
            }
            catch (CliUsageException ex)
            {
                r.AddError(ex.Message);
                return;
            }
        }
    }

    private static void Add<T>(Option<T> o, string name, Func<T, bool> ok, string range) =>
        o.Validators.Add(r => Validate(r, name, ok, range, () => r.GetValueOrDefault<T>()));

    private static void Add<T>(Argument<T> a, string name, Func<T, bool> ok, string range) =>
        a.Validators.Add(r => Validate(r, name, ok, range, () => r.GetValueOrDefault<T>()));

    private static void Validate<T>(SymbolResult r, string name, Func<T, bool> ok, string range, Func<T> value)
    {
        if (r.Tokens.Count == 0) return; // the default, which is in range
        T v;
        try
        {
            v = value();
        }
        catch (InvalidOperationException)
        {
            return; // not a number at all: the parser has said so
        }
        if (!ok(v)) r.AddError($"{name} {Show(r.Tokens[^1].Value)}: {range}");
    }

    private static bool InRange(float v, float min, float max, bool minExclusive, bool maxExclusive) =>
        float.IsFinite(v) && (minExclusive ? v > min : v >= min) && (maxExclusive ? v < max : v <= max);

    private static string RangeText(double min, double max, bool minExclusive, bool maxExclusive) =>
        $"use a finite number in {(minExclusive ? "(" : "[")}{N(min)}, {N(max)}{(maxExclusive ? ")" : "]")}";

    private static string WholeText(long min, long max) => $"use a whole number in {N(min)}..{N(max)}";

    private static string N(double v) => v.ToString("G", CultureInfo.InvariantCulture);
}
