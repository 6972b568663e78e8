using System.Numerics;
using CsCheck;

namespace Lintel.Authoring.Tests;

/// <summary>Random single-room structures with random openings, for properties.</summary>
internal static class RandomRooms
{
    /// <summary>A room of random size with up to two openings per wall (door or window, in separate halves) and maybe a ceiling hatch.</summary>
    public static readonly Gen<BuiltStructure> Room =
        Gen.Select(Gen.Float[3f, 12f], Gen.Float[3f, 12f], Gen.Float[2.6f, 5f], Gen.Int[0, 255], Gen.Int[0, 3], Gen.Int[0, int.MaxValue])
            .Select(t => Build(t.Item1, t.Item2, t.Item3, t.Item4, t.Item5, t.Item6));

    private static BuiltStructure Build(float sx, float sy, float sz, int mask, int kind, int seed)
    {
        var rng = new Random(seed);
        var s = new StructureBuilder("rnd", Samples.Landblock, placement: Lintel.Authoring.Placement.At(new Vector3(rng.NextSingle() * 400 - 100, rng.NextSingle() * 400 - 100, rng.NextSingle() * 50), rng.Next(360)));
        var room = kind == 3
            ? s.AddStairs("room", Samples.Box(0, 0, 0, sx, sy, sz), Face.East, MathF.Min(sx * 0.8f, sz - 2.3f) is var r && r > 0.2f ? r : 0.3f)
            : s.AddRoom("room", Samples.Box(0, 0, 0, sx, sy, sz));
        var walls = new[] { Face.West, Face.East, Face.South, Face.North };
        for (int w = 0; w < 4; w++)
        {
            float length = w < 2 ? sy : sx;
            for (int half = 0; half < 2; half++)
            {
                if ((mask & (1 << (2 * w + half))) == 0) continue;
                if (kind == 3 && walls[w] is not (Face.East or Face.West)) continue;
                float width = 0.5f + rng.NextSingle() * (length / 2 - 0.8f);
                float centre = (half == 0 ? -1 : 1) * length / 4 + (rng.NextSingle() - 0.5f) * (length / 2 - width - 0.2f);
                var opening = rng.Next(2) == 0
                    ? Opening.Door(width, 1.5f + rng.NextSingle() * 0.7f, centre)
                    : Opening.Window(width, 0.5f + rng.NextSingle() * 0.5f, 0.5f + rng.NextSingle() * 0.5f, centre);
                s.AddExit(room, walls[w], opening);
            }
        }
        if (kind == 1) s.AddExit(room, Face.Up, Opening.Hatch(1, 1, (rng.NextSingle() - 0.5f) * (sx - 1.2f), (rng.NextSingle() - 0.5f) * (sy - 1.2f)));
        return s.Build();
    }
}
