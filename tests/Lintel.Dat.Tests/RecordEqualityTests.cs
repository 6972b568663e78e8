using Lintel.Dat.Container;
using Lintel.Dat.IO;
using Lintel.Dat.Records;
using Lintel.Samples;
using Xunit;
using Xunit.Abstractions;

namespace Lintel.Dat.Tests;

/// <summary>
/// One test over every record type Lintel reads: what is written parses back to an equal object, field by field — the
/// check byte stability alone cannot make (a writer that drops a field writes and re-reads the same wrong bytes).
/// </summary>
public class RecordEqualityTests
{
    private readonly ITestOutputHelper _out;

    public RecordEqualityTests(ITestOutputHelper output) => _out = output;

    /// <summary>Random samples per record type (LINTEL_RECORD_SAMPLES for a longer run) and the base seed (LINTEL_RECORD_SEED).</summary>
    private static int Samples => int.TryParse(Environment.GetEnvironmentVariable("LINTEL_RECORD_SAMPLES"), out int n) ? n : 60;

    private static int BaseSeed => int.TryParse(Environment.GetEnvironmentVariable("LINTEL_RECORD_SEED"), out int s) ? s : 2901;

    /// <summary>Every record type, <see cref="Samples"/> random instances each, every field set.</summary>
    private static IEnumerable<(int Seed, IDatRecord Record)> Generated()
    {
        foreach (var type in RecordGenerator.RecordTypes)
        {
            for (int i = 0; i < Samples; i++)
            {
                int seed = BaseSeed + (i * 7919) + type.Name.Length;
                yield return (seed, new RecordGenerator(seed).Record(type));
            }
        }
    }

    private static IDatRecord ParseAs(IDatRecord record, byte[] bytes)
    {
        var parse = typeof(RecordEqualityTests).GetMethod(nameof(ParseTyped), System.Reflection.BindingFlags.NonPublic | System.Reflection.BindingFlags.Static)!
            .MakeGenericMethod(record.GetType());
        try
        {
            return (IDatRecord)parse.Invoke(null, [bytes, record.Id])!;
        }
        catch (System.Reflection.TargetInvocationException e) when (e.InnerException != null)
        {
            throw e.InnerException;
        }
    }

    private static IDatRecord ParseTyped<T>(byte[] bytes, uint id)
        where T : IDatRecord<T> => DatRecord.Parse<T>(bytes, id);

    /// <summary>
    /// Write then read gives back every field, and reading then writing gives back every byte: a field a writer drops,
    /// writes as 0, or writes in another field's place, or a reader that drops or swaps one, fails here with the path
    /// of the field — whatever the field, since every one holds a random non-default value.
    /// </summary>
    [Fact]
    public void EveryFieldOfEveryRecordTypeSurvivesWriteThenRead()
    {
        _out.WriteLine($"seed {BaseSeed}, {Samples} samples per type (LINTEL_RECORD_SEED / LINTEL_RECORD_SAMPLES)");
        int n = 0;
        foreach (var (seed, record) in Generated())
        {
            // The generator is deterministic: a second copy of the same record is what was meant, untouched by the
            // write (a transfer assigns each field back as it writes it, so a writer that wrote a field wrong would
            // also change the record it wrote, and comparing with that record alone would hide it).
            var expected = new RecordGenerator(seed).Record(record.GetType());
            var bytes = DatRecord.ToBytes(record);
            if (RecordComparer.FirstDifference(expected, record) is { } changed)
                Assert.Fail($"{record.GetType().Name} (generator seed {seed}) was changed by writing it: {changed}");
            var parsed = ParseAs(record, bytes);
            if (RecordComparer.FirstDifference(expected, parsed) is { } difference)
                Assert.Fail($"{record.GetType().Name} (generator seed {seed}) differs after write then read: {difference}");
            Assert.Equal(Convert.ToHexString(bytes), Convert.ToHexString(DatRecord.ToBytes(parsed)));
            n++;
        }
        _out.WriteLine($"{n} records");
    }

