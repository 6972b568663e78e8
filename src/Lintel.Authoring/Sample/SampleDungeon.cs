using System.Numerics;
using static Lintel.Authoring.Sample.SampleManifest;
using static Lintel.Authoring.Sample.SampleTown;

namespace Lintel.Authoring.Sample;

/// <summary>
/// The sample dungeon 0x01F0 (flat zero terrain, no buildings, nothing seen outside), authored directly in
/// landblock space. Level A (floor z 0): the entrance hall, a shrine, a corridor of four segments (full
/// openings) to a crossing, a crypt, a corridor north and east to the upper room. A ramp falls 3.5 m east from
/// the crossing to level B (floor z −3.5): the ramp foot, a cistern, the lower room directly under the upper one
/// (a 3 × 3 m pit in the upper floor opens into it: the ledge), and a 1,056 m corridor of 22 segments east to the
/// far wing around x ≈ 1,136 — far outside the block's 192 m square.
/// </summary>
internal static class SampleDungeon
{
    public const int FarSegments = 22;
    public const float FarSegmentLength = 48;
    public const float LevelB = -3.5f;

    public static BuiltStructure Build(SampleManifest m)
    {
        var s = new StructureBuilder("dungeon", SampleIds.Dungeon, 0x0100, SampleIds.DungeonEnvironment, null,
            new StructureOptions { Surfaces = SampleAssets.Dungeon });
        const float b = LevelB;
        var entrance = s.AddRoom("entrance", Box(10, 10, 0, 22, 22, 5));
        var shrine = s.AddRoom("shrine", Box(0, 12, 0, 10, 20, 3.5f));
        s.Connect(entrance, shrine, Opening.Door(1.6f, 2.6f));
        var prev = entrance;
        for (int i = 0; i < 4; i++)
        {
            var seg = s.AddRoom($"hall-{i}", Box(22 + 5 * i, 14, 0, 27 + 5 * i, 18, 3));
            s.Connect(prev, seg, Opening.Full());
            prev = seg;
        }
        var crossing = s.AddRoom("crossing", Box(42, 12, 0, 50, 20, 4));
        s.Connect(prev, crossing, Opening.Full());
        var crypt = s.AddRoom("crypt", Box(42, 2, 0, 50, 12, 3));
        s.Connect(crossing, crypt, Opening.Door(1.4f, 2.4f));
        s.AddStatic(crypt, SampleIds.Pillar, new Vector3(44, 6, 0));
        s.AddStatic(crypt, SampleIds.Pillar, new Vector3(48, 6, 0), yawDegrees: 30);
        var ramp = s.AddRamp("ramp", Box(50, 14, b, 58, 18, 3), Face.West, rise: -b);
        s.Connect(crossing, ramp, Opening.Full());
        var north = s.AddRoom("north-0", Box(44, 20, 0, 48, 24, 3));
        var corner = s.AddRoom("corner", Box(44, 24, 0, 48, 28, 3));
        var east0 = s.AddRoom("east-0", Box(48, 24, 0, 53, 28, 3));
        var east1 = s.AddRoom("east-1", Box(53, 24, 0, 58, 28, 3));
        var upper = s.AddRoom("upper", Box(58, 20, 0, 70, 32, 4));
        s.Connect(crossing, north, Opening.Full());
        s.Connect(north, corner, Opening.Full());
        s.Connect(corner, east0, Opening.Full());
        s.Connect(east0, east1, Opening.Full());
        s.Connect(east1, upper, Opening.Full());

        var foot = s.AddRoom("ramp-foot", Box(58, 12, b, 66, 20, 0));
        s.Connect(ramp, foot, Opening.Full());
        var cistern = s.AddRoom("cistern", Box(58, 2, b, 66, 12, 0));
        s.Connect(foot, cistern, Opening.Door(1.4f, 2.4f));
        var lower = s.AddRoom("lower", Box(58, 20, b, 70, 32, 0));
        s.Connect(foot, lower, Opening.Door(2.0f, 2.5f));
        s.Connect(lower, upper, Opening.Hatch(3, 3));

        prev = lower;
        for (int i = 0; i < FarSegments; i++)
        {
            float x0 = 70 + FarSegmentLength * i;
            var seg = s.AddRoom($"far-{i}", Box(x0, 24, b, x0 + FarSegmentLength, 28, b + 3));
            s.Connect(prev, seg, Opening.Full());
            prev = seg;
        }
        float fx = 70 + FarSegmentLength * FarSegments;
        var farHall = s.AddRoom("far-hall", Box(fx, 16, b, fx + 20, 36, b + 5));
        s.Connect(prev, farHall, Opening.Full());
        var farNorth = s.AddRoom("far-north", Box(fx + 4, 36, b, fx + 16, 46, b + 3.5f));
        var farSouth = s.AddRoom("far-south", Box(fx + 4, 6, b, fx + 16, 16, b + 3.5f));
        var farEast = s.AddRoom("far-east", Box(fx + 20, 20, b, fx + 30, 32, b + 3.5f));
        s.Connect(farHall, farNorth, Opening.Door(1.4f, 2.4f));
        s.Connect(farHall, farSouth, Opening.Door(1.4f, 2.4f));
        s.Connect(farHall, farEast, Opening.Door(1.4f, 2.4f));
        var built = s.Build();

        // The ramp: x 50..58, y 14..18, from z 0 at x = 50 down to z −3.5 at x = 58 (23.6°).
        const float run = 8, rise = 3.5f, inset = 0.6f;
        float lift = SlopeLift(rise, run);
        m.PlaceOnFloor("dungeon.entrance", built.CellId("entrance"), new Vector3(13, 16, 0), "the dungeon's entrance hall (x 10..22, y 10..22, floor z 0); the corridor leaves east through its east wall (y 14..18), the shrine is west");
        m.PlaceOnFloor("dungeon.crossing", built.CellId("crossing"), new Vector3(46, 16, 0), "the crossing at the end of the entrance corridor: crypt south, corridor north to the upper room, the ramp east");
        m.PlaceOnFloor("dungeon.crypt", built.CellId("crypt"), new Vector3(44.2f, 9.5f, 0),
            "in the crypt (x 42..50, y 2..12, floor z 0), 3.5 m north of a 0.6 m stone pillar standing at (44, 6); a second one, turned 30°, stands at (48, 6); the door to the crossing is north");
        m.Place("dungeon.ramp-top", built.CellId("ramp"), new Vector3(50 + inset, 16, -rise * inset / run + lift),
            $"on the ramp 0.6 m below its top: it falls east from the crossing (z 0 at x 50) to the ramp foot (z {F(b)} at x 58), y 14..18, slope 3.5/8 (23.6°); foot where the foot sphere rests");
        m.Place("dungeon.ramp-bottom", built.CellId("ramp"), new Vector3(58 - inset, 16, b + rise * inset / run + lift), "on the ramp 0.6 m above its foot; walk west to climb it");
        m.PlaceOnFloor("dungeon.upper-room", built.CellId("upper"), new Vector3(60, 22, 0), "the upper room (x 58..70, y 20..32, floor z 0), directly above the lower room; a 3 × 3 m pit in its floor (x 62.5..65.5, y 24.5..27.5) drops into it");
        m.PlaceOnFloor("dungeon.lower-room", built.CellId("lower"), new Vector3(60, 22, b), $"the lower room (x 58..70, y 20..32, floor z {F(b)}), directly under the upper room at the same x, y; the far corridor leaves east (y 24..28)");
        m.PlaceOnFloor("ledge.top", built.CellId("upper"), new Vector3(61.8f, 26, 0), "in the upper room 0.7 m west of the pit's west edge (x 62.5); walk east (yaw 90) to drop 3.5 m through it into the lower room");
        m.PlaceOnFloor("ledge.bottom", built.CellId("lower"), new Vector3(64, 26, b), $"the lower room's floor (z {F(b)}) under the middle of the pit");
        m.PlaceOnFloor("dungeon.far-wing", built.CellId("far-hall"), new Vector3(fx + 10, 26, b), $"the far wing's hall (x {F(fx)}..{F(fx + 20)}, floor z {F(b)}), {F(fx - 192)} m east of the block's square, reached from the lower room through {FarSegments} corridor segments of {F(FarSegmentLength)} m");
        m.View("dungeon-hall", built.CellId("entrance"), new Vector3(11.5f, 16, 0), 90, 0, "in the entrance hall looking east down the corridor to the crossing and the ramp");
        return built;
    }
}
