using Lintel.Authoring.Hostile;
using Lintel.Authoring.Sample;
using Lintel.Authoring.Synthetic;
using Lintel.Samples;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Authoring.Tests;

/// <summary>
/// `world check` and `pvs --check` on every world Lintel's authoring writes, as the tests build them (issue 22 item 6:
/// the sample world failed its own pvs --check and nothing ran it): the sample world as the hosts build it and with the
/// grids the tests ask for, the hostile world, the synthetic worlds. Each must be clean: no finding, no visibility hole,
/// nothing a load leaves out.
/// </summary>
public class WorldAuditTests(ITestOutputHelper output)
{
    public static TheoryData<string> Worlds => new("sample", "sample-grid-12-corridor-40", "sample-grid-4-corridor-2", "hostile", "synthetic-30", "synthetic-300");

    [Theory]
    [MemberData(nameof(Worlds))]
    public void TheWorldIsCleanForWorldCheckAndPvsCheck(string world)
    {
        var dir = Path.Combine(Path.GetTempPath(), $"lintel-audit-{world}-{Guid.NewGuid():N}");
        try
        {
            switch (world)
            {
                case "sample": SampleWorld.Build(dir); break;
                case "sample-grid-12-corridor-40": SampleWorld.Build(dir, new SampleWorldOptions { GridSize = 12, CorridorLength = 40 }); break;
                case "sample-grid-4-corridor-2": SampleWorld.Build(dir, new SampleWorldOptions { GridSize = 4, CorridorLength = 2 }); break;
                case "hostile": HostileWorld.Build(dir); break;
                case "synthetic-30": SyntheticWorld.Write(dir, new SyntheticWorldOptions { Landblocks = 30, Seed = 3, BuildingKinds = 6, DungeonKinds = 1 }); break;
                case "synthetic-300": SyntheticWorld.Write(dir, SynthWorldFixture.Options); break;
            }
            var problems = WorldAudit.Problems(dir);
            foreach (var p in problems.Take(20)) output.WriteLine(p);
            Assert.Empty(problems);
        }
        finally
        {
            if (Directory.Exists(dir)) Directory.Delete(dir, true);
        }
    }
}
