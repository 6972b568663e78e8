using System.Text.RegularExpressions;
using Lintel.Readme.Tests.Samples;
using Lintel.Samples;
using Lintel.World;
using Xunit;

namespace Lintel.Readme.Tests;

/// <summary>The sample world, built once for the README examples.</summary>
public sealed class ReadmeWorld : IDisposable
{
    internal SampleWorldHost Host { get; } = new();

    public void Dispose() => Host.Dispose();
}

/// <summary>
/// Every package's README carries a C# example; each is a region of a file in Samples/ (so it compiles), the README's
/// block must be that region word for word, and each example runs here against the sample world.
/// </summary>
[Collection("console")]
public sealed partial class ReadmeTests : IClassFixture<ReadmeWorld>
{
    private readonly ReadmeWorld _w;

    public ReadmeTests(ReadmeWorld w) => _w = w;

    public static TheoryData<string, string> Packages => new()
    {
        { "Lintel.Dat", "DatSample.cs" },
        { "Lintel.World", "WorldSample.cs" },
        { "Lintel.Physics", "PhysicsSample.cs" },
        { "Lintel.Visibility", "VisibilitySample.cs" },
        { "Lintel.Render", "RenderSample.cs" },
        { "Lintel.Authoring", "AuthoringSample.cs" },
        { "Lintel.Scenarios", "ScenariosSample.cs" },
        { "Lintel.Tools", "ToolsSample.cs" },
    };

