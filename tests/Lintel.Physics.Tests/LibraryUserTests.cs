using System.Numerics;
using Lintel.World;
using Xunit;
using Setup = Lintel.Dat.Records.Setup;

namespace Lintel.Physics.Tests;

/// <summary>
/// What a library user trips on first (issue 26, item 4): making the human from the wrong record, and telling a
/// crossing from a placement in <see cref="PhysicsBody.CellChanged"/>.
/// </summary>
public sealed class LibraryUserTests(SampleWorldFixture w) : IClassFixture<SampleWorldFixture>
{
    [Fact]
    public void ReadingARecordThatIsNotASetupAsOneNamesWhatItIs()
    {
        var gfx = w.Source.Portal.Entries(0x01000000, 0x01FFFFFF).First().Id;
        var e = Assert.Throws<ArgumentException>(() => BodyShape.FromSetup(w.Source.Portal.ReadRecord<Setup>(gfx)));
        Assert.Contains($"0x{gfx:X8} is a GfxObj record, not a Setup", e.Message);
        Assert.Contains("client_portal.dat", e.Message);
        Assert.Throws<Lintel.Dat.Container.DatEntryNotFoundException>(() => w.Source.Portal.ReadRecord<Setup>(0x0200FFFF));
        Assert.Equal(0x02000001u, BodyShape.FromSetup(w.Source.Portal.ReadRecord<Setup>(0x02000001)).SetupId);
    }

    [Fact]
    public void PlacementCrossingTeleportAndRestoreEachSayWhyTheCellChanged()
    {
        var body = new PhysicsBody(w.Graph, w.Shape);
        var changes = new List<CellChangedEventArgs>();
        body.CellChanged += (_, e) => changes.Add(e);

        var door = w.Manifest.GetPlace("street.cottage-door");
        body.Place(door.Position);
        var placed = Assert.Single(changes);
        Assert.Equal((CellId.None, door.CellId, CellChangeReason.Placement), (placed.OldCell, placed.NewCell, placed.Reason));
        Assert.Equal($"0x00000000 → {door.CellId} (placement)", placed.ToString());
        var atDoor = body.Capture();

        for (int tick = 0; tick < 60; tick++) body.Tick(1.0 / 30, new Vector3(0, 2.5f, 0)); // north through the door
        Assert.True(changes.Count > 1, "the walk crossed no cell");
        Assert.All(changes.Skip(1), c => Assert.Equal(CellChangeReason.Crossing, c.Reason));
        Assert.Contains(changes, c => c.NewCell == w.Manifest.GetPlace("cottage.vestibule").CellId);

        int before = changes.Count;
        var street = w.Manifest.GetPlace("street.middle");
        body.Place(street.Position); // a teleport out of the cottage
        var teleport = Assert.Single(changes.Skip(before));
        Assert.Equal((CellChangeReason.Placement, street.CellId), (teleport.Reason, teleport.NewCell));

        body.Restore(atDoor);
        Assert.Equal((CellChangeReason.Restore, door.CellId), (changes[^1].Reason, changes[^1].NewCell));
    }
}
