using System.Diagnostics;
using System.Text.Json;
using Lintel.Render;
using Lintel.World;
using Xunit;

namespace Lintel.Conformance.Tests;

/// <summary>glTF export of the sample world: valid by the Khronos validator, one node per cell with the cell graph in its extras.</summary>
public class GltfExportTests : IClassFixture<SampleWorldFixture>
{
    private readonly SampleWorldFixture _w;

    public GltfExportTests(SampleWorldFixture w) => _w = w;

    private byte[] Export(GltfScope scope)
    {
        using var m = new MemoryStream();
        GltfExporter.Write(_w.Graph, _w.Assets, scope, m);
        return m.ToArray();
    }

    private static JsonElement Json(byte[] glb)
    {
        Assert.Equal(0x46546C67u, BitConverter.ToUInt32(glb, 0)); // "glTF"
        Assert.Equal(2u, BitConverter.ToUInt32(glb, 4));
        Assert.Equal((uint)glb.Length, BitConverter.ToUInt32(glb, 8));
        int length = (int)BitConverter.ToUInt32(glb, 12);
        Assert.Equal(0x4E4F534Au, BitConverter.ToUInt32(glb, 16));
        return JsonDocument.Parse(glb.AsMemory(20, length)).RootElement;
    }

    [Fact]
    public void ALandblockHasOneNodePerCellCarryingItsPortalsStabListAndSeenOutside()
    {
        var json = Json(Export(new GltfScope.WholeLandblock(0xA9B4)));
        var block = _w.Graph.GetLandblock(0xA9B4)!;
        var cells = json.GetProperty("nodes").EnumerateArray()
            .Where(n => n.TryGetProperty("extras", out var e) && e.TryGetProperty("cell", out var c) && c.ValueKind == JsonValueKind.String && n.GetProperty("name").GetString()!.StartsWith("cell ", StringComparison.Ordinal))
            .ToDictionary(n => n.GetProperty("extras").GetProperty("cell").GetString()!);
        Assert.Equal(block.EnvCells.Count, cells.Count);
        foreach (var cell in block.EnvCells)
        {
            var extras = cells[cell.Id.ToString()].GetProperty("extras");
            Assert.Equal(cell.SeenOutside, extras.GetProperty("seenOutside").GetBoolean());
            Assert.Equal(cell.StabList.Select(s => s.ToString()), extras.GetProperty("stabList").EnumerateArray().Select(s => s.GetString()));
            var portals = extras.GetProperty("portals").EnumerateArray().ToList();
            Assert.Equal(cell.Portals.Count, portals.Count);
            for (int i = 0; i < portals.Count; i++)
            {
                Assert.Equal(cell.Portals[i].ExitsToOutside, portals[i].GetProperty("exit").GetBoolean());
                if (!cell.Portals[i].ExitsToOutside) Assert.Equal(cell.Portals[i].OtherCell.ToString(), portals[i].GetProperty("other").GetString());
                Assert.Equal(cell.Portals[i].PortalSide, portals[i].GetProperty("portalSide").GetBoolean());
            }
            Assert.True(cells[cell.Id.ToString()].TryGetProperty("mesh", out _), $"cell {cell.Id} has its mesh");
        }
        Assert.True(json.GetProperty("images").GetArrayLength() > 0, "textures are embedded");
        Assert.Equal(block.Buildings.Count, json.GetProperty("nodes").EnumerateArray().Count(n => n.TryGetProperty("extras", out var e) && e.TryGetProperty("building", out _)));
    }

