using System.Text.Json;
using System.Text.Json.Serialization;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>Shared assertions for record round trips: the parsed object equals the written one, and the bytes are stable.</summary>
public static class RoundTrip
{
    /// <summary>Every public property and field, recursively, floats bit-exact (NaN and infinities spelt out).</summary>
    private static readonly JsonSerializerOptions Json = new()
    {
        IncludeFields = true,
        NumberHandling = JsonNumberHandling.AllowNamedFloatingPointLiterals,
        Converters = { new JsonStringEnumConverter() },
    };

    /// <summary>The record as a canonical string of all its contents (what two equal records share).</summary>
    public static string Contents(object record) => JsonSerializer.Serialize(record, record.GetType(), Json);

    /// <summary>Asserts that two records hold the same contents, naming the first place they differ.</summary>
    public static void AssertSameContents(object expected, object actual)
    {
        string a = Contents(expected), b = Contents(actual);
        if (a == b) return;
        int i = 0;
        while (i < a.Length && i < b.Length && a[i] == b[i]) i++;
        int from = Math.Max(0, i - 80);
        Assert.Fail($"the parsed {expected.GetType().Name} differs from the one written, at character {i}:\n written: …{a[from..Math.Min(a.Length, i + 80)]}\n  parsed: …{b[from..Math.Min(b.Length, i + 80)]}");
    }

    /// <summary>Parses <paramref name="bytes"/> as T, writes it back and asserts the bytes are identical.</summary>
    public static T AssertByteExact<T>(byte[] bytes, uint id)
        where T : IDatRecord<T>
    {
        var record = DatRecord.Parse<T>(bytes, id);
        var written = DatRecord.ToBytes(record);
        Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(written));
        return record;
    }

    /// <summary>
    /// Writes a record, parses it back and asserts that the parsed record equals the written one in every field (a
    /// writer that drops a field fails here, which byte stability alone never catches), then that writing the parsed
    /// record gives the same bytes.
    /// </summary>
    public static T AssertStable<T>(T record)
        where T : IDatRecord<T>
    {
        var first = DatRecord.ToBytes(record);
        var parsed = DatRecord.Parse<T>(first, record.Id);
        AssertSameContents(record, parsed);
        var second = DatRecord.ToBytes(parsed);
        Assert.Equal(Convert.ToHexString(first), Convert.ToHexString(second));
        return parsed;
    }
}
