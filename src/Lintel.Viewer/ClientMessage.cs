using System.Globalization;
using System.Numerics;
using System.Text.Json;
using Lintel.World;

namespace Lintel.Viewer;

/// <summary>A client message that cannot be acted on: why, in one line (sent back in an error message).</summary>
internal sealed class ClientMessageException(string message) : Exception(message);

/// <summary>What the player holds down and where they look (the latest one wins).</summary>
/// <param name="Forward">−1 back … 1 forward.</param>
/// <param name="Strafe">−1 left … 1 right.</param>
/// <param name="Yaw">Heading in degrees (0 north, 90 east).</param>
/// <param name="Pitch">Degrees up, −89 … 89.</param>
/// <param name="Walk">Walk instead of run (shift).</param>
/// <param name="Jump">The jump key is held: held on the ground it charges the jump, released it jumps (retail).</param>
/// <param name="JumpHeld">On the message that releases the jump key: how long the page saw it held, in seconds, from the
/// key events' own times (as retail's client measures the charge it sends); null when the page did not say.</param>
internal readonly record struct InputState(float Forward, float Strafe, float Yaw, float Pitch, bool Walk, bool Jump, float? JumpHeld = null);

internal abstract record ClientMessage
{
    /// <summary>The largest message a client may send; larger ones are refused with an error.</summary>
    public const int MaxBytes = 4096;

    public sealed record Input(InputState State) : ClientMessage;

    /// <summary>Teleport to a named place of the manifest, or to a cell and point.</summary>
    public sealed record Teleport(string? Place, CellId Cell, Vector3 Position) : ClientMessage;

    /// <summary>The page's canvas shape and field of view.</summary>
    public sealed record Viewport(float Aspect, float Fov) : ClientMessage;

    /// <summary>The deepest nesting a message may have (a message is one object of scalars and one array).</summary>
    public const int MaxDepth = 4;

    /// <summary>
    /// Parses one text message. Unknown types, missing or non-finite fields and out-of-range values are a
    /// <see cref="ClientMessageException"/> saying what is wrong; nothing else escapes — not invalid UTF-8, a lone
    /// surrogate escaped in a name or a value, nesting past <see cref="MaxDepth"/> nor a number past a float's range.
    /// </summary>
    public static ClientMessage Parse(ReadOnlySpan<byte> utf8)
    {
        try
        {
            return ParseChecked(utf8);
        }
        catch (Exception e) when (e is InvalidOperationException or FormatException or ArgumentException or JsonException)
        {
            // System.Text.Json throws these when it unescapes text that is no text (a property name "\ud800" makes
            // TryGetProperty throw InvalidOperationException): found by fuzzing, fuzz/corpus/viewer-message.
            throw new ClientMessageException($"not a valid message: {e.Message}");
        }
    }

    private static ClientMessage ParseChecked(ReadOnlySpan<byte> utf8)
    {
        if (utf8.Length > MaxBytes) throw new ClientMessageException($"message of {utf8.Length} bytes; at most {MaxBytes}");
        // JsonDocument only checks UTF-8 inside a string when the string is read, and then throws InvalidOperationException.
        if (!System.Text.Unicode.Utf8.IsValid(utf8)) throw new ClientMessageException("not UTF-8 text");
        JsonDocument doc;
        try
        {
            doc = JsonDocument.Parse(utf8.ToArray(), new JsonDocumentOptions { MaxDepth = MaxDepth });
        }
        catch (JsonException e)
        {
            throw new ClientMessageException($"not JSON: {e.Message}");
        }
        using (doc)
        {
            var root = doc.RootElement;
            if (root.ValueKind != JsonValueKind.Object) throw new ClientMessageException("a message is a JSON object");
            string type = Str(root, "type") ?? throw new ClientMessageException("missing \"type\"");
            return type switch
            {
                "input" => new Input(new InputState(
                    Clamp(Num(root, "forward", 0), -1, 1), Clamp(Num(root, "strafe", 0), -1, 1),
                    Wrap(Num(root, "yaw", 0)), Range(Num(root, "pitch", 0), -89, 89, "pitch"),
                    Bool(root, "walk"), Bool(root, "jump"),
                    root.TryGetProperty("jumpHeld", out _) ? Range(Num(root, "jumpHeld", 0), 0, 3600, "jumpHeld") : null)),
                "teleport" => ParseTeleport(root),
                "viewport" => new Viewport(Range(Num(root, "aspect", 16f / 9), 0.2f, 5, "aspect"), Range(Num(root, "fov", 70), 20, 120, "fov")),
                _ => throw new ClientMessageException($"unknown message type \"{Shorten(type)}\""),
            };
        }
    }