    /// <summary>
    /// The town's export carries its outdoor statics and its scenery (once missing), one node per part, each an
    /// instance of one mesh per GfxObj written once; and a dungeon's landblock has no terrain plane at z = 0 (once a
    /// grey one filled its pit and fought its floors).
    /// </summary>
    [Fact]
    public void StaticsAndSceneryAreInstancesOfSharedMeshesAndADungeonHasNoGroundPlane()
    {
        var json = Json(Export(new GltfScope.WholeLandblock(0xA9B4)));
        var block = _w.Graph.GetLandblock(0xA9B4)!;
        Assert.NotEmpty(block.Statics);
        Assert.NotEmpty(block.Scenery);
        var nodes = json.GetProperty("nodes").EnumerateArray().ToList();
        int Expected(IEnumerable<Lintel.World.Cells.StaticObject> objects) => objects.Sum(o => _w.Assets.GetParts(o.ModelId).Count);
        var statics = nodes.Where(n => n.GetProperty("name").GetString()!.StartsWith("static ", StringComparison.Ordinal) && n.GetProperty("extras").GetProperty("cell").ValueKind == JsonValueKind.Null).ToList();
        var scenery = nodes.Where(n => n.GetProperty("name").GetString()!.StartsWith("scenery ", StringComparison.Ordinal)).ToList();
        Assert.Equal(Expected(block.Statics), statics.Count);
        Assert.Equal(Expected(block.Scenery), scenery.Count);
        Assert.True(scenery.Count > 10, $"{scenery.Count} scenery parts");
        // Instances: many scenery nodes, few meshes (one per GfxObj and surface list).
        int distinctModels = block.Scenery.SelectMany(o => _w.Assets.GetParts(o.ModelId)).Select(p => p.GfxObj.Id).Distinct().Count();
        Assert.Equal(distinctModels, scenery.Select(n => n.GetProperty("mesh").GetInt32()).Distinct().Count());
        // A scaled scenery object keeps its scale.
        var scaled = block.Scenery.First(o => o.Scale != 1);
        Assert.Contains(scenery, n => n.TryGetProperty("scale", out var sc) && Math.Abs(sc[0].GetSingle() - scaled.Scale * _w.Assets.GetParts(scaled.ModelId)[0].Scale) < 1e-4);

        var dungeon = Json(Export(new GltfScope.WholeLandblock(0x01F0)));
        Assert.DoesNotContain(dungeon.GetProperty("nodes").EnumerateArray(), n => n.GetProperty("name").GetString()!.StartsWith("terrain", StringComparison.Ordinal));
        Assert.Contains(dungeon.GetProperty("nodes").EnumerateArray(), n => n.GetProperty("name").GetString()!.StartsWith("cell ", StringComparison.Ordinal));
    }

    [Fact]
    public void ABuildingIsItsShellAndTheCellsItsDoorsLeadInto()
    {
        var json = Json(Export(new GltfScope.OneBuilding(0xA9B4, 0)));
        var names = json.GetProperty("nodes").EnumerateArray().Select(n => n.GetProperty("name").GetString()).ToList();
        Assert.Contains(names, n => n!.StartsWith("building 0", StringComparison.Ordinal));
        var door = _w.Graph.GetLandblock(0xA9B4)!.Buildings[0].Portals[0].OtherCell;
        Assert.Contains($"cell {door}", names);
    }

    [Fact]
    public void UnknownIdsAreArgumentErrors()
    {
        Assert.Throws<ArgumentException>(() => Export(new GltfScope.OneCell(new CellId(0xA9B40999))));
        Assert.Throws<ArgumentException>(() => Export(new GltfScope.WholeLandblock(0x1234)));
        Assert.Throws<ArgumentException>(() => Export(new GltfScope.OneBuilding(0xA9B4, 99)));
    }

    [Theory]
    [InlineData("landblock")]
    [InlineData("cell")]
    [InlineData("building")]
    [InlineData("dungeon")]
    public void TheKhronosValidatorFindsNoErrorsOrWarnings(string what)
    {
        GltfScope scope = what switch
        {
            "landblock" => new GltfScope.WholeLandblock(0xA9B4),
            "cell" => new GltfScope.OneCell(new CellId(0xA9B40100)),
            "building" => new GltfScope.OneBuilding(0xAAB4, 0),
            _ => new GltfScope.WholeLandblock(0x01F0),
        };
        var path = Path.Combine(Path.GetTempPath(), $"lintel-{what}-{Guid.NewGuid():N}.glb");
        File.WriteAllBytes(path, Export(scope));
        try
        {
            var report = Validator.Validate(path);
            if (report == null) return; // LINTEL_SKIP_GLTF_VALIDATOR=1
            Assert.True(report.Value.GetProperty("errors").GetInt32() == 0 && report.Value.GetProperty("warnings").GetInt32() == 0, $"validator: {report}");
        }
        finally
        {
            File.Delete(path);
        }
    }
}

