using System.Numerics;
using Lintel.Dat;

namespace Lintel.Authoring.Tests;

/// <summary>The structures the tests build (deterministic).</summary>
internal static class Samples
{
    public const ushort Landblock = 0xA9B4;

    public static Box3 Box(float x0, float y0, float z0, float x1, float y1, float z1) => new(new Vector3(x0, y0, z0), new Vector3(x1, y1, z1));

    /// <summary>Four 5 m rooms in a row along +x joined by three centred doorways; an exit door in the west wall of r0.</summary>
    public static BuiltStructure Row(Frame? placement = null, StructureOptions? options = null)
    {
        var s = new StructureBuilder("row", Landblock, placement: placement, options: options);
        var rooms = Enumerable.Range(0, 4).Select(i => s.AddRoom($"r{i}", Box(5 * i, 0, 0, 5 * i + 5, 5, 3))).ToList();
        for (int i = 0; i + 1 < rooms.Count; i++) s.Connect(rooms[i], rooms[i + 1], Opening.Door());
        s.AddExit(rooms[0], Face.West, Opening.Door());
        return s.Build();
    }

    /// <summary>
    /// An L-turn: r0 → r1 (east), r1 → r2 (north, door off-centre), r2 → r3 (north), r3 → r4 (west), narrow doors,
    /// an exit in the west wall of r0. r3 and r4 cannot be seen from r0; r2–r4 cannot see the exit.
    /// </summary>
    public static BuiltStructure LTurn()
    {
        var s = new StructureBuilder("lturn", Landblock, firstCellPart: 0x0110, environmentId: 0x0D000101);
        var r0 = s.AddRoom("r0", Box(0, 0, 0, 5, 5, 3));
        var r1 = s.AddRoom("r1", Box(5, 0, 0, 10, 5, 3));
        var r2 = s.AddRoom("r2", Box(5, 5, 0, 10, 10, 3));
        var r3 = s.AddRoom("r3", Box(5, 10, 0, 10, 15, 3));
        var r4 = s.AddRoom("r4", Box(0, 10, 0, 5, 15, 3));
        s.Connect(r0, r1, Opening.Door(1.0f, 2.2f));
        s.Connect(r1, r2, Opening.Door(1.0f, 2.2f, offset: 0));
        s.Connect(r2, r3, Opening.Door(1.0f, 2.2f));
        s.Connect(r3, r4, Opening.Door(1.0f, 2.2f));
        s.AddExit(r0, Face.West, Opening.Door(1.2f, 2.2f));
        return s.Build();
    }

    /// <summary>
    /// Stacked rooms: lower (z 0..3) and upper (z 3..6) joined by a hatch; stairs east of the lower room climb 3 m
    /// to a landing, which leads through a corridor back west into the upper room. An exit in the lower room's west wall.
    /// </summary>
    public static BuiltStructure StackedWithStairs()
    {
        var s = new StructureBuilder("stack", Landblock, firstCellPart: 0x0120, environmentId: 0x0D000102);
        var lower = s.AddRoom("lower", Box(0, 0, 0, 6, 6, 3));
        var upper = s.AddRoom("upper", Box(0, 0, 3, 6, 6, 6));
        var stairs = s.AddStairs("stairs", Box(6, 0, 0, 12, 2, 6), Face.East, rise: 3);
        var landing = s.AddRoom("landing", Box(12, 0, 3, 14, 2, 6));
        var corridor = s.AddRoom("corridor", Box(6, 2, 3, 14, 4, 6));
        s.Connect(lower, upper, Opening.Hatch(1.2f, 1.2f, offsetX: -1.5f, offsetY: -1.5f));
        s.Connect(lower, stairs, Opening.Door(1.2f, 2.2f));
        s.Connect(stairs, landing, Opening.Door(1.2f, 2.2f));
        s.Connect(landing, corridor, Opening.Door(1.2f, 2.2f));
        s.Connect(corridor, upper, Opening.Door(1.2f, 2.2f));
        s.AddExit(lower, Face.West, Opening.Door());
        return s.Build();
    }

    /// <summary>A cottage building: vestibule (door south), main room (window west), cellar stairs down to a cellar.</summary>
    public static BuiltStructure Cottage(PortalWinding winding = PortalWinding.LikeWall, ushort firstCellPart = 0x0130)
    {
        var s = new StructureBuilder("cottage", Landblock, firstCellPart: firstCellPart, environmentId: 0x0D000103,
            placement: Placement.At(new Vector3(96, 90, 40), 30), options: new StructureOptions { PortalWinding = winding });
        var vestibule = s.AddRoom("vestibule", Box(-1.5f, 0, 0, 1.5f, 3, 3));
        var main = s.AddRoom("main", Box(-4, 3, 0, 4, 9, 3.2f));
        var stairs = s.AddStairs("stairs", Box(4, 5, -3, 9, 7, 3.2f), Face.West, rise: 3);
        var cellar = s.AddRoom("cellar", Box(9, 3, -3, 15, 9, 0));
        s.Connect(vestibule, main, Opening.Door());
        s.Connect(main, stairs, Opening.Door(1.2f, 2.2f));
        s.Connect(stairs, cellar, Opening.Door(1.2f, 2.2f));
        s.AddExit(vestibule, Face.South, Opening.Door(1.2f, 2.2f));
        s.AddExit(main, Face.West, Opening.Window(1.2f, 1.0f, sill: 1.0f));
        s.AsBuilding(new BuildingOptions(0x01000A00));
        return s.Build();
    }

    /// <summary>An n × n grid of 4 m rooms, each joined to its east and north neighbours by a door.</summary>
    public static BuiltStructure Grid(int n)
    {
        var s = new StructureBuilder("grid", Landblock, environmentId: 0x0D000104);
        var rooms = new RoomRef[n, n];
        for (int x = 0; x < n; x++)
            for (int y = 0; y < n; y++)
                rooms[x, y] = s.AddRoom($"g{x}_{y}", Box(4 * x, 4 * y, 0, 4 * x + 4, 4 * y + 4, 3));
        for (int x = 0; x < n; x++)
            for (int y = 0; y < n; y++)
            {
                if (x + 1 < n) s.Connect(rooms[x, y], rooms[x + 1, y], Opening.Door(1.0f, 2.2f));
                if (y + 1 < n) s.Connect(rooms[x, y], rooms[x, y + 1], Opening.Door(1.0f, 2.2f));
            }
        return s.Build();
    }

    /// <summary>A straight corridor of <paramref name="n"/> 4 m segments joined by full openings.</summary>
    public static BuiltStructure Corridor(int n, float x0 = 0)
    {
        var s = new StructureBuilder("corridor", Landblock, environmentId: 0x0D000105);
        RoomRef? prev = null;
        for (int i = 0; i < n; i++)
        {
            var r = s.AddRoom($"c{i}", Box(x0 + 4 * i, 0, 0, x0 + 4 * i + 4, 3, 3));
            if (prev is { } p) s.Connect(p, r, i % 2 == 0 ? Opening.Full() : Opening.Door(1.2f, 2.2f));
            prev = r;
        }
        return s.Build();
    }

    public static IEnumerable<BuiltStructure> All() => [Row(), LTurn(), StackedWithStairs(), Cottage()];
}
