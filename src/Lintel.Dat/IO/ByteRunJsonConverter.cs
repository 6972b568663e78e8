using System.Text.Json;
using System.Text.Json.Serialization;

namespace Lintel.Dat.IO;

/// <summary>
/// A record's byte run that is a list of small numbers (a polygon's UV indices), not a blob: written to JSON as an array
/// of numbers, as the dumps of every AC tool show it, rather than System.Text.Json's base64 for <c>byte[]</c>.
/// </summary>
public sealed class ByteRunJsonConverter : JsonConverter<byte[]>
{
    public override byte[] Read(ref Utf8JsonReader reader, Type typeToConvert, JsonSerializerOptions options)
    {
        if (reader.TokenType != JsonTokenType.StartArray) throw new JsonException($"an array of numbers 0..255, found {reader.TokenType}");
        var bytes = new List<byte>();
        while (reader.Read() && reader.TokenType != JsonTokenType.EndArray)
        {
            if (reader.TokenType != JsonTokenType.Number || !reader.TryGetByte(out byte b))
                throw new JsonException($"a number 0..255 in the array, found {reader.TokenType}");
            bytes.Add(b);
        }
        return [.. bytes];
    }

    public override void Write(Utf8JsonWriter writer, byte[] value, JsonSerializerOptions options)
    {
        writer.WriteStartArray();
        foreach (byte b in value) writer.WriteNumberValue(b);
        writer.WriteEndArray();
    }
}
