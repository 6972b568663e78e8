using System.Text.Encodings.Web;
using System.Text.Json;
using System.Text.Json.Serialization;

namespace Lintel.Cli;

/// <summary>The one JSON style of every --json output.</summary>
internal static class CliJson
{
    public static readonly JsonSerializerOptions Options = new()
    {
        WriteIndented = true,
        IncludeFields = true,
        PropertyNamingPolicy = JsonNamingPolicy.CamelCase,
        NumberHandling = JsonNumberHandling.AllowNamedFloatingPointLiterals,
        Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping,
        Converters = { new JsonStringEnumConverter() },
        // Lintel.Dat reads BSP trees up to BspNode.MaxDepth (256) levels deep; each level nests one object, and a record
        // wraps its trees in a few more (the serializer's default of 64 failed a 58-level cell BSP).
        MaxDepth = MaxNesting,
    };

    /// <summary>Deep enough for any tree Lintel reads, with room for the record around it.</summary>
    public const int MaxNesting = 2 * Lintel.Dat.Records.BspNode.MaxDepth + 64;

    public static void Write(TextWriter output, object value) => output.WriteLine(JsonSerializer.Serialize(value, value.GetType(), Options));
}
