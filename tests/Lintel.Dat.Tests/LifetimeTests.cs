using Lintel.Dat.Container;
using Lintel.Dat.Records;
using Xunit;

namespace Lintel.Dat.Tests;

/// <summary>
/// Issue 24, item 3: a DatFile or DatEditor used after it is disposed throws ObjectDisposedException, never an access
/// violation (which no catch can stop: it ends the process), also when another thread disposes it mid-read.
/// </summary>
public class LifetimeTests
{
    private static string WriteDat(TempDir dir)
    {
        var path = dir.File("life.dat");
        using var ed = DatEditor.Create(path, DatKind.Portal, 256);
        for (uint i = 1; i <= 400; i++) ed.Put(0x7F000000 + i, new byte[i % 7 == 0 ? 900 : 100]); // single- and multi-block chains
        ed.Put(new Palette { Id = 0x04000001, Colors = [new ColorArgb(0xFF000000)] });
        ed.Commit();
        return path;
    }

    public static TheoryData<string> Members => new(
        "TryGetEntry", "Contains", "GetEntry", "Entries", "Count", "ReadBytes(id)", "ReadBytes(entry)", "ReadRecord", "ParseRecord",
        "GetPayloadLength", "ReadPayload", "ReadPayload(reader)", "DatRecordTypes.Read", "TryGetContiguousPayload", "RawSpan", "PayloadToFileOffset", "InContext", "Verify");

    [Theory]
    [MemberData(nameof(Members))]
    public void EveryMemberOfADisposedDatFileThrowsObjectDisposed(string member)
    {
        using var dir = new TempDir();
        var dat = DatFile.Open(WriteDat(dir));
        var entry = dat.GetEntry(0x7F000007);
        var palette = dat.GetEntry(0x04000001);
        dat.Dispose();
        dat.Dispose(); // twice is fine
        var buffer = new byte[1000];
        Action call = member switch
        {
            "TryGetEntry" => () => dat.TryGetEntry(0x7F000123, out _),
            "Contains" => () => dat.Contains(0x7F000001),
            "GetEntry" => () => dat.GetEntry(0x7F000001),
            "Entries" => () => dat.Entries().ToList(),
            "Count" => () => _ = dat.Count,
            "ReadBytes(id)" => () => dat.ReadBytes(0x7F000001),
            "ReadBytes(entry)" => () => dat.ReadBytes(entry),
            "ReadRecord" => () => dat.ReadRecord<Palette>(0x04000001),
            "ParseRecord" => () => dat.ParseRecord<Palette>(palette),
            "GetPayloadLength" => () => dat.GetPayloadLength(entry),
            "ReadPayload" => () => dat.ReadPayload(entry, buffer),
            "ReadPayload(reader)" => () => dat.ReadPayload(entry, 0, static (payload, _, in _) => payload.Length),
            "DatRecordTypes.Read" => () => DatRecordTypes.Read(dat, palette),
            "TryGetContiguousPayload" => () => dat.TryGetContiguousPayload(palette, out _),
            "RawSpan" => () => dat.RawSpan(0, 4),
            "PayloadToFileOffset" => () => dat.PayloadToFileOffset(entry, 500),
            "InContext" => () => dat.InContext(new DatFormatException("x", null, payloadOffset: 3), entry),
            "Verify" => () => DatVerifier.Verify(dat),
            _ => throw new ArgumentException(member),
        };
        Assert.Throws<ObjectDisposedException>(call);
    }

    [Fact]
    public void DisposingWhileOtherThreadsReadGivesThemObjectDisposedNeverAnAccessViolation()
    {
        using var dir = new TempDir();
        var path = WriteDat(dir);
        for (int round = 0; round < 20; round++)
        {
            var dat = DatFile.Open(path);
            int reads = 0, disposedSeen = 0;
            using var started = new CountdownEvent(4);
            var readers = Enumerable.Range(0, 4).Select(t => new Thread(() =>
            {
                started.Signal();
                var rng = new Random(round * 10 + t);
                var buffer = new byte[1000];
                try
                {
                    while (true)
                    {
                        uint id = 0x7F000001 + (uint)rng.Next(400);
                        var e = dat.GetEntry(id);
                        dat.ReadPayload(e, buffer);
                        foreach (var _ in dat.Entries(0x7F000100, 0x7F000110)) { }
                        Interlocked.Increment(ref reads);
                    }
                }
                catch (ObjectDisposedException)
                {
                    Interlocked.Increment(ref disposedSeen);
                }
            })).ToArray();
            foreach (var r in readers) r.Start();
            started.Wait();
            Thread.Sleep(round % 3); // dispose at different moments of the readers' work
            dat.Dispose();
            foreach (var r in readers) Assert.True(r.Join(TimeSpan.FromSeconds(60)), "every reader stopped");
            Assert.Equal(4, disposedSeen);
        }
    }

    [Fact]
    public void ADisposedEditorThrowsObjectDisposed()
    {
        using var dir = new TempDir();
        var editor = DatEditor.Open(WriteDat(dir));
        editor.Dispose();
        Assert.Throws<ObjectDisposedException>(() => editor.Put(1, [1]));
        Assert.Throws<ObjectDisposedException>(() => editor.Delete(0x7F000001));
        Assert.Throws<ObjectDisposedException>(() => editor.Contains(0x7F000001));
        Assert.Throws<ObjectDisposedException>(() => editor.ReadBytes(0x7F000001));
        Assert.Throws<ObjectDisposedException>(() => editor.Ids().ToList());
        Assert.Throws<ObjectDisposedException>(editor.Commit);
    }

    [Fact]
    public void AnEnumerationUnderWayWhenTheFileIsDisposedThrowsObjectDisposed()
    {
        using var dir = new TempDir();
        var dat = DatFile.Open(WriteDat(dir));
        using var e = dat.Entries().GetEnumerator();
        Assert.True(e.MoveNext());
        dat.Dispose();
        Assert.Throws<ObjectDisposedException>(() =>
        {
            while (e.MoveNext()) { }
        });
    }
}
