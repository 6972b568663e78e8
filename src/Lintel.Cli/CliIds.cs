using System.Globalization;

namespace Lintel.Cli;

/// <summary>Ids as users type them: hex with 0x (0x0D00012A) or decimal.</summary>
internal static class CliIds
{
    public static uint Parse(string text, string what = "id")
    {
        if (!TryParse(text, out uint v))
            throw new CliUsageException($"{CliRules.Quote(text)} is not a valid {what}: use hex (0x0D00012A) or decimal (218104106)");
        return v;
    }

    public static bool TryParse(string text, out uint value)
    {
        var s = text.Trim();
        bool ok = s.StartsWith("0x", StringComparison.OrdinalIgnoreCase)
            ? uint.TryParse(s.AsSpan(2), NumberStyles.AllowHexSpecifier, CultureInfo.InvariantCulture, out value)
            : uint.TryParse(s, NumberStyles.None, CultureInfo.InvariantCulture, out value);
        return ok && s.Length > 0;
    }

    /// <summary>"A-B" inclusive, each end hex or decimal.</summary>
    public static (uint Min, uint Max) ParseRange(string text)
    {
        int dash = text.Length > 1 ? text.IndexOf('-', 1) : -1;
        if (dash < 0) throw new CliUsageException($"{CliRules.Quote(text)} is not a range: use A-B, e.g. 0x01000000-0x0100FFFF");
        uint a = Parse(text[..dash], "range start"), b = Parse(text[(dash + 1)..], "range end");
        if (a > b) throw new CliUsageException($"range {CliRules.Quote(text)} ends before it starts");
        return (a, b);
    }

    public static string Hex(uint id) => $"0x{id:X8}";
}
