using System.Numerics;
using static Lintel.Authoring.Sample.SampleTown;

namespace Lintel.Authoring.Sample;

/// <summary>
/// Benchmark dungeons, each in its own flat landblock: a straight corridor of 4 m segments joined by full openings
/// (every segment sees every other), and an N × N grid of 4 m rooms joined by doorways to their neighbours.
/// </summary>
internal static class BenchmarkDungeons
{
    public const float Segment = 4;

    /// <summary>The corridor: segment i spans x 4i..4i+4, y 94..97, z 0..3 of landblock 0x10F0.</summary>
    public static BuiltStructure Corridor(int length, SampleManifest m)
    {
        // A straight corridor sees end to end anyway, so a shallow flow depth gives the same (complete) stab lists, fast.
        var s = new StructureBuilder("corridor", SampleIds.Corridor, 0x0100, SampleIds.CorridorEnvironment, null,
            new StructureOptions { Surfaces = SampleAssets.Dungeon, VisibilityMaxDepth = 8 });
        RoomRef? prev = null;
        for (int i = 0; i < length; i++)
        {
            var r = s.AddRoom($"c{i}", Box(Segment * i, 94, 0, Segment * (i + 1), 97, 3));
            if (prev is { } p) s.Connect(p, r, Opening.Full());
            prev = r;
        }
        var built = s.Build();
        m.PlaceOnFloor("corridor.start", built.CellId("c0"), new Vector3(2, 95.5f, 0), $"the west end of the {length}-cell benchmark corridor (segments of 4 m along +x, y 94..97, floor z 0)");
        m.PlaceOnFloor("corridor.end", built.CellId($"c{length - 1}"), new Vector3(Segment * length - 2, 95.5f, 0), "the east end of the benchmark corridor");
        return built;
    }

    /// <summary>The grid: room g{x}_{y} spans x 4x..4x+4, y 4y..4y+4, z 0..3 of landblock 0x20F0; 1 m doors to its neighbours.</summary>
    public static BuiltStructure Grid(int n, SampleManifest m)
    {
        var s = new StructureBuilder("grid", SampleIds.Grid, 0x0100, SampleIds.GridEnvironment, null, new StructureOptions { Surfaces = SampleAssets.Dungeon });
        var rooms = new RoomRef[n, n];
        for (int x = 0; x < n; x++)
            for (int y = 0; y < n; y++)
                rooms[x, y] = s.AddRoom(Name(x, y), Box(Segment * x, Segment * y, 0, Segment * (x + 1), Segment * (y + 1), 3));
        for (int x = 0; x < n; x++)
            for (int y = 0; y < n; y++)
            {
                if (x + 1 < n) s.Connect(rooms[x, y], rooms[x + 1, y], Opening.Door(1.0f, 2.2f));
                if (y + 1 < n) s.Connect(rooms[x, y], rooms[x, y + 1], Opening.Door(1.0f, 2.2f));
            }
        var built = s.Build();
        m.PlaceOnFloor("grid.corner", built.CellId(Name(0, 0)), new Vector3(2, 2, 0), $"the south-west room of the {n} × {n} benchmark grid (4 m rooms, 1 m doors, floor z 0)");
        m.PlaceOnFloor("grid.far-corner", built.CellId(Name(n - 1, n - 1)), new Vector3(Segment * n - 2, Segment * n - 2, 0), "the north-east room of the benchmark grid");
        int mid = n / 2;
        var middle = new Vector3(Segment * mid + 2, Segment * mid + 2, 0);
        // Where a body stands (resting on the floor): one put at z 0 overlaps the floor, and placement moves it to the
        // nearest clear spot, which is on this landblock's terrain outside the grid.
        m.PlaceOnFloor("grid.middle", built.CellId(Name(mid, mid)), middle, "the middle room of the benchmark grid, under the grid-middle view's eye");
        m.View("grid-middle", built.CellId(Name(mid, mid)), middle, 45, 0, "the middle of the benchmark grid, looking diagonally across its rooms");
        return built;
    }

    public static string Name(int x, int y) => $"g{x}_{y}";
}
