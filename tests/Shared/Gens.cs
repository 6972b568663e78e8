using CsCheck;

namespace Lintel.Testing;

/// <summary>
/// Generators whose CsCheck names differ between CsCheck 4 (the net8.0 run) and CsCheck 5 (net10.0):
/// one spelling for both.
/// </summary>
internal static class Gens
{
    /// <summary>One of the given values, uniformly.</summary>
    public static Gen<T> Values<T>(params T[] values) => Gen.Int[0, values.Length - 1].Select(i => values[i]);

    /// <summary>One of the given generators, uniformly.</summary>
    public static Gen<T> Either<T>(params Gen<T>[] gens) => Gen.Int[0, gens.Length - 1].SelectMany(i => gens[i]);

    /// <summary>One of the generators, picked with the given weights.</summary>
    public static Gen<T> Weighted<T>(params (int Weight, Gen<T> Gen)[] choices)
    {
        int total = 0;
        foreach (var c in choices) total += c.Weight;
        return Gen.Int[0, total - 1].SelectMany(k =>
        {
            foreach (var c in choices)
            {
                if (k < c.Weight) return c.Gen;
                k -= c.Weight;
            }
            return choices[^1].Gen;
        });
    }
}
