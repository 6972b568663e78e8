using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Samples;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// One test over every record type Lintel reads: what is written parses back to an equal object, field by field — the
/// check byte stability alone cannot make (a writer that drops a field writes and re-reads the same wrong bytes).
/// </summary>
public class RecordEqualityTests
{
    /// <summary>Records of every typed kind, with random contents from several seeds, and the dat kind they live in.</summary>
    public static IEnumerable<(DatKind Kind, IDatRecord Record)> EveryType()
    {
        for (int seed = 1; seed <= 12; seed++)
        {
            foreach (var r in SampleRecords.PortalSamples(new Random(seed))) yield return (DatKind.Portal, r);
            foreach (var r in SampleRecords.CellSamples(new Random(100 + seed))) yield return (DatKind.Cell, r);
            yield return (DatKind.Portal, new SurfaceTexture { Id = 0x15000000u + (uint)seed, RenderSurfaceIds = [0x06000001, 0x06000000u + (uint)seed] });
        }
    }

    [Fact]
    public void EveryTypedRecordParsesBackToAnEqualObject()
    {
        var covered = new HashSet<DatRecordType>();
        foreach (var (kind, record) in EveryType())
        {
            var type = DatRecordTypes.Classify(kind, record.Id);
            var bytes = DatRecord.ToBytes(record);
            var parsed = DatRecordTypes.Parse(type, bytes, record.Id)!;
            RoundTrip.AssertSameContents(record, parsed);
            Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(DatRecord.ToBytes(parsed)));
            covered.Add(type);
        }
        var typed = Enum.GetValues<DatRecordType>().Where(DatRecordTypes.IsTyped).ToHashSet();
        Assert.Subset(covered, typed);
        Assert.Superset(typed, covered);
    }

    [Fact]
    public void TheComparisonCatchesTheFieldsAWriterCouldDrop()
    {
        // The two drops the issue names: a portal's OtherPortalId written as 0, a Setup light's falloff written as 0.
        var cell = SampleRecords.EnvCell(0xA9B40100, new Random(1));
        var parsed = DatRecord.Parse<Lintel.Dat.Records.EnvCell>(DatRecord.ToBytes(cell), cell.Id);
        parsed.Portals[0].OtherPortalId = (ushort)(parsed.Portals[0].OtherPortalId + 1);
        Assert.ThrowsAny<Xunit.Sdk.XunitException>(() => RoundTrip.AssertSameContents(cell, parsed));

        var setup = SampleRecords.Person(0x02000001);
        setup.Lights.Add(new SetupLight { Key = 1, Falloff = 4.5f, Intensity = 1 });
        var back = DatRecord.Parse<Setup>(DatRecord.ToBytes(setup), setup.Id);
        RoundTrip.AssertSameContents(setup, back);
        back.Lights[0].Falloff = 0;
        Assert.ThrowsAny<Xunit.Sdk.XunitException>(() => RoundTrip.AssertSameContents(setup, back));
    }
}
