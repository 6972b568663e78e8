using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Samples;

namespace Lintel.Benchmarks;

/// <summary>Deterministic dats of realistic record mixes, written through the real writer, for benchmarks.</summary>
internal static class SyntheticDats
{
    /// <summary>A portal dat: GfxObjs with physics and drawing BSPs, Environments, Setups, Surfaces and Palettes.</summary>
    public static string WritePortal(string path, int count)
    {
        using var ed = DatEditor.Create(path, DatKind.Portal, 1024, overwrite: true);
        ed.FixedDate = 1_700_000_000;
        var rng = new Random(1234);
        for (int i = 0; i < count; i++)
        {
            IDatRecord record = (i % 10) switch
            {
                < 5 => SampleRecords.GfxObj(0x01000000u + (uint)i, rng),
                5 or 6 => SampleRecords.Environment(0x0D000000u + (uint)i, rng),
                7 => SampleRecords.Person(0x02000000u + (uint)i),
                8 => new Surface { Id = 0x08000000u + (uint)i, TypeFlags = 2, OrigTextureId = 0x05000001 },
                _ => SampleRecords.Palette(0x04000000u + (uint)i),
            };
            ed.Put(record);
        }
        ed.Put(DatIteration.Complete(1));
        ed.Commit();
        return path;
    }
}