    [Theory]
    [MemberData(nameof(Packages))]
    public void TheReadmesExampleIsTheCompiledSample(string package, string sample)
    {
        var readme = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "readmes", package, "README.md"));
        var source = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "Samples", sample));
        var region = Region().Match(source);
        Assert.True(region.Success, $"{sample} has no README:begin/README:end region");
        var expected = Dedent(region.Groups[1].Value);
        var blocks = CodeBlock().Matches(readme).Select(m => m.Groups[1].Value.TrimEnd()).ToList();
        Assert.True(blocks.Any(b => b.EndsWith(expected, StringComparison.Ordinal)), $"{package}/README.md does not show the example of Samples/{sample}:\n{expected}");
        Assert.Contains("dotnet add package " + package, readme);
    }

    private static string Run(Action example)
    {
        var old = Console.Out;
        var o = new StringWriter();
        Console.SetOut(o);
        try
        {
            example();
        }
        finally
        {
            Console.SetOut(old);
        }
        return o.ToString();
    }

    [Fact]
    public void DatExampleListsTheVestibulesPortalsAndStabList()
    {
        var text = Run(() => DatSample.Run(_w.Host.Directory));
        Assert.Contains("0xA9B40100: environment 0x0D", text);
        Assert.Contains("portal to the outside", text);
        Assert.Contains("portal to 0xA9B40101", text);
        Assert.Contains("seen outside: True", text);
    }

    [Fact]
    public void WorldExampleReadsTheCellGraph()
    {
        var text = Run(() => WorldSample.Run(_w.Host.Directory));
        Assert.Contains("exit to the outside", text);
        Assert.Contains("portal to 0xA9B40101", text);
        Assert.Contains("is in the vestibule: True", text);
        Assert.Contains("street.cottage-door: LandCell 0xA9B4000C at <", text);
    }

    [Fact]
    public void PhysicsExampleWalksIntoTheCottage()
    {
        CellId end = default;
        var text = Run(() => end = PhysicsSample.Run(_w.Host.Directory));
        Assert.Equal(new CellId(0xA9B40101), end); // street → vestibule → main room
        Assert.Contains("0xA9B40100 → 0xA9B40101", text);
        Assert.Contains("on the ground: True", text);
    }

    [Fact]
    public void VisibilityExampleSeesTheLandscapeThroughTheDoor()
    {
        var plan = VisibilitySample.Run(_w.Host.Directory);
        Assert.True(plan.LandscapeDrawn);
        Assert.Equal(new CellId(0xA9B40100), plan.Root);
        Assert.Contains(new CellId(0xA9B40100), plan.VisibleCells);
    }

    [Fact]
    public void RenderExampleWritesAPng()
    {
        var png = Path.Combine(_w.Host.Directory, "view.png");
        var frame = RenderSample.Run(_w.Host.Directory, png);
        Assert.Equal((640, 480), (frame.Color.Width, frame.Color.Height));
        Assert.Empty(frame.Problems);
        Assert.Equal(new byte[] { 0x89, (byte)'P', (byte)'N', (byte)'G' }, File.ReadAllBytes(png)[..4]);
    }

    [Fact]
    public void AuthoringExampleWritesADat()
    {
        var path = Path.Combine(_w.Host.Directory, "shed-cells.dat");
        var text = Run(() => AuthoringSample.Run(path));
        Assert.Contains("porch 0xA9B40100, store 0xA9B40101", text);
        using var dat = Lintel.Dat.Container.DatFile.Open(path);
        Assert.True(dat.Contains(0xA9B40100) && dat.Contains(0xA9B40101));
    }

    [Fact]
    public void ScenariosExampleRunsAWalk()
    {
        const string json = """{ "startPlace": "street.cottage-door", "legs": [ { "ticks": 60, "velocity": [0, 2.5, 0] } ] }""";
        var text = Run(() => ScenariosSample.Run(_w.Host.Directory, json));
        Assert.Contains("→ 0xA9B40100", text);
        Assert.Contains("0 spurious changes", text);
    }

    /// <summary>The README's "Use it as a library" program, word for word: Library/Program.cs, this assembly's entry point.</summary>
    [Fact]
    public void TheRootReadmesLibraryExampleIsTheCompiledProgram()
    {
        var readme = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "readmes", "root", "README.md")).Replace("\r\n", "\n");
        var program = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "Library", "Program.cs")).Replace("\r\n", "\n").TrimEnd();
        var blocks = CodeBlock().Matches(readme).Select(m => m.Groups[1].Value.TrimEnd()).ToList();
        Assert.True(blocks.Contains(program), $"README.md does not show Library/Program.cs word for word:\n{program}");
        Assert.StartsWith("Program", typeof(ReadmeTests).Assembly.EntryPoint!.DeclaringType!.Name, StringComparison.Ordinal);
    }

    [Fact]
    public void TheLibraryExampleWalksThroughTheCottageDoorAndSeesOutFromTheEyesCell()
    {
        var main = typeof(ReadmeTests).Assembly.EntryPoint!;
        var text = Run(() => main.Invoke(null, [new[] { _w.Host.Directory }]));
        var lines = text.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries);
        var door = _w.Host.Manifest.GetPlace("street.cottage-door").CellId;
        Assert.Equal($"tick 0: 0x00000000 → {door} (Placement)", lines[0]);
        // Along the street into the next land cell, then through the door: vestibule, main room; each once, by the sweep.
        var crossings = lines[1..4].Select(l => l[(l.IndexOf(':') + 2)..]).ToArray();
        Assert.Equal([$"{door} → 0xA9B4000D (Crossing)", "0xA9B4000D → 0xA9B40100 (Crossing)", "0xA9B40100 → 0xA9B40101 (Crossing)"], crossings);
        Assert.StartsWith("in 0xA9B40101 at", lines[4]);
        Assert.EndsWith("on the ground: True", lines[4]);
        // PView from the eye's cell (the main room: the eye, 1.6 m above the foot, is still in it) sees the vestibule
        // and, through both doors, the landscape.
        Assert.Equal("from 0xA9B40101: cells 0xA9B40101, 0xA9B40100; landscape drawn through the door", lines[5]);
        Assert.Equal(6, lines.Length);
        // What the README says it prints is what it prints (the position line up to its numbers' formatting).
        var readme = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "readmes", "root", "README.md"));
        foreach (var line in lines.Where(l => !l.StartsWith("in ", StringComparison.Ordinal)))
            Assert.Contains(line + "\n", readme);
        Assert.Contains("\nin 0xA9B40101 at <", readme);
    }

    [Fact]
    public void ToolsExampleChecksAndCountsTheSampleWorld()
    {
        int findings = -1;
        var text = Run(() => findings = ToolsSample.Run(_w.Host.Directory));
        Assert.Equal(0, findings); // the sample world is clean
        Assert.Contains("0 findings", text);
        Assert.Matches(@"\d+ landblocks, \d+ EnvCells", text);
    }

    /// <summary>
    /// The README's project graph is the projects' references, edge for edge; and no library but the CLI references
    /// Lintel.Authoring (a viewer or a scenario runner reads a manifest through Lintel.World).
    /// </summary>
    [Fact]
    public void TheReadmesProjectGraphIsTheProjectReferences()
    {
        var actual = new SortedSet<string>(StringComparer.Ordinal);
        foreach (var project in Directory.GetFiles(Path.Combine(AppContext.BaseDirectory, "projects"), "*.csproj", SearchOption.AllDirectories))
        {
            string from = Path.GetFileNameWithoutExtension(project).Replace("Lintel.", "", StringComparison.Ordinal);
            var xml = System.Xml.Linq.XDocument.Load(project);
            foreach (var reference in xml.Descendants("ProjectReference").Where(r => r.Attribute("Include") != null)) // not an ItemDefinitionGroup's defaults
            {
                string to = Path.GetFileNameWithoutExtension(reference.Attribute("Include")!.Value.Replace('\\', '/')).Replace("Lintel.", "", StringComparison.Ordinal);
                actual.Add($"{from} --> {to}");
            }
        }
        Assert.Contains("Cli --> Authoring", actual);
        Assert.Equal(["Cli --> Authoring"], actual.Where(e => e.EndsWith("--> Authoring", StringComparison.Ordinal)));
        var readme = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "readmes", "root", "README.md")).Replace("\r\n", "\n");
        var graph = Assert.Single(MermaidBlock().Matches(readme)).Groups[1].Value;
        var drawn = new SortedSet<string>(graph.Split('\n').Select(l => l.Trim()).Where(l => l.Contains("-->", StringComparison.Ordinal)), StringComparer.Ordinal);
        Assert.Equal(actual, drawn);
    }

    [GeneratedRegex(@"```mermaid\n(.*?)```", RegexOptions.Singleline)]
    private static partial Regex MermaidBlock();

    private static string Dedent(string block)
    {
        var lines = block.Replace("\r\n", "\n").Split('\n').Where((l, i) => i > 0 || l.Trim().Length > 0).ToList();
        while (lines.Count > 0 && lines[^1].Trim().Length == 0) lines.RemoveAt(lines.Count - 1);
        int indent = lines.Where(l => l.Trim().Length > 0).Min(l => l.Length - l.TrimStart().Length);
        return string.Join("\n", lines.Select(l => l.Length >= indent ? l[indent..] : l.TrimStart())).TrimEnd();
    }


    [GeneratedRegex(@"// README:begin[^\n]*\n(.*?)\n[ \t]*// README:end", RegexOptions.Singleline)]
    private static partial Regex Region();

    [GeneratedRegex(@"```csharp\n(.*?)```", RegexOptions.Singleline)]
    private static partial Regex CodeBlock();
}