    private static Teleport ParseTeleport(JsonElement root)
    {
        if (Str(root, "place") is string place) return new Teleport(place, CellId.None, default);
        string cellText = Str(root, "cell") ?? throw new ClientMessageException("teleport needs \"place\" or \"cell\" and \"position\"");
        if (!CellId.TryParse(cellText, out var cell) || !cell.IsInRange) throw new ClientMessageException($"\"{Shorten(cellText)}\" is not a cell id");
        if (!root.TryGetProperty("position", out var p) || p.ValueKind != JsonValueKind.Array || p.GetArrayLength() != 3)
            throw new ClientMessageException("\"position\" must be [x, y, z]");
        var v = new float[3];
        for (int i = 0; i < 3; i++)
        {
            if (p[i].ValueKind != JsonValueKind.Number || !p[i].TryGetSingle(out v[i]) || !float.IsFinite(v[i]))
                throw new ClientMessageException("\"position\" must hold three finite numbers");
        }
        return new Teleport(null, cell, new Vector3(v[0], v[1], v[2]));
    }

    private static string? Str(JsonElement o, string name)
    {
        if (!o.TryGetProperty(name, out var v)) return null;
        if (v.ValueKind != JsonValueKind.String) throw new ClientMessageException($"\"{name}\" must be a string");
        try
        {
            return v.GetString();
        }
        catch (InvalidOperationException)
        {
            // An escape that is no text, such as a lone surrogate "\ud800" (found by fuzzing, fuzz/corpus/viewer-message).
            throw new ClientMessageException($"\"{name}\" is not valid text");
        }
    }

    /// <summary>What a client sent, cut to 40 characters for an error reply (a reply never grows with the message).</summary>
    internal static string Shorten(string text) => text.Length <= 40 ? text : string.Concat(text.AsSpan(0, 40), "…");

    private static bool Bool(JsonElement o, string name) =>
        o.TryGetProperty(name, out var v) && (v.ValueKind switch
        {
            JsonValueKind.True => true,
            JsonValueKind.False => false,
            _ => throw new ClientMessageException($"\"{name}\" must be true or false"),
        });

    private static float Num(JsonElement o, string name, float fallback)
    {
        if (!o.TryGetProperty(name, out var v)) return fallback;
        if (v.ValueKind != JsonValueKind.Number || !v.TryGetSingle(out float f) || !float.IsFinite(f))
            throw new ClientMessageException($"\"{name}\" must be a finite number, got {Shorten(v.GetRawText())}");
        return f;
    }

    private static float Clamp(float v, float lo, float hi) => Math.Clamp(v, lo, hi);

    private static float Range(float v, float lo, float hi, string name) =>
        v >= lo && v <= hi ? v : throw new ClientMessageException($"\"{name}\" {v.ToString(CultureInfo.InvariantCulture)} is outside {lo.ToString(CultureInfo.InvariantCulture)}..{hi.ToString(CultureInfo.InvariantCulture)}");

    private static float Wrap(float yaw)
    {
        float y = yaw % 360;
        return y < 0 ? y + 360 : y;
    }
}
