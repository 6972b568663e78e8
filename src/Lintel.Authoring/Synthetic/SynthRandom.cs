namespace Lintel.Authoring.Synthetic;

/// <summary>
/// SplitMix64: a tiny deterministic generator, so a synthetic world is the same bytes on every runtime (System.Random's
/// seeded sequence is not promised across .NET versions). One stream per use, seeded from the world seed and a key.
/// </summary>
internal struct SynthRandom
{
    private ulong _state;

    public SynthRandom(ulong seed, ulong key) => _state = Mix(seed ^ Mix(key + 0x9E3779B97F4A7C15));

    /// <summary>Hashes a key to 64 well-mixed bits (the SplitMix64 finaliser).</summary>
    public static ulong Mix(ulong z)
    {
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EB;
        return z ^ (z >> 31);
    }

    public ulong NextUInt64() => Mix(_state += 0x9E3779B97F4A7C15);

    /// <summary>An integer in [<paramref name="min"/>, <paramref name="max"/>).</summary>
    public int Next(int min, int max) => min + (int)(NextUInt64() % (ulong)(max - min));

    /// <summary>A float in [0, 1).</summary>
    public float NextSingle() => (NextUInt64() >> 40) * (1f / (1 << 24));

    public bool Chance(float p) => NextSingle() < p;
}
