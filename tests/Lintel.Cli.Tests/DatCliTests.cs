using System.Buffers.Binary;
using System.Diagnostics;
using System.Numerics;
using System.Text.Json;
using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Lintel.Dat.Tests;
using Xunit;

namespace Lintel.Cli.Tests;

public class DatCliTests
{
    internal static (int Code, string Out, string Err) Run(params string[] args)
    {
        var o = new StringWriter();
        var e = new StringWriter();
        int code = LintelCli.Run(args, o, e);
        return (code, o.ToString(), e.ToString());
    }

    private static string Demo(TempDir dir)
    {
        SmallDats.Write(dir.Path);
        return dir.Path;
    }

    [Fact]
    public void InfoListShowAndVerifyDescribeTheDat()
    {
        using var dir = new TempDir();
        Demo(dir);
        var portal = dir.File("client_portal.dat");
        var info = Run("dat", "info", portal, "--json");
        Assert.Equal(0, info.Code);
        using (var doc = JsonDocument.Parse(info.Out))
        {
            Assert.Equal("Portal", doc.RootElement.GetProperty("kind").GetString());
            Assert.Equal(1024, doc.RootElement.GetProperty("blockSize").GetInt32());
            Assert.Equal(5, doc.RootElement.GetProperty("entries").GetInt32());
            Assert.Equal(1, doc.RootElement.GetProperty("iteration").GetInt32());
        }
        var ls = Run("dat", "ls", portal, "--type", "RenderSurface");
        Assert.Equal(0, ls.Code);
        Assert.Contains("0x06000001", ls.Out);
        Assert.DoesNotContain("0x08000001", ls.Out);
        var range = Run("dat", "ls", portal, "--range", "0x05000000-0x06FFFFFF", "--json");
        using (var doc = JsonDocument.Parse(range.Out))
            Assert.Equal(["0x05000001", "0x06000001"], doc.RootElement.EnumerateArray().Select(x => x.GetProperty("id").GetString()));
        var prefix = Run("dat", "ls", portal, "--type", "0x04");
        Assert.Contains("0x04000001", prefix.Out);
        var show = Run("dat", "show", portal, "100663297"); // 0x06000001 in decimal
        Assert.Equal(0, show.Code);
        using (var doc = JsonDocument.Parse(show.Out))
        {
            Assert.Equal("RenderSurface", doc.RootElement.GetProperty("type").GetString());
            Assert.Equal(16, doc.RootElement.GetProperty("record").GetProperty("width").GetInt32());
        }
        var verify = Run("dat", "verify", dir.File("client_cell_1.dat"), "--json");
        Assert.Equal(0, verify.Code);
        using (var doc = JsonDocument.Parse(verify.Out)) Assert.True(doc.RootElement.GetProperty("clean").GetBoolean());
    }

    /// <summary>A polygon's vertex ids and UV indices print as numbers (a byte run as base64 would be unreadable in a dump).</summary>
    [Fact]
    public void ShowPrintsAPolygonsIndexListsAsNumbers()
    {
        using var dir = new TempDir();
        var path = dir.File("client_portal.dat");
        using (var portal = DatEditor.Create(path, DatKind.Portal, 1024, overwrite: true))
        {
            var polygon = new Polygon { Id = 7, SidesType = Polygon.SidesClockwise, VertexIds = [0, 1, 2], PosUVIndices = [0, 2, 1], NegUVIndices = [1, 1, 0] };
            var vertices = new VertexArray { Vertices = [.. new[] { Vector3.Zero, Vector3.UnitX, Vector3.UnitY }.Select((v, i) => new SWVertex { Id = (ushort)i, Position = v, UVs = [Vector2.Zero, Vector2.One, Vector2.UnitX] })] };
            portal.Put(new GfxObj { Id = 0x01000001, Flags = GfxObj.FlagHasDrawing, Surfaces = [0x08000001], Vertices = vertices, Polygons = [polygon], DrawingBsp = new BspNode { PolygonIds = [7] } });
            portal.Commit();
        }
        var show = Run("dat", "show", path, "0x01000001");
        Assert.True(show.Code == 0, show.Err);
        using var doc = JsonDocument.Parse(show.Out);
        var p = doc.RootElement.GetProperty("record").GetProperty("polygons")[0];
        Assert.Equal([0, 1, 2], p.GetProperty("vertexIds").EnumerateArray().Select(x => x.GetInt32()));
        Assert.Equal([0, 2, 1], p.GetProperty("posUVIndices").EnumerateArray().Select(x => x.GetInt32()));
        Assert.Equal([1, 1, 0], p.GetProperty("negUVIndices").EnumerateArray().Select(x => x.GetInt32()));
    }

    [Fact]
    public void TextureCommandWritesAPng()
    {
        using var dir = new TempDir();
        Demo(dir);
        var outPng = dir.File("t.png");
        var (code, output, err) = Run("dat", "texture", dir.File("client_portal.dat"), "0x06000001", "--out", outPng);
        Assert.True(code == 0, err);
        Assert.Contains("16×16", output);
        Assert.True(new FileInfo(outPng).Length > 50);
    }