    /// <summary>
    /// The generator reaches every data field of every type a record holds (found by reflection from the record types)
    /// with a non-default value in some sample: a field it left default could be dropped unseen.
    /// </summary>
    [Fact]
    public void TheGeneratorSetsEveryFieldOfEveryType()
    {
        var reachable = ReachableTypes();
        var fields = reachable.SelectMany(t => RecordGenerator.DataFields(t).Select(f => (Type: t, Field: f))).ToHashSet();
        var set = new HashSet<(Type, System.Reflection.FieldInfo)>();
        var seen = new HashSet<Type>();
        foreach (var (_, record) in Generated()) Walk(record, set, seen);
        var missing = fields.Where(f => !set.Contains(f)).Select(f => $"{f.Type.Name}.{RecordGenerator.MemberName(f.Field)}").Order().ToList();
        Assert.True(missing.Count == 0, $"never set to a non-default value: {string.Join(", ", missing)}");
        var unseen = reachable.Where(t => !seen.Contains(t)).Select(t => t.Name).Order().ToList();
        Assert.True(unseen.Count == 0, $"types never generated: {string.Join(", ", unseen)}");
        _out.WriteLine($"{fields.Count} fields of {reachable.Count} types");
    }

    /// <summary>
    /// Every public property of every type a record holds that can be set is backed by a field the generator and the
    /// comparer see: a property with a hand-written body hides its data from both, and a writer that dropped it would
    /// pass every round trip above.
    /// </summary>
    [Fact]
    public void EverySettablePropertyIsADataFieldTheGeneratorSees()
    {
        var hidden = new List<string>();
        foreach (var t in ReachableTypes())
        {
            var data = RecordGenerator.DataFields(t).Select(RecordGenerator.MemberName).ToHashSet();
            foreach (var p in t.GetProperties(System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.Public))
            {
                if (p.SetMethod is not { IsPublic: true } || p.GetIndexParameters().Length > 0) continue;
                if (p.GetCustomAttributes(typeof(System.Text.Json.Serialization.JsonIgnoreAttribute), true).Length > 0) continue; // a view of other fields (a flag bit)
                if (!data.Contains(p.Name)) hidden.Add($"{t.Name}.{p.Name}");
            }
        }
        Assert.True(hidden.Count == 0, $"settable properties without a data field: {string.Join(", ", hidden.Order())}");
        Assert.Contains("StaticObjects", RecordGenerator.DataFields(typeof(EnvCell)).Select(RecordGenerator.MemberName));
    }

    /// <summary>
    /// Every data type of the records namespace is reached from a record type (so the test above covers it), and every
    /// transferable type is one of them: a record type added without being reachable fails here.
    /// </summary>
    [Fact]
    public void TheGeneratorCoversEveryRecordType()
    {
        var reachable = ReachableTypes();
        var all = typeof(IDatRecord).Assembly.GetTypes()
            .Where(t => t.Namespace == typeof(IDatRecord).Namespace && !t.IsInterface && !t.IsEnum && !(t.IsAbstract && t.IsSealed) && !t.IsNested
                && !t.IsAbstract && t.GetCustomAttributes(typeof(System.Runtime.CompilerServices.CompilerGeneratedAttribute), false).Length == 0)
            .ToList();
        var transferable = typeof(IDatRecord).Assembly.GetTypes()
            .Where(t => !t.IsAbstract && t.GetInterfaces().Any(i => i.IsGenericType && i.GetGenericTypeDefinition() == typeof(IDatTransferable<>)));
        var notReached = all.Concat(transferable).Distinct().Where(t => !reachable.Contains(t)).Select(t => t.Name).Order().ToList();
        Assert.True(notReached.Count == 0, $"record types the generator does not reach: {string.Join(", ", notReached)}");
        Assert.True(all.Count > 60, $"{all.Count} record types");
        _out.WriteLine($"{all.Count} record data types, {RecordGenerator.RecordTypes.Count} dat record types");
    }

    /// <summary>The types a record can hold, from the record types through their fields (lists, arrays, nullable, subclasses).</summary>
    private static HashSet<Type> ReachableTypes()
    {
        var found = new HashSet<Type>();
        var queue = new Queue<Type>(RecordGenerator.RecordTypes);
        var assembly = typeof(IDatRecord).Assembly;
        while (queue.Count > 0)
        {
            var t = queue.Dequeue();
            if (t.Assembly != assembly || t.IsEnum || !found.Add(t)) continue;
            if (t.IsAbstract)
            {
                found.Remove(t);
                foreach (var sub in RecordGenerator.ConcreteSubtypes(t)) queue.Enqueue(sub);
                continue;
            }
            foreach (var f in RecordGenerator.DataFields(t))
            {
                var ft = Nullable.GetUnderlyingType(f.FieldType) ?? f.FieldType;
                if (ft.IsArray) ft = ft.GetElementType()!;
                if (ft.IsGenericType && ft.GetGenericTypeDefinition() == typeof(List<>)) ft = ft.GetGenericArguments()[0];
                queue.Enqueue(ft);
            }
        }
        return found;
    }

