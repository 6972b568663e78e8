namespace Lintel.World;

/// <summary>World data that parses but does not fit together (a cell naming a missing Environment, a portal to a missing cell, …).</summary>
public sealed class WorldDataException : Exception
{
    /// <summary>The most characters of a user's text an error message repeats (a 10 MB name is not echoed whole).</summary>
    public const int MaxQuoted = 200;

    public WorldDataException(string message, Exception? inner = null)
        : base(message, inner)
    {
    }

    /// <summary>
    /// A user's text as an error message quotes it: in single quotes, cut to <see cref="MaxQuoted"/> characters with
    /// the full length said, control characters shown as escapes (so a message stays one line); "(none)" for null.
    /// </summary>
    public static string Quote(string? text)
    {
        if (text == null) return "(none)";
        var shown = text.Length > MaxQuoted ? text[..MaxQuoted] : text;
        var sb = new System.Text.StringBuilder(shown.Length + 16).Append('\'');
        foreach (char c in shown)
        {
            if (char.IsControl(c)) sb.Append($"\\u{(int)c:X4}");
            else sb.Append(c);
        }
        sb.Append('\'');
        if (text.Length > MaxQuoted) sb.Append($"… ({text.Length:N0} characters)");
        return sb.ToString();
    }
}