    [Theory]
    [InlineData("dat", "show", "{portal}", "0xZZ")]
    [InlineData("dat", "show", "{portal}", "0x12345678")]
    [InlineData("dat", "ls", "{portal}", "--range", "9-1")]
    [InlineData("dat", "ls", "{portal}", "--type", "Banana")]
    [InlineData("dat", "info", "{dir}/missing.dat")]
    [InlineData("dat", "texture", "{portal}", "0x04000001", "--out", "{dir}/x.png")]
    [InlineData("dat", "frobnicate")]
    public void BadArgumentsGiveOneLineAndANonZeroExit(params string[] template)
    {
        using var dir = new TempDir();
        Demo(dir);
        var args = template.Select(a => a.Replace("{portal}", dir.File("client_portal.dat")).Replace("{dir}", dir.Path)).ToArray();
        var (code, _, err) = Run(args);
        Assert.NotEqual(0, code);
        Assert.StartsWith("lintel: ", err);
        Assert.DoesNotContain("   at ", err); // no stack trace
    }

    [Fact]
    public void VerifyNamesTheBadIdAndOffsetOfACorruptedCopy()
    {
        using var dir = new TempDir();
        Demo(dir);
        var good = dir.File("client_portal.dat");
        var bad = dir.File("bad.dat");
        var bytes = File.ReadAllBytes(good);
        uint offset;
        using (var dat = DatFile.Open(good)) offset = dat.GetEntry(0x06000001).Offset;
        // Claim a 0x7FFFFFFF-byte pixel payload in the RenderSurface (length field at payload byte 20).
        BinaryPrimitives.WriteInt32LittleEndian(bytes.AsSpan((int)offset + 4 + 20), 0x7FFFFFFF);
        File.WriteAllBytes(bad, bytes);
        var (code, output, _) = Run("dat", "verify", bad, "--json"); // how fast: bench/ToolBenchmarks.VerifyCorruptedDat
        Assert.Equal(LintelCli.Failure, code);
        using var doc = JsonDocument.Parse(output);
        Assert.False(doc.RootElement.GetProperty("clean").GetBoolean());
        var problem = doc.RootElement.GetProperty("problems")[0];
        Assert.Equal("0x06000001", problem.GetProperty("id").GetString());
        Assert.Equal(offset + 4 + 20, problem.GetProperty("fileOffset").GetInt64());
        var text = Run("dat", "verify", bad);
        Assert.Contains("0x06000001", text.Out);
        Assert.Equal(LintelCli.Failure, text.Code);
    }

    [Fact]
    public void PutAndRmEditADat()
    {
        using var dir = new TempDir();
        Demo(dir);
        var portal = dir.File("client_portal.dat");
        var payload = dir.File("p.bin");
        File.WriteAllBytes(payload, [1, 2, 3]);
        Assert.Equal(0, Run("dat", "put", portal, "0x0A000001", "--from", payload).Code);
        using (var dat = DatFile.Open(portal)) Assert.Equal(new byte[] { 1, 2, 3 }, dat.ReadBytes(0x0A000001));
        Assert.Equal(0, Run("dat", "rm", portal, "0x0A000001").Code);
        Assert.NotEqual(0, Run("dat", "rm", portal, "0x0A000001").Code);
        using (var dat = DatFile.Open(portal)) Assert.False(dat.Contains(0x0A000001));
    }

    /// <summary>Kills a real `lintel dat put` process part-way through rewriting a large dat; the dat must stay readable.</summary>
    [LongFact]
    public void KillingTheWriterMidWayNeverDamagesTheDat()
    {
        using var dir = new TempDir();
        var path = dir.File("big.dat");
        using (var ed = DatEditor.Create(path, DatKind.Portal, 1024))
        {
            var blob = new byte[6000];
            for (uint i = 1; i <= 8000; i++)
            {
                BinaryPrimitives.WriteUInt32LittleEndian(blob, i);
                ed.Put(i, blob);
            }
            ed.Commit();
        }
        var payload = dir.File("new.bin");
        File.WriteAllBytes(payload, new byte[] { 42, 42, 42 });
        int killedMidWay = 0;
        foreach (int delayMs in new[] { 150, 300, 450, 600, 900 })
        {
            var psi = LintelProcess.StartInfo("dat", "put", path, "0x00001000", "--from", payload);
            using var proc = Process.Start(psi)!;
            Thread.Sleep(delayMs);
            if (!proc.HasExited)
            {
                proc.Kill(entireProcessTree: true);
                killedMidWay++;
            }
            proc.WaitForExit();
            using var dat = DatFile.Open(path);
            Assert.True(DatVerifier.Verify(dat).IsClean);
            Assert.Equal(8000, dat.Count);
            Assert.Equal(7u, BinaryPrimitives.ReadUInt32LittleEndian(dat.ReadBytes(7)));
        }
        Assert.True(killedMidWay > 0, "the writer finished before every kill; the test proved nothing");
    }
}