    /// <summary>Marks every data field holding a non-default value, and every type met, through the whole object graph.</summary>
    private static void Walk(object? o, HashSet<(Type, System.Reflection.FieldInfo)> set, HashSet<Type> seen)
    {
        if (o is null) return;
        var type = o.GetType();
        if (o is System.Collections.IList list)
        {
            foreach (var item in list) Walk(item, set, seen);
            return;
        }
        if (type.Assembly != typeof(IDatRecord).Assembly || type.IsEnum) return;
        seen.Add(type);
        foreach (var f in RecordGenerator.DataFields(type))
        {
            var v = f.GetValue(o);
            bool isDefault = v is null || (v is System.Collections.IList l ? l.Count == 0 : v.Equals(f.FieldType.IsValueType && Nullable.GetUnderlyingType(f.FieldType) == null ? Activator.CreateInstance(f.FieldType) : null));
            // A field of the record's own namespace type counts when anything inside it was set.
            if (!isDefault) set.Add((type, f));
            Walk(v, set, seen);
        }
    }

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
    public void ReadingByKindThroughTheTypedReaderGivesTheGenericReadersRecordForEveryTypedKind()
    {
        // DatRecordTypes.ReadTyped (each type's own ParseRecord<T>) and Read (one dispatch over the payload), from a dat
        // of each kind holding records of every typed kind: the same type, the same bytes; null for an untyped entry.
        using var dir = new TempDir();
        var covered = new HashSet<DatRecordType>();
        foreach (var kind in new[] { DatKind.Cell, DatKind.Portal })
        {
            var path = dir.File($"{kind}.dat");
            var records = new Dictionary<uint, IDatRecord>();
            foreach (var (k, r) in EveryType())
                if (k == kind) records.TryAdd(r.Id, r);
            using (var ed = DatEditor.Create(path, kind, 1024))
            {
                foreach (var r in records.Values) ed.Put(r.Id, DatRecord.ToBytes(r), compress: false);
                if (kind == DatKind.Portal) ed.Put(0x0A000001, [1, 2, 3, 4], compress: false); // a sound: kept as raw bytes
                ed.Commit();
            }
            using var dat = DatFile.Open(path);
            foreach (var e in dat.Entries())
            {
                var type = DatRecordTypes.Classify(kind, e.Id);
                var typed = DatRecordTypes.ReadTyped(dat, e);
                var generic = DatRecordTypes.Read(dat, e);
                if (!DatRecordTypes.IsTyped(type))
                {
                    Assert.Null(typed);
                    Assert.Null(generic);
                    continue;
                }
                Assert.NotNull(typed);
                Assert.Equal(generic!.GetType(), typed.GetType());
                Assert.Equal(Convert.ToHexString(DatRecord.ToBytes(records[e.Id])), Convert.ToHexString(DatRecord.ToBytes(typed)));
                covered.Add(type);
            }
        }
        Assert.Equal(Enum.GetValues<DatRecordType>().Where(DatRecordTypes.IsTyped).ToHashSet(), covered);
    }

    [Fact]
    public void TheComparisonCatchesTheFieldsAWriterCouldDrop()
    {
        // The two drops the issue names: a portal's OtherPortalId written as 0, a Setup light's falloff written as 0.
        var cell = SampleRecords.EnvCell(0xA9B40100, new Random(1));
        var parsed = DatRecord.Parse<Lintel.Dat.Records.EnvCell>(DatRecord.ToBytes(cell), cell.Id);
        parsed.Portals[0] = parsed.Portals[0] with { OtherPortalId = (ushort)(parsed.Portals[0].OtherPortalId + 1) };
        Assert.ThrowsAny<Xunit.Sdk.XunitException>(() => RoundTrip.AssertSameContents(cell, parsed));

        var setup = SampleRecords.Person(0x02000001);
        setup.Lights.Add(new SetupLight { Key = 1, Falloff = 4.5f, Intensity = 1 });
        var back = DatRecord.Parse<Setup>(DatRecord.ToBytes(setup), setup.Id);
        RoundTrip.AssertSameContents(setup, back);
        back.Lights[0].Falloff = 0;
        Assert.ThrowsAny<Xunit.Sdk.XunitException>(() => RoundTrip.AssertSameContents(setup, back));
    }
}
