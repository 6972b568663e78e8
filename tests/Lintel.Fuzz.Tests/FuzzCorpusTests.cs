using Xunit;

namespace Lintel.Fuzz.Tests;

/// <summary>
/// Replays the committed fuzz corpus (fuzz/corpus/TARGET/: the seeds and what AFL++ found, minimised) through the
/// same targets the fuzzers ran: every input must be accepted or rejected with one of Lintel's typed exceptions.
/// A crash the fuzzers found is fixed and its input stays here as the regression.
/// </summary>
public class FuzzCorpusTests
{
    public static TheoryData<string> Targets() => [.. FuzzTargets.All.Keys];

    [Theory]
    [MemberData(nameof(Targets))]
    public void EveryCorpusInputIsAcceptedOrRejectedWithATypedException(string target)
    {
        var dir = Path.Combine(AppContext.BaseDirectory, "corpus", target);
        var files = Directory.GetFiles(dir, "*", SearchOption.AllDirectories).Order().ToList();
        Assert.NotEmpty(files);
        int accepted = 0;
        var failures = new List<string>();
        foreach (var file in files)
        {
            try
            {
                if (FuzzTargets.Accepts(target, File.ReadAllBytes(file))) accepted++;
            }
            catch (Exception ex)
            {
                failures.Add($"{Path.GetFileName(file)}: {ex.GetType().Name}: {ex.Message}");
            }
        }
        Assert.True(failures.Count == 0, string.Join("\n", failures));
        Assert.True(accepted > 0, $"no {target} input of {files.Count} is accepted: the corpus no longer reaches the reader's success path");
    }

    [Fact]
    public void ATargetRejectsGarbageWithATypedException()
    {
        // The harness's own contract: an untyped exception escapes Accepts (and so crashes the fuzzer), a typed one does not.
        Assert.False(FuzzTargets.Accepts("record", [2, 0xFF, 0xFF, 0xFF, 0xFF]));
        Assert.False(FuzzTargets.Accepts("scenario", "{ not json"u8.ToArray()));
        Assert.False(FuzzTargets.Accepts("dat", new byte[100]));
    }
}