/// <summary>
/// The Khronos glTF validator (npm gltf-validator) run with node. It is looked for in $LINTEL_GLTF_VALIDATOR, else in
/// .tools/gltf-validator above the test's folder (where .ci/run installs it: `npm install --prefix .tools/gltf-validator
/// gltf-validator`). Missing, it is installed there with npm the same way (once, under a lock file, since both
/// runtimes' test runs may get here at once), so a plain `dotnet test` in a fresh clone runs it; without npm the test
/// fails and says how to install it. LINTEL_SKIP_GLTF_VALIDATOR=1 skips the check.
/// </summary>
internal static class Validator
{
    public static JsonElement? Validate(string glb)
    {
        if (Environment.GetEnvironmentVariable("LINTEL_SKIP_GLTF_VALIDATOR") == "1") return null;
        var dir = Environment.GetEnvironmentVariable("LINTEL_GLTF_VALIDATOR") is { Length: > 0 } d ? d : Find() ?? Install();
        var module = dir == null ? null : Path.Combine(dir, "node_modules", "gltf-validator");
        if (module == null || !Directory.Exists(module))
            throw new InvalidOperationException($"the glTF validator is not installed and npm could not install it: run `npm install --prefix .tools/gltf-validator {Package}` in the repository (.ci/run does), point LINTEL_GLTF_VALIDATOR at such a folder, or set LINTEL_SKIP_GLTF_VALIDATOR=1");
        var script = "const v = require(process.argv[1]); const b = require('fs').readFileSync(process.argv[2]);"
            + "v.validateBytes(new Uint8Array(b)).then(r => console.log(JSON.stringify({ errors: r.issues.numErrors, warnings: r.issues.numWarnings, messages: r.issues.messages })), e => { console.error(String(e)); process.exit(3); });";
        var psi = new ProcessStartInfo("node") { RedirectStandardOutput = true, RedirectStandardError = true };
        psi.ArgumentList.Add("-e");
        psi.ArgumentList.Add(script);
        psi.ArgumentList.Add(module);
        psi.ArgumentList.Add(glb);
        using var p = Process.Start(psi) ?? throw new InvalidOperationException("cannot start node");
        string output = p.StandardOutput.ReadToEnd(), error = p.StandardError.ReadToEnd();
        if (!p.WaitForExit(60_000)) p.Kill();
        Assert.True(p.ExitCode == 0, $"the validator failed: {error}");
        return JsonDocument.Parse(output).RootElement.Clone();
    }

    private const string Package = "gltf-validator@2.0.0-dev.3.10";

    /// <summary>Installs the validator into .tools/gltf-validator of the repository holding the tests (null when npm cannot).</summary>
    private static string? Install()
    {
        var root = new DirectoryInfo(AppContext.BaseDirectory);
        while (root != null && !File.Exists(Path.Combine(root.FullName, "Lintel.sln"))) root = root.Parent;
        if (root == null) return null;
        var tools = Directory.CreateDirectory(Path.Combine(root.FullName, ".tools"));
        using var lockFile = AcquireLock(Path.Combine(tools.FullName, "gltf-validator.lock"));
        var target = Path.Combine(tools.FullName, "gltf-validator");
        if (Directory.Exists(Path.Combine(target, "node_modules", "gltf-validator"))) return target; // the other run's
        var psi = new ProcessStartInfo("npm") { RedirectStandardOutput = true, RedirectStandardError = true };
        foreach (var a in new[] { "install", "--prefix", target, Package, "--no-audit", "--no-fund" }) psi.ArgumentList.Add(a);
        try
        {
            using var p = Process.Start(psi);
            if (p == null) return null;
            _ = p.StandardOutput.ReadToEndAsync(); // drained so npm never blocks on a full pipe
            _ = p.StandardError.ReadToEndAsync();
            if (!p.WaitForExit(300_000))
            {
                p.Kill(entireProcessTree: true);
                return null;
            }
            return p.ExitCode == 0 ? target : null;
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return null; // no npm
        }
    }

    private static FileStream AcquireLock(string path)
    {
        for (int attempt = 0; ; attempt++)
        {
            try
            {
                return new FileStream(path, FileMode.OpenOrCreate, FileAccess.ReadWrite, FileShare.None);
            }
            catch (IOException) when (attempt < 600)
            {
                Thread.Sleep(500); // the other runtime's run is installing
            }
        }
    }

    private static string? Find()
    {
        for (var d = new DirectoryInfo(AppContext.BaseDirectory); d != null; d = d.Parent)
        {
            var candidate = Path.Combine(d.FullName, ".tools", "gltf-validator");
            if (Directory.Exists(candidate)) return candidate;
        }
        return null;
    }
}
